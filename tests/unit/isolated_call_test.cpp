// runIsolated (tasp/common/isolated_call.hpp): every way the work can end
// in the child reaches the caller as its own status, and this process goes
// on unharmed.
#include "tasp/common/isolated_call.hpp"
#include "tasp/common/sanitizers.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <new>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace {

using tasp::IsolatedResult;
using tasp::IsolationLimits;
using tasp::runIsolated;
using Status = IsolatedResult::Status;

constexpr bool kAsan = tasp::kAddressSanitizer;

TEST(IsolatedCall, ReturnsTheBytesTheWorkReturned) {
  // Bigger than a pipe's buffer, with every byte value: the parent must
  // read while the child writes, and nothing may be mangled.
  std::string big(3 << 20, '\0');
  for (std::size_t i = 0; i < big.size(); ++i) big[i] = static_cast<char>(i * 7919 % 256);
  const auto r = runIsolated([&] { return big; });
  ASSERT_EQ(r.status, Status::Ok) << r.error;
  EXPECT_EQ(r.bytes, big);
}

TEST(IsolatedCall, TheChildCannotChangeTheParentsMemory) {
  int counter = 1;
  const auto r = runIsolated([&] {
    counter = 99;
    return std::to_string(counter);
  });
  ASSERT_EQ(r.status, Status::Ok);
  EXPECT_EQ(r.bytes, "99");
  EXPECT_EQ(counter, 1);
}

TEST(IsolatedCall, AnExceptionIsReportedWithItsText) {
  const auto r = runIsolated([]() -> std::string { throw std::runtime_error("bad vertex"); });
  EXPECT_EQ(r.status, Status::Failed);
  EXPECT_EQ(r.error, "bad vertex");
}

TEST(IsolatedCall, ACrashIsNamedBySignal) {
  const auto r = runIsolated([]() -> std::string {
    std::raise(SIGSEGV);
    return "unreachable";
  });
  EXPECT_EQ(r.status, Status::Crashed);
  EXPECT_NE(r.error.find("SIGSEGV"), std::string::npos) << r.error;
  // An abort (what assimp's assertions and glibc's heap checks do) too.
  const auto a = runIsolated([]() -> std::string { std::abort(); });
  EXPECT_EQ(a.status, Status::Crashed);
  EXPECT_NE(a.error.find("SIGABRT"), std::string::npos) << a.error;
}

TEST(IsolatedCall, ExitingWithoutAResultIsACrash) {
  const auto r = runIsolated([]() -> std::string { ::_exit(7); });
  EXPECT_EQ(r.status, Status::Crashed);
  EXPECT_NE(r.error.find("exit 7"), std::string::npos) << r.error;
}

TEST(IsolatedCall, AnEndlessLoopIsStoppedAtTheTimeLimit) {
  IsolationLimits limits;
  limits.seconds = 0.3;
  const auto r = runIsolated(
      []() -> std::string {
        for (;;) ::pause();
      },
      limits);
  EXPECT_EQ(r.status, Status::TimedOut);
  EXPECT_NE(r.error.find("0.3 s"), std::string::npos) << r.error;
}

TEST(IsolatedCall, AllocatingPastTheBoundIsOutOfMemory) {
  const auto allocate256MiB = [] {
    std::vector<std::string> hog;
    for (int i = 0; i < 64; ++i) hog.emplace_back(std::size_t{4} << 20, 'x');
    return std::to_string(hog.size());
  };
  IsolationLimits limits;
  limits.memoryBytes = std::size_t{64} << 20;
  const auto r = runIsolated(allocate256MiB, limits);
  // AddressSanitizer's allocator does not throw std::bad_alloc when it
  // runs out: it reports and exits, which is a crash here; either way the
  // bound ended the copy.
  EXPECT_EQ(r.status, kAsan ? Status::Crashed : Status::OutOfMemory) << r.error;
  // The same work under a bound it fits in succeeds: the bound, not the
  // work, made the difference.
  limits.memoryBytes = std::size_t{4} << 30;
  const auto ok = runIsolated(allocate256MiB, limits);
  EXPECT_EQ(ok.status, Status::Ok) << ok.error;
  EXPECT_EQ(ok.bytes, "64");
}

TEST(IsolatedCall, TheCopyHoldsNoneOfTheParentsDescriptors) {
  // A pipe of the parent's: were the copy to hold its write end, whoever
  // waits for its end-of-file would wait as long as the copy runs.
  int p[2];
  ASSERT_EQ(::pipe(p), 0);
  const auto r = runIsolated([&] {
    const bool readOpen = ::fcntl(p[0], F_GETFD) != -1;
    const bool writeOpen = ::fcntl(p[1], F_GETFD) != -1;
    const bool stderrOpen = ::fcntl(2, F_GETFD) != -1;
    return std::string(readOpen ? "r" : "-") + (writeOpen ? "w" : "-") + (stderrOpen ? "2" : "-");
  });
  ::close(p[0]);
  ::close(p[1]);
  ASSERT_EQ(r.status, Status::Ok) << r.error;
  EXPECT_EQ(r.bytes, "--2");
}

TEST(IsolatedCall, AResultOverTheLimitIsRefused) {
  IsolationLimits limits;
  limits.maxResultBytes = 1000;
  const auto r = runIsolated([] { return std::string(5000, 'a'); }, limits);
  EXPECT_EQ(r.status, Status::TooLarge);
  EXPECT_NE(r.error.find("5000"), std::string::npos) << r.error;
}

TEST(IsolatedCall, CallsFromSeveralThreadsGetTheirOwnResults) {
  std::vector<std::string> got(4);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([t, &got] {
      for (int k = 0; k < 5; ++k) {
        const auto r = runIsolated([t, k] { return std::to_string(t * 100 + k); });
        if (r.status == Status::Ok) got[t] += r.bytes + ",";
      }
    });
  for (auto& th : threads) th.join();
  for (int t = 0; t < 4; ++t) {
    std::string want;
    for (int k = 0; k < 5; ++k) want += std::to_string(t * 100 + k) + ",";
    EXPECT_EQ(got[t], want);
  }
}

}  // namespace

namespace {

using tasp::IsolatedWorker;

IsolatedWorker::Handler testHandler() {
  return [](const std::string& request) -> std::string {
    if (request == "crash") std::raise(SIGSEGV);
    if (request == "loop")
      for (;;) ::pause();
    if (request == "throw") throw std::runtime_error("no such mesh");
    // The copy's own state survives from call to call: it is one process.
    static int calls = 0;
    return std::string(request.rbegin(), request.rend()) + "#" + std::to_string(++calls);
  };
}

TEST(IsolatedWorker, OneCopyAnswersManyCalls) {
  IsolatedWorker w(testHandler(), {});
  for (int i = 1; i <= 3; ++i) {
    const auto r = w.call("abc", 10);
    ASSERT_EQ(r.status, Status::Ok) << r.error;
    EXPECT_EQ(r.bytes, "cba#" + std::to_string(i));
  }
  EXPECT_EQ(w.forks(), 1);
  // A request bigger than a socket's buffer, both ways.
  const std::string big(2 << 20, 'x');
  const auto r = w.call(big, 10);
  ASSERT_EQ(r.status, Status::Ok) << r.error;
  EXPECT_EQ(r.bytes, big + "#4");
}

TEST(IsolatedWorker, AnExceptionLeavesTheCopyServing) {
  IsolatedWorker w(testHandler(), {});
  const auto e = w.call("throw", 10);
  EXPECT_EQ(e.status, Status::Failed);
  EXPECT_EQ(e.error, "no such mesh");
  EXPECT_EQ(w.call("ab", 10).bytes, "ba#1");
  EXPECT_EQ(w.forks(), 1);
}

TEST(IsolatedWorker, ACrashOrATimeOutEndsTheCopyAndTheNextCallGetsAFreshOne) {
  IsolatedWorker w(testHandler(), {});
  EXPECT_EQ(w.call("ab", 10).bytes, "ba#1");
  const auto c = w.call("crash", 10);
  EXPECT_EQ(c.status, Status::Crashed);
  EXPECT_NE(c.error.find("SIGSEGV"), std::string::npos) << c.error;
  // A fresh copy: forked from this process again, its count starts over.
  EXPECT_EQ(w.call("ab", 10).bytes, "ba#1");
  EXPECT_EQ(w.forks(), 2);
  const auto t = w.call("loop", 0.3);
  EXPECT_EQ(t.status, Status::TimedOut);
  EXPECT_EQ(w.call("ab", 10).bytes, "ba#1");
  EXPECT_EQ(w.forks(), 3);
}

TEST(IsolatedWorker, CallsFromSeveralThreadsAreServedInTurn) {
  IsolatedWorker w(testHandler(), {});
  std::vector<std::thread> threads;
  std::vector<int> ok(4, 0);
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      for (int k = 0; k < 5; ++k) {
        const std::string q = std::to_string(t) + "-" + std::to_string(k);
        const auto r = w.call(q, 10);
        if (r.status == Status::Ok &&
            r.bytes.rfind(std::string(q.rbegin(), q.rend()) + "#", 0) == 0)
          ++ok[t];
      }
    });
  for (auto& th : threads) th.join();
  for (int t = 0; t < 4; ++t) EXPECT_EQ(ok[t], 5);
  EXPECT_EQ(w.forks(), 1);
}

}  // namespace

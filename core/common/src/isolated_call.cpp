// runIsolated: fork, bound, run, send the result back length first, reap.
// The protocol on the pipe is one status byte ('R' result, 'E' exception,
// 'M' out of memory, 'L' too large), an 8-byte length, then the payload.
// The parent never relies on end-of-file (another thread's fork may hold a
// copy of the write end); it polls in short slices and checks whether the
// child is still alive between them.
#include "tasp/common/isolated_call.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <new>
#include <string>

namespace tasp {

namespace {

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kAddressSanitizer = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kAddressSanitizer = true;
#else
constexpr bool kAddressSanitizer = false;
#endif
#else
constexpr bool kAddressSanitizer = false;
#endif

bool writeAll(int fd, const char* data, std::size_t size) {
  while (size > 0) {
    const ssize_t n = ::write(fd, data, size);
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    data += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

[[noreturn]] void sendAndExit(int fd, char kind, const std::string& payload) {
  char header[9];
  header[0] = kind;
  const std::uint64_t length = payload.size();
  std::memcpy(header + 1, &length, sizeof length);
  const bool ok =
      writeAll(fd, header, sizeof header) && writeAll(fd, payload.data(), payload.size());
  ::_exit(ok ? 0 : 3);
}

// What the memory bound counts, now: the whole address space (VmSize,
// RLIMIT_AS) in a plain build; the private writable mappings (VmData,
// RLIMIT_DATA) under AddressSanitizer, whose shadow memory reserves
// terabytes of address space but whose allocations are new writable
// mappings all the same. In kB from /proc/self/status; 0 if unknown.
std::size_t boundedBytesNow() {
  std::FILE* f = std::fopen("/proc/self/status", "r");
  if (!f) return 0;
  const char* key = kAddressSanitizer ? "VmData:" : "VmSize:";
  char line[256];
  unsigned long kb = 0;
  bool found = false;
  while (!found && std::fgets(line, sizeof line, f))
    if (std::strncmp(line, key, std::strlen(key)) == 0)
      found = std::sscanf(line + std::strlen(key), "%lu", &kb) == 1;
  std::fclose(f);
  return found ? static_cast<std::size_t>(kb) * 1024 : 0;
}

[[noreturn]] void runChild(int fd, const std::function<std::string()>& work,
                           const IsolationLimits& limits, std::size_t mapped) {
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  // Descriptors of the parent's (pipes whose end-of-file someone waits for,
  // files being written) are not the work's business: only 0-2 and the
  // result pipe stay open.
  if (fd > 3) ::syscall(SYS_close_range, 3U, static_cast<unsigned>(fd) - 1, 0U);
  ::syscall(SYS_close_range, static_cast<unsigned>(fd) + 1, ~0U, 0U);
  for (int sig : {SIGSEGV, SIGBUS, SIGILL, SIGFPE, SIGABRT, SIGTRAP, SIGSYS}) {
    struct sigaction action {};
    action.sa_handler = SIG_DFL;
    ::sigaction(sig, &action, nullptr);
  }
  sigset_t none;
  sigemptyset(&none);
  ::sigprocmask(SIG_SETMASK, &none, nullptr);
  rlimit core{0, 0};
  ::setrlimit(RLIMIT_CORE, &core);
  if (limits.memoryBytes > 0 && mapped > 0) {
    const int resource = kAddressSanitizer ? RLIMIT_DATA : RLIMIT_AS;
    rlimit bound{};
    if (::getrlimit(resource, &bound) == 0) {
      const rlim_t want = static_cast<rlim_t>(mapped + limits.memoryBytes);
      if (bound.rlim_cur == RLIM_INFINITY || want < bound.rlim_cur) {
        bound.rlim_cur = want;
        ::setrlimit(resource, &bound);
      }
    }
  }
  try {
    std::string result = work();
    if (result.size() > limits.maxResultBytes) sendAndExit(fd, 'L', std::to_string(result.size()));
    sendAndExit(fd, 'R', result);
  } catch (const std::bad_alloc&) {
    sendAndExit(fd, 'M', "");
  } catch (const std::exception& e) {
    sendAndExit(fd, 'E', e.what());
  } catch (...) {
    sendAndExit(fd, 'E', "an exception that is not a std::exception");
  }
}

std::string signalName(int sig) {
  const char* abbrev = ::sigabbrev_np(sig);
  return "signal " + std::to_string(sig) + (abbrev ? std::string(" (SIG") + abbrev + ")" : "");
}

}  // namespace

IsolatedResult runIsolated(const std::function<std::string()>& work,
                           const IsolationLimits& limits) {
  using Status = IsolatedResult::Status;
  IsolatedResult result;
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) {
    result.error = std::string("cannot create a pipe: ") + std::strerror(errno);
    return result;
  }
  const std::size_t mapped = boundedBytesNow();
  // Whatever sits in stdio buffers would be written twice (by the child's
  // exit too, if it ever reached one); flush before the copy is made.
  std::fflush(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) {
    result.error = std::string("cannot fork: ") + std::strerror(errno);
    ::close(fds[0]);
    ::close(fds[1]);
    return result;
  }
  if (pid == 0) {
    ::close(fds[0]);
    runChild(fds[1], work, limits, mapped);
  }
  ::close(fds[1]);

  using Clock = std::chrono::steady_clock;
  const bool timed = limits.seconds > 0;
  const auto deadline =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(
                         std::chrono::duration<double>(timed ? limits.seconds : 0));
  // The header, then the payload read straight into its final string.
  char header[9];
  std::size_t headerGot = 0, payloadGot = 0;
  std::string payload;
  std::uint64_t expected = 0;
  bool complete = false, timedOut = false, childGone = false;
  int status = 0;
  while (!complete) {
    if (timed && Clock::now() >= deadline) {
      timedOut = true;
      break;
    }
    pollfd p{fds[0], POLLIN, 0};
    const int ready = ::poll(&p, 1, 100);
    if (ready < 0 && errno != EINTR) break;
    if (ready > 0) {
      const bool inHeader = headerGot < sizeof header;
      char* into = inHeader ? header + headerGot : payload.data() + payloadGot;
      const std::size_t room = inHeader ? sizeof header - headerGot : expected - payloadGot;
      const ssize_t n = ::read(fds[0], into, room);
      if (n < 0 && errno != EINTR && errno != EAGAIN) break;
      if (n > 0) (inHeader ? headerGot : payloadGot) += static_cast<std::size_t>(n);
      if (inHeader && headerGot == sizeof header) {
        std::memcpy(&expected, header + 1, sizeof expected);
        if (expected > limits.maxResultBytes + 64) break;  // a lying header
        payload.resize(expected);
      }
      if (headerGot == sizeof header && payloadGot == expected) {
        complete = true;
        break;
      }
      if (n > 0) continue;
    }
    // Nothing to read (or end of file): is the child still there?
    if (!childGone) {
      const pid_t w = ::waitpid(pid, &status, WNOHANG);
      if (w == pid || (w < 0 && errno == ECHILD)) childGone = true;
    } else {
      break;  // gone, and the pipe is drained (nothing to read, or EOF)
    }
  }
  ::close(fds[0]);
  if (!childGone) {
    if (!complete) ::kill(pid, SIGKILL);
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
  }

  if (complete) {
    switch (header[0]) {
      case 'R':
        result.status = Status::Ok;
        result.bytes = std::move(payload);
        return result;
      case 'E':
        result.status = Status::Failed;
        result.error = std::move(payload);
        return result;
      case 'M':
        result.status = Status::OutOfMemory;
        result.error =
            "ran out of memory (bound: " + std::to_string(limits.memoryBytes >> 20) + " MiB)";
        return result;
      case 'L':
        result.status = Status::TooLarge;
        result.error = "its result of " + payload + " bytes is over the limit of " +
                       std::to_string(limits.maxResultBytes);
        return result;
      default: break;
    }
  }
  if (timedOut) {
    result.status = Status::TimedOut;
    char seconds[32];
    std::snprintf(seconds, sizeof seconds, "%g", limits.seconds);
    result.error = std::string("did not finish within ") + seconds + " s and was stopped";
    return result;
  }
  result.status = Status::Crashed;
  if (WIFSIGNALED(status))
    result.error = "crashed (" + signalName(WTERMSIG(status)) + ")";
  else if (WIFEXITED(status))
    result.error = "ended (exit " + std::to_string(WEXITSTATUS(status)) + ") without a result";
  else
    result.error = "ended without a result";
  return result;
}

}  // namespace tasp

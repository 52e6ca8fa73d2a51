// runIsolated: fork, bound, run, send the result back length first, reap.
// The protocol on the pipe is one status byte ('R' result, 'E' exception,
// 'M' out of memory, 'L' too large), an 8-byte length, then the payload.
// The parent never relies on end-of-file (another thread's fork may hold a
// copy of the write end); it polls in short slices and checks whether the
// child is still alive between them.
#include "tasp/common/isolated_call.hpp"
#include "tasp/common/sanitizers.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>
#include <mutex>
#include <new>
#include <string>

// The sanitizers' hook run when they end a process (libFuzzer sets one that
// writes the current input as a crash file). Weak: absent without them.
extern "C" void __sanitizer_set_death_callback(void (*callback)()) __attribute__((weak));

namespace tasp {

namespace {

// Writes everything, through send(MSG_NOSIGNAL) on a socket (a copy that
// is gone gives EPIPE, never SIGPIPE) and write on a pipe.
bool writeAll(int fd, const char* data, std::size_t size) {
  while (size > 0) {
    ssize_t n = ::send(fd, data, size, MSG_NOSIGNAL);
    if (n < 0 && errno == ENOTSOCK) n = ::write(fd, data, size);
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    data += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

bool sendReply(int fd, char kind, const std::string& payload) {
  char header[9];
  header[0] = kind;
  const std::uint64_t length = payload.size();
  std::memcpy(header + 1, &length, sizeof length);
  return writeAll(fd, header, sizeof header) && writeAll(fd, payload.data(), payload.size());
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

// The copy's set-up: only `keep` and 0-2 open, crash signals at their
// default action, no core file, the memory bound.
void prepareChild(int keep, std::size_t memoryBytes, std::size_t mapped) {
  // Descriptors of the parent's (pipes whose end-of-file someone waits for,
  // files being written) are not the work's business.
  if (keep > 3) ::syscall(SYS_close_range, 3U, static_cast<unsigned>(keep) - 1, 0U);
  ::syscall(SYS_close_range, static_cast<unsigned>(keep) + 1, ~0U, 0U);
  for (int sig : {SIGSEGV, SIGBUS, SIGILL, SIGFPE, SIGABRT, SIGTRAP, SIGSYS, SIGPIPE}) {
    struct sigaction action {};
    action.sa_handler = SIG_DFL;
    ::sigaction(sig, &action, nullptr);
  }
  sigset_t none;
  sigemptyset(&none);
  ::sigprocmask(SIG_SETMASK, &none, nullptr);
  rlimit core{0, 0};
  ::setrlimit(RLIMIT_CORE, &core);
  // A sanitizer that ends the copy (its allocator out of memory under the
  // bound) must not run the parent's death hook: under libFuzzer that
  // would record the input as a crash of the fuzzer's own.
  if (__sanitizer_set_death_callback) __sanitizer_set_death_callback(nullptr);
  if (memoryBytes > 0 && mapped > 0) {
    const int resource = kAddressSanitizer ? RLIMIT_DATA : RLIMIT_AS;
    rlimit bound{};
    if (::getrlimit(resource, &bound) == 0) {
      const rlim_t want = static_cast<rlim_t>(mapped + memoryBytes);
      if (bound.rlim_cur == RLIM_INFINITY || want < bound.rlim_cur) {
        bound.rlim_cur = want;
        ::setrlimit(resource, &bound);
      }
    }
  }
}

// Runs the work and writes its reply; returns the reply's kind.
template <typename Work>
char runAndReply(int fd, const Work& work, std::size_t maxResultBytes) {
  char kind = 'R';
  std::string payload;
  try {
    payload = work();
    if (payload.size() > maxResultBytes) {
      kind = 'L';
      payload = std::to_string(payload.size());
    }
  } catch (const std::bad_alloc&) {
    kind = 'M';
    payload.clear();
  } catch (const std::exception& e) {
    kind = 'E';
    payload = e.what();
  } catch (...) {
    kind = 'E';
    payload = "an exception that is not a std::exception";
  }
  return sendReply(fd, kind, payload) ? kind : '!';
}

[[noreturn]] void runChild(int fd, const std::function<std::string()>& work,
                           const IsolationLimits& limits, std::size_t mapped) {
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  prepareChild(fd, limits.memoryBytes, mapped);
  ::_exit(runAndReply(fd, work, limits.maxResultBytes) == '!' ? 3 : 0);
}

std::string signalName(int sig) {
  const char* abbrev = ::sigabbrev_np(sig);
  return "signal " + std::to_string(sig) + (abbrev ? std::string(" (SIG") + abbrev + ")" : "");
}

// What came back from a copy: a complete reply, or why there is none.
struct Reply {
  bool complete = false, timedOut = false, childGone = false;
  int status = 0;  // the copy's wait status, when childGone
  char kind = 0;
  std::string payload;
};

using Clock = std::chrono::steady_clock;

Clock::time_point deadlineAfter(double seconds) {
  return seconds > 0 ? Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                          std::chrono::duration<double>(seconds))
                     : Clock::time_point::max();
}

// Reads one reply from `fd`: the header, then the payload straight into its
// final string. Between reads (in slices of 100 ms) it checks that `pid`
// is alive; a copy that is gone and left nothing more to read ends it.
Reply readReply(int fd, pid_t pid, Clock::time_point deadline, std::size_t maxResultBytes) {
  Reply r;
  char header[9];
  std::size_t headerGot = 0, payloadGot = 0;
  std::uint64_t expected = 0;
  while (!r.complete) {
    if (Clock::now() >= deadline) {
      r.timedOut = true;
      break;
    }
    pollfd p{fd, POLLIN, 0};
    const int ready = ::poll(&p, 1, 100);
    if (ready < 0 && errno != EINTR) break;
    if (ready > 0) {
      const bool inHeader = headerGot < sizeof header;
      char* into = inHeader ? header + headerGot : r.payload.data() + payloadGot;
      const std::size_t room = inHeader ? sizeof header - headerGot : expected - payloadGot;
      const ssize_t n = ::read(fd, into, room);
      if (n < 0 && errno != EINTR && errno != EAGAIN) break;
      if (n > 0) (inHeader ? headerGot : payloadGot) += static_cast<std::size_t>(n);
      if (inHeader && headerGot == sizeof header) {
        std::memcpy(&expected, header + 1, sizeof expected);
        if (expected > maxResultBytes + 64) break;  // a lying header
        r.payload.resize(expected);
      }
      if (headerGot == sizeof header && payloadGot == expected) {
        r.complete = true;
        r.kind = header[0];
        break;
      }
      if (n > 0) continue;
    }
    // Nothing to read (or end of file): is the copy still there?
    if (!r.childGone) {
      const pid_t w = ::waitpid(pid, &r.status, WNOHANG);
      if (w == pid || (w < 0 && errno == ECHILD)) r.childGone = true;
    } else {
      break;  // gone, and nothing is left to read
    }
  }
  return r;
}

// Kills the copy unless it is known gone, and reaps it.
void endCopy(pid_t pid, Reply& r) {
  if (r.childGone) return;
  ::kill(pid, SIGKILL);
  while (::waitpid(pid, &r.status, 0) < 0 && errno == EINTR) {
  }
  r.childGone = true;
}

IsolatedResult describe(Reply& r, const IsolationLimits& limits, double seconds) {
  using Status = IsolatedResult::Status;
  IsolatedResult result;
  if (r.complete) {
    switch (r.kind) {
      case 'R':
        result.status = Status::Ok;
        result.bytes = std::move(r.payload);
        return result;
      case 'E':
        result.status = Status::Failed;
        result.error = std::move(r.payload);
        return result;
      case 'M':
        result.status = Status::OutOfMemory;
        result.error =
            "ran out of memory (bound: " + std::to_string(limits.memoryBytes >> 20) + " MiB)";
        return result;
      case 'L':
        result.status = Status::TooLarge;
        result.error = "its result of " + r.payload + " bytes is over the limit of " +
                       std::to_string(limits.maxResultBytes);
        return result;
      default: break;
    }
  }
  if (r.timedOut) {
    result.status = Status::TimedOut;
    char text[32];
    std::snprintf(text, sizeof text, "%g", seconds);
    result.error = std::string("did not finish within ") + text + " s and was stopped";
    return result;
  }
  result.status = Status::Crashed;
  if (!r.childGone)
    result.error = "ended without a result";
  else if (WIFSIGNALED(r.status))
    result.error = "crashed (" + signalName(WTERMSIG(r.status)) + ")";
  else if (WIFEXITED(r.status))
    result.error = "ended (exit " + std::to_string(WEXITSTATUS(r.status)) + ") without a result";
  else
    result.error = "ended without a result";
  return result;
}

bool readAll(int fd, char* data, std::size_t size) {
  while (size > 0) {
    const ssize_t n = ::read(fd, data, size);
    if (n == 0) return false;
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    data += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

}  // namespace

IsolatedResult runIsolated(const std::function<std::string()>& work,
                           const IsolationLimits& limits) {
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
  Reply r = readReply(fds[0], pid, deadlineAfter(limits.seconds), limits.maxResultBytes);
  ::close(fds[0]);
  endCopy(pid, r);
  return describe(r, limits, limits.seconds);
}

// ------------------------------------------------------------ the worker

struct IsolatedWorker::State {
  Handler handler;
  IsolationLimits limits;
  std::mutex mutex;
  pid_t pid = -1;
  int socket = -1;  // ours; the copy holds the other end
  int forks = 0;

  void stop() {
    if (pid < 0) return;
    ::close(socket);
    socket = -1;
    ::kill(pid, SIGKILL);
    while (::waitpid(pid, nullptr, 0) < 0 && errno == EINTR) {
    }
    pid = -1;
  }

  // The copy: read a request (length, bytes), answer it, until end of file
  // (this process is gone or the worker stopped). Out of memory ends it
  // after the answer: its heap may be spent.
  [[noreturn]] void serve(int fd) {
    for (;;) {
      std::uint64_t length = 0;
      if (!readAll(fd, reinterpret_cast<char*>(&length), sizeof length)) ::_exit(0);
      std::string request;
      try {
        request.resize(length);
      } catch (...) {
        ::_exit(4);
      }
      if (!readAll(fd, request.data(), request.size())) ::_exit(0);
      const char kind = runAndReply(
          fd, [&] { return handler(request); }, limits.maxResultBytes);
      if (kind == 'M' || kind == '!') ::_exit(kind == 'M' ? 0 : 3);
    }
  }

  bool start(std::string& error) {
    int fds[2];
    if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, fds) != 0) {
      error = std::string("cannot create a socket pair: ") + std::strerror(errno);
      return false;
    }
    const std::size_t mapped = boundedBytesNow();
    std::fflush(nullptr);
    const pid_t child = ::fork();
    if (child < 0) {
      error = std::string("cannot fork: ") + std::strerror(errno);
      ::close(fds[0]);
      ::close(fds[1]);
      return false;
    }
    if (child == 0) {
      ::close(fds[0]);
      // No PR_SET_PDEATHSIG: it fires when the forking *thread* ends, and
      // the first call may come from a short-lived worker thread. The copy
      // ends on end of file instead: when this process is gone, so is its
      // end of the socket.
      prepareChild(fds[1], limits.memoryBytes, mapped);
      serve(fds[1]);
    }
    ::close(fds[1]);
    pid = child;
    socket = fds[0];
    ++forks;
    return true;
  }
};

IsolatedWorker::IsolatedWorker(Handler handler, IsolationLimits limits)
    : s_(std::make_unique<State>()) {
  s_->handler = std::move(handler);
  s_->limits = limits;
}

IsolatedWorker::~IsolatedWorker() {
  std::lock_guard lock(s_->mutex);
  s_->stop();
}

int IsolatedWorker::forks() const {
  std::lock_guard lock(s_->mutex);
  return s_->forks;
}

IsolatedResult IsolatedWorker::call(const std::string& request, double seconds) {
  std::lock_guard lock(s_->mutex);
  State& st = *s_;
  IsolatedResult failed;
  // A copy that died between calls (killed from outside) is replaced once;
  // one that dies during this call is this call's failure.
  for (int round = 0; round < 2; ++round) {
    if (st.pid < 0 && !st.start(failed.error)) return failed;
    const std::uint64_t length = request.size();
    const bool sent = writeAll(st.socket, reinterpret_cast<const char*>(&length), sizeof length) &&
                      writeAll(st.socket, request.data(), request.size());
    if (!sent) {
      st.stop();
      continue;
    }
    Reply r = readReply(st.socket, st.pid, deadlineAfter(seconds), st.limits.maxResultBytes);
    if (!r.complete || r.kind == 'M') {
      // Timed out, crashed or out of memory: this copy is done.
      if (r.childGone) {
        ::close(st.socket);
        st.socket = -1;
        st.pid = -1;
      } else {
        const pid_t pid = st.pid;
        ::close(st.socket);
        st.socket = -1;
        st.pid = -1;
        endCopy(pid, r);
      }
    }
    return describe(r, st.limits, seconds);
  }
  failed.error = "the worker copy could not be reached";
  return failed;
}

}  // namespace tasp

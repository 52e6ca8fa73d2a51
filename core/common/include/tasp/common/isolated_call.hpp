#pragma once
// Runs a piece of work in a forked copy of this process, so that whatever
// it does (a crash, a runaway allocation, an endless loop inside a library
// we cannot fix) ends that copy only, and the caller gets a reason instead.
// Used where third-party code reads files from strangers: assimp's mesh
// importers (core/scene/src/mesh.cpp), which crash on some malformed files
// no pre-check can foresee.
//
// The work runs in the child exactly as written (it is not exec'd), so it
// sees the parent's memory as it was at fork. It returns its result as
// bytes, which travel back through a pipe, length first. The child:
// - has its memory bounded to what the parent had mapped plus
//   IsolationLimits::memoryBytes: the address space (RLIMIT_AS), or under
//   AddressSanitizer, whose shadow reserves terabytes of it, the private
//   writable mappings (RLIMIT_DATA); std::bad_alloc is reported as out of
//   memory;
// - is killed (SIGKILL) when it is still running after `seconds` of wall
//   time, or when the parent dies (PR_SET_PDEATHSIG);
// - gets the default action for crash signals (no core file), so a crash
//   is a signal the parent names, never a handler of the parent's (a
//   sanitizer's or a fuzzer's) running in the copy;
// - keeps only descriptors 0-2 and its result pipe open (a parent's pipe
//   whose end-of-file someone waits for is not held open by the copy);
// - leaves with _exit: no atexit handler or destructor of the parent's
//   objects runs twice.
//
// Caveat of fork without exec in a multi-threaded process: only the calling
// thread exists in the child, and a lock another thread held at fork stays
// held. glibc makes malloc and stdio safe across fork; work that waits on
// another lock of the parent's would wait until `seconds` run out, which is
// reported as a time-out, never a hang.
#include <cstddef>
#include <functional>
#include <memory>
#include <string>

namespace tasp {

struct IsolationLimits {
  double seconds = 60;                             // wall clock; <= 0: none
  std::size_t memoryBytes = std::size_t{4} << 30;  // added address space; 0: none
  std::size_t maxResultBytes = std::size_t{1} << 30;
};

struct IsolatedResult {
  enum class Status {
    Ok,           // `bytes` is what the work returned
    Failed,       // the work threw; `error` is its what()
    Crashed,      // ended by a signal or exited without a result
    TimedOut,     // killed after IsolationLimits::seconds
    OutOfMemory,  // std::bad_alloc under the memory bound
    TooLarge,     // the result was over maxResultBytes
    NotStarted,   // fork or pipe failed
  };
  Status status = Status::NotStarted;
  std::string bytes;
  std::string error;  // for every status but Ok: what happened, in words
};

IsolatedResult runIsolated(const std::function<std::string()>& work,
                           const IsolationLimits& limits = {});

// The same containment for many calls of one handler, without a fork per
// call: one long-lived copy, forked at the first call, answers requests
// (bytes in, bytes out) one at a time, with the same bounds (memory for
// its whole life, `seconds` per call). A copy that crashes, runs out of
// time or memory is ended and reported like runIsolated; the next call
// forks a fresh one. Why: a fork per call starts every call on a cold heap
// (each page a fault: on this VM a robot's 20 meshes cost 3x the import),
// while the copy keeps its heap warm. The handler is fixed at
// construction, since the copy has only the memory it was forked with.
// Thread-safe; calls are serialised. The copy ends with this object, or
// when this process is gone (end of file on its socket).
class IsolatedWorker {
 public:
  using Handler = std::function<std::string(const std::string&)>;
  IsolatedWorker(Handler handler, IsolationLimits limits);
  ~IsolatedWorker();
  IsolatedWorker(const IsolatedWorker&) = delete;
  IsolatedWorker& operator=(const IsolatedWorker&) = delete;

  IsolatedResult call(const std::string& request, double seconds);
  // How many copies were forked so far (tests: a copy is reused, and
  // replaced after a crash).
  [[nodiscard]] int forks() const;

 private:
  struct State;
  std::unique_ptr<State> s_;
};

}  // namespace tasp

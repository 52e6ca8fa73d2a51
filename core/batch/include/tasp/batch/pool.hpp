#pragma once
// core/batch local pool: the runs of a batch, each in its own process
// (the `tasp` binary: `tasp plan` for a project, `tasp solve` for a PDDL
// task), at most `jobs` at a time. A run's crash, hang or memory blow-up
// stays in its process: the pool records its status, exit code, signal,
// peak memory (wait4's ru_maxrss) and wall time and goes on. Each finished
// run is one line appended to OUT/results.jsonl with a single write(2) on
// an O_APPEND descriptor, so a stopped batch never leaves half a line.
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "tasp/batch/batch_file.hpp"
#include "tasp/batch/run_record.hpp"
#include "tasp/common/budget.hpp"

namespace tasp::batch {

struct PoolProgress {
  std::size_t done = 0;                 // finished in this invocation (recorded)
  std::size_t total = 0;                // to run in this invocation (after --resume's skips)
  std::size_t skipped = 0;              // already in results.jsonl
  std::size_t failures = 0;             // finished with a status other than ok
  double elapsed = 0;                   // seconds since the pool started
  const RunRecord* finished = nullptr;  // the run just recorded
};

struct PoolOptions {
  std::string taspExecutable;  // the `tasp` to start (the CLI passes /proc/self/exe)
  int jobs = 1;
  bool resume = false;     // skip the runs results.jsonl already holds
  bool keepPlans = false;  // keep OUT/runs/<id>/ (or the batch file's keep_plans)
  // Only the runs [first, first + count) of expandRuns (a Slurm task's
  // slice); count 0: all.
  std::size_t first = 0, count = 0;
  // Seconds a run may overrun its time limit (it is told the limit and
  // normally stops itself) before the pool sends SIGTERM, and then SIGKILL.
  double grace = 5, killAfterTerm = 3;
  StopToken stop;  // stop: kill the running runs, record nothing of them
  std::function<void(const PoolProgress&)> progress;
};

struct PoolResult {
  std::size_t ran = 0, skipped = 0, failures = 0;
  bool stopped = false;  // the stop token ended it before every run finished
  std::string error;     // why the pool could not run at all ("" when it did)
};

// The argument vector (without the program) a run is started with.
std::vector<std::string> runArguments(const BatchFile& file, const Run& run,
                                      const std::string& runFolder);

PoolResult runPool(const BatchFile& file, const PoolOptions& options);

}  // namespace tasp::batch

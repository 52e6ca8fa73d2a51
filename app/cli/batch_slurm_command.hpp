#pragma once
// `tasp batch slurm|cancel` and the Slurm part of `tasp batch status`: a
// batch as one Slurm job array (core/batch/slurm.hpp), submitted, watched
// and cancelled through Slurm's own programs (sbatch, squeue, sacct,
// scancel), each started with an argument vector, never a shell line.
#include <iosfwd>
#include <set>
#include <string>

#include "tasp/batch/run_record.hpp"

namespace tasp::cli {

struct BatchSlurmOptions {
  std::string file;
  std::string partition;  // "" the cluster's default
  int arrayLimit = 0;     // at most this many tasks at once (--array=...%K); 0 no limit
  int tasks = 0;          // array tasks (slices); 0: one per cpusPerTask runs, at most 1000
  int cpusPerTask = 1;    // each task's --cpus-per-task, and its runs at a time
  bool dryRun = false;    // write OUT/slurm/job.sh and say what would be submitted
  bool resume = false;    // submit only the slices with runs not recorded
  bool allowPrograms = false;
};
int runBatchSlurm(const BatchSlurmOptions& o);

// scancel every job of OUT/slurm/jobs.json that still has tasks pending or
// running.
int runBatchCancel(const std::string& out);

// When OUT/slurm/jobs.json exists: each array task's state (squeue, then
// sacct, then what results.jsonl shows of its slice) and its missing runs.
// False when jobs.json could not be read.
bool printSlurmStatus(const std::string& out, const batch::Manifest& manifest,
                      const std::set<std::string>& recorded, std::ostream& os);

}  // namespace tasp::cli

#pragma once
// core/batch on a Slurm cluster (`tasp batch slurm`, docs/batch-format.md):
// the runs of a batch cut into slices, one slice per task of a Slurm job
// array, each task running `tasp batch run FILE --slice I/N` into the shared
// output folder. Nothing of Slurm is re-implemented: this file only writes
// the job script and the argument vectors for `sbatch`, `squeue`, `sacct`
// and `scancel`, reads what they print, and keeps the submitted jobs in
// OUT/slurm/jobs.json. Running those programs is the caller's (the CLI's).
#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace tasp::batch {

// Runs [first, first + count) of expandRuns.
struct Slice {
  std::size_t first = 0, count = 0;
};

// `runs` runs cut into `parts` contiguous slices whose sizes differ by at
// most one (the first ones the larger); parts is clamped to 1..runs (one
// empty slice when runs is 0). The same (runs, parts) always cuts the same.
std::vector<Slice> slices(std::size_t runs, std::size_t parts);

// "I/N" (0 <= I < N): the slice `--slice` names; nullopt when malformed.
std::optional<std::pair<std::size_t, std::size_t>> parseSliceSpec(const std::string& spec);

// A word for a POSIX shell: itself when it is only safe characters, else in
// single quotes ('\'' for a quote). Refused (nullopt) when it holds a
// newline or a NUL, which no job script line should carry.
std::optional<std::string> shellWord(const std::string& word);

struct SlurmScript {
  std::string tasp;       // the tasp executable the tasks run (absolute)
  std::string batchFile;  // the batch file (absolute)
  std::size_t slices = 1;
  int jobsPerTask = 1;         // -j of each task (its --cpus-per-task)
  bool allowPrograms = false;  // the batch file's wrapper was allowed here
};
// The job script: `exec tasp batch run FILE --resume --slice
// $SLURM_ARRAY_TASK_ID/N -j C`; "" with `error` set when a path cannot be
// put in a script line.
std::string slurmJobScript(const SlurmScript& s, std::string& error);

// sbatch's --array value: the task indices as ranges ("0-3,7"), with
// "%K" when limit > 0.
std::string arraySpec(const std::vector<std::size_t>& indices, int limit);

// Wall time a task may need, in whole minutes (sbatch --time): its slice's
// runs in waves of jobsPerTask, each up to the time limit plus the pool's
// grace and kill delays, plus a minute for starting.
long taskMinutes(std::size_t runsInSlice, int jobsPerTask, double timeLimit);

// One submission: a job array over some of the slices.
struct SlurmJob {
  std::string id;                    // the job id sbatch printed
  std::size_t slices = 0;            // N of --slice I/N
  std::vector<std::size_t> indices;  // the slices (array task ids) it runs
  std::string submitted;             // UTC, ISO 8601
  std::vector<std::string> sbatch;   // the argument vector it was submitted with
};
struct SlurmJobs {
  std::vector<SlurmJob> jobs;  // in submission order
  std::string error;           // why OUT/slurm/jobs.json could not be read
};
// An absent file is no jobs (no error).
SlurmJobs readSlurmJobs(const std::string& path);
std::string slurmJobsJson(const SlurmJobs& jobs);

// The state of one array task, from Slurm's own word for it.
enum class TaskState { Pending, Running, Completed, Failed, Cancelled, Unknown };
const char* toString(TaskState s);
// PENDING, RUNNING, COMPLETED, FAILED, CANCELLED, TIMEOUT, ... (squeue's %T
// or sacct's State, which may be followed by " by UID").
TaskState taskStateFromSlurm(const std::string& slurmState);

// The array tasks' Slurm states by task index, from the output of
// `squeue --noheader --array --states=all --jobs=ID --format=%K|%T` or of
// `sacct --noheader --parsable2 --allocations --jobs=ID --format=JobID,State`
// (lines "42_3|CANCELLED by 0"). Lines naming no single task (a pending
// array's "42_[0-3]" in sacct) are expanded when they are a range list.
std::map<std::size_t, std::string> parseSqueueStates(const std::string& text);
std::map<std::size_t, std::string> parseSacctStates(const std::string& text,
                                                    const std::string& jobId);

}  // namespace tasp::batch

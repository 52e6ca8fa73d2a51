#pragma once
// core/batch run records: what one run of a batch did, as one line of
// OUT/results.jsonl (schema tasp.batch-run/1, docs/batch-format.md), and the
// manifest OUT/runs.json listing every run the batch holds, so `tasp batch
// status` can say what is missing whoever wrote the results.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "tasp/batch/batch_file.hpp"

namespace tasp::batch {

// ok: solved (and verified, for projects); failed: ran to its end without
// a plan, or the plan failed the independent check; timeout: the time limit
// (its own, or killed by the pool); crash: ended by a signal; memory: the
// memory limit; bad-input: the project or PDDL could not be loaded.
enum class RunStatus { Ok, Failed, Timeout, Crash, Memory, BadInput };
const char* toString(RunStatus s);
std::optional<RunStatus> runStatusFromString(const std::string& s);

struct RunRecord {
  std::string id;
  std::string kind;     // "project" | "pddl"
  std::string project;  // the project file, or the problem file of a PDDL task
  std::string domain;   // PDDL tasks only
  std::string label;
  std::uint64_t seed = 0;
  std::vector<Setting> settings;
  RunStatus status = RunStatus::Failed;
  std::optional<int> exitCode;  // when it exited
  int signal = 0;               // the signal that ended it (0: none)
  long peakMemoryKb = 0;        // ru_maxrss of the run (and its children)
  double wallSeconds = 0;
  // tamp::Timings of the run (log.json), when it wrote them.
  std::optional<double> total, taskPlanning, refinement, explanation;
  std::optional<std::size_t> planLength;  // actions of the plan
  std::size_t taskPlans = 0, attempts = 0;
  std::vector<std::string> learned;  // learned facts, in order
  std::optional<bool> verified;      // the independent check (projects with a plan)
  std::string message;               // the last error line, for failures
};

// One line of results.jsonl (no newline).
std::string recordJson(const RunRecord& r);

struct ResultsFile {
  std::vector<RunRecord> records;   // in file order; for an id seen twice, the last one only
  std::vector<std::string> errors;  // "results.jsonl:7: ..." lines that could not be read
};
// An absent file is an empty result.
ResultsFile readResults(const std::string& path);

// The manifest: the runs of a batch with their inputs, as JSON.
std::string manifestJson(const BatchFile& file, const std::vector<Run>& runs);
struct Manifest {
  std::vector<RunRecord> runs;  // the inputs only (id, task, seed, settings)
  std::string error;            // why it could not be read
};
Manifest readManifest(const std::string& path);

// The results as a JSON array, or as CSV with a header row (one column per
// setting key seen).
std::string resultsJson(const std::vector<RunRecord>& records);
std::string resultsCsv(const std::vector<RunRecord>& records);

}  // namespace tasp::batch

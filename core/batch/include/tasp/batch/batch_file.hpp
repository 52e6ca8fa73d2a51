#pragma once
// core/batch batch files: many planner runs described once
// (docs/batch-format.md). A batch file names tasks (projects, or PDDL
// domain/problem pairs), seeds and a matrix of planner setting overrides;
// every combination is one run, each with an id that stays the same as long
// as the batch file does (what `tasp batch run --resume` matches on).
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "tasp/common/diagnostics.hpp"

namespace tasp::batch {

// One thing to plan: a project file, or a PDDL pair run as `tasp solve`.
struct Task {
  enum class Kind { Project, Pddl } kind = Kind::Project;
  std::string project;          // Project: the project file (absolute)
  std::string domain, problem;  // Pddl: the two files (absolute)
  std::string label;            // short name for run ids and tables ("panda-sussman")
  SourceRange where;            // the entry in the batch file
};

// One planner setting override: a key of project::plannerOptions() and
// its value as the project file writes it.
using Setting = std::pair<std::string, std::string>;

struct BatchFile {
  std::string path;    // the batch file
  std::string output;  // the output folder (absolute)
  std::vector<Task> tasks;
  std::vector<std::uint64_t> seeds;
  // The matrix: each key with its values, in file order. Every combination
  // of one value per key is one setting set (no keys: one empty set).
  std::vector<std::pair<std::string, std::vector<std::string>>> matrix;
  double timeLimit = 60;             // seconds per run (wall clock)
  double memoryLimitMb = 0;          // MiB per run (RLIMIT_AS); 0: tasp's own default
  bool keepPlans = false;            // keep each run's plan/log JSON under OUT/runs/<id>/
  std::vector<std::string> wrapper;  // program (and arguments) each run is started through
};

// Every combination of the matrix, in order (the last key varies fastest).
std::vector<std::vector<Setting>> settingSets(const BatchFile& file);

struct Run {
  std::string id;  // "003-panda-sussman-s7-m2": task, seed, setting set (1-based)
  std::size_t task = 0;
  std::uint64_t seed = 0;
  std::size_t settingSet = 0;
  std::vector<Setting> settings;
};

// Tasks x seeds x setting sets, in that nesting order.
std::vector<Run> expandRuns(const BatchFile& file);

// The names a Choice option accepts ("task_planners", "motion_planners"):
// core/batch does not see the planner registries, the caller does.
using ChoiceNames = std::function<std::vector<std::string>(const std::string& choicesOf)>;

struct LoadedBatch {
  std::optional<BatchFile> file;  // present when the file has no errors
  Diagnostics diagnostics;
};

// More runs than this in one batch file are refused (a typo such as
// `1..10000000` must not queue ten million processes).
inline constexpr std::size_t kMaxRuns = 1'000'000;

LoadedBatch loadBatchFile(const std::string& path, const ChoiceNames& choices);
LoadedBatch loadBatchFromString(const std::string& yamlText, const std::string& path,
                                const ChoiceNames& choices);

}  // namespace tasp::batch

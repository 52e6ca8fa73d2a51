#pragma once
// core/batch report series: the per-run figures behind the report's plots
// (`tasp batch report`, the studio's Batch panel), grouped by setting
// combination. Qt-free: widgets/report_plots draws them.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "tasp/batch/run_record.hpp"

namespace tasp::batch {

// The time a solved run took, as the report's table counts it: the
// planner's total when the run reported it, else its wall time.
double solveSeconds(const RunRecord& r);
// A setting combination as the report names it: "k=v k=v", or
// "(project's)" without overrides.
std::string settingsLabel(const std::vector<Setting>& settings);

struct SolvedRun {
  std::string project;                // the project file (or problem file)
  std::string label;                  // the task's label
  double seconds = 0;                 // solveSeconds
  std::optional<std::size_t> length;  // actions of the plan, when known
};

// The runs of one setting combination, over every task of the batch.
struct SettingSeries {
  std::string settings;  // settingsLabel
  std::size_t runs = 0;  // all runs (any status)
  std::vector<SolvedRun> solved;
};

// One series per setting combination, in the order of the first run id
// with it (as the report's rows).
std::vector<SettingSeries> seriesBySetting(const std::vector<RunRecord>& records);

// The fraction (0..1) of the series' runs solved within `seconds`: what a
// time limit of `seconds` would have solved. 0 for a series without runs.
double solvedWithin(const SettingSeries& s, double seconds);

}  // namespace tasp::batch

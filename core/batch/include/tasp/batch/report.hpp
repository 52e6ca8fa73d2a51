#pragma once
// core/batch report: a batch's results summarised per task and setting
// combination (`tasp batch report`): runs, solved, the time to solve
// (median, interquartile range, 90th percentile), plan length, refinement
// attempts and the facts learned.
#include <string>
#include <vector>

#include "tasp/batch/run_record.hpp"

namespace tasp::batch {

struct ReportRow {
  std::string label;     // the task's label
  std::string project;   // the project file (or problem file)
  std::string settings;  // "k=v k=v", or "(project's)" without overrides
  std::size_t runs = 0, solved = 0;
  // Over the solved runs (0 when none): the planner's total time when the
  // run reported it, else its wall time.
  double median = 0, iqr = 0, p90 = 0;
  double medianLength = 0;    // plan length, over the solved runs
  double medianAttempts = 0;  // refinement attempts, over all runs
  // Each learned fact with the number of runs that learned it, in order of
  // first appearance: "(blocks a b) x3".
  std::vector<std::pair<std::string, std::size_t>> learned;
};

// Rows in the order of the runs' ids (task, then the setting combination).
std::vector<ReportRow> reportRows(const std::vector<RunRecord>& records);

// The q-quantile (0..1) of `values` by linear interpolation between the
// order statistics (position q (n - 1), as R's default type 7); 0 when empty.
double quantile(std::vector<double> values, double q);

// The rows as a fixed-width text table (one header line, one line a row).
std::string reportText(const std::vector<ReportRow>& rows);
// A picture the HTML page shows below the table: `file` as the page
// refers to it (relative to the page), `caption` under it.
struct ReportFigure {
  std::string file, caption;
};
// An HTML page holding the same table (and the status counts), then the
// figures in order. It refers to the figures' files and embeds nothing.
std::string reportHtml(const std::vector<ReportRow>& rows, const std::vector<RunRecord>& records,
                       const std::string& title, const std::vector<ReportFigure>& figures = {});

}  // namespace tasp::batch

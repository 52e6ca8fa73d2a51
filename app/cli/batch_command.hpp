#pragma once
// `tasp batch run|status|collect`: many planner runs from one batch file
// (docs/batch-format.md), on the local pool of processes (core/batch).
#include <string>

#include "tasp/common/budget.hpp"

namespace tasp::cli {

struct BatchRunOptions {
  std::string file;
  int jobs = 0;  // 0: the number of cores
  bool resume = false;
  bool keepPlans = false;
  bool allowPrograms = false;  // run the batch file's wrapper without the trust file
};
int runBatchRun(const BatchRunOptions& o, const StopToken& stop);
int runBatchStatus(const std::string& out);
int runBatchCollect(const std::string& out, const std::string& format);
struct BatchReportOptions {
  std::string out;    // the batch's output folder
  std::string html;   // the page to write ("" for none)
  std::string plots;  // the plots' folder ("": next to the page, if any)
  bool noPlots = false;
};
// The table per task x setting combination on stdout; with `html`, also
// that page, with the plots (PNG and SVG) next to it or in `plots`.
int runBatchReport(const BatchReportOptions& o);

}  // namespace tasp::cli

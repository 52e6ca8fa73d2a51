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
// The table per task x setting combination on stdout; with `html`, also
// that page.
int runBatchReport(const std::string& out, const std::string& html);

}  // namespace tasp::cli

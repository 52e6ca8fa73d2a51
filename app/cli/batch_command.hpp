#pragma once
// `tasp batch run|status|collect|report`: many planner runs from one batch
// file (docs/batch-format.md), on the local pool of processes (core/batch);
// `tasp batch slurm|cancel` (batch_slurm_command.hpp) runs the same runner
// in the tasks of a Slurm job array.
#include <string>
#include <vector>

#include "tasp/common/budget.hpp"

namespace tasp::cli {

struct BatchRunOptions {
  std::string file;
  int jobs = 0;  // 0: the number of cores
  bool resume = false;
  bool keepPlans = false;
  bool allowPrograms = false;  // run the batch file's wrapper without the trust file
  std::string slice;           // "I/N": only slice I of N (batch::slices); "" all
};
int runBatchRun(const BatchRunOptions& o, const StopToken& stop);
// kSuccess when the batch file starts no wrapper program, or the user
// allowed it (`allowPrograms`, or its command line in the trust file);
// else says why on stderr and returns kNotTrusted.
int checkWrapperAllowed(const std::string& batchPath, const std::vector<std::string>& wrapper,
                        bool allowPrograms);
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

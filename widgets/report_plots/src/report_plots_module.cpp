// The plots as a module `tasp` loads (dlopen) when `tasp batch report`
// draws: `tasp` itself links no Qt, so every other command starts without
// Qt's ~45 libraries (tens of ms per start, and address space: linked,
// a batch run with memory_limit: 100 failed to load them).
#include "tasp/report_plots/report_plots.hpp"

extern "C" __attribute__((visibility("default"))) tasp::report_plots::WriteReportPlots
tasp_report_plots_entry() {
  return &tasp::report_plots::writeReportPlots;
}

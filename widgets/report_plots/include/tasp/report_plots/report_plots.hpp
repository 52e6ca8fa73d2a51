#pragma once
// The report's plots as files, for `tasp batch report` (app/cli). Qt-free
// on purpose: the CLI includes this header only and loads the plots as a
// module (it links no Qt), and Qt starts only when writeReportPlots runs (a QApplication on the
// `offscreen` platform when QT_QPA_PLATFORM names none), so every other command runs without it.
#include <string>
#include <vector>

#include "tasp/batch/run_record.hpp"

namespace tasp::report_plots {

struct PlotFile {
  std::string png, svg;  // file names inside the folder
  std::string caption;
};

struct PlotFiles {
  std::vector<PlotFile> files;  // in the order the page shows them
  std::string error;            // why not all were written ("" when they were)
};

// Writes the three charts of report_charts.hpp into `folder` (created when
// missing) as `<stem>-times`, `<stem>-success` and `<stem>-length`, each
// .png and .svg, at width x height pixels.
PlotFiles writeReportPlots(const std::vector<batch::RunRecord>& records, const std::string& folder,
                           const std::string& stem, int width = 900, int height = 600);

// `tasp` reaches writeReportPlots through the module tasp-report-plots.so
// (src/report_plots_module.cpp): dlsym(kReportPlotsEntry) is a function
// returning this pointer.
using WriteReportPlots = PlotFiles (*)(const std::vector<batch::RunRecord>&, const std::string&,
                                       const std::string&, int, int);
inline constexpr const char* kReportPlotsEntry = "tasp_report_plots_entry";

}  // namespace tasp::report_plots

#pragma once
// The report's plots as files, for `tasp batch report` (app/cli). Qt-free
// on purpose: the CLI includes this header only, and Qt starts only when
// writeReportPlots runs (a QApplication on the `offscreen` platform when
// QT_QPA_PLATFORM names none), so every other command runs without it.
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

}  // namespace tasp::report_plots

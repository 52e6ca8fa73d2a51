// See report_plots.hpp.
#include "tasp/report_plots/report_plots.hpp"

#include <QApplication>
#include <QChart>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <memory>
#include <system_error>

#include "tasp/report_plots/chart_image.hpp"
#include "tasp/report_plots/report_charts.hpp"

namespace tasp::report_plots {
namespace {

// The QApplication charts need, made for this call when the program has
// none. The headless CLI has no display: the `offscreen` platform draws
// without one; a platform the user names is kept where it can start.
std::unique_ptr<QApplication> ensureApplication(std::string& error) {
  if (QCoreApplication::instance()) {
    if (!qobject_cast<QApplication*>(QCoreApplication::instance()))
      error = "the report's plots need a QApplication, and this program made another kind";
    return nullptr;
  }
  // Also when the named platform needs a display there is not (a batch
  // job's environment inherited from a desktop session): Qt would abort.
  const QByteArray platform = qgetenv("QT_QPA_PLATFORM");
  if (platform.isEmpty() ||
      (platform.startsWith("xcb") && qEnvironmentVariableIsEmpty("DISPLAY")) ||
      (platform.startsWith("wayland") && qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY")))
    qputenv("QT_QPA_PLATFORM", "offscreen");
  static int argc = 1;
  static char name[] = "tasp";
  static char* argv[] = {name, nullptr};
  return std::make_unique<QApplication>(argc, argv);
}

// Qt's messages while the plots are drawn, less the one the offscreen
// platform prints on every start where XDG_RUNTIME_DIR is unset (usual for
// batch jobs): nothing is wrong then, and a report must not look as if it
// failed.
void quietStartMessages(QtMsgType type, const QMessageLogContext& context, const QString& text) {
  if (type == QtWarningMsg && text.startsWith("QStandardPaths: ")) return;
  std::fputs(qPrintable(qFormatLogMessage(type, context, text) + '\n'), stderr);
}

// Puts the previous handler back when the plots are done.
struct MessageFilter {
  QtMessageHandler previous = qInstallMessageHandler(quietStartMessages);
  ~MessageFilter() { qInstallMessageHandler(previous); }
};

}  // namespace

PlotFiles writeReportPlots(const std::vector<batch::RunRecord>& records, const std::string& folder,
                           const std::string& stem, int width, int height) {
  PlotFiles out;
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if (ec) {
    out.error = folder + ": cannot create the plots' folder: " + ec.message();
    return out;
  }
  const MessageFilter filter;
  const auto app = ensureApplication(out.error);
  if (!out.error.empty()) return out;
  struct Plot {
    const char* suffix;
    const char* caption;
    std::function<std::unique_ptr<QChart>(const std::vector<batch::RunRecord>&)> make;
  };
  const Plot plots[] = {
      {"times",
       "Time to solve per task and setting: box from the first to the third quartile, "
       "line at the median, whiskers to the fastest and the slowest solved run (tasks "
       "without a solved run are left out)",
       makeTimeDistributionChart},
      {"success", "Share of each setting's runs (every status) solved within a time limit",
       makeSuccessRateChart},
      {"length", "Time to solve against plan length, one point per solved run",
       makeTimeAgainstLengthChart},
  };
  const QSize size(width, height);
  for (const Plot& p : plots) {
    const std::unique_ptr<QChart> chart = p.make(records);
    PlotFile f{stem + "-" + p.suffix + ".png", stem + "-" + p.suffix + ".svg", p.caption};
    const std::filesystem::path dir(folder);
    if (std::string why = renderPng(*chart, size, (dir / f.png).string()); !why.empty()) {
      out.error = why;
      return out;
    }
    if (std::string why = renderSvg(*chart, size, (dir / f.svg).string()); !why.empty()) {
      out.error = why;
      return out;
    }
    out.files.push_back(std::move(f));
  }
  return out;
}

}  // namespace tasp::report_plots

// The batch report's plots (issue 19): `tasp batch report --html` on the
// fixed results of tests/data/batch/fixed (figures worked out by hand in
// its README) writes three PNG and SVG pictures next to the page, without a
// display, and each picture shows what its data says: the pixels where the
// chart puts a setting's boxes, steps and points have that setting's colour.
// The positions come from the charts of widgets/report_plots laid out at
// the same size here; the colours are read from the files `tasp` wrote.
#include <gtest/gtest.h>

#include <QAbstractAxis>
#include <QApplication>
#include <QBoxPlotSeries>
#include <QBoxSet>
#include <QChart>
#include <QImage>
#include <QLineSeries>
#include <QScatterSeries>
#include <cmath>
#include <map>
#include <set>

#include "bounded_run.hpp"
#include "cli_run.hpp"
#include "tasp/batch/report.hpp"
#include "tasp/batch/report_series.hpp"
#include "tasp/batch/run_record.hpp"
#include "tasp/report_plots/chart_image.hpp"
#include "tasp/report_plots/report_charts.hpp"

namespace tasp::test {
namespace {

const fs::path kFixed = kData / "batch" / "fixed";
const QSize kSize(900, 600);  // the size `tasp batch report` draws at

fs::path freshDir(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("tasp-report-" + std::to_string(::getpid()) + "-" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// `tasp` as a batch job on a machine without a display runs it.
BoundedRun tasp(const std::vector<std::string>& args,
                std::vector<std::pair<std::string, std::string>> env = {{"DISPLAY", ""},
                                                                        {"QT_QPA_PLATFORM", ""}}) {
  RunOptions o;
  o.env = std::move(env);
  o.killAfter = 120;
  return runProgram(kTasp, args, o);
}

std::vector<batch::RunRecord> fixedRecords() {
  return batch::readResults((kFixed / "results.jsonl").string()).records;
}

int distance(QRgb a, QRgb b) {
  return std::abs(qRed(a) - qRed(b)) + std::abs(qGreen(a) - qGreen(b)) +
         std::abs(qBlue(a) - qBlue(b));
}

// Whether a pixel within `radius` of `at` has (nearly, for antialiased
// edges) the colour `c`.
bool colourNear(const QImage& image, QPointF at, QColor c, int radius = 2) {
  for (int dy = -radius; dy <= radius; ++dy)
    for (int dx = -radius; dx <= radius; ++dx) {
      const QPoint p(static_cast<int>(std::lround(at.x())) + dx,
                     static_cast<int>(std::lround(at.y())) + dy);
      if (image.rect().contains(p) && distance(image.pixel(p), c.rgb()) <= 40) return true;
    }
  return false;
}

std::size_t pixelsOf(const QImage& image, QColor c) {
  std::size_t n = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x)
      if (distance(image.pixel(x, y), c.rgb()) <= 6) ++n;
  return n;
}

// The report of the fixed results, its page and its pictures, written once.
class FixedReport : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir = new fs::path(freshDir("fixed"));
    run = new BoundedRun(
        tasp({"batch", "report", kFixed.string(), "--html", (*dir / "r.html").string()}));
  }
  static void TearDownTestSuite() {
    delete run;
    delete dir;
  }
  static QImage picture(const std::string& name) {
    return QImage(QString::fromStdString((*dir / name).string()));
  }
  static fs::path* dir;
  static BoundedRun* run;
};
fs::path* FixedReport::dir = nullptr;
BoundedRun* FixedReport::run = nullptr;

TEST_F(FixedReport, WritesThePageAndPicturesWithoutADisplay) {
  ASSERT_EQ(run->code, 0) << run->err;
  EXPECT_EQ(run->err, "") << "nothing to warn about: no display is needed";
  EXPECT_EQ(run->out, slurp(kFixed / "report.txt"));
  const std::string page = slurp(*dir / "r.html");
  // The page's table is the stored one (its figures: the README).
  const auto from = page.find("<table>"), to = page.find("</table>");
  ASSERT_NE(from, std::string::npos);
  ASSERT_NE(to, std::string::npos);
  EXPECT_EQ(page.substr(from, to + 8 - from) + "\n", slurp(kFixed / "report-table.html"));
  // Three pictures, referred to relative to the page, each PNG and SVG.
  std::vector<std::string> images;
  for (auto at = page.find("<img src=\""); at != std::string::npos;
       at = page.find("<img src=\"", at + 1)) {
    const auto start = at + 10;
    images.push_back(page.substr(start, page.find('"', start) - start));
  }
  EXPECT_EQ(images, (std::vector<std::string>{"r-times.png", "r-success.png", "r-length.png"}));
  for (const auto& png : images) {
    const QImage image = picture(png);
    ASSERT_FALSE(image.isNull()) << png;
    EXPECT_EQ(image.size(), kSize) << png;
    std::set<QRgb> colours;
    std::size_t ink = 0;  // pixels that are not the white background
    for (int y = 0; y < image.height(); ++y)
      for (int x = 0; x < image.width(); ++x) {
        colours.insert(image.pixel(x, y));
        if (distance(image.pixel(x, y), qRgb(255, 255, 255)) > 30) ++ink;
      }
    EXPECT_GT(colours.size(), 20u) << png << ": text, axes and series in several colours";
    EXPECT_GT(ink, 2000u) << png << " is (nearly) blank";
    const std::string svg = png.substr(0, png.size() - 4) + ".svg";
    const std::string svgText = slurp(*dir / svg);
    EXPECT_NE(svgText.find("<svg"), std::string::npos) << svg;
    EXPECT_NE(svgText.find("<path"), std::string::npos) << svg << " draws nothing";
  }
}

// The box plot: a box from the first to the third quartile in the
// setting's colour, as tall as the quartiles are apart (alpha, gbfs: 1.75
// to 3.25 s; bfws: 0.75 to 1.25 s).
TEST_F(FixedReport, BoxesSpanTheQuartilesInTheirSettingsColour) {
  ASSERT_EQ(run->code, 0) << run->err;
  const QImage file = picture("r-times.png");
  const auto chart = report_plots::makeTimeDistributionChart(fixedRecords());
  report_plots::renderImage(*chart, kSize);  // lays it out as `tasp` did
  const auto series = chart->series();
  ASSERT_EQ(series.size(), 3) << "one series per setting combination";
  struct Box {
    int series;
    double q1, median, q3;
  };
  for (const Box& b : {Box{0, 1.75, 2.5, 3.25}, Box{1, 0.75, 1.0, 1.25}}) {
    auto* boxes = qobject_cast<QBoxPlotSeries*>(series[b.series]);
    ASSERT_NE(boxes, nullptr);
    QBoxSet* alpha = boxes->boxSets().at(0);
    EXPECT_DOUBLE_EQ(alpha->at(QBoxSet::LowerQuartile), b.q1);
    EXPECT_DOUBLE_EQ(alpha->at(QBoxSet::Median), b.median);
    EXPECT_DOUBLE_EQ(alpha->at(QBoxSet::UpperQuartile), b.q3);
    const double height = chart->mapToPosition(QPointF(0, b.q1), boxes).y() -
                          chart->mapToPosition(QPointF(0, b.q3), boxes).y();
    ASSERT_GT(height, 20) << "the quartiles are apart on the axis";
    // At least 10 pixels wide, the box's inside (a quarter of the height
    // for its lines) is the series' fill.
    EXPECT_GT(pixelsOf(file, boxes->brush().color()), static_cast<std::size_t>(10 * height * 0.75))
        << boxes->name().toStdString();
  }
  EXPECT_NE(qobject_cast<QBoxPlotSeries*>(series[0])->brush().color(),
            qobject_cast<QBoxPlotSeries*>(series[1])->brush().color());
}

// Solved within a time limit: at the longest limit each setting's line
// stands at its share of solved runs (README: gbfs 4 of 4, bfws 2 of 3, the
// project's own settings 1 of 3: p01 1 of 2, gamma 0 of 1), and before its
// fastest solved run at 0.
TEST_F(FixedReport, SolvedSharesEndAtEachSettingsFraction) {
  ASSERT_EQ(run->code, 0) << run->err;
  const QImage file = picture("r-success.png");
  const auto chart = report_plots::makeSuccessRateChart(fixedRecords());
  report_plots::renderImage(*chart, kSize);
  const auto series = chart->series();
  ASSERT_EQ(series.size(), 3);
  const double end = chart->axes(Qt::Horizontal).at(0)->property("max").toDouble();
  const double share[] = {100.0, 100.0 * 2 / 3, 100.0 / 3};
  for (int i = 0; i < 3; ++i) {
    auto* line = qobject_cast<QLineSeries*>(series[i]);
    ASSERT_NE(line, nullptr);
    const QColor c = line->pen().color();
    const QPointF last = chart->mapToPosition(QPointF(end * 0.98, share[i]), line);
    EXPECT_TRUE(colourNear(file, last, c))
        << line->name().toStdString() << " ends at " << share[i] << "%";
    for (int j = 0; j < 3; ++j)
      if (j != i) {
        const QPointF other = chart->mapToPosition(QPointF(end * 0.98, share[j]), line);
        EXPECT_FALSE(colourNear(file, other, c))
            << line->name().toStdString() << " is not at " << share[j] << "%";
      }
    // Just before the setting's fastest solved run (README: 1, 0.5 and
    // 0.25 s) the line is at 0, and the lines drawn later are above it there.
    const double fastest[] = {1.0, 0.5, 0.25};
    EXPECT_TRUE(colourNear(file, chart->mapToPosition(QPointF(fastest[i] - 0.05, 0), line), c))
        << line->name().toStdString();
  }
}

// Time against plan length: a point in the setting's colour at every
// solved run's (length, time), none of the unsolved.
TEST_F(FixedReport, PointsSitAtEachSolvedRunsLengthAndTime) {
  ASSERT_EQ(run->code, 0) << run->err;
  const QImage file = picture("r-length.png");
  const auto records = fixedRecords();
  const auto chart = report_plots::makeTimeAgainstLengthChart(records);
  report_plots::renderImage(*chart, kSize);
  const auto series = chart->series();
  const auto bySetting = batch::seriesBySetting(records);
  ASSERT_EQ(series.size(), static_cast<int>(bySetting.size()));
  std::size_t points = 0;
  for (int i = 0; i < series.size(); ++i) {
    auto* scatter = qobject_cast<QScatterSeries*>(series[i]);
    ASSERT_NE(scatter, nullptr);
    for (const auto& r : bySetting[static_cast<std::size_t>(i)].solved) {
      ASSERT_TRUE(r.length);
      const QPointF at =
          chart->mapToPosition(QPointF(static_cast<double>(*r.length), r.seconds), scatter);
      EXPECT_TRUE(colourNear(file, at, scatter->color(), 1))
          << scatter->name().toStdString() << " at length " << *r.length << ", " << r.seconds
          << " s";
      ++points;
    }
  }
  EXPECT_EQ(points, 7u) << "the solved runs: alpha 4 + 2, p01 1";
}

// The series behind the plots, by setting combination (README figures).
TEST(ReportSeries, FixedResultsBySetting) {
  const auto s = batch::seriesBySetting(fixedRecords());
  ASSERT_EQ(s.size(), 3u);
  EXPECT_EQ(s[0].settings, "task_planner=gbfs");
  EXPECT_EQ(s[1].settings, "task_planner=bfws");
  EXPECT_EQ(s[2].settings, "(project's)");
  EXPECT_EQ(s[0].runs, 4u);
  EXPECT_EQ(s[1].runs, 3u);
  EXPECT_EQ(s[2].runs, 3u) << "p01's two runs and gamma's one";
  // gbfs solved in 1, 2, 3 and 4 s: a limit of 2.5 s solves two of four.
  EXPECT_DOUBLE_EQ(batch::solvedWithin(s[0], 2.5), 0.5);
  EXPECT_DOUBLE_EQ(batch::solvedWithin(s[0], 0.99), 0.0);
  EXPECT_DOUBLE_EQ(batch::solvedWithin(s[0], 4.0), 1.0) << "within: the limit itself counts";
  EXPECT_DOUBLE_EQ(batch::solvedWithin(s[2], 100), 1.0 / 3) << "the wall time of p01, 0.25 s";
  EXPECT_DOUBLE_EQ(batch::solvedWithin(s[2], 0.2), 0.0);
}

// Qt starts only in `tasp batch report`: with a platform that cannot start
// here (xcb without a display), every other command runs as before, and the
// report falls back to drawing offscreen.
TEST(ReportPlots, OtherCommandsNeverStartQt) {
  const std::vector<std::pair<std::string, std::string>> broken{{"DISPLAY", ""},
                                                                {"WAYLAND_DISPLAY", ""},
                                                                {"QT_QPA_PLATFORM", "xcb"},
                                                                {"QT_DEBUG_PLUGINS", "1"}};
  const auto help = tasp({"--help"}, broken);
  EXPECT_EQ(help.code, 0) << help.err;
  EXPECT_EQ(help.err, "") << "no Qt plugin was looked for";
  const fs::path blocks = kData / "ipc" / "blocks";
  const auto check = tasp({"check", (blocks / "domain.pddl").string()}, broken);
  EXPECT_EQ(check.code, 0) << check.err;
  EXPECT_EQ(check.err.find("qt"), std::string::npos) << check.err;
  const auto table = tasp({"batch", "report", kFixed.string()}, broken);
  EXPECT_EQ(table.code, 0) << table.err;
  EXPECT_EQ(table.err, "") << "no plots asked for: no Qt";
  const fs::path d = freshDir("xcb");
  const auto page =
      tasp({"batch", "report", kFixed.string(), "--html", (d / "p.html").string()}, broken);
  EXPECT_EQ(page.code, 0) << page.err;
  EXPECT_EQ(QImage(QString::fromStdString((d / "p-times.png").string())).size(), kSize);
}

// --plots DIR puts the pictures elsewhere and the page refers to them
// there; --no-plots writes none.
TEST(ReportPlots, PlotsFolderAndNoPlots) {
  const fs::path d = freshDir("folders");
  const auto r = tasp({"batch", "report", kFixed.string(), "--html",
                       (d / "page" / "r.html").string(), "--plots", (d / "pictures").string()});
  fs::create_directories(d / "page");
  const auto again = tasp({"batch", "report", kFixed.string(), "--html",
                           (d / "page" / "r.html").string(), "--plots", (d / "pictures").string()});
  ASSERT_EQ(again.code, 0) << again.err;
  EXPECT_EQ(r.code, 41) << "the page's folder did not exist the first time";
  const std::string page = slurp(d / "page" / "r.html");
  EXPECT_NE(page.find("<img src=\"../pictures/r-times.png\""), std::string::npos) << page;
  EXPECT_TRUE(fs::exists(d / "pictures" / "r-length.svg"));
  EXPECT_FALSE(fs::exists(d / "page" / "r-times.png"));

  const auto none =
      tasp({"batch", "report", kFixed.string(), "--html", (d / "n.html").string(), "--no-plots"});
  ASSERT_EQ(none.code, 0) << none.err;
  EXPECT_EQ(slurp(d / "n.html").find("<img"), std::string::npos);
  EXPECT_FALSE(fs::exists(d / "n-times.png"));
  const auto both = tasp({"batch", "report", kFixed.string(), "--plots", d.string(), "--no-plots"});
  EXPECT_EQ(both.code, 30) << "--plots and --no-plots exclude each other";
}

}  // namespace
}  // namespace tasp::test

// The charts are QGraphicsWidgets: a QApplication, offscreen as in `tasp`.
int main(int argc, char** argv) {
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
  QApplication app(argc, argv);
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}

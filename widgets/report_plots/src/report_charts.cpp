// See report_charts.hpp.
#include "tasp/report_plots/report_charts.hpp"

#include <QBarCategoryAxis>
#include <QBoxPlotSeries>
#include <QBoxSet>
#include <QChart>
#include <QLegend>
#include <QLineSeries>
#include <QPen>
#include <QScatterSeries>
#include <QValueAxis>
#include <algorithm>
#include <map>

#include "tasp/batch/report.hpp"
#include "tasp/batch/report_series.hpp"

namespace tasp::report_plots {
namespace {

using batch::SettingSeries;

// Okabe and Ito's colour-blind-safe palette, by setting combination (the
// order of the report's rows), the same in every chart.
QColor settingColour(std::size_t i) {
  static const QColor palette[] = {QColor(0, 114, 178),   QColor(230, 159, 0),  QColor(0, 158, 115),
                                   QColor(204, 121, 167), QColor(86, 180, 233), QColor(213, 94, 0),
                                   QColor(240, 228, 66),  QColor(0, 0, 0)};
  return palette[i % std::size(palette)];
}

std::unique_ptr<QChart> newChart(const QString& title) {
  auto chart = std::make_unique<QChart>();
  chart->setTitle(title);
  QFont f = chart->titleFont();
  f.setPointSizeF(f.pointSizeF() * 1.3);
  f.setBold(true);
  chart->setTitleFont(f);
  chart->setAnimationOptions(QChart::NoAnimation);
  chart->legend()->setVisible(true);
  chart->legend()->setAlignment(Qt::AlignBottom);
  return chart;
}

QValueAxis* valueAxis(QChart& chart, const QString& title, double lo, double hi,
                      Qt::Alignment where) {
  auto* axis = new QValueAxis;
  axis->setTitleText(title);
  axis->setRange(lo, hi);
  axis->applyNiceNumbers();
  chart.addAxis(axis, where);
  return axis;
}

// The upper end of a time axis: a little above the longest solved run (1 s
// when nothing was solved, so the axis still reads).
double timeAxisEnd(const std::vector<SettingSeries>& series) {
  double hi = 0;
  for (const auto& s : series)
    for (const auto& r : s.solved) hi = std::max(hi, r.seconds);
  return hi > 0 ? hi * 1.05 : 1.0;
}

QString noneSolvedNote(const std::vector<SettingSeries>& series) {
  for (const auto& s : series)
    if (!s.solved.empty()) return "";
  return " (no run solved)";
}

}  // namespace

std::unique_ptr<QChart> makeTimeDistributionChart(const std::vector<batch::RunRecord>& records) {
  const auto series = batch::seriesBySetting(records);
  auto chart = newChart("Time to solve per task and setting" + noneSolvedNote(series));
  // The tasks with a solved run, in order of appearance.
  std::vector<std::string> tasks;
  std::map<std::string, QString> taskLabel;
  for (const auto& s : series)
    for (const auto& r : s.solved)
      if (std::find(tasks.begin(), tasks.end(), r.project) == tasks.end()) {
        tasks.push_back(r.project);
        taskLabel[r.project] = QString::fromStdString(r.label);
      }
  QStringList categories;
  for (const auto& t : tasks) categories << taskLabel[t];
  auto* x = new QBarCategoryAxis;
  x->setTitleText("task");
  x->append(categories);
  // Upright names would overlap; slanted ones reach past the axis at its
  // ends, where Qt leaves them out.
  if (categories.size() > 6) x->setLabelsAngle(-90);
  // Whole task names: a turned label has the room below the axis.
  x->setTruncateLabels(false);
  chart->addAxis(x, Qt::AlignBottom);
  QValueAxis* y = valueAxis(*chart, "time to solve (s)", 0, timeAxisEnd(series), Qt::AlignLeft);

  for (std::size_t i = 0; i < series.size(); ++i) {
    auto* boxes = new QBoxPlotSeries;
    boxes->setName(QString::fromStdString(series[i].settings));
    boxes->setBrush(settingColour(i).lighter(130));
    boxes->setPen(QPen(settingColour(i).darker(130), 1.5));
    for (const auto& t : tasks) {
      std::vector<double> times;
      for (const auto& r : series[i].solved)
        if (r.project == t) times.push_back(r.seconds);
      auto* set = new QBoxSet(taskLabel[t]);
      if (times.empty()) {
        // No solved run of this task with this setting: a box holds its
        // place among the settings but draws nothing (transparent: the
        // series' own pen would stand in for Qt::NoPen).
        set->setPen(QPen(Qt::transparent));
        set->setBrush(QBrush(Qt::transparent));
      } else {
        set->setValue(QBoxSet::LowerExtreme, *std::min_element(times.begin(), times.end()));
        set->setValue(QBoxSet::LowerQuartile, batch::quantile(times, 0.25));
        set->setValue(QBoxSet::Median, batch::quantile(times, 0.5));
        set->setValue(QBoxSet::UpperQuartile, batch::quantile(times, 0.75));
        set->setValue(QBoxSet::UpperExtreme, *std::max_element(times.begin(), times.end()));
      }
      boxes->append(set);
    }
    chart->addSeries(boxes);
    boxes->attachAxis(x);
    boxes->attachAxis(y);
  }
  return chart;
}

std::unique_ptr<QChart> makeSuccessRateChart(const std::vector<batch::RunRecord>& records) {
  const auto series = batch::seriesBySetting(records);
  auto chart = newChart("Runs solved within a time limit" + noneSolvedNote(series));
  const double end = timeAxisEnd(series);
  QValueAxis* x = valueAxis(*chart, "time limit (s)", 0, end, Qt::AlignBottom);
  QValueAxis* y = valueAxis(*chart, "solved (% of runs)", 0, 100, Qt::AlignLeft);
  y->setLabelFormat("%.0f");
  for (std::size_t i = 0; i < series.size(); ++i) {
    const SettingSeries& s = series[i];
    auto* line = new QLineSeries;
    line->setName(QString::fromStdString(s.settings));
    line->setPen(QPen(settingColour(i), 2.5));
    // A step at every solved run's time: the share is constant between.
    std::vector<double> times;
    for (const auto& r : s.solved) times.push_back(r.seconds);
    std::sort(times.begin(), times.end());
    double share = 0;
    line->append(0, 0);
    for (double t : times) {
      line->append(t, share);
      share = 100.0 * batch::solvedWithin(s, t);
      line->append(t, share);
    }
    line->append(x->max(), share);
    chart->addSeries(line);
    line->attachAxis(x);
    line->attachAxis(y);
  }
  return chart;
}

std::unique_ptr<QChart> makeTimeAgainstLengthChart(const std::vector<batch::RunRecord>& records) {
  const auto series = batch::seriesBySetting(records);
  auto chart = newChart("Time to solve against plan length" + noneSolvedNote(series));
  std::size_t longest = 0;
  for (const auto& s : series)
    for (const auto& r : s.solved)
      if (r.length) longest = std::max(longest, *r.length);
  QValueAxis* x = valueAxis(*chart, "plan length (actions)", 0, static_cast<double>(longest) + 1,
                            Qt::AlignBottom);
  x->setLabelFormat("%d");
  QValueAxis* y = valueAxis(*chart, "time to solve (s)", 0, timeAxisEnd(series), Qt::AlignLeft);
  for (std::size_t i = 0; i < series.size(); ++i) {
    auto* points = new QScatterSeries;
    points->setName(QString::fromStdString(series[i].settings));
    points->setColor(settingColour(i));
    points->setBorderColor(settingColour(i).darker(150));
    points->setMarkerSize(11);
    // Alternate shapes so that settings differ without colour too.
    points->setMarkerShape(i % 2 ? QScatterSeries::MarkerShapeRectangle
                                 : QScatterSeries::MarkerShapeCircle);
    for (const auto& r : series[i].solved)
      if (r.length) points->append(static_cast<double>(*r.length), r.seconds);
    chart->addSeries(points);
    points->attachAxis(x);
    points->attachAxis(y);
  }
  return chart;
}

}  // namespace tasp::report_plots

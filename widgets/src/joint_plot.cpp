// See joint_plot.hpp.
#include "tasp/widgets/joint_plot.hpp"

#include <QChart>
#include <QChartView>
#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineSeries>
#include <QVBoxLayout>
#include <QValueAxis>
#include <algorithm>

#include "tasp/tamp/tamp.hpp"
#include "tasp/widgets/timeline.hpp"

namespace tasp::widgets {

namespace {

// Appends a point. A segment's first point (`rests`) first holds the curve's
// last value up to `t`: the lane did not move since its previous segment.
// Within a segment the value moves linearly between waypoints, as playback
// (tamp::worldAt) interpolates it, so no hold is added there.
void append(JointPlot::Curve& curve, double t, double value, bool rests = true) {
  if (rests && !curve.points.empty() && curve.points.back().x() < t)
    curve.points.emplace_back(t, curve.points.back().y());
  curve.points.emplace_back(t, value);
}

JointPlot::Curve& curveFor(std::vector<JointPlot::Curve>& curves, const QString& variable) {
  for (auto& c : curves)
    if (c.variable == variable) return c;
  curves.push_back({variable, {}});
  return curves.back();
}

}  // namespace

JointPlot::JointPlot(QWidget* parent) : QWidget(parent) {
  setObjectName("jointPlot");
  laneBox_ = new QComboBox(this);
  laneBox_->setToolTip(tr("The lane plotted (click a lane's name on the timeline to choose it)"));
  chart_ = new QChart;
  chart_->legend()->setAlignment(Qt::AlignRight);
  chart_->setMargins(QMargins(2, 2, 2, 2));
  axisX_ = new QValueAxis(chart_);
  axisX_->setTitleText(tr("time (s)"));
  axisY_ = new QValueAxis(chart_);
  axisY_->setTitleText(tr("value (m, rad)"));
  chart_->addAxis(axisX_, Qt::AlignBottom);
  chart_->addAxis(axisY_, Qt::AlignLeft);
  view_ = new QChartView(chart_, this);
  view_->setRenderHint(QPainter::Antialiasing);
  view_->setMinimumHeight(140);
  auto* top = new QHBoxLayout;
  top->addWidget(new QLabel(tr("Plot:"), this));
  top->addWidget(laneBox_, 1);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addLayout(top);
  layout->addWidget(view_, 1);
  connect(laneBox_, &QComboBox::currentTextChanged, this, [this](const QString& lane) {
    rebuild();
    Q_EMIT laneChanged(lane);
  });
  rebuild();
}

JointPlot::~JointPlot() = default;

void JointPlot::setPlan(std::shared_ptr<const tamp::RefinedPlan> plan) {
  plan_ = std::move(plan);
  const QString previous = laneBox_->currentText();
  QStringList lanes;
  if (plan_)
    for (const auto& a : plan_->actions)
      for (const auto& s : a.segments) {
        const QString l = timelineLane(*plan_, s);
        if (!lanes.contains(l)) lanes << l;
        for (const auto& f : s.furniture) {
          const QString fl =
              QString::fromStdString(plan_->scene->robots[static_cast<std::size_t>(f.robot)].name);
          if (!lanes.contains(fl)) lanes << fl;
        }
      }
  {
    const QSignalBlocker block(laneBox_);
    laneBox_->clear();
    laneBox_->addItems(lanes);
    if (lanes.contains(previous)) laneBox_->setCurrentText(previous);
  }
  rebuild();
}

QStringList JointPlot::lanes() const {
  QStringList l;
  for (int i = 0; i < laneBox_->count(); ++i) l << laneBox_->itemText(i);
  return l;
}

QString JointPlot::lane() const { return laneBox_->currentText(); }

void JointPlot::setLane(const QString& lane) {
  if (laneBox_->findText(lane) >= 0) laneBox_->setCurrentText(lane);
}

void JointPlot::rebuild() {
  curves_.clear();
  const QString lane = laneBox_->currentText();
  if (plan_ && !lane.isEmpty()) {
    for (const auto& a : plan_->actions) {
      double t = a.start;
      for (const auto& s : a.segments) {
        const auto& traj = s.trajectory;
        // A column's variable is the segment's robot variable, as playback
        // (tamp::worldAt) reads it; a trajectory's own names may be empty.
        if (timelineLane(*plan_, s) == lane) {
          const auto& vars =
              plan_->scene->robots[static_cast<std::size_t>(s.robot)].model->variables();
          auto columnName = [&](std::size_t j) {
            if (j < s.variables.size() && s.variables[j] >= 0 &&
                static_cast<std::size_t>(s.variables[j]) < vars.size())
              return QString::fromStdString(vars[static_cast<std::size_t>(s.variables[j])].name);
            return j < traj.variableNames.size() ? QString::fromStdString(traj.variableNames[j])
                                                 : QString();
          };
          for (std::size_t k = 0; k < traj.waypoints.size() && k < traj.times.size(); ++k)
            for (std::size_t j = 0; j < traj.waypoints[k].size(); ++j)
              if (const QString name = columnName(j); !name.isEmpty())
                append(curveFor(curves_, name), t + traj.times[k], traj.waypoints[k][j], k == 0);
        }
        for (const auto& f : s.furniture) {
          const auto& robot = plan_->scene->robots[static_cast<std::size_t>(f.robot)];
          if (QString::fromStdString(robot.name) != lane) continue;
          const auto& vars = robot.model->variables();
          const QString name =
              f.variable >= 0 && static_cast<std::size_t>(f.variable) < vars.size()
                  ? QString::fromStdString(vars[static_cast<std::size_t>(f.variable)].name)
                  : tr("joint %1").arg(f.variable);
          auto& c = curveFor(curves_, name);
          append(c, t, f.from);
          append(c, t + traj.duration(), f.to, false);
        }
        t += traj.duration();
      }
    }
    // Every value holds to the end of the plan.
    for (auto& c : curves_)
      if (!c.points.empty() && c.points.back().x() < plan_->duration)
        c.points.emplace_back(plan_->duration, c.points.back().y());
  }

  chart_->removeAllSeries();  // the cursor too
  cursor_ = nullptr;
  low_ = 0;
  high_ = 1;
  bool first = true;
  for (const auto& c : curves_) {
    auto* series = new QLineSeries;
    series->setName(c.variable);
    for (const auto& p : c.points) {
      series->append(p);
      low_ = first ? p.y() : std::min(low_, p.y());
      high_ = first ? p.y() : std::max(high_, p.y());
      first = false;
    }
    chart_->addSeries(series);
    series->attachAxis(axisX_);
    series->attachAxis(axisY_);
  }
  if (high_ - low_ < 1e-6) {
    low_ -= 0.5;
    high_ += 0.5;
  }
  const double pad = 0.05 * (high_ - low_);
  low_ -= pad;
  high_ += pad;
  axisX_->setRange(0, plan_ && plan_->duration > 0 ? plan_->duration : 1);
  axisY_->setRange(low_, high_);
  chart_->setTitle(lane.isEmpty() ? tr("No plan") : lane);
  cursor_ = new QLineSeries;
  cursor_->setName(tr("now"));
  cursor_->setPen(QPen(QColor(220, 40, 40), 2));
  chart_->addSeries(cursor_);
  cursor_->attachAxis(axisX_);
  cursor_->attachAxis(axisY_);
  setTime(time_);
}

void JointPlot::setTime(double t) {
  time_ = t;
  if (cursor_) cursor_->replace(QList<QPointF>{{t, low_}, {t, high_}});
}

}  // namespace tasp::widgets

// See timeline.hpp.
#include "tasp/widgets/timeline.hpp"
#include <QShortcut>

#include <QCheckBox>
#include <QComboBox>
#include <QDateTime>
#include <QHBoxLayout>
#include <QLabel>
#include <QMouseEvent>
#include <QPainter>
#include <QSlider>
#include <QStyle>
#include <QTimer>
#include <QToolButton>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "tasp/tamp/playback.hpp"
#include "tasp/tamp/tamp.hpp"

namespace tasp::widgets {

namespace {

constexpr int kSliderSteps = 10000;
constexpr int kLaneHeight = 22;
constexpr int kLabelWidth = 110;

QString laneOf(const tamp::RefinedPlan& plan, const skills::Segment& s) {
  return timelineLane(plan, s);
}

QColor colourOf(skills::SegmentKind k) {
  switch (k) {
    case skills::SegmentKind::Head: return {86, 140, 214};
    case skills::SegmentKind::Skill: return {230, 146, 60};
    case skills::SegmentKind::Tail: return {98, 176, 110};
  }
  return Qt::gray;
}

}  // namespace

QString timelineLane(const tamp::RefinedPlan& plan, const skills::Segment& s) {
  const auto& robot = plan.scene->robots[static_cast<std::size_t>(s.robot)];
  QString name = QString::fromStdString(robot.name);
  if (s.base) return name + " base";
  if (!s.group.empty()) return name + " " + QString::fromStdString(s.group);
  return name;
}

// The painted part: lanes, blocks, cursor; click or drag to scrub.
class TimelineCanvas : public QWidget {
 public:
  explicit TimelineCanvas(Timeline* owner) : QWidget(owner), owner_(owner) {
    setMinimumHeight(3 * kLaneHeight + 20);
    setMouseTracking(false);
  }
  void rebuild() {
    lanes_.clear();
    if (const auto& p = owner_->plan())
      for (const auto& a : p->actions)
        for (const auto& s : a.segments) {
          const QString l = laneOf(*p, s);
          if (!lanes_.contains(l)) lanes_.push_back(l);
          for (const auto& f : s.furniture) {
            const QString fl =
                QString::fromStdString(p->scene->robots[static_cast<std::size_t>(f.robot)].name);
            if (!lanes_.contains(fl)) lanes_.push_back(fl);
          }
        }
    setMinimumHeight(std::max<int>(3, static_cast<int>(lanes_.size())) * kLaneHeight + 20);
    update();
  }
  [[nodiscard]] const QStringList& lanes() const { return lanes_; }

 protected:
  void paintEvent(QPaintEvent*) override {
    QPainter g(this);
    g.fillRect(rect(), palette().base());
    const auto& p = owner_->plan();
    g.setPen(palette().text().color());
    if (!p || p->duration <= 0) {
      g.drawText(rect(), Qt::AlignCenter, tr("No plan yet: Run (F5) to plan"));
      return;
    }
    const double w = std::max(1, width() - kLabelWidth - 8);
    auto x = [&](double t) { return kLabelWidth + t / p->duration * w; };
    for (int i = 0; i < lanes_.size(); ++i) {
      const int y = 16 + i * kLaneHeight;
      g.setPen(palette().text().color());
      const bool selected = lanes_[i] == owner_->selectedLane();
      if (selected) g.fillRect(QRect(0, y, kLabelWidth - 4, kLaneHeight), palette().highlight());
      g.setPen(selected ? palette().highlightedText().color() : palette().text().color());
      g.drawText(QRect(4, y, kLabelWidth - 8, kLaneHeight), Qt::AlignVCenter | Qt::AlignLeft,
                 lanes_[i]);
      g.setPen(palette().mid().color());
      g.drawLine(kLabelWidth, y + kLaneHeight, width(), y + kLaneHeight);
    }
    for (std::size_t ai = 0; ai < p->actions.size(); ++ai) {
      const auto& a = p->actions[ai];
      double t = a.start;
      // Action boundaries and names along the top.
      g.setPen(palette().mid().color());
      g.drawLine(QPointF(x(a.start), 0), QPointF(x(a.start), height()));
      const QRectF label(x(a.start) + 2, 0, x(a.end) - x(a.start) - 2, 15);
      g.setPen(static_cast<int>(ai) == owner_->currentAction() ? palette().highlight().color()
                                                               : palette().text().color());
      g.drawText(
          label, Qt::AlignLeft | Qt::AlignVCenter,
          g.fontMetrics().elidedText(QString::fromStdString(a.skill.empty() ? a.action : a.skill),
                                     Qt::ElideRight, static_cast<int>(label.width())));
      for (const auto& s : a.segments) {
        const double d = s.trajectory.duration();
        auto block = [&](const QString& lane, QColor c) {
          const int li = static_cast<int>(lanes_.indexOf(lane));
          if (li < 0) return;
          const QRectF r(x(t), 16 + li * kLaneHeight + 3, std::max(1.0, x(t + d) - x(t)),
                         kLaneHeight - 6);
          g.fillRect(r, c);
        };
        block(laneOf(*p, s), colourOf(s.kind));
        for (const auto& f : s.furniture)
          block(QString::fromStdString(p->scene->robots[static_cast<std::size_t>(f.robot)].name),
                colourOf(s.kind).lighter(130));
        t += d;
      }
    }
    g.setPen(QPen(QColor(220, 40, 40), 2));
    const double cx = x(owner_->time());
    g.drawLine(QPointF(cx, 0), QPointF(cx, height()));
  }
  void mousePressEvent(QMouseEvent* e) override {
    // A lane's name selects the lane (the joint plot shows it); elsewhere
    // a click scrubs.
    if (e->position().x() < kLabelWidth) {
      const int i = static_cast<int>(std::floor((e->position().y() - 16) / kLaneHeight));
      if (i >= 0 && i < lanes_.size()) owner_->selectLane(lanes_[i]);
      return;
    }
    scrub(e->position().x());
  }
  void mouseMoveEvent(QMouseEvent* e) override {
    if (e->buttons() & Qt::LeftButton) scrub(e->position().x());
  }

 private:
  void scrub(double px) {
    const auto& p = owner_->plan();
    if (!p || p->duration <= 0) return;
    const double w = std::max(1, width() - kLabelWidth - 8);
    owner_->setTime(std::clamp((px - kLabelWidth) / w, 0.0, 1.0) * p->duration);
  }
  Timeline* owner_;
  QStringList lanes_;
};

Timeline::Timeline(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  canvas_ = new TimelineCanvas(this);
  layout->addWidget(canvas_, 1);
  auto* row = new QHBoxLayout;
  auto button = [&](QStyle::StandardPixmap icon, const QString& tip, auto slot) {
    auto* b = new QToolButton(this);
    b->setIcon(style()->standardIcon(icon));
    b->setToolTip(tip);
    connect(b, &QToolButton::clicked, this, slot);
    // A click takes the focus to the timeline, so the Space that follows
    // plays/pauses here instead of typing into the editor focused before.
    b->setFocusPolicy(Qt::ClickFocus);
    row->addWidget(b);
    return b;
  };
  button(QStyle::SP_MediaSkipBackward, tr("Previous action"), &Timeline::previousAction);
  playButton_ = button(QStyle::SP_MediaPlay, tr("Play / pause (Space)"), &Timeline::togglePlay);
  button(QStyle::SP_MediaSkipForward, tr("Next action"), &Timeline::nextAction);
  // Space plays/pauses only while the timeline (or a control of it) has the
  // focus: an application-wide Space would take the key from every editor.
  setFocusPolicy(Qt::ClickFocus);
  auto* space = new QShortcut(QKeySequence(Qt::Key_Space), this);
  space->setContext(Qt::WidgetWithChildrenShortcut);
  connect(space, &QShortcut::activated, this, &Timeline::togglePlay);
  slider_ = new QSlider(Qt::Horizontal, this);
  slider_->setRange(0, kSliderSteps);
  slider_->setAccessibleName(tr("Plan time"));
  row->addWidget(slider_, 1);
  timeLabel_ = new QLabel(this);
  timeLabel_->setMinimumWidth(120);
  row->addWidget(timeLabel_);
  speedBox_ = new QComboBox(this);
  for (double s : {0.25, 0.5, 1.0, 2.0, 4.0, 8.0}) speedBox_->addItem(QString("%1x").arg(s), s);
  speedBox_->setCurrentIndex(2);
  speedBox_->setToolTip(tr("Playback speed"));
  row->addWidget(speedBox_);
  loopBox_ = new QCheckBox(tr("Loop"), this);
  row->addWidget(loopBox_);
  layout->addLayout(row);

  timer_ = new QTimer(this);
  timer_->setInterval(16);
  timer_->setTimerType(Qt::PreciseTimer);
  connect(timer_, &QTimer::timeout, this, &Timeline::tick);
  connect(slider_, &QSlider::valueChanged, this, [this](int v) {
    if (syncing_ || !plan_) return;
    setTime(plan_->duration * v / kSliderSteps);
  });
  connect(speedBox_, &QComboBox::currentIndexChanged, this,
          [this](int i) { speed_ = speedBox_->itemData(i).toDouble(); });
  sync();
}

Timeline::~Timeline() = default;

void Timeline::selectLane(const QString& lane) {
  if (lane == selectedLane_) return;
  selectedLane_ = lane;
  canvas_->update();
  Q_EMIT laneSelected(lane);
}

void Timeline::setPlan(std::shared_ptr<const tamp::RefinedPlan> plan) {
  pause();
  plan_ = std::move(plan);
  time_ = 0;
  action_ = plan_ && !plan_->actions.empty() ? 0 : -1;
  canvas_->rebuild();
  // The selected lane stays when the new plan has it, else the first lane.
  if (!canvas_->lanes().contains(selectedLane_))
    selectedLane_ = canvas_->lanes().isEmpty() ? QString() : canvas_->lanes().front();
  sync();
  Q_EMIT planChanged(plan_);
  Q_EMIT laneSelected(selectedLane_);
  Q_EMIT timeChanged(time_);
  Q_EMIT actionChanged(action_);
}

bool Timeline::playing() const { return timer_->isActive(); }
bool Timeline::looping() const { return loopBox_->isChecked(); }
QStringList Timeline::lanes() const { return canvas_->lanes(); }

void Timeline::setTime(double t) {
  if (!plan_) return;
  t = std::clamp(t, 0.0, plan_->duration);
  const int a = tamp::locate(*plan_, t).action;
  const bool actionMoved = a != action_;
  time_ = t;
  action_ = a;
  sync();
  Q_EMIT timeChanged(time_);
  if (actionMoved) Q_EMIT actionChanged(action_);
}

void Timeline::setAction(int action) {
  if (!plan_ || plan_->actions.empty()) return;
  action = std::clamp(action, 0, static_cast<int>(plan_->actions.size()) - 1);
  // Just inside the action, so that locate() lands on it and not on the
  // end of the previous one.
  const auto& a = plan_->actions[static_cast<std::size_t>(action)];
  setTime(a.end > a.start ? a.start + 1e-6 : a.start);
}

void Timeline::play() {
  if (!plan_ || plan_->duration <= 0) return;
  if (time_ >= plan_->duration) setTime(0);
  lastTick_ = QDateTime::currentMSecsSinceEpoch();
  timer_->start();
  playButton_->setIcon(style()->standardIcon(QStyle::SP_MediaPause));
}

void Timeline::pause() {
  timer_->stop();
  playButton_->setIcon(style()->standardIcon(QStyle::SP_MediaPlay));
}

void Timeline::togglePlay() { playing() ? pause() : play(); }

void Timeline::previousAction() {
  if (!plan_ || plan_->actions.empty()) return;
  // From inside an action, back to its start; from its start, to the previous one.
  const auto& cur = plan_->actions[static_cast<std::size_t>(std::max(0, action_))];
  if (time_ > cur.start + 1e-3)
    setAction(action_);
  else
    setAction(action_ - 1);
}

void Timeline::nextAction() {
  if (!plan_ || plan_->actions.empty()) return;
  if (action_ + 1 >= static_cast<int>(plan_->actions.size()))
    setTime(plan_->duration);
  else
    setAction(action_ + 1);
}

void Timeline::setSpeed(double factor) {
  const int i = speedBox_->findData(factor);
  if (i >= 0) speedBox_->setCurrentIndex(i);
  speed_ = factor;
}

void Timeline::setLooping(bool loop) { loopBox_->setChecked(loop); }

void Timeline::tick() {
  if (!plan_) return pause();
  const qint64 now = QDateTime::currentMSecsSinceEpoch();
  const double dt = static_cast<double>(now - lastTick_) / 1000.0 * speed_;
  lastTick_ = now;
  double t = time_ + dt;
  if (t >= plan_->duration) {
    if (looping()) {
      t = plan_->duration > 0 ? std::fmod(t, plan_->duration) : 0;
    } else {
      setTime(plan_->duration);
      return pause();
    }
  }
  setTime(t);
}

void Timeline::sync() {
  syncing_ = true;
  const double d = plan_ ? plan_->duration : 0;
  slider_->setEnabled(plan_ && d > 0);
  slider_->setValue(d > 0 ? static_cast<int>(std::lround(time_ / d * kSliderSteps)) : 0);
  QString label = QString("%1 / %2 s").arg(time_, 0, 'f', 2).arg(d, 0, 'f', 2);
  if (plan_ && action_ >= 0) label += QString("  #%1").arg(action_ + 1);
  timeLabel_->setText(label);
  canvas_->update();
  syncing_ = false;
}

}  // namespace tasp::widgets

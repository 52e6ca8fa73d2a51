#pragma once
// The plan's timeline: one lane per robot part that moves (a mobile base,
// each arm group, furniture moved by a skill), each action's head, skill and
// tail segments drawn as blocks on it, a cursor at the current time, and
// the transport controls: scrub slider, play/pause, speed presets, step to
// the previous/next action, loop.
#include <QWidget>
#include <memory>

namespace tasp::tamp {
struct RefinedPlan;
}
namespace tasp::skills {
struct Segment;
}

class QCheckBox;
class QComboBox;
class QLabel;
class QSlider;
class QTimer;
class QToolButton;

namespace tasp::widgets {

class TimelineCanvas;

// The lane a segment is drawn on: "<robot> base", "<robot> <group>", or the
// robot's name (furniture lanes are the furniture's name).
QString timelineLane(const tamp::RefinedPlan& plan, const skills::Segment& segment);

class Timeline : public QWidget {
  Q_OBJECT
 public:
  explicit Timeline(QWidget* parent = nullptr);
  ~Timeline() override;

  void setPlan(std::shared_ptr<const tamp::RefinedPlan> plan);  // null clears
  [[nodiscard]] const std::shared_ptr<const tamp::RefinedPlan>& plan() const { return plan_; }
  [[nodiscard]] double time() const { return time_; }
  [[nodiscard]] int currentAction() const { return action_; }
  [[nodiscard]] bool playing() const;
  [[nodiscard]] double speed() const { return speed_; }
  [[nodiscard]] bool looping() const;
  // Lanes as drawn, top to bottom ("spot base", "left_arm", "d1").
  [[nodiscard]] QStringList lanes() const;
  // The lane whose name was clicked last ("" before any), shown highlighted;
  // the joint plot under the timeline plots it.
  [[nodiscard]] QString selectedLane() const { return selectedLane_; }
  void selectLane(const QString& lane);

 public Q_SLOTS:
  void setTime(double t);
  void setAction(int action);  // jumps to its start
  void play();
  void pause();
  void togglePlay();
  void previousAction();
  void nextAction();
  void setSpeed(double factor);
  void setLooping(bool loop);

 Q_SIGNALS:
  void timeChanged(double t);
  void actionChanged(int action);
  void laneSelected(const QString& lane);
  void planChanged(const std::shared_ptr<const tasp::tamp::RefinedPlan>& plan);

 private:
  void tick();
  void sync();

  std::shared_ptr<const tamp::RefinedPlan> plan_;
  double time_ = 0;
  int action_ = -1;
  double speed_ = 1;
  qint64 lastTick_ = 0;
  TimelineCanvas* canvas_ = nullptr;
  QSlider* slider_ = nullptr;
  QToolButton* playButton_ = nullptr;
  QComboBox* speedBox_ = nullptr;
  QCheckBox* loopBox_ = nullptr;
  QLabel* timeLabel_ = nullptr;
  QTimer* timer_ = nullptr;
  bool syncing_ = false;
  QString selectedLane_;
};

}  // namespace tasp::widgets

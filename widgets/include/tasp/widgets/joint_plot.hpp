#pragma once
// The values of the timeline's selected lane over the whole plan, drawn
// under the timeline (Qt Charts): a mobile base's x, y and yaw, an arm
// group's joints, a furniture joint a skill moves. A vertical cursor line
// follows the scrub position (setTime), so the plot says which joint is
// where at the moment the 3D view shows. Between the segments of its lane a
// value holds (the part does not move), which the plot draws as flat lines.
#include <QStringList>
#include <QWidget>
#include <memory>
#include <vector>

namespace tasp::tamp {
struct RefinedPlan;
}

class QChart;
class QChartView;
class QComboBox;
class QLineSeries;
class QValueAxis;

namespace tasp::widgets {

class JointPlot : public QWidget {
  Q_OBJECT
 public:
  explicit JointPlot(QWidget* parent = nullptr);
  ~JointPlot() override;

  void setPlan(std::shared_ptr<const tamp::RefinedPlan> plan);  // null clears
  // Lanes as the timeline names them ("panda arm", "spot base", "d1").
  [[nodiscard]] QStringList lanes() const;
  [[nodiscard]] QString lane() const;
  // The series of one variable: (time, value) points in time order.
  struct Curve {
    QString variable;
    std::vector<QPointF> points;
  };
  [[nodiscard]] const std::vector<Curve>& curves() const { return curves_; }
  [[nodiscard]] double cursorTime() const { return time_; }
  [[nodiscard]] QChart* chart() const { return chart_; }

 public Q_SLOTS:
  void setLane(const QString& lane);
  void setTime(double t);

 Q_SIGNALS:
  void laneChanged(const QString& lane);

 private:
  void rebuild();

  std::shared_ptr<const tamp::RefinedPlan> plan_;
  std::vector<Curve> curves_;
  double time_ = 0;
  double low_ = 0, high_ = 1;
  QComboBox* laneBox_ = nullptr;
  QChart* chart_ = nullptr;
  QChartView* view_ = nullptr;
  QLineSeries* cursor_ = nullptr;
  QValueAxis* axisX_ = nullptr;
  QValueAxis* axisY_ = nullptr;
};

}  // namespace tasp::widgets

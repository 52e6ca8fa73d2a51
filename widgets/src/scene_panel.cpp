// See scene_panel.hpp.
#include "tasp/widgets/scene_panel.hpp"

#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QSlider>
#include <QVBoxLayout>

#include <cmath>
#include <numbers>

namespace tasp::widgets {
namespace {

namespace ts = tasp::scene;

// Slider steps across a joint's range: fine enough to place a joint to
// about a thousandth of its range, the spin box takes exact values.
constexpr int kSliderSteps = 1000;

QDoubleSpinBox* makeBox(QWidget* parent, double lo, double hi, int decimals, double step) {
  auto* b = new QDoubleSpinBox(parent);
  b->setRange(lo, hi);
  b->setDecimals(decimals);
  b->setSingleStep(step);
  b->setKeyboardTracking(false);  // one change per value typed, not per key
  return b;
}

}  // namespace

ScenePanel::ScenePanel(QWidget* parent) : QWidget(parent) {
  auto* v = new QVBoxLayout(this);
  title_ = new QLabel(tr("Select an object or a robot in the 3D view or the project tree."), this);
  title_->setWordWrap(true);
  v->addWidget(title_);
  form_ = new QWidget(this);
  layout_ = new QFormLayout(form_);
  v->addWidget(form_);
  v->addStretch(1);
}

void ScenePanel::setScene(std::shared_ptr<const scene::Scene> scene) {
  scene_ = std::move(scene);
  state_.reset();
  if (scene_) state_.emplace(scene_);
  rebuild();
}

void ScenePanel::select(const QString& nameIn) {
  // A link stands for its robot: links move with the joints, not alone.
  selected_ = nameIn.section('/', 0, 0);
  rebuild();
}

QDoubleSpinBox* ScenePanel::field(const QString& name) const {
  auto it = fields_.find(name);
  return it == fields_.end() ? nullptr : it->second;
}

QSlider* ScenePanel::slider(const QString& joint) const {
  auto it = sliders_.find(joint);
  return it == sliders_.end() ? nullptr : it->second;
}

ts::Transform ScenePanel::currentPose() const {
  if (!state_) return {};
  if (object_ >= 0) return state_->objectPose(object_);
  if (robot_ >= 0) return state_->basePose(robot_);
  return {};
}

void ScenePanel::rebuild() {
  while (layout_->rowCount() > 0) layout_->removeRow(0);
  fields_.clear();
  sliders_.clear();
  robot_ = object_ = -1;
  const std::string name = selected_.toStdString();
  if (scene_) {
    if (auto o = scene_->findObject(name)) object_ = *o;
    if (auto r = scene_->findRobot(name)) robot_ = *r;
  }
  if (object_ < 0 && robot_ < 0) {
    title_->setText(selected_.isEmpty()
                        ? tr("Select an object or a robot in the 3D view or the project tree.")
                        : tr("%1 has no pose of its own to edit.").arg(selected_));
    return;
  }
  const ts::RobotInstance* robot =
      robot_ >= 0 ? &scene_->robots[static_cast<std::size_t>(robot_)] : nullptr;
  title_->setText(object_ >= 0 ? tr("Object <b>%1</b>: pose in the world").arg(selected_)
                  : robot->articulated
                      ? tr("Furniture <b>%1</b>: base pose and joints").arg(selected_)
                      : tr("Robot <b>%1</b>: base pose and initial joints").arg(selected_));

  // The pose: a mobile base moves in the plane, everything else in 3D.
  const bool planar = robot && robot->mobile;
  const QStringList poseKeys =
      planar ? QStringList{"x", "y", "yaw"} : QStringList{"x", "y", "z", "roll", "pitch", "yaw"};
  for (const QString& key : poseKeys) {
    const bool angle = key == "roll" || key == "pitch" || key == "yaw";
    auto* b = angle ? makeBox(form_, -std::numbers::pi, std::numbers::pi, 4, 0.05)
                    : makeBox(form_, -1000, 1000, 4, 0.01);
    b->setObjectName("scene." + key);
    if (angle) b->setWrapping(true);
    fields_[key] = b;
    layout_->addRow(angle ? tr("%1 (rad)").arg(key) : tr("%1 (m)").arg(key), b);
    connect(b, &QDoubleSpinBox::valueChanged, this, [this] { poseFromForm(false); });
    connect(b, &QDoubleSpinBox::editingFinished, this, [this] { poseFromForm(true); });
  }

  if (robot && robot->model) {
    const auto& vars = robot->model->variables();
    for (std::size_t i = 0; i < vars.size(); ++i) {
      const ts::Variable& var = vars[i];
      const double lo = var.continuous ? -std::numbers::pi : var.lower;
      const double hi = var.continuous ? std::numbers::pi : var.upper;
      auto* row = new QWidget(form_);
      auto* h = new QHBoxLayout(row);
      h->setContentsMargins(0, 0, 0, 0);
      auto* s = new QSlider(Qt::Horizontal, row);
      s->setRange(0, kSliderSteps);
      s->setObjectName("joint.slider." + QString::fromStdString(var.name));
      auto* b = makeBox(row, lo, hi, 4, (hi - lo) / 100);
      b->setObjectName("joint." + QString::fromStdString(var.name));
      h->addWidget(s, 1);
      h->addWidget(b);
      const QString key = QString::fromStdString(var.name);
      fields_[key] = b;
      sliders_[key] = s;
      layout_->addRow(key, row);
      const int variable = static_cast<int>(i);
      auto toValue = [lo, hi](int step) { return lo + (hi - lo) * step / kSliderSteps; };
      // Dragging the slider moves the joint live; the release commits.
      connect(s, &QSlider::valueChanged, this, [this, variable, toValue, b, s](int step) {
        if (updating_) return;
        const QSignalBlocker block(b);
        b->setValue(toValue(step));
        jointFromForm(variable, toValue(step), !s->isSliderDown());
      });
      connect(s, &QSlider::sliderReleased, this,
              [this, variable, toValue, s] { jointFromForm(variable, toValue(s->value()), true); });
      connect(b, &QDoubleSpinBox::valueChanged, this,
              [this, variable](double v) { jointFromForm(variable, v, false); });
      connect(b, &QDoubleSpinBox::editingFinished, this,
              [this, variable, b] { jointFromForm(variable, b->value(), true); });
    }
  }

  // Fill in the values without reacting to them.
  updating_ = true;
  const ts::Transform pose = currentPose();
  showPose(pose);
  if (robot && robot->model) {
    const auto q = state_->configuration(robot_);
    const auto& vars = robot->model->variables();
    for (std::size_t i = 0; i < vars.size() && i < q.size(); ++i) {
      const QString key = QString::fromStdString(vars[i].name);
      field(key)->setValue(q[i]);
      const double lo = vars[i].continuous ? -std::numbers::pi : vars[i].lower;
      const double hi = vars[i].continuous ? std::numbers::pi : vars[i].upper;
      slider(key)->setValue(
          hi > lo ? static_cast<int>(std::lround((q[i] - lo) / (hi - lo) * kSliderSteps)) : 0);
    }
  }
  updating_ = false;
}

// The pose's numbers in the form (callers hold updating_ so that the form
// does not react to them).
void ScenePanel::showPose(const ts::Transform& pose) {
  const auto rpy = ts::toRpy(pose.rotation);
  const std::map<QString, double> values{{"x", pose.translation.x}, {"y", pose.translation.y},
                                         {"z", pose.translation.z}, {"roll", rpy[0]},
                                         {"pitch", rpy[1]},         {"yaw", rpy[2]}};
  for (const auto& [key, v] : values)
    if (auto* b = field(key)) b->setValue(v);
}

void ScenePanel::poseFromForm(bool commit) {
  if (updating_ || !state_) return;
  ts::Transform pose = currentPose();
  auto value = [this](const char* key, double fallback) {
    auto* b = field(key);
    return b ? b->value() : fallback;
  };
  const auto rpy = ts::toRpy(pose.rotation);
  pose.translation = {value("x", pose.translation.x), value("y", pose.translation.y),
                      value("z", pose.translation.z)};
  pose.rotation = ts::fromRpy(value("roll", rpy[0]), value("pitch", rpy[1]), value("yaw", rpy[2]));
  if (object_ >= 0) state_->setObjectPose(object_, pose);
  if (robot_ >= 0) state_->setBasePose(robot_, pose);
  Q_EMIT stateChanged();
  if (commit) commitPose();
}

void ScenePanel::setPose(const QString& name, const ts::Transform& poseIn, bool commit) {
  if (name.section('/', 0, 0) != selected_) select(name);
  if (!state_ || (object_ < 0 && robot_ < 0)) return;
  ts::Transform pose = poseIn;
  if (robot_ >= 0 && scene_->robots[static_cast<std::size_t>(robot_)].mobile) {
    // A mobile base stays on its height and turns only about z.
    const double yaw = ts::toRpy(pose.rotation)[2];
    pose = ts::Transform::planar(pose.translation.x, pose.translation.y, yaw,
                                 state_->basePose(robot_).translation.z);
  }
  if (object_ >= 0) state_->setObjectPose(object_, pose);
  if (robot_ >= 0) state_->setBasePose(robot_, pose);
  updating_ = true;
  showPose(pose);
  updating_ = false;
  Q_EMIT stateChanged();
  if (commit) commitPose();
}

void ScenePanel::jointFromForm(int variable, double value, bool commit) {
  if (updating_ || !state_ || robot_ < 0) return;
  state_->setVariable(robot_, variable, value);
  Q_EMIT stateChanged();
  if (!commit) return;
  const auto& robot = scene_->robots[static_cast<std::size_t>(robot_)];
  const auto& var = robot.model->variables()[static_cast<std::size_t>(variable)];
  // Robots give their initial joints under `initial:`, furniture under
  // `joints:` (docs/scene-format.md).
  DocumentEdit e;
  e.path = {robot.articulated ? "articulated" : "robots", robot.name,
            robot.articulated ? "joints" : "initial", var.name};
  e.value = project::yamlNumber(value);
  e.summary = tr("set %1/%2 to %3")
                  .arg(QString::fromStdString(robot.name), QString::fromStdString(var.name))
                  .arg(value);
  Q_EMIT editRequested(e);
}

void ScenePanel::commitPose() {
  const ts::Transform pose = currentPose();
  // What the file holds: the scene's initial placement.
  ts::Transform written;
  std::string list, key;
  if (object_ >= 0) {
    written = scene_->objects[static_cast<std::size_t>(object_)].pose;
    list = "objects";
    key = "pose";
  } else {
    const auto& robot = scene_->robots[static_cast<std::size_t>(robot_)];
    written = robot.basePose;
    list = robot.articulated ? "articulated" : "robots";
    key = "base";
  }
  const double t[3] = {pose.translation.x, pose.translation.y, pose.translation.z};
  DocumentEdit e;
  e.summary = tr("move %1").arg(selected_);
  if (ts::angleBetween(written.rotation, pose.rotation) < 1e-9) {
    // Only the position changed: only `xyz` is rewritten, a `quat` or
    // `rpy` beside it stays as the user wrote it.
    e.path = {list, selected_.toStdString(), key, "xyz"};
    e.value = project::yamlNumbers(t);
  } else {
    const auto rpy = ts::toRpy(pose.rotation);
    e.path = {list, selected_.toStdString(), key};
    e.value = "{xyz: " + project::yamlNumbers(t) + ", rpy: " + project::yamlNumbers(rpy) + "}";
  }
  Q_EMIT editRequested(e);
}

}  // namespace tasp::widgets

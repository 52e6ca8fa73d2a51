#pragma once
// widgets/ScenePanel: numeric editing of the scene while authoring. For the
// selected object: x, y, z, roll, pitch, yaw; for the selected robot or
// piece of furniture: its base pose (x, y, yaw for a mobile base) and one
// slider with a spin box per joint variable, within the joint's limits.
// Changes move the panel's SceneState at once (stateChanged, for the 3D
// view); a finished change (editing finished, slider released, a handle
// drag ended) asks for a text edit of the scene file (editRequested), which
// the window makes as one undoable step in the scene's editor.
#include <QWidget>

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tasp/project/yaml_edit.hpp"
#include "tasp/scene/scene.hpp"

class QDoubleSpinBox;
class QFormLayout;
class QLabel;
class QSlider;

namespace tasp::widgets {

// One value of a document to change: where (a yaml_edit path) and the YAML
// text of the new value; a key the document lacks is added when allowed.
struct DocumentEdit {
  project::YamlPath path;
  std::string value;
  bool insertMissing = true;
  QString summary;  // "move e1", for the status bar
};

class ScenePanel : public QWidget {
  Q_OBJECT
 public:
  explicit ScenePanel(QWidget* parent = nullptr);

  // A new scene (opened or reloaded after an edit): the state is its
  // initial placement; the selection is kept when its name still exists.
  void setScene(std::shared_ptr<const scene::Scene> scene);
  [[nodiscard]] const std::optional<scene::SceneState>& state() const { return state_; }

  // Selects an object, a robot or furniture; a link ("spot/body") selects
  // its robot. Unknown names clear the form.
  void select(const QString& name);
  [[nodiscard]] const QString& selected() const { return selected_; }

  // Sets the selected part's pose as the form would (the handle's drags
  // come here); `commit` asks for the file edit too.
  void setPose(const QString& name, const scene::Transform& pose, bool commit);

  // The form's fields, for tests: "x", "y", "z", "roll", "pitch", "yaw",
  // or a joint variable's name; null when not shown.
  [[nodiscard]] QDoubleSpinBox* field(const QString& name) const;
  [[nodiscard]] QSlider* slider(const QString& joint) const;

 Q_SIGNALS:
  void stateChanged();
  void editRequested(const tasp::widgets::DocumentEdit& edit);

 private:
  void rebuild();
  void poseFromForm(bool commit);
  void showPose(const scene::Transform& pose);
  void jointFromForm(int variable, double value, bool commit);
  void commitPose();
  [[nodiscard]] scene::Transform currentPose() const;

  std::shared_ptr<const scene::Scene> scene_;
  std::optional<scene::SceneState> state_;
  QString selected_;
  int robot_ = -1, object_ = -1;
  QLabel* title_ = nullptr;
  QWidget* form_ = nullptr;
  QFormLayout* layout_ = nullptr;
  std::map<QString, QDoubleSpinBox*> fields_;
  std::map<QString, QSlider*> sliders_;
  bool updating_ = false;
};

}  // namespace tasp::widgets

#pragma once
// widgets/SceneView: the studio's 3D view of a scene. It draws every robot,
// articulated piece of furniture and object of a tasp::scene::Scene with
// OpenSceneGraph inside a QOpenGLWidget, follows a SceneState (cheap enough
// to call at 60 Hz while a plan is scrubbed), highlights named parts (the
// colliding links of a failed refinement), draws an optional polyline (an
// end-effector trail) and reports what a click hit.
//
// OSG stays behind a pimpl: including this header pulls in Qt only.
//
// Names: a robot link is "robot/link" ("spot/body", "d1/panel"), an object
// is its own name ("e1"), a whole robot or piece of furniture is its name
// ("spot"). setHighlighted and picked() use the same names.
//
// Meshes with many triangles are drawn simplified (vertex clustering), since
// Mesa's software renderer, the renderer CI and many virtual machines use,
// draws only a few million triangles a second; collision checking never sees
// these copies.

#include <QImage>
#include <QOpenGLWidget>
#include <QPointF>
#include <QString>

#include <array>
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tasp/scene/transform.hpp"
#include "tasp/widgets/scene_story.hpp"

class QLabel;
class QToolButton;

namespace tasp::scene {
class Scene;
class SceneState;
}  // namespace tasp::scene

namespace tasp::widgets {

// Something drawn over the scene that is not part of it (envelopes while
// authoring): never picked, never in the scene's bounds.
struct Overlay {
  enum class Kind {
    Box,    // a translucent box (a base region), `size` its edge lengths
    Frame,  // RGB axes for x, y, z (a target tool frame), `size[0]` long
    Ghost,  // the scene's parts as `state` puts them, translucent (a
            // pre-/post-skill static model: the door at its new angle)
  };
  Kind kind = Kind::Box;
  tasp::scene::Transform pose;  // world pose of the box's centre / the frame
  std::array<double, 3> size{0.1, 0.1, 0.1};
  std::array<float, 4> rgba{0.2f, 0.6f, 1.0f, 0.3f};
  // Ghost: a state of the view's scene (or of a compatible one), and which
  // robots, furniture or objects to draw in it (by name); none: all.
  std::shared_ptr<const tasp::scene::SceneState> state;
  std::vector<std::string> parts;
};

// An axis-aligned box in world coordinates: min x, y, z, max x, y, z.
using WorldBox = std::array<double, 6>;

class SceneView : public QOpenGLWidget {
  Q_OBJECT

 public:
  explicit SceneView(QWidget* parent = nullptr);
  ~SceneView() override;
  SceneView(const SceneView&) = delete;
  SceneView& operator=(const SceneView&) = delete;

  // Builds the drawing of `scene` at its initial placement and frames it
  // from a 3/4 view. Null clears the view (the ground grid stays).
  void setScene(std::shared_ptr<const tasp::scene::Scene> scene);
  [[nodiscard]] const std::shared_ptr<const tasp::scene::Scene>& scene() const;

  // Moves every link and object to where `state` puts them. States of
  // another Scene instance are accepted when they have the same robots,
  // links and objects (a reloaded scene file); others are ignored.
  void setState(const tasp::scene::SceneState& state);

  // Draws the named parts (see the naming note above) in bright red-orange;
  // an empty list clears. Unknown names are ignored.
  void setHighlighted(const std::vector<std::string>& names);
  [[nodiscard]] const std::vector<std::string>& highlighted() const;

  // A polyline through world points (an end-effector trail); empty hides it.
  void setTrail(const std::vector<std::array<double, 3>>& points);

  // Replaces every overlay; an empty list clears them.
  void setOverlays(const std::vector<Overlay>& overlays);
  [[nodiscard]] std::size_t overlayCount() const;

  // Shows a drag handle on the named object, or on a robot's (or piece of
  // furniture's) base: three arrows that translate along the world axes and
  // three rings that rotate about them. Dragging it emits poseDragged; the
  // receiver moves the part (setState), and the handle follows. "" or an
  // unknown name hides it. Left drags elsewhere still orbit.
  void setManipulated(const std::string& name);
  [[nodiscard]] const std::string& manipulated() const;
  // The handle's part at `pos` ("tx", "ty", "tz", "rx", "ry", "rz") or "".
  [[nodiscard]] QString handleAt(const QPointF& pos);
  // World position of the handle's origin and the length of its arrows,
  // for tests that drag it.
  [[nodiscard]] std::optional<std::array<double, 4>> handleFrame() const;

  // What the scene is about (see scene_story.hpp). The framing view then
  // shows the robot and the goal's objects, from above and from the side
  // where the fewest static bodies stand in front of them (behind the
  // robot when several sides are as good), instead of the whole scene; the
  // goal's objects are drawn in their own colour (kGoalColour) and the
  // named parts get labels when labels are shown. An empty story: the
  // whole scene from a 3/4 view. Kept across setScene; re-frames the view.
  void setStory(const SceneStory& story);
  [[nodiscard]] const SceneStory& story() const;

  // Back to the framing view (the story's, see setStory; else the 3/4 view
  // that frames the whole scene).
  void resetView();
  // F: frames the highlighted parts, else the part with the handle, else
  // the story, keeping the current view direction.
  void frameSelected();
  // While on, every setState moves the camera by as much as the story's
  // robot's base moved, so that the robot stays where it is on screen
  // during playback. Off by default.
  void setFollowRobot(bool on);
  [[nodiscard]] bool followsRobot() const;
  // Places the camera at `eye` looking at `centre` (z up).
  void lookAt(const std::array<double, 3>& eye, const std::array<double, 3>& centre);
  // The world point drawn at `pos`: on the first body under it, else on the
  // ground (z = 0); nullopt when the ray misses both. Wheel zoom moves the
  // camera towards this point, which therefore stays under the cursor.
  [[nodiscard]] std::optional<std::array<double, 3>> worldAt(const QPointF& pos);
  // World bounds of the named parts as drawn now (nullopt: none known).
  [[nodiscard]] std::optional<WorldBox> bounds(const std::vector<std::string>& names) const;

  // Static bodies (objects that are not movable, and not the goal's)
  // between the camera and the story's robot or goal objects are drawn
  // faded and are not picked while they hide them. On by default.
  void setFadeOccluders(bool on);
  // The bodies faded in the last frame drawn.
  [[nodiscard]] std::vector<std::string> fadedParts() const;

  // Names over the story's named parts (all robots, furniture and objects
  // when the story names none), the goal's in the goal colour.
  void setLabelsShown(bool on);
  [[nodiscard]] bool labelsShown() const;
  // The collision geometry instead of the visual one, for every link and
  // object.
  void setCollisionGeometryShown(bool on);
  [[nodiscard]] bool collisionGeometryShown() const;
  // RGB axes (x, y, z) at every link's and object's frame.
  void setFramesShown(bool on);
  [[nodiscard]] bool framesShown() const;

  // Whether a click may put a move handle on the part (a "robot/link" name
  // counts as its robot): robots and movable objects; never static objects
  // (walls, tables) or articulated furniture (a door), which the Scene
  // panel still places.
  [[nodiscard]] bool isMovable(const std::string& name) const;

  // A strip across the top of the view ("Viewing attempt ..."), with a
  // button that clears it; "" hides it.
  void setBanner(const QString& text);
  [[nodiscard]] QString banner() const;
  [[nodiscard]] QToolButton* bannerClearButton() const;
  // The same view direction, framing only the named parts (a robot, the
  // colliding links of a failure); the whole scene when none is known.
  // `fromAbove`: looking nearly straight down instead, so that walls in a
  // building do not hide what is framed.
  void focusOn(const std::vector<std::string>& names, bool fromAbove = false);

  // The part drawn at `pos` (widget coordinates): "robot/link", an object
  // name, or "" for nothing (the grid and the trail are never picked).
  [[nodiscard]] QString pickAt(const QPointF& pos);
  // Where a world point is drawn, in widget coordinates, or nullopt when it
  // is behind the camera. For overlays and tests.
  [[nodiscard]] std::optional<QPointF> project(const std::array<double, 3>& world) const;

  // Triangles of the meshes as drawn (after simplification, counted once
  // per link or object that shows them); primitives are not counted.
  [[nodiscard]] std::size_t drawnMeshTriangles() const;

  // The current picture (renders a frame first).
  [[nodiscard]] QImage grab();

 Q_SIGNALS:
  // A left click without drag: the name of what is under the cursor, or ""
  // (see pickAt).
  void picked(QString name);
  // The handle was dragged: the new world pose of `name` (URDF roll, pitch,
  // yaw); `finished` on the release that ends the drag.
  void poseDragged(QString name, double x, double y, double z, double roll, double pitch,
                   double yaw, bool finished);
  // The banner's clear button was pressed (the banner is hidden first).
  void bannerCleared();

 protected:
  void initializeGL() override;
  void resizeGL(int w, int h) override;
  void paintGL() override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;

 private:
  // One step of a handle drag: emits the pose the cursor at `pos` gives.
  void dragTo(const QPointF& pos, bool finished);

  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tasp::widgets

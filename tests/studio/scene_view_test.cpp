// SceneView under a real X server and Mesa's software OpenGL: the shipped
// Spot and dual-iiwa scenes render, follow a SceneState, highlight links,
// draw a trail and report clicks. Screenshots go to TASP_ARTIFACTS for a
// human to look at.

#include <QApplication>
#include <QElapsedTimer>
#include <QSignalSpy>
#include <QToolButton>
#include <QtTest/QtTest>

#include <cmath>
#include <memory>
#include <string>

#include "image_compare.hpp"
#include "tasp/project/project.hpp"
#include "tasp/scene/scene_file.hpp"
#include "tasp/widgets/scene_story.hpp"
#include "tasp/widgets/scene_view.hpp"

using tasp::scene::SceneState;
using tasp::scene::Transform;
using tasp::widgets::SceneView;

namespace {

std::shared_ptr<const tasp::scene::Scene> load(const std::string& file,
                                               tasp::scene::MeshCache& meshes) {
  auto r = tasp::scene::loadScene(std::string(TASP_PROJECTS) + "/scenes/" + file, meshes);
  if (!r.scene) qWarning("%s", r.diagnostics.formatAll().c_str());
  return r.scene;
}

void save(const QImage& image, const char* name) {
  const QString path = QString(TASP_ARTIFACTS) + "/" + name;
  QVERIFY2(image.save(path), qPrintable(path));
}

int distinctColours(const QImage& image) {
  QSet<QRgb> colours;
  for (int y = 0; y < image.height(); y += 2)
    for (int x = 0; x < image.width(); x += 2) colours.insert(image.pixel(x, y) & 0xFFFFFF);
  return static_cast<int>(colours.size());
}

using tasp::guitest::differingPixels;

// The highlight colour: strongly red, little green or blue.
int redPixels(const QImage& image) {
  int n = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) {
      const QRgb p = image.pixel(x, y);
      if (qRed(p) > 140 && qRed(p) > 2 * qGreen(p) && qRed(p) > 2 * qBlue(p)) ++n;
    }
  return n;
}

// The trail colour: yellow.
int yellowPixels(const QImage& image) {
  int n = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) {
      const QRgb p = image.pixel(x, y);
      if (qRed(p) > 200 && qGreen(p) > 170 && qBlue(p) < 110) ++n;
    }
  return n;
}

std::array<double, 3> linkOrigin(const SceneState& state, int robot, const char* link) {
  const auto& model = *state.scene().robots[static_cast<std::size_t>(robot)].model;
  const auto index = model.findLink(link);
  if (!index) return {0, 0, 0};
  const auto t = state.linkPose(robot, *index).translation;
  return {t.x, t.y, t.z};
}

// Where the box's eight corners are drawn: their bounding rectangle on
// screen, or an empty one when a corner is behind the camera.
QRectF projectedBox(const SceneView& view, const tasp::widgets::WorldBox& b) {
  double x0 = 1e9, y0 = 1e9, x1 = -1e9, y1 = -1e9;
  for (int i = 0; i < 8; ++i) {
    const auto p = view.project({b[(i & 1) ? 3 : 0], b[(i & 2) ? 4 : 1], b[(i & 4) ? 5 : 2]});
    if (!p) return {};
    x0 = std::min(x0, p->x());
    y0 = std::min(y0, p->y());
    x1 = std::max(x1, p->x());
    y1 = std::max(y1, p->y());
  }
  return QRectF(QPointF(x0, y0), QPointF(x1, y1));
}

QPointF centreOf(const SceneView& view, const tasp::widgets::WorldBox& b) {
  return view.project({(b[0] + b[3]) / 2, (b[1] + b[4]) / 2, (b[2] + b[5]) / 2})
      .value_or(QPointF());
}

// Pure axis colours (the frames' x, y and z lines), which no lit surface of
// the muted palette reaches.
int axisPixels(const QImage& image) {
  int n = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) {
      const QRgb p = image.pixel(x, y);
      const int r = qRed(p), g = qGreen(p), b = qBlue(p);
      if ((r > 200 && g < 90 && b < 90) || (g > 200 && r < 90 && b < 90) ||
          (b > 200 && r < 120 && g < 160))
        ++n;
    }
  return n;
}

}  // namespace

class SceneViewTest : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void initTestCase() {
    spot_ = load("spot_two_rooms.yaml", meshes_);
    dual_ = load("dual_iiwa_table.yaml", meshes_);
    QVERIFY(spot_);
    QVERIFY(dual_);
  }

  void spotScene() {
    SceneView view;
    view.resize(800, 600);
    view.setScene(spot_);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    QCOMPARE(view.scene(), spot_);

    const QImage initial = view.grab();
    save(initial, "scene_view_spot.png");
    QCOMPARE(initial.size(), QSize(800, 600) * view.devicePixelRatio());
    QVERIFY2(distinctColours(initial) > 100, "the picture is (nearly) one colour");
    const int redBefore = redPixels(initial);

    // z is up on the screen: a point above Spot's body is drawn higher.
    const int spot = *spot_->findRobot("spot");
    SceneState state(spot_);
    const auto body = linkOrigin(state, spot, "body");
    const auto at = view.project(body);
    const auto above = view.project({body[0], body[1], body[2] + 1.0});
    QVERIFY(at && above);
    QVERIFY(above->y() < at->y() - 20);
    QVERIFY(QRectF(0, 0, 800, 600).contains(*at));

    // A click on Spot's body names a Spot link; a click on the background
    // names nothing.
    QSignalSpy spy(&view, &SceneView::picked);
    QTest::mouseClick(&view, Qt::LeftButton, Qt::NoModifier, at->toPoint());
    QCOMPARE(spy.count(), 1);
    const QString hit = spy.takeFirst().at(0).toString();
    QVERIFY2(hit.startsWith("spot/"), qPrintable(hit));
    QCOMPARE(initial.pixel(1, 1) & 0xFFFFFF, initial.pixel(2, 2) & 0xFFFFFF);
    QCOMPARE(view.pickAt(QPointF(1, 1)), QString());

    // Moving the base 1.5 m moves the picture.
    const Transform base = state.basePose(spot);
    state.setBasePose(spot,
                      Transform::fromTranslation(base.translation + tasp::scene::Vec3{0, 1.5, 0}));
    view.setState(state);
    const QImage moved = view.grab();
    save(moved, "scene_view_spot_moved.png");
    const int changed = differingPixels(initial, moved);
    QVERIFY2(changed > 1500, qPrintable(QString::number(changed)));
    const auto movedAt = view.project(linkOrigin(state, spot, "body"));
    QVERIFY(movedAt);
    QCOMPARE(view.pickAt(*movedAt).section('/', 0, 0), QString("spot"));
    QVERIFY(view.pickAt(*at) != hit);  // Spot left that spot

    // Highlighting the body makes red pixels appear; clearing removes them.
    view.setHighlighted({"spot/body"});
    QCOMPARE(view.highlighted(), std::vector<std::string>{"spot/body"});
    const QImage lit = view.grab();
    save(lit, "scene_view_spot_highlight.png");
    const int redLit = redPixels(lit);
    // The whole two-room scene is framed, so Spot's body covers only a few
    // hundred pixels here.
    QVERIFY2(redLit > redBefore + 200, qPrintable(QString("%1 -> %2").arg(redBefore).arg(redLit)));
    view.setHighlighted({});
    QCOMPARE(redPixels(view.grab()), redPixels(moved));

    // Close up: focusing on Spot fills the view with it.
    view.focusOn({"spot"});
    const QImage close = view.grab();
    save(close, "scene_view_spot_close.png");
    const auto closeAt = view.project(linkOrigin(state, spot, "body"));
    QVERIFY(closeAt && QRectF(0, 0, 800, 600).contains(*closeAt));
    QVERIFY(view.pickAt(*closeAt).startsWith("spot/"));
    view.setHighlighted({"spot/body"});
    const QImage closeLit = view.grab();
    save(closeLit, "scene_view_spot_close_highlight.png");
    QVERIFY(redPixels(closeLit) > redPixels(close) + 5000);
    view.setHighlighted({});
    view.resetView();
    QCOMPARE(differingPixels(view.grab(), moved), 0);

    // A whole piece of furniture by its name, and unknown names ignored.
    view.setHighlighted({"d1", "no_such/link"});
    QVERIFY(redPixels(view.grab()) > redBefore + 500);
    view.setHighlighted({});

    // A trail around the body is drawn in yellow; an empty one hides it.
    std::vector<std::array<double, 3>> trail;
    const auto c = linkOrigin(state, spot, "body");
    for (int i = 0; i <= 64; ++i) {
      const double a = 2 * 3.14159265358979 * i / 64;
      trail.push_back({c[0] + 0.8 * std::cos(a), c[1] + 0.8 * std::sin(a), c[2] + 0.5});
    }
    const int yellowBefore = yellowPixels(view.grab());
    view.setTrail(trail);
    const QImage withTrail = view.grab();
    save(withTrail, "scene_view_spot_trail.png");
    QVERIFY(yellowPixels(withTrail) > yellowBefore + 150);
    view.setTrail({});
    QCOMPARE(yellowPixels(view.grab()), yellowBefore);

    // Opening the door (furniture follows its configuration).
    const int door = *spot_->findRobot("d1");
    SceneState open = state;
    open.setVariable(door, 0, 1.57);
    view.setState(open);
    QVERIFY(differingPixels(moved, view.grab()) > 1000);
  }

  void dualIiwaScene() {
    SceneView view;
    view.resize(800, 600);
    view.setScene(dual_);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    const QImage image = view.grab();
    save(image, "scene_view_dual_iiwa.png");
    QVERIFY(distinctColours(image) > 100);
    // The arms' visual meshes (over 400 000 triangles) are drawn simplified.
    qInfo("dual iiwa: %zu mesh triangles drawn", view.drawnMeshTriangles());
    QVERIFY(view.drawnMeshTriangles() > 20000);
    QVERIFY(view.drawnMeshTriangles() < 200000);

    SceneState state(dual_);
    const int dual = *dual_->findRobot("dual");
    const auto p = view.project(linkOrigin(state, dual, "left_iiwa_link_4"));
    QVERIFY(p);
    QVERIFY2(view.pickAt(*p).startsWith("dual/"), qPrintable(view.pickAt(*p)));

    // Bending the left arm changes the picture.
    const auto& model = *dual_->robots[static_cast<std::size_t>(dual)].model;
    const auto v = model.findVariable("left_iiwa_joint_2");
    QVERIFY(v);
    state.setVariable(dual, static_cast<int>(*v), 1.0);
    view.setState(state);
    const QImage bent = view.grab();
    save(bent, "scene_view_dual_iiwa_bent.png");
    QVERIFY(differingPixels(image, bent) > 1000);

    view.focusOn({"dual"});
    save(view.grab(), "scene_view_dual_iiwa_close.png");
    view.resetView();

    view.setHighlighted({"table"});
    const QImage table = view.grab();
    save(table, "scene_view_dual_iiwa_table.png");
    QVERIFY(redPixels(table) > redPixels(bent) + 1000);
  }

  // Frame rates at the studio's usual size, for the record (no assertion:
  // the machine is shared).
  void frameRate() {
    for (const auto& [name, scene] : {std::pair{"spot", spot_}, std::pair{"dual iiwa", dual_}}) {
      SceneView view;
      view.resize(1280, 800);
      QElapsedTimer build;
      build.start();
      view.setScene(scene);
      const qint64 buildMs = build.elapsed();
      view.show();
      QVERIFY(QTest::qWaitForWindowExposed(&view));
      (void)view.grab();
      QElapsedTimer timer;
      timer.start();
      constexpr int kFrames = 10;
      for (int i = 0; i < kFrames; ++i) (void)view.grab();
      const double fps = kFrames * 1000.0 / std::max<qint64>(1, timer.elapsed());
      // setState is called at 60 Hz while scrubbing: time it without drawing.
      SceneState state(scene);
      timer.restart();
      for (int i = 0; i < 1000; ++i) {
        state.setBasePose(0, Transform::planar(0.001 * i, 0, 0, 0.5));
        view.setState(state);
      }
      const double stateUs = timer.nsecsElapsed() / 1000.0 / 1000;
      qInfo(
          "%s at 1280x800: setScene %lld ms, %.1f frames/s (grab included), %zu mesh "
          "triangles, setState %.1f us",
          name, buildMs, fps, view.drawnMeshTriangles(), stateUs);
    }
  }

  // The mouse drives the trackball: a wheel step zooms, a drag turns the
  // view (and is not a click), Space goes back to the framing view.
  void mouse() {
    SceneView view;
    view.resize(800, 600);
    view.setScene(dual_);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    const QImage start = view.grab();
    const auto spread = [&view] {
      const auto a = view.project({0, -0.4, 0.5}), b = view.project({0, 0.4, 0.5});
      return a && b ? std::hypot(a->x() - b->x(), a->y() - b->y()) : 0.0;
    };
    const double before = spread();
    QVERIFY(before > 10);

    const QPointF centre(400, 300);
    for (int i = 0; i < 3; ++i) {
      QWheelEvent wheel(centre, view.mapToGlobal(centre), QPoint(), QPoint(0, 120), Qt::NoButton,
                        Qt::NoModifier, Qt::NoScrollPhase, false);
      QApplication::sendEvent(&view, &wheel);
    }
    (void)view.grab();
    QVERIFY2(spread() > before * 1.1, qPrintable(QString("%1 -> %2").arg(before).arg(spread())));

    QSignalSpy spy(&view, &SceneView::picked);
    const auto send = [&view](QEvent::Type type, QPointF p, Qt::MouseButton button,
                              Qt::MouseButtons buttons) {
      QMouseEvent e(type, p, view.mapToGlobal(p), button, buttons, Qt::NoModifier);
      QApplication::sendEvent(&view, &e);
    };
    send(QEvent::MouseButtonPress, {300, 300}, Qt::LeftButton, Qt::LeftButton);
    for (int x = 310; x <= 500; x += 10)
      send(QEvent::MouseMove, {double(x), 300}, Qt::NoButton, Qt::LeftButton);
    send(QEvent::MouseButtonRelease, {500, 300}, Qt::LeftButton, Qt::NoButton);
    const QImage turned = view.grab();
    save(turned, "scene_view_dual_iiwa_turned.png");
    QCOMPARE(spy.count(), 0);
    QVERIFY(differingPixels(start, turned) > 5000);

    QTest::keyClick(&view, Qt::Key_Space);
    QCOMPARE(differingPixels(view.grab(), start), 0);
  }

  // The default camera of a project tells its story: Spot and the board
  // its goal names are both in the picture, large enough to see, and not
  // hidden (what is under their centres is them), the board in the goal
  // colour.
  void storyCamera() {
    tasp::scene::MeshCache meshes;
    const auto loaded = tasp::project::loadProject(
        std::string(TASP_PROJECTS) + "/spot-erase-board/project.yaml", meshes);
    QVERIFY(loaded.ok());
    const tasp::widgets::SceneStory story = tasp::widgets::storyOf(loaded);
    QCOMPARE(QString::fromStdString(story.robot), QString("spot"));
    QCOMPARE(story.goal, std::vector<std::string>{"b1"});
    QVERIFY(std::find(story.named.begin(), story.named.end(), "e1") != story.named.end());

    SceneView view;
    view.resize(800, 600);
    view.setScene(loaded.scene);
    view.setStory(story);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    const QImage image = view.grab();
    save(image, "scene_view_story.png");
    const QRectF viewport(0, 0, 800, 600);
    const auto robot = view.bounds({"spot"});
    const auto board = view.bounds({"b1"});
    QVERIFY(robot && board);
    const QRectF r = projectedBox(view, *robot), b = projectedBox(view, *board);
    QVERIFY2(viewport.contains(r) && viewport.contains(b),
             qPrintable(QString("spot %1,%2 %3x%4, board %5,%6 %7x%8")
                            .arg(r.x())
                            .arg(r.y())
                            .arg(r.width())
                            .arg(r.height())
                            .arg(b.x())
                            .arg(b.y())
                            .arg(b.width())
                            .arg(b.height())));
    // Spot was 30 px tall in the whole-scene view; the board is 0.8 m wide.
    QVERIFY2(r.height() > 100 && std::max(b.width(), b.height()) > 60,
             qPrintable(QString("spot %1 px tall, board %2x%3 px")
                            .arg(r.height())
                            .arg(b.width())
                            .arg(b.height())));
    SceneState state(loaded.scene);
    const auto body = view.project(linkOrigin(state, 0, "body"));
    QVERIFY(body);
    QVERIFY2(view.pickAt(*body).startsWith("spot/"), qPrintable(view.pickAt(*body)));
    const QPointF bc = centreOf(view, *board);
    QCOMPARE(view.pickAt(bc), QString("b1"));
    const QRgb p = image.pixel((bc * image.devicePixelRatio()).toPoint());
    QVERIFY2(qGreen(p) > qRed(p) + 30 && qGreen(p) > qBlue(p) + 30,
             qPrintable(QString("board pixel %1").arg(p & 0xFFFFFF, 6, 16)));
    // Space frames the story again after the user turned away.
    view.lookAt({10, 10, 10}, {0, 0, 0});
    QTest::keyClick(&view, Qt::Key_Space);
    QCOMPARE(differingPixels(view.grab(), image), 0);
  }

  // F frames what is selected; follow keeps the robot still on screen;
  // the wheel zooms towards the point under the cursor.
  void frameFollowZoom() {
    SceneView view;
    view.resize(800, 600);
    view.setScene(spot_);
    view.setStory({"spot", {}, {}});
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    (void)view.grab();
    view.setHighlighted({"cabinet"});
    QTest::keyClick(&view, Qt::Key_F);
    save(view.grab(), "scene_view_frame_selected.png");
    const auto cabinet = view.bounds({"cabinet"});
    QVERIFY(cabinet);
    const QRectF c = projectedBox(view, *cabinet);
    QVERIFY(QRectF(0, 0, 800, 600).contains(c));
    QVERIFY2(std::max(c.width() / 800, c.height() / 600) > 0.6,
             qPrintable(QString("%1x%2").arg(c.width()).arg(c.height())));
    QVERIFY((c.center() - QPointF(400, 300)).manhattanLength() < 60);
    view.setHighlighted({});

    // Follow: the base moves 1 m, Spot's body stays where it was drawn.
    view.resetView();
    SceneState state(spot_);
    const int spot = *spot_->findRobot("spot");
    const auto before = view.project(linkOrigin(state, spot, "body"));
    view.setFollowRobot(true);
    QVERIFY(view.followsRobot());
    const Transform base = state.basePose(spot);
    state.setBasePose(spot,
                      Transform::fromTranslation(base.translation + tasp::scene::Vec3{1, 0.5, 0}));
    view.setState(state);
    const auto followed = view.project(linkOrigin(state, spot, "body"));
    QVERIFY(before && followed);
    QVERIFY2((*followed - *before).manhattanLength() < 1.5, qPrintable(QString("%1,%2 -> %3,%4")
                                                                           .arg(before->x())
                                                                           .arg(before->y())
                                                                           .arg(followed->x())
                                                                           .arg(followed->y())));
    view.setFollowRobot(false);
    state.setBasePose(spot, base);
    view.setState(state);
    const auto left = view.project(linkOrigin(state, spot, "body"));
    QVERIFY(left && (*left - *followed).manhattanLength() > 20);

    // Zoom to the cursor, away from the centre of the view.
    view.resetView();
    (void)view.grab();
    const QPointF cursor(180, 420);
    const auto under = view.worldAt(cursor);
    QVERIFY(under);
    const auto near = view.project(*under);
    QVERIFY(near && (*near - cursor).manhattanLength() < 1.5);
    const std::array<double, 3> aside{(*under)[0] + 0.3, (*under)[1], (*under)[2]};
    const double spreadBefore = (*view.project(aside) - *near).manhattanLength();
    for (int i = 0; i < 3; ++i) {
      QWheelEvent wheel(cursor, view.mapToGlobal(cursor), QPoint(), QPoint(0, 120), Qt::NoButton,
                        Qt::NoModifier, Qt::NoScrollPhase, false);
      QApplication::sendEvent(&view, &wheel);
    }
    save(view.grab(), "scene_view_zoomed_to_cursor.png");
    const auto after = view.project(*under);
    QVERIFY(after);
    QVERIFY2((*after - cursor).manhattanLength() < 1.5,
             qPrintable(QString("%1,%2").arg(after->x()).arg(after->y())));
    QVERIFY((*view.project(aside) - *after).manhattanLength() > spreadBefore * 1.3);
  }

  // A wall between the camera and Spot is faded while it hides Spot: Spot
  // is drawn and picked through it; walls elsewhere are left alone.
  void wallsInFrontFade() {
    SceneView view;
    view.resize(800, 600);
    view.setScene(spot_);
    view.setStory({"spot", {}, {}});
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    SceneState state(spot_);
    const auto body = linkOrigin(state, *spot_->findRobot("spot"), "body");
    // Spot stands at x = -2, the west wall at x = -4.05: look from x = -7.
    view.lookAt({-7, 0, 1.2}, body);
    const QImage faded = view.grab();
    save(faded, "scene_view_wall_faded.png");
    const auto faded1 = view.fadedParts();
    QVERIFY(std::find(faded1.begin(), faded1.end(), "wall_west") != faded1.end());
    QVERIFY(std::find(faded1.begin(), faded1.end(), "wall_east") == faded1.end());
    const auto at = view.project(body);
    QVERIFY(at);
    QVERIFY2(view.pickAt(*at).startsWith("spot/"), qPrintable(view.pickAt(*at)));

    view.setFadeOccluders(false);
    const QImage hidden = view.grab();
    save(hidden, "scene_view_wall_not_faded.png");
    QVERIFY(view.fadedParts().empty());
    QCOMPARE(view.pickAt(*at), QString("wall_west"));
    QVERIFY2(differingPixels(faded, hidden) > 3000,
             qPrintable(QString::number(differingPixels(faded, hidden))));
    // Moving round to the open side: nothing is faded any more.
    view.setFadeOccluders(true);
    view.lookAt({-2, -3.5, 2.0}, body);
    (void)view.grab();
    QVERIFY2(view.fadedParts().empty(),
             view.fadedParts().empty() ? "" : view.fadedParts()[0].c_str());
  }

  // Labels, the collision geometry and the frames' axes, each a toggle
  // that changes the picture and, turned off, gives the same picture back.
  void displayToggles() {
    SceneView view;
    view.resize(800, 600);
    view.setScene(spot_);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    view.focusOn({"spot", "cabinet"});
    const QImage plain = view.grab();

    view.setLabelsShown(true);
    QVERIFY(view.labelsShown());
    const QImage labelled = view.grab();
    save(labelled, "scene_view_labels.png");
    const auto cabinet = view.bounds({"cabinet"});
    QVERIFY(cabinet);
    const QRectF around = projectedBox(view, *cabinet).adjusted(-80, -80, 80, 80);
    int near = 0;
    for (int y = std::max(0, int(around.top())); y < std::min(600, int(around.bottom())); ++y)
      for (int x = std::max(0, int(around.left())); x < std::min(800, int(around.right())); ++x)
        if (plain.pixel(x, y) != labelled.pixel(x, y)) ++near;
    QVERIFY2(near > 40, qPrintable(QString::number(near)));
    view.setLabelsShown(false);
    QCOMPARE(differingPixels(view.grab(), plain), 0);

    // Spot's collision meshes are coarser hulls of its visual ones: seen
    // close up.
    view.focusOn({"spot"});
    const QImage visual = view.grab();
    const std::size_t visualTriangles = view.drawnMeshTriangles();
    view.setCollisionGeometryShown(true);
    QVERIFY(view.collisionGeometryShown());
    const QImage collision = view.grab();
    save(visual, "scene_view_visual_close.png");
    save(collision, "scene_view_collision.png");
    QVERIFY(view.drawnMeshTriangles() != visualTriangles);
    QVERIFY2(differingPixels(collision, visual) > 1000,
             qPrintable(QString::number(differingPixels(collision, visual))));
    view.setCollisionGeometryShown(false);
    QCOMPARE(view.drawnMeshTriangles(), visualTriangles);
    QCOMPARE(differingPixels(view.grab(), visual), 0);
    view.focusOn({"spot", "cabinet"});

    view.setFramesShown(true);
    QVERIFY(view.framesShown());
    const QImage axes = view.grab();
    save(axes, "scene_view_frames.png");
    QVERIFY2(axisPixels(axes) > axisPixels(plain) + 100,
             qPrintable(QString("%1 -> %2").arg(axisPixels(plain)).arg(axisPixels(axes))));
    view.setFramesShown(false);
    QCOMPARE(differingPixels(view.grab(), plain), 0);
  }

  // Which parts a click may put a move handle on: robots and movable
  // objects, not walls, tables or doors.
  void onlyMovablePartsAreMovable() {
    tasp::scene::MeshCache meshes;
    const auto loaded = tasp::project::loadProject(
        std::string(TASP_PROJECTS) + "/spot-erase-board/project.yaml", meshes);
    QVERIFY(loaded.scene);
    SceneView view;
    view.setScene(loaded.scene);
    QVERIFY(view.isMovable("e1"));  // movable: true
    QVERIFY(view.isMovable("spot"));
    QVERIFY(view.isMovable("spot/body"));
    QVERIFY(!view.isMovable("wall_s"));
    QVERIFY(!view.isMovable("f1"));
    QVERIFY(!view.isMovable("d1"));
    QVERIFY(!view.isMovable("d1/panel"));
    QVERIFY(!view.isMovable("no_such_part"));
  }

  // The banner over the view, and its clear button.
  void banner() {
    SceneView view;
    view.resize(640, 480);
    view.setScene(spot_);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    QVERIFY(view.banner().isEmpty());
    view.setBanner("Viewing attempt: (goto dock b1) step 2, sample 1");
    QCOMPARE(view.banner(), QString("Viewing attempt: (goto dock b1) step 2, sample 1"));
    QVERIFY(view.bannerClearButton() && view.bannerClearButton()->isVisible());
    QSignalSpy cleared(&view, &SceneView::bannerCleared);
    QTest::mouseClick(view.bannerClearButton(), Qt::LeftButton);
    QCOMPARE(cleared.count(), 1);
    QVERIFY(view.banner().isEmpty());
    QVERIFY(!view.bannerClearButton()->isVisible());
  }

  // A view that never got a GL context, and one whose scene is cleared.
  void lifetimes() {
    {
      SceneView hidden;
      hidden.setScene(dual_);
      hidden.setHighlighted({"dual"});
      QCOMPARE(hidden.pickAt(QPointF(10, 10)), QString());
    }
    SceneView view;
    view.resize(320, 240);
    view.setScene(spot_);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    (void)view.grab();
    view.setScene(nullptr);
    view.setState(SceneState(spot_));  // ignored: no scene
    const QImage empty = view.grab();
    QCOMPARE(view.drawnMeshTriangles(), std::size_t{0});
    QCOMPARE(view.pickAt(QPointF(160, 120)), QString());
    QVERIFY(!empty.isNull());
  }

 private:
  tasp::scene::MeshCache meshes_;
  std::shared_ptr<const tasp::scene::Scene> spot_, dual_;
};

QTEST_MAIN(SceneViewTest)
#include "scene_view_test.moc"

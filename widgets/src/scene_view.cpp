#include "tasp/widgets/scene_view.hpp"

#include <QHBoxLayout>
#include <QKeyEvent>
#include <QLabel>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QToolButton>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <unordered_map>
#include <utility>

// OSG's headers are included as system headers by CMake; the pragmas cover
// the warnings GCC still reports from inline code they expand into ours.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wold-style-cast"
#pragma GCC diagnostic ignored "-Wshadow"
#pragma GCC diagnostic ignored "-Wpedantic"
#include <osg/BlendFunc>
#include <osg/ComputeBoundsVisitor>
#include <osg/Depth>
#include <osg/GLObjects>
#include <osg/Geode>
#include <osg/Geometry>
#include <osg/LightModel>
#include <osg/LineWidth>
#include <osg/Material>
#include <osg/MatrixTransform>
#include <osg/ShapeDrawable>
#include <osgGA/TrackballManipulator>
#include <osgText/Text>
#include <osgUtil/LineSegmentIntersector>
#include <osgUtil/PolytopeIntersector>
#include <osgUtil/SmoothingVisitor>
#include <osgViewer/Viewer>
#pragma GCC diagnostic pop

#include "scene_display_mesh.hpp"
#include "tasp/scene/scene.hpp"

namespace tasp::widgets {
namespace {

namespace ts = tasp::scene;

// Visual meshes above this many triangles are drawn simplified. The dual
// iiwa has 16 arm meshes of 26 000 to 43 000 triangles; at 4 000 each the
// whole bimanual scene stays under 100 000 triangles, about 25 frames a
// second in Mesa's llvmpipe on one core.
constexpr std::size_t kMaxMeshTriangles = 2000;

// Node masks: what picking sees, and what it skips (grid, trail).
constexpr osg::Node::NodeMask kPickableMask = 0x1;
constexpr osg::Node::NodeMask kDecorationMask = 0x2;
// The drag handle: picked on its own, before anything else.
constexpr osg::Node::NodeMask kHandleMask = 0x4;

// Static bodies faded because they hide the story: drawn, bounded, never
// picked (picking traverses kPickableMask only).
constexpr osg::Node::NodeMask kFadedMask = 0x8;
// What bounds are computed over: bodies, faded or not; not the grid, the
// labels, the frames' axes or the handle.
constexpr osg::Node::NodeMask kBodyMask = kPickableMask | kFadedMask;

// The goal's objects: a clear green, unlike the muted palette, the
// red-orange highlight and the blue envelopes.
constexpr std::array<float, 3> kGoalColour{0.22f, 0.80f, 0.32f};
// How much of a faded wall is left.
constexpr float kFadedAlpha = 0.18f;

// Vertical field of view of the camera, degrees.
constexpr double kFovY = 35.0;

// Muted colours, one per robot, piece of furniture or object in scene
// order. None of them is red-dominant, so the highlight colour stands out.
constexpr std::array<std::array<float, 3>, 8> kPalette{{{0.56f, 0.63f, 0.72f},
                                                        {0.63f, 0.71f, 0.56f},
                                                        {0.80f, 0.74f, 0.60f},
                                                        {0.62f, 0.58f, 0.72f},
                                                        {0.53f, 0.69f, 0.69f},
                                                        {0.74f, 0.68f, 0.52f},
                                                        {0.68f, 0.68f, 0.64f},
                                                        {0.52f, 0.60f, 0.54f}}};

// Our Transform maps column vectors (x' = R x + t); OSG multiplies row
// vectors from the left (x' = x M), so M holds R transposed and t in its
// last row.
osg::Matrixd toOsg(const ts::Transform& t) {
  const ts::Mat3& r = t.rotation;
  return osg::Matrixd(r(0, 0), r(1, 0), r(2, 0), 0.0,  //
                      r(0, 1), r(1, 1), r(2, 1), 0.0,  //
                      r(0, 2), r(1, 2), r(2, 2), 0.0,  //
                      t.translation.x, t.translation.y, t.translation.z, 1.0);
}

osg::ref_ptr<osg::Material> makeMaterial(const std::array<float, 3>& c) {
  osg::ref_ptr<osg::Material> m = new osg::Material;
  const osg::Vec4 diffuse(c[0], c[1], c[2], 1.0f);
  m->setDiffuse(osg::Material::FRONT_AND_BACK, diffuse);
  m->setAmbient(osg::Material::FRONT_AND_BACK, diffuse * 0.45f);
  m->setSpecular(osg::Material::FRONT_AND_BACK, osg::Vec4(0.18f, 0.18f, 0.18f, 1.0f));
  m->setShininess(osg::Material::FRONT_AND_BACK, 24.0f);
  return m;
}

osg::ref_ptr<osg::Material> makeHighlightMaterial() {
  osg::ref_ptr<osg::Material> m = makeMaterial({1.0f, 0.28f, 0.05f});
  // Emission keeps the highlight bright on faces turned from the light.
  m->setEmission(osg::Material::FRONT_AND_BACK, osg::Vec4(0.45f, 0.08f, 0.0f, 1.0f));
  return m;
}

// A visual mesh as OSG geometry: simplified, with per-vertex normals that
// are smooth within 40 degrees and split along sharper creases (flat
// normals would show the facets of curved casings, smooth ones would round
// off box edges).
osg::ref_ptr<osg::Geometry> makeMeshGeometry(const ts::TriangleMesh& mesh, std::size_t& triangles) {
  const detail::DisplayMesh display = detail::makeDisplayMesh(mesh, kMaxMeshTriangles);
  osg::ref_ptr<osg::Vec3Array> vertices = new osg::Vec3Array;
  vertices->reserve(display.vertices.size());
  for (const auto& v : display.vertices) vertices->push_back(osg::Vec3(v[0], v[1], v[2]));
  osg::ref_ptr<osg::DrawElementsUInt> elements = new osg::DrawElementsUInt(GL_TRIANGLES);
  elements->reserve(display.triangles.size() * 3);
  for (const auto& t : display.triangles) {
    elements->push_back(t[0]);
    elements->push_back(t[1]);
    elements->push_back(t[2]);
  }
  osg::ref_ptr<osg::Geometry> geometry = new osg::Geometry;
  geometry->setVertexArray(vertices);
  geometry->addPrimitiveSet(elements);
  osgUtil::SmoothingVisitor::smooth(*geometry, osg::DegreesToRadians(40.0));
  // Vertex buffers: display lists of large meshes are slow to compile in
  // Mesa and gain nothing over VBOs.
  geometry->setUseDisplayList(false);
  geometry->setUseVertexBufferObjects(true);
  triangles = display.triangles.size();
  return geometry;
}

osg::ref_ptr<osg::Geode> makeGrid(double x0, double y0, double x1, double y1) {
  osg::ref_ptr<osg::Vec3Array> v = new osg::Vec3Array;
  for (double x = x0; x <= x1 + 1e-9; x += 1.0) {
    v->push_back(osg::Vec3d(x, y0, 0));
    v->push_back(osg::Vec3d(x, y1, 0));
  }
  for (double y = y0; y <= y1 + 1e-9; y += 1.0) {
    v->push_back(osg::Vec3d(x0, y, 0));
    v->push_back(osg::Vec3d(x1, y, 0));
  }
  osg::ref_ptr<osg::Vec4Array> colour = new osg::Vec4Array;
  colour->push_back(osg::Vec4(0.50f, 0.53f, 0.57f, 1.0f));
  osg::ref_ptr<osg::Geometry> g = new osg::Geometry;
  g->setVertexArray(v);
  g->setColorArray(colour, osg::Array::BIND_OVERALL);
  g->addPrimitiveSet(new osg::DrawArrays(GL_LINES, 0, static_cast<GLsizei>(v->size())));
  osg::ref_ptr<osg::Geode> geode = new osg::Geode;
  geode->addDrawable(g);
  geode->getOrCreateStateSet()->setMode(GL_LIGHTING, osg::StateAttribute::OFF);
  geode->getOrCreateStateSet()->setAttributeAndModes(new osg::LineWidth(1.0f));
  geode->setNodeMask(kDecorationMask);
  return geode;
}

// Frames the box `bounds` from the 3/4 view direction `toEye` (unit): the
// smallest distance at which every corner is inside the view frustum.
std::pair<osg::Vec3d, osg::Vec3d> frame(const osg::BoundingBox& bounds, double aspect,
                                        osg::Vec3d toEye) {
  const osg::Vec3d centre = bounds.center();
  toEye.normalize();
  const osg::Vec3d zUp(0, 0, 1);
  osg::Vec3d right = zUp ^ toEye;  // points to the camera's right
  right.normalize();
  const osg::Vec3d up = toEye ^ right;
  const double tanY = std::tan(osg::DegreesToRadians(kFovY) / 2);
  const double tanX = tanY * std::max(aspect, 0.1);
  double distance = 1.0;
  for (unsigned i = 0; i < 8; ++i) {
    const osg::Vec3d p = osg::Vec3d(bounds.corner(i)) - centre;
    const double depth = p * toEye;  // towards the camera
    distance =
        std::max({distance, depth + std::abs(p * up) / tanY, depth + std::abs(p * right) / tanX});
  }
  distance *= 1.05;  // a margin, so the scene does not touch the border
  return {centre + toEye * distance, centre};
}

// The 3/4 view; or nearly straight down, which no wall stands in front of.
osg::Vec3d defaultDirection(bool fromAbove) {
  return fromAbove ? osg::Vec3d(-0.12, -0.3, 0.95) : osg::Vec3d(-0.55, -0.85, 0.72);
}

// Whether the segment a-b passes through the box (slab test).
bool segmentHitsBox(const osg::Vec3d& a, const osg::Vec3d& b, const osg::BoundingBox& box) {
  double t0 = 0, t1 = 1;
  const osg::Vec3d d = b - a;
  for (int i = 0; i < 3; ++i) {
    const double lo = box._min[i], hi = box._max[i];
    if (std::abs(d[i]) < 1e-12) {
      if (a[i] < lo || a[i] > hi) return false;
      continue;
    }
    double u = (lo - a[i]) / d[i], v = (hi - a[i]) / d[i];
    if (u > v) std::swap(u, v);
    t0 = std::max(t0, u);
    t1 = std::min(t1, v);
    if (t0 > t1) return false;
  }
  return true;
}

// World bounds of a subtree's bodies (not its labels, axes or handle).
osg::BoundingBox bodyBounds(osg::Node& node) {
  osg::ComputeBoundsVisitor cbv;
  cbv.setTraversalMask(kBodyMask);
  node.accept(cbv);
  return cbv.getBoundingBox();
}

// RGB axes of a frame, `length` long: decoration, never picked or bounded.
osg::ref_ptr<osg::Geode> makeAxes(float length);

// Draws a subtree translucent in one colour: blended, sorted back to front
// in the transparent bin, and without writing depth so that what is behind
// it (the object a region surrounds) stays visible.
void makeTranslucent(osg::StateSet* ss, const std::array<float, 4>& rgba) {
  osg::ref_ptr<osg::Material> m = new osg::Material;
  const osg::Vec4 c(rgba[0], rgba[1], rgba[2], rgba[3]);
  m->setDiffuse(osg::Material::FRONT_AND_BACK, c);
  m->setAmbient(osg::Material::FRONT_AND_BACK,
                osg::Vec4(c.r() * 0.5f, c.g() * 0.5f, c.b() * 0.5f, c.a()));
  m->setEmission(osg::Material::FRONT_AND_BACK,
                 osg::Vec4(c.r() * 0.25f, c.g() * 0.25f, c.b() * 0.25f, c.a()));
  // OVERRIDE: the parts a ghost shares with the scene keep their own state.
  ss->setAttributeAndModes(m, osg::StateAttribute::ON | osg::StateAttribute::OVERRIDE);
  ss->setMode(GL_BLEND, osg::StateAttribute::ON);
  ss->setAttributeAndModes(new osg::BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA));
  osg::ref_ptr<osg::Depth> depth = new osg::Depth;
  depth->setWriteMask(false);
  ss->setAttributeAndModes(depth);
  ss->setRenderingHint(osg::StateSet::TRANSPARENT_BIN);
}

osg::ref_ptr<osg::Geometry> makeLines(const std::vector<osg::Vec3>& points,
                                      const std::vector<osg::Vec4>& colours) {
  osg::ref_ptr<osg::Vec3Array> v = new osg::Vec3Array(points.begin(), points.end());
  osg::ref_ptr<osg::Vec4Array> c = new osg::Vec4Array(colours.begin(), colours.end());
  osg::ref_ptr<osg::Geometry> g = new osg::Geometry;
  g->setVertexArray(v);
  g->setColorArray(c, c->size() == 1 ? osg::Array::BIND_OVERALL : osg::Array::BIND_PER_VERTEX);
  g->addPrimitiveSet(new osg::DrawArrays(GL_LINES, 0, static_cast<GLsizei>(v->size())));
  return g;
}

osg::ref_ptr<osg::Geode> makeAxes(float length) {
  const osg::Vec4 red(1, 0.1f, 0.1f, 1), green(0.1f, 1, 0.1f, 1), blue(0.15f, 0.35f, 1, 1);
  osg::ref_ptr<osg::Geode> geode = new osg::Geode;
  geode->addDrawable(makeLines({osg::Vec3(), osg::Vec3(length, 0, 0), osg::Vec3(),
                                osg::Vec3(0, length, 0), osg::Vec3(), osg::Vec3(0, 0, length)},
                               {red, red, green, green, blue, blue}));
  osg::StateSet* ss = geode->getOrCreateStateSet();
  ss->setMode(GL_LIGHTING, osg::StateAttribute::OFF);
  ss->setAttributeAndModes(new osg::LineWidth(2.0f));
  // Inside a link's casing the frame is the point: draw it over the bodies.
  ss->setMode(GL_DEPTH_TEST, osg::StateAttribute::OFF);
  ss->setRenderBinDetails(90, "RenderBin");
  geode->setNodeMask(kDecorationMask);
  return geode;
}

// The font of the labels: DejaVu Sans where Debian puts it, else OSG's
// built-in bitmap font (coarse, but always there).
osg::ref_ptr<osgText::Font> labelFont() {
  static osg::ref_ptr<osgText::Font> font = [] {
    osg::ref_ptr<osgText::Font> f =
        osgText::readRefFontFile("/usr/share/fonts/truetype/dejavu/DejaVuSans-Bold.ttf");
    return f.valid() ? f : osgText::Font::getDefaultFont();
  }();
  return font;
}

// A torus around the z axis (a rotation ring of the handle), as triangles
// so that picking hits it.
osg::ref_ptr<osg::Geometry> makeRing(float radius, float tube, const osg::Vec4& colour) {
  constexpr int kAround = 64, kTube = 8;
  osg::ref_ptr<osg::Vec3Array> v = new osg::Vec3Array;
  for (int i = 0; i < kAround; ++i) {
    const double a = 2 * osg::PI * i / kAround;
    for (int j = 0; j < kTube; ++j) {
      const double b = 2 * osg::PI * j / kTube;
      const double r = radius + tube * std::cos(b);
      v->push_back(osg::Vec3d(r * std::cos(a), r * std::sin(a), tube * std::sin(b)));
    }
  }
  osg::ref_ptr<osg::DrawElementsUInt> e = new osg::DrawElementsUInt(GL_TRIANGLES);
  auto at = [](int i, int j) {
    return static_cast<unsigned>(((i + kAround) % kAround) * kTube + (j + kTube) % kTube);
  };
  for (int i = 0; i < kAround; ++i)
    for (int j = 0; j < kTube; ++j) {
      for (unsigned k :
           {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j), at(i + 1, j + 1), at(i, j + 1)})
        e->push_back(k);
    }
  osg::ref_ptr<osg::Vec4Array> c = new osg::Vec4Array;
  c->push_back(colour);
  osg::ref_ptr<osg::Geometry> g = new osg::Geometry;
  g->setVertexArray(v);
  g->setColorArray(c, osg::Array::BIND_OVERALL);
  g->addPrimitiveSet(e);
  return g;
}

// The drag handle at unit size: arrows along +x, +y, +z, rings about them,
// red, green and blue. `names` gets each part's pick name.
osg::ref_ptr<osg::MatrixTransform> makeHandle(
    std::unordered_map<const osg::Node*, std::string>& names) {
  osg::ref_ptr<osg::MatrixTransform> handle = new osg::MatrixTransform;
  handle->setNodeMask(kHandleMask);
  osg::StateSet* ss = handle->getOrCreateStateSet();
  ss->setMode(GL_LIGHTING, osg::StateAttribute::OFF);
  // Always on top: a handle hidden inside its object could not be grabbed.
  ss->setMode(GL_DEPTH_TEST, osg::StateAttribute::OFF);
  ss->setRenderBinDetails(100, "RenderBin");
  const std::array<osg::Vec3, 3> axes{osg::Vec3(1, 0, 0), osg::Vec3(0, 1, 0), osg::Vec3(0, 0, 1)};
  const std::array<osg::Vec4, 3> colours{osg::Vec4(0.95f, 0.25f, 0.2f, 1),
                                         osg::Vec4(0.3f, 0.9f, 0.3f, 1),
                                         osg::Vec4(0.3f, 0.5f, 1.0f, 1)};
  const char* letters = "xyz";
  for (std::size_t i = 0; i < 3; ++i) {
    osg::Quat toAxis;
    toAxis.makeRotate(osg::Vec3(0, 0, 1), axes[i]);
    osg::ref_ptr<osg::Geode> arrow = new osg::Geode;
    auto* shaft = new osg::ShapeDrawable(new osg::Cylinder(axes[i] * 0.4f, 0.025f, 0.8f));
    dynamic_cast<osg::Cylinder*>(shaft->getShape())->setRotation(toAxis);
    shaft->setColor(colours[i]);
    // A cone's centre is a quarter of its height above its base.
    auto* tip = new osg::ShapeDrawable(new osg::Cone(axes[i] * 0.85f, 0.07f, 0.2f));
    dynamic_cast<osg::Cone*>(tip->getShape())->setRotation(toAxis);
    tip->setColor(colours[i]);
    arrow->addDrawable(shaft);
    arrow->addDrawable(tip);
    names[arrow.get()] = std::string("t") + letters[i];
    handle->addChild(arrow);

    osg::ref_ptr<osg::MatrixTransform> ringXf =
        new osg::MatrixTransform(osg::Matrixd::rotate(toAxis));
    osg::ref_ptr<osg::Geode> ring = new osg::Geode;
    ring->addDrawable(makeRing(0.6f, 0.018f, colours[i] * 0.85f));
    names[ring.get()] = std::string("r") + letters[i];
    ringXf->addChild(ring);
    handle->addChild(ringXf);
  }
  handle->setNodeMask(0);  // hidden until something is manipulated
  return handle;
}

}  // namespace

struct SceneView::Impl {
  struct RobotNodes {
    osg::ref_ptr<osg::Group> group;  // the whole robot: highlight target
    std::vector<osg::ref_ptr<osg::MatrixTransform>> links;
  };

  // One OSG geometry per TriangleMesh, shared by every link and object that
  // shows it, and kept across setScene calls while the mesh lives (a
  // reloaded scene with the same MeshCache re-uses the simplified copies).
  struct CachedMesh {
    std::weak_ptr<const ts::TriangleMesh> mesh;
    osg::ref_ptr<osg::Geometry> geometry;
    std::size_t triangles = 0;
  };

  osg::ref_ptr<osgViewer::Viewer> viewer;
  osg::ref_ptr<osgViewer::GraphicsWindowEmbedded> window;
  osg::ref_ptr<osgGA::TrackballManipulator> manipulator;
  osg::ref_ptr<osg::Group> root;
  osg::ref_ptr<osg::Group> content;  // robots and objects (pickable)
  osg::ref_ptr<osg::Group> grid;
  osg::ref_ptr<osg::Geode> trail;
  osg::ref_ptr<osg::Material> highlightMaterial = makeHighlightMaterial();

  std::shared_ptr<const ts::Scene> scene;
  std::vector<RobotNodes> robots;
  std::vector<osg::ref_ptr<osg::MatrixTransform>> objects;
  std::unordered_map<const osg::Node*, std::string> pickNames;
  std::map<std::string, osg::ref_ptr<osg::Node>, std::less<>> byName;
  std::vector<std::string> highlighted;
  std::vector<osg::ref_ptr<osg::Node>> highlightedNodes;
  std::unordered_map<const ts::TriangleMesh*, CachedMesh> meshes;
  std::size_t drawnTriangles = 0;
  std::vector<ts::Transform> scratch;  // link poses, reused at 60 Hz

  osg::ref_ptr<osg::Group> overlays;  // decoration: never picked
  std::size_t overlayCount = 0;
  osg::ref_ptr<osg::MatrixTransform> handle;
  std::unordered_map<const osg::Node*, std::string> handleNames;
  std::string manipulated;
  ts::Transform manipulatedPose;
  double handleLength = 0.3;
  std::optional<ts::SceneState> lastState;  // what the view shows, for the handle
  struct Drag {
    std::string part;  // "tx" ... "rz"
    QPointF press;
    ts::Transform start;
    double lastAngle = 0, angle = 0;  // rings: accumulated, so turns past pi work
  };
  std::optional<Drag> drag;

  QPointF pressPos;
  bool leftPressed = false;
  bool dragged = false;

  SceneStory story;
  std::vector<Overlay> overlayList;  // kept for rebuilds (display toggles)
  // Per object, in scene order: the group holding its material (the goal
  // colour or the palette's), and the one that fades it.
  std::vector<osg::ref_ptr<osg::Group>> objectColour;
  std::vector<osg::ref_ptr<osg::Group>> objectFade;
  std::vector<osg::ref_ptr<osg::StateSet>> fadedState;
  std::vector<osg::ref_ptr<osg::Material>> paletteMaterial;
  osg::ref_ptr<osg::Material> goalMaterial = makeMaterial(kGoalColour);
  bool fadeOccluders = true;
  std::vector<std::string> faded;
  bool followRobot = false;
  std::optional<osg::Vec3d> followFrom;
  bool labelsShown = false;
  bool collisionShown = false;
  bool framesShown = false;
  osg::ref_ptr<osg::Group> labels;  // decoration: one text per labelled part
  std::vector<std::pair<osg::ref_ptr<osg::Node>, osg::ref_ptr<osgText::Text>>> labelled;

  QWidget* banner = nullptr;
  QLabel* bannerText = nullptr;
  QToolButton* bannerClear = nullptr;
  QMetaObject::Connection contextGone;
  bool initialised = false;  // initializeGL ran once: a later one is a new context

  // A viewer and its embedded window for one GL context. The widget gets a
  // new context when it moves to another top-level window (a dock floated
  // or docked again); a fresh viewer then gives OSG fresh per-context state,
  // while the scene graph, the camera manipulator and the view are kept.
  void makeViewer() {
    const bool again = viewer.valid();
    osg::Matrixd view, projection;
    osg::ref_ptr<osg::Viewport> viewport;
    if (again) {
      view = manipulator->getMatrix();
      projection = viewer->getCamera()->getProjectionMatrix();
      if (const osg::Viewport* v = viewer->getCamera()->getViewport())
        viewport = new osg::Viewport(*v);
    }
    viewer = new osgViewer::Viewer;
    window = viewer->setUpViewerAsEmbeddedInWindow(0, 0, 100, 100);
    viewer->setThreadingModel(osgViewer::ViewerBase::SingleThreaded);
    // Escape and window-close events must not stop a viewer we embed.
    viewer->setKeyEventSetsDone(0);
    viewer->setQuitEventSetsDone(false);
    window->getEventQueue()->getCurrentEventState()->setMouseYOrientation(
        osgGA::GUIEventAdapter::Y_INCREASING_DOWNWARDS);
    viewer->getCamera()->setClearColor(osg::Vec4(0.20f, 0.22f, 0.25f, 1.0f));
    if (again) {
      viewer->setSceneData(root);
      viewer->setCameraManipulator(manipulator, false);
      manipulator->setByMatrix(view);
      // Until resizeGL runs for the new context, draw at the old size.
      viewer->getCamera()->setProjectionMatrix(projection);
      if (viewport) {
        viewer->getCamera()->setViewport(viewport);
        window->resized(viewport->x(), viewport->y(), viewport->width(), viewport->height());
      }
    }
  }

  Impl() {
    makeViewer();

    root = new osg::Group;
    content = new osg::Group;
    content->setNodeMask(kPickableMask);
    grid = new osg::Group;
    grid->setNodeMask(kDecorationMask);
    trail = new osg::Geode;
    trail->setNodeMask(kDecorationMask);
    osg::StateSet* trailState = trail->getOrCreateStateSet();
    trailState->setMode(GL_LIGHTING, osg::StateAttribute::OFF);
    trailState->setAttributeAndModes(new osg::LineWidth(3.0f));
    root->addChild(grid);
    root->addChild(content);
    root->addChild(trail);
    overlays = new osg::Group;
    overlays->setNodeMask(kDecorationMask);
    root->addChild(overlays);
    handle = makeHandle(handleNames);
    root->addChild(handle);
    labels = new osg::Group;
    labels->setNodeMask(kDecorationMask);
    osg::StateSet* ls = labels->getOrCreateStateSet();
    ls->setMode(GL_LIGHTING, osg::StateAttribute::OFF);
    ls->setMode(GL_DEPTH_TEST, osg::StateAttribute::OFF);  // names stay readable
    ls->setRenderBinDetails(95, "RenderBin");
    root->addChild(labels);

    osg::StateSet* rs = root->getOrCreateStateSet();
    // Mesh scales and link transforms need not be rigid: keep normals unit.
    rs->setMode(GL_NORMALIZE, osg::StateAttribute::ON);
    // Robots, furniture and objects are closed solids whose back faces are
    // never seen; not rasterising them took the dual-iiwa view at 1280x800
    // from 50 to 60 frames/s under Mesa's software renderer
    // (tests/studio/studio_bench). Overlays are outside `content`.
    content->getOrCreateStateSet()->setMode(GL_CULL_FACE, osg::StateAttribute::ON);
    osg::ref_ptr<osg::LightModel> lightModel = new osg::LightModel;
    lightModel->setAmbientIntensity(osg::Vec4(0.35f, 0.35f, 0.35f, 1.0f));
    rs->setAttributeAndModes(lightModel);
    viewer->setSceneData(root);

    manipulator = new osgGA::TrackballManipulator;
    manipulator->setAutoComputeHomePosition(false);
    manipulator->setAllowThrow(false);  // no animation after a drag: we render on demand
    manipulator->setVerticalAxisFixed(true);
    viewer->setCameraManipulator(manipulator, false);
    rebuildGrid(osg::BoundingBox());
  }

  void rebuildGrid(const osg::BoundingBox& bounds) {
    grid->removeChildren(0, grid->getNumChildren());
    double x0 = -3, y0 = -3, x1 = 3, y1 = 3;
    if (bounds.valid()) {
      x0 = std::min(x0, std::floor(static_cast<double>(bounds.xMin())) - 1);
      y0 = std::min(y0, std::floor(static_cast<double>(bounds.yMin())) - 1);
      x1 = std::max(x1, std::ceil(static_cast<double>(bounds.xMax())) + 1);
      y1 = std::max(y1, std::ceil(static_cast<double>(bounds.yMax())) + 1);
    }
    grid->addChild(makeGrid(x0, y0, x1, y1));
  }

  osg::ref_ptr<osg::Geometry> meshGeometry(const std::shared_ptr<const ts::TriangleMesh>& mesh,
                                           std::size_t& triangles) {
    auto it = meshes.find(mesh.get());
    if (it != meshes.end() && it->second.mesh.lock() == mesh) {
      triangles = it->second.triangles;
      return it->second.geometry;
    }
    CachedMesh entry{mesh, makeMeshGeometry(*mesh, triangles), 0};
    entry.triangles = triangles;
    meshes[mesh.get()] = entry;
    return entry.geometry;
  }

  // The drawable of one geometry element, under a transform for its origin
  // (and the mesh scale) when that is not the identity.
  osg::ref_ptr<osg::Node> makeVisual(const ts::Geometry& g, const ts::Transform& placement) {
    osg::ref_ptr<osg::Geode> geode = new osg::Geode;
    osg::Matrixd matrix = toOsg(placement * g.origin);
    if (const auto* box = std::get_if<ts::Box>(&g.shape)) {
      geode->addDrawable(new osg::ShapeDrawable(
          new osg::Box(osg::Vec3(), static_cast<float>(box->size.x),
                       static_cast<float>(box->size.y), static_cast<float>(box->size.z))));
    } else if (const auto* cyl = std::get_if<ts::Cylinder>(&g.shape)) {
      osg::ref_ptr<osg::TessellationHints> hints = new osg::TessellationHints;
      hints->setDetailRatio(0.6f);
      geode->addDrawable(
          new osg::ShapeDrawable(new osg::Cylinder(osg::Vec3(), static_cast<float>(cyl->radius),
                                                   static_cast<float>(cyl->length)),
                                 hints));
    } else if (const auto* sphere = std::get_if<ts::Sphere>(&g.shape)) {
      osg::ref_ptr<osg::TessellationHints> hints = new osg::TessellationHints;
      hints->setDetailRatio(0.6f);
      geode->addDrawable(new osg::ShapeDrawable(
          new osg::Sphere(osg::Vec3(), static_cast<float>(sphere->radius)), hints));
    } else if (const auto* ms = std::get_if<ts::MeshShape>(&g.shape)) {
      if (!ms->mesh) return nullptr;
      std::size_t triangles = 0;
      geode->addDrawable(meshGeometry(ms->mesh, triangles));
      drawnTriangles += triangles;
      matrix = osg::Matrixd::scale(ms->scale.x, ms->scale.y, ms->scale.z) * matrix;
    }
    if (matrix.isIdentity()) return geode;
    osg::ref_ptr<osg::MatrixTransform> xf = new osg::MatrixTransform(matrix);
    xf->addChild(geode);
    return xf;
  }

  // A link shows its visual elements; one that has none but collides shows
  // its collision geometry, so that nothing the checker sees is invisible.
  [[nodiscard]] const std::vector<ts::Geometry>& shownGeometry(const ts::Link& link) const {
    return collisionShown || link.visuals.empty() ? link.collisions : link.visuals;
  }

  static osg::ref_ptr<osg::Group> colouredGroup(std::size_t index) {
    osg::ref_ptr<osg::Group> g = new osg::Group;
    g->getOrCreateStateSet()->setAttributeAndModes(makeMaterial(kPalette[index % kPalette.size()]));
    return g;
  }

  void build(std::shared_ptr<const ts::Scene> s) {
    content->removeChildren(0, content->getNumChildren());
    robots.clear();
    objects.clear();
    objectColour.clear();
    objectFade.clear();
    fadedState.clear();
    paletteMaterial.clear();
    faded.clear();
    followFrom.reset();
    pickNames.clear();
    byName.clear();
    highlightedNodes.clear();
    overlays->removeChildren(0, overlays->getNumChildren());
    overlayCount = 0;
    drag.reset();
    lastState.reset();
    drawnTriangles = 0;
    scene = std::move(s);
    // Forget meshes no scene uses any more.
    for (auto it = meshes.begin(); it != meshes.end();)
      it = it->second.mesh.expired() ? meshes.erase(it) : std::next(it);
    if (!scene) return;

    std::size_t colour = 0;
    for (const ts::RobotInstance& robot : scene->robots) {
      osg::ref_ptr<osg::Group> coloured = colouredGroup(colour++);
      RobotNodes nodes;
      nodes.group = new osg::Group;
      coloured->addChild(nodes.group);
      content->addChild(coloured);
      byName[robot.name] = nodes.group;
      if (robot.model) {
        for (const ts::Link& link : robot.model->links()) {
          osg::ref_ptr<osg::MatrixTransform> xf = new osg::MatrixTransform;
          for (const ts::Geometry& g : shownGeometry(link))
            if (auto node = makeVisual(g, ts::Transform{})) xf->addChild(node);
          if (framesShown) xf->addChild(makeAxes(0.1f));
          const std::string name = robot.name + "/" + link.name;
          pickNames[xf.get()] = name;
          byName[name] = xf;
          nodes.group->addChild(xf);
          nodes.links.push_back(xf);
        }
      }
      robots.push_back(std::move(nodes));
    }

    for (const ts::SceneObject& object : scene->objects) {
      const auto& rgb = kPalette[colour++ % kPalette.size()];
      osg::ref_ptr<osg::Group> coloured = new osg::Group;
      paletteMaterial.push_back(makeMaterial(rgb));
      coloured->getOrCreateStateSet()->setAttributeAndModes(paletteMaterial.back());
      osg::ref_ptr<osg::Group> fade = new osg::Group;
      osg::ref_ptr<osg::StateSet> fadedSs = new osg::StateSet;
      makeTranslucent(fadedSs.get(), {rgb[0], rgb[1], rgb[2], kFadedAlpha});
      osg::ref_ptr<osg::MatrixTransform> xf = new osg::MatrixTransform;
      fade->addChild(xf);
      coloured->addChild(fade);
      content->addChild(coloured);
      objectColour.push_back(coloured);
      objectFade.push_back(fade);
      fadedState.push_back(fadedSs);
      bool shown = false;
      // An object read from a URDF keeps the URDF's visuals in its model;
      // `geometry` holds the collision shapes.
      if (object.model && !collisionShown) {
        std::vector<ts::Transform> poses;
        object.model->forwardKinematics(ts::Transform{}, std::span<const double>{}, poses);
        const auto& links = object.model->links();
        for (std::size_t i = 0; i < links.size() && i < poses.size(); ++i)
          for (const ts::Geometry& g : links[i].visuals)
            if (auto node = makeVisual(g, poses[i])) {
              xf->addChild(node);
              shown = true;
            }
      }
      if (!shown)
        for (const ts::Geometry& g : object.geometry)
          if (auto node = makeVisual(g, ts::Transform{})) xf->addChild(node);
      if (framesShown) xf->addChild(makeAxes(0.2f));
      pickNames[xf.get()] = object.name;
      byName[object.name] = xf;
      objects.push_back(xf);
    }

    applyStoryColours();
    buildLabels();
    apply(ts::SceneState(scene));
    applyHighlight();
  }

  // Builds the drawing again with the same state, highlight, handle and
  // overlays (after a display toggle); the camera stays.
  void rebuild() {
    const std::optional<ts::SceneState> state = lastState;
    const std::string keep = manipulated;
    const std::vector<Overlay> keepOverlays = overlayList;
    build(scene);
    if (state) apply(*state);
    setManipulated(keep);
    setOverlays(keepOverlays);
  }

  [[nodiscard]] bool inGoal(const std::string& name) const {
    return std::find(story.goal.begin(), story.goal.end(), name) != story.goal.end();
  }

  void applyStoryColours() {
    if (!scene) return;
    for (std::size_t k = 0; k < objectColour.size(); ++k)
      objectColour[k]->getOrCreateStateSet()->setAttributeAndModes(
          inGoal(scene->objects[k].name) ? goalMaterial : paletteMaterial[k]);
  }

  // The robot the view is about: the story's, else the first one that is
  // not furniture.
  [[nodiscard]] std::optional<int> storyRobot() const {
    if (!scene) return std::nullopt;
    if (!story.robot.empty()) return scene->findRobot(story.robot);
    for (std::size_t r = 0; r < scene->robots.size(); ++r)
      if (!scene->robots[r].articulated) return static_cast<int>(r);
    return std::nullopt;
  }

  // What the story's camera must see: the robot and the goal's objects.
  [[nodiscard]] std::vector<std::string> storyParts() const {
    std::vector<std::string> parts;
    if (const auto r = storyRobot())
      parts.push_back(scene->robots[static_cast<std::size_t>(*r)].name);
    for (const std::string& g : story.goal)
      if (byName.count(g)) parts.push_back(g);
    return parts;
  }

  void buildLabels() {
    labels->removeChildren(0, labels->getNumChildren());
    labelled.clear();
    if (!scene || !labelsShown) return;
    std::vector<std::string> names;
    auto add = [&](const std::string& n) {
      if (byName.count(n) && std::find(names.begin(), names.end(), n) == names.end())
        names.push_back(n);
    };
    if (const auto r = storyRobot()) add(scene->robots[static_cast<std::size_t>(*r)].name);
    for (const std::string& n : story.goal) add(n);
    for (const std::string& n : story.named) add(n);
    if (story.named.empty()) {
      for (const auto& r : scene->robots) add(r.name);
      for (const auto& o : scene->objects) add(o.name);
    }
    osg::ref_ptr<osg::Geode> geode = new osg::Geode;
    for (const std::string& n : names) {
      osg::ref_ptr<osgText::Text> text = new osgText::Text;
      text->setFont(labelFont());
      text->setText(n);
      text->setCharacterSizeMode(osgText::Text::SCREEN_COORDS);
      text->setCharacterSize(15.0f);
      text->setAxisAlignment(osgText::Text::SCREEN);
      text->setAlignment(osgText::Text::CENTER_BOTTOM);
      const auto& c = inGoal(n) ? kGoalColour : std::array<float, 3>{0.95f, 0.95f, 0.95f};
      text->setColor(osg::Vec4(c[0], c[1], c[2], 1.0f));
      text->setBackdropType(osgText::Text::OUTLINE);
      text->setBackdropColor(osg::Vec4(0.05f, 0.05f, 0.08f, 1.0f));
      text->setDataVariance(osg::Object::DYNAMIC);
      geode->addDrawable(text);
      labelled.emplace_back(byName.at(n), text);
    }
    labels->addChild(geode);
  }

  // Each label just above the top of its part, where the part is now.
  void placeLabels() {
    for (auto& [node, text] : labelled) {
      const osg::BoundingBox b = bodyBounds(*node);
      if (!b.valid()) continue;
      text->setPosition(osg::Vec3(b.center().x(), b.center().y(), b.zMax() + 0.05f));
    }
  }

  // Static bodies that stand between `eye` and the centre of any of the
  // story's parts: objects that are neither movable nor in the goal.
  [[nodiscard]] std::vector<std::size_t> occluders(const osg::Vec3d& eye) const {
    std::vector<std::size_t> out;
    if (!scene) return out;
    std::vector<osg::Vec3d> targets;
    for (const std::string& name : storyParts()) {
      const osg::BoundingBox b = bodyBounds(*byName.at(name));
      if (!b.valid()) continue;
      targets.push_back(b.center());
      // The top too: a robot seen over a wall is seen.
      targets.emplace_back(b.center().x(), b.center().y(), b.zMax() - 0.02 * (b.zMax() - b.zMin()));
    }
    for (std::size_t k = 0; k < objects.size(); ++k) {
      const ts::SceneObject& o = scene->objects[k];
      if (o.movable || inGoal(o.name)) continue;
      const osg::BoundingBox box = bodyBounds(*objects[k]);
      if (!box.valid()) continue;
      for (const osg::Vec3d& t : targets)
        if (!box.contains(t) && segmentHitsBox(eye, t, box)) {
          out.push_back(k);
          break;
        }
    }
    return out;
  }

  // Fades what hides the story from the camera now, un-fades the rest.
  void updateFading() {
    std::vector<std::size_t> now;
    if (fadeOccluders) now = occluders(manipulator->getMatrix().getTrans());
    faded.clear();
    for (std::size_t k = 0; k < objectFade.size(); ++k) {
      const bool on = std::find(now.begin(), now.end(), k) != now.end();
      objectFade[k]->setStateSet(on ? fadedState[k].get() : nullptr);
      objectFade[k]->setNodeMask(on ? kFadedMask : ~0u);
      if (on) faded.push_back(scene->objects[k].name);
    }
  }

  // The direction the story is seen from: of eight headings round it at
  // 50 degrees above the ground, the one whose eye has the fewest static
  // bodies in front of the robot and the goal's objects; between equals,
  // the one most nearly behind the robot.
  [[nodiscard]] osg::Vec3d storyDirection(const osg::BoundingBox& bounds, double aspect) const {
    osg::Vec3d heading(1, 0, 0);
    if (const auto r = storyRobot(); r && lastState) {
      const ts::Transform base = lastState->basePose(*r);
      const ts::Vec3 x = base.rotation * ts::Vec3{1, 0, 0};
      if (std::hypot(x.x, x.y) > 1e-6) heading = osg::Vec3d(x.x, x.y, 0);
    }
    heading.normalize();
    const double elevation = osg::DegreesToRadians(50.0);
    osg::Vec3d best = defaultDirection(false);
    std::size_t bestBlocked = ~std::size_t{0};
    double bestBehind = -2;
    for (int i = 0; i < 8; ++i) {
      const double a = osg::PI / 4 * i;
      const osg::Vec3d dir(std::cos(elevation) * std::cos(a), std::cos(elevation) * std::sin(a),
                           std::sin(elevation));
      const std::size_t blocked = occluders(frame(bounds, aspect, dir).first).size();
      const double behind = -(dir * heading) / std::cos(elevation);
      if (blocked < bestBlocked || (blocked == bestBlocked && behind > bestBehind + 1e-9)) {
        best = dir;
        bestBlocked = blocked;
        bestBehind = behind;
      }
    }
    return best;
  }

  [[nodiscard]] bool compatible(const ts::SceneState& state) const {
    if (!scene) return false;
    const ts::Scene& other = state.scene();
    if (&other == scene.get()) return true;
    if (other.robots.size() != scene->robots.size() ||
        other.objects.size() != scene->objects.size())
      return false;
    for (std::size_t i = 0; i < robots.size(); ++i) {
      const auto& m = other.robots[i].model;
      if (!m || m->links().size() != robots[i].links.size()) return false;
    }
    return true;
  }

  void apply(const ts::SceneState& state) {
    if (!compatible(state)) return;
    for (std::size_t r = 0; r < robots.size(); ++r) {
      if (robots[r].links.empty()) continue;
      state.linkPoses(static_cast<int>(r), scratch);
      const std::size_t n = std::min(scratch.size(), robots[r].links.size());
      for (std::size_t l = 0; l < n; ++l) robots[r].links[l]->setMatrix(toOsg(scratch[l]));
    }
    for (std::size_t o = 0; o < objects.size(); ++o)
      objects[o]->setMatrix(toOsg(state.objectPose(static_cast<int>(o))));
    lastState = state;
    placeHandle();
    if (labelsShown) placeLabels();
    follow();
  }

  // Moves the camera by as much as the followed robot's base moved.
  void follow() {
    if (!followRobot || !lastState) return;
    const auto r = storyRobot();
    if (!r) return;
    const ts::Vec3 t = lastState->basePose(*r).translation;
    const osg::Vec3d now(t.x, t.y, t.z);
    if (followFrom) manipulator->setCenter(manipulator->getCenter() + (now - *followFrom));
    followFrom = now;
  }

  // The world pose of a robot's base or an object in the shown state.
  [[nodiscard]] std::optional<ts::Transform> partPose(const std::string& name) const {
    if (!scene || !lastState) return std::nullopt;
    if (auto r = scene->findRobot(name)) return lastState->basePose(*r);
    if (auto o = scene->findObject(name)) return lastState->objectPose(*o);
    return std::nullopt;
  }

  // The handle sits at the manipulated part's origin, aligned with the
  // world axes (drags move along and turn about world axes).
  void placeHandle() {
    const auto pose = manipulated.empty() ? std::nullopt : partPose(manipulated);
    if (!pose) {
      handle->setNodeMask(0);
      return;
    }
    manipulatedPose = *pose;
    const ts::Vec3 t = pose->translation;
    handle->setMatrix(osg::Matrixd::scale(handleLength, handleLength, handleLength) *
                      osg::Matrixd::translate(t.x, t.y, t.z));
    handle->setNodeMask(kHandleMask);
  }

  void setManipulated(const std::string& name) {
    manipulated = name;
    drag.reset();
    auto it = byName.find(name);
    if (it != byName.end()) {
      // Long enough to grab, short enough not to hide the neighbourhood.
      const osg::BoundingBox box = bodyBounds(*it->second);
      const double r = box.valid() ? static_cast<double>(box.radius()) : 0.2;
      handleLength = std::clamp(r * 1.3, 0.25, 1.2);
    }
    placeHandle();
  }

  // A ghost: the named parts (all when none) drawn where `state` puts
  // them, sharing the scene's geometry.
  osg::ref_ptr<osg::Group> makeGhost(const Overlay& o) {
    osg::ref_ptr<osg::Group> g = new osg::Group;
    if (!o.state || !compatible(*o.state)) return g;
    const ts::SceneState& state = *o.state;
    auto wanted = [&](const std::string& name) {
      return o.parts.empty() || std::find(o.parts.begin(), o.parts.end(), name) != o.parts.end();
    };
    std::vector<ts::Transform> poses;
    for (std::size_t r = 0; r < robots.size(); ++r) {
      if (!wanted(scene->robots[r].name)) continue;
      state.linkPoses(static_cast<int>(r), poses);
      for (std::size_t l = 0; l < robots[r].links.size() && l < poses.size(); ++l) {
        osg::ref_ptr<osg::MatrixTransform> xf = new osg::MatrixTransform(toOsg(poses[l]));
        const auto& src = robots[r].links[l];
        for (unsigned c = 0; c < src->getNumChildren(); ++c) xf->addChild(src->getChild(c));
        g->addChild(xf);
      }
    }
    for (std::size_t k = 0; k < objects.size(); ++k) {
      if (!wanted(scene->objects[k].name)) continue;
      osg::ref_ptr<osg::MatrixTransform> xf =
          new osg::MatrixTransform(toOsg(state.objectPose(static_cast<int>(k))));
      for (unsigned c = 0; c < objects[k]->getNumChildren(); ++c)
        xf->addChild(objects[k]->getChild(c));
      g->addChild(xf);
    }
    return g;
  }

  void setOverlays(const std::vector<Overlay>& list) {
    overlayList = list;
    overlays->removeChildren(0, overlays->getNumChildren());
    overlayCount = list.size();
    for (const Overlay& o : list) {
      const osg::Vec4 opaque(o.rgba[0], o.rgba[1], o.rgba[2], 1.0f);
      if (o.kind == Overlay::Kind::Ghost) {
        osg::ref_ptr<osg::Group> ghost = makeGhost(o);
        makeTranslucent(ghost->getOrCreateStateSet(), o.rgba);
        overlays->addChild(ghost);
        continue;
      }
      osg::ref_ptr<osg::MatrixTransform> xf = new osg::MatrixTransform(toOsg(o.pose));
      osg::ref_ptr<osg::Geode> geode = new osg::Geode;
      xf->addChild(geode);
      if (o.kind == Overlay::Kind::Box) {
        const auto sx = static_cast<float>(o.size[0]), sy = static_cast<float>(o.size[1]),
                   sz = static_cast<float>(o.size[2]);
        osg::ref_ptr<osg::Geode> fill = new osg::Geode;
        fill->addDrawable(new osg::ShapeDrawable(new osg::Box(osg::Vec3(), sx, sy, sz)));
        makeTranslucent(fill->getOrCreateStateSet(), o.rgba);
        xf->addChild(fill);
        // Opaque edges: the region's extent reads even where it is faint.
        std::vector<osg::Vec3> edges;
        const float hx = sx / 2, hy = sy / 2, hz = sz / 2;
        for (int a = 0; a < 3; ++a)
          for (float u : {-1.0f, 1.0f})
            for (float v : {-1.0f, 1.0f}) {
              osg::Vec3 p, q;
              p[a] = -1;
              q[a] = 1;
              p[(a + 1) % 3] = q[(a + 1) % 3] = u;
              p[(a + 2) % 3] = q[(a + 2) % 3] = v;
              const osg::Vec3 h(hx, hy, hz);
              edges.push_back(osg::Vec3(p.x() * h.x(), p.y() * h.y(), p.z() * h.z()));
              edges.push_back(osg::Vec3(q.x() * h.x(), q.y() * h.y(), q.z() * h.z()));
            }
        geode->addDrawable(makeLines(edges, {opaque}));
        geode->getOrCreateStateSet()->setAttributeAndModes(new osg::LineWidth(2.0f));
      } else {
        const auto len = static_cast<float>(o.size[0]);
        geode->addDrawable(makeLines({osg::Vec3(), osg::Vec3(len, 0, 0), osg::Vec3(),
                                      osg::Vec3(0, len, 0), osg::Vec3(), osg::Vec3(0, 0, len)},
                                     {osg::Vec4(1, 0.2f, 0.2f, 1), osg::Vec4(1, 0.2f, 0.2f, 1),
                                      osg::Vec4(0.2f, 1, 0.2f, 1), osg::Vec4(0.2f, 1, 0.2f, 1),
                                      osg::Vec4(0.3f, 0.5f, 1, 1), osg::Vec4(0.3f, 0.5f, 1, 1)}));
        geode->getOrCreateStateSet()->setAttributeAndModes(new osg::LineWidth(4.0f));
        auto* dot = new osg::ShapeDrawable(new osg::Sphere(osg::Vec3(), len * 0.08f));
        dot->setColor(opaque);
        geode->addDrawable(dot);
      }
      geode->getOrCreateStateSet()->setMode(GL_LIGHTING, osg::StateAttribute::OFF);
      overlays->addChild(xf);
    }
  }

  void applyHighlight() {
    for (const auto& node : highlightedNodes)
      if (osg::StateSet* ss = node->getStateSet())
        ss->removeAttribute(osg::StateAttribute::MATERIAL);
    highlightedNodes.clear();
    for (const std::string& name : highlighted) {
      auto it = byName.find(name);
      if (it == byName.end()) continue;
      // OVERRIDE: a highlighted robot wins over its links' own state.
      it->second->getOrCreateStateSet()->setAttributeAndModes(
          highlightMaterial, osg::StateAttribute::ON | osg::StateAttribute::OVERRIDE);
      highlightedNodes.push_back(it->second);
    }
  }

  void setTrail(const std::vector<std::array<double, 3>>& points) {
    trail->removeDrawables(0, trail->getNumDrawables());
    if (points.size() < 2) return;
    osg::ref_ptr<osg::Vec3Array> v = new osg::Vec3Array;
    v->reserve(points.size());
    for (const auto& p : points) v->push_back(osg::Vec3d(p[0], p[1], p[2]));
    osg::ref_ptr<osg::Vec4Array> colour = new osg::Vec4Array;
    colour->push_back(osg::Vec4(1.0f, 0.85f, 0.2f, 1.0f));
    osg::ref_ptr<osg::Geometry> g = new osg::Geometry;
    g->setVertexArray(v);
    g->setColorArray(colour, osg::Array::BIND_OVERALL);
    g->addPrimitiveSet(new osg::DrawArrays(GL_LINE_STRIP, 0, static_cast<GLsizei>(v->size())));
    trail->addDrawable(g);
  }

  [[nodiscard]] osg::BoundingBox contentBounds() const {
    osg::BoundingBox box = bodyBounds(*content);
    if (!box.valid() || box.radius() < 1e-6) box.set(-1, -1, 0, 1, 1, 1);
    return box;
  }

  // The bounds of the named parts, or of everything when none is known.
  [[nodiscard]] osg::BoundingBox partBounds(const std::vector<std::string>& names) const {
    osg::BoundingBox box;
    for (const std::string& name : names) {
      auto it = byName.find(name);
      if (it == byName.end()) continue;
      // Every named node's parents carry no transform, so the visitor,
      // which applies the node's own pose, yields world bounds.
      box.expandBy(bodyBounds(*it->second));
    }
    return box.valid() ? box : contentBounds();
  }

  void home(double aspect, const osg::BoundingBox& bounds, const osg::Vec3d& toEye) {
    const auto [eye, centre] = frame(bounds, aspect, toEye);
    manipulator->setHomePosition(eye, centre, osg::Vec3d(0, 0, 1));
    manipulator->home(0.0);
  }

  // Deletes OSG's GL objects of our context (which must be current). When
  // the widget will draw again in a new context, OSG's cache of GL state is
  // dropped too.
  void releaseGL(bool reuse) {
    osg::State* state = window->getState();
    if (!state) return;
    root->releaseGLObjects(state);
    viewer->getCamera()->releaseGLObjects(state);
    osg::flushAllDeletedGLObjects(state->getContextID());
    if (reuse) state->reset();
  }
};

SceneView::SceneView(QWidget* parent) : QOpenGLWidget(parent), impl_(std::make_unique<Impl>()) {
  setFocusPolicy(Qt::StrongFocus);
  setMouseTracking(false);
  setMinimumSize(64, 64);
  // The banner is a child widget over the GL picture: it is no part of
  // the scene (a grab() of the view does not show it).
  impl_->banner = new QWidget(this);
  impl_->banner->setObjectName("sceneViewBanner");
  impl_->banner->setAutoFillBackground(true);
  QPalette pal = impl_->banner->palette();
  pal.setColor(QPalette::Window, QColor(0x6b, 0x3a, 0x10));
  pal.setColor(QPalette::WindowText, Qt::white);
  impl_->banner->setPalette(pal);
  auto* row = new QHBoxLayout(impl_->banner);
  row->setContentsMargins(8, 3, 4, 3);
  impl_->bannerText = new QLabel(impl_->banner);
  impl_->bannerText->setTextFormat(Qt::PlainText);
  impl_->bannerClear = new QToolButton(impl_->banner);
  impl_->bannerClear->setText(tr("Clear"));
  impl_->bannerClear->setToolTip(tr("Back to the plan at the timeline's time"));
  row->addWidget(impl_->bannerText, 1);
  row->addWidget(impl_->bannerClear);
  impl_->banner->hide();
  connect(impl_->bannerClear, &QToolButton::clicked, this, [this] {
    setBanner({});
    Q_EMIT bannerCleared();
  });
}

SceneView::~SceneView() {
  // OSG deletes its GL objects when the viewer goes: do it while our
  // context is current, before QOpenGLWidget destroys that context.
  QObject::disconnect(impl_->contextGone);
  if (context()) {
    makeCurrent();
    impl_->releaseGL(false);
    impl_.reset();
    doneCurrent();
  }
}

void SceneView::setScene(std::shared_ptr<const tasp::scene::Scene> scene) {
  impl_->build(std::move(scene));
  impl_->rebuildGrid(impl_->scene ? impl_->contentBounds() : osg::BoundingBox());
  resetView();
}

const std::shared_ptr<const tasp::scene::Scene>& SceneView::scene() const { return impl_->scene; }

void SceneView::setState(const tasp::scene::SceneState& state) {
  impl_->apply(state);
  update();
}

void SceneView::setHighlighted(const std::vector<std::string>& names) {
  impl_->highlighted = names;
  impl_->applyHighlight();
  update();
}

const std::vector<std::string>& SceneView::highlighted() const { return impl_->highlighted; }

void SceneView::setTrail(const std::vector<std::array<double, 3>>& points) {
  impl_->setTrail(points);
  update();
}

void SceneView::setOverlays(const std::vector<Overlay>& overlays) {
  impl_->setOverlays(overlays);
  update();
}

std::size_t SceneView::overlayCount() const { return impl_->overlayCount; }

void SceneView::setManipulated(const std::string& name) {
  impl_->setManipulated(name);
  update();
}

const std::string& SceneView::manipulated() const { return impl_->manipulated; }

std::optional<std::array<double, 4>> SceneView::handleFrame() const {
  if (impl_->handle->getNodeMask() == 0) return std::nullopt;
  const ts::Vec3 t = impl_->manipulatedPose.translation;
  return std::array<double, 4>{t.x, t.y, t.z, impl_->handleLength};
}

QString SceneView::handleAt(const QPointF& pos) {
  if (impl_->handle->getNodeMask() == 0) return {};
  osg::Camera* camera = impl_->viewer->getCamera();
  if (!camera->getViewport()) return {};
  camera->setViewMatrix(impl_->manipulator->getInverseMatrix());
  const double dpr = devicePixelRatioF();
  // A small box around the cursor rather than a ray: the arrows are thin.
  const double x = pos.x() * dpr, y = (height() - pos.y()) * dpr, r = 4 * dpr;
  osg::ref_ptr<osgUtil::PolytopeIntersector> picker =
      new osgUtil::PolytopeIntersector(osgUtil::Intersector::WINDOW, x - r, y - r, x + r, y + r);
  osgUtil::IntersectionVisitor visitor(picker);
  visitor.setTraversalMask(kHandleMask);
  visitor.apply(*camera);
  if (!picker->containsIntersections()) return {};
  // The intersection nearest the eye: arrows and rings overlap at the centre.
  for (const auto& hit : picker->getIntersections())
    for (auto it = hit.nodePath.rbegin(); it != hit.nodePath.rend(); ++it) {
      auto found = impl_->handleNames.find(*it);
      if (found != impl_->handleNames.end()) return QString::fromStdString(found->second);
    }
  return {};
}

void SceneView::resetView() {
  const double aspect = height() > 0 ? static_cast<double>(width()) / height() : 1.0;
  const std::vector<std::string> parts =
      impl_->story.empty() ? std::vector<std::string>{} : impl_->storyParts();
  if (parts.empty()) {
    focusOn({});
    return;
  }
  const osg::BoundingBox bounds = impl_->partBounds(parts);
  impl_->home(aspect, bounds, impl_->storyDirection(bounds, aspect));
  update();
}

void SceneView::focusOn(const std::vector<std::string>& names, bool fromAbove) {
  impl_->home(height() > 0 ? static_cast<double>(width()) / height() : 1.0,
              impl_->partBounds(names), defaultDirection(fromAbove));
  update();
}

void SceneView::setStory(const SceneStory& story) {
  impl_->story = story;
  impl_->applyStoryColours();
  impl_->buildLabels();
  if (impl_->labelsShown) impl_->placeLabels();
  impl_->followFrom.reset();
  impl_->follow();
  resetView();
}

const SceneStory& SceneView::story() const { return impl_->story; }

void SceneView::frameSelected() {
  std::vector<std::string> names = impl_->highlighted;
  if (names.empty() && !impl_->manipulated.empty()) names = {impl_->manipulated};
  if (names.empty()) names = impl_->storyParts();
  const osg::Matrixd m = impl_->manipulator->getMatrix();
  osg::Vec3d toEye = m.getTrans() - impl_->manipulator->getCenter();
  if (toEye.length2() < 1e-12) toEye = defaultDirection(false);
  impl_->home(height() > 0 ? static_cast<double>(width()) / height() : 1.0,
              impl_->partBounds(names), toEye);
  update();
}

void SceneView::setFollowRobot(bool on) {
  impl_->followRobot = on;
  impl_->followFrom.reset();
  impl_->follow();  // remembers where the robot is now
}

bool SceneView::followsRobot() const { return impl_->followRobot; }

void SceneView::lookAt(const std::array<double, 3>& eye, const std::array<double, 3>& centre) {
  impl_->manipulator->setTransformation(osg::Vec3d(eye[0], eye[1], eye[2]),
                                        osg::Vec3d(centre[0], centre[1], centre[2]),
                                        osg::Vec3d(0, 0, 1));
  update();
}

std::optional<std::array<double, 3>> SceneView::worldAt(const QPointF& pos) {
  osg::Camera* camera = impl_->viewer->getCamera();
  if (!camera->getViewport()) return std::nullopt;
  camera->setViewMatrix(impl_->manipulator->getInverseMatrix());
  const double dpr = devicePixelRatioF();
  const double x = pos.x() * dpr, y = (height() - pos.y()) * dpr;
  osg::ref_ptr<osgUtil::LineSegmentIntersector> picker =
      new osgUtil::LineSegmentIntersector(osgUtil::Intersector::WINDOW, x, y);
  osgUtil::IntersectionVisitor visitor(picker);
  visitor.setTraversalMask(kPickableMask);
  visitor.apply(*camera);
  if (picker->containsIntersections()) {
    const osg::Vec3d p = picker->getFirstIntersection().getWorldIntersectPoint();
    return std::array<double, 3>{p.x(), p.y(), p.z()};
  }
  // The ground: where the ray through the pixel crosses z = 0.
  const osg::Matrixd toWindow = camera->getViewMatrix() * camera->getProjectionMatrix() *
                                camera->getViewport()->computeWindowMatrix();
  const osg::Matrixd fromWindow = osg::Matrixd::inverse(toWindow);
  const osg::Vec3d nearP = osg::Vec3d(x, y, 0) * fromWindow;
  const osg::Vec3d farP = osg::Vec3d(x, y, 1) * fromWindow;
  const double dz = nearP.z() - farP.z();
  if (std::abs(dz) < 1e-12) return std::nullopt;
  const double t = nearP.z() / dz;
  if (t < 0 || t > 1) return std::nullopt;
  const osg::Vec3d g = nearP + (farP - nearP) * t;
  return std::array<double, 3>{g.x(), g.y(), 0.0};
}

std::optional<WorldBox> SceneView::bounds(const std::vector<std::string>& names) const {
  osg::BoundingBox box;
  for (const std::string& name : names) {
    auto it = impl_->byName.find(name);
    if (it != impl_->byName.end()) box.expandBy(bodyBounds(*it->second));
  }
  if (!box.valid()) return std::nullopt;
  return WorldBox{box.xMin(), box.yMin(), box.zMin(), box.xMax(), box.yMax(), box.zMax()};
}

void SceneView::setFadeOccluders(bool on) {
  impl_->fadeOccluders = on;
  update();
}

std::vector<std::string> SceneView::fadedParts() const { return impl_->faded; }

void SceneView::setLabelsShown(bool on) {
  impl_->labelsShown = on;
  impl_->buildLabels();
  impl_->placeLabels();
  update();
}

bool SceneView::labelsShown() const { return impl_->labelsShown; }

void SceneView::setCollisionGeometryShown(bool on) {
  if (impl_->collisionShown == on) return;
  impl_->collisionShown = on;
  impl_->rebuild();
  update();
}

bool SceneView::collisionGeometryShown() const { return impl_->collisionShown; }

void SceneView::setFramesShown(bool on) {
  if (impl_->framesShown == on) return;
  impl_->framesShown = on;
  impl_->rebuild();
  update();
}

bool SceneView::framesShown() const { return impl_->framesShown; }

bool SceneView::isMovable(const std::string& name) const {
  const auto& scene = impl_->scene;
  if (!scene) return false;
  const std::string part = name.substr(0, name.find('/'));
  if (const auto r = scene->findRobot(part))
    return !scene->robots[static_cast<std::size_t>(*r)].articulated;
  if (const auto o = scene->findObject(part))
    return scene->objects[static_cast<std::size_t>(*o)].movable;
  return false;
}

void SceneView::setBanner(const QString& text) {
  impl_->bannerText->setText(text);
  impl_->banner->setVisible(!text.isEmpty());
  if (!text.isEmpty()) {
    impl_->banner->setGeometry(0, 0, width(), impl_->banner->sizeHint().height());
    impl_->banner->raise();
  }
}

QString SceneView::banner() const { return impl_->bannerText->text(); }

QToolButton* SceneView::bannerClearButton() const { return impl_->bannerClear; }

void SceneView::resizeEvent(QResizeEvent* event) {
  QOpenGLWidget::resizeEvent(event);
  impl_->banner->setGeometry(0, 0, width(), impl_->banner->sizeHint().height());
}

QString SceneView::pickAt(const QPointF& pos) {
  osg::Camera* camera = impl_->viewer->getCamera();
  if (!camera->getViewport()) return {};
  // The camera follows the manipulator only when a frame is drawn; picking
  // must see the view the user sees now.
  camera->setViewMatrix(impl_->manipulator->getInverseMatrix());
  const double dpr = devicePixelRatioF();
  // OSG window coordinates start at the bottom left.
  const double x = pos.x() * dpr, y = (height() - pos.y()) * dpr;
  osg::ref_ptr<osgUtil::LineSegmentIntersector> picker =
      new osgUtil::LineSegmentIntersector(osgUtil::Intersector::WINDOW, x, y);
  osgUtil::IntersectionVisitor visitor(picker);
  visitor.setTraversalMask(kPickableMask);
  // apply() rather than camera->accept(): the inlined accept() trips GCC
  // 12's -Wnull-dereference inside std::vector (a false positive).
  visitor.apply(*camera);
  if (!picker->containsIntersections()) return {};
  const osg::NodePath& path = picker->getFirstIntersection().nodePath;
  for (auto it = path.rbegin(); it != path.rend(); ++it) {
    auto found = impl_->pickNames.find(*it);
    if (found != impl_->pickNames.end()) return QString::fromStdString(found->second);
  }
  return {};
}

std::optional<QPointF> SceneView::project(const std::array<double, 3>& world) const {
  const osg::Camera* camera = impl_->viewer->getCamera();
  const osg::Matrixd viewProjection =
      impl_->manipulator->getInverseMatrix() * camera->getProjectionMatrix();
  const osg::Vec4d clip = osg::Vec4d(world[0], world[1], world[2], 1.0) * viewProjection;
  if (clip.w() <= 1e-9) return std::nullopt;
  const double nx = clip.x() / clip.w(), ny = clip.y() / clip.w();
  return QPointF((nx + 1) / 2 * width(), (1 - ny) / 2 * height());
}

std::size_t SceneView::drawnMeshTriangles() const { return impl_->drawnTriangles; }

QImage SceneView::grab() { return grabFramebuffer(); }

void SceneView::initializeGL() {
  // A widget moved to another window gets a new context; OSG must then
  // re-create its buffers, so they are released with the old context, and
  // draw through a new viewer (resetting the old one's State was not enough:
  // the floated view drew only its background).
  if (impl_->initialised) impl_->makeViewer();
  impl_->initialised = true;
  QObject::disconnect(impl_->contextGone);
  impl_->contextGone = connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, [this] {
    makeCurrent();
    impl_->releaseGL(true);
    doneCurrent();
  });
  impl_->viewer->realize();
}

void SceneView::resizeGL(int w, int h) {
  const double dpr = devicePixelRatioF();
  const int pw = std::max(1, static_cast<int>(std::lround(w * dpr)));
  const int ph = std::max(1, static_cast<int>(std::lround(h * dpr)));
  impl_->window->resized(0, 0, pw, ph);
  impl_->window->getEventQueue()->windowResize(0, 0, pw, ph);
  osg::Camera* camera = impl_->viewer->getCamera();
  camera->setViewport(0, 0, pw, ph);
  camera->setProjectionMatrixAsPerspective(kFovY, static_cast<double>(pw) / ph, 0.05, 500.0);
}

void SceneView::paintGL() {
  // QOpenGLWidget draws into its own framebuffer object, which changes when
  // the widget is resized; OSG binds this one back after render-to-texture.
  impl_->window->setDefaultFboId(defaultFramebufferObject());
  // The camera is where the manipulator puts it only once frame() runs;
  // what hides the story is judged from there.
  impl_->updateFading();
  impl_->viewer->frame();
}

namespace {

int osgButton(Qt::MouseButton b, Qt::KeyboardModifiers mods) {
  switch (b) {
    // Shift+left pans, for touchpads without a middle button.
    case Qt::LeftButton: return (mods & Qt::ShiftModifier) ? 2 : 1;
    case Qt::MiddleButton: return 2;
    case Qt::RightButton: return 3;
    default: return 0;
  }
}

}  // namespace

void SceneView::mousePressEvent(QMouseEvent* event) {
  const QPointF p = event->position() * devicePixelRatioF();
  // A press on the handle starts a drag and never reaches the orbit
  // manipulator; anywhere else the view orbits as before.
  if (event->button() == Qt::LeftButton && event->modifiers() == Qt::NoModifier) {
    const QString part = handleAt(event->position());
    if (!part.isEmpty()) {
      impl_->drag = Impl::Drag{part.toStdString(), event->position(), impl_->manipulatedPose};
      if (const auto c =
              project({impl_->manipulatedPose.translation.x, impl_->manipulatedPose.translation.y,
                       impl_->manipulatedPose.translation.z}))
        impl_->drag->lastAngle =
            std::atan2(-(event->position().y() - c->y()), event->position().x() - c->x());
      event->accept();
      return;
    }
  }
  if (event->button() == Qt::LeftButton) {
    impl_->leftPressed = true;
    impl_->dragged = false;
    impl_->pressPos = event->position();
  }
  if (int b = osgButton(event->button(), event->modifiers()))
    impl_->window->getEventQueue()->mouseButtonPress(
        static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<unsigned>(b));
  update();
}

void SceneView::dragTo(const QPointF& pos, bool finished) {
  Impl::Drag& d = *impl_->drag;
  ts::Transform pose = d.start;
  const ts::Vec3 o = d.start.translation;
  const int index = d.part[1] - 'x';
  const ts::Vec3 axis{index == 0 ? 1.0 : 0.0, index == 1 ? 1.0 : 0.0, index == 2 ? 1.0 : 0.0};
  const auto c = project({o.x, o.y, o.z});
  if (d.part[0] == 't') {
    // The cursor's travel along the arrow's on-screen direction, scaled to
    // the arrow's world length.
    const double len = impl_->handleLength;
    const ts::Vec3 e = o + len * axis;
    const auto tip = project({e.x, e.y, e.z});
    if (c && tip) {
      const QPointF dir = *tip - *c;
      const double len2 = QPointF::dotProduct(dir, dir);
      if (len2 > 4) {
        const double t = QPointF::dotProduct(pos - d.press, dir) / len2 * len;
        pose.translation = o + t * axis;
      }
    }
  } else if (c) {
    // The angle the cursor turned about the handle's centre on screen,
    // positive about an axis that points at the camera.
    const double a = std::atan2(-(pos.y() - c->y()), pos.x() - c->x());
    d.angle += ts::wrapAngle(a - d.lastAngle);
    d.lastAngle = a;
    const osg::Vec3d eye = impl_->manipulator->getMatrix().getTrans();
    const ts::Vec3 toEye{eye.x() - o.x, eye.y() - o.y, eye.z() - o.z};
    const double sign = ts::dot(axis, toEye) >= 0 ? 1.0 : -1.0;
    pose.rotation = ts::axisAngle(axis, sign * d.angle) * d.start.rotation;
  }
  const auto rpy = ts::toRpy(pose.rotation);
  const QString name = QString::fromStdString(impl_->manipulated);
  Q_EMIT poseDragged(name, pose.translation.x, pose.translation.y, pose.translation.z, rpy[0],
                     rpy[1], rpy[2], finished);
}

void SceneView::mouseMoveEvent(QMouseEvent* event) {
  if (impl_->drag) {
    dragTo(event->position(), false);
    event->accept();
    return;
  }
  const QPointF p = event->position() * devicePixelRatioF();
  if (impl_->leftPressed && (event->position() - impl_->pressPos).manhattanLength() > 4)
    impl_->dragged = true;
  impl_->window->getEventQueue()->mouseMotion(static_cast<float>(p.x()), static_cast<float>(p.y()));
  if (event->buttons() != Qt::NoButton) update();
}

void SceneView::mouseReleaseEvent(QMouseEvent* event) {
  if (impl_->drag && event->button() == Qt::LeftButton) {
    dragTo(event->position(), true);
    impl_->drag.reset();
    event->accept();
    update();
    return;
  }
  const QPointF p = event->position() * devicePixelRatioF();
  if (int b = osgButton(event->button(), event->modifiers()))
    impl_->window->getEventQueue()->mouseButtonRelease(
        static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<unsigned>(b));
  update();
  if (event->button() == Qt::LeftButton && impl_->leftPressed) {
    impl_->leftPressed = false;
    if (!impl_->dragged) Q_EMIT picked(pickAt(event->position()));
  }
}

void SceneView::wheelEvent(QWheelEvent* event) {
  const int dy = event->angleDelta().y();
  if (dy == 0) return;
  // Wheel forward zooms in, as in RViz and most CAD tools, towards the
  // point under the cursor: the camera's centre and eye both move towards
  // it by the same factor (a scaling about that point), so it stays where
  // it is drawn. Nothing under the cursor, not even the ground: towards
  // the view's centre.
  const double factor = std::pow(0.85, dy / 120.0);
  osgGA::TrackballManipulator& m = *impl_->manipulator;
  const osg::Vec3d centre = m.getCenter();
  osg::Vec3d target = centre;
  if (const auto p = worldAt(event->position())) target = osg::Vec3d((*p)[0], (*p)[1], (*p)[2]);
  const double distance = m.getDistance() * factor;
  if (distance > 0.05 && distance < 400) {
    m.setCenter(target + (centre - target) * factor);
    m.setDistance(distance);
  }
  event->accept();
  update();
}

void SceneView::keyPressEvent(QKeyEvent* event) {
  // Space returns to the framing view, as in OSG's own viewers.
  if (event->key() == Qt::Key_Space) {
    resetView();
    event->accept();
    return;
  }
  // F frames the selection, as in Blender, Unity and RViz.
  if (event->key() == Qt::Key_F && event->modifiers() == Qt::NoModifier) {
    frameSelected();
    event->accept();
    return;
  }
  QOpenGLWidget::keyPressEvent(event);
}

}  // namespace tasp::widgets

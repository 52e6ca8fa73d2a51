#pragma once
// Base navigation's phases, shared by the files that implement them
// (navigation.cpp has the method's overview and `navigate`, which runs them):
//   navigation_grid.cpp      the grid frame, obstacle heights, occupancy raster
//   navigation_distance.cpp  the Euclidean distance transform and inflation
//   navigation_search.cpp    8-connected grid A*, line of sight, smoothing, yaw
//   navigation_lattice.cpp   the SE(2) heading lattice for narrow passages
//   navigation_verify.cpp    full collision checks of a path, and blame
// Internal to core/motion: not installed, not included outside src/.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "tasp/motion/motion.hpp"

namespace tasp::motion::nav {

using collision::BodyId;
using collision::CollisionQuery;
using collision::CollisionReport;
using collision::CollisionWorld;
using scene::SceneState;
using scene::Transform;
using scene::Vec3;

constexpr double kPi = 3.14159265358979323846;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kDefaultResolution = 0.05;
constexpr std::size_t kPollInterval = 1000;  // search expansions between budget polls
constexpr int kMapOwner = -2;                // owner of cells occupied by the scene's map

inline double yawOf(const Transform& t) { return std::atan2(t.rotation(1, 0), t.rotation(0, 0)); }
inline double wrapAngle(double a) { return std::remainder(a, 2 * kPi); }

inline std::string fixed2(double v) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

inline std::string point2(double x, double y) { return "(" + fixed2(x) + ", " + fixed2(y) + ")"; }

inline bool contains(const std::vector<int>& v, int x) {
  return std::find(v.begin(), v.end(), x) != v.end();
}

// Calls f(p) for world points whose convex hull contains the geometry:
// mesh vertices, box corners, and the corners of the bounding boxes of
// cylinders and spheres.
template <class F>
void forEachHullPoint(const scene::Geometry& g, const Transform& world, F&& f) {
  const Transform t = world * g.origin;
  auto corners = [&](Vec3 half) {
    for (int sx = -1; sx <= 1; sx += 2)
      for (int sy = -1; sy <= 1; sy += 2)
        for (int sz = -1; sz <= 1; sz += 2) f(t * Vec3{sx * half.x, sy * half.y, sz * half.z});
  };
  if (const auto* b = std::get_if<scene::Box>(&g.shape)) {
    corners(0.5 * b->size);
  } else if (const auto* c = std::get_if<scene::Cylinder>(&g.shape)) {
    corners({c->radius, c->radius, c->length / 2});
  } else if (const auto* s = std::get_if<scene::Sphere>(&g.shape)) {
    corners({s->radius, s->radius, s->radius});
  } else if (const auto* m = std::get_if<scene::MeshShape>(&g.shape)) {
    if (!m->mesh) return;
    for (const auto& v : m->mesh->vertices)
      f(t * Vec3{v.x * m->scale.x, v.y * m->scale.y, v.z * m->scale.z});
  }
}

// Horizontal radius about the base origin and highest point of a robot's
// collision geometry (with the objects it holds) in a state.
struct RobotExtent {
  double radius = 0;
  double top = -kInf;
  bool any = false;
};

// Calls f(p) for the hull points of every collision element of a robot, and
// of the objects it holds, in a state.
template <class F>
void forEachRobotHullPoint(const SceneState& state, int robot, F&& f) {
  const auto& sc = state.scene();
  std::vector<Transform> poses;
  state.linkPoses(robot, poses);
  const auto& links = sc.robots[static_cast<std::size_t>(robot)].model->links();
  for (std::size_t l = 0; l < links.size(); ++l)
    for (const auto& g : links[l].collisions) forEachHullPoint(g, poses[l], f);
  for (std::size_t o = 0; o < sc.objects.size(); ++o) {
    const auto& at = state.attachment(static_cast<int>(o));
    if (!at || at->robot != robot) continue;
    const Transform pose = state.objectPose(static_cast<int>(o));
    for (const auto& g : sc.objects[o].geometry) forEachHullPoint(g, pose, f);
  }
}

RobotExtent robotExtent(const SceneState& state, int robot);

// Heights of the obstacle slab for a robot (see the file comment).
void slabHeights(const SceneState& state, int robot, double& zMin, double& zMax);

// The grid frame: the scene's bounds padded by 1 m, united with the map's
// extent and (when navigating) the goal.
bool gridFrame(const CollisionWorld& world, const SceneState& state, double resolution,
               const std::vector<std::pair<double, double>>& extraPoints,
               CollisionWorld::GridSpec& spec, std::string& error);

// Raw occupancy with an owner per occupied cell.
struct Grid {
  CollisionWorld::GridSpec spec;
  std::vector<std::uint8_t> occupied;
  std::vector<int> owner;  // index into bodies, kMapOwner, or -1
  std::vector<BodyId> bodies;

  [[nodiscard]] std::size_t size() const { return occupied.size(); }
  [[nodiscard]] int index(int cx, int cy) const { return cy * spec.width + cx; }
  [[nodiscard]] bool inside(int cx, int cy) const {
    return cx >= 0 && cy >= 0 && cx < spec.width && cy < spec.height;
  }
  [[nodiscard]] int cellX(double x) const {
    return static_cast<int>(std::floor((x - spec.originX) / spec.resolution));
  }
  [[nodiscard]] int cellY(double y) const {
    return static_cast<int>(std::floor((y - spec.originY) / spec.resolution));
  }
  [[nodiscard]] double centreX(int cx) const { return spec.originX + (cx + 0.5) * spec.resolution; }
  [[nodiscard]] double centreY(int cy) const { return spec.originY + (cy + 0.5) * spec.resolution; }
  // Marks every cell that overlaps the open rectangle (x0, x1) x (y0, y1).
  void mark(double x0, double y0, double x1, double y1, int who) {
    const double eps = 1e-9 * spec.resolution;
    const int cx0 = std::max(0, cellX(x0 + eps)), cy0 = std::max(0, cellY(y0 + eps));
    const int cx1 = std::min(spec.width - 1, cellX(x1 - eps));
    const int cy1 = std::min(spec.height - 1, cellY(y1 - eps));
    for (int cy = cy0; cy <= cy1; ++cy)
      for (int cx = cx0; cx <= cx1; ++cx) {
        const auto i = static_cast<std::size_t>(index(cx, cy));
        if (occupied[i]) continue;
        occupied[i] = 1;
        owner[i] = who;
      }
  }
};

// The environment's raster for `robot`, plus the other robots (active in
// collision checks, absent from the raster) and what they hold, and the
// scene's map.
Grid buildOccupancy(const CollisionWorld& world, const SceneState& state, int robot,
                    const CollisionWorld::GridSpec& spec, const CollisionQuery& query);

// The grid as the point robot sees it.
struct Inflated {
  double radius = 0;
  std::vector<std::uint8_t> blocked;
  std::vector<double> clearance;  // metres from the cell to the nearest obstacle, minus radius
  std::vector<int> nearest;       // index of the nearest occupied cell, or -1
};

// Blocked cells and clearances for a robot of this radius.
Inflated inflate(const Grid& g, double radius);
// A copy of the inflated grid in which cells blocked only by inflation (not
// occupied) within `radius` of the given cells are open.
Inflated openEndZones(const Grid& g, const Inflated& inf, const std::vector<int>& ends,
                      double radius);

enum class SearchOutcome { Found, NoPath, Cancelled, TimeLimit };
struct SearchResult {
  SearchOutcome outcome = SearchOutcome::NoPath;
  std::vector<int> cells;  // start to goal
  std::size_t expansions = 0;
};

// 8-connected A* with the octile heuristic. A diagonal step needs both
// cells beside it free (no corner cutting).
SearchResult astar(const Grid& g, const Inflated& inf, int start, int goal, double clearanceCost,
                   const Budget& budget);
// True when the straight segment stays on unblocked cells (sampled at a
// quarter cell).
bool lineOfSight(const Grid& g, const Inflated& inf, double ax, double ay, double bx, double by);

struct Point {
  double x = 0, y = 0;
};

// Cell centres with the exact start and goal at the ends, collinear
// points removed.
std::vector<Point> cellPath(const Grid& g, const std::vector<int>& cells, Point start, Point goal);
// Greedy line-of-sight shortcutting on the inflated grid.
std::vector<Point> smooth(const Grid& g, const Inflated& inf, const std::vector<Point>& pts);
// Rows {x, y, yaw}: yaw turns linearly with the distance travelled.
std::vector<std::vector<double>> withYaw(const std::vector<Point>& pts, double startYaw,
                                         double goalYaw);
// Rows {x, y, yaw} that face along each segment: turn on the spot at the
// start, drive straight, turn at each waypoint, turn to the goal yaw at the
// end. Each segment is driven forwards or backwards, whichever needs the
// smaller turn. Yaw values are continuous (no wrap between rows).
std::vector<std::vector<double>> withHeading(const std::vector<Point>& pts, double startYaw,
                                             double goalYaw);

// The robot's footprint in its base frame: the bounding rectangle of its
// collision geometry (and held objects) in the XY plane, plus a margin.
struct Footprint {
  double x0 = 0, x1 = 0, y0 = 0, y1 = 0;
  double inscribed = 0, circumscribed = 0;
};
// The footprint of `robot` in this state, grown by `margin`.
Footprint baseFootprint(const SceneState& state, int robot, double margin);

struct LatticeResult {
  SearchOutcome outcome = SearchOutcome::NoPath;
  std::vector<std::vector<double>> rows;  // {x, y, yaw}
  std::size_t expansions = 0;
};

// A* over (cell, heading): one cell forwards or backwards along the heading,
// or a 45-degree turn on the spot. A state is free when the footprint
// rectangle at that heading covers no occupied cell (quick answers from the
// distance to the nearest obstacle when it is far or near enough); a turn
// also needs the footprint half-way through it free.
LatticeResult latticeSearch(const Grid& g, const Inflated& inf, double inflation,
                            const Footprint& fp, double sx, double sy, double startYaw, double gx,
                            double gy, double goalYaw, double clearanceCost, const Budget& budget);

struct Verification {
  bool ok = true;
  bool cancelled = false;
  bool timeLimit = false;
  std::vector<double> pose;
  CollisionReport report;
  std::size_t checks = 0;
};

// Full collision checks of the robot at poses along the rows, at most
// kCheckStep metres and kCheckAngle radians apart.
Verification verify(const CollisionWorld& world, const SceneState& start, int robot, double z,
                    const std::vector<std::vector<double>>& rows, const CollisionQuery& query,
                    const Budget& budget);

// The name of the body owning an obstacle cell ("the map ..." for the map).
std::string ownerName(const CollisionWorld& world, const Grid& g, int owner);
// Owner of the obstacle nearest to a cell (-1 when there is none).
int nearestOwner(const Grid& g, const Inflated& inf, int cell);
// Records "the robot's base vs the body owning an obstacle" in a report.
// The map is not a body: it is named in messages only.
void addBlocker(collision::CollisionReport& report, const CollisionWorld& world, const Grid& g,
                int robot, int owner);

}  // namespace tasp::motion::nav

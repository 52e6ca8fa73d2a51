// Base navigation for mobile robots: 8-connected grid A* on an occupancy
// grid derived from the scene geometry (united with the scene's map), with
// obstacles inflated by the footprint radius through an exact Euclidean
// distance transform, a cost that grows near obstacles, line-of-sight
// smoothing and a final verification with full collision checks.
//
// Choices worth knowing:
//   - Heights: obstacles count between kFloorClearance (0.05 m, so a floor
//     slab is ignored) and the robot's highest collision point at the start
//     configuration (links and attached objects) plus kTopMargin. Anything
//     the robot passes under (a door frame's top bar) is not an obstacle.
//     The robot's own configuration does not change while navigating.
//   - The footprint radius is RobotInstance::footprintRadius, or, when 0, the
//     largest horizontal distance from the base origin to any collision point
//     of the robot (and attached objects) at the start configuration.
//   - A cell is blocked when it is occupied or the distance from its centre
//     to the nearest occupied cell centre, less half a cell, is below the
//     radius. The distance transform keeps, for every cell, its nearest
//     occupied cell, so every blocked cell has an owner body.
//   - Other (non-furniture) robots are not in the collision world's raster;
//     their collision elements are added here by their axis-aligned bounds.
//   - The yaw column of the path is continuous: it goes from the start yaw
//     by the shortest turn, so the last value equals goalYaw modulo 2 pi
//     (exactly goalYaw whenever |goalYaw - startYaw| <= pi).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <queue>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "tasp/motion/motion.hpp"

namespace tasp::motion {

namespace {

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
constexpr double kFloorClearance = 0.05;  // zMin of the raster
constexpr double kTopMargin = 0.02;       // added to the robot's top for zMax
constexpr double kFallbackTop = 2.0;      // zMax when the robot has no geometry
constexpr double kBoundsPadding = 1.0;
constexpr double kCheckStep = 0.05;   // metres between verified poses
constexpr double kCheckAngle = 0.05;  // radians between verified poses
constexpr std::size_t kPollInterval = 1000;
constexpr std::size_t kMaxCells = 25'000'000;
constexpr int kMapOwner = -2;  // owner of cells occupied by the scene's map

double yawOf(const Transform& t) { return std::atan2(t.rotation(1, 0), t.rotation(0, 0)); }
double wrapAngle(double a) { return std::remainder(a, 2 * kPi); }

std::string fixed2(double v) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

std::string point2(double x, double y) { return "(" + fixed2(x) + ", " + fixed2(y) + ")"; }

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

RobotExtent robotExtent(const SceneState& state, int robot) {
  RobotExtent e;
  const Vec3 base = state.basePose(robot).translation;
  forEachRobotHullPoint(state, robot, [&](Vec3 p) {
    e.any = true;
    e.radius = std::max(e.radius, std::hypot(p.x - base.x, p.y - base.y));
    e.top = std::max(e.top, p.z);
  });
  return e;
}

// Heights of the obstacle slab for a robot (see the file comment).
void slabHeights(const SceneState& state, int robot, double& zMin, double& zMax) {
  zMin = kFloorClearance;
  zMax = kFallbackTop;
  if (robot < 0 || static_cast<std::size_t>(robot) >= state.scene().robots.size()) return;
  const RobotExtent e = robotExtent(state, robot);
  if (e.any) zMax = e.top + kTopMargin;
  zMax = std::max(zMax, zMin + 0.01);
}

// The grid frame: the scene's bounds padded by 1 m, united with the map's
// extent and (when navigating) the goal.
bool gridFrame(const CollisionWorld& world, const SceneState& state, double resolution,
               const std::vector<std::pair<double, double>>& extraPoints,
               CollisionWorld::GridSpec& spec, std::string& error) {
  Vec3 mn, mx;
  world.sceneBounds(state, mn, mx);
  double x0 = kInf, y0 = kInf, x1 = -kInf, y1 = -kInf;
  if (mn.x <= mx.x && mn.y <= mx.y) {
    x0 = mn.x - kBoundsPadding;
    y0 = mn.y - kBoundsPadding;
    x1 = mx.x + kBoundsPadding;
    y1 = mx.y + kBoundsPadding;
  }
  for (const auto& [px, py] : extraPoints) {
    x0 = std::min(x0, px - kBoundsPadding);
    y0 = std::min(y0, py - kBoundsPadding);
    x1 = std::max(x1, px + kBoundsPadding);
    y1 = std::max(y1, py + kBoundsPadding);
  }
  if (const auto& map = state.scene().map; map && map->width > 0 && map->height > 0) {
    x0 = std::min(x0, map->originX);
    y0 = std::min(y0, map->originY);
    x1 = std::max(x1, map->originX + map->width * map->resolution);
    y1 = std::max(y1, map->originY + map->height * map->resolution);
  }
  if (!(x0 < x1) || !(y0 < y1) || !std::isfinite(x1 - x0) || !std::isfinite(y1 - y0)) {
    error = "the scene has no extent to build a grid over";
    return false;
  }
  const double w = std::ceil((x1 - x0) / resolution), h = std::ceil((y1 - y0) / resolution);
  if (w * h > static_cast<double>(kMaxCells)) {
    error = "the navigation grid would have " + std::to_string(static_cast<long long>(w)) + " x " +
            std::to_string(static_cast<long long>(h)) + " cells at " + fixed2(resolution) +
            " m; use a coarser resolution";
    return false;
  }
  spec.originX = x0;
  spec.originY = y0;
  spec.resolution = resolution;
  spec.width = static_cast<int>(w);
  spec.height = static_cast<int>(h);
  return true;
}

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

bool contains(const std::vector<int>& v, int x) {
  return std::find(v.begin(), v.end(), x) != v.end();
}

Grid buildOccupancy(const CollisionWorld& world, const SceneState& state, int robot,
                    const CollisionWorld::GridSpec& spec, const CollisionQuery& query) {
  Grid g;
  g.spec = spec;
  auto raster = world.rasterizeEnvironment(state, query, spec);
  g.occupied = std::move(raster.occupied);
  g.owner = std::move(raster.owner);
  g.bodies = std::move(raster.bodies);
  const auto& sc = state.scene();

  // Other robots (active in collision checks, absent from the raster), and
  // the objects they hold, by the bounds of each collision element.
  auto markElement = [&](const scene::Geometry& geom, const Transform& pose, int slot) {
    double x0 = kInf, y0 = kInf, z0 = kInf, x1 = -kInf, y1 = -kInf, z1 = -kInf;
    forEachHullPoint(geom, pose, [&](Vec3 p) {
      x0 = std::min(x0, p.x);
      y0 = std::min(y0, p.y);
      z0 = std::min(z0, p.z);
      x1 = std::max(x1, p.x);
      y1 = std::max(y1, p.y);
      z1 = std::max(z1, p.z);
    });
    if (x0 > x1 || z1 < spec.zMin || z0 > spec.zMax) return;
    g.mark(x0, y0, x1, y1, slot);
  };
  std::vector<Transform> poses;
  for (std::size_t r = 0; r < sc.robots.size(); ++r) {
    const int ri = static_cast<int>(r);
    if (ri == robot || sc.robots[r].articulated || contains(query.ignoredRobots, ri)) continue;
    state.linkPoses(ri, poses);
    const auto& links = sc.robots[r].model->links();
    for (std::size_t l = 0; l < links.size(); ++l) {
      if (links[l].collisions.empty()) continue;
      const int slot = static_cast<int>(g.bodies.size());
      g.bodies.push_back({BodyId::Kind::RobotLink, ri, static_cast<int>(l)});
      for (const auto& geom : links[l].collisions) markElement(geom, poses[l], slot);
    }
  }
  for (std::size_t o = 0; o < sc.objects.size(); ++o) {
    const int oi = static_cast<int>(o);
    const auto& at = state.attachment(oi);
    if (!at || at->robot == robot || contains(query.ignoredRobots, at->robot) ||
        contains(query.ignoredObjects, oi))
      continue;
    const int slot = static_cast<int>(g.bodies.size());
    g.bodies.push_back({BodyId::Kind::Object, oi, -1});
    const Transform pose = state.objectPose(oi);
    for (const auto& geom : sc.objects[o].geometry) markElement(geom, pose, slot);
  }

  // The scene's map: every grid cell that overlaps an occupied map cell.
  if (const auto& map = sc.map; map && map->width > 0 && map->height > 0 &&
                                map->occupied.size() >= static_cast<std::size_t>(map->width) *
                                                            static_cast<std::size_t>(map->height)) {
    for (int my = 0; my < map->height; ++my)
      for (int mx = 0; mx < map->width; ++mx) {
        if (!map->at(mx, my)) continue;
        const double x0 = map->originX + mx * map->resolution;
        const double y0 = map->originY + my * map->resolution;
        g.mark(x0, y0, x0 + map->resolution, y0 + map->resolution, kMapOwner);
      }
  }
  return g;
}

// One line of the squared Euclidean distance transform (Felzenszwalb and
// Huttenlocher's lower envelope of parabolas). f[q] is a squared distance
// or infinity; d[x] = min_q (x - q)^2 + f[q], arg[x] the minimising q (-1
// when every f is infinite).
void envelope1d(const std::vector<double>& f, std::vector<double>& d, std::vector<int>& arg,
                std::vector<int>& v, std::vector<double>& z) {
  const int n = static_cast<int>(f.size());
  v.clear();
  z.clear();  // z[k]: left end of the region where parabola v[k] is lowest
  for (int q = 0; q < n; ++q) {
    const double fq = f[static_cast<std::size_t>(q)];
    if (!std::isfinite(fq)) continue;
    double s = -kInf;
    while (!v.empty()) {
      const int p = v.back();
      const double fp = f[static_cast<std::size_t>(p)];
      s = ((fq + static_cast<double>(q) * q) - (fp + static_cast<double>(p) * p)) / (2.0 * (q - p));
      if (s <= z.back()) {
        v.pop_back();
        z.pop_back();
      } else {
        break;
      }
    }
    if (v.empty()) s = -kInf;
    v.push_back(q);
    z.push_back(s);
  }
  std::size_t k = 0;
  for (int x = 0; x < n; ++x) {
    const auto xi = static_cast<std::size_t>(x);
    if (v.empty()) {
      d[xi] = kInf;
      arg[xi] = -1;
      continue;
    }
    while (k + 1 < v.size() && z[k + 1] <= x) ++k;
    const double dx = x - v[k];
    d[xi] = dx * dx + f[static_cast<std::size_t>(v[k])];
    arg[xi] = v[k];
  }
}

// The grid as the point robot sees it.
struct Inflated {
  double radius = 0;
  std::vector<std::uint8_t> blocked;
  std::vector<double> clearance;  // metres from the cell to the nearest obstacle, minus radius
  std::vector<int> nearest;       // index of the nearest occupied cell, or -1
};

Inflated inflate(const Grid& g, double radius) {
  const int w = g.spec.width, h = g.spec.height;
  const double res = g.spec.resolution;
  const std::size_t n = g.size();
  Inflated out;
  out.radius = radius;
  out.blocked.assign(n, 0);
  out.clearance.assign(n, kInf);
  out.nearest.assign(n, -1);

  // Pass 1: along columns (squared distances in rows, nearest row).
  std::vector<double> colDist(n, kInf);
  std::vector<int> colArg(n, -1);
  std::vector<int> v;
  std::vector<double> z;
  {
    std::vector<double> f(static_cast<std::size_t>(h)), d(static_cast<std::size_t>(h));
    std::vector<int> arg(static_cast<std::size_t>(h));
    for (int cx = 0; cx < w; ++cx) {
      for (int cy = 0; cy < h; ++cy)
        f[static_cast<std::size_t>(cy)] =
            g.occupied[static_cast<std::size_t>(g.index(cx, cy))] ? 0.0 : kInf;
      envelope1d(f, d, arg, v, z);
      for (int cy = 0; cy < h; ++cy) {
        const auto i = static_cast<std::size_t>(g.index(cx, cy));
        colDist[i] = d[static_cast<std::size_t>(cy)];
        colArg[i] = arg[static_cast<std::size_t>(cy)];
      }
    }
  }
  // Pass 2: along rows, over the column results.
  {
    std::vector<double> f(static_cast<std::size_t>(w)), d(static_cast<std::size_t>(w));
    std::vector<int> arg(static_cast<std::size_t>(w));
    for (int cy = 0; cy < h; ++cy) {
      for (int cx = 0; cx < w; ++cx)
        f[static_cast<std::size_t>(cx)] = colDist[static_cast<std::size_t>(g.index(cx, cy))];
      envelope1d(f, d, arg, v, z);
      for (int cx = 0; cx < w; ++cx) {
        const auto i = static_cast<std::size_t>(g.index(cx, cy));
        const int qx = arg[static_cast<std::size_t>(cx)];
        if (qx < 0) continue;
        const int qy = colArg[static_cast<std::size_t>(g.index(qx, cy))];
        out.nearest[i] = g.index(qx, qy);
        const double centres = std::sqrt(d[static_cast<std::size_t>(cx)]) * res;
        // The obstacle may fill its cell: measure to the cell's edge.
        const double toObstacle = std::max(0.0, centres - res / 2);
        out.clearance[i] = toObstacle - radius;
        out.blocked[i] = g.occupied[i] || toObstacle < radius ? 1 : 0;
      }
    }
  }
  return out;
}

enum class SearchOutcome { Found, NoPath, Cancelled, TimeLimit };
struct SearchResult {
  SearchOutcome outcome = SearchOutcome::NoPath;
  std::vector<int> cells;  // start to goal
  std::size_t expansions = 0;
};

// 8-connected A* with the octile heuristic. A diagonal step needs both
// cells beside it free (no corner cutting).
SearchResult astar(const Grid& g, const Inflated& inf, int start, int goal, double clearanceCost,
                   const Budget& budget) {
  SearchResult r;
  const int w = g.spec.width, h = g.spec.height;
  const double res = g.spec.resolution;
  const double band = std::max(2 * inf.radius, res);
  const std::size_t n = g.size();
  std::vector<double> cost(n, kInf);
  std::vector<int> parent(n, -1);
  std::vector<std::uint8_t> closed(n, 0);
  const int gx = goal % w, gy = goal / w;
  auto heuristic = [&](int c) {
    const int dx = std::abs(c % w - gx), dy = std::abs(c / w - gy);
    return res * (std::max(dx, dy) + (std::sqrt(2.0) - 1) * std::min(dx, dy));
  };
  auto factor = [&](int c) {
    const double cl = inf.clearance[static_cast<std::size_t>(c)];
    return 1 + clearanceCost * std::max(0.0, 1 - cl / band);
  };
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  cost[static_cast<std::size_t>(start)] = 0;
  open.push({heuristic(start), start});
  static constexpr int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
  static constexpr int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  auto passable = [&](int cx, int cy) {
    return cx >= 0 && cy >= 0 && cx < w && cy < h &&
           !inf.blocked[static_cast<std::size_t>(cy * w + cx)];
  };
  while (!open.empty()) {
    const int c = open.top().second;
    open.pop();
    if (closed[static_cast<std::size_t>(c)]) continue;
    closed[static_cast<std::size_t>(c)] = 1;
    if (++r.expansions % kPollInterval == 0) {
      const StopReason stop = budget.exhausted();
      if (stop == StopReason::Cancelled) {
        r.outcome = SearchOutcome::Cancelled;
        return r;
      }
      if (stop == StopReason::TimeLimit) {
        r.outcome = SearchOutcome::TimeLimit;
        return r;
      }
    }
    if (c == goal) {
      for (int p = goal; p >= 0; p = parent[static_cast<std::size_t>(p)]) r.cells.push_back(p);
      std::reverse(r.cells.begin(), r.cells.end());
      r.outcome = SearchOutcome::Found;
      return r;
    }
    const int cx = c % w, cy = c / w;
    for (int k = 0; k < 8; ++k) {
      const int nx = cx + kDx[k], ny = cy + kDy[k];
      if (!passable(nx, ny)) continue;
      const bool diagonal = k >= 4;
      if (diagonal && (!passable(nx, cy) || !passable(cx, ny))) continue;
      const int nc = ny * w + nx;
      if (closed[static_cast<std::size_t>(nc)]) continue;
      const double step = (diagonal ? std::sqrt(2.0) : 1.0) * res * factor(nc);
      const double nextCost = cost[static_cast<std::size_t>(c)] + step;
      if (nextCost < cost[static_cast<std::size_t>(nc)]) {
        cost[static_cast<std::size_t>(nc)] = nextCost;
        parent[static_cast<std::size_t>(nc)] = c;
        open.push({nextCost + heuristic(nc), nc});
      }
    }
  }
  r.outcome = SearchOutcome::NoPath;
  return r;
}

// True when the straight segment stays on unblocked cells (sampled at a
// quarter cell).
bool lineOfSight(const Grid& g, const Inflated& inf, double ax, double ay, double bx, double by) {
  const double len = std::hypot(bx - ax, by - ay);
  const int steps = std::max(1, static_cast<int>(std::ceil(len / (g.spec.resolution / 4))));
  for (int i = 0; i <= steps; ++i) {
    const double t = static_cast<double>(i) / steps;
    const int cx = g.cellX(ax + t * (bx - ax)), cy = g.cellY(ay + t * (by - ay));
    if (!g.inside(cx, cy) || inf.blocked[static_cast<std::size_t>(g.index(cx, cy))]) return false;
  }
  return true;
}

struct Point {
  double x = 0, y = 0;
};

// Cell centres with the exact start and goal at the ends, collinear
// points removed.
std::vector<Point> cellPath(const Grid& g, const std::vector<int>& cells, Point start, Point goal) {
  std::vector<Point> pts;
  const int w = g.spec.width;
  for (int c : cells) pts.push_back({g.centreX(c % w), g.centreY(c / w)});
  if (pts.empty()) return {start, goal};
  pts.front() = start;
  if (pts.size() == 1) pts.push_back(goal);
  pts.back() = goal;
  std::vector<Point> out{pts.front()};
  for (std::size_t i = 1; i + 1 < pts.size(); ++i) {
    const Point& a = out.back();
    const Point& b = pts[i];
    const Point& c = pts[i + 1];
    const double crossZ = (b.x - a.x) * (c.y - b.y) - (b.y - a.y) * (c.x - b.x);
    if (std::abs(crossZ) > 1e-12) out.push_back(b);
  }
  out.push_back(pts.back());
  return out;
}

// Greedy line-of-sight shortcutting on the inflated grid.
std::vector<Point> smooth(const Grid& g, const Inflated& inf, const std::vector<Point>& pts) {
  std::vector<Point> out{pts.front()};
  std::size_t i = 0;
  while (i + 1 < pts.size()) {
    std::size_t j = i + 1;
    while (j + 1 < pts.size() &&
           lineOfSight(g, inf, pts[i].x, pts[i].y, pts[j + 1].x, pts[j + 1].y))
      ++j;
    out.push_back(pts[j]);
    i = j;
  }
  return out;
}

// Rows {x, y, yaw}: yaw turns linearly with the distance travelled.
std::vector<std::vector<double>> withYaw(const std::vector<Point>& pts, double startYaw,
                                         double goalYaw) {
  const double turn = wrapAngle(goalYaw - startYaw);
  double endYaw = startYaw + turn;
  if (std::abs(endYaw - goalYaw) < 1e-9) endYaw = goalYaw;
  double total = 0;
  for (std::size_t i = 1; i < pts.size(); ++i)
    total += std::hypot(pts[i].x - pts[i - 1].x, pts[i].y - pts[i - 1].y);
  std::vector<std::vector<double>> rows;
  double s = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (i > 0) s += std::hypot(pts[i].x - pts[i - 1].x, pts[i].y - pts[i - 1].y);
    double yaw = total > 0 ? startYaw + turn * (s / total) : startYaw;
    if (i + 1 == pts.size()) yaw = endYaw;
    rows.push_back({pts[i].x, pts[i].y, yaw});
  }
  return rows;
}

// Rows {x, y, yaw} that face along each segment: turn on the spot at the
// start, drive straight, turn at each waypoint, turn to the goal yaw at the
// end. Each segment is driven forwards or backwards, whichever needs the
// smaller turn. Yaw values are continuous (no wrap between rows).
std::vector<std::vector<double>> withHeading(const std::vector<Point>& pts, double startYaw,
                                             double goalYaw) {
  std::vector<std::vector<double>> rows;
  double yaw = startYaw;
  auto push = [&](const Point& p, double y) {
    if (!rows.empty() && std::abs(rows.back()[0] - p.x) < 1e-12 &&
        std::abs(rows.back()[1] - p.y) < 1e-12 && std::abs(rows.back()[2] - y) < 1e-9)
      return;
    rows.push_back({p.x, p.y, y});
  };
  push(pts.front(), yaw);
  for (std::size_t i = 1; i < pts.size(); ++i) {
    const double dx = pts[i].x - pts[i - 1].x, dy = pts[i].y - pts[i - 1].y;
    if (std::hypot(dx, dy) < 1e-9) continue;
    const double forward = wrapAngle(std::atan2(dy, dx) - yaw);
    const double backward = wrapAngle(forward + kPi);
    yaw += std::abs(forward) <= std::abs(backward) ? forward : backward;
    push(pts[i - 1], yaw);
    push(pts[i], yaw);
  }
  double endYaw = yaw + wrapAngle(goalYaw - yaw);
  if (std::abs(wrapAngle(endYaw - goalYaw)) < 1e-9 && std::abs(endYaw - goalYaw) < 1e-6)
    endYaw = goalYaw;
  push(pts.back(), endYaw);
  if (rows.size() == 1) rows.push_back(rows.front());
  return rows;
}

// A copy of the inflated grid in which cells blocked only by inflation (not
// occupied) within `radius` of the given cells are open.
Inflated openEndZones(const Grid& g, const Inflated& inf, const std::vector<int>& ends,
                      double radius) {
  Inflated out = inf;
  const int w = g.spec.width, h = g.spec.height;
  const int reach = static_cast<int>(std::ceil(radius / g.spec.resolution)) + 1;
  for (int e : ends) {
    const int ex = e % w, ey = e / w;
    for (int cy = std::max(0, ey - reach); cy <= std::min(h - 1, ey + reach); ++cy)
      for (int cx = std::max(0, ex - reach); cx <= std::min(w - 1, ex + reach); ++cx) {
        const std::size_t c = static_cast<std::size_t>(cy * w + cx);
        if (g.occupied[c]) continue;
        if (std::hypot(cx - ex, cy - ey) * g.spec.resolution <= radius + g.spec.resolution)
          out.blocked[c] = 0;
      }
  }
  return out;
}

// ---- SE(2) lattice search: the fallback for narrow passages, where the
// circle the grid plans with says "fits" but the robot's real (long) shape
// only fits at some headings (Spot through a doorway).

// The robot's footprint in its base frame: the bounding rectangle of its
// collision geometry (and held objects) in the XY plane, plus a margin.
struct Footprint {
  double x0 = 0, x1 = 0, y0 = 0, y1 = 0;
  double inscribed = 0, circumscribed = 0;
};

Footprint baseFootprint(const SceneState& state, int robot, double margin) {
  Footprint f{kInf, -kInf, kInf, -kInf, 0, 0};
  const Transform toBase = state.basePose(robot).inverse();
  forEachRobotHullPoint(state, robot, [&](Vec3 p) {
    const Vec3 b = toBase * p;
    f.x0 = std::min(f.x0, b.x);
    f.x1 = std::max(f.x1, b.x);
    f.y0 = std::min(f.y0, b.y);
    f.y1 = std::max(f.y1, b.y);
  });
  if (f.x0 > f.x1) return {};
  f.x0 -= margin;
  f.x1 += margin;
  f.y0 -= margin;
  f.y1 += margin;
  f.inscribed = std::max(0.0, std::min({-f.x0, f.x1, -f.y0, f.y1}));
  f.circumscribed = std::max(
      std::hypot(f.x0, f.y0),
      std::max(std::hypot(f.x0, f.y1), std::max(std::hypot(f.x1, f.y0), std::hypot(f.x1, f.y1))));
  return f;
}

constexpr int kHeadings = 8;  // 45 degrees apart; moves stay on the grid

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
                            double gy, double goalYaw, double clearanceCost, const Budget& budget) {
  LatticeResult out;
  const int w = g.spec.width;
  const double res = g.spec.resolution;
  // Cell offsets covered at 16 headings (the odd ones are half-turns).
  std::vector<std::vector<std::pair<int, int>>> cover(2 * kHeadings);
  for (int k = 0; k < 2 * kHeadings; ++k) {
    const double yaw = k * kPi / kHeadings;
    const double c = std::cos(yaw), s = std::sin(yaw);
    std::vector<std::pair<int, int>>& cells = cover[static_cast<std::size_t>(k)];
    for (double x = fp.x0; x <= fp.x1 + 1e-9; x += res / 2)
      for (double y = fp.y0; y <= fp.y1 + 1e-9; y += res / 2)
        cells.emplace_back(static_cast<int>(std::lround((c * x - s * y) / res)),
                           static_cast<int>(std::lround((s * x + c * y) / res)));
    std::sort(cells.begin(), cells.end());
    cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
  }
  auto toObstacle = [&](int c) { return inf.clearance[static_cast<std::size_t>(c)] + inflation; };
  auto freeAt = [&](int cx, int cy, int k16) {
    if (!g.inside(cx, cy)) return false;
    const int c = g.index(cx, cy);
    if (g.occupied[static_cast<std::size_t>(c)]) return false;
    const double d = toObstacle(c);
    if (d >= fp.circumscribed + res) return true;
    if (d + res < fp.inscribed) return false;
    for (const auto& [ox, oy] : cover[static_cast<std::size_t>(k16)]) {
      const int x = cx + ox, y = cy + oy;
      if (!g.inside(x, y) || g.occupied[static_cast<std::size_t>(g.index(x, y))]) return false;
    }
    return true;
  };
  auto headingOf = [&](double yaw) {
    const int k = static_cast<int>(std::lround(yaw / (2 * kPi / kHeadings)));
    return ((k % kHeadings) + kHeadings) % kHeadings;
  };
  const int scx = g.cellX(sx), scy = g.cellY(sy), gcx = g.cellX(gx), gcy = g.cellY(gy);
  if (!g.inside(scx, scy) || !g.inside(gcx, gcy)) return out;
  const int k0 = headingOf(startYaw);
  const int kGoal = headingOf(goalYaw);
  if (!freeAt(scx, scy, 2 * k0)) return out;
  const std::size_t n = g.size() * kHeadings;
  std::vector<double> cost(n, kInf);
  std::vector<int> parent(n, -1);
  std::vector<std::uint8_t> closed(n, 0);
  auto id = [&](int cx, int cy, int k) { return g.index(cx, cy) * kHeadings + k; };
  auto heuristic = [&](int cx, int cy) {
    const int dx = std::abs(cx - gcx), dy = std::abs(cy - gcy);
    return res * (std::max(dx, dy) + (std::sqrt(2.0) - 1) * std::min(dx, dy));
  };
  auto factor = [&](int c) {
    const double band = std::max(2 * inflation, res);
    return 1 + clearanceCost * std::max(0.0, 1 - inf.clearance[static_cast<std::size_t>(c)] / band);
  };
  static constexpr int kDx[kHeadings] = {1, 1, 0, -1, -1, -1, 0, 1};
  static constexpr int kDy[kHeadings] = {0, 1, 1, 1, 0, -1, -1, -1};
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  const int s0 = id(scx, scy, k0);
  cost[static_cast<std::size_t>(s0)] = 0;
  open.push({heuristic(scx, scy), s0});
  int reached = -1;
  while (!open.empty()) {
    const int cur = open.top().second;
    open.pop();
    if (closed[static_cast<std::size_t>(cur)]) continue;
    closed[static_cast<std::size_t>(cur)] = 1;
    if (++out.expansions % kPollInterval == 0) {
      const StopReason stop = budget.exhausted();
      if (stop != StopReason::None) {
        out.outcome =
            stop == StopReason::Cancelled ? SearchOutcome::Cancelled : SearchOutcome::TimeLimit;
        return out;
      }
    }
    const int k = cur % kHeadings, c = cur / kHeadings, cx = c % w, cy = c / w;
    // The goal is its cell at the heading nearest the goal yaw, so the last
    // turn (under 22.5 degrees) is small; turning on the spot at the goal is
    // part of the search, where its sweep is checked.
    if (cx == gcx && cy == gcy && k == kGoal) {
      reached = cur;
      break;
    }
    auto relax = [&](int nx, int ny, int nk, double step) {
      const int next = id(nx, ny, nk);
      if (closed[static_cast<std::size_t>(next)]) return;
      const double nc = cost[static_cast<std::size_t>(cur)] + step;
      if (nc < cost[static_cast<std::size_t>(next)]) {
        cost[static_cast<std::size_t>(next)] = nc;
        parent[static_cast<std::size_t>(next)] = cur;
        open.push({nc + heuristic(nx, ny), next});
      }
    };
    const double len = (k % 2 ? std::sqrt(2.0) : 1.0) * res;
    for (int dir : {1, -1}) {
      const int nx = cx + dir * kDx[k], ny = cy + dir * kDy[k];
      if (!freeAt(nx, ny, 2 * k)) continue;
      relax(nx, ny, k, len * factor(g.index(nx, ny)) * (dir > 0 ? 1.0 : 1.5));
    }
    for (int turn : {1, -1}) {
      const int nk = (k + turn + kHeadings) % kHeadings;
      const int half = (2 * k + turn + 2 * kHeadings) % (2 * kHeadings);
      if (!freeAt(cx, cy, half) || !freeAt(cx, cy, 2 * nk)) continue;
      relax(cx, cy, nk, 0.1 + res);
    }
  }
  if (reached < 0) return out;
  std::vector<int> chain;
  for (int p = reached; p >= 0; p = parent[static_cast<std::size_t>(p)]) chain.push_back(p);
  std::reverse(chain.begin(), chain.end());
  // Rows: the exact start, the lattice states (collinear runs merged), the
  // exact goal position, then the goal yaw. Yaw is kept continuous.
  double yaw = startYaw;
  auto pushRow = [&](double x, double y, double targetYaw) {
    yaw += wrapAngle(targetYaw - yaw);
    if (!out.rows.empty()) {
      const auto& b = out.rows.back();
      if (std::abs(b[0] - x) < 1e-12 && std::abs(b[1] - y) < 1e-12 && std::abs(b[2] - yaw) < 1e-9)
        return;
    }
    out.rows.push_back({x, y, yaw});
  };
  pushRow(sx, sy, startYaw);
  for (std::size_t i = 0; i < chain.size(); ++i) {
    const int k = chain[i] % kHeadings, c = chain[i] / kHeadings;
    const bool last = i + 1 == chain.size();
    // Skip the middle of straight runs.
    if (!last && i > 0 && chain[i + 1] % kHeadings == k && chain[i - 1] % kHeadings == k) continue;
    const double x = i == 0 ? sx : (last ? gx : g.centreX(c % w));
    const double y = i == 0 ? sy : (last ? gy : g.centreY(c / w));
    pushRow(x, y, k * 2 * kPi / kHeadings);
  }
  pushRow(gx, gy, goalYaw);
  if (out.rows.size() == 1) out.rows.push_back(out.rows.front());
  out.outcome = SearchOutcome::Found;
  return out;
}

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
                    const Budget& budget) {
  Verification out;
  SceneState s = start;
  auto checkAt = [&](double x, double y, double yaw) {
    s.setBasePose(robot, Transform::planar(x, y, yaw, z));
    ++out.checks;
    if (!world.inCollision(s, query)) return true;
    CollisionQuery all = query;
    all.allContacts = true;
    out.ok = false;
    out.pose = {x, y, yaw};
    out.report = world.check(s, all);
    return false;
  };
  if (rows.empty()) return out;
  if (!checkAt(rows[0][0], rows[0][1], rows[0][2])) return out;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const auto& a = rows[i - 1];
    const auto& b = rows[i];
    const double len = std::hypot(b[0] - a[0], b[1] - a[1]);
    const double turn = std::abs(b[2] - a[2]);
    const int steps = std::max(
        1, static_cast<int>(std::ceil(std::max(len / kCheckStep, turn / kCheckAngle) - 1e-9)));
    for (int k = 1; k <= steps; ++k) {
      const StopReason stop = budget.exhausted();
      if (stop != StopReason::None) {
        out.ok = false;
        out.cancelled = stop == StopReason::Cancelled;
        out.timeLimit = stop == StopReason::TimeLimit;
        return out;
      }
      const double t = static_cast<double>(k) / steps;
      if (!checkAt(a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2])))
        return out;
    }
  }
  return out;
}

std::string ownerName(const CollisionWorld& world, const Grid& g, int owner) {
  if (owner == kMapOwner) {
    const auto& map = world.scene().map;
    return map && !map->sourcePath.empty() ? "the map " + map->sourcePath : "the map";
  }
  if (owner < 0 || static_cast<std::size_t>(owner) >= g.bodies.size()) return "an obstacle";
  return world.bodyName(g.bodies[static_cast<std::size_t>(owner)]);
}

// Owner of the obstacle nearest to a cell (-1 when there is none).
int nearestOwner(const Grid& g, const Inflated& inf, int cell) {
  const int n = inf.nearest[static_cast<std::size_t>(cell)];
  return n < 0 ? -1 : g.owner[static_cast<std::size_t>(n)];
}

// Records "the robot's base vs the body owning an obstacle" in a report.
// The map is not a body: it is named in messages only.
void addBlocker(collision::CollisionReport& report, const CollisionWorld& world, const Grid& g,
                int robot, int owner) {
  if (owner < 0 || static_cast<std::size_t>(owner) >= g.bodies.size()) return;
  collision::Contact c;
  c.first = {BodyId::Kind::RobotLink, robot, 0};
  c.firstName = world.bodyName(c.first);
  c.second = g.bodies[static_cast<std::size_t>(owner)];
  c.secondName = world.bodyName(c.second);
  report.collision = true;
  report.contacts.push_back(std::move(c));
}

double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

scene::OccupancyGrid occupancyFromGeometry(const collision::CollisionWorld& world,
                                           const scene::SceneState& state, int robot,
                                           double resolution,
                                           const collision::CollisionQuery& query) {
  scene::OccupancyGrid out;
  if (!(resolution > 0) || !std::isfinite(resolution)) resolution = kDefaultResolution;
  out.resolution = resolution;
  CollisionWorld::GridSpec spec;
  std::string error;
  if (!gridFrame(world, state, resolution, {}, spec, error)) return out;
  slabHeights(state, robot, spec.zMin, spec.zMax);
  Grid g = buildOccupancy(world, state, robot, spec, query);
  out.originX = spec.originX;
  out.originY = spec.originY;
  out.width = spec.width;
  out.height = spec.height;
  out.occupied = std::move(g.occupied);
  return out;
}

MotionResult navigate(const collision::CollisionWorld& world, const scene::SceneState& start,
                      const NavigationRequest& request, const Budget& budget) {
  const auto t0 = std::chrono::steady_clock::now();
  MotionResult result;
  auto finish = [&](MotionStatus status, std::string message) {
    result.status = status;
    result.message = std::move(message);
    result.planningSeconds = secondsSince(t0);
    if (status != MotionStatus::Success) result.path = {};
    return result;
  };

  // ---- the request
  const auto& sc = start.scene();
  const int robot = request.robot;
  if (robot < 0 || static_cast<std::size_t>(robot) >= sc.robots.size())
    return finish(MotionStatus::InvalidRequest,
                  "navigate: no robot with index " + std::to_string(robot));
  const auto& inst = sc.robots[static_cast<std::size_t>(robot)];
  if (!inst.mobile || inst.articulated)
    return finish(MotionStatus::InvalidRequest,
                  "navigate: robot '" + inst.name + "' has no mobile base");
  if (!std::isfinite(request.goalX) || !std::isfinite(request.goalY) ||
      !std::isfinite(request.goalYaw))
    return finish(MotionStatus::InvalidRequest,
                  "navigate: the goal pose of '" + inst.name + "' is not finite");
  if (!std::isfinite(request.resolution) || request.resolution < 0)
    return finish(MotionStatus::InvalidRequest, "navigate: invalid grid resolution");
  if (!std::isfinite(request.clearanceCost) || request.clearanceCost < 0)
    return finish(MotionStatus::InvalidRequest, "navigate: invalid clearance cost");
  if (!scene::isFinite(start.basePose(robot)))
    return finish(MotionStatus::InvalidRequest,
                  "navigate: the base pose of '" + inst.name + "' is not finite");
  switch (budget.exhausted()) {
    case StopReason::Cancelled: return finish(MotionStatus::Cancelled, "navigate: cancelled");
    case StopReason::TimeLimit: return finish(MotionStatus::NoPath, "navigate: time limit");
    case StopReason::None: break;
  }

  const Transform& base = start.basePose(robot);
  const double sx = base.translation.x, sy = base.translation.y, sz = base.translation.z;
  const double startYaw = yawOf(base);
  const double gx = request.goalX, gy = request.goalY, goalYaw = request.goalYaw;
  const double resolution = request.resolution > 0 ? request.resolution : kDefaultResolution;
  const std::string goalText = point2(gx, gy);

  // ---- the grid
  const RobotExtent extent = robotExtent(start, robot);
  const double radius = inst.footprintRadius > 0 ? inst.footprintRadius : extent.radius;
  CollisionWorld::GridSpec spec;
  std::string error;
  if (!gridFrame(world, start, resolution, {{sx, sy}, {gx, gy}}, spec, error))
    return finish(MotionStatus::InvalidRequest, "navigate: " + error);
  slabHeights(start, robot, spec.zMin, spec.zMax);
  const Grid grid = buildOccupancy(world, start, robot, spec, request.query);
  const Inflated inf = inflate(grid, radius);
  const int startCell = grid.index(grid.cellX(sx), grid.cellY(sy));
  const int goalCell = grid.index(grid.cellX(gx), grid.cellY(gy));

  // ---- the ends
  CollisionQuery allContacts = request.query;
  allContacts.allContacts = true;
  {
    CollisionReport r = world.check(start, allContacts);
    if (r.collision) {
      result.contacts = r;
      return finish(MotionStatus::StartInCollision,
                    "the start pose of '" + inst.name + "' is in collision: " + r.describe());
    }
    if (grid.occupied[static_cast<std::size_t>(startCell)]) {
      const int owner = nearestOwner(grid, inf, startCell);
      addBlocker(result.contacts, world, grid, robot, owner);
      return finish(MotionStatus::StartInCollision, "the start " + point2(sx, sy) + " of '" +
                                                        inst.name + "' is on an obstacle cell of " +
                                                        ownerName(world, grid, owner));
    }
  }
  {
    SceneState atGoal = start;
    atGoal.setBasePose(robot, Transform::planar(gx, gy, goalYaw, sz));
    CollisionReport r = world.check(atGoal, allContacts);
    if (r.collision) {
      result.contacts = r;
      return finish(MotionStatus::GoalInCollision, "the goal " + goalText + " of '" + inst.name +
                                                       "' is in collision: " + r.describe());
    }
    if (grid.occupied[static_cast<std::size_t>(goalCell)]) {
      const int owner = nearestOwner(grid, inf, goalCell);
      addBlocker(result.contacts, world, grid, robot, owner);
      return finish(MotionStatus::GoalInCollision, "the goal " + goalText + " of '" + inst.name +
                                                       "' is on an obstacle cell of " +
                                                       ownerName(world, grid, owner));
    }
  }
  // Both ends passed the full collision check, but may lie within the
  // footprint radius of an obstacle (a robot parked beside a table). Cells
  // blocked only by inflation near them are opened so the search can leave
  // the start and reach the goal; their clearance cost stays high, and the
  // path's full verification below decides.
  const Inflated searchInf = openEndZones(grid, inf, {startCell, goalCell}, radius);

  // ---- the search
  const SearchResult search =
      astar(grid, searchInf, startCell, goalCell, request.clearanceCost, budget);
  if (search.outcome == SearchOutcome::Cancelled)
    return finish(MotionStatus::Cancelled, "navigate: cancelled");
  if (search.outcome == SearchOutcome::TimeLimit)
    return finish(MotionStatus::NoPath, "no path for " + inst.name + "'s base to " + goalText +
                                            ": time limit after " +
                                            std::to_string(search.expansions) + " expansions");
  if (search.outcome == SearchOutcome::NoPath) {
    // Explain: plan again without movable objects and furniture; what the
    // path found there runs into on the real grid is what blocks the way.
    CollisionQuery relaxed = request.query;
    relaxed.ignoreMovableObjects = true;
    for (std::size_t r = 0; r < sc.robots.size(); ++r)
      if (sc.robots[r].articulated && !contains(relaxed.ignoredRobots, static_cast<int>(r)))
        relaxed.ignoredRobots.push_back(static_cast<int>(r));
    const Grid staticGrid = buildOccupancy(world, start, robot, spec, relaxed);
    const Inflated staticInf = inflate(staticGrid, radius);
    SearchResult again;
    const Inflated staticSearch =
        openEndZones(staticGrid, staticInf, {startCell, goalCell}, radius);
    if (!staticGrid.occupied[static_cast<std::size_t>(startCell)] &&
        !staticGrid.occupied[static_cast<std::size_t>(goalCell)])
      again = astar(staticGrid, staticSearch, startCell, goalCell, request.clearanceCost, budget);
    if (again.outcome == SearchOutcome::Cancelled)
      return finish(MotionStatus::Cancelled, "navigate: cancelled");
    if (again.outcome != SearchOutcome::Found)
      return finish(MotionStatus::NoPath, "no path for " + inst.name + "'s base to " + goalText +
                                              ": the goal is unreachable in the static map");
    std::vector<int> owners;
    auto blame = [&](int cell) {
      if (!searchInf.blocked[static_cast<std::size_t>(cell)]) return;
      const int owner = nearestOwner(grid, inf, cell);
      if (!contains(owners, owner)) owners.push_back(owner);
    };
    const int w = spec.width;
    for (std::size_t i = 0; i < again.cells.size(); ++i) {
      blame(again.cells[i]);
      if (i == 0) continue;
      const int a = again.cells[i - 1], b = again.cells[i];
      if (a % w != b % w && a / w != b / w) {  // a diagonal step: the cells beside it
        blame((a / w) * w + b % w);
        blame((b / w) * w + a % w);
      }
    }
    std::string names;
    for (int owner : owners) {
      if (!names.empty()) names += ", ";
      names += ownerName(world, grid, owner);
      addBlocker(result.contacts, world, grid, robot, owner);
    }
    if (names.empty()) names = "obstacles too close together";
    return finish(MotionStatus::NoPath,
                  "no path for " + inst.name + "'s base to " + goalText + ": blocked by " + names);
  }

  // ---- the path, verified
  const std::vector<Point> raw = cellPath(grid, search.cells, {sx, sy}, {gx, gy});
  const std::vector<Point> smoothed = smooth(grid, searchInf, raw);
  // Candidates in order: the smoothed path with the yaw turning evenly, the
  // smoothed path facing along each segment (turning on the spot at the
  // waypoints, forwards or backwards, whichever turns less), then the cell
  // path in both ways. The first that passes the full check is returned;
  // when none does, the first one's collision is reported.
  std::vector<std::vector<std::vector<double>>> candidates{
      withYaw(smoothed, startYaw, goalYaw), withHeading(smoothed, startYaw, goalYaw)};
  if (raw.size() > smoothed.size()) {
    candidates.push_back(withYaw(raw, startYaw, goalYaw));
    candidates.push_back(withHeading(raw, startYaw, goalYaw));
  }
  std::vector<std::vector<double>> rows;
  Verification check;
  std::size_t checks = 0;
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    Verification v = verify(world, start, robot, sz, candidates[i], request.query, budget);
    checks += v.checks;
    if (i == 0 || v.ok || v.cancelled || v.timeLimit) {
      rows = candidates[i];
      check = std::move(v);
    }
    if (check.ok || check.cancelled || check.timeLimit) break;
  }
  std::size_t latticeExpansions = 0;
  if (!check.ok && !check.cancelled && !check.timeLimit) {
    // The circle said the way is wide enough, the robot's shape disagreed:
    // search over headings with the real footprint.
    const Footprint fp = baseFootprint(start, robot, 0.02);
    const LatticeResult lattice = latticeSearch(grid, searchInf, radius, fp, sx, sy, startYaw, gx,
                                                gy, goalYaw, request.clearanceCost, budget);
    latticeExpansions = lattice.expansions;
    if (lattice.outcome == SearchOutcome::Cancelled)
      return finish(MotionStatus::Cancelled, "navigate: cancelled");
    if (lattice.outcome == SearchOutcome::Found) {
      Verification v = verify(world, start, robot, sz, lattice.rows, request.query, budget);
      checks += v.checks;
      if (v.ok || v.cancelled || v.timeLimit) {
        rows = lattice.rows;
        check = std::move(v);
      }
    }
  }
  if (check.cancelled) return finish(MotionStatus::Cancelled, "navigate: cancelled");
  if (check.timeLimit)
    return finish(MotionStatus::NoPath,
                  "no path for " + inst.name + "'s base to " + goalText + ": time limit");
  if (!check.ok) {
    result.contacts = check.report;
    return finish(MotionStatus::NoPath, "no path for " + inst.name + "'s base to " + goalText +
                                            ": the grid path collides at " +
                                            point2(check.pose[0], check.pose[1]) + " yaw " +
                                            fixed2(check.pose[2]) + ": " + check.report.describe());
  }

  result.path.variableNames = {"base_x", "base_y", "base_yaw"};
  result.path.waypoints = std::move(rows);
  timeParameterize(result.path, {0.5, 0.5, 1.0});
  double travelled = 0;
  for (std::size_t i = 1; i < result.path.waypoints.size(); ++i)
    travelled += std::hypot(result.path.waypoints[i][0] - result.path.waypoints[i - 1][0],
                            result.path.waypoints[i][1] - result.path.waypoints[i - 1][1]);
  const std::string summary =
      "path of " + fixed2(travelled) + " m with " + std::to_string(result.path.waypoints.size()) +
      " waypoints; A* expanded " + std::to_string(search.expansions) +
      (latticeExpansions ? " (+" + std::to_string(latticeExpansions) + " on the heading lattice)"
                         : std::string()) +
      " of " + std::to_string(spec.width) + " x " + std::to_string(spec.height) + " cells; " +
      std::to_string(checks) + " collision checks";
  return finish(MotionStatus::Success, summary);
}

}  // namespace tasp::motion

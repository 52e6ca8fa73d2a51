// Navigation, phase 1: the grid. Its frame (the scene's bounds padded, the
// map and the navigation's ends), the heights of the obstacle slab, and the
// occupancy raster with an owner body per occupied cell (navigation.cpp
// explains the choices).
#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "navigation_phases.hpp"

namespace tasp::motion::nav {

namespace {
constexpr double kFloorClearance = 0.05;  // zMin of the raster
constexpr double kTopMargin = 0.02;       // added to the robot's top for zMax
constexpr double kFallbackTop = 2.0;      // zMax when the robot has no geometry
constexpr double kBoundsPadding = 1.0;
constexpr std::size_t kMaxCells = 25'000'000;
}  // namespace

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

}  // namespace tasp::motion::nav

namespace tasp::motion {

using nav::CollisionWorld;

scene::OccupancyGrid occupancyFromGeometry(const collision::CollisionWorld& world,
                                           const scene::SceneState& state, int robot,
                                           double resolution,
                                           const collision::CollisionQuery& query) {
  scene::OccupancyGrid out;
  if (!(resolution > 0) || !std::isfinite(resolution)) resolution = nav::kDefaultResolution;
  out.resolution = resolution;
  CollisionWorld::GridSpec spec;
  std::string error;
  if (!nav::gridFrame(world, state, resolution, {}, spec, error)) return out;
  nav::slabHeights(state, robot, spec.zMin, spec.zMax);
  nav::Grid g = nav::buildOccupancy(world, state, robot, spec, query);
  out.originX = spec.originX;
  out.originY = spec.originY;
  out.width = spec.width;
  out.height = spec.height;
  out.occupied = std::move(g.occupied);
  return out;
}

}  // namespace tasp::motion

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
//
// The phases live in files of their own (navigation_phases.hpp lists them);
// this file runs them in order.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "navigation_phases.hpp"
#include "tasp/motion/motion.hpp"

namespace tasp::motion {

using namespace nav;

namespace {

double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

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

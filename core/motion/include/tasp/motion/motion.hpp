#pragma once
// core/motion: motion planning for joint groups (OMPL), inverse kinematics,
// base navigation on occupancy grids, path shortcutting and timing.
// Outcomes are values (MotionStatus), never exceptions, and a failed plan
// never comes back as an approximate path.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "tasp/collision/collision.hpp"
#include "tasp/common/budget.hpp"
#include "tasp/scene/scene.hpp"

namespace tasp::motion {

enum class MotionStatus {
  Success,
  NoIk,  // no configuration reaches the end-effector target
  StartInCollision,
  GoalInCollision,
  InvalidRequest,  // unknown group, values outside limits, NaN, ...
  NoPath,          // no path found within the budget
  Cancelled,
};
const char* statusName(MotionStatus status);

// A path through the variables of one group, with optional timing.
struct Trajectory {
  std::vector<std::string> variableNames;
  std::vector<std::vector<double>> waypoints;  // one row per waypoint
  std::vector<double> times;                   // seconds from start; empty if untimed
  [[nodiscard]] double duration() const { return times.empty() ? 0 : times.back(); }
  [[nodiscard]] double length() const;  // sum of L2 segment lengths
};

struct MotionResult {
  MotionStatus status = MotionStatus::InvalidRequest;
  std::string message;                  // what happened, in words
  collision::CollisionReport contacts;  // the colliding pairs, for collision outcomes
  Trajectory path;                      // valid only on Success
  double planningSeconds = 0;
};

// ---------------------------------------------------------------- joints
struct JointPlanRequest {
  int robot = -1;
  std::string group;
  std::vector<double> goal;            // one value per group variable
  std::string planner = "rrtconnect";  // see plannerNames()
  std::uint64_t seed = 1;
  double resolution = 0;            // collision resolution; 0: world default
  bool simplify = true;             // shortcut the path
  collision::CollisionQuery query;  // which bodies count (ignored objects...)
};
// Planner names accepted by planJoints: rrtconnect (default), rrt, rrtstar,
// prm, bitstar, bkpiece (with our own projection).
std::vector<std::string> plannerNames();

MotionResult planJoints(const collision::CollisionWorld& world, const scene::SceneState& start,
                        const JointPlanRequest& request, const Budget& budget);

// --------------------------------------------------------------------- IK
struct PoseTarget {
  scene::Transform pose;               // world pose of the end effector's tool frame
  double positionTolerance = 1e-3;     // metres
  double orientationTolerance = 1e-2;  // radians; >= pi means position only
};
struct IkRequest {
  int robot = -1;
  std::string endEffector;
  PoseTarget target;
  std::size_t maxSolutions = 1;  // distinct solutions wanted
  std::size_t restarts = 50;     // random restarts after the seed configuration
  std::size_t iterations = 200;  // per restart
  std::uint64_t seed = 1;
  bool collisionFree = true;       // reject solutions in collision
  double distinctThreshold = 0.1;  // L-inf distance for two solutions to differ
  collision::CollisionQuery query;
};
struct IkResult {
  MotionStatus status = MotionStatus::NoIk;  // Success, NoIk, InvalidRequest, Cancelled
  std::string message;
  std::vector<std::vector<double>> solutions;  // group variables, nearest to start first
  std::size_t attempts = 0;
  collision::CollisionReport lastContacts;  // when solutions were rejected for collision
};
IkResult solveIk(const collision::CollisionWorld& world, const scene::SceneState& start,
                 const IkRequest& request, const Budget& budget);

// Tool-frame pose of an end effector in a state.
scene::Transform endEffectorPose(const scene::SceneState& state, int robot,
                                 const scene::EndEffector& ee);

// ------------------------------------------------------------- navigation
struct NavigationRequest {
  int robot = -1;  // a mobile robot
  double goalX = 0, goalY = 0, goalYaw = 0;
  double resolution = 0;       // grid cell size when the map is derived; 0: 0.05 m
  double clearanceCost = 2.0;  // extra cost weight near obstacles (0: none)
  collision::CollisionQuery query;
};
// Grid A* (8-connected) on the scene map (or one derived from the geometry
// at the state's object and furniture poses), with obstacles inflated by
// the robot's footprint radius and a cost that grows near obstacles. The
// result is verified with full collision checks of the robot along the
// path. When no path exists, the message names the objects that block it
// (found by planning again with movable objects and furniture removed).
MotionResult navigate(const collision::CollisionWorld& world, const scene::SceneState& start,
                      const NavigationRequest& request, const Budget& budget);

// The occupancy grid used for navigation in this state: the scene's map
// united with the current geometry of objects and furniture between
// heights from just above the floor to the robot's top, at `resolution`.
scene::OccupancyGrid occupancyFromGeometry(const collision::CollisionWorld& world,
                                           const scene::SceneState& state, int robot,
                                           double resolution,
                                           const collision::CollisionQuery& query);

// ----------------------------------------------------------------- timing
// Shortcutting: repeatedly replaces sub-paths by straight segments that the
// collision checker accepts (seeded, bounded by `attempts`).
Trajectory shortcut(const collision::CollisionWorld& world, const scene::SceneState& state,
                    int robot, const std::vector<int>& variables, Trajectory path,
                    std::size_t attempts, std::uint64_t seed,
                    const collision::CollisionQuery& query, double resolution = 0);
// Times a path so no variable exceeds its velocity limit (limits of 0 are
// replaced by `defaultVelocity`), with trapezoidal speed profiles of
// acceleration `acceleration` per segment, stopping at each waypoint.
void timeParameterize(Trajectory& path, const std::vector<double>& maxVelocity,
                      double acceleration = 2.0, double defaultVelocity = 1.0);

}  // namespace tasp::motion

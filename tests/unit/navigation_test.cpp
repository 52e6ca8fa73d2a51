// Base navigation (grid A* with inflation, explanation of blocked paths,
// full collision verification) and trajectory timing.
//
// The scenes are built by hand: two rooms separated by a wall whose doorway
// holds the bullet door (an articulated RobotInstance), and Spot as the
// mobile robot. The door's frame is 1 m wide with a 0.8 m opening between
// its posts, 0.8 m high between its bottom and top bars. The door is sunk
// 6 cm into the (absent) floor so its bottom bar lies below the 5 cm the
// navigation grid ignores, and Spot crouches (and stows its arm) so it
// fits under the top bar.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "tasp/collision/collision.hpp"
#include "tasp/common/budget.hpp"
#include "tasp/motion/motion.hpp"
#include "tasp/scene/scene.hpp"
#include "tasp/scene/scene_file.hpp"

namespace {

using namespace tasp;
using motion::MotionStatus;

constexpr double kPi = 3.14159265358979323846;

// ------------------------------------------------------------------ timing

TEST(Timing, TriangularSegment) {
  // 0.1 m at 0.5 m/s and 1 m/s^2: the peak speed sqrt(0.1) < 0.5, so the
  // profile is a triangle: t = 2 sqrt(d / a).
  motion::Trajectory t;
  t.variableNames = {"x"};
  t.waypoints = {{0.0}, {0.1}};
  motion::timeParameterize(t, {0.5}, 1.0);
  ASSERT_EQ(t.times.size(), 2u);
  EXPECT_DOUBLE_EQ(t.times[0], 0.0);
  EXPECT_NEAR(t.times[1], 2 * std::sqrt(0.1), 1e-12);
}

TEST(Timing, TrapezoidalSegment) {
  // 2 m at 0.5 m/s and 1 m/s^2: 0.25 s ramps cover 0.25 m, so the profile
  // is a trapezoid: t = d / v + v / a = 4 + 0.5.
  motion::Trajectory t;
  t.waypoints = {{0.0}, {-2.0}};
  motion::timeParameterize(t, {0.5}, 1.0);
  ASSERT_EQ(t.times.size(), 2u);
  EXPECT_NEAR(t.times[1], 4.5, 1e-12);
}

TEST(Timing, VariablesShareTheSlowestDuration) {
  motion::Trajectory t;
  t.waypoints = {{0, 0}, {0.1, 2.0}, {0.1, 2.0}, {0.1, 3.0}};
  // Variable 1 has no limit (0) and falls back to the default of 0.5 m/s.
  motion::timeParameterize(t, {0.5, 0.0}, 1.0, 0.5);
  ASSERT_EQ(t.times.size(), 4u);
  EXPECT_NEAR(t.times[1], 4.5, 1e-12);               // the trapezoid of variable 1
  EXPECT_NEAR(t.times[2], t.times[1], 1e-12);        // zero-length segment: 0 s
  EXPECT_NEAR(t.times[3] - t.times[2], 2.5, 1e-12);  // 1 m: 2 + 0.5
  // Missing limits use the default velocity too.
  motion::Trajectory u;
  u.waypoints = {{0, 0}, {0.1, 2.0}};
  motion::timeParameterize(u, {0.5}, 1.0, 0.5);
  EXPECT_NEAR(u.times[1], 4.5, 1e-12);
}

TEST(Timing, MonotoneAndWithinVelocityLimits) {
  motion::Trajectory t;
  t.variableNames = {"a", "b", "c"};
  const std::vector<double> vmax = {0.5, 0.25, 1.0};
  double x = 0, y = 0, z = 0;
  for (int i = 0; i < 40; ++i) {
    t.waypoints.push_back({x, y, z});
    // A deterministic wiggle with long, short and zero steps.
    x += 0.7 * std::sin(1.3 * i);
    y += (i % 5 == 0) ? 0 : 0.05 * std::cos(0.7 * i);
    z += (i % 3) * 0.4;
  }
  motion::timeParameterize(t, vmax, 2.0);
  ASSERT_EQ(t.times.size(), t.waypoints.size());
  EXPECT_EQ(t.times.front(), 0.0);
  for (std::size_t i = 1; i < t.times.size(); ++i) {
    const double dt = t.times[i] - t.times[i - 1];
    ASSERT_GE(dt, 0.0);
    for (std::size_t k = 0; k < vmax.size(); ++k) {
      const double dq = std::abs(t.waypoints[i][k] - t.waypoints[i - 1][k]);
      if (dq == 0) continue;
      ASSERT_GT(dt, 0.0);
      EXPECT_LE(dq / dt, vmax[k] * (1 + 1e-12)) << "segment " << i << " variable " << k;
    }
  }
  EXPECT_GT(t.duration(), 0.0);
}

TEST(Timing, LengthAndStatusNames) {
  motion::Trajectory t;
  t.waypoints = {{0, 0}, {3, 4}, {3, 4}, {3, 5}};
  EXPECT_DOUBLE_EQ(t.length(), 6.0);
  EXPECT_EQ(t.duration(), 0.0);
  EXPECT_STREQ(motion::statusName(MotionStatus::Success), "success");
  EXPECT_STREQ(motion::statusName(MotionStatus::NoIk), "no_ik");
  EXPECT_STREQ(motion::statusName(MotionStatus::StartInCollision), "start_in_collision");
  EXPECT_STREQ(motion::statusName(MotionStatus::GoalInCollision), "goal_in_collision");
  EXPECT_STREQ(motion::statusName(MotionStatus::InvalidRequest), "invalid_request");
  EXPECT_STREQ(motion::statusName(MotionStatus::NoPath), "no_path");
  EXPECT_STREQ(motion::statusName(MotionStatus::Cancelled), "cancelled");
}

// -------------------------------------------------------------- the scenes

struct Models {
  scene::MeshCache meshes;
  std::shared_ptr<const scene::RobotModel> spot, door;
};

const Models& models() {
  static Models* m = [] {
    auto* out = new Models;
    auto spot = scene::loadRobot(std::string(TASP_MODELS) + "/spot_arm/spot_arm.urdf", out->meshes);
    auto door = scene::loadRobot(std::string(TASP_MODELS) + "/furniture/bullet_door/door.urdf",
                                 out->meshes);
    out->spot = spot.robot;
    out->door = door.robot;
    return out;
  }();
  return *m;
}

// Wall and door geometry (metres).
constexpr double kWallHalf = 0.05;    // the middle wall: x in [-0.05, 0.05]
constexpr double kGapHalf = 0.5;      // the wall's gap, filled by the door frame
constexpr double kOpeningHalf = 0.4;  // between the frame's posts
constexpr double kRoom = 3.0;         // rooms span x, y in [-3, 3]
constexpr double kSpotZ = 0.45;

scene::SceneObject wall(const std::string& name, double x0, double y0, double x1, double y1) {
  scene::SceneObject o;
  o.name = name;
  o.geometry.push_back({scene::Box{{x1 - x0, y1 - y0, 1.0}}, scene::Transform::identity(), ""});
  o.pose = scene::Transform::fromTranslation({(x0 + x1) / 2, (y0 + y1) / 2, 0.5});
  o.movable = false;
  return o;
}

// Spot crouching (legs bent so it is 0.67 m tall) with the arm stowed.
scene::RobotInstance spotInstance(double x, double y, double yaw) {
  const auto& model = models().spot;
  scene::RobotInstance r;
  r.name = "spot";
  r.model = model;
  r.mobile = true;
  r.basePose = scene::Transform::planar(x, y, yaw, kSpotZ);
  std::vector<double> q = model->neutralConfiguration();
  auto set = [&](const std::string& name, double v) {
    const auto i = model->findVariable(name);
    if (i) q[static_cast<std::size_t>(*i)] = v;
  };
  for (const char* leg : {"fl", "fr", "hl", "hr"}) {
    set(std::string(leg) + "_hx", 0.0);
    set(std::string(leg) + "_hy", 1.1);
    set(std::string(leg) + "_kn", -2.2);
  }
  set("arm_sh0", 0.0);
  set("arm_sh1", -3.1);
  set("arm_el0", 3.1);
  set("arm_el1", 0.0);
  set("arm_wr0", 0.0);
  set("arm_wr1", 0.0);
  set("arm_f1x", 0.0);
  r.initial = q;
  // Spot is 0.44 m wide but 1.2 m long with its arm: a circle around all of
  // it (0.6 m) cannot pass the 0.8 m opening. Navigate with the half-width
  // plus a margin; the full collision checks verify the real shape.
  r.footprintRadius = 0.3;
  return r;
}

// Two rooms, x < 0 and x > 0, joined by a door at x = 0, y in [-0.5, 0.5].
// The door "d1" is rotated so that its frame spans the gap; its hinge is
// at (0, -0.45). `doorAngle` 0 is closed; +-1.57 swings it into a room.
std::shared_ptr<scene::Scene> twoRooms(double doorAngle) {
  auto sc = std::make_shared<scene::Scene>();
  sc->robots.push_back(spotInstance(-2.0, 0.0, 0.0));
  scene::RobotInstance door;
  door.name = "d1";
  door.model = models().door;
  door.articulated = true;
  door.basePose = scene::Transform::planar(0.0, -kGapHalf, kPi / 2, -0.06);
  door.initial = {doorAngle};
  sc->robots.push_back(door);
  const double t = 0.1;  // outer wall thickness
  sc->objects.push_back(wall("wall_s", -kWallHalf, -kRoom, kWallHalf, -kGapHalf));
  sc->objects.push_back(wall("wall_n", -kWallHalf, kGapHalf, kWallHalf, kRoom));
  sc->objects.push_back(wall("wall_west", -kRoom - t, -kRoom - t, -kRoom, kRoom + t));
  sc->objects.push_back(wall("wall_east", kRoom, -kRoom - t, kRoom + t, kRoom + t));
  sc->objects.push_back(wall("wall_south", -kRoom, -kRoom - t, kRoom, -kRoom));
  sc->objects.push_back(wall("wall_north", -kRoom, kRoom, kRoom, kRoom + t));
  return sc;
}

double angleDiff(double a, double b) { return std::abs(std::remainder(a - b, 2 * kPi)); }

// Poses along the path, at most `step` metres apart.
std::vector<std::vector<double>> densePath(const motion::Trajectory& path, double step) {
  std::vector<std::vector<double>> out;
  for (std::size_t i = 0; i + 1 < path.waypoints.size(); ++i) {
    const auto& a = path.waypoints[i];
    const auto& b = path.waypoints[i + 1];
    const int n =
        std::max(1, static_cast<int>(std::ceil(std::hypot(b[0] - a[0], b[1] - a[1]) / step)));
    for (int k = 0; k < n; ++k) {
      const double t = static_cast<double>(k) / n;
      out.push_back({a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2])});
    }
  }
  if (!path.waypoints.empty()) out.push_back(path.waypoints.back());
  return out;
}

bool namesBody(const collision::CollisionReport& r, const std::string& name) {
  return std::any_of(r.contacts.begin(), r.contacts.end(), [&](const collision::Contact& c) {
    return c.firstName == name || c.secondName == name;
  });
}

class Navigation : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    ASSERT_TRUE(models().spot) << "Spot did not load";
    ASSERT_TRUE(models().door) << "the door did not load";
  }
};

TEST_F(Navigation, DoorModelIsWhatTheScenesAssume) {
  const auto& door = *models().door;
  ASSERT_EQ(door.dof(), 1u);
  EXPECT_EQ(door.variables()[0].name, "joint_baseLink_childA");
  EXPECT_TRUE(door.findLink("childA").has_value());
}

TEST_F(Navigation, SpotStartsCollisionFree) {
  auto sc = twoRooms(1.57);
  collision::CollisionWorld world(sc);
  scene::SceneState state(sc);
  collision::CollisionQuery all;
  all.allContacts = true;
  const auto report = world.check(state, all);
  EXPECT_FALSE(report.collision) << report.describe();
}

TEST_F(Navigation, OpenDoorPathThroughTheDoorway) {
  auto sc = twoRooms(1.57);
  collision::CollisionWorld world(sc);
  scene::SceneState state(sc);
  motion::NavigationRequest req;
  req.robot = 0;
  req.goalX = 2.0;
  req.goalY = 0.0;
  req.goalYaw = 0.0;
  const auto r = motion::navigate(world, state, req, Budget::unlimited());
  std::printf("  two rooms, door open: %s; %s; %.3f s planning, %.2f s trajectory\n",
              motion::statusName(r.status), r.message.c_str(), r.planningSeconds,
              r.path.duration());
  ASSERT_EQ(r.status, MotionStatus::Success) << r.message << " " << r.contacts.describe();
  const auto& path = r.path;
  ASSERT_EQ(path.variableNames, (std::vector<std::string>{"base_x", "base_y", "base_yaw"}));
  ASSERT_GE(path.waypoints.size(), 2u);
  ASSERT_EQ(path.times.size(), path.waypoints.size());
  EXPECT_DOUBLE_EQ(path.waypoints.front()[0], -2.0);
  EXPECT_DOUBLE_EQ(path.waypoints.front()[1], 0.0);
  EXPECT_LT(angleDiff(path.waypoints.front()[2], 0.0), 1e-12);
  EXPECT_DOUBLE_EQ(path.waypoints.back()[0], 2.0);
  EXPECT_DOUBLE_EQ(path.waypoints.back()[1], 0.0);
  EXPECT_LT(angleDiff(path.waypoints.back()[2], 0.0), 1e-12);
  for (std::size_t i = 1; i < path.times.size(); ++i) EXPECT_GE(path.times[i], path.times[i - 1]);

  // Independent checks: every waypoint and poses every 2 cm between them.
  scene::SceneState s = state;
  bool crossed = false;
  for (const auto& w : path.waypoints) {
    s.setBasePose(0, scene::Transform::planar(w[0], w[1], w[2], kSpotZ));
    const auto rep = world.check(s);
    EXPECT_FALSE(rep.collision) << "waypoint (" << w[0] << ", " << w[1] << "): " << rep.describe();
  }
  for (const auto& p : densePath(path, 0.02)) {
    s.setBasePose(0, scene::Transform::planar(p[0], p[1], p[2], kSpotZ));
    ASSERT_FALSE(world.inCollision(s)) << "at (" << p[0] << ", " << p[1] << ")";
    if (std::abs(p[0]) <= kWallHalf && std::abs(p[1]) < kOpeningHalf) crossed = true;
  }
  EXPECT_TRUE(crossed) << "the path does not pass through the doorway";
}

TEST_F(Navigation, TurnWithinARoom) {
  // Yaw turns linearly with the distance travelled, by the shortest way.
  auto sc = twoRooms(-1.57);
  collision::CollisionWorld world(sc);
  scene::SceneState state(sc);
  motion::NavigationRequest req;
  req.robot = 0;
  req.goalX = -1.5;
  req.goalY = 1.8;
  req.goalYaw = -2.5;  // from 0: -2.5 rad, not +3.78
  const auto r = motion::navigate(world, state, req, Budget::unlimited());
  ASSERT_EQ(r.status, MotionStatus::Success) << r.message;
  const auto& w = r.path.waypoints;
  EXPECT_DOUBLE_EQ(w.back()[2], -2.5);
  for (std::size_t i = 1; i < w.size(); ++i) EXPECT_LE(w[i][2], w[i - 1][2]);
  scene::SceneState s = state;
  for (const auto& p : densePath(r.path, 0.02)) {
    s.setBasePose(0, scene::Transform::planar(p[0], p[1], p[2], kSpotZ));
    ASSERT_FALSE(world.inCollision(s)) << "at (" << p[0] << ", " << p[1] << ")";
  }
}

TEST_F(Navigation, TurnsOnlyWhereThereIsRoom) {
  // A quarter turn on the way: turning evenly along the path would put
  // Spot (1.2 m long) across the 0.8 m opening; facing along the path, it
  // drives through and turns in the far room.
  auto sc = twoRooms(1.57);
  collision::CollisionWorld world(sc);
  scene::SceneState state(sc);
  motion::NavigationRequest req;
  req.robot = 0;
  req.goalX = 2.0;
  req.goalYaw = kPi / 2;
  const auto r = motion::navigate(world, state, req, Budget::unlimited());
  std::printf("  two rooms, quarter turn: %s; %s\n", motion::statusName(r.status),
              r.message.c_str());
  ASSERT_EQ(r.status, MotionStatus::Success) << r.message;
  EXPECT_DOUBLE_EQ(r.path.waypoints.back()[2], kPi / 2);
  scene::SceneState s = state;
  for (const auto& p : densePath(r.path, 0.02)) {
    s.setBasePose(0, scene::Transform::planar(p[0], p[1], p[2], kSpotZ));
    ASSERT_FALSE(world.inCollision(s)) << "at (" << p[0] << ", " << p[1] << ", " << p[2] << ")";
  }
}

TEST_F(Navigation, UnverifiablePathIsRefused) {
  // With a footprint radius far too small (5 cm), the grid lets Spot's
  // centre through a 0.3 m slot its body cannot pass: the full collision
  // checks fail and no path comes back, naming what the body hits.
  auto sc = twoRooms(1.57);
  sc->robots[0].footprintRadius = 0.05;
  sc->objects.push_back(wall("plug_s", -kWallHalf, -kGapHalf, kWallHalf, -0.15));
  sc->objects.push_back(wall("plug_n", -kWallHalf, 0.15, kWallHalf, kGapHalf));
  collision::CollisionWorld world(sc);
  scene::SceneState state(sc);
  motion::NavigationRequest req;
  req.robot = 0;
  req.goalX = 2.0;
  const auto r = motion::navigate(world, state, req, Budget::unlimited());
  std::printf("  two rooms, 0.3 m slot: %s; %s\n", motion::statusName(r.status), r.message.c_str());
  ASSERT_EQ(r.status, MotionStatus::NoPath) << r.message;
  EXPECT_NE(r.message.find("collides"), std::string::npos) << r.message;
  ASSERT_TRUE(r.contacts.collision);
  ASSERT_FALSE(r.contacts.contacts.empty());
  EXPECT_EQ(r.contacts.contacts.front().first.index, 0);  // Spot
  EXPECT_TRUE(r.path.waypoints.empty());
}

TEST_F(Navigation, ClosedDoorBlocksAndIsNamed) {
  auto sc = twoRooms(0.0);
  collision::CollisionWorld world(sc);
  scene::SceneState state(sc);
  motion::NavigationRequest req;
  req.robot = 0;
  req.goalX = 2.0;
  const auto r = motion::navigate(world, state, req, Budget::unlimited());
  std::printf("  two rooms, door closed: %s; %s; %.3f s\n", motion::statusName(r.status),
              r.message.c_str(), r.planningSeconds);
  ASSERT_EQ(r.status, MotionStatus::NoPath);
  EXPECT_NE(r.message.find("d1/childA"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("(2.00, 0.00)"), std::string::npos) << r.message;
  ASSERT_FALSE(r.contacts.contacts.empty());
  EXPECT_TRUE(namesBody(r.contacts, "d1/childA")) << r.contacts.describe();
  const auto& c = r.contacts.contacts.front();
  EXPECT_EQ(c.firstName, "spot/body");
  EXPECT_EQ(c.first, (collision::BodyId{collision::BodyId::Kind::RobotLink, 0, 0}));
  EXPECT_TRUE(r.path.waypoints.empty());
}

TEST_F(Navigation, UnreachableWithoutFurniture) {
  // A wall with no gap at all: removing the door does not help either.
  auto sc = twoRooms(1.57);
  sc->objects.push_back(wall("plug", -kWallHalf, -kGapHalf, kWallHalf, kGapHalf));
  collision::CollisionWorld world(sc);
  scene::SceneState state(sc);
  motion::NavigationRequest req;
  req.robot = 0;
  req.goalX = 2.0;
  const auto r = motion::navigate(world, state, req, Budget::unlimited());
  ASSERT_EQ(r.status, MotionStatus::NoPath);
  EXPECT_NE(r.message.find("unreachable in the static map"), std::string::npos) << r.message;
}

TEST_F(Navigation, GoalInsideAWall) {
  auto sc = twoRooms(1.57);
  collision::CollisionWorld world(sc);
  scene::SceneState state(sc);
  motion::NavigationRequest req;
  req.robot = 0;
  req.goalX = 0.0;
  req.goalY = -2.0;
  const auto r = motion::navigate(world, state, req, Budget::unlimited());
  ASSERT_EQ(r.status, MotionStatus::GoalInCollision) << r.message;
  EXPECT_NE(r.message.find("wall_s"), std::string::npos) << r.message;
  EXPECT_TRUE(namesBody(r.contacts, "wall_s")) << r.contacts.describe();
}

TEST_F(Navigation, GoalCloserToAWallThanTheFootprintRadius) {
  // Spot turned along the wall, 8 cm from it: collision-free, but inside
  // the 0.3 m footprint radius. The search may enter the inflated zone at
  // its ends; the full check of the path decides.
  auto sc = twoRooms(1.57);
  collision::CollisionWorld world(sc);
  scene::SceneState state(sc);
  scene::SceneState atGoal = state;
  atGoal.setBasePose(0, scene::Transform::planar(-0.35, -2.0, kPi / 2, kSpotZ));
  ASSERT_FALSE(world.inCollision(atGoal));
  motion::NavigationRequest req;
  req.robot = 0;
  req.goalX = -0.35;
  req.goalY = -2.0;
  req.goalYaw = kPi / 2;
  const auto r = motion::navigate(world, state, req, Budget::unlimited());
  ASSERT_EQ(r.status, MotionStatus::Success) << r.message;
  const auto& last = r.path.waypoints.back();
  EXPECT_EQ(last, (std::vector<double>{-0.35, -2.0, kPi / 2}));
  scene::SceneState probe = state;
  for (const auto& w : r.path.waypoints) {
    probe.setBasePose(0, scene::Transform::planar(w[0], w[1], w[2], kSpotZ));
    EXPECT_FALSE(world.inCollision(probe)) << w[0] << " " << w[1];
  }
}

TEST_F(Navigation, StartInCollision) {
  auto sc = twoRooms(1.57);
  collision::CollisionWorld world(sc);
  scene::SceneState state(sc);
  state.setBasePose(0, scene::Transform::planar(0.0, 1.5, 0.0, kSpotZ));  // in wall_n
  motion::NavigationRequest req;
  req.robot = 0;
  req.goalX = 2.0;
  const auto r = motion::navigate(world, state, req, Budget::unlimited());
  ASSERT_EQ(r.status, MotionStatus::StartInCollision) << r.message;
  EXPECT_TRUE(namesBody(r.contacts, "wall_n")) << r.contacts.describe();
  EXPECT_NE(r.message.find("wall_n"), std::string::npos) << r.message;
}

TEST_F(Navigation, CancelledAndTimedOut) {
  auto sc = twoRooms(1.57);
  collision::CollisionWorld world(sc);
  scene::SceneState state(sc);
  motion::NavigationRequest req;
  req.robot = 0;
  req.goalX = 2.0;
  StopSource stop;
  stop.requestStop();
  const auto r = motion::navigate(world, state, req, Budget().withToken(stop.token()));
  EXPECT_EQ(r.status, MotionStatus::Cancelled) << r.message;
  EXPECT_TRUE(r.path.waypoints.empty());
  const auto t = motion::navigate(world, state, req, Budget::seconds(0));
  EXPECT_EQ(t.status, MotionStatus::NoPath) << t.message;
  EXPECT_NE(t.message.find("time limit"), std::string::npos) << t.message;
}

TEST_F(Navigation, InvalidRequests) {
  auto sc = twoRooms(1.57);
  auto fixedSpot = spotInstance(-2.0, 1.5, 0.0);
  fixedSpot.name = "spot_fixed";
  fixedSpot.mobile = false;
  sc->robots.push_back(fixedSpot);
  collision::CollisionWorld world(sc);
  scene::SceneState state(sc);
  auto status = [&](int robot, double x, double y, double yaw) {
    motion::NavigationRequest req;
    req.robot = robot;
    req.goalX = x;
    req.goalY = y;
    req.goalYaw = yaw;
    return motion::navigate(world, state, req, Budget::unlimited()).status;
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(status(2, 2.0, 0.0, 0.0), MotionStatus::InvalidRequest);  // not mobile
  EXPECT_EQ(status(1, 2.0, 0.0, 0.0), MotionStatus::InvalidRequest);  // the door
  EXPECT_EQ(status(7, 2.0, 0.0, 0.0), MotionStatus::InvalidRequest);  // unknown
  EXPECT_EQ(status(-1, 2.0, 0.0, 0.0), MotionStatus::InvalidRequest);
  EXPECT_EQ(status(0, nan, 0.0, 0.0), MotionStatus::InvalidRequest);
  EXPECT_EQ(status(0, 2.0, nan, 0.0), MotionStatus::InvalidRequest);
  EXPECT_EQ(status(0, 2.0, 0.0, nan), MotionStatus::InvalidRequest);
  EXPECT_EQ(status(0, 2.0, std::numeric_limits<double>::infinity(), 0.0),
            MotionStatus::InvalidRequest);
}

// A ROS-style map with a wall at x = 0 (one gap at y in [1.5, 3.5]) that
// the geometry does not have.
scene::OccupancyGrid mapWithWall(bool gap) {
  scene::OccupancyGrid m;
  m.resolution = 0.1;
  m.originX = -4.0;
  m.originY = -4.0;
  m.width = 80;
  m.height = 80;
  m.occupied.assign(80 * 80, 0);
  m.sourcePath = "nav/wall_map.pgm";
  for (int cy = 0; cy < m.height; ++cy) {
    const double y = m.originY + (cy + 0.5) * m.resolution;
    if (gap && y > 1.5 && y < 3.5) continue;
    for (int cx = 39; cx <= 40; ++cx) m.occupied[static_cast<std::size_t>(cy * m.width + cx)] = 1;
  }
  return m;
}

std::shared_ptr<scene::Scene> openScene(std::optional<scene::OccupancyGrid> map) {
  auto sc = std::make_shared<scene::Scene>();
  auto spot = spotInstance(-2.0, 0.0, 0.0);
  spot.footprintRadius = 0;  // computed from the geometry
  sc->robots.push_back(spot);
  sc->map = std::move(map);
  return sc;
}

TEST_F(Navigation, MapBlocksWhatTheGeometryAllows) {
  motion::NavigationRequest req;
  req.robot = 0;
  req.goalX = 2.0;
  {
    auto sc = openScene(std::nullopt);
    collision::CollisionWorld world(sc);
    const auto r = motion::navigate(world, scene::SceneState(sc), req, Budget::unlimited());
    ASSERT_EQ(r.status, MotionStatus::Success) << r.message;
    EXPECT_EQ(r.path.waypoints.size(), 2u);  // straight across
  }
  {
    auto sc = openScene(mapWithWall(true));
    collision::CollisionWorld world(sc);
    const auto r = motion::navigate(world, scene::SceneState(sc), req, Budget::unlimited());
    std::printf("  map with a gap: %s; %s; %.3f s\n", motion::statusName(r.status),
                r.message.c_str(), r.planningSeconds);
    ASSERT_EQ(r.status, MotionStatus::Success) << r.message;
    double maxY = -1e9;
    for (const auto& p : densePath(r.path, 0.05)) {
      maxY = std::max(maxY, p[1]);
      // Never on the map's wall (x in [-0.1, 0.1]) outside the gap.
      if (std::abs(p[0]) <= 0.1) {
        EXPECT_GT(p[1], 1.5);
        EXPECT_LT(p[1], 3.5);
      }
    }
    EXPECT_GT(maxY, 1.5);
  }
  {
    auto sc = openScene(mapWithWall(false));
    collision::CollisionWorld world(sc);
    const auto r = motion::navigate(world, scene::SceneState(sc), req, Budget::unlimited());
    ASSERT_EQ(r.status, MotionStatus::NoPath) << r.message;
    EXPECT_NE(r.message.find("static map"), std::string::npos) << r.message;
  }
}

TEST_F(Navigation, OccupancyFromGeometry) {
  auto cellAt = [](const scene::OccupancyGrid& g, double x, double y) {
    const int cx = static_cast<int>(std::floor((x - g.originX) / g.resolution));
    const int cy = static_cast<int>(std::floor((y - g.originY) / g.resolution));
    EXPECT_TRUE(g.inside(cx, cy)) << x << ", " << y;
    return g.inside(cx, cy) && g.at(cx, cy);
  };
  {
    auto sc = twoRooms(0.0);
    collision::CollisionWorld world(sc);
    scene::SceneState state(sc);
    const auto g = motion::occupancyFromGeometry(world, state, 0, 0.05, {});
    EXPECT_DOUBLE_EQ(g.resolution, 0.05);
    EXPECT_EQ(g.occupied.size(), static_cast<std::size_t>(g.width) * g.height);
    EXPECT_TRUE(g.sourcePath.empty());
    // The grid covers the scene with 1 m to spare.
    EXPECT_LE(g.originX, -kRoom - 0.1 - 0.99);
    EXPECT_GE(g.originX + g.width * g.resolution, kRoom + 0.1 + 0.99);
    EXPECT_TRUE(cellAt(g, 0.0, -2.0));   // wall_s
    EXPECT_TRUE(cellAt(g, 0.0, 0.0));    // the closed door's panel
    EXPECT_FALSE(cellAt(g, -2.0, 0.0));  // Spot itself is not an obstacle
    EXPECT_FALSE(cellAt(g, 1.5, 1.5));
  }
  {
    auto sc = twoRooms(1.57);
    sc->map = mapWithWall(true);
    sc->map->originX = -6.0;  // the map's wall now runs at x = -2 (through Spot)
    collision::CollisionWorld world(sc);
    scene::SceneState state(sc);
    const auto g = motion::occupancyFromGeometry(world, state, 0, 0.05, {});
    EXPECT_LE(g.originX, -6.0 + 1e-9);  // united with the map's extent
    EXPECT_FALSE(cellAt(g, 0.0, 0.0));  // the open doorway
    EXPECT_TRUE(cellAt(g, 0.0, -2.0));
    EXPECT_TRUE(cellAt(g, -2.0, -1.0));  // the map's wall
    EXPECT_FALSE(cellAt(g, -2.0, 2.5));  // its gap
  }
}

// The same two rooms, read from tests/data/scenes/nav/two_rooms.yaml, whose
// ROS map adds a cabinet at x, y in [1.5, 2.5] that is not in the geometry.
TEST_F(Navigation, SceneFileTwoRoomsWithMap) {
  scene::MeshCache meshes;
  const auto loaded =
      scene::loadScene(std::string(TASP_TEST_DATA) + "/scenes/nav/two_rooms.yaml", meshes);
  ASSERT_TRUE(loaded.scene) << loaded.diagnostics.formatAll();
  const auto sc = loaded.scene;
  ASSERT_TRUE(sc->map.has_value());
  const int spot = *sc->findRobot("spot");
  const int door = *sc->findRobot("d1");
  collision::CollisionWorld world(sc);
  scene::SceneState state(sc);
  ASSERT_FALSE(world.inCollision(state)) << world.check(state).describe();

  motion::NavigationRequest req;
  req.robot = spot;
  req.goalX = 2.0;
  const auto r = motion::navigate(world, state, req, Budget::unlimited());
  std::printf("  two_rooms.yaml, to (2, 0): %s; %s; %.3f s\n", motion::statusName(r.status),
              r.message.c_str(), r.planningSeconds);
  ASSERT_EQ(r.status, MotionStatus::Success) << r.message;
  bool crossed = false;
  scene::SceneState s = state;
  for (const auto& p : densePath(r.path, 0.02)) {
    s.setBasePose(spot, scene::Transform::planar(p[0], p[1], p[2], kSpotZ));
    ASSERT_FALSE(world.inCollision(s)) << "at (" << p[0] << ", " << p[1] << ")";
    if (std::abs(p[0]) <= kWallHalf && std::abs(p[1]) < kOpeningHalf) crossed = true;
  }
  EXPECT_TRUE(crossed);

  // The map's cabinet: free for the geometry, occupied in the map.
  req.goalY = 2.0;
  const auto cab = motion::navigate(world, state, req, Budget::unlimited());
  ASSERT_EQ(cab.status, MotionStatus::GoalInCollision) << cab.message;
  EXPECT_NE(cab.message.find("the map"), std::string::npos) << cab.message;
  EXPECT_NE(cab.message.find("two_rooms_map.pgm"), std::string::npos) << cab.message;

  // Closing the door in the state (not the scene) blocks the doorway.
  scene::SceneState closed = state;
  closed.setConfiguration(door, std::vector<double>{0.0});
  req.goalY = 0.0;
  const auto shut = motion::navigate(world, closed, req, Budget::unlimited());
  ASSERT_EQ(shut.status, MotionStatus::NoPath) << shut.message;
  EXPECT_TRUE(namesBody(shut.contacts, "d1/childA")) << shut.message;
}

}  // namespace

// The shipped two-room scene (full-size door, Spot standing), door open, a
// goal diagonally across the doorway next to the cabinet. Planned with the
// circle alone, the smoothed path crosses the 1 m doorway at about 55
// degrees, where 1.2 m of Spot does not fit; the heading lattice with Spot's
// rectangle finds headings that fit, and turns where there is room.
TEST(NavigationShippedScene, DiagonalGoalThroughTheDoorway) {
  scene::MeshCache meshes;
  auto loaded =
      scene::loadScene(std::string(TASP_MODELS) + "/../scenes/spot_two_rooms.yaml", meshes);
  ASSERT_TRUE(loaded.scene) << loaded.diagnostics.formatAll();
  collision::CollisionWorld world(loaded.scene);
  scene::SceneState state(loaded.scene);
  const int door = *loaded.scene->findRobot("d1");
  state.setVariable(door, 0, kPi / 2);
  motion::NavigationRequest req;
  req.robot = 0;
  req.goalX = 2.73;
  req.goalY = 2.69;
  req.goalYaw = -2.89;
  const auto r = motion::navigate(world, state, req, Budget::seconds(30));
  std::printf("  shipped scene, diagonal goal: %s; %s\n", motion::statusName(r.status),
              r.message.c_str());
  ASSERT_EQ(r.status, MotionStatus::Success) << r.message;
  EXPECT_NE(r.message.find("heading lattice"), std::string::npos) << r.message;
  const auto& last = r.path.waypoints.back();
  EXPECT_DOUBLE_EQ(last[0], 2.73);
  EXPECT_DOUBLE_EQ(last[1], 2.69);
  EXPECT_NEAR(std::remainder(last[2] - (-2.89), 2 * kPi), 0, 1e-9);
  const double z = state.basePose(0).translation.z;
  scene::SceneState s = state;
  bool crossed = false;
  for (const auto& p : densePath(r.path, 0.02)) {
    s.setBasePose(0, scene::Transform::planar(p[0], p[1], p[2], z));
    ASSERT_FALSE(world.inCollision(s)) << "at (" << p[0] << ", " << p[1] << ", " << p[2] << ")";
    if (std::abs(p[0]) < 0.05) crossed = true;
  }
  EXPECT_TRUE(crossed);
}

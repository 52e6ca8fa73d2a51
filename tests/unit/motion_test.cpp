// core/motion: inverse kinematics and joint-space planning for the iiwa
// reaching over a table around an obstacle, planner selection, outcomes as
// values, determinism, shortcutting and timing.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "scene_fixtures.hpp"
#include "tasp/motion/motion.hpp"
#include "tasp/scene/scene_file.hpp"

using namespace tasp;
using namespace tasp::scene;
using motion::MotionStatus;

namespace {

// iiwa 7 at the origin, the Bullet table in front (top at z = 0.6 m,
// x in [0.2, 1.7]) and a wall standing on it between the left and the right
// half of the workspace.
std::shared_ptr<Scene> iiwaTableWall() {
  auto s = std::make_shared<Scene>();
  RobotInstance iiwa = test::robot("iiwa", "kuka_iiwa7/iiwa7.urdf");
  std::vector<int> arm;
  for (int v = 0; v < 7; ++v) arm.push_back(v);
  iiwa.groups.push_back({"arm", arm, false});
  iiwa.endEffectors.push_back(
      {"flange", *iiwa.model->findLink("iiwa_link_ee"), Transform::identity(), "arm"});
  s->robots.push_back(iiwa);
  s->objects.push_back(
      test::urdfObject("table", "furniture/bullet_table/table.urdf", {0.95, 0, 0}));
  s->objects.push_back(test::box("wall", {0.5, 0.05, 0.6}, {0.6, 0, 0.925}));
  return s;
}

// Flange pointing straight down at (x, y, z).
motion::PoseTarget downAt(double x, double y, double z) {
  motion::PoseTarget t;
  t.pose = {fromRpy(std::numbers::pi, 0, 0), {x, y, z}};
  return t;
}

std::vector<double> ik(const collision::CollisionWorld& world, const SceneState& st,
                       motion::PoseTarget t) {
  motion::IkRequest req;
  req.robot = 0;
  req.endEffector = "flange";
  req.target = t;
  auto r = motion::solveIk(world, st, req, Budget::unlimited());
  EXPECT_EQ(r.status, MotionStatus::Success) << r.message;
  return r.solutions.empty() ? std::vector<double>{} : r.solutions.front();
}

SceneState withArm(SceneState st, const std::vector<double>& q) {
  st.setConfiguration(0, q);
  return st;
}

}  // namespace

TEST(Ik, ReachesPosesWithinToleranceAndFindsDistinctSolutions) {
  auto s = iiwaTableWall();
  collision::CollisionWorld world(s);
  SceneState st(s);
  motion::IkRequest req;
  req.robot = 0;
  req.endEffector = "flange";
  req.target = downAt(0.4, 0.3, 0.75);
  req.maxSolutions = 4;
  auto r = motion::solveIk(world, st, req, Budget::unlimited());
  ASSERT_EQ(r.status, MotionStatus::Success) << r.message;
  ASSERT_GE(r.solutions.size(), 2u) << "a 7-DOF arm has many solutions";
  const auto& ee = *s->robots[0].findEndEffector("flange");
  for (const auto& q : r.solutions) {
    SceneState at = withArm(st, q);
    const Transform p = motion::endEffectorPose(at, 0, ee);
    EXPECT_LE(norm(p.translation - req.target.pose.translation), req.target.positionTolerance);
    EXPECT_LE(angleBetween(p.rotation, req.target.pose.rotation), req.target.orientationTolerance);
    EXPECT_FALSE(s->robots[0].model->firstOutOfLimits(q));
    EXPECT_FALSE(world.check(at).collision);
  }
  double d = 0;
  for (std::size_t k = 0; k < 7; ++k)
    d = std::max(d, std::abs(r.solutions[0][k] - r.solutions[1][k]));
  EXPECT_GE(d, req.distinctThreshold);
}

TEST(Ik, UnreachableAndCollidingTargetsAreNoIk) {
  auto s = iiwaTableWall();
  collision::CollisionWorld world(s);
  SceneState st(s);
  motion::IkRequest req;
  req.robot = 0;
  req.endEffector = "flange";
  req.restarts = 10;
  req.target = downAt(2.0, 0, 0.5);  // 1.27 m of arm cannot reach 2 m
  auto far = motion::solveIk(world, st, req, Budget::unlimited());
  EXPECT_EQ(far.status, MotionStatus::NoIk);
  EXPECT_TRUE(far.solutions.empty());
  EXPECT_EQ(far.attempts, 11u);
  // Inside the table top: reachable, but only through the table.
  req.target = downAt(0.6, 0.3, 0.6);
  req.target.orientationTolerance = 4;  // position only
  auto inside = motion::solveIk(world, st, req, Budget::unlimited());
  EXPECT_EQ(inside.status, MotionStatus::NoIk);
  EXPECT_NE(inside.lastContacts.describe().find("table"), std::string::npos) << inside.message;
  EXPECT_NE(inside.message.find("in collision"), std::string::npos);

  req.endEffector = "nope";
  EXPECT_EQ(motion::solveIk(world, st, req, Budget::unlimited()).status,
            MotionStatus::InvalidRequest);
  req.endEffector = "flange";
  req.target.pose.translation.x = std::nan("");
  EXPECT_EQ(motion::solveIk(world, st, req, Budget::unlimited()).status,
            MotionStatus::InvalidRequest);
  StopSource stop;
  stop.requestStop();
  req.target = downAt(0.4, 0.3, 0.75);
  EXPECT_EQ(motion::solveIk(world, st, req, Budget::unlimited().withToken(stop.token())).status,
            MotionStatus::Cancelled);
}

TEST(JointPlanning, IiwaReachesOverTheTableAroundTheWall) {
  auto s = iiwaTableWall();
  collision::CollisionWorld world(s);
  SceneState st(s);
  const auto start = ik(world, st, downAt(0.45, 0.3, 0.75));
  const auto goal = ik(world, st, downAt(0.45, -0.3, 0.75));
  ASSERT_FALSE(start.empty());
  ASSERT_FALSE(goal.empty());
  st.setConfiguration(0, start);
  const std::vector<int> arm{0, 1, 2, 3, 4, 5, 6};
  // The straight line in joint space is blocked (the elbow sweeps through
  // the table top or the wall)...
  auto straight = world.checkMotion(st, 0, arm, {start, goal});
  ASSERT_FALSE(straight.valid);
  const std::string blocked = straight.report.describe();
  EXPECT_TRUE(blocked.find("wall") != std::string::npos ||
              blocked.find("table") != std::string::npos)
      << blocked;

  // ...the planner goes around it.
  motion::JointPlanRequest req;
  req.robot = 0;
  req.group = "arm";
  req.goal = goal;
  auto r = motion::planJoints(world, st, req, Budget::seconds(30));
  ASSERT_EQ(r.status, MotionStatus::Success) << r.message;
  const auto& path = r.path;
  ASSERT_GE(path.waypoints.size(), 3u);
  EXPECT_EQ(path.waypoints.front(), start);
  EXPECT_EQ(path.waypoints.back(), goal);
  EXPECT_EQ(path.variableNames.front(), "iiwa_joint_1");
  // Independent check at four times the planner's resolution.
  EXPECT_TRUE(world.checkMotion(st, 0, arm, path.waypoints, {}, 0.005).valid);
  // Timed within the velocity limits (10 rad/s in this URDF).
  ASSERT_EQ(path.times.size(), path.waypoints.size());
  for (std::size_t i = 1; i < path.times.size(); ++i) {
    const double dt = path.times[i] - path.times[i - 1];
    ASSERT_GT(dt, 0);
    for (std::size_t k = 0; k < 7; ++k)
      EXPECT_LE(std::abs(path.waypoints[i][k] - path.waypoints[i - 1][k]) / dt, 10.0 + 1e-9);
  }
  std::printf(
      "iiwa around the wall: %zu waypoints, length %.2f rad, %.2f s of motion, planned in %.3f s\n",
      path.waypoints.size(), path.length(), path.duration(), r.planningSeconds);
}

TEST(JointPlanning, SameSeedSamePath) {
  auto s = iiwaTableWall();
  collision::CollisionWorld world(s);
  SceneState st(s);
  const auto start = ik(world, st, downAt(0.45, 0.3, 0.75));
  const auto goal = ik(world, st, downAt(0.45, -0.3, 0.75));
  st.setConfiguration(0, start);
  motion::JointPlanRequest req;
  req.robot = 0;
  req.group = "arm";
  req.goal = goal;
  req.seed = 42;
  auto a = motion::planJoints(world, st, req, Budget::seconds(30));
  auto b = motion::planJoints(world, st, req, Budget::seconds(30));
  ASSERT_EQ(a.status, MotionStatus::Success);
  ASSERT_EQ(b.status, MotionStatus::Success);
  EXPECT_EQ(a.path.waypoints, b.path.waypoints);
  EXPECT_EQ(a.path.times, b.path.times);
}

TEST(JointPlanning, EveryNamedPlannerSolvesAnOpenProblem) {
  auto s = iiwaTableWall();
  collision::CollisionWorld world(s);
  SceneState st(s);
  std::vector<double> goal(7, 0.0);
  goal[0] = 1.0;
  goal[1] = -0.5;
  goal[3] = 0.8;
  for (const auto& name : motion::plannerNames()) {
    motion::JointPlanRequest req;
    req.robot = 0;
    req.group = "arm";
    req.goal = goal;
    req.planner = name;
    // Optimising planners use their whole budget; 3 s is plenty here.
    auto r = motion::planJoints(world, st, req, Budget::seconds(3));
    EXPECT_EQ(r.status, MotionStatus::Success) << name << ": " << r.message;
    if (r.status == MotionStatus::Success) {
      EXPECT_TRUE(
          world.checkMotion(st, 0, std::vector<int>{0, 1, 2, 3, 4, 5, 6}, r.path.waypoints).valid)
          << name;
      EXPECT_EQ(r.path.waypoints.back(), goal) << name;
    }
  }
}

TEST(JointPlanning, OutcomesAreValues) {
  auto s = iiwaTableWall();
  collision::CollisionWorld world(s);
  SceneState st(s);
  motion::JointPlanRequest req;
  req.robot = 0;
  req.group = "arm";
  req.goal = std::vector<double>(7, 0.0);
  req.goal[1] = 1.2;  // shoulder forward: the arm lies on the table / wall
  auto goalHit = motion::planJoints(world, st, req, Budget::seconds(5));
  EXPECT_EQ(goalHit.status, MotionStatus::GoalInCollision);
  EXPECT_TRUE(goalHit.contacts.collision);
  EXPECT_NE(goalHit.message.find("iiwa/"), std::string::npos) << goalHit.message;

  SceneState bad = withArm(st, req.goal);
  req.goal = std::vector<double>(7, 0.0);
  auto startHit = motion::planJoints(world, bad, req, Budget::seconds(5));
  EXPECT_EQ(startHit.status, MotionStatus::StartInCollision);
  EXPECT_FALSE(startHit.contacts.contacts.empty());

  auto expectInvalid = [&](motion::JointPlanRequest r, const std::string& fragment) {
    auto out = motion::planJoints(world, st, r, Budget::seconds(5));
    EXPECT_EQ(out.status, MotionStatus::InvalidRequest) << out.message;
    EXPECT_NE(out.message.find(fragment), std::string::npos) << out.message;
  };
  auto r = req;
  r.group = "legs";
  expectInvalid(r, "has no joint group 'legs'");
  r = req;
  r.goal.resize(3);
  expectInvalid(r, "goal has 3 values");
  r = req;
  r.goal[3] = 3.0;
  expectInvalid(r, "outside its limits");
  r = req;
  r.goal[2] = std::nan("");
  expectInvalid(r, "not finite");
  r = req;
  r.planner = "kpiece";
  expectInvalid(r, "unknown planner 'kpiece'");

  StopSource stop;
  stop.requestStop();
  req.goal[0] = 1.0;
  auto cancelled = motion::planJoints(world, st, req, Budget::unlimited().withToken(stop.token()));
  EXPECT_EQ(cancelled.status, MotionStatus::Cancelled);
  EXPECT_TRUE(cancelled.path.waypoints.empty());
}

TEST(JointPlanning, EnclosedGoalIsNoPathNotAnApproximation) {
  // The slider's block can never pass the wall between x = 0 and x = 2.
  auto s = std::make_shared<Scene>();
  s->robots.push_back(test::slider("s", 0.2, -5, 5));
  s->objects.push_back(test::box("wall", {0.1, 10, 10}, {1, 0, 0}));
  collision::CollisionWorld world(s);
  SceneState st(s);
  motion::JointPlanRequest req;
  req.robot = 0;
  req.group = "x";
  req.goal = {2.0};
  auto r = motion::planJoints(world, st, req, Budget::seconds(0.5));
  EXPECT_EQ(r.status, MotionStatus::NoPath);
  EXPECT_TRUE(r.path.waypoints.empty());
}

TEST(Timing, TrapezoidAndTriangleProfiles) {
  motion::Trajectory t;
  t.waypoints = {{0.0}, {0.25}, {4.25}, {4.25}};
  motion::timeParameterize(t, {1.0}, 2.0);
  ASSERT_EQ(t.times.size(), 4u);
  // 0.25 rad with a = 2 never reaches 1 rad/s: triangle, 2*sqrt(d/a) = 0.7071 s.
  EXPECT_NEAR(t.times[1], 2 * std::sqrt(0.25 / 2), 1e-9);
  // 4 rad: 0.5 s up, 0.5 s down (0.5 rad), 3.5 rad at 1 rad/s: 4.5 s.
  EXPECT_NEAR(t.times[2] - t.times[1], 4.5, 1e-9);
  EXPECT_NEAR(t.times[3], t.times[2], 1e-12);  // a zero-length segment takes no time
}

TEST(Shortcut, RemovesDetoursInFreeSpace) {
  auto s = std::make_shared<Scene>();
  s->robots.push_back(test::slider("s", 0.2, -5, 5));
  collision::CollisionWorld world(s);
  SceneState st(s);
  motion::Trajectory t;
  t.waypoints = {{0.0}, {3.0}, {-2.0}, {1.0}};
  auto out = motion::shortcut(world, st, 0, {0}, t, 50, 1, {});
  EXPECT_EQ(out.waypoints, (std::vector<std::vector<double>>{{0.0}, {1.0}}));
}

// On the shipped iiwa scene (BarrettHand, wall), every seed's path passes the
// final end-to-end check: shortcutting checks exactly the segments it
// splices in, so the two never disagree (seed 1 once failed that check).
TEST(JointPlanning, ShortcutPathsPassTheFinalCheckForEverySeed) {
  MeshCache meshes;
  auto loaded = loadScene(std::string(TASP_MODELS) + "/../scenes/iiwa_table.yaml", meshes);
  ASSERT_TRUE(loaded.scene) << loaded.diagnostics.formatAll();
  collision::CollisionWorld world(loaded.scene);
  SceneState st(loaded.scene);
  motion::IkRequest ik;
  ik.robot = 0;
  ik.endEffector = "hand";
  ik.target.pose = {fromRpy(3.14159, 0, 0), {0.5, -0.3, 0.8}};
  auto goal = motion::solveIk(world, st, ik, Budget::unlimited());
  ASSERT_EQ(goal.status, MotionStatus::Success) << goal.message;
  const auto arm = loaded.scene->robots[0].findGroup("arm")->variables;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    motion::JointPlanRequest req;
    req.robot = 0;
    req.group = "arm";
    req.goal = goal.solutions.front();
    req.seed = seed;
    auto r = motion::planJoints(world, st, req, Budget::seconds(30));
    ASSERT_EQ(r.status, MotionStatus::Success) << "seed " << seed << ": " << r.message;
    EXPECT_TRUE(world.checkMotion(st, 0, arm, r.path.waypoints).valid) << "seed " << seed;
  }
}

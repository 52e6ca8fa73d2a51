// The skills' Cartesian chains (issue 20): the motion class's approach and
// lift and the playback class's path are tracked by motion::cartesianPath
// (through arm_motion's trackTool). Checked on refined plans of shipped
// projects by forward kinematics: consecutive configurations of a chain stay
// within the documented joint-step bound (skills::kMaxTrackingJump) and the
// tool follows the commanded line or path; the case (the Panda of
// obstacle-first with the obstacle moved to y = +0.045) refines; a path that
// must jump fails naming the joint and the jump.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "tasp/collision/collision.hpp"
#include "tasp/motion/motion.hpp"
#include "tasp/project/project.hpp"
#include "tasp/scene/mesh.hpp"
#include "tasp/skills/arm_motion.hpp"
#include "tasp/skills/binding.hpp"
#include "tasp/skills/envelope_geometry.hpp"
#include "tasp/skills/refine.hpp"
#include "tasp/tamp/tamp.hpp"

namespace {

namespace fs = std::filesystem;
using namespace tasp;
using scene::Transform;

const fs::path kProjects = TASP_PROJECTS;

// The tolerances the skills track tool poses to (CartesianPathRequest's
// defaults, which trackTool keeps).
constexpr double kPositionTolerance = 2e-3;
constexpr double kOrientationTolerance = 2e-2;
constexpr double kApproach = 0.08;  // the motion class's approach and lift, metres
constexpr double kCartesianStep = 0.02;

project::LoadedProject load(const std::string& name) {
  static scene::MeshCache meshes;
  auto lp = project::loadProject((kProjects / name / "project.yaml").string(), meshes);
  EXPECT_TRUE(lp.ok()) << lp.diagnostics.formatAll();
  return lp;
}

// Obstacle-first with the obstacle 4.5 cm to the left of the target's line.
project::LoadedProject obstacleMovedLeft() {
  auto lp = load("obstacle-first");
  auto moved = std::make_shared<scene::Scene>(*lp.scene);
  const int obstacle = *moved->findObject("obstacle");
  moved->objects[static_cast<std::size_t>(obstacle)].pose.translation.y = 0.045;
  lp.scene = moved;
  return lp;
}

const scene::EndEffector& endEffectorOf(const skills::Segment& seg) {
  const auto& robot = seg.start->scene().robots[static_cast<std::size_t>(seg.robot)];
  const auto it = std::find_if(robot.endEffectors.begin(), robot.endEffectors.end(),
                               [&](const scene::EndEffector& e) { return e.group == seg.group; });
  EXPECT_NE(it, robot.endEffectors.end()) << "no end effector on group " << seg.group;
  return *it;
}

Transform toolAt(const skills::Segment& seg, std::size_t w) {
  scene::SceneState s = *seg.start;
  for (std::size_t v = 0; v < seg.variables.size(); ++v)
    s.setVariable(seg.robot, seg.variables[v], seg.trajectory.waypoints[w][v]);
  return motion::endEffectorPose(s, seg.robot, endEffectorOf(seg));
}

double largestStep(const std::vector<double>& a, const std::vector<double>& b) {
  double d = 0;
  for (std::size_t k = 0; k < a.size(); ++k) d = std::max(d, std::abs(a[k] - b[k]));
  return d;
}

void expectBoundedSteps(const skills::Segment& seg, const std::string& label) {
  const auto& w = seg.trajectory.waypoints;
  for (std::size_t k = 1; k < w.size(); ++k)
    EXPECT_LE(largestStep(w[k - 1], w[k]), skills::kMaxTrackingJump)
        << label << ": waypoints " << k << " and " << k + 1;
}

// A motion-class skill segment (approach, lift, lower, retreat): the tool
// moves along the straight line between its ends, 8 cm long, orientation
// kept, in Cartesian steps of at most 2 cm, each configuration within the
// joint-step bound of the one before. Each tracked pose is within the
// position tolerance of the commanded one, so the measured line is off the
// commanded one by at most twice that.
void expectStraightChain(const skills::Segment& seg, const std::string& label) {
  const auto& w = seg.trajectory.waypoints;
  ASSERT_GE(w.size(), 2u) << label;
  expectBoundedSteps(seg, label);
  const Transform a = toolAt(seg, 0), b = toolAt(seg, w.size() - 1);
  const scene::Vec3 line = b.translation - a.translation;
  const double length = scene::norm(line);
  EXPECT_NEAR(length, kApproach, 2 * kPositionTolerance) << label;
  const scene::Vec3 u = (1.0 / length) * line;
  Transform previous = a;
  for (std::size_t k = 0; k < w.size(); ++k) {
    const Transform t = toolAt(seg, k);
    const scene::Vec3 d = t.translation - a.translation;
    const double along = scene::dot(d, u);
    const double off = scene::norm(d - along * u);
    EXPECT_LE(off, 2 * kPositionTolerance) << label << ": waypoint " << k + 1 << " off the line";
    EXPECT_GE(along, -2 * kPositionTolerance) << label << ": waypoint " << k + 1;
    EXPECT_LE(along, length + 2 * kPositionTolerance) << label << ": waypoint " << k + 1;
    EXPECT_LE(scene::angleBetween(t.rotation, a.rotation), 2 * kOrientationTolerance)
        << label << ": waypoint " << k + 1 << " turned the tool";
    EXPECT_LE(scene::norm(t.translation - previous.translation),
              kCartesianStep + 2 * kPositionTolerance)
        << label << ": waypoint " << k + 1;
    previous = t;
  }
}

// Every skill segment of the plan's motion-class actions; returns how many.
int expectStraightChains(const tamp::RefinedPlan& plan) {
  int checked = 0;
  for (const auto& a : plan.actions) {
    if (a.skillClass != "motion") continue;
    for (std::size_t s = 0; s < a.segments.size(); ++s) {
      if (a.segments[s].kind != skills::SegmentKind::Skill) continue;
      expectStraightChain(a.segments[s], a.text() + " segment " + std::to_string(s + 1) + " (" +
                                             a.segments[s].note + ")");
      ++checked;
    }
  }
  return checked;
}

// Every playback action's skill segment: one configuration per path pose,
// the tool at path pose i in the frame of relative_to (FK, within the
// tracking tolerances), consecutive configurations within the bound.
int expectTrackedPaths(const project::LoadedProject& lp, const tamp::RefinedPlan& plan) {
  int checked = 0;
  for (const auto& a : plan.actions) {
    if (a.skillClass != "playback") continue;
    const skills::SkillSpec* spec = lp.project->findSkillForAction(a.action);
    EXPECT_NE(spec, nullptr) << a.text();
    if (spec == nullptr) continue;
    const auto args = skills::bindArguments(*spec, a.args);
    const auto& seg = *std::find_if(a.segments.begin(), a.segments.end(), [](const auto& s) {
      return s.kind == skills::SegmentKind::Skill;
    });
    const std::string label = a.text() + " (" + seg.note + ")";
    EXPECT_EQ(seg.trajectory.waypoints.size(), spec->path.size()) << label;
    if (seg.trajectory.waypoints.size() != spec->path.size()) continue;
    expectBoundedSteps(seg, label);
    const auto frame = skills::entityPose(
        *seg.start, skills::argument(args, spec->initiation.endEffector->relativeTo));
    EXPECT_TRUE(frame.has_value()) << label;
    if (!frame) continue;
    for (std::size_t k = 0; k < spec->path.size(); ++k) {
      const Transform want = *frame * spec->path[k];
      const Transform got = toolAt(seg, k);
      EXPECT_LE(scene::norm(got.translation - want.translation), kPositionTolerance + 1e-6)
          << label << ": path pose " << k + 1;
      EXPECT_LE(scene::angleBetween(got.rotation, want.rotation), kOrientationTolerance + 1e-6)
          << label << ": path pose " << k + 1;
    }
    ++checked;
  }
  return checked;
}

tamp::PlanResult planOf(const project::LoadedProject& lp) {
  tamp::PlanOptions o;
  o.seed = 1;
#if TASP_SANITIZED
  o.timeLimit = 1800;
#endif
  return tamp::plan(lp, o);
}

// The case: the pick of the obstacle moved to y = +0.045 (it
// failed with "needs a joint jump of 5.934200 rad" when the contact IK took
// whatever solution a restart found). Every initiation sample (both grasps,
// twice) refines, straight and within the bound.
TEST(CartesianSkills, ThePickOfTheObstacleMovedLeftRefines) {
  const auto lp = obstacleMovedLeft();
  ASSERT_TRUE(lp.ok());
  collision::CollisionWorld world(lp.scene);
  const scene::SceneState start(lp.scene);
  const skills::SkillSpec* pick = lp.project->findSkillForAction("pick");
  ASSERT_NE(pick, nullptr);
  skills::RefineRequest req;
  req.world = &world;
  req.robot = *lp.scene->findRobot(lp.project->robot);
  req.spec = pick;
  req.objects = &lp.project->objects;
  req.args = skills::bindArguments(*pick, {"obstacle", "table"});
  for (int sample = 0; sample < 4; ++sample) {
    const auto out = skills::refineSample(req, start, sample, Budget::unlimited());
    EXPECT_TRUE(out.success) << "sample " << sample << ": " << out.attempt.message;
    for (std::size_t s = 0; s < out.segments.size(); ++s)
      if (out.segments[s].kind == skills::SegmentKind::Skill)
        expectStraightChain(out.segments[s], "sample " + std::to_string(sample) + " segment " +
                                                 std::to_string(s + 1));
  }
}

// The whole project with the obstacle moved: solved, and every approach,
// lift, lower and retreat of the plan is a bounded straight chain.
TEST(CartesianSkills, ObstacleMovedLeftPlansWithStraightBoundedChains) {
  const auto lp = obstacleMovedLeft();
  ASSERT_TRUE(lp.ok());
  const auto r = planOf(lp);
  ASSERT_EQ(r.status, tamp::PlanStatus::Solved) << r.reason;
  const int chains = expectStraightChains(*r.plan);
  EXPECT_EQ(chains, 2 * static_cast<int>(r.plan->actions.size()))
      << "every Pick and Place has two chains";
}

// Playback (OpenDoor) and motion chains of cupboard-fetch, and the
// bimanual project's Open, Scoop and Spread paths with its Grasps.
TEST(CartesianSkills, ShippedPlaybackPathsAndChainsAreTrackedWithinTheBound) {
  for (const std::string name : {"cupboard-fetch", "bimanual-peanut-butter"}) {
    SCOPED_TRACE(name);
    const auto lp = load(name);
    ASSERT_TRUE(lp.ok());
    const auto r = planOf(lp);
    ASSERT_EQ(r.status, tamp::PlanStatus::Solved) << r.reason;
    EXPECT_GT(expectTrackedPaths(lp, *r.plan), 0);
    EXPECT_GT(expectStraightChains(*r.plan), 0);
  }
}

// A playback path on the Panda of obstacle-first whose one step swings the
// hand 2.4 rad about the base axis (to the tool pose panda_joint1 + 2.4 rad
// puts it at): no configuration within the bound of the one before reaches
// it (the redundant arm absorbs 1.2 rad in one step, not 2.4), so the
// refinement fails at the skill, naming the joint that would jump and by
// how much. The same swing through poses 0.1 rad apart refines: the
// failure is the jump, not the poses.
TEST(CartesianSkills, APathThatMustJumpFailsNamingTheJoint) {
  const auto lp = load("obstacle-first");
  ASSERT_TRUE(lp.ok());
  collision::CollisionWorld world(lp.scene);
  const scene::SceneState start(lp.scene);
  const int robot = *lp.scene->findRobot(lp.project->robot);
  const auto& inst = lp.scene->robots[static_cast<std::size_t>(robot)];
  const scene::EndEffector& hand = *inst.findEndEffector("hand");
  const scene::JointGroup& arm = *inst.findGroup(hand.group);
  const Transform table = *skills::entityPose(start, "table");
  auto toolWithJoint1 = [&](double delta) {
    scene::SceneState s = start;
    const auto v = arm.variables[0];
    s.setVariable(robot, v, s.configuration(robot)[static_cast<std::size_t>(v)] + delta);
    return table.inverse() * motion::endEffectorPose(s, robot, hand);
  };
  skills::SkillSpec spec;
  spec.name = "Swing";
  spec.action = "swing";
  spec.skillClass = "playback";
  spec.parameters = {"?s"};
  skills::EndEffectorEnvelope env;
  env.endEffector = "hand";
  env.relativeTo = "?s";
  env.poses = {toolWithJoint1(0)};
  spec.initiation.endEffector = env;
  spec.tailToRest = false;
  skills::RefineRequest req;
  req.world = &world;
  req.robot = robot;
  req.spec = &spec;
  req.objects = &lp.project->objects;
  req.args = {{"?s", "table"}};

  spec.path = {toolWithJoint1(0), toolWithJoint1(2.4)};
  const auto jump = skills::refineSample(req, start, 0, Budget::unlimited());
  EXPECT_FALSE(jump.success);
  EXPECT_EQ(jump.attempt.stage, skills::Stage::Skill) << jump.attempt.message;
  EXPECT_EQ(jump.attempt.check, skills::Check::NoIk) << jump.attempt.message;
  // "the path of Swing: cannot track pose 2 of 2 at (x, y, z): JOINT would
  // jump J in one step (bound 0.600) (...)"
  const std::string& msg = jump.attempt.message;
  EXPECT_EQ(msg.rfind("the path of Swing: cannot track pose 2 of 2 at (", 0), 0u) << msg;
  const auto verb = msg.find(" would jump ");
  ASSERT_NE(verb, std::string::npos) << msg;
  const auto name = msg.rfind(' ', verb - 1) + 1;
  const std::string joint = msg.substr(name, verb - name);
  bool ofTheArm = false;
  for (int v : arm.variables)
    ofTheArm = ofTheArm || inst.model->variables()[static_cast<std::size_t>(v)].name == joint;
  EXPECT_TRUE(ofTheArm) << "'" << joint << "' is not a joint of the arm: " << msg;
  std::size_t used = 0;
  const double by = std::stod(msg.substr(verb + 12), &used);
  EXPECT_GT(by, skills::kMaxTrackingJump) << msg;
  EXPECT_EQ(msg.compare(verb + 12 + used, 26, " in one step (bound 0.600)"), 0) << msg;
  std::printf("one 2.4 rad step: %s\n", jump.attempt.message.c_str());

  spec.path.clear();
  for (int k = 0; k <= 24; ++k) spec.path.push_back(toolWithJoint1(0.1 * k));
  const auto smooth = skills::refineSample(req, start, 0, Budget::unlimited());
  ASSERT_TRUE(smooth.success) << smooth.attempt.message;
  const auto& seg =
      *std::find_if(smooth.segments.begin(), smooth.segments.end(),
                    [](const auto& s) { return s.kind == skills::SegmentKind::Skill; });
  EXPECT_EQ(seg.trajectory.waypoints.size(), spec.path.size());
  expectBoundedSteps(seg, "the swing in 0.1 rad steps");
}

}  // namespace

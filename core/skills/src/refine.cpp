#include "tasp/skills/refine.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>

namespace tasp::skills {
namespace {

using scene::SceneState;
using scene::Transform;
using scene::Vec3;

constexpr double kApproachDistance = 0.08;  // pre-grasp / pre-place back-off, metres
constexpr double kBlackBoxSeconds = 2.0;    // nominal duration shown for a black box
constexpr double kMaxTrackingJump = 0.6;    // rad between consecutive tracked poses

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// Everything one refinement needs, resolved once.
struct Context {
  const RefineRequest& req;
  const collision::CollisionWorld& world;
  const scene::Scene& scene;
  const scene::RobotInstance& robot;
  std::mt19937_64 rng;
  Budget budget;
  RefineOutcome out;
  double started = now();

  Context(const RefineRequest& r, int sample, const Budget& b)
      : req(r),
        world(*r.world),
        scene(r.world->scene()),
        robot(r.world->scene().robots[static_cast<std::size_t>(r.robot)]),
        rng(r.seed * 0x9E3779B97F4A7C15ULL + static_cast<std::uint64_t>(sample) * 1000003ULL + 17),
        budget(b) {
    out.attempt.sample = sample;
  }

  // The object bound to a parameter; "" when the parameter is unbound.
  [[nodiscard]] std::string arg(const std::string& param) const {
    auto it = req.args.find(param);
    return it == req.args.end() ? std::string() : it->second;
  }

  // Adds the objects and robots the skill `touches` (its own arguments) to
  // lists of bodies to leave out of the skill's checks.
  void addTouched(std::vector<int>& objects, std::vector<int>& robots) const {
    for (const std::string& t : req.spec->touches) {
      if (auto o = scene.findObject(arg(t))) objects.push_back(*o);
      if (auto r = scene.findRobot(arg(t))) robots.push_back(*r);
    }
  }

  [[nodiscard]] collision::CollisionQuery query(std::vector<int> ignoreObjects = {},
                                                std::vector<int> ignoreRobots = {}) const {
    collision::CollisionQuery q;
    q.allContacts = true;
    q.maxContacts = 16;
    q.ignoredObjects = req.ignoredObjects;
    q.ignoredObjects.insert(q.ignoredObjects.end(), ignoreObjects.begin(), ignoreObjects.end());
    q.ignoredRobots = req.ignoredRobots;
    q.ignoredRobots.insert(q.ignoredRobots.end(), ignoreRobots.begin(), ignoreRobots.end());
    return q;
  }

  RefineOutcome& fail(std::string stage, std::string check, std::string message,
                      collision::CollisionReport contacts = {},
                      std::vector<double> configuration = {}) {
    out.success = false;
    out.segments.clear();
    out.after.reset();
    out.attempt.success = false;
    out.attempt.stage = std::move(stage);
    out.attempt.check = std::move(check);
    out.attempt.message = std::move(message);
    out.attempt.contacts = std::move(contacts);
    out.attempt.configuration = std::move(configuration);
    out.attempt.seconds = now() - started;
    return out;
  }

  RefineOutcome& succeed(SceneState after) {
    out.success = true;
    out.after = std::move(after);
    out.attempt.success = true;
    out.attempt.stage = "tail";
    out.attempt.check = "ok";
    out.attempt.message = "refined";
    out.attempt.seconds = now() - started;
    return out;
  }

  [[nodiscard]] Budget stepBudget() const { return budget.capped(req.motionTimeLimit); }
};

std::string motionCheck(motion::MotionStatus s) {
  switch (s) {
    case motion::MotionStatus::Success: return "ok";
    case motion::MotionStatus::NoIk: return "no-ik";
    case motion::MotionStatus::StartInCollision: return "start-in-collision";
    case motion::MotionStatus::GoalInCollision: return "goal-in-collision";
    case motion::MotionStatus::InvalidRequest: return "invalid";
    case motion::MotionStatus::NoPath: return "no-path";
    case motion::MotionStatus::Cancelled: return "cancelled";
  }
  return "invalid";
}

std::vector<double> groupValues(const SceneState& state, int robot, const scene::JointGroup& g) {
  const auto q = state.configuration(robot);
  std::vector<double> out;
  out.reserve(g.variables.size());
  for (int v : g.variables) out.push_back(q[static_cast<std::size_t>(v)]);
  return out;
}

void setGroup(SceneState& state, int robot, const scene::JointGroup& g,
              const std::vector<double>& values) {
  for (std::size_t i = 0; i < g.variables.size(); ++i)
    state.setVariable(robot, g.variables[i], values[i]);
}

// An arm plan as a segment; nullopt (and `ctx` failed) when planning fails.
std::optional<Segment> planArm(Context& ctx, const SceneState& from, const scene::JointGroup& group,
                               const std::vector<double>& goal, SegmentKind kind,
                               const std::string& stage, std::string note) {
  Segment seg;
  seg.kind = kind;
  seg.robot = ctx.req.robot;
  seg.group = group.name;
  seg.variables = group.variables;
  seg.start = from;
  seg.query = ctx.query();
  seg.note = std::move(note);
  const std::vector<double> start = groupValues(from, ctx.req.robot, group);
  double dist = 0;
  for (std::size_t i = 0; i < goal.size(); ++i) dist = std::max(dist, std::abs(goal[i] - start[i]));
  if (dist < 1e-9) {
    seg.trajectory.waypoints = {start};
    seg.trajectory.times = {0};
    for (int v : group.variables)
      seg.trajectory.variableNames.push_back(
          ctx.robot.model->variables()[static_cast<std::size_t>(v)].name);
    return seg;
  }
  motion::JointPlanRequest jr;
  jr.robot = ctx.req.robot;
  jr.group = group.name;
  jr.goal = goal;
  jr.planner = ctx.req.motionPlanner;
  jr.seed = ctx.rng();
  jr.resolution = ctx.req.resolution;
  jr.query = seg.query;
  motion::MotionResult r = motion::planJoints(ctx.world, from, jr, ctx.stepBudget());
  if (r.status != motion::MotionStatus::Success) {
    ctx.fail(stage, motionCheck(r.status), r.message, r.contacts, goal);
    return std::nullopt;
  }
  seg.trajectory = std::move(r.path);
  return seg;
}

// A straight joint-space move between two configurations, checked (with the
// given bodies left out) and timed; nullopt (and `ctx` failed) on collision.
std::optional<Segment> straightArm(Context& ctx, const SceneState& from,
                                   const scene::JointGroup& group,
                                   std::vector<std::vector<double>> waypoints,
                                   collision::CollisionQuery query, const std::string& stage,
                                   std::string note) {
  Segment seg;
  seg.kind = SegmentKind::Skill;
  seg.robot = ctx.req.robot;
  seg.group = group.name;
  seg.variables = group.variables;
  seg.start = from;
  seg.query = query;
  seg.note = std::move(note);
  for (int v : group.variables)
    seg.trajectory.variableNames.push_back(
        ctx.robot.model->variables()[static_cast<std::size_t>(v)].name);
  seg.trajectory.waypoints = std::move(waypoints);
  const auto check = ctx.world.checkMotion(from, ctx.req.robot, group.variables,
                                           seg.trajectory.waypoints, query, ctx.req.resolution);
  if (!check.valid) {
    ctx.fail(stage, "path-in-collision", seg.note + ": " + check.report.describe(), check.report,
             check.configuration);
    return std::nullopt;
  }
  std::vector<double> vmax;
  for (int v : group.variables)
    vmax.push_back(ctx.robot.model->variables()[static_cast<std::size_t>(v)].maxVelocity);
  motion::timeParameterize(seg.trajectory, vmax, 1.0, 0.5);
  return seg;
}

// IK for a tool pose; nullopt (and `ctx` failed) when there is none.
std::optional<std::vector<double>> ik(Context& ctx, const SceneState& seedState,
                                      const scene::EndEffector& ee, const Transform& target,
                                      collision::CollisionQuery query, const std::string& stage,
                                      const std::string& what, std::size_t restarts = 40,
                                      double positionTolerance = 2e-3,
                                      double orientationTolerance = 2e-2) {
  motion::IkRequest r;
  r.robot = ctx.req.robot;
  r.endEffector = ee.name;
  r.target.pose = target;
  r.target.positionTolerance = positionTolerance;
  r.target.orientationTolerance = orientationTolerance;
  r.restarts = restarts;
  r.seed = ctx.rng();
  r.query = std::move(query);
  motion::IkResult res = motion::solveIk(ctx.world, seedState, r, ctx.stepBudget());
  if (res.status != motion::MotionStatus::Success || res.solutions.empty()) {
    const Vec3 p = target.translation;
    ctx.fail(stage, res.status == motion::MotionStatus::Cancelled ? "cancelled" : "no-ik",
             "no collision-free IK for " + what + " at (" + std::to_string(p.x) + ", " +
                 std::to_string(p.y) + ", " + std::to_string(p.z) + "): " + res.message,
             res.lastContacts);
    return std::nullopt;
  }
  return res.solutions.front();
}

// A straight Cartesian move of the tool from `fromPose` (where `qFrom` puts
// it) to `toPose` (same orientation), as joint configurations tracked by IK
// at `steps` intermediate poses, each seeded from the one before: a joint-
// space straight line between the ends can swing the arm through what the
// hand is reaching into. nullopt (and `ctx` failed) when a pose cannot be
// tracked or needs a joint jump.
std::optional<std::vector<std::vector<double>>> cartesianChain(
    Context& ctx, const SceneState& state, const scene::JointGroup& group,
    const scene::EndEffector& ee, const std::vector<double>& qFrom, const Transform& fromPose,
    const Transform& toPose, int steps, const collision::CollisionQuery& query,
    const std::string& stage, const std::string& what) {
  std::vector<std::vector<double>> out{qFrom};
  SceneState seed = state;
  setGroup(seed, ctx.req.robot, group, qFrom);
  for (int k = 1; k <= steps; ++k) {
    const double t = static_cast<double>(k) / steps;
    Transform target = toPose;
    target.translation = fromPose.translation + t * (toPose.translation - fromPose.translation);
    auto q = ik(ctx, seed, ee, target, query, stage, what, 2);
    if (!q) return std::nullopt;
    double jump = 0;
    for (std::size_t i = 0; i < q->size(); ++i)
      jump = std::max(jump, std::abs((*q)[i] - out.back()[i]));
    if (jump > kMaxTrackingJump) {
      ctx.fail(stage, "no-ik", what + " needs a joint jump of " + std::to_string(jump) + " rad", {},
               *q);
      return std::nullopt;
    }
    out.push_back(*q);
    setGroup(seed, ctx.req.robot, group, *q);
  }
  return out;
}

// The direction the tool approaches along, in the tool frame: from the link
// origin towards the tip (z when the tip sits on the link origin).
Vec3 approachAxis(const scene::EndEffector& ee) {
  const double n = scene::norm(ee.tip.translation);
  if (n < 1e-9) return {0, 0, 1};
  return (1.0 / n) * ee.tip.translation;
}

Transform backedOff(const Transform& tool, const scene::EndEffector& ee, double distance) {
  return tool * Transform::fromTranslation(-distance * approachAxis(ee));
}

const scene::EndEffector* endEffectorFor(const Context& ctx, const std::string& name) {
  if (!name.empty()) return ctx.robot.findEndEffector(endEffectorName(name, ctx.req.args));
  return ctx.robot.endEffectors.empty() ? nullptr : &ctx.robot.endEffectors.front();
}

bool holdsAnything(const SceneState& s, int robot) {
  for (std::size_t o = 0; o < s.scene().objects.size(); ++o) {
    const auto& a = s.attachment(static_cast<int>(o));
    if (a && a->robot == robot) return true;
  }
  return false;
}

bool holds(const SceneState& s, int robot, int object) {
  const auto& a = s.attachment(object);
  return a && a->robot == robot;
}

// Sets the furniture values of a termination envelope; returns the motions
// (for animation) or an error message.
std::optional<std::string> applyFurniture(const Context& ctx, SceneState& state,
                                          const std::vector<FurnitureChange>& changes,
                                          std::vector<Segment::FurnitureMotion>* motions) {
  for (const FurnitureChange& c : changes) {
    const std::string name = ctx.arg(c.furniture);
    auto fi = ctx.scene.findRobot(name);
    if (!fi) return "'" + name + "' is not furniture of the scene";
    const auto& model = *ctx.scene.robots[static_cast<std::size_t>(*fi)].model;
    auto var = model.findVariable(c.joint);
    if (!var) return "furniture '" + name + "' has no joint '" + c.joint + "'";
    const double from = state.configuration(*fi)[static_cast<std::size_t>(*var)];
    state.setVariable(*fi, *var, c.value);
    if (motions) motions->push_back({*fi, *var, from, c.value});
  }
  return std::nullopt;
}

std::vector<int> furnitureRobots(const Context& ctx, const std::vector<FurnitureChange>& changes) {
  std::vector<int> out;
  for (const FurnitureChange& c : changes)
    if (auto fi = ctx.scene.findRobot(ctx.arg(c.furniture))) out.push_back(*fi);
  return out;
}

// Initiation conditions that do not need planning: base envelope, holding.
bool checkInitiation(Context& ctx, const SceneState& before) {
  const InitiationEnvelope& init = ctx.req.spec->initiation;
  if (init.base && ctx.req.spec->kind != SkillKind::Navigation) {
    const std::string objName = ctx.arg(init.base->relativeTo);
    auto objPose = entityPose(before, objName);
    const scene::Region* within =
        init.base->within.empty() ? nullptr : ctx.scene.findRegion(ctx.arg(init.base->within));
    const BasePose bp = basePoseOf(before, ctx.req.robot);
    if (!objPose || !baseSatisfies(*init.base, *objPose, within, bp)) {
      ctx.fail("initiation", "outside-envelope",
               "the base (" + std::to_string(bp.x) + ", " + std::to_string(bp.y) + ", yaw " +
                   std::to_string(bp.yaw) + ") is outside the base envelope relative to '" +
                   objName + "'",
               {}, {bp.x, bp.y, bp.yaw});
      return false;
    }
  }
  if (!init.holding.empty()) {
    auto o = ctx.scene.findObject(ctx.arg(init.holding));
    if (!o || !holds(before, ctx.req.robot, *o)) {
      ctx.fail("initiation", "outside-envelope",
               "the skill needs '" + ctx.arg(init.holding) + "' in the hand");
      return false;
    }
  }
  if (init.handEmpty && holdsAnything(before, ctx.req.robot)) {
    ctx.fail("initiation", "outside-envelope", "the skill needs an empty hand");
    return false;
  }
  return true;
}

// ------------------------------------------------------------ navigation
RefineOutcome refineNavigation(Context& ctx, const SceneState& before) {
  const SkillSpec& spec = *ctx.req.spec;
  const BaseEnvelope* own = spec.termination.base  ? &*spec.termination.base
                            : spec.initiation.base ? &*spec.initiation.base
                                                   : nullptr;
  if (!own) return ctx.fail("initiation", "invalid", "navigation skill without a base envelope");
  // The pose the next skill needs, when it is about the same object.
  const BaseEnvelope* env = own;
  std::string target = ctx.arg(own->relativeTo);
  if (ctx.req.nextBase) {
    auto it = ctx.req.nextArgs.find(ctx.req.nextBase->relativeTo);
    if (it != ctx.req.nextArgs.end() && it->second == target) env = ctx.req.nextBase;
  }
  auto objPose = entityPose(before, target);
  if (!objPose) return ctx.fail("initiation", "invalid", "'" + target + "' is not in the scene");
  const scene::Region* within = nullptr;
  if (!own->within.empty()) within = ctx.scene.findRegion(ctx.arg(own->within));
  auto goal = sampleBasePose(*env, *objPose, within, ctx.rng);
  if (!goal)
    return ctx.fail("initiation", "outside-envelope",
                    "no base pose of the envelope around '" + target + "' lies in region '" +
                        (within ? within->name : "") + "'");
  const std::vector<double> config{goal->x, goal->y, goal->yaw};

  // The goal pose itself first: its collisions name what stands there.
  SceneState atGoal = before;
  const double z = before.basePose(ctx.req.robot).translation.z;
  atGoal.setBasePose(ctx.req.robot, Transform::planar(goal->x, goal->y, goal->yaw, z));
  const collision::CollisionReport atGoalReport = ctx.world.check(atGoal, ctx.query());
  if (atGoalReport.collision)
    return ctx.fail("head", "goal-in-collision",
                    "the base pose near '" + target + "' collides: " + atGoalReport.describe(),
                    atGoalReport, config);

  motion::NavigationRequest nr;
  nr.robot = ctx.req.robot;
  nr.goalX = goal->x;
  nr.goalY = goal->y;
  nr.goalYaw = goal->yaw;
  nr.query = ctx.query();
  motion::MotionResult r = motion::navigate(ctx.world, before, nr, ctx.stepBudget());
  if (r.status != motion::MotionStatus::Success)
    return ctx.fail("head", motionCheck(r.status), r.message, r.contacts, config);
  Segment seg;
  seg.kind = SegmentKind::Head;
  seg.robot = ctx.req.robot;
  seg.base = true;
  seg.group = "base";
  for (const auto& g : ctx.robot.groups)
    if (g.base) seg.group = g.name;
  seg.start = before;
  seg.query = nr.query;
  seg.trajectory = std::move(r.path);
  seg.note = "navigate to '" + target + "'";
  ctx.out.segments.push_back(std::move(seg));
  return ctx.succeed(std::move(atGoal));
}

// ------------------------------------------------------- motion planned
RefineOutcome refineMotion(Context& ctx, const SceneState& before, int sample) {
  const SkillSpec& spec = *ctx.req.spec;
  const bool picking = !spec.termination.attach.empty();
  const std::string objName = ctx.arg(picking ? spec.termination.attach : spec.termination.detach);
  auto obj = ctx.scene.findObject(objName);
  if (!obj) return ctx.fail("initiation", "invalid", "'" + objName + "' is not a scene object");
  if (picking && !ctx.scene.objects[static_cast<std::size_t>(*obj)].movable)
    return ctx.fail(
        "initiation", "invalid",
        "'" + objName + "' is fixed in the scene (not movable): it cannot be picked up");
  const scene::EndEffector* ee = endEffectorFor(
      ctx, spec.initiation.endEffector ? spec.initiation.endEffector->endEffector : "");
  if (!ee) return ctx.fail("initiation", "invalid", "the robot has no such end effector");
  const scene::JointGroup* group = ctx.robot.findGroup(ee->group);
  if (!group) return ctx.fail("initiation", "invalid", "end effector without a group");

  Transform tool;  // contact pose of the tool
  std::string what;
  if (picking) {
    if (holds(before, ctx.req.robot, *obj))
      return ctx.fail("initiation", "outside-envelope", "'" + objName + "' is already held");
    const ObjectSpec* os = nullptr;
    for (const ObjectSpec& o : *ctx.req.objects)
      if (o.name == objName) os = &o;
    if (!os || os->grasps.empty())
      return ctx.fail("initiation", "invalid", "no grasps for '" + objName + "'");
    const Transform& g = os->grasps[static_cast<std::size_t>(sample) % os->grasps.size()];
    tool = before.objectPose(*obj) * g;
    what = "grasp " + std::to_string(sample % static_cast<int>(os->grasps.size()) + 1) + " of '" +
           objName + "'";
  } else {
    const auto& att = before.attachment(*obj);
    if (!att || att->robot != ctx.req.robot || att->link != ee->link)
      return ctx.fail("initiation", "outside-envelope",
                      "'" + objName + "' is not in the hand " + ee->name);
    const std::string surface = ctx.arg(spec.termination.placeOn);
    const ObjectSpec* os = nullptr;
    for (const ObjectSpec& o : *ctx.req.objects)
      if (o.name == surface) os = &o;
    if (!os || os->placements.empty())
      return ctx.fail("initiation", "invalid", "no placements on '" + surface + "'");
    auto surfacePose = entityPose(before, surface);
    if (!surfacePose)
      return ctx.fail("initiation", "invalid", "'" + surface + "' is not in the scene");
    const Transform objectGoal =
        *surfacePose * os->placements[static_cast<std::size_t>(sample) % os->placements.size()];
    // tool = link * tip, object = link * linkToObject.
    tool = objectGoal * att->linkToObject.inverse() * ee->tip;
    what = "placing '" + objName + "' on '" + surface + "'";
  }
  // Picking: approach along the tool's axis, lift straight up. Placing:
  // lower straight down, back off along the tool's axis.
  const Transform above = Transform::fromTranslation({0, 0, kApproachDistance}) * tool;
  const Transform backed = backedOff(tool, *ee, kApproachDistance);
  const Transform pre = picking ? backed : above;
  const Transform post = picking ? above : backed;

  // Contact first (the object itself and what the skill touches left out:
  // the fingers close on it), then the poses before and after, seeded from
  // the contact solution.
  std::vector<int> touchObjects{*obj}, touchRobots;
  ctx.addTouched(touchObjects, touchRobots);
  const collision::CollisionQuery inContact = ctx.query(touchObjects, touchRobots);
  auto qContact = ik(ctx, before, *ee, tool, inContact, "initiation", what);
  if (!qContact) return ctx.out;
  SceneState seeded = before;
  setGroup(seeded, ctx.req.robot, *group, *qContact);
  // The moves into and out of contact, tracked from the contact solution.
  constexpr int kSteps = 4;
  auto into = cartesianChain(ctx, seeded, *group, *ee, *qContact, tool, pre, kSteps, inContact,
                             "initiation", "the approach of " + what);
  if (!into) return ctx.out;
  std::reverse(into->begin(), into->end());  // pre -> contact
  const std::vector<double> qPre = into->front();
  SceneState afterContact = seeded;
  if (picking)
    afterContact.attach(*obj, ctx.req.robot, ee->link);
  else
    afterContact.detach(*obj);
  auto outOf = cartesianChain(ctx, afterContact, *group, *ee, *qContact, tool, post, kSteps,
                              inContact, "initiation", "leaving " + what);
  if (!outOf) return ctx.out;
  const std::vector<double> qPost = outOf->back();
  // A placed object must be free where it is left: against other objects
  // too, which no check of the robot covers once the hand lets go.
  if (!picking) {
    collision::CollisionQuery placed = ctx.query();
    placed.extraActiveObjects.push_back(*obj);
    SceneState released = afterContact;  // the hand backed off
    setGroup(released, ctx.req.robot, *group, qPost);
    const auto r = ctx.world.check(released, placed);
    if (r.collision)
      return ctx.fail("skill", "post-skill-collision",
                      "'" + objName + "' placed on '" + ctx.arg(spec.termination.placeOn) +
                          "' collides: " + r.describe(),
                      r, qPost);
  }
  // The ends, away from the object, must be free with it counted.
  for (const auto* q : {&qPre, &qPost}) {
    SceneState probe = q == &qPre ? seeded : afterContact;
    setGroup(probe, ctx.req.robot, *group, *q);
    const auto r = ctx.world.check(probe, ctx.query());
    if (r.collision)
      return ctx.fail("initiation", "goal-in-collision",
                      std::string(q == &qPre ? "the pose before " : "the pose after ") + what +
                          " collides: " + r.describe(),
                      r, *q);
  }

  auto head = planArm(ctx, before, *group, qPre, SegmentKind::Head, "head", "to the pre-pose");
  if (!head) return ctx.out;
  SceneState atPre = before;
  setGroup(atPre, ctx.req.robot, *group, qPre);
  auto approach = straightArm(ctx, atPre, *group, std::move(*into), inContact, "skill",
                              (picking ? "approach '" : "lower '") + objName + "'");
  if (!approach) return ctx.out;
  auto leave = straightArm(ctx, afterContact, *group, std::move(*outOf), inContact, "skill",
                           (picking ? "lift '" : "release '") + objName + "'");
  if (!leave) return ctx.out;
  SceneState afterSkill = afterContact;
  setGroup(afterSkill, ctx.req.robot, *group, qPost);
  ctx.out.segments = {std::move(*head), std::move(*approach), std::move(*leave)};
  if (!spec.tailToRest) return ctx.succeed(std::move(afterSkill));
  const auto rest = restConfiguration(ctx.scene, ctx.req.robot, *group);
  auto tail = planArm(ctx, afterSkill, *group, rest, SegmentKind::Tail, "tail", "back to rest");
  if (!tail) return ctx.out;
  SceneState after = afterSkill;
  setGroup(after, ctx.req.robot, *group, rest);
  ctx.out.segments.push_back(std::move(*tail));
  return ctx.succeed(std::move(after));
}

// ------------------------------------------------------------- playback
RefineOutcome refinePlayback(Context& ctx, const SceneState& before) {
  const SkillSpec& spec = *ctx.req.spec;
  if (!spec.initiation.endEffector || spec.path.empty())
    return ctx.fail("initiation", "invalid", "playback skill without a path");
  const EndEffectorEnvelope& env = *spec.initiation.endEffector;
  const scene::EndEffector* ee = endEffectorFor(ctx, env.endEffector);
  if (!ee) return ctx.fail("initiation", "invalid", "unknown end effector");
  const scene::JointGroup* group = ctx.robot.findGroup(ee->group);
  if (!group) return ctx.fail("initiation", "invalid", "end effector without a group");
  const std::string objName = ctx.arg(env.relativeTo);
  auto objPose = entityPose(before, objName);
  if (!objPose) return ctx.fail("initiation", "invalid", "'" + objName + "' is not in the scene");

  // The manipulated furniture moves with the hand during the path: it is
  // left out of the path's checks and follows the termination values.
  const std::vector<int> moved = furnitureRobots(ctx, spec.termination.furniture);
  std::vector<int> heldObjects;
  if (!spec.termination.attach.empty())
    if (auto o = ctx.scene.findObject(ctx.arg(spec.termination.attach))) heldObjects.push_back(*o);
  std::vector<int> touchRobots = moved;
  ctx.addTouched(heldObjects, touchRobots);
  const collision::CollisionQuery pathQuery = ctx.query(heldObjects, touchRobots);

  // Track the path: the first pose from scratch, then each from the last.
  std::vector<std::vector<double>> qs;
  SceneState seed = before;
  for (std::size_t i = 0; i < spec.path.size(); ++i) {
    const Transform target = *objPose * spec.path[i];
    const bool first = i == 0;
    auto q = ik(ctx, seed, *ee, target, first ? ctx.query() : pathQuery, "skill",
                "path pose " + std::to_string(i + 1) + " of " + spec.name, first ? 40 : 4);
    if (!q) return ctx.out;
    if (!first) {
      double jump = 0;
      for (std::size_t k = 0; k < q->size(); ++k)
        jump = std::max(jump, std::abs((*q)[k] - qs.back()[k]));
      if (jump > kMaxTrackingJump)
        return ctx.fail("skill", "no-ik",
                        "path pose " + std::to_string(i + 1) + " of " + spec.name +
                            " needs a joint jump of " + std::to_string(jump) + " rad",
                        {}, *q);
    }
    qs.push_back(*q);
    setGroup(seed, ctx.req.robot, *group, *q);
  }

  auto head = planArm(ctx, before, *group, qs.front(), SegmentKind::Head, "head",
                      "to the start of " + spec.name);
  if (!head) return ctx.out;
  SceneState atStart = before;
  setGroup(atStart, ctx.req.robot, *group, qs.front());
  Segment skill;
  skill.kind = SegmentKind::Skill;
  skill.robot = ctx.req.robot;
  skill.group = group->name;
  skill.variables = group->variables;
  skill.start = atStart;
  skill.query = pathQuery;
  skill.note = "play back " + spec.name + " relative to '" + objName + "'";
  for (int v : group->variables)
    skill.trajectory.variableNames.push_back(
        ctx.robot.model->variables()[static_cast<std::size_t>(v)].name);
  skill.trajectory.waypoints = qs;
  const auto check = ctx.world.checkMotion(atStart, ctx.req.robot, group->variables, qs, pathQuery,
                                           ctx.req.resolution);
  if (!check.valid)
    return ctx.fail("skill", "path-in-collision", skill.note + ": " + check.report.describe(),
                    check.report, check.configuration);
  std::vector<double> vmax;
  for (int v : group->variables)
    vmax.push_back(ctx.robot.model->variables()[static_cast<std::size_t>(v)].maxVelocity);
  motion::timeParameterize(skill.trajectory, vmax, 1.0, 0.3);

  SceneState afterSkill = atStart;
  setGroup(afterSkill, ctx.req.robot, *group, qs.back());
  if (auto err = applyFurniture(ctx, afterSkill, spec.termination.furniture, &skill.furniture))
    return ctx.fail("skill", "invalid", *err);
  if (!spec.termination.attach.empty())
    if (auto o = ctx.scene.findObject(ctx.arg(spec.termination.attach)))
      afterSkill.attach(*o, ctx.req.robot, ee->link);
  const collision::CollisionReport post = ctx.world.check(afterSkill, ctx.query());
  if (post.collision)
    return ctx.fail("post-skill", "post-skill-collision",
                    "after " + spec.name + ": " + post.describe(), post, qs.back());
  if (!spec.tailToRest) {
    ctx.out.segments = {std::move(*head), std::move(skill)};
    return ctx.succeed(std::move(afterSkill));
  }
  auto tail = planArm(ctx, afterSkill, *group, restConfiguration(ctx.scene, ctx.req.robot, *group),
                      SegmentKind::Tail, "tail", "back to rest");
  if (!tail) return ctx.out;
  SceneState after = afterSkill;
  setGroup(after, ctx.req.robot, *group, restConfiguration(ctx.scene, ctx.req.robot, *group));
  ctx.out.segments = {std::move(*head), std::move(skill), std::move(*tail)};
  return ctx.succeed(std::move(after));
}

// ------------------------------------------------------------ black box
RefineOutcome refineBlackBox(Context& ctx, const SceneState& before, int sample) {
  const SkillSpec& spec = *ctx.req.spec;
  const scene::EndEffector* ee = endEffectorFor(
      ctx, spec.initiation.endEffector ? spec.initiation.endEffector->endEffector : "");
  const scene::JointGroup* group = ee ? ctx.robot.findGroup(ee->group) : nullptr;

  std::vector<int> touchedObjects, touchedRobots;  // left out of the skill's own checks
  ctx.addTouched(touchedObjects, touchedRobots);

  SceneState atStart = before;
  std::optional<Segment> head;
  if (spec.initiation.endEffector) {
    if (!ee || !group) return ctx.fail("initiation", "invalid", "unknown end effector");
    const EndEffectorEnvelope& env = *spec.initiation.endEffector;
    const std::string objName = ctx.arg(env.relativeTo);
    auto objPose = entityPose(before, objName);
    if (!objPose) return ctx.fail("initiation", "invalid", "'" + objName + "' is not in the scene");
    if (env.poses.empty()) return ctx.fail("initiation", "invalid", "empty end-effector envelope");
    const std::size_t k = static_cast<std::size_t>(sample) % env.poses.size();
    auto q = ik(ctx, before, *ee, *objPose * env.poses[k], ctx.query(), "initiation",
                spec.name + "'s tool pose relative to '" + objName + "'", 40,
                std::max(1e-3, env.positionTolerance), std::max(1e-2, env.orientationTolerance));
    if (!q) return ctx.out;
    head = planArm(ctx, before, *group, *q, SegmentKind::Head, "head",
                   "into " + spec.name + "'s envelope");
    if (!head) return ctx.out;
    setGroup(atStart, ctx.req.robot, *group, *q);
  }

  Segment skill;
  skill.kind = SegmentKind::Skill;
  skill.robot = ctx.req.robot;
  skill.start = atStart;
  skill.query = ctx.query();
  skill.note = "black box " + spec.name + ": nominal effect";
  if (group) {
    skill.group = group->name;
    skill.variables = group->variables;
    for (int v : group->variables)
      skill.trajectory.variableNames.push_back(
          ctx.robot.model->variables()[static_cast<std::size_t>(v)].name);
    const auto q = groupValues(atStart, ctx.req.robot, *group);
    skill.trajectory.waypoints = {q, q};
  } else {
    skill.trajectory.waypoints = {{}, {}};
  }
  skill.trajectory.times = {0, kBlackBoxSeconds};

  SceneState afterSkill = atStart;
  // Where the tool ends (termination end-effector envelope): the black box
  // moved it there; the planner knows only the end, which must be reachable
  // and free (what the skill touches aside) and is where the tail starts.
  if (spec.termination.endEffector) {
    if (!ee || !group) return ctx.fail("skill", "invalid", "unknown end effector");
    const EndEffectorEnvelope& env = *spec.termination.endEffector;
    auto objPose = entityPose(atStart, ctx.arg(env.relativeTo));
    if (!objPose || env.poses.empty())
      return ctx.fail("skill", "invalid", "bad termination end-effector envelope");
    auto q = ik(ctx, atStart, *ee,
                *objPose * env.poses[static_cast<std::size_t>(sample) % env.poses.size()],
                ctx.query(touchedObjects, touchedRobots), "skill",
                spec.name + "'s end pose relative to '" + ctx.arg(env.relativeTo) + "'", 20,
                std::max(1e-3, env.positionTolerance), std::max(1e-2, env.orientationTolerance));
    if (!q) return ctx.out;
    skill.trajectory.waypoints.back() = *q;
    skill.query = ctx.query(touchedObjects, touchedRobots);
    setGroup(afterSkill, ctx.req.robot, *group, *q);
  }
  if (auto err = applyFurniture(ctx, afterSkill, spec.termination.furniture, &skill.furniture))
    return ctx.fail("skill", "invalid", *err);
  if (!spec.termination.attach.empty()) {
    auto o = ctx.scene.findObject(ctx.arg(spec.termination.attach));
    if (!o || !ee)
      return ctx.fail("skill", "invalid",
                      "cannot attach '" + ctx.arg(spec.termination.attach) + "'");
    afterSkill.attach(*o, ctx.req.robot, ee->link);
  }
  if (!spec.termination.detach.empty()) {
    auto o = ctx.scene.findObject(ctx.arg(spec.termination.detach));
    if (!o)
      return ctx.fail("skill", "invalid",
                      "cannot detach '" + ctx.arg(spec.termination.detach) + "'");
    afterSkill.detach(*o);
  }
  // The post-skill static model must not collide with the robot where it
  // stands (e.g. the open door with the robot that opened it).
  const collision::CollisionReport post =
      ctx.world.check(afterSkill, ctx.query(touchedObjects, touchedRobots));
  if (post.collision) {
    const BasePose bp = basePoseOf(afterSkill, ctx.req.robot);
    return ctx.fail("post-skill", "post-skill-collision",
                    "after " + spec.name + ": " + post.describe(), post, {bp.x, bp.y, bp.yaw});
  }

  std::optional<Segment> tail;
  if (group && head && spec.tailToRest) {
    tail = planArm(ctx, afterSkill, *group, restConfiguration(ctx.scene, ctx.req.robot, *group),
                   SegmentKind::Tail, "tail", "back to rest");
    if (!tail) return ctx.out;
  }
  SceneState after = afterSkill;
  if (group && head && spec.tailToRest)
    setGroup(after, ctx.req.robot, *group, restConfiguration(ctx.scene, ctx.req.robot, *group));
  if (head) ctx.out.segments.push_back(std::move(*head));
  ctx.out.segments.push_back(std::move(skill));
  if (tail) ctx.out.segments.push_back(std::move(*tail));
  return ctx.succeed(std::move(after));
}

}  // namespace

const char* segmentName(SegmentKind kind) {
  switch (kind) {
    case SegmentKind::Head: return "head";
    case SegmentKind::Skill: return "skill";
    case SegmentKind::Tail: return "tail";
  }
  return "?";
}

std::vector<double> restConfiguration(const scene::Scene& scene, int robot,
                                      const scene::JointGroup& group) {
  const auto& inst = scene.robots[static_cast<std::size_t>(robot)];
  std::vector<double> out;
  for (int v : group.variables) out.push_back(inst.initial[static_cast<std::size_t>(v)]);
  return out;
}

std::vector<std::string> contactEntities(const scene::Scene& scene, int robot,
                                         const collision::CollisionReport& contacts) {
  std::vector<std::string> out;
  auto add = [&](const collision::BodyId& b) {
    std::string name;
    if (b.kind == collision::BodyId::Kind::RobotLink) {
      if (b.index == robot) return;
      name = scene.robots[static_cast<std::size_t>(b.index)].name;
    } else {
      name = scene.objects[static_cast<std::size_t>(b.index)].name;
    }
    if (std::find(out.begin(), out.end(), name) == out.end()) out.push_back(name);
  };
  for (const collision::Contact& c : contacts.contacts) {
    add(c.first);
    add(c.second);
  }
  return out;
}

RefineOutcome refineSample(const RefineRequest& request, const scene::SceneState& before,
                           int sample, const Budget& budget) {
  Context ctx(request, sample, budget);
  if (!request.world || !request.spec || request.robot < 0 ||
      request.robot >= static_cast<int>(ctx.scene.robots.size()))
    return ctx.fail("initiation", "invalid", "incomplete refinement request");
  if (budget.exhausted() != StopReason::None)
    return ctx.fail("initiation", "cancelled", "the budget is exhausted");
  if (!checkInitiation(ctx, before)) return ctx.out;
  switch (request.spec->kind) {
    case SkillKind::Navigation: return refineNavigation(ctx, before);
    case SkillKind::MotionPlanned: return refineMotion(ctx, before, sample);
    case SkillKind::Playback: return refinePlayback(ctx, before);
    case SkillKind::BlackBox: return refineBlackBox(ctx, before, sample);
  }
  return ctx.fail("initiation", "invalid", "unknown skill class");
}

}  // namespace tasp::skills

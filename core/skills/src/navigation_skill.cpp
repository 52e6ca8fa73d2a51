// The navigation class (GoTo): the CIP is a base path. Its head plans the
// base (motion::navigate on the occupancy grid) to a pose sampled from the
// base envelope of the next skill when that skill is about the same object
// (the pose that skill needs: the head of its CIP), else from this skill's
// own envelope; always inside the `within` region. The goal pose is checked
// first, so its collisions name what stands there.
#include "builtin_skill_classes.hpp"
#include "tasp/skills/refinement.hpp"

namespace tasp::skills::detail {
namespace {

using scene::SceneState;
using scene::Transform;

const BaseEnvelope* ownEnvelope(const SkillSpec& spec) {
  return spec.termination.base  ? &*spec.termination.base
         : spec.initiation.base ? &*spec.initiation.base
                                : nullptr;
}

class NavigationSkill final : public SkillClass {
 public:
  std::string_view name() const override { return "navigation"; }
  std::string_view summary() const override {
    return "moves the mobile base into a base envelope along a planned path";
  }

  void checkSpec(const SkillSpec& spec, const SkillSpecContext& c,
                 std::vector<SkillSpecProblem>& problems) const override {
    if (!ownEnvelope(spec))
      problems.push_back({SkillSpecProblem::At::Skill,
                          "navigation " + c.label +
                              " needs a base envelope (`initiation.base` or `termination.base`)"});
    if (!c.robot.empty() && !c.robotMobile)
      problems.push_back({SkillSpecProblem::At::ClassKey,
                          "navigation " + c.label + " needs a mobile robot, but `" + c.robot +
                              "` is not mobile in " + c.sceneLabel});
  }

  bool baseHoldsAtStart() const override { return false; }
  bool endsForTheNextAction() const override { return true; }

  std::string obstructionTarget(const SkillSpec& spec) const override {
    if (!spec.obstructionTarget.empty()) return spec.obstructionTarget;
    const BaseEnvelope* env = ownEnvelope(spec);
    return env ? env->relativeTo : std::string();
  }

  RefineOutcome refine(Refinement& r, const SceneState& before) const override {
    const BaseEnvelope* own = ownEnvelope(r.spec());
    if (!own)
      return r.fail(Stage::Initiation, Check::Invalid, "navigation skill without a base envelope");
    const RefineRequest& req = r.request();
    // The pose the next skill needs, when it is about the same object.
    const BaseEnvelope* env = own;
    std::string target = r.arg(own->relativeTo);
    if (req.nextBase && argument(req.nextArgs, req.nextBase->relativeTo) == target) {
      env = req.nextBase;
      r.setEnvelope(req.nextSkill + "'s initiation envelope");
    }
    auto objPose = entityPose(before, target);
    if (!objPose)
      return r.fail(Stage::Initiation, Check::Invalid, "'" + target + "' is not in the scene");
    const scene::Region* within = nullptr;
    if (!own->within.empty()) within = r.scene().findRegion(r.arg(own->within));
    auto goal = sampleBasePose(*env, *objPose, within, r.rng());
    if (!goal)
      return r.fail(Stage::Initiation, Check::OutsideEnvelope,
                    "no base pose of the envelope around '" + target + "' lies in region '" +
                        (within ? within->name : "") + "'");
    const std::vector<double> config{goal->x, goal->y, goal->yaw};

    // The goal pose itself first: its collisions name what stands there.
    SceneState atGoal = before;
    const double z = before.basePose(r.robotIndex()).translation.z;
    atGoal.setBasePose(r.robotIndex(), Transform::planar(goal->x, goal->y, goal->yaw, z));
    const collision::CollisionReport atGoalReport = r.world().check(atGoal, r.query());
    if (atGoalReport.collision)
      return r.fail(Stage::Head, Check::GoalInCollision,
                    "the base pose near '" + target + "' collides: " + atGoalReport.describe(),
                    atGoalReport, config);

    motion::NavigationRequest nr;
    nr.robot = r.robotIndex();
    nr.goalX = goal->x;
    nr.goalY = goal->y;
    nr.goalYaw = goal->yaw;
    nr.query = r.query();
    motion::MotionResult res = motion::navigate(r.world(), before, nr, r.stepBudget());
    if (res.status != motion::MotionStatus::Success)
      return r.fail(Stage::Head, motionCheck(res.status), res.message, res.contacts, config);
    Segment seg;
    seg.kind = SegmentKind::Head;
    seg.robot = r.robotIndex();
    seg.base = true;
    seg.group = "base";
    for (const auto& g : r.robot().groups)
      if (g.base) seg.group = g.name;
    seg.start = before;
    seg.query = nr.query;
    seg.trajectory = std::move(res.path);
    seg.note = "navigate to '" + target + "'";
    std::vector<Segment> segments;
    segments.push_back(std::move(seg));
    return r.succeed(std::move(segments), std::move(atGoal));
  }
};

}  // namespace

std::unique_ptr<SkillClass> makeNavigationSkill() { return std::make_unique<NavigationSkill>(); }

}  // namespace tasp::skills::detail

// The motion-planned class (Pick, Place, Grasp): a grasp (or placement)
// from the object's set; IK for the contact pose with the object (and what
// the skill `touches`) as contact bodies, for the pose before (picking:
// backed off along the tool's approach axis; placing: 8 cm above) and after
// (picking: lifted 8 cm; placing: backed off), both tracked from the
// contact solution as one Cartesian path (motion::cartesianPath, through
// arm_motion's trackTool: bounded joint steps, the next contact solution
// tried before failing); head = arm plan to the pose
// before; skill = the two straight moves with attach/detach between them;
// tail = arm plan to rest, or none (`tail: hold`).
#include <algorithm>

#include "builtin_skill_classes.hpp"
#include "tasp/skills/arm_motion.hpp"

namespace tasp::skills::detail {
namespace {

using scene::SceneState;
using scene::Transform;

constexpr double kApproachDistance = 0.08;  // pre-grasp / pre-place back-off, metres

class MotionSkill final : public SkillClass {
 public:
  std::string_view name() const override { return "motion"; }
  std::string_view summary() const override {
    return "picks up or puts down an object: grasp/placement sets, IK and motion planning";
  }

  void checkSpec(const SkillSpec& spec, const SkillSpecContext& c,
                 std::vector<SkillSpecProblem>& problems) const override {
    if (spec.termination.attach.empty() && spec.termination.detach.empty())
      problems.push_back(
          {SkillSpecProblem::At::Skill,
           "motion " + c.label + " needs `termination.attach` or `termination.detach`"});
  }

  // Between the move into contact and the move out of it.
  std::size_t effectSegment(const std::vector<Segment>& segments) const override {
    for (std::size_t s = 0; s < segments.size(); ++s)
      if (segments[s].kind == SegmentKind::Skill) return s;
    return segments.size();
  }

  RefineOutcome refine(Refinement& r, const SceneState& before) const override {
    const SkillSpec& spec = r.spec();
    const int robot = r.robotIndex();
    const int sample = r.sample();
    const bool picking = !spec.termination.attach.empty();
    const std::string objName = r.arg(picking ? spec.termination.attach : spec.termination.detach);
    auto obj = r.scene().findObject(objName);
    if (!obj)
      return r.fail(Stage::Initiation, Check::Invalid, "'" + objName + "' is not a scene object");
    if (picking && !r.scene().objects[static_cast<std::size_t>(*obj)].movable)
      return r.fail(
          Stage::Initiation, Check::Invalid,
          "'" + objName + "' is fixed in the scene (not movable): it cannot be picked up");
    const scene::EndEffector* ee = endEffectorFor(
        r, spec.initiation.endEffector ? spec.initiation.endEffector->endEffector : "");
    if (!ee) return r.fail(Stage::Initiation, Check::Invalid, "the robot has no such end effector");
    const scene::JointGroup* group = r.robot().findGroup(ee->group);
    if (!group) return r.fail(Stage::Initiation, Check::Invalid, "end effector without a group");

    Transform tool;  // contact pose of the tool
    std::string what;
    if (picking) {
      if (holds(before, robot, *obj))
        return r.fail(Stage::Initiation, Check::OutsideEnvelope,
                      "'" + objName + "' is already held");
      const ObjectSpec* os = findObjectSpec(r, objName);
      if (!os || os->grasps.empty())
        return r.fail(Stage::Initiation, Check::Invalid, "no grasps for '" + objName + "'");
      const std::size_t k = static_cast<std::size_t>(sample) % os->grasps.size();
      tool = before.objectPose(*obj) * os->grasps[k];
      what = "grasp " + std::to_string(k + 1) + " of '" + objName + "'";
    } else {
      const auto& att = before.attachment(*obj);
      if (!att || att->robot != robot || att->link != ee->link)
        return r.fail(Stage::Initiation, Check::OutsideEnvelope,
                      "'" + objName + "' is not in the hand " + ee->name);
      const std::string surface = r.arg(spec.termination.placeOn);
      const ObjectSpec* os = findObjectSpec(r, surface);
      if (!os || os->placements.empty())
        return r.fail(Stage::Initiation, Check::Invalid, "no placements on '" + surface + "'");
      auto surfacePose = entityPose(before, surface);
      if (!surfacePose)
        return r.fail(Stage::Initiation, Check::Invalid, "'" + surface + "' is not in the scene");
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

    // Contact first (the object and what the skill touches are contact
    // bodies: the fingers close on it), then the poses before and after,
    // tracked from the contact solution as one Cartesian path (2 cm steps,
    // the object carried from the contact on when picking, left there when
    // placing); if the contact solution nearest the arm cannot be tracked
    // to both ends, the next contact solution is tried.
    std::vector<int> touchObjects{*obj}, touchRobots;
    r.addTouched(touchObjects, touchRobots);
    const collision::CollisionQuery inContact = r.query(touchObjects, touchRobots);
    motion::CartesianPathRequest chain;
    chain.endEffector = ee->name;
    chain.poses = {pre, tool, post};
    chain.anchor = 1;
    chain.grip = motion::CartesianPathRequest::Grip{*obj, picking};
    chain.query = inContact;
    // (Its failures count the poses in this order.)
    const std::string poses =
        picking ? "pre-grasp, " + what + ", lift" : "pre-place, " + what + ", retreat";
    auto tracked = trackTool(r, before, std::move(chain), Stage::Initiation, poses);
    if (!tracked) return r.failure();
    const auto& rows = tracked->path.waypoints;
    const auto contactRow = static_cast<std::ptrdiff_t>(tracked->poseWaypoints[1]);
    std::vector<std::vector<double>> into(rows.begin(), rows.begin() + contactRow + 1);
    std::vector<std::vector<double>> outOf(rows.begin() + contactRow, rows.end());
    const std::vector<double> qPre = into.front();
    SceneState seeded = before;
    setGroup(seeded, robot, *group, into.back());
    SceneState afterContact = seeded;
    if (picking)
      afterContact.attach(*obj, robot, ee->link);
    else
      afterContact.detach(*obj);
    const std::vector<double> qPost = outOf.back();
    // A placed object must be free where it is left (against other objects
    // too, which no check of the robot covers once the hand lets go) and
    // rest on its surface.
    if (!picking) {
      SceneState released = afterContact;  // the hand backed off
      setGroup(released, robot, *group, qPost);
      if (!releasedObjectRests(r, released, *obj, spec.termination.placeOn, Stage::Skill, qPost))
        return r.failure();
    }
    // The ends, away from the object, must be free with it counted.
    for (const auto* q : {&qPre, &qPost}) {
      SceneState probe = q == &qPre ? seeded : afterContact;
      setGroup(probe, robot, *group, *q);
      const auto rep = r.world().check(probe, r.query());
      if (rep.collision)
        return r.fail(Stage::Initiation, Check::GoalInCollision,
                      std::string(q == &qPre ? "the pose before " : "the pose after ") + what +
                          " collides: " + rep.describe(),
                      rep, *q);
    }

    auto head = planArm(r, before, *group, qPre, SegmentKind::Head, Stage::Head, "to the pre-pose");
    if (!head) return r.failure();
    SceneState atPre = before;
    setGroup(atPre, robot, *group, qPre);
    auto approach = straightArm(r, atPre, *group, std::move(into), inContact, Stage::Skill,
                                (picking ? "approach '" : "lower '") + objName + "'");
    if (!approach) return r.failure();
    auto leave = straightArm(r, afterContact, *group, std::move(outOf), inContact, Stage::Skill,
                             (picking ? "lift '" : "release '") + objName + "'");
    if (!leave) return r.failure();
    SceneState afterSkill = afterContact;
    setGroup(afterSkill, robot, *group, qPost);
    std::vector<Segment> segments;
    segments.push_back(std::move(*head));
    segments.push_back(std::move(*approach));
    segments.push_back(std::move(*leave));
    if (spec.tailToRest && !tailToRest(r, *group, segments, afterSkill)) return r.failure();
    return r.succeed(std::move(segments), std::move(afterSkill));
  }

 private:
  static const ObjectSpec* findObjectSpec(const Refinement& r, const std::string& name) {
    if (!r.request().objects) return nullptr;
    for (const ObjectSpec& o : *r.request().objects)
      if (o.name == name) return &o;
    return nullptr;
  }
};

}  // namespace

std::unique_ptr<SkillClass> makeMotionSkill() { return std::make_unique<MotionSkill>(); }

}  // namespace tasp::skills::detail

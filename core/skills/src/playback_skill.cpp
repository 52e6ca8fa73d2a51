// The trajectory-playback class (OpenDrawer, Open, Scoop, Spread): an
// end-effector path in an argument's frame, tracked pose by pose as a
// Cartesian path (motion::cartesianPath: each pose from the configuration
// before, joint jumps refused and named), checked with the manipulated
// furniture and touched arguments as contact bodies; the furniture follows
// the termination values along the path; the post-skill world is checked in
// full. head = arm plan to the path's first pose, tail = arm plan to rest
// (or none, `tail: hold`).
#include <algorithm>
#include <limits>

#include "builtin_skill_classes.hpp"
#include "tasp/skills/arm_motion.hpp"

namespace tasp::skills::detail {
namespace {

using scene::SceneState;
using scene::Transform;

class PlaybackSkill final : public SkillClass {
 public:
  std::string_view name() const override { return "playback"; }
  std::string_view summary() const override {
    return "plays back an end-effector path relative to an object, tracked with IK";
  }

  bool followsPath() const override { return true; }

  void checkSpec(const SkillSpec& spec, const SkillSpecContext& c,
                 std::vector<SkillSpecProblem>& problems) const override {
    if (spec.path.empty() && !c.hasPath)
      problems.push_back({SkillSpecProblem::At::Skill,
                          "playback " + c.label + " needs a path (`path_file` or `path`)"});
    if (!spec.initiation.endEffector)
      problems.push_back({SkillSpecProblem::At::Skill,
                          "playback " + c.label +
                              " needs `initiation.end_effector` (the path is in the frame of its "
                              "`relative_to`)"});
  }

  RefineOutcome refine(Refinement& r, const SceneState& before) const override {
    const SkillSpec& spec = r.spec();
    const int robot = r.robotIndex();
    if (!spec.initiation.endEffector || spec.path.empty())
      return r.fail(Stage::Initiation, Check::Invalid, "playback skill without a path");
    const EndEffectorEnvelope& env = *spec.initiation.endEffector;
    const scene::EndEffector* ee = endEffectorFor(r, env.endEffector);
    if (!ee) return r.fail(Stage::Initiation, Check::Invalid, "unknown end effector");
    const scene::JointGroup* group = r.robot().findGroup(ee->group);
    if (!group) return r.fail(Stage::Initiation, Check::Invalid, "end effector without a group");
    const std::string objName = r.arg(env.relativeTo);
    auto objPose = entityPose(before, objName);
    if (!objPose)
      return r.fail(Stage::Initiation, Check::Invalid, "'" + objName + "' is not in the scene");

    // The manipulated furniture moves with the hand during the path: a
    // contact body of the path, following the termination values.
    const std::vector<int> moved = furnitureRobots(r, spec.termination.furniture);
    std::vector<int> heldObjects;
    if (!spec.termination.attach.empty())
      if (auto o = r.scene().findObject(r.arg(spec.termination.attach))) heldObjects.push_back(*o);
    std::vector<int> touchRobots = moved;
    r.addTouched(heldObjects, touchRobots);
    const collision::CollisionQuery pathQuery = r.query(heldObjects, touchRobots);

    // Track the path (motion::cartesianPath): the first pose by IK seeded
    // from the arm, with every body counted (nothing is in contact yet),
    // its solutions tried in cost order; then each pose from the one
    // before. One tracked step per path pose: the path's poses are the
    // skill segment's waypoints (the plan has one per pose), so the bound
    // on a joint's travel holds between consecutive waypoints.
    motion::CartesianPathRequest track;
    track.endEffector = ee->name;
    for (const Transform& p : spec.path) track.poses.push_back(*objPose * p);
    track.anchor = 0;
    track.anchorQuery = r.query();
    track.query = pathQuery;
    track.maxTranslationStep = std::numeric_limits<double>::infinity();
    track.maxRotationStep = std::numeric_limits<double>::infinity();
    auto tracked = trackTool(r, before, std::move(track), Stage::Skill, "the path of " + spec.name);
    if (!tracked) return r.failure();
    std::vector<std::vector<double>> qs;
    for (std::size_t row : tracked->poseWaypoints) qs.push_back(tracked->path.waypoints[row]);

    auto head = planArm(r, before, *group, qs.front(), SegmentKind::Head, Stage::Head,
                        "to the start of " + spec.name);
    if (!head) return r.failure();
    SceneState atStart = before;
    setGroup(atStart, robot, *group, qs.front());
    Segment skill;
    skill.kind = SegmentKind::Skill;
    skill.robot = robot;
    skill.group = group->name;
    skill.variables = group->variables;
    skill.start = atStart;
    skill.query = pathQuery;
    skill.note = "play back " + spec.name + " relative to '" + objName + "'";
    for (int v : group->variables)
      skill.trajectory.variableNames.push_back(
          r.robot().model->variables()[static_cast<std::size_t>(v)].name);
    skill.trajectory.waypoints = qs;
    std::vector<double> vmax;
    for (int v : group->variables)
      vmax.push_back(r.robot().model->variables()[static_cast<std::size_t>(v)].maxVelocity);
    motion::timeParameterize(skill.trajectory, vmax, 1.0, 0.3);
    SceneState afterSkill = atStart;
    setGroup(afterSkill, robot, *group, qs.back());
    if (auto err = applyFurniture(r, afterSkill, spec.termination.furniture, &skill.furniture))
      return r.fail(Stage::Skill, Check::Invalid, *err);
    // The path with the furniture moving along it: the hand and the
    // furniture are in contact; the furniture against everything else.
    skill.query.movingFurniture = movingFurniture(skill.furniture);
    const auto check = checkTimedSegment(r, skill, pathQuery);
    if (!check.valid)
      return r.fail(Stage::Skill, Check::PathInCollision,
                    skill.note + ": " + check.report.describe(), check.report, check.configuration);
    if (!spec.termination.attach.empty())
      if (auto o = r.scene().findObject(r.arg(spec.termination.attach)))
        afterSkill.attach(*o, robot, ee->link);
    const collision::CollisionReport post = r.world().check(afterSkill, r.query());
    if (post.collision)
      return r.fail(Stage::PostSkill, Check::PostSkillCollision,
                    "after " + spec.name + ": " + post.describe(), post, qs.back());
    if (!spec.termination.detach.empty())
      if (auto o = r.scene().findObject(r.arg(spec.termination.detach))) {
        afterSkill.detach(*o);
        if (!releasedObjectRests(r, afterSkill, *o, spec.termination.placeOn, Stage::PostSkill,
                                 qs.back()))
          return r.failure();
      }
    std::vector<Segment> segments;
    segments.push_back(std::move(*head));
    segments.push_back(std::move(skill));
    if (spec.tailToRest && !tailToRest(r, *group, segments, afterSkill)) return r.failure();
    return r.succeed(std::move(segments), std::move(afterSkill));
  }
};

}  // namespace

std::unique_ptr<SkillClass> makePlaybackSkill() { return std::make_unique<PlaybackSkill>(); }

}  // namespace tasp::skills::detail

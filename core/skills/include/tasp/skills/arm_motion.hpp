#pragma once
// core/skills arm motion: the helpers skill classes share to move an arm —
// joint-space plans (OMPL) and checked straight moves as segments, IK for a
// tool pose, and tool paths tracked pose by pose (motion::cartesianPath).
// Each records its failure in the Refinement and returns nullopt, so a class
// can return r.failure() at once.
#include <optional>
#include <string>
#include <vector>

#include "tasp/motion/cartesian_path.hpp"
#include "tasp/skills/refinement.hpp"

namespace tasp::skills {

// A group's values in a state, and setting them.
std::vector<double> groupValues(const scene::SceneState& state, int robot,
                                const scene::JointGroup& group);
void setGroup(scene::SceneState& state, int robot, const scene::JointGroup& group,
              const std::vector<double>& values);

// An arm plan from `from` to `goal` as a segment of `kind`, checked with
// r.query() (an empty plan when the arm is there already).
std::optional<Segment> planArm(Refinement& r, const scene::SceneState& from,
                               const scene::JointGroup& group, const std::vector<double>& goal,
                               SegmentKind kind, Stage stage, std::string note);

// The tail of a skill whose spec says `tail_to_rest`: the arm from `state`
// back to its rest configuration, appended to `segments`, `state` moved
// there; false (the sample failed) when no such motion is found.
bool tailToRest(Refinement& r, const scene::JointGroup& group, std::vector<Segment>& segments,
                scene::SceneState& state);

// A straight joint-space move through `waypoints` (the first = the arm in
// `from`), checked with `query` and timed, as a skill segment.
std::optional<Segment> straightArm(Refinement& r, const scene::SceneState& from,
                                   const scene::JointGroup& group,
                                   std::vector<std::vector<double>> waypoints,
                                   const collision::CollisionQuery& query, Stage stage,
                                   std::string note);

// A collision-free IK solution for a tool pose, seeded from `seedState`.
struct ToolIk {
  std::size_t restarts = 40;
  double positionTolerance = 2e-3;
  double orientationTolerance = 2e-2;
};
std::optional<std::vector<double>> toolIk(Refinement& r, const scene::SceneState& seedState,
                                          const scene::EndEffector& ee,
                                          const scene::Transform& target,
                                          const collision::CollisionQuery& query, Stage stage,
                                          const std::string& what, const ToolIk& options = {});

// Tool poses tracked as a Cartesian path (motion::cartesianPath: the
// anchor pose by IK seeded from the arm in `state`, its solutions tried in
// cost order, then every other pose from the configuration before it, with
// null-space drift to mid-range on redundant arms). `request` names the
// poses, anchor, queries and grip; the robot, the random seed and the bound
// on any joint's travel between consecutive tracked configurations
// (kMaxTrackingJump: more would be a jump, not a motion) are set here.
// On failure the path's message (which pose, which joint would jump and by
// how much, or what collides) is recorded after `what`.
inline constexpr double kMaxTrackingJump = 0.6;  // rad (m) between consecutive tracked poses
std::optional<motion::CartesianPathResult> trackTool(Refinement& r, const scene::SceneState& state,
                                                     motion::CartesianPathRequest request,
                                                     Stage stage, const std::string& what);

// The furniture a segment moves, as a query's moving furniture (rule 3 of
// docs/tasp-plan.md's collision semantics).
std::vector<collision::CollisionQuery::MovingFurniture> movingFurniture(
    const std::vector<Segment::FurnitureMotion>& motions);

// Checks a timed arm segment state by state at the request's resolution
// with its furniture moving along (Segment::furniture: each joint from..to
// in the segment's time, as playback shows it): the robot's variables are
// interpolated between waypoints and the furniture at the same instant.
// `query` gets the segment's moving furniture added.
collision::MotionCheckResult checkTimedSegment(const Refinement& r, const Segment& segment,
                                               collision::CollisionQuery query);

// A black box's furniture sweep: each joint of `motions` moves from..to
// together along the straight line in joint space (a door or drawer has no
// other path), checked at the resolution from `start`, with `query` (the
// caller leaves the acting robot out: its motion inside a black box is
// unknown).
collision::MotionCheckResult checkFurnitureSweep(
    const Refinement& r, const scene::SceneState& start,
    const std::vector<Segment::FurnitureMotion>& motions, collision::CollisionQuery query);

// The direction a tool approaches along, in the tool frame: from the link
// origin towards the tip (z when the tip sits on the link origin); and a
// tool pose backed off along it.
scene::Vec3 approachAxis(const scene::EndEffector& ee);
scene::Transform backedOff(const scene::Transform& tool, const scene::EndEffector& ee,
                           double distance);

}  // namespace tasp::skills

#pragma once
// core/skills refinement: one skill, wrapped as a Composable Interaction
// Primitive (paper §IV-A), refined in a world state for one initiation
// sample: a head motion plan into the skill's initiation envelope, the skill
// itself (a planned approach, a tracked path, or a black box the planner
// sees only through its termination envelope), and a tail motion plan out of
// it. The outcome is a value: the segments and the world after, or the
// failing check with the colliding pairs that explain it.
//
// Per class (SkillKind):
//   navigation  head = base path (motion::navigate) to a pose sampled from the
//               base envelope of the next skill about the same object (the
//               pose that skill needs), else from this skill's own envelope.
//   motion      grasp (attach) or placement (detach): IK for the contact pose
//               and a pre-pose backed off along the tool's approach axis; head
//               = arm plan to the pre-pose; skill = approach, attach/detach,
//               retreat (the object itself left out of those checks); tail =
//               arm plan back to the rest configuration.
//   playback    an end-effector path in an object's frame, tracked with IK
//               (each pose seeded from the last) and checked; the furniture it
//               manipulates follows the termination envelope along the path.
//   black_box   the base must already be in the initiation envelope; head =
//               arm plan to the envelope's end-effector pose (if any); skill =
//               the nominal effect of the termination envelope (furniture
//               values, attach/detach), the post-skill model checked for
//               collisions; tail = arm plan back to rest.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "tasp/collision/collision.hpp"
#include "tasp/common/budget.hpp"
#include "tasp/motion/motion.hpp"
#include "tasp/scene/scene.hpp"
#include "tasp/skills/envelope.hpp"
#include "tasp/skills/skill_spec.hpp"

namespace tasp::skills {

enum class SegmentKind { Head, Skill, Tail };
const char* segmentName(SegmentKind kind);  // "head", "skill", "tail"

// One timed motion of one robot. A base segment moves (x, y, yaw); an arm
// segment moves `variables`; a black box is a segment with one waypoint held
// for its nominal duration.
struct Segment {
  SegmentKind kind = SegmentKind::Head;
  int robot = -1;
  bool base = false;
  std::string group;           // scene joint group
  std::vector<int> variables;  // robot variables the trajectory moves (arm segments)
  motion::Trajectory trajectory;
  std::optional<scene::SceneState> start;  // the world when the segment starts (always set)
  collision::CollisionQuery query;         // the bodies it was checked against
  // Furniture moved along the segment (playback): joint goes from..to
  // linearly in the segment's progress.
  struct FurnitureMotion {
    int robot = -1, variable = -1;
    double from = 0, to = 0;
  };
  std::vector<FurnitureMotion> furniture;
  std::string note;  // "approach e1", "black box: nominal effect"
};

// Why one sample of one skill failed, or that it succeeded.
struct Attempt {
  int sample = 0;
  bool success = false;
  std::string stage;  // "initiation", "head", "skill", "post-skill", "tail"
  std::string check;  // "ok", "outside-envelope", "no-ik", "goal-in-collision",
                      // "start-in-collision", "no-path", "path-in-collision",
                      // "post-skill-collision", "invalid", "cancelled"
  std::string message;
  collision::CollisionReport contacts;
  std::vector<double> configuration;  // the configuration that failed (base x, y, yaw or arm)
  double seconds = 0;
};

struct RefineRequest {
  const collision::CollisionWorld* world = nullptr;
  int robot = -1;
  const SkillSpec* spec = nullptr;
  const std::vector<ObjectSpec>* objects = nullptr;  // grasp and placement sets
  Binding args;
  // Lookahead for navigation: the next skill's initiation base envelope and
  // its arguments, when the next action is about an object.
  const BaseEnvelope* nextBase = nullptr;
  Binding nextArgs;
  std::string motionPlanner = "rrtconnect";
  double motionTimeLimit = 2.0;
  double resolution = 0.02;
  std::uint64_t seed = 1;
  // Failure explanation re-runs a sample with these left out of every check.
  std::vector<int> ignoredObjects;
  std::vector<int> ignoredRobots;
};

struct RefineOutcome {
  bool success = false;
  std::vector<Segment> segments;
  std::optional<scene::SceneState> after;  // on success
  Attempt attempt;
};

// Refines the skill for initiation sample `sample` (deterministic in
// request.seed and sample).
RefineOutcome refineSample(const RefineRequest& request, const scene::SceneState& before,
                           int sample, const Budget& budget);

// Scene entities (other robots, furniture, objects; never the robot itself)
// on either side of the contacts, by scene name, in first-seen order.
std::vector<std::string> contactEntities(const scene::Scene& scene, int robot,
                                         const collision::CollisionReport& contacts);

// The robot's rest values for a group: its configuration in the scene's
// initial state.
std::vector<double> restConfiguration(const scene::Scene& scene, int robot,
                                      const scene::JointGroup& group);

}  // namespace tasp::skills

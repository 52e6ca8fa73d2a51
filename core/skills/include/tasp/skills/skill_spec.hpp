#pragma once
// core/skills skill specifications: a skill is a parameterised option
// <Theta, I, beta, pi> bound to a PDDL action (paper §III); its Composable
// Interaction Primitive adds the head and tail motion plans and the
// kinematic projection lambda, the envelopes (envelope.hpp). Authored in a
// project file (core/project reads and writes these).
#include <string>
#include <vector>

#include "tasp/common/diagnostics.hpp"
#include "tasp/scene/transform.hpp"
#include "tasp/skills/envelope.hpp"

namespace tasp::skills {

enum class SkillKind {
  Navigation,     // GoTo: base planning on the occupancy grid
  MotionPlanned,  // Pick, Place, Grasp: grasp/placement sets, IK + OMPL
  Playback,       // an object-relative end-effector path, tracked with IK
  BlackBox,       // the planner sees only the envelope
};
const char* kindName(SkillKind kind);  // "navigation", "motion", "playback", "black_box"

// How a skill runs at execution time (`tasp execute`).
struct Execution {
  // Built-in simulated black box: realises the nominal effect, with the end
  // state perturbed by Gaussian noise (metres/radians, standard deviation)
  // and failing with the given probability.
  bool builtin = true;
  double noise = 0;
  double failureRate = 0;
  // External program over the JSON protocol (docs/skill-protocol.md).
  std::string program;  // as written, relative to the project file (checked on load)
  std::vector<std::string> args;
  double timeout = 10;  // seconds
  SourceRange where;
};

struct SkillSpec {
  std::string name;    // "Erase"
  std::string action;  // PDDL action it refines, "erase"
  SkillKind kind = SkillKind::BlackBox;
  // Names for the action's parameters, in order; the envelope refers to these.
  // Their number must equal the action's arity.
  std::vector<std::string> parameters;
  InitiationEnvelope initiation;
  TerminationEnvelope termination;
  // Playback: the end-effector path (tool poses in the frame of
  // `initiation.endEffector.relativeTo`), read from `path_file` or inline `path`.
  std::vector<scene::Transform> path;
  std::string pathFile;  // as written in the project ("" when inline)
  // Failure reasoning: the parameter an obstruction found while refining this
  // skill is about, i.e. `(blocks ?obstacle <target>)`. "" = the base or
  // end-effector envelope's relativeTo.
  std::string obstructionTarget;
  // Arguments the skill is in contact with while it runs (the jar a knife
  // dips into, the board an eraser presses on): left out of the skill's own
  // checks, never out of the head or tail.
  std::vector<std::string> touches;
  // After the skill, the tail plans the arm back to its rest configuration
  // (true), or the arm holds where the skill left it (false: a hand that
  // keeps a jar up for the other hand to open).
  bool tailToRest = true;
  Execution execution;
  SourceRange where;  // the skill's entry in the project file
};

// Grasp and placement sets of one object (motion-planned skills).
struct ObjectSpec {
  std::string name;
  std::vector<scene::Transform> grasps;      // tool frame in the object's frame
  std::vector<scene::Transform> placements;  // object frame in this surface's frame
  SourceRange where;
};

// The arguments of a grounded action bound to the skill's parameter names,
// in order.
Binding bindArguments(const SkillSpec& spec, const std::vector<std::string>& args);

// The end effector an envelope names: the name itself, or the object bound
// to it when it is a parameter ("?h"); "" when that parameter is unbound.
std::string endEffectorName(const std::string& nameOrParameter, const Binding& args);

}  // namespace tasp::skills

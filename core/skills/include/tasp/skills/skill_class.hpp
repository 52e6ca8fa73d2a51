#pragma once
// core/skills skill classes: what a kind of skill (navigation, motion
// planned, trajectory playback, black box, or one a program adds) does with
// a SkillSpec. A class is an object behind this interface, registered once
// by name; the project loader, refinement, execution and playback all find
// it by the spec's `skillClass`, so adding a kind of skill is one file that
// implements SkillClass and one registerSkillClass call (or one line in
// src/skill_class_registry.cpp for a built-in class). In the spirit of
// MoveIt Task Constructor's stages: a class refines (its CIP), says where
// its effect happens, and says which project keys it needs.
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "tasp/scene/scene.hpp"
#include "tasp/skills/binding.hpp"
#include "tasp/skills/refine.hpp"
#include "tasp/skills/segment.hpp"
#include "tasp/skills/skill_spec.hpp"

namespace tasp::skills {

class Refinement;

// What the project loader knows when it asks a class about a spec.
struct SkillSpecContext {
  std::string label;  // "skill `GoTo`", for messages
  std::string robot;  // the project's robot, "" when unknown
  bool robotMobile = true;
  std::string sceneLabel;  // "scene `scene.yaml`"
  bool hasPath = false;    // `path` or `path_file` given
};
// A problem with a spec that only its class can see.
struct SkillSpecProblem {
  enum class At { Skill, ClassKey } at = At::Skill;  // located at the skill entry or its `class:`
  std::string message;
};

class SkillClass {
 public:
  virtual ~SkillClass() = default;
  // The project file's `class:` value, "navigation".
  [[nodiscard]] virtual std::string_view name() const = 0;
  // One line for help texts and the studio.
  [[nodiscard]] virtual std::string_view summary() const = 0;

  // ---- the project file
  // Whether the class follows a path (`path` / `path_file` allowed).
  [[nodiscard]] virtual bool followsPath() const { return false; }
  // Checks of a loaded spec beyond the generic ones (a navigation skill
  // needs a base envelope and a mobile robot; a motion skill attaches or
  // detaches).
  virtual void checkSpec(const SkillSpec& spec, const SkillSpecContext& context,
                         std::vector<SkillSpecProblem>& problems) const;

  // ---- refinement
  // Whether the initiation base envelope must already hold when the skill
  // starts (false for a class whose head moves the base into it).
  [[nodiscard]] virtual bool baseHoldsAtStart() const { return true; }
  // Refines the CIP for one initiation sample, after the generic initiation
  // checks (base envelope when baseHoldsAtStart, holding, hand empty) have
  // passed: r.succeed(segments, world after) or a failure.
  virtual RefineOutcome refine(Refinement& r, const scene::SceneState& before) const = 0;
  // Whether where the skill ends may be chosen for the next action (a GoTo
  // ends in the next skill's initiation envelope: RefineRequest::nextBase).
  // A refined prefix never ends with such an action when the action after
  // it is replanned: its end was drawn for an action that may not follow.
  [[nodiscard]] virtual bool endsForTheNextAction() const { return false; }
  // The parameter failure reasoning blames obstructions on,
  // `(blocks ?obstacle <target>)`: the spec's obstruction_target, else the
  // class's choice (default: the initiation base envelope's relative_to,
  // else the end-effector envelope's).
  [[nodiscard]] virtual std::string obstructionTarget(const SkillSpec& spec) const;

  // ---- effects (execution, playback)
  // Index of the segment after which the termination's discrete effects
  // (attach, detach, furniture values) hold; segments.size() when none
  // carries it (then they hold after the last). Default: the last skill
  // segment.
  [[nodiscard]] virtual std::size_t effectSegment(const std::vector<Segment>& segments) const;
  // Whether `tasp execute` runs the skill itself (a black box: the
  // built-in simulation or an external program) rather than playing its
  // planned motion.
  [[nodiscard]] virtual bool runsAtExecution() const { return false; }
  // The skill's nominal effect on a world: the termination envelope's
  // furniture values, attach and detach. The default covers every built-in
  // class.
  virtual void applyNominalEffects(scene::SceneState& world, int robot, const SkillSpec& spec,
                                   const Binding& args) const;
};

// The registered class of that name, or nullptr.
const SkillClass* findSkillClass(std::string_view name);
// The class of a spec; never null (an unknown class name gives a class
// whose refinement fails with check `invalid`, for specs that were not
// loaded through core/project).
const SkillClass& skillClassOf(const SkillSpec& spec);
// Every registered class, built-in ones first, in registration order.
std::vector<const SkillClass*> skillClasses();
// Registers a class; false (and nothing changes) when its name is taken.
// Thread-safe; a registered class lives until the program ends.
bool registerSkillClass(std::unique_ptr<SkillClass> skillClass);

}  // namespace tasp::skills

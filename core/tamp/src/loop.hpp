#pragma once
// The TASP loop's parts, shared by planner.cpp (passes and the
// plan-refinement graph), refine_task_plan.cpp (one task plan, action by
// action, with backtracking over samples) and explain.cpp (failure
// reasoning). See tamp.hpp for the method and docs/tasp-plan.md for the
// rules.
#include <map>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "abstract_state.hpp"
#include "tasp/collision/collision.hpp"
#include "tasp/pddl/model.hpp"
#include "tasp/tamp/tamp.hpp"

namespace tasp::tamp::detail {

double now();
std::string fmt(double v);
std::string stepText(const GroundStep& s);
// "GoTo(c1, b1, r1, r2)": a skill applied to its arguments, for messages.
std::string skillText(const std::string& skill, const std::vector<std::string>& args);
// What changed in the world between two states, in words.
std::vector<std::string> worldChanges(const scene::SceneState& a, const scene::SceneState& b,
                                      int robot);
// Whether an entity stands as it stood: the same pose, joint values and
// attachment in both worlds (locations and regions never move).
bool entityUnchanged(const scene::SceneState& a, const scene::SceneState& b,
                     const std::string& name);
// Whether an obstruction fact "(P obstacle target)" learned in `learnedIn`
// holds in `here` too: both its objects stand as they stood (geometry that
// has not changed).
bool standsAsLearned(const std::string& fact, const scene::SceneState& here,
                     const scene::SceneState& learnedIn);

// What the domain says about the obstruction predicate.
struct ObstructionUse {
  // Facts of the predicate only ever forbid (only negated in preconditions
  // and the goal, never tested by a conditional effect): a state with an
  // extra such fact allows a subset of the actions with the same effects.
  bool onlyForbids = false;
  // Whether some action can delete (pred X ...) for a given X (an obstacle
  // that can be moved out of the way: a door closed, an item picked up).
  [[nodiscard]] bool removable(const std::string& object) const;

  const pddl::Domain* domain = nullptr;
  const pddl::ObjectTable* objects = nullptr;
  std::string predicate;
  // Per deleting effect: the first argument's types (a variable), or a
  // constant's name.
  std::vector<std::vector<pddl::Name>> deletedTypes;
  std::vector<std::string> deletedConstants;
};
ObstructionUse analyseObstruction(const pddl::Domain& domain, const pddl::Problem& problem,
                                  const pddl::ObjectTable& objects, const std::string& predicate);

class Loop {
 public:
  Loop(const project::LoadedProject& lp, const PlanOptions& options);
  PlanResult run();

  // ---- the plan-refinement graph's nodes (planner.cpp)
  // A partially refined plan: the refined prefix, the abstract states and
  // worlds along it (states[i] / worlds[i] before prefix action i; the last
  // is where planning continues), the facts learned on the way.
  struct Node {
    int taskPlan = 0;  // the task plan whose refinement made this node (0: the root)
    std::vector<RefinedAction> prefix;
    std::vector<AtomSet> states;
    std::vector<scene::SceneState> worlds;
    std::vector<std::string> learned;      // facts learned along this branch, in order
    std::map<std::string, int> learnedAt;  // the step (index into states) each holds from
    std::vector<std::string> justLearned;
    std::set<std::string> forbidden;  // ground actions given up on from this node
    std::string why;                  // how the node came about, for the log
    // ATAM's "new sample for a step": when the node's task plan starts
    // with this ground action, its samples start at `resampleFrom` (the
    // ones before were tried on the branch this node backtracks from).
    std::string resampleAction;
    int resampleFrom = 0;
    // What the failures that led to this node collided with (scene
    // entities): backtracking blames the prefix actions that moved them.
    std::vector<std::string> blamed;
    // Planned without a prefix action that moved a blamed entity: an extra
    // alternative, so its having no task plan prunes nothing.
    bool withoutCulprit = false;
  };

  struct Learn {
    int step = 0;  // index into the task plan being refined
    std::vector<std::string> facts;
    std::string because;
  };
  struct RefineOutcome {
    enum class Kind { Refined, Learned, Failed, Stopped } kind = Kind::Failed;
    std::vector<RefinedAction> actions;     // Refined: all; Learned: the prefix before the step
    std::vector<scene::SceneState> worlds;  // worlds[i] before actions[i]
    Learn learn;
    std::string reason;
    std::string failedAction;         // Failed: the deepest step that could not be refined
    std::vector<std::string> blamed;  // Failed: what the deepest step's failures collided with
  };

 private:
  struct Pass {
    PlanStatus status = PlanStatus::Failed;
    std::string reason;
    std::optional<RefinedPlan> plan;
    // Each learned fact of the plan with the world it was learned in.
    std::vector<std::pair<std::string, scene::SceneState>> learnedIn;
  };
  Pass runPass(std::optional<int> lengthBound);
  RefinedPlan assemble(std::vector<RefinedAction> actions, std::vector<std::string> learned) const;
  // Nodes to plan from after the branch through `failed` could not go on:
  // the same branch replanned from an earlier step, with the facts learned
  // since carried back where they still hold.
  // A prefix action that moved a `blamed` entity (put the cup where it is
  // now in the way) is replanned without it: ATAM's fallback at an earlier
  // node. With `resampleSteps`, step j's next sample is a node too (after
  // a refinement failure; not after "no task plan", which samples do not
  // change).
  std::vector<Node> backtrackPoints(const Node& failed, const std::string& why,
                                    const std::vector<std::string>& blamed,
                                    bool resampleSteps) const;
  // Drops the prefix's last actions whose end was drawn for the action
  // after them (SkillClass::endsForTheNextAction: the GoTo into the next
  // skill's envelope) before the rest is replanned: the suffix may start
  // with another action. Facts learned after them move back with the
  // node's end (a GoTo moves only the robot, so they still hold there).
  void endBeforeApproach(Node& n) const;

  // refine_task_plan.cpp
  RefineOutcome refineTaskPlan(const TaskPlanOutcome& tp, int globalOffset,
                               const scene::SceneState& start, const Node& node);
  skills::RefineRequest requestFor(const GroundStep& step, const skills::SkillSpec& spec,
                                   const GroundStep* next) const;

  // explain.cpp
  std::optional<Learn> explain(const GroundStep& step, const skills::SkillSpec& spec,
                               const skills::RefineRequest& base, const scene::SceneState& before,
                               const std::vector<skills::Attempt>& failures,
                               const AtomSet& abstract, int globalStep);
  // Re-runs sample `sample` without `without`; logs it. The outcome.
  skills::RefineOutcome rerun(const GroundStep& step, const skills::SkillSpec& spec,
                              const skills::RefineRequest& base, const scene::SceneState& before,
                              int sample, const std::vector<std::string>& without, int globalStep);

  void progress(const std::string& kind, std::string message,
                std::vector<std::pair<std::string, double>> figures = {});
  [[nodiscard]] StopReason stopped() const { return budget_.exhausted(); }

  const project::LoadedProject& lp_;
  const project::Project& project_;
  const pddl::Domain& domain_;
  const pddl::Problem& problem_;
  collision::CollisionWorld world_;
  pddl::ObjectTable objects_;
  ObstructionUse obstruction_;
  PlanOptions options_;
  Budget budget_;
  std::uint64_t seed_ = 1;
  bool reasoning_ = true;
  bool anytime_ = false;
  int robot_ = -1;
  int pass_ = 0;
  int taskPlanIndex_ = 0;  // across passes
  // Obstruction facts learned in earlier passes. Later passes start knowing
  // them, so their task plans avoid the obstruction from the first action
  // (Spot picks the eraser before opening the door). Only when the domain
  // uses the predicate to forbid (ObstructionUse::onlyForbids): a carried
  // fact that does not hold yet can then only make a task plan more
  // cautious, never invalid.
  // Each with the world it was learned in: one whose obstacle or target
  // stands elsewhere at the start (the open door, closed at the start) is
  // an assumption there, and a search that knows it is more cautious than
  // the problem, so its "no plan" proves nothing (item 6).
  std::vector<std::pair<std::string, scene::SceneState>> carried_;
  RefinementLog log_;
  std::vector<std::string> learnedAll_;  // every fact learned in this pass
};

}  // namespace tasp::tamp::detail

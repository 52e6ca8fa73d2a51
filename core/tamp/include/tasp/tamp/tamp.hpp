#pragma once
// core/tamp: the TASP loop (paper §IV-B, ATAM-style).
//
//   1. Plan symbolically from the current abstract state (core/grounding +
//      core/symbolic).
//   2. Refine the task plan action by action: each action's skill is a CIP
//      (core/skills) refined for up to `samples_per_action` initiation
//      samples; when every sample of an action fails, backtrack to the
//      previous action's next sample.
//   3. Failure reasoning: when an action cannot be refined, ask why in object
//      terms. Every scene entity the failed attempts collided with that is
//      also a PDDL object is a candidate; a candidate explains the failure
//      when refining again with it left out succeeds. Each explanation
//      becomes a fact of the domain's own vocabulary,
//      `(<obstruction_predicate> ?obstacle ?target)`, added to the abstract
//      state before that action; the refined prefix is kept and the loop
//      replans from there. Failures without an object explanation (no IK,
//      outside the envelope, a wall in the way) drive backtracking only.
//   4. Stop on a refined plan, an unsolvable abstract state, the budget or
//      cancellation. Every attempt is logged.
//   5. Anytime (opt-in): after a refined plan of n actions, run the loop
//      again from the start with task plans bounded to fewer than n actions
//      (each pass learns afresh: its facts belong to its own task plans).
//      Every better plan is reported; the run ends with the best one when a
//      pass finds none, the time limit is reached or the run is cancelled.
//
// Deterministic for a given seed: samples draw from generators seeded from
// (seed, task plan, step, sample), and the symbolic search is deterministic.
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tasp/common/budget.hpp"
#include "tasp/common/progress.hpp"
#include "tasp/project/project.hpp"
#include "tasp/skills/refine.hpp"

namespace tasp::collision {
class CollisionWorld;
}

namespace tasp::tamp {

// One refined action of the plan.
struct RefinedAction {
  std::string action;                     // PDDL action, "goto"
  std::vector<std::string> args;          // its arguments
  std::string skill;                      // skill name, "GoTo"; "" for a symbolic-only action
  std::string skillClass;                 // its class name, "navigation"; "" when symbolic-only
  std::vector<skills::Segment> segments;  // head, skill..., tail, on one timeline
  std::vector<std::string> stateBefore;   // symbolic state (sorted ground atoms)
  std::vector<std::string> stateAfter;
  std::vector<std::string>
      worldChanges;           // "d1.hinge: 0 -> 2.7", "e1 attached to spot/arm_link_wr1"
  double start = 0, end = 0;  // seconds on the plan's timeline
  int sample = 0;             // the initiation sample that refined it
  [[nodiscard]] std::string text() const;  // "(goto spot dock c1)"
};

// The result: immutable once returned.
struct RefinedPlan {
  std::shared_ptr<const scene::Scene> scene;
  int robot = -1;
  std::vector<RefinedAction> actions;
  std::vector<std::string> learnedFacts;  // every fact failure reasoning added
  double duration = 0;                    // seconds of motion on the timeline
  std::uint64_t seed = 0;
  double resolution = 0.02;                        // collision-check resolution used
  [[nodiscard]] std::string symbolicPlan() const;  // IPC format, "; cost = N"
};

// The log's task plans form a tree, ATAM's plan-refinement graph: each
// continues a refined prefix of its parent from `fromStep` (after a learned
// fact, or backtracking into the prefix when the suffix could not go on).
struct TaskPlanRecord {
  int index = 0;     // 1-based
  int pass = 1;      // anytime pass (1 = the first)
  int parent = 0;    // the task plan whose prefix it continues (0 = none: from the start)
  int fromStep = 0;  // the step it was planned from (0 = the initial state)
  std::string why;   // how it came about: "after learning ...", "backtracked to step 3: ..."
  std::vector<std::string> actions;
  std::vector<std::string> addedFacts;  // facts learned just before it was planned
  double seconds = 0;
  std::string outcome;  // "refined", "learned (blocks d1 b1) at step 7", "backtracked out", ...
};

struct LogAttempt {
  int taskPlan = 0;  // 1-based
  int step = 0;      // 0-based index in the whole plan
  std::string action;
  std::string skill;
  skills::Attempt attempt;
  bool explanation = false;          // a re-run made to explain a failure
  std::vector<std::string> ignored;  // what that re-run left out
};

struct LearnedFact {
  int taskPlan = 0;
  int step = 0;
  std::string fact;     // "(blocks d1 b1)"
  std::string because;  // the failed check and contacts it explains
};

// A refined plan better than every one before it (anytime).
struct Improvement {
  int pass = 1;
  int taskPlan = 0;
  std::size_t actions = 0;
  double duration = 0;  // seconds of motion
  double seconds = 0;   // when it was found, since the start of the run
};

struct Timings {
  double total = 0, taskPlanning = 0, refinement = 0, explanation = 0;
};

struct RefinementLog {
  std::vector<TaskPlanRecord> taskPlans;
  std::vector<LogAttempt> attempts;
  std::vector<LearnedFact> learned;
  std::vector<Improvement> improvements;  // every refined plan, best last
  std::string anytimeEnd;                 // why the anytime search stopped ("" when off)
  Timings timings;
  std::uint64_t seed = 0;
};

enum class PlanStatus { Solved, Unsolvable, TimeLimit, Cancelled, InputError, Failed };
const char* toString(PlanStatus status);

// With anytime on, a run that found a plan is Solved whatever ended it
// (log.anytimeEnd says what); the plan is the best one found.
struct PlanResult {
  PlanStatus status = PlanStatus::Failed;
  std::string reason;  // why there is no plan (or "" when solved)
  std::optional<RefinedPlan> plan;
  RefinementLog log;
};

struct PlanOptions {
  Budget budget;                    // combined with the time limit below (the earlier wins)
  std::optional<double> timeLimit;  // seconds; overrides the project's time_limit
  ProgressSink progress;
  std::optional<std::uint64_t> seed;     // overrides the project's
  std::optional<bool> failureReasoning;  // overrides the project's
  std::optional<bool> anytime;           // overrides the project's
  // Collision checks on the exact geometry alone, without the conservative
  // mesh proxies (`tasp plan --geometry exact`; CollisionWorld::Options).
  // The answers, and so the plans for a seed, are the same either way; the
  // exact mode is there to measure the proxies and to rule them out.
  bool exactGeometry = false;
  // Called with every refined plan better than the ones before (the first
  // plan included), on the planning thread.
  std::function<void(const RefinedPlan&)> onPlan;
  // Plan from here instead of the project's initial state (execution
  // replanning from the world as it is): the world, and the symbolic state
  // as ground atoms ("(at spot c1)"). Both or neither.
  std::optional<scene::SceneState> startWorld;
  std::optional<std::vector<std::string>> startState;
};

// Runs the TASP loop on a loaded project (LoadedProject::ok() must hold).
PlanResult plan(const project::LoadedProject& project, const PlanOptions& options);

// Plans are verified by core/verify (`tasp verify`), which shares no code
// with this module: see tasp/verify/verify.hpp.

// ------------------------------------------------------------------ JSON
// Versioned schemas, documented in docs/plan-format.md:
// "tasp.refined-plan/2" (reads /1 too) and "tasp.refinement-log/1".
std::string refinedPlanJson(const RefinedPlan& plan);
std::string refinementLogJson(const RefinementLog& log);

}  // namespace tasp::tamp

namespace tasp::tamp {

// ---------------------------------------------------------------- reading
// Reads a "tasp.refined-plan/2" (or /1) document against the project it was planned
// for (robots, objects, groups and variables by name). nullopt with `error`
// saying what and where when it does not fit.
std::optional<RefinedPlan> readRefinedPlan(const std::string& json,
                                           const project::LoadedProject& project,
                                           std::string& error);

// -------------------------------------------------------------- execution
// Runs a refined plan in simulation through the skills (`tasp execute`).
// Motions are played as planned while the world is where the plan expects
// it. A black-box skill runs as its execution says: the built-in simulated
// black box (the nominal effect, perturbed by Gaussian noise on the robot's
// base and the furniture it moves, failing with its failure rate), or an
// external program over the JSON protocol (docs/skill-protocol.md). When a
// black box ends away from its nominal effect, every later action whose
// start the world no longer matches gets its head motion planned again, from
// where the world really is to the plan's own target; when that fails, the
// action is refined again from scratch. When that fails too, or a skill
// fails, execution replans at the task level (`replan`, on by default): the
// TASP loop runs from the world as it is and the symbolic state before the
// action (refining, explaining failures in object terms and learning facts
// as when planning), and execution goes on with the new plan; every replan
// is recorded.
// Moves an object before an action runs (a simulated disturbance: someone
// puts a box in the way).
struct Disturbance {
  std::size_t beforeAction = 0;  // 0-based, counted over the actions executed so far
  std::string object;
  scene::Transform pose;
};

struct ExecuteOptions {
  std::optional<double> noise;        // overrides every built-in skill's noise
  std::optional<double> failureRate;  // overrides every built-in skill's failure rate
  std::uint64_t seed = 1;
  Budget budget;
  ProgressSink progress;
  bool replan = true;  // replan at the task level when an action cannot go on
  int maxReplans = 3;  // task-level replans per execution
  std::vector<Disturbance> disturbances;
};

// One task-level replan during execution.
struct ExecutionReplan {
  std::size_t atAction = 0;          // index into ExecuteResult::actions of the action that failed
  std::string reason;                // why the plan could not go on
  std::string status;                // the replan's PlanStatus ("solved", ...)
  std::string message;               // why it failed, when it did
  std::vector<std::string> learned;  // facts failure reasoning learned while replanning
  std::size_t actions = 0;           // the new plan's length
};

struct ExecutedAction {
  std::string action;  // "(erase b1 e1)"
  std::string skill;
  // "as planned"; "head replanned" (the world was not where the plan
  // expected: the head motion planned again to the planned target);
  // "refined again" (that failed too: the action refined from scratch);
  // "failed".
  std::string outcome;
  std::string message;   // what the skill said, the deviation, ...
  double deviation = 0;  // largest difference between the end state and the nominal one
};

struct ExecuteResult {
  bool success = false;
  std::string reason;
  std::vector<ExecutedAction> actions;
  int refinedAgain = 0;  // actions whose head was replanned or that were refined again
  std::vector<ExecutionReplan> replans;
};

ExecuteResult execute(const project::LoadedProject& project, const RefinedPlan& plan,
                      const ExecuteOptions& options);

}  // namespace tasp::tamp

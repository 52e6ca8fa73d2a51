// The TASP loop: passes (anytime) and, within a pass, the plan-refinement
// graph (ATAM): nodes are partially refined plans; a node is expanded by
// planning its suffix and refining it. A failure an object explains gives a
// child at the failing step with the fact learned; a suffix that cannot be
// planned or refined sends the search back into the prefix, to an earlier
// step with the facts that still hold there. See tamp.hpp and
// docs/tasp-plan.md.
#include <algorithm>
#include <cmath>
#include <set>

#include "loop.hpp"
#include "tasp/skills/skill_class.hpp"

namespace tasp::tamp {
namespace detail {
namespace {

constexpr int kMaxFallbackPlans = 3;  // task plans tried without an unexplained action, per node
constexpr int kBacktrackPoints = 3;   // earlier steps a failed branch is replanned from

std::string joined(const std::vector<std::string>& v) {
  std::string out;
  for (const auto& s : v) out += (out.empty() ? "" : " ") + s;
  return out;
}

collision::CollisionWorld::Options worldOptions(const PlanOptions& options) {
  collision::CollisionWorld::Options o;
  o.geometry = options.exactGeometry ? collision::CollisionWorld::Geometry::Exact
                                     : collision::CollisionWorld::Geometry::Proxy;
  return o;
}

}  // namespace

Loop::Loop(const project::LoadedProject& lp, const PlanOptions& options)
    : lp_(lp),
      project_(*lp.project),
      domain_(*lp.domain),
      problem_(*lp.problem),
      world_(lp.scene, worldOptions(options)),
      objects_(domain_, &problem_),
      options_(options) {
  seed_ = options.seed.value_or(project_.planner.seed);
  reasoning_ = options.failureReasoning.value_or(project_.planner.failureReasoning);
  anytime_ = options.anytime.value_or(project_.planner.anytime);
  obstruction_ = analyseObstruction(domain_, problem_, objects_, project_.obstructionPredicate);
  const double limit = options.timeLimit.value_or(project_.planner.timeLimit);
  budget_ = limit > 0 ? options.budget.capped(limit) : options.budget;
}

void Loop::progress(const std::string& kind, std::string message,
                    std::vector<std::pair<std::string, double>> figures) {
  report(options_.progress, ProgressEvent{kind, std::move(message), std::move(figures)});
}

RefinedPlan Loop::assemble(std::vector<RefinedAction> actions,
                           std::vector<std::string> learned) const {
  RefinedPlan plan;
  plan.scene = lp_.scene;
  plan.robot = robot_;
  plan.seed = seed_;
  plan.resolution = project_.planner.resolution;
  // A fact learned again on another branch of the refinement graph is one
  // fact of the plan.
  for (std::string& f : learned)
    if (std::find(plan.learnedFacts.begin(), plan.learnedFacts.end(), f) == plan.learnedFacts.end())
      plan.learnedFacts.push_back(std::move(f));
  plan.actions = std::move(actions);
  double t = 0;
  for (RefinedAction& a : plan.actions) {
    a.start = t;
    for (const auto& s : a.segments) t += s.trajectory.duration();
    a.end = t;
  }
  plan.duration = t;
  return plan;
}

PlanResult Loop::run() {
  const double t0 = now();
  PlanResult result;
  log_.seed = seed_;
  auto finish = [&](PlanStatus status, std::string reason) -> PlanResult {
    result.status = status;
    result.reason = std::move(reason);
    log_.timings.total = now() - t0;
    result.log = std::move(log_);
    return std::move(result);
  };
  auto sr = lp_.scene->findRobot(project_.robot);
  if (!sr)
    return finish(PlanStatus::InputError, "robot '" + project_.robot + "' is not in the scene");
  robot_ = *sr;
  if (options_.startWorld.has_value() != options_.startState.has_value())
    return finish(PlanStatus::InputError, "a start world needs a start state, and back");
  // Static pairs are checked once, here (docs/tasp-plan.md, collision
  // semantics, rule 5): refinement never checks two bodies that do not
  // move against each other again.
  const scene::SceneState start = options_.startWorld.value_or(scene::SceneState(lp_.scene));
  if (const auto r = world_.checkStatic(start); r.collision)
    return finish(PlanStatus::InputError, "the initial state is in collision: " + r.describe());

  std::optional<int> bound;
  for (pass_ = 1;; ++pass_) {
    Pass p = runPass(bound);
    if (p.plan) {
      const std::size_t n = p.plan->actions.size();
      log_.improvements.push_back({pass_, taskPlanIndex_, n, p.plan->duration, now() - t0});
      progress("tamp.improved",
               "pass " + std::to_string(pass_) + ": refined plan with " + std::to_string(n) +
                   " actions, " + fmt(p.plan->duration) + " s of motion",
               {{"pass", pass_}, {"actions", static_cast<double>(n)}});
      if (options_.onPlan) options_.onPlan(*p.plan);
      if (obstruction_.onlyForbids)
        for (const auto& learned : p.learnedIn)
          if (std::none_of(carried_.begin(), carried_.end(),
                           [&](const auto& c) { return c.first == learned.first; }))
            carried_.push_back(learned);
      result.plan = std::move(p.plan);
      if (!anytime_) return finish(PlanStatus::Solved, "");
      bound = static_cast<int>(n);
      continue;
    }
    if (!result.plan) return finish(p.status, p.reason);
    // Anytime with a plan in hand: whatever ended this pass ends the search.
    // Only a bounded task search from the initial state that ran out of
    // states proves that no shorter plan exists (with the facts known); a
    // kept prefix, a refinement failure or a limit proves nothing.
    const bool exhausted = p.status == PlanStatus::Unsolvable && !log_.taskPlans.empty() &&
                           log_.taskPlans.back().fromStep == 0;
    // Exhausted only because it assumed carried facts that do not hold at
    // the start: search again without them, which is the search the proof
    // is about (a door open where the fact was learned, closed at the start,
    // would otherwise rule out every way that never opens it).
    std::vector<std::string> assumed;
    for (const auto& [f, learnedIn] : carried_)
      if (!standsAsLearned(f, start, learnedIn)) assumed.push_back(f);
    if (exhausted && !assumed.empty()) {
      progress("tamp.anytime-retry",
               "pass " + std::to_string(pass_) + " (fewer than " + std::to_string(*bound) +
                   " actions) found none knowing " + joined(assumed) +
                   ", which do not hold at the start: searching again without them");
      std::erase_if(carried_,
                    [&](const auto& c) { return !standsAsLearned(c.first, start, c.second); });
      continue;
    }
    const bool proof = exhausted;
    log_.anytimeEnd = "pass " + std::to_string(pass_) + " (fewer than " + std::to_string(*bound) +
                      " actions): " + (proof ? "proof: " : "no proof: ") + toString(p.status) +
                      ": " + p.reason;
    progress("tamp.anytime-end", log_.anytimeEnd);
    return finish(PlanStatus::Solved, "");
  }
}

std::vector<Loop::Node> Loop::backtrackPoints(const Node& failed, const std::string& why,
                                              const std::vector<std::string>& blamed,
                                              bool resampleSteps) const {
  std::vector<Node> out;
  const int last = static_cast<int>(failed.states.size()) - 1;
  for (int j = last - 1; j >= 0 && static_cast<int>(out.size()) < kBacktrackPoints; --j) {
    const auto uj = static_cast<std::size_t>(j);
    // Facts learned after step j whose obstacle and target stand at j as
    // they stood when the fact was learned hold at j too: they are about
    // geometry that has not changed.
    std::vector<std::string> carry;
    for (const std::string& f : failed.learned) {
      const int at = failed.learnedAt.count(f) ? failed.learnedAt.at(f) : 0;
      if (at <= j || failed.states[uj].count(f)) continue;
      if (standsAsLearned(f, failed.worlds[uj], failed.worlds[static_cast<std::size_t>(at)]))
        carry.push_back(f);
    }
    // Planning from j again is worth it with a fact that holds there, or
    // with the step's next sample (ATAM: a new sample for a step).
    const RefinedAction& stepJ = failed.prefix[uj];
    const int nextSample = stepJ.sample + 1;
    const bool resample = resampleSteps && !stepJ.skill.empty() &&
                          nextSample < std::max(1, project_.planner.samplesPerAction);
    // Whether this action moved something the failure collided with.
    std::string culprit;
    for (const std::string& e : blamed)
      if (!entityUnchanged(failed.worlds[uj], failed.worlds[uj + 1], e)) culprit = e;
    if (carry.empty() && !resample && culprit.empty()) continue;
    Node n;
    if (!culprit.empty()) {
      n.forbidden.insert(stepJ.text());
      n.withoutCulprit = true;
    }
    if (resample) {
      n.resampleAction = stepJ.text();
      n.resampleFrom = nextSample;
    }
    n.taskPlan = failed.taskPlan;
    n.prefix.assign(failed.prefix.begin(), failed.prefix.begin() + j);
    n.states.assign(failed.states.begin(), failed.states.begin() + j + 1);
    n.worlds.assign(failed.worlds.begin(), failed.worlds.begin() + j + 1);
    for (const std::string& f : failed.learned) {
      const int at = failed.learnedAt.count(f) ? failed.learnedAt.at(f) : 0;
      if (at <= j) {
        n.learned.push_back(f);
        n.learnedAt[f] = at;
      }
    }
    for (const std::string& f : carry) {
      n.states.back().insert(f);
      n.learned.push_back(f);
      n.learnedAt[f] = j;
    }
    n.justLearned = carry;
    endBeforeApproach(n);
    n.why = "backtracked to step " + std::to_string(n.prefix.size() + 1) + " (" + why + ")" +
            (carry.empty() ? std::string() : ", knowing " + joined(carry)) +
            (resample ? ", " + stepJ.text() + " from sample " + std::to_string(nextSample + 1)
                      : std::string()) +
            (culprit.empty() ? std::string()
                             : ", without " + stepJ.text() + ", which put '" + culprit +
                                   "' where it is in the way");
    out.push_back(std::move(n));
  }
  return out;
}

void Loop::endBeforeApproach(Node& n) const {
  while (!n.prefix.empty()) {
    const skills::SkillSpec* spec = project_.findSkillForAction(n.prefix.back().action);
    if (!spec || !skills::skillClassOf(*spec).endsForTheNextAction()) return;
    n.prefix.pop_back();
    const AtomSet dropped = n.states.back();
    n.states.pop_back();
    n.worlds.pop_back();
    const int last = static_cast<int>(n.states.size()) - 1;
    for (auto& [fact, at] : n.learnedAt)
      if (at > last) {
        at = last;
        if (dropped.count(fact)) n.states.back().insert(fact);
      }
  }
}

Loop::Pass Loop::runPass(std::optional<int> lengthBound) {
  auto finish = [&](PlanStatus status, std::string reason) -> Pass {
    return Pass{status, std::move(reason), std::nullopt, {}};
  };
  Node root;
  AtomSet abstract;
  if (options_.startState)
    abstract.insert(options_.startState->begin(), options_.startState->end());
  else
    abstract = initialState(problem_);
  for (const auto& [f, learnedIn] : carried_) {
    abstract.insert(f);
    root.learned.push_back(f);
    root.learnedAt[f] = 0;
  }
  root.states = {abstract};
  root.worlds = {options_.startWorld.value_or(scene::SceneState(lp_.scene))};
  root.justLearned = root.learned;
  // The graph's open nodes, the most recent first (depth first: a learned
  // fact is followed before the alternatives it came from).
  std::vector<Node> open{std::move(root)};
  std::set<std::string> seen;  // (step, state) pairs already planned from
  std::string firstFailure;
  bool pruned = false;  // an alternative was given up (fallbacks, budgets): not a proof
  const int maxPlans = std::max(1, project_.planner.maxReplans);
  for (int planInPass = 1; planInPass <= maxPlans; ++planInPass) {
    if (open.empty()) break;
    Node node = std::move(open.back());
    open.pop_back();
    ++taskPlanIndex_;
    if (auto s = stopped(); s != StopReason::None)
      return finish(s == StopReason::Cancelled ? PlanStatus::Cancelled : PlanStatus::TimeLimit,
                    s == StopReason::Cancelled ? "cancelled" : "time limit reached");
    const int offset = static_cast<int>(node.prefix.size());
    {
      std::string key = std::to_string(offset) + "|" +
                        joined({node.forbidden.begin(), node.forbidden.end()}) + "|" +
                        node.resampleAction + "#" + std::to_string(node.resampleFrom) + "|";
      for (const auto& a : node.states.back()) key += a;
      seen.insert(key);
    }
    learnedAll_ = node.learned;
    TaskPlanOutcome tp = planFrom(
        domain_, problem_, node.states.back(), project_.planner.taskPlanner, budget_,
        node.forbidden, lengthBound ? std::optional<int>(*lengthBound - offset) : std::nullopt);
    log_.timings.taskPlanning += tp.seconds;
    TaskPlanRecord rec;
    rec.index = taskPlanIndex_;
    rec.pass = pass_;
    rec.parent = node.taskPlan;
    rec.fromStep = offset;
    rec.addedFacts = node.justLearned;
    rec.why = node.why;
    rec.seconds = tp.seconds;
    for (const auto& s : tp.steps) rec.actions.push_back(stepText(s));

    // The branch through `node` cannot go on: push the earlier steps it may
    // be replanned from; false when there is none.
    auto backtrack = [&](const std::string& why, const std::vector<std::string>& blamed,
                         bool resampleSteps) {
      std::vector<Node> back = backtrackPoints(node, why, blamed, resampleSteps);
      bool any = false;
      for (auto it = back.rbegin(); it != back.rend(); ++it) {
        std::string key = std::to_string(it->prefix.size()) + "||" + it->resampleAction + "#" +
                          std::to_string(it->resampleFrom) + "|";
        for (const auto& a : it->states.back()) key += a;
        if (seen.count(key)) continue;
        it->taskPlan = taskPlanIndex_;
        open.push_back(std::move(*it));
        any = true;
      }
      return any;
    };

    switch (tp.status) {
      case TaskPlanOutcome::Status::Solved: break;
      case TaskPlanOutcome::Status::Unsolvable: {
        rec.outcome = "unsolvable";
        std::string why = "no task plan from step " + std::to_string(offset + 1);
        if (!node.learned.empty()) why += " once the planner knows " + joined(node.learned);
        std::vector<std::string> blamed = node.blamed;
        for (const std::string& f : node.justLearned)
          if (const auto g = parseGroundStep(f); g && !g->args.empty())
            blamed.push_back(g->args.front());  // the obstacle of a fact just learned
        // No task plan is about the facts, not the samples: another sample
        // of an earlier step leaves the learned geometry as it was.
        if (backtrack(why, blamed, false)) rec.outcome += "; backtracking into the prefix";
        log_.taskPlans.push_back(rec);
        // A node without a prefix action that put something in the way is
        // an alternative beyond the complete search, not a pruning of it:
        // when it has no task plan either, the proof still stands.
        const bool prunedHere = !node.forbidden.empty() && !node.withoutCulprit;
        if (!open.empty()) {
          pruned = pruned || prunedHere;
          if (firstFailure.empty()) firstFailure = why;
          continue;
        }
        if (prunedHere || pruned) {
          // Not a proof: actions were left out that may work in another world.
          std::string avoided;
          for (const auto& f : node.forbidden) avoided += (avoided.empty() ? "" : ", ") + f;
          return finish(PlanStatus::Failed,
                        (firstFailure.empty() ? why : firstFailure) +
                            (avoided.empty() ? "" : "; no other task plan avoids " + avoided) +
                            (reasoning_ ? "" : " (failure reasoning is off)"));
        }
        return finish(PlanStatus::Unsolvable,
                      (firstFailure.empty() ? why : firstFailure) + ": " + tp.message);
      }
      case TaskPlanOutcome::Status::TimeLimit:
        rec.outcome = "time limit";
        log_.taskPlans.push_back(rec);
        return finish(PlanStatus::TimeLimit, tp.message);
      case TaskPlanOutcome::Status::Cancelled:
        rec.outcome = "cancelled";
        log_.taskPlans.push_back(rec);
        return finish(PlanStatus::Cancelled, "cancelled");
      case TaskPlanOutcome::Status::Error:
        rec.outcome = "error";
        log_.taskPlans.push_back(rec);
        return finish(PlanStatus::InputError, tp.message);
    }
    progress("tamp.task-plan",
             "task plan " + std::to_string(taskPlanIndex_) + ": " +
                 std::to_string(tp.steps.size()) + " actions from step " +
                 std::to_string(offset + 1),
             {{"task_plans", taskPlanIndex_}, {"actions", static_cast<double>(tp.steps.size())}});
    log_.taskPlans.push_back(rec);
    RefineOutcome ro = refineTaskPlan(tp, offset, node.worlds.back(), node);
    TaskPlanRecord& stored = log_.taskPlans.back();
    switch (ro.kind) {
      case RefineOutcome::Kind::Refined: {
        stored.outcome = "refined";
        std::vector<RefinedAction> actions = std::move(node.prefix);
        for (auto& a : ro.actions) actions.push_back(std::move(a));
        progress("tamp.solved", "refined plan with " + std::to_string(actions.size()) + " actions");
        Pass done{PlanStatus::Solved, "", assemble(std::move(actions), node.learned), {}};
        for (const std::string& f : node.learned) {
          const auto at =
              static_cast<std::size_t>(node.learnedAt.count(f) ? node.learnedAt.at(f) : 0);
          if (at < node.worlds.size()) done.learnedIn.emplace_back(f, node.worlds[at]);
        }
        return done;
      }
      case RefineOutcome::Kind::Learned: {
        const int k = ro.learn.step;
        const int at = offset + k;
        for (const auto& f : ro.learn.facts) {
          log_.learned.push_back({taskPlanIndex_, at, f, ro.learn.because});
          progress("tamp.learned", "learned " + f + " before step " + std::to_string(at + 1) +
                                       ": " + ro.learn.because);
        }
        stored.outcome = "learned " + joined(ro.learn.facts) + " at step " + std::to_string(at + 1);
        Node child;
        child.taskPlan = taskPlanIndex_;
        child.prefix = std::move(node.prefix);
        for (auto& a : ro.actions) child.prefix.push_back(std::move(a));
        child.states.assign(node.states.begin(), node.states.end() - 1);
        child.states.insert(child.states.end(), tp.states.begin(), tp.states.begin() + k + 1);
        child.worlds.assign(node.worlds.begin(), node.worlds.end() - 1);
        child.worlds.insert(child.worlds.end(), ro.worlds.begin(), ro.worlds.end());
        child.learned = node.learned;
        child.learnedAt = node.learnedAt;
        for (const auto& f : ro.learn.facts) {
          child.states.back().insert(f);
          child.learned.push_back(f);
          child.learnedAt[f] = at;
        }
        child.justLearned = ro.learn.facts;
        endBeforeApproach(child);
        child.why =
            "after learning " + joined(ro.learn.facts) + " at step " + std::to_string(at + 1);
        open.push_back(std::move(child));
        continue;
      }
      case RefineOutcome::Kind::Failed: {
        // No object explains it: try a task plan without that action from
        // here (ATAM's fallback; incomplete, since the action might be
        // refinable in another world), then earlier steps of the branch.
        stored.outcome = "failed: " + ro.reason;
        if (firstFailure.empty()) firstFailure = ro.reason;
        if (!ro.failedAction.empty() && !node.forbidden.count(ro.failedAction) &&
            static_cast<int>(node.forbidden.size()) < kMaxFallbackPlans) {
          Node again = node;
          again.forbidden.insert(ro.failedAction);
          again.taskPlan = taskPlanIndex_;
          again.justLearned.clear();
          again.why = "without " + ro.failedAction + ", which could not be refined";
          again.blamed = ro.blamed;
          open.push_back(std::move(again));
          stored.outcome += "; next task plan without " + ro.failedAction;
          pruned = true;
          continue;
        }
        if (backtrack("the suffix could not be refined", ro.blamed, true)) {
          stored.outcome += "; backtracking into the prefix";
          continue;
        }
        pruned = true;
        if (!open.empty()) continue;
        return finish(PlanStatus::Failed,
                      firstFailure + (reasoning_ ? "" : " (failure reasoning is off)"));
      }
      case RefineOutcome::Kind::Stopped: {
        stored.outcome = "stopped";
        const bool cancelled = stopped() == StopReason::Cancelled;
        return finish(cancelled ? PlanStatus::Cancelled : PlanStatus::TimeLimit,
                      (cancelled ? "cancelled; " : "time limit reached; ") + ro.reason);
      }
    }
  }
  if (open.empty() && !firstFailure.empty())
    return finish(PlanStatus::Failed,
                  firstFailure + (reasoning_ ? "" : " (failure reasoning is off)"));
  return finish(PlanStatus::Failed,
                "no refined plan after " + std::to_string(maxPlans) + " task plans (max_replans)");
}

}  // namespace detail

const char* toString(PlanStatus status) {
  switch (status) {
    case PlanStatus::Solved: return "solved";
    case PlanStatus::Unsolvable: return "unsolvable";
    case PlanStatus::TimeLimit: return "time-limit";
    case PlanStatus::Cancelled: return "cancelled";
    case PlanStatus::InputError: return "input-error";
    case PlanStatus::Failed: return "failed";
  }
  return "?";
}

std::string RefinedAction::text() const {
  std::string t = "(" + action;
  for (const auto& a : args) t += " " + a;
  return t + ")";
}

std::string RefinedPlan::symbolicPlan() const {
  std::string out;
  for (const RefinedAction& a : actions) out += a.text() + "\n";
  out += "; cost = " + std::to_string(actions.size()) + " (unit cost)\n";
  return out;
}

PlanResult plan(const project::LoadedProject& project, const PlanOptions& options) {
  if (!project.ok()) {
    PlanResult r;
    r.status = PlanStatus::InputError;
    r.reason = "the project has errors:\n" + project.diagnostics.formatAll();
    return r;
  }
  detail::Loop loop(project, options);
  return loop.run();
}

}  // namespace tasp::tamp

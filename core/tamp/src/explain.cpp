// Failure reasoning: why could an action not be refined, in object terms?
// (docs/tasp-plan.md, "The loop", item 3.)
//
// Candidates are the PDDL objects among the failed samples' contacts,
// except the skill's own target (the one `(blocks ?obstacle <target>)` is
// about); the robot's location argument, a door it stands at, is a
// candidate like any other. A candidate must fit the predicate's obstacle
// type and be removable: some action can delete the fact for it (a door
// can be closed, an item picked up), or learning it could only prune plans.
// An explanation is a smallest set of candidates whose removal makes one of
// the failed samples succeed: single objects first, then pairs, found by
// following each re-run's new contacts (a small hitting-set search with a
// budget). Every re-run is logged.
#include <algorithm>
#include <map>

#include "loop.hpp"
#include "tasp/skills/skill_class.hpp"

namespace tasp::tamp::detail {
namespace {

constexpr int kExplainSamples = 4;     // failed samples re-run per candidate set
constexpr int kExplainCandidates = 6;  // candidate obstacles considered per failure
constexpr int kPairReruns = 12;        // re-runs the pair search may spend

std::string attemptText(const skills::Attempt& a) {
  return "sample " + std::to_string(a.sample + 1) + ": " + skills::toString(a.check) + ": " +
         a.message;
}

}  // namespace

skills::RefineOutcome Loop::rerun(const GroundStep& step, const skills::SkillSpec& spec,
                                  const skills::RefineRequest& base,
                                  const scene::SceneState& before, int sample,
                                  const std::vector<std::string>& without, int globalStep) {
  skills::RefineRequest r = base;
  const scene::Scene& sc = *lp_.scene;
  for (const std::string& c : without) {
    if (auto ri = sc.findRobot(c))
      r.ignoredRobots.push_back(*ri);
    else if (auto oi = sc.findObject(c))
      r.ignoredObjects.push_back(*oi);
  }
  skills::RefineOutcome o = skills::refineSample(r, before, sample, budget_);
  log_.attempts.push_back(
      {taskPlanIndex_, globalStep, stepText(step), spec.name, o.attempt, true, without});
  return o;
}

std::optional<Loop::Learn> Loop::explain(const GroundStep& step, const skills::SkillSpec& spec,
                                         const skills::RefineRequest& base,
                                         const scene::SceneState& before,
                                         const std::vector<skills::Attempt>& failures,
                                         const AtomSet& abstract, int globalStep) {
  const double t0 = now();
  struct Done {
    double& acc;
    double t0;
    ~Done() { acc += now() - t0; }
  } done{log_.timings.explanation, t0};
  const scene::Scene& sc = *lp_.scene;
  const std::string target =
      skills::argument(base.args, skills::skillClassOf(spec).obstructionTarget(spec));
  if (target.empty()) return std::nullopt;
  const pddl::PredicateDecl* pred = nullptr;
  for (const auto& d : domain_.predicates)
    if (d.name.text == project_.obstructionPredicate) pred = &d;
  if (!pred || pred->params.size() != 2 || !objects_.fits(target, pred->params[1].types))
    return std::nullopt;

  auto factFor = [&](const std::string& c) {
    return "(" + project_.obstructionPredicate + " " + c + " " + target + ")";
  };
  // Whether an entity of a contact may be blamed.
  auto candidate = [&](const std::string& e) {
    if (e == target || !objects_.contains(e)) return false;  // walls are not in the vocabulary
    if (!objects_.fits(e, pred->params[0].types)) return false;
    const std::string fact = factFor(e);
    if (abstract.count(fact)) return false;  // already known: no progress from it
    // Learned before and undone since: the plan that removed the obstacle
    // put it back in the way (a placement sample), so the fix is in the
    // samples, not in the task plan; let backtracking find it.
    if (std::find(learnedAll_.begin(), learnedAll_.end(), fact) != learnedAll_.end()) return false;
    return obstruction_.removable(e);
  };
  auto candidatesOf = [&](const collision::CollisionReport& contacts) {
    std::vector<std::string> out;
    for (const std::string& e : skills::contactEntities(sc, robot_, contacts))
      if (candidate(e)) out.push_back(e);
    return out;
  };

  // Candidates, most frequent first; per candidate the failed samples whose
  // contacts name it (those are re-run first).
  std::map<std::string, int> count;
  std::map<std::string, std::vector<const skills::Attempt*>> named;
  std::vector<std::string> order;
  for (const skills::Attempt& a : failures)
    for (const std::string& e : candidatesOf(a.contacts)) {
      if (count[e]++ == 0) order.push_back(e);
      named[e].push_back(&a);
    }
  std::stable_sort(order.begin(), order.end(),
                   [&](const std::string& a, const std::string& b) { return count[a] > count[b]; });
  if (order.size() > kExplainCandidates) order.resize(kExplainCandidates);
  if (order.empty()) return std::nullopt;

  const std::string what =
      skillText(spec.name, step.args) +
      (failures.front().envelope.empty() ? "" : " toward " + failures.front().envelope);
  Learn learn;
  auto explained = [&](const std::vector<std::string>& set, const skills::Attempt& a) {
    std::string without;
    for (const auto& c : set) without += (without.empty() ? "'" : " and '") + c + "'";
    if (!learn.because.empty()) learn.because += "; ";
    learn.because += what + " fails (" + attemptText(a) + ") and succeeds without " + without;
    for (const auto& c : set)
      if (std::find(learn.facts.begin(), learn.facts.end(), factFor(c)) == learn.facts.end())
        learn.facts.push_back(factFor(c));
  };
  // The samples to re-run for a candidate: only those whose failure
  // collided with it, at most kExplainSamples. A sample that failed for
  // another reason (a motion planner out of time on a loaded machine) and
  // happens to succeed in the easier world without the candidate says
  // nothing about the candidate: learning from it gave facts the geometry
  // does not imply.
  // A failure that ended a search with a budget (a motion planner's time,
  // the IK's restarts) may be the budget's, not the geometry's: on a loaded
  // machine the same sample can succeed when merely run again, and then
  // also succeeds without any candidate, which proves nothing about it.
  // Such a failure is explained only when a control re-run of the sample,
  // with everything in place, fails again (logged like the other re-runs,
  // with nothing ignored). Checks of fixed geometry (a pose in collision)
  // give the same answer every time and need no control.
  std::map<int, bool> control;
  auto failsAgain = [&](const skills::Attempt& a) {
    if (a.check != skills::Check::NoPath && a.check != skills::Check::NoIk) return true;
    auto it = control.find(a.sample);
    if (it == control.end())
      it =
          control
              .emplace(a.sample, !rerun(step, spec, base, before, a.sample, {}, globalStep).success)
              .first;
    return it->second;
  };
  auto samplesFor = [&](const std::string& c) {
    std::vector<const skills::Attempt*> out = named[c];
    if (out.size() > kExplainSamples) out.resize(kExplainSamples);
    return out;
  };

  // Singles. Every candidate that explains a failure on its own is learned
  // (two doors that each block the board: both facts). A re-run that fails
  // on a new candidate seeds the pair search.
  std::vector<std::pair<std::vector<std::string>, const skills::Attempt*>> pairs;
  for (const std::string& c : order) {
    for (const skills::Attempt* a : samplesFor(c)) {
      if (stopped() != StopReason::None) return std::nullopt;
      const skills::RefineOutcome o = rerun(step, spec, base, before, a->sample, {c}, globalStep);
      if (o.success && failsAgain(*a)) {
        explained({c}, *a);
        break;
      }
      for (const std::string& d : candidatesOf(o.attempt.contacts))
        if (d != c) {
          std::vector<std::string> p{std::min(c, d), std::max(c, d)};
          if (std::none_of(pairs.begin(), pairs.end(), [&](const auto& x) { return x.first == p; }))
            pairs.push_back({p, a});
        }
    }
  }
  if (!learn.facts.empty()) return learn;

  // Pairs: two objects that block only together (neither alone explains
  // it). First the pairs the re-runs pointed at, then pairs of the most
  // frequent candidates.
  for (std::size_t i = 0; i < order.size(); ++i)
    for (std::size_t j = i + 1; j < order.size(); ++j) {
      std::vector<std::string> p{std::min(order[i], order[j]), std::max(order[i], order[j])};
      if (std::none_of(pairs.begin(), pairs.end(), [&](const auto& x) { return x.first == p; }))
        pairs.push_back({p, named[order[i]].front()});
    }
  int reruns = 0;
  for (const auto& [p, first] : pairs) {
    if (reruns >= kPairReruns) break;
    std::vector<const skills::Attempt*> samples{first};
    for (const skills::Attempt* a : samplesFor(p[0]))
      if (std::find(samples.begin(), samples.end(), a) == samples.end()) samples.push_back(a);
    if (samples.size() > 2) samples.resize(2);
    for (const skills::Attempt* a : samples) {
      if (reruns++ >= kPairReruns || stopped() != StopReason::None) break;
      if (rerun(step, spec, base, before, a->sample, p, globalStep).success && failsAgain(*a)) {
        explained(p, *a);
        return learn;
      }
    }
  }
  return std::nullopt;
}

}  // namespace tasp::tamp::detail

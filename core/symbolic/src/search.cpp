#include "tasp/symbolic/search.hpp"

#include <algorithm>
#include <chrono>
#include <limits>
#include <memory>
#include <new>
#include <queue>

#include "engine.hpp"
#include "novelty.hpp"
#include "tasp/symbolic/heuristics.hpp"
#include "tasp/symbolic/landmarks.hpp"
#include "tasp/symbolic/state.hpp"

namespace tasp::symbolic {

const char* toString(SearchStatus s) {
  switch (s) {
    case SearchStatus::Solved: return "solved";
    case SearchStatus::Unsolvable: return "unsolvable";
    case SearchStatus::TimeLimit: return "time limit";
    case SearchStatus::Cancelled: return "cancelled";
    case SearchStatus::MemoryLimit: return "memory limit";
  }
  return "?";
}

const std::vector<std::string>& plannerNames() {
  static const std::vector<std::string> names = {"gbfs",       "gbfs-lm",     "gbfs-ff",
                                                 "eager-gbfs", "bfws",        "astar",
                                                 "astar-hmax", "astar-blind", "anytime"};
  return names;
}

bool isKnownPlanner(const std::string& name) {
  const auto& n = plannerNames();
  return std::find(n.begin(), n.end(), name) != n.end();
}

namespace {

using detail::Engine;
using detail::kInfCost;
using detail::kNoOp;
using detail::kNoState;
using detail::Node;
using detail::SearchSpace;
using detail::Step;

// Membership marks for the preferred operators of the state being expanded:
// constant-time lookups on the per-successor path instead of linear scans.
class OpMarks {
 public:
  explicit OpMarks(std::size_t numOps) : marked_(numOps, 0) {}
  void set(const std::vector<OpId>& ops) {
    clear();
    for (OpId op : ops) mark(op);
  }
  // Marks `op`; false when it was marked already.
  bool mark(OpId op) {
    if (marked_[op]) return false;
    marked_[op] = 1;
    list_.push_back(op);
    return true;
  }
  [[nodiscard]] bool has(OpId op) const { return marked_[op] != 0; }
  void clear() {
    for (OpId op : list_) marked_[op] = 0;
    list_.clear();
  }

 private:
  std::vector<char> marked_;
  std::vector<OpId> list_;
};

// N open lists used in turn; the one picked least often (after boosts) goes
// next. Lazy search keeps one pair (all / preferred successors) per
// heuristic, as LAMA does, plus the novelty queue when it has one.
template <class Entry>
class AlternationQueue {
 public:
  explicit AlternationQueue(std::size_t n) : queues_(n), priority_(n, 0) {}
  void push(std::size_t q, const Entry& e) { queues_[q].push(e); }
  [[nodiscard]] bool empty() const {
    return std::all_of(queues_.begin(), queues_.end(), [](const auto& q) { return q.empty(); });
  }
  Entry pop() {
    std::size_t best = queues_.size();
    for (std::size_t q = 0; q < queues_.size(); ++q) {
      if (queues_[q].empty()) continue;
      if (best == queues_.size() || priority_[q] < priority_[best]) best = q;
    }
    ++priority_[best];
    Entry e = queues_[best].top();
    queues_[best].pop();
    return e;
  }
  void boost(std::size_t q, long amount) { priority_[q] -= amount; }

 private:
  std::vector<std::priority_queue<Entry, std::vector<Entry>, std::greater<>>> queues_;
  std::vector<long> priority_;
};

// Lazy greedy best-first: successors enter the queues with their parent's
// estimates and are evaluated only when popped. With a landmark-count
// heuristic it alternates FF and landmark queues (LAMA's first iteration);
// preferred operators of either heuristic go to both preferred queues,
// which get a boost whenever either heuristic reaches a new best value.
class LazyGbfs final : public Engine {
 public:
  LazyGbfs(const Task& task, Heuristic& h, const LandmarkCount* lm, std::optional<Cost> bound,
           bool noveltyQueue)
      : task_(task),
        h_(h),
        lm_(lm),
        succ_(task),
        space_(task),
        buffer_(task.numFacts()),
        bound_(bound),
        open_((lm ? 4 : 2) + (noveltyQueue ? 1 : 0)),
        noveltyQueue_(noveltyQueue ? std::optional<std::size_t>(lm ? 4 : 2) : std::nullopt),
        novelty_(task.numFacts(), /*pairs=*/false),
        childBuffer_(task.numFacts()),
        isPreferred_(task.ops.size()) {}

  Step step() override {
    if (!started_) return start();
    while (!open_.empty()) {
      const auto [key, order, parent, op] = open_.pop();
      (void)key;
      (void)order;
      const Cost g = space_.node(parent).g + task_.ops[op].cost;
      if (bound_ && g >= *bound_) continue;
      bool isNew = false;
      const StateId id = space_.successor(succ_, parent, op, buffer_, isNew);
      ++stats.generated;
      Node& n = space_.node(id);
      if (n.closed) continue;
      n.closed = true;
      n.g = g;
      n.parent = parent;
      n.op = op;
      return expand(id);
    }
    return Step::Exhausted;
  }
  [[nodiscard]] Cost bestH() const override { return bestH_; }

 private:
  using Entry = std::tuple<Cost, std::uint64_t, StateId, OpId>;

  Step start() {
    started_ = true;
    const StateId id = space_.insertInitial(task_);
    space_.node(id).closed = true;
    return expand(id);
  }

  // Landmarks accepted on the path to `id` (stored per expanded state).
  Word* accepted(StateId id) {
    const std::size_t w = lm_->words();
    if (acceptedSets_.size() < (static_cast<std::size_t>(id) + 1) * w) {
      acceptedSets_.resize((static_cast<std::size_t>(id) + 1) * w, 0);
    }
    return acceptedSets_.data() + static_cast<std::size_t>(id) * w;
  }

  Step expand(StateId id) {
    const StateView s = space_.registry.get(id);
    const Cost h = h_.evaluate(s, &preferred_);
    ++stats.evaluated;
    space_.node(id).h = h;
    if (h == kDeadEnd) {
      ++stats.deadEnds;
      return Step::Continue;
    }
    if (isGoal(task_, s)) {
      plan = space_.planTo(task_, id);
      return Step::Solved;
    }
    ++stats.expanded;
    succ_.applicable(s, applicable_);
    Cost hl = 0;
    if (lm_) {
      // A parent is registered before its children, so its id is smaller:
      // sizing the storage for `id` first keeps the parent's pointer valid.
      Word* mine = accepted(id);
      const StateId parent = space_.node(id).parent;
      lm_->accept(s, parent == kNoState ? nullptr : accepted(parent), mine);
      hl = lm_->value(s, mine);
      lm_->preferred(s, mine, applicable_, lmPreferred_);
    }
    isPreferred_.set(preferred_);
    for (OpId op : lmPreferred_) {
      if (isPreferred_.mark(op)) preferred_.push_back(op);
    }
    bool progress = false;
    if (h < bestH_) {
      bestH_ = h;
      progress = true;
    }
    if (lm_ && hl < bestLm_) {
      bestLm_ = hl;
      progress = true;
    }
    if (progress) {
      lastProgress_ = stats.expanded;
      open_.boost(1, 1000);
      if (lm_) open_.boost(3, 1000);
    }
    // Preferred successors first so ties favour them.
    for (OpId op : preferred_) {
      open_.push(0, Entry{h, counter_++, id, op});
      open_.push(1, Entry{h, counter_++, id, op});
      if (lm_) {
        open_.push(2, Entry{hl, counter_++, id, op});
        open_.push(3, Entry{hl, counter_++, id, op});
      }
    }
    if (noveltyQueue_) pushNovel(id, s, stats.expanded - lastProgress_ >= kStallExpansions);
    for (OpId op : applicable_) {
      if (isPreferred_.has(op)) continue;
      open_.push(0, Entry{h, counter_++, id, op});
      if (lm_) open_.push(2, Entry{hl, counter_++, id, op});
    }
    return Step::Continue;
  }

  // The novelty queue is fed once this many expansions passed without a new
  // best h or landmark count: while the heuristics make progress it would
  // only cost time (most IPC problems need fewer expansions in all).
  static constexpr std::uint64_t kStallExpansions = 1000;

  // The novelty queue: successors ordered by <novelty, #g> as in BFWS, so
  // the search keeps expanding states that make a new fact true for their
  // (#g, #r) partition while FF and the landmarks sit in a local minimum
  // (depot p04: FF stays at 29 for 700k expansions without it). Successors
  // are generated here to be measured, and evaluated only when popped, as
  // in every lazy queue. Novelty of pairs is not measured: this queue pops
  // at most one time in five and never ran out of novelty-1 entries: on the
  // eight hardest IPC problems pairs changed no expansion count and cost up
  // to 3.7 times the search time. Every expanded state gets its #r mark
  // (cheap) so that a stall can start anywhere.
  void pushNovel(StateId id, StateView s, bool stalled) {
    const std::int32_t goals = detail::goalsLeft(task_, s);
    const StateId parent = space_.node(id).parent;
    detail::PlanProgress::Mark m;
    if (parent == kNoState || goals < marks_[parent].goalsLeft) {
      h_.relaxedPlanFacts(planFacts_);
      m = progress_.anchor(goals, planFacts_);
    } else {
      m = progress_.inherit(s, goals, marks_[parent]);
    }
    if (marks_.size() <= id) marks_.resize(static_cast<std::size_t>(id) + 1);
    marks_[id] = m;
    if (!stalled) return;
    for (OpId op : applicable_) {
      succ_.apply(s, op, childBuffer_);
      const StateView c = childBuffer_.view();
      const std::int32_t cg = detail::goalsLeft(task_, c);
      const std::int32_t r = cg < goals ? 0 : progress_.count(c, m);
      const Cost key = novelty_.measure(c, cg, r) * (Cost{1} << 32) + cg;
      open_.push(*noveltyQueue_, Entry{key, counter_++, id, op});
    }
  }

  const Task& task_;
  Heuristic& h_;
  const LandmarkCount* lm_;
  SuccessorGenerator succ_;
  SearchSpace space_;
  StateBuffer buffer_;
  std::optional<Cost> bound_;
  AlternationQueue<Entry> open_;
  std::optional<std::size_t> noveltyQueue_;  // its index in open_
  detail::NoveltyTable novelty_;
  detail::PlanProgress progress_;
  std::vector<detail::PlanProgress::Mark> marks_;  // per expanded state
  std::vector<FactId> planFacts_;
  StateBuffer childBuffer_;
  std::vector<OpId> preferred_, lmPreferred_, applicable_;
  OpMarks isPreferred_;
  std::vector<Word> acceptedSets_;
  std::uint64_t counter_ = 0;
  std::uint64_t lastProgress_ = 0;  // expansions at the last new best h or landmark count
  Cost bestH_ = kInfCost;
  Cost bestLm_ = kInfCost;
  bool started_ = false;
};

// Eager best-first search with f = wG*g + wH*h: A* (1, 1), weighted A*
// (1, w), greedy (0, 1). Goal test at expansion, so A* returns optimal plans
// with an admissible heuristic; closed nodes are reopened when reached more
// cheaply (LM-cut is not consistent).
class EagerSearch final : public Engine {
 public:
  struct Config {
    Cost weightG = 1;
    Cost weightH = 1;
    bool usePreferred = false;
    bool goalTestAtGeneration = false;  // greedy only
    bool pruneWithH = false;            // bound on g + h (admissible h only)
  };
  EagerSearch(const Task& task, Heuristic& h, Config cfg, std::optional<Cost> bound)
      : task_(task),
        h_(h),
        cfg_(cfg),
        succ_(task),
        space_(task),
        buffer_(task.numFacts()),
        bound_(bound),
        open_(cfg.usePreferred ? 2 : 1),
        isPreferred_(task.ops.size()) {}

  Step step() override {
    if (!started_) return start();
    while (!open_.empty()) {
      const auto [f, hKey, order, id, g] = open_.pop();
      (void)f;
      (void)hKey;
      (void)order;
      Node& n = space_.node(id);
      if (g != n.g) continue;  // stale entry
      if (n.closed) continue;
      n.closed = true;
      const StateView s = space_.registry.get(id);
      if (isGoal(task_, s)) {
        plan = space_.planTo(task_, id);
        return Step::Solved;
      }
      ++stats.expanded;
      if (n.h < bestH_) {
        bestH_ = n.h;
        if (cfg_.usePreferred) open_.boost(1, 1000);
      }
      if (cfg_.usePreferred) {
        h_.evaluate(s, &preferred_);  // recompute for this state's preferred operators
        isPreferred_.set(preferred_);
      }
      succ_.applicable(s, applicable_);
      const Cost parentG = n.g;
      for (OpId op : applicable_) {
        const Cost ng = parentG + task_.ops[op].cost;
        if (bound_ && ng >= *bound_) continue;
        bool isNew = false;
        const StateId sid = space_.successor(succ_, id, op, buffer_, isNew);
        ++stats.generated;
        Node& m = space_.node(sid);
        if (isNew) {
          m.h = h_.evaluate(buffer_.view(), nullptr);
          ++stats.evaluated;
          if (m.h == kDeadEnd) ++stats.deadEnds;
        }
        if (m.h == kDeadEnd) continue;
        if (ng >= m.g) continue;
        if (cfg_.pruneWithH && bound_ && ng + m.h >= *bound_) continue;
        if (m.closed) {
          ++stats.reopened;
          m.closed = false;
        }
        m.g = ng;
        m.parent = id;
        m.op = op;
        if (cfg_.goalTestAtGeneration && isGoal(task_, buffer_.view())) {
          plan = space_.planTo(task_, sid);
          return Step::Solved;
        }
        push(sid, cfg_.usePreferred && isPreferred_.has(op));
      }
      return Step::Continue;
    }
    return Step::Exhausted;
  }
  [[nodiscard]] Cost bestH() const override { return bestH_; }

 private:
  using Entry = std::tuple<Cost, Cost, std::uint64_t, StateId, Cost>;

  void push(StateId id, bool preferred) {
    const Node& n = space_.node(id);
    const Cost f = cfg_.weightG * n.g + cfg_.weightH * n.h;
    open_.push(0, Entry{f, n.h, counter_++, id, n.g});
    if (preferred) open_.push(1, Entry{f, n.h, counter_++, id, n.g});
  }

  Step start() {
    started_ = true;
    const StateId id = space_.insertInitial(task_);
    Node& n = space_.node(id);
    n.h = h_.evaluate(space_.registry.get(id), nullptr);
    ++stats.evaluated;
    if (n.h == kDeadEnd) {
      ++stats.deadEnds;
      return Step::Exhausted;
    }
    push(id, false);
    return Step::Continue;
  }

  const Task& task_;
  Heuristic& h_;
  Config cfg_;
  SuccessorGenerator succ_;
  SearchSpace space_;
  StateBuffer buffer_;
  std::optional<Cost> bound_;
  AlternationQueue<Entry> open_;
  std::vector<OpId> preferred_, applicable_;
  OpMarks isPreferred_;
  std::uint64_t counter_ = 0;
  Cost bestH_ = kInfCost;
  bool started_ = false;
};

using Clock = std::chrono::steady_clock;

double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// Runs an engine to completion or to the budget; fills status and stats.
SearchStatus drive(Engine& engine, const SearchOptions& opt, const std::string& label,
                   SearchStats& total) {
  const auto t0 = Clock::now();
  auto lastReport = t0;
  SearchStatus status = SearchStatus::Unsolvable;
  std::uint64_t steps = 0;
  for (;;) {
    // The budget is polled before the first step too, so a run that starts
    // cancelled or out of time stops at once.
    if ((steps++ & 63) == 0) {
      const StopReason why = opt.budget.exhausted();
      if (why == StopReason::Cancelled) {
        status = SearchStatus::Cancelled;
        break;
      }
      if (why == StopReason::TimeLimit) {
        status = SearchStatus::TimeLimit;
        break;
      }
      if (opt.progress && since(lastReport) >= 1.0) {
        lastReport = Clock::now();
        const auto& st = engine.stats;
        report(opt.progress, {"search.progress",
                              label + ": expanded " + std::to_string(st.expanded) + ", best h " +
                                  std::to_string(engine.bestH()),
                              {{"expanded", static_cast<double>(st.expanded)},
                               {"generated", static_cast<double>(st.generated)},
                               {"best_h", static_cast<double>(engine.bestH())},
                               {"seconds", since(t0)}}});
      }
    }
    const Step r = engine.step();
    if (r == Step::Solved) {
      status = SearchStatus::Solved;
      break;
    }
    if (r == Step::Exhausted) {
      status = SearchStatus::Unsolvable;
      break;
    }
  }
  total.expanded += engine.stats.expanded;
  total.generated += engine.stats.generated;
  total.evaluated += engine.stats.evaluated;
  total.reopened += engine.stats.reopened;
  total.deadEnds += engine.stats.deadEnds;
  return status;
}

std::string optimalHeuristicName(const Task& task) {
  return task.hasConditionalEffects() ? "hmax" : "lmcut";
}

SearchResult runAnytime(const Task& task, const SearchOptions& opt) {
  SearchResult res;
  res.planner = "anytime";
  res.heuristic = "ff, " + optimalHeuristicName(task);
  auto found = [&](const Plan& p, const std::string& how) {
    if (res.plan && p.cost >= res.plan->cost) return;
    res.plan = p;
    report(opt.progress, {"search.plan-improved",
                          how + ": plan of cost " + std::to_string(p.cost) + ", " +
                              std::to_string(p.ops.size()) + " steps",
                          {{"cost", static_cast<double>(p.cost)}}});
    if (opt.onPlan) opt.onPlan(p);
  };
  auto stopped = [&](SearchStatus st) {
    res.status = res.plan ? SearchStatus::Solved : st;
    return res;
  };

  auto ffUnit = makeHeuristic("ff", task, CostType::Unit);
  auto ff = makeHeuristic("ff", task, CostType::PlusOne);
  const auto lm = std::make_unique<LandmarkCount>(task);
  {
    LazyGbfs gbfs(task, *ffUnit, lm.get(), opt.costBound, true);
    const SearchStatus st = drive(gbfs, opt, "anytime/gbfs", res.stats);
    if (st == SearchStatus::Solved) {
      found(*gbfs.plan, "gbfs");
    } else if (st == SearchStatus::Unsolvable) {
      res.status = SearchStatus::Unsolvable;
      res.provedOptimal = false;
      return res;
    } else {
      return stopped(st);
    }
  }
  for (Cost w : {5, 3, 2, 1}) {
    EagerSearch::Config cfg;
    cfg.weightG = 1;
    cfg.weightH = w;
    EagerSearch wa(task, *ff, cfg, res.plan->cost);
    const SearchStatus st = drive(wa, opt, "anytime/wa*" + std::to_string(w), res.stats);
    if (st == SearchStatus::Solved) {
      found(*wa.plan, "weighted A* w=" + std::to_string(w));
    } else if (st == SearchStatus::Unsolvable) {
      // Exhausted with only g-pruning: no cheaper plan exists.
      res.provedOptimal = true;
      res.status = SearchStatus::Solved;
      return res;
    } else {
      return stopped(st);
    }
  }
  auto admissible = makeHeuristic(optimalHeuristicName(task), task);
  EagerSearch::Config cfg;
  cfg.pruneWithH = true;
  EagerSearch astar(task, *admissible, cfg, res.plan->cost);
  const SearchStatus st = drive(astar, opt, "anytime/astar", res.stats);
  if (st == SearchStatus::Solved) found(*astar.plan, "A*");
  if (st != SearchStatus::Solved && st != SearchStatus::Unsolvable) return stopped(st);
  // A* found the cheapest plan, or proved none is cheaper than the best so far.
  res.provedOptimal = true;
  res.status = SearchStatus::Solved;
  return res;
}

SearchResult runSingle(const Task& task, const SearchOptions& opt) {
  SearchResult res;
  res.planner = opt.planner;
  std::unique_ptr<Heuristic> h;
  std::unique_ptr<Engine> engine;
  const std::string& p = opt.planner;
  // Greedy searches see every operator as cost 1, as LAMA's first iteration
  // does: on cost domains (elevators) that finds plans far more reliably,
  // and the anytime planner improves cost afterwards.
  std::unique_ptr<LandmarkCount> lm;
  if (p == "gbfs" || p == "gbfs-lm" || p == "gbfs-ff") {
    h = makeHeuristic("ff", task, CostType::Unit);
    if (p != "gbfs-ff") lm = std::make_unique<LandmarkCount>(task);
    engine = std::make_unique<LazyGbfs>(task, *h, lm.get(), opt.costBound, p == "gbfs");
  } else if (p == "bfws") {
    engine = detail::makeBfws(task, opt.costBound);
  } else if (p == "eager-gbfs") {
    h = makeHeuristic("ff", task, CostType::Unit);
    EagerSearch::Config cfg;
    cfg.weightG = 0;
    cfg.usePreferred = true;
    cfg.goalTestAtGeneration = true;
    engine = std::make_unique<EagerSearch>(task, *h, cfg, opt.costBound);
  } else {
    std::string hname = p == "astar"        ? optimalHeuristicName(task)
                        : p == "astar-hmax" ? "hmax"
                                            : "blind";
    h = makeHeuristic(hname, task);
    EagerSearch::Config cfg;
    cfg.pruneWithH = true;
    engine = std::make_unique<EagerSearch>(task, *h, cfg, opt.costBound);
  }
  res.heuristic = p == "bfws"   ? "novelty(#g,#r)"
                  : p == "gbfs" ? "ff+lmcount+novelty"
                                : h->name() + (lm ? "+lmcount" : "");
  res.status = drive(*engine, opt, p, res.stats);
  if (res.status == SearchStatus::Solved) {
    res.plan = engine->plan;
    res.provedOptimal = h && h->admissible() && p.rfind("astar", 0) == 0;
    if (opt.onPlan) opt.onPlan(*res.plan);
  }
  return res;
}

}  // namespace

SearchResult solve(const Task& task, const SearchOptions& options) {
  const auto t0 = Clock::now();
  SearchResult res;
  try {
    if (!isKnownPlanner(options.planner)) {
      // Callers check names with isKnownPlanner() (the CLI rejects them as a
      // usage error); an unknown name here proves nothing, so no plan.
      res.status = SearchStatus::Unsolvable;
      res.planner = options.planner;
      return res;
    }
    if (task.goalImpossible) {
      res.status = SearchStatus::Unsolvable;
      res.planner = options.planner;
    } else if (options.planner == "anytime") {
      res = runAnytime(task, options);
    } else {
      res = runSingle(task, options);
    }
  } catch (const std::bad_alloc&) {
    res = SearchResult{};
    res.planner = options.planner;
    res.status = SearchStatus::MemoryLimit;
  }
  res.stats.seconds = since(t0);
  return res;
}

}  // namespace tasp::symbolic

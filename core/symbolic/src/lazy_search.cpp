// Lazy greedy best-first search: successors enter the queues with their
// parent's estimates and are evaluated only when popped. With the landmark
// count it alternates FF and landmark queues (LAMA's first iteration);
// preferred operators of either heuristic go to both preferred queues,
// which get a boost whenever either heuristic reaches a new best value. A
// novelty queue (BFWS's <novelty, #g>) joins the alternation once both stall.
// Operators count 1 each for the heuristics, as in LAMA's first iteration:
// on cost domains (elevators) that finds plans far more reliably.

#include <tuple>

#include "engine.hpp"
#include "novelty.hpp"
#include "open_lists.hpp"
#include "tasp/symbolic/landmarks.hpp"

namespace tasp::symbolic::detail {

namespace {

class LazySearch final : public Engine {
 public:
  LazySearch(const Task& task, const LazyConfig& cfg)
      : task_(task),
        h_(makeHeuristic("ff", task, CostType::Unit)),
        lm_(cfg.landmarks ? std::make_unique<LandmarkCount>(task) : nullptr),
        succ_(task),
        space_(task),
        buffer_(task.numFacts()),
        bound_(cfg.bound),
        stallExpansions_(cfg.stallExpansions),
        tieBreakSeed_(cfg.tieBreakSeed),
        open_((lm_ ? 4 : 2) + (cfg.noveltyQueue ? 1 : 0)),
        noveltyQueue_(cfg.noveltyQueue ? std::optional<std::size_t>(lm_ ? 4 : 2) : std::nullopt),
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
      if (n.closed) {
        // Without a bound, a state is expanded once (LAMA's first
        // iteration). Under a bound a cheaper path reopens it: every plan
        // through it that fits the bound may need the cheaper prefix.
        if (!bound_ || g >= n.g) continue;
        ++stats.reopened;
      }
      n.closed = true;
      n.g = g;
      n.parent = parent;
      n.op = op;
      return expand(id);
    }
    return Step::Exhausted;
  }
  [[nodiscard]] Cost bestH() const override { return bestH_; }
  [[nodiscard]] std::string heuristic() const override {
    return std::string("ff") + (lm_ ? "+lmcount" : "") + (noveltyQueue_ ? "+novelty" : "");
  }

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
    const Cost h = h_->evaluate(s, &preferred_);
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
      // Size the storage for both ids first so neither pointer moves (a
      // reopened state's new parent may have been registered after it).
      const StateId parent = space_.node(id).parent;
      accepted(parent == kNoState ? id : std::max(id, parent));
      Word* mine = accepted(id);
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
      open_.push(0, Entry{h, order(), id, op});
      open_.push(1, Entry{h, order(), id, op});
      if (lm_) {
        open_.push(2, Entry{hl, order(), id, op});
        open_.push(3, Entry{hl, order(), id, op});
      }
    }
    if (noveltyQueue_) pushNovel(id, s, stats.expanded - lastProgress_ >= stallExpansions_);
    for (OpId op : applicable_) {
      if (isPreferred_.has(op)) continue;
      open_.push(0, Entry{h, order(), id, op});
      if (lm_) open_.push(2, Entry{hl, order(), id, op});
    }
    return Step::Continue;
  }

  // The order of an entry among equal keys: first in, first out, or an
  // order drawn from the tie-break seed (splitmix64 of the counter).
  std::uint64_t order() {
    const std::uint64_t c = counter_++;
    if (tieBreakSeed_ == 0) return c;
    std::uint64_t z = c + tieBreakSeed_ * 0x9e3779b97f4a7c15ULL;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }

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
    const std::int32_t goals = goalsLeft(task_, s);
    const StateId parent = space_.node(id).parent;
    PlanProgress::Mark m;
    if (parent == kNoState || goals < marks_[parent].goalsLeft) {
      h_->relaxedPlanFacts(planFacts_);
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
      const std::int32_t cg = goalsLeft(task_, c);
      const std::int32_t r = cg < goals ? 0 : progress_.count(c, m);
      const Cost key = novelty_.measure(c, cg, r) * (Cost{1} << 32) + cg;
      open_.push(*noveltyQueue_, Entry{key, order(), id, op});
    }
  }

  const Task& task_;
  std::unique_ptr<Heuristic> h_;
  std::unique_ptr<LandmarkCount> lm_;
  SuccessorGenerator succ_;
  SearchSpace space_;
  StateBuffer buffer_;
  std::optional<Cost> bound_;
  // The novelty queue is fed once this many expansions passed without a new
  // best h or landmark count: while the heuristics make progress it would
  // only cost time (most IPC problems need fewer expansions in all).
  std::uint64_t stallExpansions_;
  std::uint64_t tieBreakSeed_;
  AlternationQueue<Entry> open_;
  std::optional<std::size_t> noveltyQueue_;  // its index in open_
  NoveltyTable novelty_;
  PlanProgress progress_;
  std::vector<PlanProgress::Mark> marks_;  // per expanded state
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

}  // namespace

std::unique_ptr<Engine> makeLazySearch(const Task& task, const LazyConfig& cfg) {
  return std::make_unique<LazySearch>(task, cfg);
}

}  // namespace tasp::symbolic::detail

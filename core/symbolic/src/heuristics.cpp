#include "tasp/symbolic/heuristics.hpp"

#include <algorithm>
#include <bit>
#include <limits>
#include <queue>

namespace tasp::symbolic {

namespace {

constexpr Cost kInf = std::numeric_limits<Cost>::max() / 4;

Cost transformCost(Cost c, CostType t) {
  switch (t) {
    case CostType::Normal: return c;
    case CostType::Unit: return 1;
    case CostType::PlusOne: return c + 1;
  }
  return c;
}

template <class F>
void forEachTrueFact(StateView s, F&& f) {
  const Word* w = s.words();
  for (std::size_t i = 0; i < s.numWords(); ++i) {
    Word bits = w[i];
    while (bits) {
      f(static_cast<FactId>(i * 64 + static_cast<std::size_t>(std::countr_zero(bits))));
      bits &= bits - 1;
    }
  }
}

// The delete relaxation as a flat array of relaxed operators: one per
// operator (its unconditional adds) and one per conditional effect. The last
// relaxed operator is the goal operator, achieving the artificial goal fact.
struct Relaxation {
  struct ROp {
    std::uint32_t preBegin, preCount, effBegin, effCount;
    Cost cost;
    OpId op;
  };

  Relaxation(const Task& task, CostType costType) {
    numFacts = static_cast<FactId>(task.numFacts());
    initFact = numFacts;
    goalFact = numFacts + 1;
    const FactId total = numFacts + 2;
    preOf.resize(total);
    achievers.resize(total);
    std::vector<FactId> pre;
    auto addROp = [&](const std::vector<FactId>& p, const std::vector<FactId>& eff, Cost c,
                      OpId op) {
      if (eff.empty()) return;
      pre = p;
      std::sort(pre.begin(), pre.end());
      pre.erase(std::unique(pre.begin(), pre.end()), pre.end());
      ROp r{static_cast<std::uint32_t>(preData.size()),
            static_cast<std::uint32_t>(pre.size()),
            static_cast<std::uint32_t>(effData.size()),
            static_cast<std::uint32_t>(eff.size()),
            c,
            op};
      const auto id = static_cast<std::uint32_t>(rops.size());
      for (FactId f : pre) {
        preData.push_back(f);
        preOf[f].push_back(id);
      }
      for (FactId f : eff) {
        effData.push_back(f);
        achievers[f].push_back(id);
      }
      if (pre.empty()) emptyPre.push_back(id);
      rops.push_back(r);
    };
    std::vector<FactId> both;
    for (OpId o = 0; o < task.ops.size(); ++o) {
      const Operator& op = task.ops[o];
      const Cost c = transformCost(op.cost, costType);
      addROp(op.prePos, op.add, c, o);
      for (const auto& ce : op.conditional) {
        both = op.prePos;
        both.insert(both.end(), ce.condPos.begin(), ce.condPos.end());
        addROp(both, ce.add, c, o);
      }
    }
    goalROp = static_cast<std::uint32_t>(rops.size());
    addROp(task.goalPos, {goalFact}, 0, std::numeric_limits<OpId>::max());
    goalCount = rops[goalROp].preCount;
    baseCost.resize(rops.size());
    for (std::size_t i = 0; i < rops.size(); ++i) baseCost[i] = rops[i].cost;
  }

  [[nodiscard]] const FactId* preBegin(std::uint32_t r) const {
    return preData.data() + rops[r].preBegin;
  }
  [[nodiscard]] const FactId* preEnd(std::uint32_t r) const {
    return preBegin(r) + rops[r].preCount;
  }
  [[nodiscard]] const FactId* effBegin(std::uint32_t r) const {
    return effData.data() + rops[r].effBegin;
  }
  [[nodiscard]] const FactId* effEnd(std::uint32_t r) const {
    return effBegin(r) + rops[r].effCount;
  }

  FactId numFacts = 0, initFact = 0, goalFact = 0;
  std::uint32_t goalROp = 0, goalCount = 0;
  std::vector<ROp> rops;
  std::vector<FactId> preData, effData;
  std::vector<std::vector<std::uint32_t>> preOf, achievers;
  std::vector<std::uint32_t> emptyPre;
  std::vector<Cost> baseCost;
};

// Generalised Dijkstra over the relaxation: h^add (sum) or h^max (max).
class Exploration {
 public:
  explicit Exploration(const Relaxation& r)
      : r_(r),
        factCost(r.numFacts + 2),
        supporter(r.numFacts + 2),
        unsat(r.rops.size()),
        acc(r.rops.size()),
        pcf(r.rops.size()) {}

  // Costs per relaxed operator in `ropCost`. With `stopAtGoal`, ends once the
  // goal fact is settled (enough for h^add/FF; LM-cut needs everything).
  void run(StateView s, const std::vector<Cost>& ropCost, bool useMax, bool stopAtGoal) {
    std::fill(factCost.begin(), factCost.end(), kInf);
    for (std::size_t i = 0; i < r_.rops.size(); ++i) {
      unsat[i] = r_.rops[i].preCount;
      acc[i] = 0;
    }
    heap_ = {};
    auto settle = [&](FactId f, Cost c, std::uint32_t sup) {
      if (c < factCost[f]) {
        factCost[f] = c;
        supporter[f] = sup;
        heap_.push({c, f});
      }
    };
    constexpr auto kNone = std::numeric_limits<std::uint32_t>::max();
    settle(r_.initFact, 0, kNone);
    forEachTrueFact(s, [&](FactId f) { settle(f, 0, kNone); });
    auto fire = [&](std::uint32_t r) {
      const Cost v = acc[r] + ropCost[r];
      for (const FactId* e = r_.effBegin(r); e != r_.effEnd(r); ++e) settle(*e, v, r);
    };
    for (std::uint32_t r : r_.emptyPre) {
      pcf[r] = r_.initFact;
      fire(r);
    }
    while (!heap_.empty()) {
      const auto [c, f] = heap_.top();
      heap_.pop();
      if (c > factCost[f]) continue;
      if (f == r_.goalFact && stopAtGoal) break;
      for (std::uint32_t r : r_.preOf[f]) {
        acc[r] = useMax ? std::max(acc[r], c) : acc[r] + c;
        if (--unsat[r] == 0) {
          // Facts leave the heap in cost order, so the last precondition
          // settled is a most expensive one: h^max's choice for LM-cut.
          pcf[r] = f;
          fire(r);
        }
      }
    }
  }

  // After the costs of `changed` relaxed operators went down, lowers h^max
  // values to the new fixpoint. Values only decrease, so the old ones are
  // upper bounds and a decrease-only Dijkstra from the changed operators
  // reaches the same result as a full run, touching far less.
  void decreaseMax(const std::vector<std::uint32_t>& changed, const std::vector<Cost>& ropCost) {
    heap_ = {};
    auto lower = [&](std::uint32_t r) {
      const Cost v = acc[r] + ropCost[r];
      for (const FactId* e = r_.effBegin(r); e != r_.effEnd(r); ++e) {
        if (v < factCost[*e]) {
          factCost[*e] = v;
          supporter[*e] = r;
          heap_.push({v, *e});
        }
      }
    };
    for (std::uint32_t r : changed) {
      if (unsat[r] == 0) lower(r);
    }
    while (!heap_.empty()) {
      const auto [c, f] = heap_.top();
      heap_.pop();
      if (c > factCost[f]) continue;
      for (std::uint32_t r : r_.preOf[f]) {
        if (unsat[r] != 0 || acc[r] <= c) continue;
        // f got cheaper: r's most expensive precondition may be another
        // one now (at the same cost), or r itself gets cheaper.
        Cost m = -1;
        FactId arg = f;
        for (const FactId* p = r_.preBegin(r); p != r_.preEnd(r); ++p) {
          if (factCost[*p] > m) {
            m = factCost[*p];
            arg = *p;
          }
        }
        pcf[r] = arg;
        if (m < acc[r]) {
          acc[r] = m;
          lower(r);
        }
      }
    }
  }

  const Relaxation& r_;
  std::vector<Cost> factCost;
  std::vector<std::uint32_t> supporter;
  std::vector<std::uint32_t> unsat;
  std::vector<Cost> acc;
  // Per relaxed operator with all preconditions reached (h^max runs): a
  // precondition of maximal cost (the initial fact for operators without
  // any), kept up to date by decreaseMax.
  std::vector<FactId> pcf;

 private:
  using Entry = std::pair<Cost, FactId>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> heap_;
};

class BlindHeuristic final : public Heuristic {
 public:
  explicit BlindHeuristic(const Task& task) : task_(task) {
    minCost_ = task.ops.empty() ? 0 : kInf;
    for (const auto& op : task.ops) minCost_ = std::min(minCost_, op.cost);
  }
  Cost evaluate(StateView s, std::vector<OpId>* preferred) override {
    if (preferred) preferred->clear();
    return isGoal(task_, s) ? 0 : minCost_;
  }
  [[nodiscard]] bool admissible() const override { return true; }
  [[nodiscard]] std::string name() const override { return "blind"; }

 private:
  const Task& task_;
  Cost minCost_;
};

// h^add, h^max and FF share one exploration.
class RelaxedHeuristic final : public Heuristic {
 public:
  enum class Kind { Max, Add, FF };
  RelaxedHeuristic(const Task& task, CostType costType, Kind kind)
      : task_(task),
        relax_(task, costType),
        explore_(relax_),
        kind_(kind),
        opMarked_(task.ops.size(), 0),
        factSeen_(relax_.numFacts + 2, 0) {}

  Cost evaluate(StateView s, std::vector<OpId>* preferred) override {
    if (preferred) preferred->clear();
    explore_.run(s, relax_.baseCost, kind_ == Kind::Max, true);
    touchedFacts_.clear();
    const Cost g = explore_.factCost[relax_.goalFact];
    if (g >= kInf) return kDeadEnd;
    if (kind_ != Kind::FF) return g;
    return extractRelaxedPlan(s, preferred);
  }
  [[nodiscard]] bool admissible() const override { return kind_ == Kind::Max; }
  [[nodiscard]] std::string name() const override {
    return kind_ == Kind::Max ? "hmax" : kind_ == Kind::Add ? "hadd" : "ff";
  }
  void relaxedPlanFacts(std::vector<FactId>& out) const override {
    out.clear();
    if (kind_ != Kind::FF) return;
    for (FactId f : touchedFacts_) {
      if (f < relax_.numFacts && explore_.factCost[f] > 0) out.push_back(f);
    }
  }

 private:
  Cost extractRelaxedPlan(StateView s, std::vector<OpId>* preferred) {
    Cost h = 0;
    stack_.clear();
    stack_.push_back(relax_.goalFact);
    touchedFacts_.clear();
    touchedOps_.clear();
    while (!stack_.empty()) {
      const FactId f = stack_.back();
      stack_.pop_back();
      if (factSeen_[f]) continue;
      factSeen_[f] = 1;
      touchedFacts_.push_back(f);
      if (explore_.factCost[f] == 0) continue;
      const std::uint32_t r = explore_.supporter[f];
      const OpId op = relax_.rops[r].op;
      if (r != relax_.goalROp && !opMarked_[op]) {
        opMarked_[op] = 1;
        touchedOps_.push_back(op);
        h += relax_.rops[r].cost;
      }
      for (const FactId* p = relax_.preBegin(r); p != relax_.preEnd(r); ++p) {
        if (!factSeen_[*p]) stack_.push_back(*p);
      }
    }
    for (FactId f : touchedFacts_) factSeen_[f] = 0;
    for (OpId op : touchedOps_) {
      opMarked_[op] = 0;
      if (preferred && isApplicable(task_, s, op)) preferred->push_back(op);
    }
    return h;
  }

  const Task& task_;
  Relaxation relax_;
  Exploration explore_;
  Kind kind_;
  std::vector<char> opMarked_;
  std::vector<char> factSeen_;
  std::vector<FactId> stack_, touchedFacts_;
  std::vector<OpId> touchedOps_;
};

// LM-cut (Helmert & Domshlak 2009): repeatedly find a cut of the
// justification graph between the state and the goal, add its cheapest
// operator cost and charge that cost to every operator of the cut.
class LmCutHeuristic final : public Heuristic {
 public:
  explicit LmCutHeuristic(const Task& task)
      : relax_(task, CostType::Normal),
        explore_(relax_),
        cost_(relax_.rops.size()),
        zone_(relax_.numFacts + 2),
        reached_(relax_.numFacts + 2),
        inCut_(relax_.rops.size(), 0) {}

  Cost evaluate(StateView s, std::vector<OpId>* preferred) override {
    if (preferred) preferred->clear();
    cost_ = relax_.baseCost;
    explore_.run(s, cost_, true, false);
    if (explore_.factCost[relax_.goalFact] >= kInf) return kDeadEnd;
    Cost h = 0;
    while (explore_.factCost[relax_.goalFact] > 0) {
      // Precondition choice function: the exploration keeps, per reached
      // operator, a most expensive precondition (explore_.pcf), updated
      // incrementally after every cut instead of recomputed for all.
      const auto& pcf = explore_.pcf;
      // Goal zone: facts with a zero-cost path to the goal.
      std::fill(zone_.begin(), zone_.end(), 0);
      queue_.clear();
      zone_[relax_.goalFact] = 1;
      queue_.push_back(relax_.goalFact);
      while (!queue_.empty()) {
        const FactId f = queue_.back();
        queue_.pop_back();
        for (std::uint32_t r : relax_.achievers[f]) {
          if (explore_.unsat[r] != 0 || cost_[r] != 0) continue;
          const FactId p = pcf[r];
          if (!zone_[p]) {
            zone_[p] = 1;
            queue_.push_back(p);
          }
        }
      }
      // Forward from the state without entering the zone; operators
      // crossing into it form the cut.
      std::fill(reached_.begin(), reached_.end(), 0);
      queue_.clear();
      cut_.clear();
      auto reach = [&](FactId f) {
        if (!reached_[f] && !zone_[f]) {
          reached_[f] = 1;
          queue_.push_back(f);
        }
      };
      reach(relax_.initFact);
      forEachTrueFact(s, reach);
      while (!queue_.empty()) {
        const FactId f = queue_.back();
        queue_.pop_back();
        // Operators whose choice is f: those without preconditions for the
        // initial fact, else those among f's consumers that chose it.
        const auto& candidates = f == relax_.initFact ? relax_.emptyPre : relax_.preOf[f];
        for (std::uint32_t r : candidates) {
          if (explore_.unsat[r] != 0 || pcf[r] != f) continue;
          bool crosses = false;
          for (const FactId* e = relax_.effBegin(r); e != relax_.effEnd(r); ++e) {
            if (zone_[*e]) {
              crosses = true;
            } else {
              reach(*e);
            }
          }
          if (crosses && !inCut_[r]) {
            inCut_[r] = 1;
            cut_.push_back(r);
          }
        }
      }
      if (cut_.empty()) break;  // cannot happen for a reachable goal; guards a loop
      Cost m = kInf;
      for (std::uint32_t r : cut_) m = std::min(m, cost_[r]);
      for (std::uint32_t r : cut_) {
        cost_[r] -= m;
        inCut_[r] = 0;
      }
      h += m;
      explore_.decreaseMax(cut_, cost_);
    }
    return h;
  }
  [[nodiscard]] bool admissible() const override { return true; }
  [[nodiscard]] std::string name() const override { return "lmcut"; }

 private:
  Relaxation relax_;
  Exploration explore_;
  std::vector<Cost> cost_;
  std::vector<char> zone_, reached_, inCut_;
  std::vector<FactId> queue_;
  std::vector<std::uint32_t> cut_;
};

}  // namespace

std::unique_ptr<Heuristic> makeHeuristic(const std::string& name, const Task& task,
                                         CostType costType) {
  using K = RelaxedHeuristic::Kind;
  if (name == "blind") return std::make_unique<BlindHeuristic>(task);
  if (name == "hmax") return std::make_unique<RelaxedHeuristic>(task, costType, K::Max);
  if (name == "hadd") return std::make_unique<RelaxedHeuristic>(task, costType, K::Add);
  if (name == "ff") return std::make_unique<RelaxedHeuristic>(task, costType, K::FF);
  if (name == "lmcut") {
    if (task.hasConditionalEffects()) return nullptr;
    return std::make_unique<LmCutHeuristic>(task);
  }
  return nullptr;
}

}  // namespace tasp::symbolic

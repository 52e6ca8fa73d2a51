#pragma once
// Internal to core/symbolic: what every search engine shares. An engine is
// a step() loop over a state registry; search.cpp drives it against the
// budget and turns its outcome into a SearchResult. Each planner of the
// registry (planner_registry.cpp) is a factory of one engine; composite
// planners (anytime, portfolio) are engines that step engines of their own.
//
// Under a cost bound every engine here but enforced hill-climbing is
// complete for the bound: a state
// reached again on a cheaper path is reopened (expanded again), so running
// out of states proves that no plan cheaper than the bound exists. Without
// reopening, a state first reached by a long path would hide every plan
// through it that only the short path keeps under the bound.

#include <algorithm>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tasp/symbolic/heuristics.hpp"
#include "tasp/symbolic/search.hpp"
#include "tasp/symbolic/state.hpp"

namespace tasp::symbolic::detail {

constexpr Cost kInfCost = std::numeric_limits<Cost>::max() / 4;
constexpr StateId kNoState = std::numeric_limits<StateId>::max();
constexpr OpId kNoOp = std::numeric_limits<OpId>::max();

enum class Step { Continue, Solved, Exhausted };

struct Node {
  Cost g = kInfCost;
  Cost h = -2;  // -2: not evaluated yet
  StateId parent = kNoState;
  OpId op = kNoOp;
  bool closed = false;
};

// State registry plus per-state bookkeeping shared by the engines.
class SearchSpace {
 public:
  explicit SearchSpace(const Task& task) : registry(task.numFacts()) {}
  Node& node(StateId id) {
    if (id >= nodes.size()) nodes.resize(static_cast<std::size_t>(id) + 1);
    return nodes[id];
  }
  // Registers the initial state with g = 0 and returns its id.
  StateId insertInitial(const Task& task) {
    StateBuffer init(task.numFacts());
    for (FactId f : task.init) init.set(f);
    bool isNew = false;
    const StateId id = registry.insert(init.view(), isNew);
    node(id).g = 0;
    return id;
  }
  // Applies `op` to state `parent`, writing the result into `out`, and
  // registers it; `isNew` says whether it had not been seen before.
  StateId successor(const SuccessorGenerator& succ, StateId parent, OpId op, StateBuffer& out,
                    bool& isNew) {
    succ.apply(registry.get(parent), op, out);
    isNew = false;
    return registry.insert(out.view(), isNew);
  }
  Plan planTo(const Task& task, StateId goal) {
    Plan p;
    for (StateId s = goal; nodes[s].parent != kNoState; s = nodes[s].parent) {
      p.ops.push_back(nodes[s].op);
    }
    std::reverse(p.ops.begin(), p.ops.end());
    p.cost = planCost(task, p.ops);
    return p;
  }
  StateRegistry registry;
  std::vector<Node> nodes;
};

class Engine {
 public:
  virtual ~Engine() = default;
  virtual Step step() = 0;
  [[nodiscard]] virtual Cost bestH() const = 0;
  // What guides the search, as SearchResult::heuristic shows it.
  [[nodiscard]] virtual std::string heuristic() const = 0;
  // Counters so far; composite engines add their parts'.
  [[nodiscard]] virtual SearchStats statistics() const { return stats; }
  std::optional<Plan> plan;    // the plan found (anytime: the best so far)
  bool provedOptimal = false;  // `plan` is a cheapest one
  SearchStats stats;
};

void addStats(SearchStats& total, const SearchStats& part);

// ---- The engines, one per file -------------------------------------------

// Lazy greedy best-first search (lazy_search.cpp).
struct LazyConfig {
  bool landmarks = true;     // alternate FF with the landmark count (LAMA)
  bool noveltyQueue = true;  // BFWS novelty queue once FF and landmarks stall
  // Expansions without a new best FF value or landmark count before the
  // novelty queue is fed (chosen on the IPC set for `gbfs`).
  std::uint64_t stallExpansions = 1000;
  // Nonzero: ties between equal keys are broken in an order drawn from this
  // seed instead of first-in first-out (restarts differ by their seed).
  std::uint64_t tieBreakSeed = 0;
  std::optional<Cost> bound;
};
std::unique_ptr<Engine> makeLazySearch(const Task& task, const LazyConfig& cfg);

// Eager best-first search on f = wG*g + wH*h (eager_search.cpp): A*,
// weighted A*, eager greedy search.
struct EagerConfig {
  Cost weightG = 1;
  Cost weightH = 1;
  bool usePreferred = false;
  bool goalTestAtGeneration = false;  // greedy only
  bool pruneWithH = false;            // bound on g + h (admissible h only)
  std::optional<Cost> bound;
};
std::unique_ptr<Engine> makeEagerSearch(const Task& task, std::unique_ptr<Heuristic> h,
                                        const EagerConfig& cfg);

// Best-first width search (bfws.cpp).
std::unique_ptr<Engine> makeBfws(const Task& task, std::optional<Cost> bound);

// Complete engines stepped in turn, `slice` steps each (portfolio.cpp).
struct PortfolioPart {
  std::function<std::unique_ptr<Engine>(const Task& task, std::optional<Cost> bound)> make;
  std::uint64_t slice = 1;
  std::string label;  // in SearchResult::heuristic
};
struct PortfolioConfig {
  std::vector<PortfolioPart> parts;
};
std::unique_ptr<Engine> makePortfolio(const Task& task, const PortfolioConfig& cfg,
                                      std::optional<Cost> bound);
// The parts of the registered default `portfolio` (planner_registry.cpp).
PortfolioConfig defaultPortfolio();

// Enforced hill-climbing (ehc.cpp): incomplete.
std::unique_ptr<Engine> makeEhc(const Task& task, std::optional<Cost> bound);

// The anytime planner (anytime.cpp).
std::unique_ptr<Engine> makeAnytime(const Task& task, const SearchOptions& options);

// The engine of the registered planner `name` (planner_registry.cpp), or
// nullptr for an unknown name.
std::unique_ptr<Engine> makePlanner(const std::string& name, const Task& task,
                                    const SearchOptions& options);

// The admissible heuristic A* uses on `task`: LM-cut, or h^max where LM-cut
// does not apply (conditional effects).
std::string optimalHeuristicName(const Task& task);

}  // namespace tasp::symbolic::detail

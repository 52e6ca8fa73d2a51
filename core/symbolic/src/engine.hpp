#pragma once
// Internal to core/symbolic: what every search engine shares. An engine is
// a step() loop over a state registry; search.cpp drives it against the
// budget and turns its outcome into a SearchResult.

#include <algorithm>
#include <limits>
#include <memory>
#include <optional>
#include <vector>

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
  std::optional<Plan> plan;
  SearchStats stats;
};

// Best-first width search (bfws.cpp).
std::unique_ptr<Engine> makeBfws(const Task& task, std::optional<Cost> bound);

}  // namespace tasp::symbolic::detail

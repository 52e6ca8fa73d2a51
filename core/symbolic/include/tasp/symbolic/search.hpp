#pragma once
// core/symbolic searches behind one entry point, `solve`.
//
// Planners (by name, see plannerNames()):
//   gbfs        lazy greedy best-first alternating FF and landmark-count queues,
//               preferred operators in boosted queues (LAMA's first iteration
//               without its cost handling), plus a novelty queue that orders
//               successors by BFWS novelty so local minima of FF and the
//               landmarks are left (the satisficing default)
//   gbfs-lm     the same without the novelty queue (LAMA's first iteration)
//   gbfs-ff     FF alone, preferred operators, no landmarks, no novelty
//   eager-gbfs  eager greedy best-first, FF, preferred operators
//   bfws        best-first width search BFWS(f5): novelty over (#g, #r)
//               partitions, FF's relaxed plan only at states that reduce #g
//   astar       A* with LM-cut (optimal); h^max on tasks with conditional effects
//   astar-hmax  A* with h^max (optimal)
//   astar-blind A* without a heuristic (optimal)
//   anytime     gbfs, then restarting weighted A* (w = 5, 3, 2, 1) with FF, each
//               bounded by the best cost so far, then A*/LM-cut to prove
//               optimality; reports every better plan through `onPlan`
// Every search is a step() loop that polls the budget between steps and
// reports progress; outcomes are values, never exceptions.

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "tasp/common/budget.hpp"
#include "tasp/common/progress.hpp"
#include "tasp/symbolic/task.hpp"

namespace tasp::symbolic {

enum class SearchStatus {
  Solved,       // plan found
  Unsolvable,   // search space exhausted (or goal unreachable): proved
  TimeLimit,    // budget deadline hit before a plan (or, for anytime, a proof)
  Cancelled,    // stop requested
  MemoryLimit,  // allocation failed
};

const char* toString(SearchStatus s);

struct SearchStats {
  std::uint64_t expanded = 0;
  std::uint64_t generated = 0;
  std::uint64_t evaluated = 0;
  std::uint64_t reopened = 0;
  std::uint64_t deadEnds = 0;
  std::size_t registeredStates = 0;
  double seconds = 0;
};

struct SearchResult {
  SearchStatus status = SearchStatus::Unsolvable;
  std::optional<Plan> plan;  // present when a plan was found (also on a limit, for anytime)
  bool provedOptimal = false;
  SearchStats stats;
  std::string planner;
  std::string heuristic;
};

struct SearchOptions {
  std::string planner = "gbfs";
  Budget budget;
  ProgressSink progress;
  // Called for every plan found that is cheaper than the one before.
  std::function<void(const Plan&)> onPlan;
  // Prune nodes whose g reaches this bound (used by anytime search).
  std::optional<Cost> costBound;
};

const std::vector<std::string>& plannerNames();
bool isKnownPlanner(const std::string& name);

SearchResult solve(const Task& task, const SearchOptions& options);

}  // namespace tasp::symbolic

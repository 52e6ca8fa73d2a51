#pragma once
// core/symbolic: the grounded planning task and everything that searches it.
//
// A Task is index-based: facts are dense ids (0..numFacts-1) of ground atoms
// that can change; static facts were folded away by core/grounding. An
// operator has positive and negative preconditions, unconditional add/delete
// lists and conditional effects. States are bit sets over facts (state.hpp).
// Heuristics (heuristics.hpp) and searches (search.hpp) take a Task by const
// reference and never modify it, so one Task can serve several searches.

#include <cstdint>
#include <string>
#include <vector>

namespace tasp::symbolic {

using FactId = std::uint32_t;
using OpId = std::uint32_t;
using Cost = std::int64_t;

struct ConditionalEffect {
  std::vector<FactId> condPos;
  std::vector<FactId> condNeg;
  std::vector<FactId> add;
  std::vector<FactId> del;
};

struct Operator {
  std::string name;  // "(pick-up a)", as printed in a plan
  std::vector<FactId> prePos;
  std::vector<FactId> preNeg;
  std::vector<FactId> add;  // unconditional
  std::vector<FactId> del;  // unconditional
  std::vector<ConditionalEffect> conditional;
  Cost cost = 1;
  // Compiled helper (e.g. the goal of a disjunctive goal): not printed in plans.
  bool artificial = false;
};

struct Task {
  std::vector<std::string> factNames;  // "(on a b)"
  std::vector<FactId> init;            // facts true initially
  std::vector<FactId> goalPos;
  std::vector<FactId> goalNeg;
  std::vector<Operator> ops;
  bool unitCost = true;  // no action costs in the domain
  // The grounder proved the goal unreachable (e.g. it simplified to false).
  bool goalImpossible = false;

  [[nodiscard]] std::size_t numFacts() const { return factNames.size(); }
  [[nodiscard]] bool hasConditionalEffects() const;
  [[nodiscard]] bool hasNegativeConditions() const;
};

// A plan as operator ids; artificial operators included (printing skips them).
struct Plan {
  std::vector<OpId> ops;
  Cost cost = 0;
};

Cost planCost(const Task& task, const std::vector<OpId>& ops);
// IPC format: one `(action arg ...)` per line, then `; cost = N (unit cost|general cost)`.
std::string formatPlan(const Task& task, const Plan& plan);

}  // namespace tasp::symbolic

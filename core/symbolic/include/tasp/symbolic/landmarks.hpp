#pragma once
// core/symbolic landmarks: facts every plan must make true at some point,
// and the path-dependent landmark-count heuristic LAMA pairs with FF.
//
// Landmarks come from label propagation over the delete relaxation (Zhu &
// Givan): L(p) is the set of facts that every relaxed plan reaching p makes
// true first, the fixpoint of L(p) = {p} ∪ ⋂_{achievers a} ⋃_{q ∈ pre(a)} L(q).
// The goal's landmarks are ⋃_g L(g). Conditional effects count as separate
// achievers whose preconditions include their condition, which keeps the
// sets sound (every listed fact really is a landmark).
//
// Orderings: natural ones (m is in l's label), and reasonable ones between
// goals (Hoffmann, Porteous and Sebastia): when achieving goal b must
// destroy goal a (they are mutex by h^2, or every achiever of b deletes a,
// or needs or adds a fact mutex with a), b is ordered before a. Stacking
// the top crate first is then not progress.
//
// The heuristic counts landmarks not yet accepted along the path to a state
// (a landmark is accepted once it holds after all landmarks ordered before
// it), plus accepted landmarks needed again: false goals, and false
// greedy-necessary predecessors (preconditions of every achiever) of a
// landmark still to achieve. Not thread-safe: one object per search. A search stores one
// accepted set per state (`words()` words each).

#include <vector>

#include "tasp/symbolic/state.hpp"
#include "tasp/symbolic/task.hpp"

namespace tasp::symbolic {

class LandmarkCount {
 public:
  explicit LandmarkCount(const Task& task);

  // False when the relaxation cannot reach the goal (the task is unsolvable).
  [[nodiscard]] bool goalReachable() const { return goalReachable_; }
  [[nodiscard]] const std::vector<FactId>& landmarks() const { return landmarks_; }
  [[nodiscard]] std::size_t words() const { return words_; }

  // accepted(s) = accepted(parent) ∪ landmarks true in s; `parent` may be
  // null for the initial state.
  void accept(StateView s, const Word* parent, Word* out) const;
  // Landmarks still to achieve plus goal landmarks needed again.
  [[nodiscard]] Cost value(StateView s, const Word* accepted) const;
  // Applicable operators that achieve a landmark not yet accepted.
  void preferred(StateView s, const Word* accepted, const std::vector<OpId>& applicable,
                 std::vector<OpId>& out) const;

 private:
  const Task& task_;
  bool goalReachable_ = true;
  std::vector<FactId> landmarks_;
  std::vector<int> landmarkIndex_;                     // fact -> index in landmarks_, or -1
  std::vector<char> isGoal_;                           // per landmark
  std::vector<std::vector<std::uint32_t>> before_;     // natural orderings: j before i
  std::vector<std::vector<std::uint32_t>> necessary_;  // greedy-necessary predecessors
  mutable std::vector<char> needed_;                   // scratch for value(); one object per search
  std::size_t words_ = 1;
};

}  // namespace tasp::symbolic

#pragma once
// core/symbolic mutexes: pairs of facts no reachable state holds together,
// found by h^2 reachability (Haslum and Geffner): a forward fixpoint over
// fact pairs, where an operator reaches the pair {a, f} when it adds a and f
// survives it (not added, not deleted, reachable together with each of its
// preconditions).
//
// The analysis over-approximates what is reachable, so every mutex it
// reports is a true one: negative preconditions are ignored, conditional
// effects count as always adding and never deleting. It costs
// O(iterations * operators * preconditions * facts / 64) word operations;
// on tasks past `kMaxWork` it reports nothing (every pair reachable), which
// is sound too, only weaker.

#include <cstdint>
#include <vector>

#include "tasp/symbolic/state.hpp"
#include "tasp/symbolic/task.hpp"

namespace tasp::symbolic {

class Mutexes {
 public:
  static constexpr std::uint64_t kMaxWork = 400'000'000;

  explicit Mutexes(const Task& task);

  // True when no reachable state holds both a and b (a fact that is never
  // reachable is mutex with everything, itself included).
  [[nodiscard]] bool mutex(FactId a, FactId b) const {
    if (!computed_) return false;
    return !((pairs_[static_cast<std::size_t>(a) * words_ + (b >> 6)] >> (b & 63)) & 1U);
  }
  // False when the task was too large to analyse (mutex() is then always false).
  [[nodiscard]] bool computed() const { return computed_; }

 private:
  std::size_t words_ = 0;
  std::vector<Word> pairs_;  // row a: facts reachable together with a (a itself when reachable)
  bool computed_ = false;
};

}  // namespace tasp::symbolic

#pragma once
// core/symbolic states: a packed bit set per state, interned in a registry
// so a search stores each state once and refers to it by a 32-bit id.

#include <cstdint>
#include <span>
#include <vector>

#include "tasp/symbolic/task.hpp"

namespace tasp::symbolic {

using StateId = std::uint32_t;
using Word = std::uint64_t;

// A state as a borrowed view over its words.
class StateView {
 public:
  StateView(const Word* words, std::size_t numWords) : words_(words), numWords_(numWords) {}
  [[nodiscard]] bool has(FactId f) const { return (words_[f >> 6] >> (f & 63)) & 1U; }
  [[nodiscard]] const Word* words() const { return words_; }
  [[nodiscard]] std::size_t numWords() const { return numWords_; }

 private:
  const Word* words_;
  std::size_t numWords_;
};

// An owned, mutable state used while building successors.
class StateBuffer {
 public:
  explicit StateBuffer(std::size_t numFacts) : words_((numFacts + 63) / 64, 0) {}
  void set(FactId f) { words_[f >> 6] |= Word{1} << (f & 63); }
  void reset(FactId f) { words_[f >> 6] &= ~(Word{1} << (f & 63)); }
  [[nodiscard]] bool has(FactId f) const { return (words_[f >> 6] >> (f & 63)) & 1U; }
  void assign(StateView v) { words_.assign(v.words(), v.words() + v.numWords()); }
  [[nodiscard]] StateView view() const { return {words_.data(), words_.size()}; }

 private:
  std::vector<Word> words_;
};

// Interns states; ids are dense and stable. Not thread-safe (one per search).
class StateRegistry {
 public:
  explicit StateRegistry(std::size_t numFacts);
  // Returns the id of `s`, adding it when new; `isNew` tells which.
  StateId insert(StateView s, bool& isNew);
  [[nodiscard]] StateView get(StateId id) const {
    return {words_.data() + static_cast<std::size_t>(id) * numWords_, numWords_};
  }
  [[nodiscard]] std::size_t size() const { return count_; }
  [[nodiscard]] std::size_t numWords() const { return numWords_; }
  [[nodiscard]] std::size_t memoryBytes() const;

 private:
  [[nodiscard]] std::uint64_t hash(const Word* w) const;
  void grow();
  std::size_t numWords_;
  std::vector<Word> words_;     // count_ * numWords_
  std::vector<StateId> table_;  // open addressing; kEmpty marks free slots
  std::size_t count_ = 0;
};

// Applicable-operator index and successor construction.
class SuccessorGenerator {
 public:
  explicit SuccessorGenerator(const Task& task);
  void applicable(StateView s, std::vector<OpId>& out) const;
  // Writes the successor of `s` under `op` into `out`.
  void apply(StateView s, OpId op, StateBuffer& out) const;
  [[nodiscard]] bool isApplicable(StateView s, OpId op) const;

 private:
  const Task& task_;
  std::vector<std::vector<OpId>> byFact_;  // ops keyed by one positive precondition
  std::vector<OpId> noPositive_;           // ops without positive preconditions
  // Scratch, kept to avoid reallocations (not thread-safe; one per search).
  mutable std::vector<FactId> scratchAdd_, scratchDel_;
};

bool isGoal(const Task& task, StateView s);
// Positive and negative preconditions of `op` hold in `s`.
bool isApplicable(const Task& task, StateView s, OpId op);

}  // namespace tasp::symbolic

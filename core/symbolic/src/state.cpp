#include "tasp/symbolic/state.hpp"

#include <bit>
#include <cstring>
#include <limits>

namespace tasp::symbolic {

namespace {
constexpr StateId kEmpty = std::numeric_limits<StateId>::max();
}

StateRegistry::StateRegistry(std::size_t numFacts)
    : numWords_(std::max<std::size_t>(1, (numFacts + 63) / 64)), table_(1024, kEmpty) {}

std::uint64_t StateRegistry::hash(const Word* w) const {
  std::uint64_t h = 0x9e3779b97f4a7c15ULL;
  for (std::size_t i = 0; i < numWords_; ++i) {
    h ^= w[i] + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
    h *= 0xff51afd7ed558ccdULL;
  }
  return h ^ (h >> 33);
}

void StateRegistry::grow() {
  std::vector<StateId> bigger(table_.size() * 2, kEmpty);
  const std::size_t mask = bigger.size() - 1;
  for (StateId id : table_) {
    if (id == kEmpty) continue;
    std::size_t slot = hash(words_.data() + static_cast<std::size_t>(id) * numWords_) & mask;
    while (bigger[slot] != kEmpty) slot = (slot + 1) & mask;
    bigger[slot] = id;
  }
  table_.swap(bigger);
}

StateId StateRegistry::insert(StateView s, bool& isNew) {
  if ((count_ + 1) * 2 > table_.size()) grow();
  const std::size_t mask = table_.size() - 1;
  std::size_t slot = hash(s.words()) & mask;
  const std::size_t bytes = numWords_ * sizeof(Word);
  while (table_[slot] != kEmpty) {
    const StateId id = table_[slot];
    if (std::memcmp(words_.data() + static_cast<std::size_t>(id) * numWords_, s.words(), bytes) ==
        0) {
      isNew = false;
      return id;
    }
    slot = (slot + 1) & mask;
  }
  const auto id = static_cast<StateId>(count_++);
  words_.insert(words_.end(), s.words(), s.words() + numWords_);
  table_[slot] = id;
  isNew = true;
  return id;
}

std::size_t StateRegistry::memoryBytes() const {
  return words_.capacity() * sizeof(Word) + table_.capacity() * sizeof(StateId);
}

SuccessorGenerator::SuccessorGenerator(const Task& task) : task_(task), byFact_(task.numFacts()) {
  for (OpId o = 0; o < task.ops.size(); ++o) {
    const auto& pre = task.ops[o].prePos;
    if (pre.empty()) {
      noPositive_.push_back(o);
      continue;
    }
    // Key by the precondition whose bucket is smallest so far: spreads the
    // operators so each true fact scans few candidates.
    FactId best = pre[0];
    for (FactId f : pre) {
      if (byFact_[f].size() < byFact_[best].size()) best = f;
    }
    byFact_[best].push_back(o);
  }
}

bool isApplicable(const Task& task, StateView s, OpId o) {
  const Operator& op = task.ops[o];
  for (FactId f : op.prePos) {
    if (!s.has(f)) return false;
  }
  for (FactId f : op.preNeg) {
    if (s.has(f)) return false;
  }
  return true;
}

bool SuccessorGenerator::isApplicable(StateView s, OpId o) const {
  return symbolic::isApplicable(task_, s, o);
}

void SuccessorGenerator::applicable(StateView s, std::vector<OpId>& out) const {
  out.clear();
  for (OpId o : noPositive_) {
    if (isApplicable(s, o)) out.push_back(o);
  }
  const Word* w = s.words();
  for (std::size_t i = 0; i < s.numWords(); ++i) {
    Word bits = w[i];
    while (bits) {
      const auto f = static_cast<FactId>(i * 64 + static_cast<std::size_t>(std::countr_zero(bits)));
      bits &= bits - 1;
      for (OpId o : byFact_[f]) {
        if (isApplicable(s, o)) out.push_back(o);
      }
    }
  }
}

void SuccessorGenerator::apply(StateView s, OpId o, StateBuffer& out) const {
  const Operator& op = task_.ops[o];
  out.assign(s);
  if (op.conditional.empty()) {
    for (FactId f : op.del) out.reset(f);
    for (FactId f : op.add) out.set(f);
    return;
  }
  // Conditions are evaluated on the state before the action; deletes first,
  // then adds, so an add wins over a delete of the same fact.
  scratchAdd_.assign(op.add.begin(), op.add.end());
  scratchDel_.assign(op.del.begin(), op.del.end());
  for (const auto& ce : op.conditional) {
    bool fires = true;
    for (FactId f : ce.condPos) fires = fires && s.has(f);
    for (FactId f : ce.condNeg) fires = fires && !s.has(f);
    if (!fires) continue;
    scratchAdd_.insert(scratchAdd_.end(), ce.add.begin(), ce.add.end());
    scratchDel_.insert(scratchDel_.end(), ce.del.begin(), ce.del.end());
  }
  for (FactId f : scratchDel_) out.reset(f);
  for (FactId f : scratchAdd_) out.set(f);
}

bool isGoal(const Task& task, StateView s) {
  for (FactId f : task.goalPos) {
    if (!s.has(f)) return false;
  }
  for (FactId f : task.goalNeg) {
    if (s.has(f)) return false;
  }
  return true;
}

}  // namespace tasp::symbolic

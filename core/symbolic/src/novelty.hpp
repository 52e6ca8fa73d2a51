#pragma once
// Internal to core/symbolic: the bookkeeping of best-first width search
// (Lipovetzky and Geffner, AAAI 2017), shared by `bfws` and by the novelty
// queue of lazy greedy search.
//
//   NoveltyTable  novelty of a state among the states seen before in the same
//                 partition: 1 when it makes a fact true that none of them
//                 had, 2 when it does so for a pair of facts, 3 otherwise.
//   PlanProgress  #r: how many facts of a relaxed plan the path has made true
//                 since that plan's "anchor" (the last state on the path
//                 whose count of unsatisfied goals, #g, fell).

#include <bit>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "tasp/symbolic/state.hpp"
#include "tasp/symbolic/task.hpp"

namespace tasp::symbolic::detail {

inline std::int32_t goalsLeft(const Task& task, StateView s) {
  std::int32_t n = 0;
  for (FactId g : task.goalPos) n += s.has(g) ? 0 : 1;
  for (FactId g : task.goalNeg) n += s.has(g) ? 1 : 0;
  return n;
}

class NoveltyTable {
 public:
  // Pair tables take facts^2 / 2 bits per partition. Past `kMaxPairFacts`
  // facts, or once pair tables hold `kMaxPairBytes`, new partitions measure
  // single facts only (novelty 1 or 3): the search stays complete, only
  // less discerning.
  static constexpr std::size_t kMaxPairFacts = 3000;
  static constexpr std::size_t kMaxPairBytes = std::size_t{512} << 20;

  explicit NoveltyTable(std::size_t numFacts, bool pairs = true)
      : numFacts_(numFacts), pairs_(pairs) {}

  int measure(StateView s, std::int32_t goals, std::int32_t planFacts) {
    const std::uint64_t key =
        (static_cast<std::uint64_t>(static_cast<std::uint32_t>(goals)) << 32) |
        static_cast<std::uint32_t>(planFacts);
    auto [it, isNew] = index_.try_emplace(key, partitions_.size());
    if (isNew) {
      Partition p;
      p.single.assign((numFacts_ + 63) / 64, 0);
      const std::size_t pairWords = (numFacts_ * (numFacts_ - 1) / 2 + 63) / 64 + 1;
      if (pairs_ && numFacts_ <= kMaxPairFacts && pairBytes_ + pairWords * 8 <= kMaxPairBytes) {
        p.pair.assign(pairWords, 0);
        pairBytes_ += pairWords * 8;
      }
      partitions_.push_back(std::move(p));
    }
    Partition& p = partitions_[it->second];
    facts_.clear();
    const Word* words = s.words();
    for (std::size_t w = 0; w < s.numWords(); ++w) {
      Word b = words[w];
      while (b) {
        facts_.push_back(
            static_cast<FactId>(w * 64 + static_cast<std::size_t>(std::countr_zero(b))));
        b &= b - 1;
      }
    }
    bool newFact = false, newPair = false;
    for (FactId f : facts_) newFact |= mark(p.single, f);
    if (!p.pair.empty()) {
      // facts_ ascends, so facts_[i] > facts_[j] for j < i.
      for (std::size_t i = 1; i < facts_.size(); ++i) {
        const std::size_t row = static_cast<std::size_t>(facts_[i]) * (facts_[i] - 1) / 2;
        for (std::size_t j = 0; j < i; ++j) newPair |= mark(p.pair, row + facts_[j]);
      }
    }
    return newFact ? 1 : newPair ? 2 : 3;
  }

 private:
  struct Partition {
    std::vector<Word> single;
    std::vector<Word> pair;  // triangular: pair (a, b), a > b, at a*(a-1)/2 + b
  };
  static bool mark(std::vector<Word>& bits, std::size_t i) {
    Word& w = bits[i >> 6];
    const Word bit = Word{1} << (i & 63);
    if (w & bit) return false;
    w |= bit;
    return true;
  }
  std::size_t numFacts_;
  bool pairs_;
  std::size_t pairBytes_ = 0;
  std::unordered_map<std::uint64_t, std::size_t> index_;
  std::vector<Partition> partitions_;
  std::vector<FactId> facts_;
};

class PlanProgress {
 public:
  // A state's place in its anchor's relaxed plan.
  struct Mark {
    std::int32_t goalsLeft = 0;  // #g
    std::int32_t planFacts = 0;  // #r
    std::uint32_t anchor = 0;
    std::uint64_t bits = 0;  // offset of its achieved-fact bits
  };

  // A new anchor whose relaxed plan makes `facts` true.
  Mark anchor(std::int32_t goals, const std::vector<FactId>& facts) {
    Mark m;
    m.goalsLeft = goals;
    m.anchor = static_cast<std::uint32_t>(anchors_.size());
    m.bits = bits_.size();
    anchors_.push_back({facts, (facts.size() + 63) / 64});
    bits_.resize(bits_.size() + anchors_.back().words, 0);
    return m;
  }
  // A state that keeps its parent's anchor: the parent's marks plus the
  // anchor's facts true in `s`.
  Mark inherit(StateView s, std::int32_t goals, const Mark& parent) {
    const Anchor& a = anchors_[parent.anchor];
    Mark m;
    m.goalsLeft = goals;
    m.anchor = parent.anchor;
    m.bits = bits_.size();
    bits_.resize(bits_.size() + a.words);
    Word* mine = bits_.data() + m.bits;
    const Word* theirs = bits_.data() + parent.bits;
    std::copy(theirs, theirs + a.words, mine);
    for (std::size_t i = 0; i < a.facts.size(); ++i) {
      if (s.has(a.facts[i])) mine[i >> 6] |= Word{1} << (i & 63);
    }
    for (std::size_t w = 0; w < a.words; ++w) m.planFacts += std::popcount(mine[w]);
    return m;
  }
  // #r that inherit() would give, without storing anything.
  std::int32_t count(StateView s, const Mark& parent) const {
    const Anchor& a = anchors_[parent.anchor];
    const Word* theirs = bits_.data() + parent.bits;
    std::int32_t n = 0;
    for (std::size_t i = 0; i < a.facts.size(); ++i) {
      const bool had = (theirs[i >> 6] >> (i & 63)) & 1U;
      n += (had || s.has(a.facts[i])) ? 1 : 0;
    }
    return n;
  }

 private:
  struct Anchor {
    std::vector<FactId> facts;
    std::size_t words = 0;
  };
  std::vector<Anchor> anchors_;
  std::vector<Word> bits_;
};

}  // namespace tasp::symbolic::detail

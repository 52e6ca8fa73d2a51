#include "tasp/symbolic/mutex.hpp"

#include <algorithm>
#include <bit>

namespace tasp::symbolic {

Mutexes::Mutexes(const Task& task) {
  const std::size_t n = task.numFacts();
  words_ = (n + 63) / 64;
  if (n == 0) {
    computed_ = true;
    return;
  }
  // One relaxed operator per task operator: its positive preconditions, its
  // adds (conditional ones included) and its unconditional deletes.
  struct ROp {
    std::vector<FactId> pre, add;
    std::vector<Word> keepMask;  // facts the operator neither adds nor deletes
  };
  std::uint64_t work = 0;
  std::vector<ROp> rops;
  rops.reserve(task.ops.size());
  for (const Operator& op : task.ops) {
    ROp r;
    r.pre = op.prePos;
    r.add = op.add;
    for (const auto& ce : op.conditional) r.add.insert(r.add.end(), ce.add.begin(), ce.add.end());
    std::sort(r.pre.begin(), r.pre.end());
    r.pre.erase(std::unique(r.pre.begin(), r.pre.end()), r.pre.end());
    std::sort(r.add.begin(), r.add.end());
    r.add.erase(std::unique(r.add.begin(), r.add.end()), r.add.end());
    if (r.add.empty()) continue;  // reaches no new fact and no new pair
    r.keepMask.assign(words_, ~Word{0});
    if (n % 64 != 0) r.keepMask.back() = (Word{1} << (n % 64)) - 1;  // no bits past the facts
    for (FactId f : r.add) r.keepMask[f >> 6] &= ~(Word{1} << (f & 63));
    for (FactId f : op.del) r.keepMask[f >> 6] &= ~(Word{1} << (f & 63));
    work += (r.pre.size() + r.add.size() + 1) * words_;
    rops.push_back(std::move(r));
  }
  // A fixpoint needs a handful of sweeps; budget for twenty.
  if (work * 20 > kMaxWork) return;

  pairs_.assign(n * words_, 0);
  auto row = [&](FactId f) { return pairs_.data() + static_cast<std::size_t>(f) * words_; };
  auto has = [&](FactId a, FactId b) { return (row(a)[b >> 6] >> (b & 63)) & 1U; };
  bool changed = false;
  auto setPair = [&](FactId a, FactId b) {
    Word& w = row(a)[b >> 6];
    const Word bit = Word{1} << (b & 63);
    if (!(w & bit)) {
      w |= bit;
      changed = true;
    }
  };
  for (FactId a : task.init) {
    for (FactId b : task.init) setPair(a, b);
  }
  std::vector<Word> survivors(words_);
  do {
    changed = false;
    for (const ROp& r : rops) {
      // Applicable in the h^2 sense: each precondition reachable, and each
      // pair of preconditions reachable together.
      bool applicable = true;
      for (std::size_t i = 0; i < r.pre.size() && applicable; ++i) {
        for (std::size_t j = i; j < r.pre.size() && applicable; ++j) {
          applicable = has(r.pre[i], r.pre[j]);
        }
      }
      if (!applicable) continue;
      for (FactId a : r.add) {
        for (FactId b : r.add) setPair(a, b);
      }
      // Facts that survive the operator and can hold with all its
      // preconditions (without any, every reachable fact can).
      std::copy(r.keepMask.begin(), r.keepMask.end(), survivors.begin());
      for (FactId p : r.pre) {
        const Word* rp = row(p);
        for (std::size_t w = 0; w < words_; ++w) survivors[w] &= rp[w];
      }
      if (r.pre.empty()) {
        for (FactId f = 0; f < n; ++f) {
          if (!has(f, f)) survivors[f >> 6] &= ~(Word{1} << (f & 63));
        }
      }
      // Record {a, f} in both rows; only pairs new to row a need mirroring,
      // so the mirroring costs one visit per pair over the whole fixpoint.
      for (FactId a : r.add) {
        Word* ra = row(a);
        for (std::size_t w = 0; w < words_; ++w) {
          Word fresh = survivors[w] & ~ra[w];
          if (!fresh) continue;
          ra[w] |= fresh;
          changed = true;
          while (fresh) {
            const auto f =
                static_cast<FactId>(w * 64 + static_cast<std::size_t>(std::countr_zero(fresh)));
            fresh &= fresh - 1;
            row(f)[a >> 6] |= Word{1} << (a & 63);
          }
        }
      }
    }
  } while (changed);
  computed_ = true;
}

}  // namespace tasp::symbolic

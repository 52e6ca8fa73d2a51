#include "tasp/symbolic/landmarks.hpp"

#include <algorithm>
#include <deque>

namespace tasp::symbolic {

namespace {

// Relaxed achiever: preconditions and the facts it adds.
constexpr std::size_t kMaxOrdered = 4000;
constexpr std::size_t kMaxLabelledFacts = 20000;

struct Achiever {
  std::vector<FactId> pre;
  const std::vector<FactId>* adds;
};

}  // namespace

LandmarkCount::LandmarkCount(const Task& task) : task_(task) {
  const std::size_t n = task.numFacts();
  // Labels take n^2 bits: past this size the search goes without landmarks
  // (the heuristic is then constant and FF alone guides it).
  if (n > kMaxLabelledFacts) return;
  const std::size_t w = (n + 63) / 64 + 1;
  std::vector<Achiever> achievers;
  for (const auto& op : task.ops) {
    if (!op.add.empty()) achievers.push_back({op.prePos, &op.add});
    for (const auto& ce : op.conditional) {
      if (ce.add.empty()) continue;
      std::vector<FactId> pre = op.prePos;
      pre.insert(pre.end(), ce.condPos.begin(), ce.condPos.end());
      achievers.push_back({std::move(pre), &ce.add});
    }
  }
  std::vector<std::vector<std::uint32_t>> usedBy(n), achieversOf(n);
  for (std::uint32_t a = 0; a < achievers.size(); ++a) {
    for (FactId f : achievers[a].pre) usedBy[f].push_back(a);
    for (FactId f : *achievers[a].adds) achieversOf[f].push_back(a);
  }
  // Labels as bit sets; `reached` marks facts whose label is not "everything".
  std::vector<Word> label(n * w, 0);
  std::vector<char> reached(n, 0);
  auto bits = [&](FactId f) { return label.data() + static_cast<std::size_t>(f) * w; };
  auto setBit = [](Word* b, FactId f) { b[f >> 6] |= Word{1} << (f & 63); };
  for (FactId f : task.init) {
    reached[f] = 1;
    setBit(bits(f), f);
  }
  std::deque<std::uint32_t> work;
  std::vector<char> queued(achievers.size(), 0);
  for (std::uint32_t a = 0; a < achievers.size(); ++a) {
    work.push_back(a);
    queued[a] = 1;
  }
  std::vector<Word> u(w);
  while (!work.empty()) {
    const std::uint32_t a = work.front();
    work.pop_front();
    queued[a] = 0;
    const Achiever& ach = achievers[a];
    bool ready = true;
    std::fill(u.begin(), u.end(), 0);
    for (FactId p : ach.pre) {
      if (!reached[p]) {
        ready = false;
        break;
      }
      const Word* lp = bits(p);
      for (std::size_t i = 0; i < w; ++i) u[i] |= lp[i];
    }
    if (!ready) continue;
    for (FactId e : *ach.adds) {
      Word* le = bits(e);
      bool changed = false;
      if (!reached[e]) {
        reached[e] = 1;
        std::copy(u.begin(), u.end(), le);
        setBit(le, e);
        changed = true;
      } else {
        for (std::size_t i = 0; i < w; ++i) {
          Word keep = le[i] & u[i];
          if ((e >> 6) == i) keep |= le[i] & (Word{1} << (e & 63));
          if (keep != le[i]) {
            le[i] = keep;
            changed = true;
          }
        }
      }
      if (!changed) continue;
      for (std::uint32_t b : usedBy[e]) {
        if (!queued[b]) {
          queued[b] = 1;
          work.push_back(b);
        }
      }
    }
  }
  std::vector<char> isLandmark(n, 0), goalFact(n, 0);
  for (FactId g : task.goalPos) {
    goalFact[g] = 1;
    if (!reached[g]) {
      goalReachable_ = false;
      continue;
    }
    const Word* lg = bits(g);
    for (FactId f = 0; f < n; ++f) {
      if ((lg[f >> 6] >> (f & 63)) & 1U) isLandmark[f] = 1;
    }
  }
  landmarkIndex_.assign(n, -1);
  for (FactId f = 0; f < n; ++f) {
    if (!isLandmark[f]) continue;
    landmarkIndex_[f] = static_cast<int>(landmarks_.size());
    landmarks_.push_back(f);
    isGoal_.push_back(goalFact[f]);
  }
  words_ = std::max<std::size_t>(1, (landmarks_.size() + 63) / 64);
  const std::size_t k = landmarks_.size();
  // Natural orderings: m before l when m is in l's label. Quadratic in the
  // number of landmarks, so very large landmark sets go without them.
  before_.assign(k, {});
  for (std::size_t i = 0; i < k && k <= kMaxOrdered; ++i) {
    const Word* li = bits(landmarks_[i]);
    for (std::size_t j = 0; j < k; ++j) {
      if (j != i && ((li[landmarks_[j] >> 6] >> (landmarks_[j] & 63)) & 1U)) {
        before_[i].push_back(static_cast<std::uint32_t>(j));
      }
    }
  }
  // Greedy-necessary predecessors: landmarks that every achiever of l needs
  // as a precondition, so they must hold right before l is achieved.
  necessary_.assign(k, {});
  for (std::size_t i = 0; i < k; ++i) {
    const FactId l = landmarks_[i];
    if (std::find(task.init.begin(), task.init.end(), l) != task.init.end()) continue;
    std::vector<int> count(k, 0);
    int achieverCount = 0;
    for (std::uint32_t ai : achieversOf[l]) {
      const Achiever& a = achievers[ai];
      bool reachable = true;
      for (FactId p : a.pre) reachable = reachable && reached[p];
      if (!reachable) continue;
      ++achieverCount;
      std::vector<FactId> pre = a.pre;
      std::sort(pre.begin(), pre.end());
      pre.erase(std::unique(pre.begin(), pre.end()), pre.end());
      for (FactId p : pre) {
        if (landmarkIndex_[p] >= 0) ++count[static_cast<std::size_t>(landmarkIndex_[p])];
      }
    }
    for (std::size_t j = 0; j < k && achieverCount > 0; ++j) {
      if (count[j] == achieverCount && j != i) {
        necessary_[i].push_back(static_cast<std::uint32_t>(j));
      }
    }
  }
  needed_.assign(k, 0);
}

namespace {
bool bitAt(const Word* w, std::size_t i) { return (w[i >> 6] >> (i & 63)) & 1U; }
}  // namespace

void LandmarkCount::accept(StateView s, const Word* parent, Word* out) const {
  if (parent) {
    std::copy(parent, parent + words_, out);
  } else {
    std::fill(out, out + words_, 0);
  }
  // A landmark is accepted when it holds and every landmark ordered before
  // it was accepted on the path (at the initial state: whenever it holds).
  for (std::size_t i = 0; i < landmarks_.size(); ++i) {
    if (bitAt(out, i) || !s.has(landmarks_[i])) continue;
    bool ready = true;
    if (parent) {
      for (std::uint32_t j : before_[i]) {
        if (!bitAt(parent, j)) {
          ready = false;
          break;
        }
      }
    }
    if (ready) out[i >> 6] |= Word{1} << (i & 63);
  }
}

Cost LandmarkCount::value(StateView s, const Word* accepted) const {
  Cost h = 0;
  // Accepted landmarks needed again: goals that are false, and greedy-
  // necessary predecessors of a landmark still to achieve that are false.
  for (std::size_t i = 0; i < landmarks_.size(); ++i) {
    if (bitAt(accepted, i)) continue;
    ++h;
    for (std::uint32_t j : necessary_[i]) needed_[j] = 1;
  }
  for (std::size_t i = 0; i < landmarks_.size(); ++i) {
    if (bitAt(accepted, i) && !s.has(landmarks_[i]) && (isGoal_[i] || needed_[i])) ++h;
    needed_[i] = 0;
  }
  return h;
}

void LandmarkCount::preferred(StateView s, const Word* accepted,
                              const std::vector<OpId>& applicable, std::vector<OpId>& out) const {
  out.clear();
  if (landmarks_.empty()) return;
  auto wanted = [&](FactId f) {
    const int i = landmarkIndex_[f];
    if (i < 0 || s.has(f)) return false;
    const bool acc = (accepted[i >> 6] >> (i & 63)) & 1U;
    return !acc || isGoal_[static_cast<std::size_t>(i)];
  };
  for (OpId o : applicable) {
    const Operator& op = task_.ops[o];
    bool useful = std::any_of(op.add.begin(), op.add.end(), wanted);
    for (const auto& ce : op.conditional) {
      if (useful) break;
      bool fires =
          std::all_of(ce.condPos.begin(), ce.condPos.end(), [&](FactId f) { return s.has(f); }) &&
          std::none_of(ce.condNeg.begin(), ce.condNeg.end(), [&](FactId f) { return s.has(f); });
      useful = fires && std::any_of(ce.add.begin(), ce.add.end(), wanted);
    }
    if (useful) out.push_back(o);
  }
}

}  // namespace tasp::symbolic

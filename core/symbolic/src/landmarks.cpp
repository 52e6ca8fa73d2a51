#include "tasp/symbolic/landmarks.hpp"

#include <algorithm>
#include <deque>
#include <iterator>

#include "tasp/symbolic/mutex.hpp"

namespace tasp::symbolic {

namespace {

// Relaxed achiever: preconditions and the facts it adds.
constexpr std::size_t kMaxOrdered = 4000;
constexpr std::size_t kMaxLabelledFacts = 20000;

struct Achiever {
  std::vector<FactId> pre;
  const std::vector<FactId>* adds;
  const std::vector<FactId>* dels;    // the operator's unconditional deletes
  const std::vector<FactId>* ceDels;  // a conditional effect's own deletes, or null
};

bool contains(const std::vector<FactId>& v, FactId f) {
  return std::find(v.begin(), v.end(), f) != v.end();
}

// What every (reachable) achiever of a fact b has in common, for the
// interference test: facts some achiever adds, facts all delete, facts all
// need, facts all add.
struct AchieverSummary {
  bool any = false;
  std::vector<FactId> someAdd, allDelete, allPre, allAdd;  // sorted
};

std::vector<FactId> sortedUnique(std::vector<FactId> v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  return v;
}

std::vector<FactId> intersect(const std::vector<FactId>& a, const std::vector<FactId>& b) {
  std::vector<FactId> out;
  std::set_intersection(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(out));
  return out;
}

AchieverSummary summarise(const std::vector<Achiever>& achievers,
                          const std::vector<std::uint32_t>& achieversOfB,
                          const std::vector<char>& reached) {
  AchieverSummary sum;
  for (std::uint32_t ai : achieversOfB) {
    const Achiever& x = achievers[ai];
    if (!std::all_of(x.pre.begin(), x.pre.end(), [&](FactId p) { return reached[p] != 0; })) {
      continue;
    }
    std::vector<FactId> del = *x.dels;
    if (x.ceDels) del.insert(del.end(), x.ceDels->begin(), x.ceDels->end());
    auto pre = sortedUnique(x.pre), add = sortedUnique(*x.adds);
    del = sortedUnique(std::move(del));
    sum.someAdd.insert(sum.someAdd.end(), add.begin(), add.end());
    if (!sum.any) {
      sum.allPre = std::move(pre);
      sum.allAdd = std::move(add);
      sum.allDelete = std::move(del);
      sum.any = true;
    } else {
      sum.allPre = intersect(sum.allPre, pre);
      sum.allAdd = intersect(sum.allAdd, add);
      sum.allDelete = intersect(sum.allDelete, del);
    }
  }
  sum.someAdd = sortedUnique(std::move(sum.someAdd));
  return sum;
}

bool has(const std::vector<FactId>& sorted, FactId f) {
  return std::binary_search(sorted.begin(), sorted.end(), f);
}

// True when achieving b in a state where a holds must leave a false
// (Hoffmann, Porteous and Sebastia's interference, as LAMA approximates
// it): a and b are mutex; or no achiever of b adds a, and every achiever
// deletes a, or all achievers need a fact mutex with a, or all add one.
bool interferes(FactId a, FactId b, const Mutexes& mx, const AchieverSummary& ofB) {
  if (a == b) return false;
  if (mx.mutex(a, b)) return true;
  if (!ofB.any || has(ofB.someAdd, a)) return false;
  if (has(ofB.allDelete, a)) return true;
  for (FactId x : ofB.allPre) {
    if (mx.mutex(x, a)) return true;
  }
  for (FactId x : ofB.allAdd) {
    if (x != b && mx.mutex(x, a)) return true;
  }
  return false;
}

// Reasonable orderings between goals: when achieving goal b destroys goal
// a, b is ordered before a, so a goal reached too early is not accepted
// (stacking the top crate first counts as not done). Orderings that would
// close a cycle are left out; a cycle would make both unacceptable.
void addReasonableGoalOrderings(const Task& task, const std::vector<AchieverSummary>& summary,
                                const std::vector<FactId>& landmarks,
                                const std::vector<char>& isGoal,
                                std::vector<std::vector<std::uint32_t>>& before) {
  std::vector<std::uint32_t> goals;
  for (std::uint32_t i = 0; i < landmarks.size(); ++i) {
    if (isGoal[i]) goals.push_back(i);
  }
  if (goals.size() < 2 || landmarks.size() > kMaxOrdered) return;
  const Mutexes mx(task);
  // Is `to` ordered (transitively) before `from`?
  std::vector<char> seen(landmarks.size());
  auto orderedBefore = [&](std::uint32_t to, std::uint32_t from) {
    std::fill(seen.begin(), seen.end(), 0);
    std::vector<std::uint32_t> stack{from};
    while (!stack.empty()) {
      const std::uint32_t x = stack.back();
      stack.pop_back();
      if (x == to) return true;
      for (std::uint32_t y : before[x]) {
        if (!seen[y]) {
          seen[y] = 1;
          stack.push_back(y);
        }
      }
    }
    return false;
  };
  for (std::uint32_t ia : goals) {
    for (std::uint32_t ib : goals) {
      if (ia == ib) continue;
      const FactId a = landmarks[ia], b = landmarks[ib];
      if (!interferes(a, b, mx, summary[ib])) continue;
      // b before a, unless a is already (transitively) before b.
      if (contains(before[ia], ib) || orderedBefore(ia, ib)) continue;
      before[ia].push_back(ib);
    }
  }
}
}  // namespace

LandmarkCount::LandmarkCount(const Task& task) : task_(task) {
  const std::size_t n = task.numFacts();
  // Labels take n^2 bits: past this size the search goes without landmarks
  // (the heuristic is then constant and FF alone guides it).
  if (n > kMaxLabelledFacts) return;
  const std::size_t w = (n + 63) / 64 + 1;
  std::vector<Achiever> achievers;
  for (const auto& op : task.ops) {
    if (!op.add.empty()) achievers.push_back({op.prePos, &op.add, &op.del, nullptr});
    for (const auto& ce : op.conditional) {
      if (ce.add.empty()) continue;
      std::vector<FactId> pre = op.prePos;
      pre.insert(pre.end(), ce.condPos.begin(), ce.condPos.end());
      achievers.push_back({std::move(pre), &ce.add, &op.del, &ce.del});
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
  // What each landmark's reachable achievers share, for the orderings and
  // the greedy-necessary predecessors alike.
  std::vector<AchieverSummary> summary(k);
  for (std::size_t i = 0; i < k; ++i) {
    summary[i] = summarise(achievers, achieversOf[landmarks_[i]], reached);
  }
  addReasonableGoalOrderings(task, summary, landmarks_, isGoal_, before_);
  // Greedy-necessary predecessors: landmarks that every achiever of l needs
  // as a precondition, so they must hold right before l is achieved.
  necessary_.assign(k, {});
  for (std::size_t i = 0; i < k; ++i) {
    const FactId l = landmarks_[i];
    if (std::find(task.init.begin(), task.init.end(), l) != task.init.end()) continue;
    for (FactId p : summary[i].allPre) {
      const int j = landmarkIndex_[p];
      if (j >= 0 && static_cast<std::size_t>(j) != i) {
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

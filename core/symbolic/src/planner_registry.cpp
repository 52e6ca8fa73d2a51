// Every planner, listed once: name, synopsis, properties and the factory of
// its engine. plannerNames(), the CLI's help and --list-planners, the
// studio's choice and the README's table all read this table.

#include <algorithm>

#include "engine.hpp"
#include "tasp/symbolic/planners.hpp"

namespace tasp::symbolic {

namespace {

using detail::EagerConfig;
using detail::Engine;
using detail::LazyConfig;

using Factory = std::unique_ptr<Engine> (*)(const Task&, const SearchOptions&);

struct PlannerEntry {
  PlannerInfo info;
  Factory make;
};

std::unique_ptr<Engine> lazy(const Task& t, const SearchOptions& o, bool landmarks, bool novelty) {
  LazyConfig cfg;
  cfg.landmarks = landmarks;
  cfg.noveltyQueue = novelty;
  cfg.bound = o.costBound;
  return detail::makeLazySearch(t, cfg);
}

std::unique_ptr<Engine> astar(const Task& t, const SearchOptions& o, const std::string& h) {
  EagerConfig cfg;
  cfg.pruneWithH = true;
  cfg.bound = o.costBound;
  return detail::makeEagerSearch(t, makeHeuristic(h, t), cfg);
}

}  // namespace

namespace detail {

// The default: gbfs and bfws stepped in turn, 1 step of gbfs then 4 of bfws
// (portfolio.cpp). Chosen on the tuning split of the generated families
// (tests/families, 10 s per problem; planner_tune prints the candidates):
// 44 of 48 against 43 for gbfs and for bfws alone; 1:1 solved 42, 1:2 and
// 1:8 43, 1:16 44; a third part, gbfs with ties in a seeded random order,
// cost coverage (43 with 1:4:1). A bfws step is mostly the cheaper one (it
// evaluates FF only where #g falls): 2.6 to 12 times as many per second as
// gbfs's on the tuning runs.
PortfolioConfig defaultPortfolio() {
  PortfolioConfig cfg;
  cfg.parts.push_back({[](const Task& t, std::optional<Cost> bound) {
                         LazyConfig c;
                         c.bound = bound;
                         return makeLazySearch(t, c);
                       },
                       1, "gbfs"});
  cfg.parts.push_back(
      {[](const Task& t, std::optional<Cost> bound) { return makeBfws(t, bound); }, 4, "bfws"});
  return cfg;
}

}  // namespace detail

namespace {

const std::vector<PlannerEntry>& entries() {
  using K = PlanKind;
  static const std::vector<PlannerEntry> table = {
      {{"portfolio",
        "gbfs and bfws in turn within one time limit, 1 step of gbfs then 4 of bfws, each on "
        "its own states; the first plan found ends the run, a part that runs out of states "
        "proves there is none; turns counted in steps, so a run is the same on any machine",
        "FF + landmark count (unit costs), novelty", K::Satisficing, false},
       [](const Task& t, const SearchOptions& o) {
         return detail::makePortfolio(t, detail::defaultPortfolio(), o.costBound);
       }},
      {{"gbfs",
        "lazy greedy best-first alternating FF and landmark-count queues, preferred operators in "
        "boosted queues (LAMA's first iteration), plus a novelty queue: successors ordered by "
        "BFWS novelty over (#g, #r), which leaves the local minima where FF and the landmarks "
        "stall",
        "FF + landmark count (unit costs), novelty", K::Satisficing, false},
       [](const Task& t, const SearchOptions& o) { return lazy(t, o, true, true); }},
      {{"gbfs-lm", "the same without the novelty queue (LAMA's first iteration; for comparison)",
        "FF + landmark count (unit costs)", K::Satisficing, false},
       [](const Task& t, const SearchOptions& o) { return lazy(t, o, true, false); }},
      {{"gbfs-ff",
        "lazy greedy best-first, preferred operators, FF alone (no landmarks, no novelty)",
        "FF (unit costs)", K::Satisficing, false},
       [](const Task& t, const SearchOptions& o) { return lazy(t, o, false, false); }},
      {{"eager-gbfs", "eager greedy best-first with preferred operators", "FF (unit costs)",
        K::Satisficing, false},
       [](const Task& t, const SearchOptions& o) {
         EagerConfig cfg;
         cfg.weightG = 0;
         cfg.usePreferred = true;
         cfg.goalTestAtGeneration = true;
         cfg.bound = o.costBound;
         return detail::makeEagerSearch(t, makeHeuristic("ff", t, CostType::Unit), cfg);
       }},
      {{"bfws",
        "best-first width search BFWS(f5) (Lipovetzky & Geffner 2017): <novelty 1/2/3 in its "
        "(#g, #r) partition, #g>; FF's relaxed plan only where #g falls",
        "novelty", K::Satisficing, false},
       [](const Task& t, const SearchOptions& o) { return detail::makeBfws(t, o.costBound); }},
      {{"ehc",
        "enforced hill-climbing (FF's first search): breadth-first over helpful operators to a "
        "strictly better FF value, committed, repeated; incomplete: ends without a proof "
        "(exit 12) where that finds nothing",
        "FF, helpful operators (unit costs)", K::Satisficing, false, true, false, false},
       [](const Task& t, const SearchOptions& o) { return detail::makeEhc(t, o.costBound); }},
      {{"astar", "A* with reopening", "LM-cut; h^max on tasks with conditional effects", K::Optimal,
        true},
       [](const Task& t, const SearchOptions& o) {
         return astar(t, o, detail::optimalHeuristicName(t));
       }},
      {{"astar-hmax", "A*", "h^max", K::Optimal, true},
       [](const Task& t, const SearchOptions& o) { return astar(t, o, "hmax"); }},
      {{"astar-blind", "A*", "none", K::Optimal, true},
       [](const Task& t, const SearchOptions& o) { return astar(t, o, "blind"); }},
      {{"anytime",
        "gbfs, then weighted A* w = 5, 3, 2, 1 (FF, cost+1) bounded by the best cost, then A* to "
        "prove optimality; each better plan reported, `--plan-file` rewritten atomically on "
        "every improvement",
        "FF + landmark count, FF, then LM-cut (h^max on conditional effects)", K::Anytime, true},
       detail::makeAnytime},
  };
  return table;
}

const PlannerEntry* findEntry(std::string_view name) {
  const auto& all = entries();
  const auto it = std::find_if(all.begin(), all.end(),
                               [&](const PlannerEntry& e) { return e.info.name == name; });
  return it == all.end() ? nullptr : &*it;
}

}  // namespace

const char* toString(PlanKind k) {
  switch (k) {
    case PlanKind::Satisficing: return "satisficing";
    case PlanKind::Optimal: return "optimal";
    case PlanKind::Anytime: return "anytime";
  }
  return "?";
}

const std::vector<PlannerInfo>& planners() {
  static const std::vector<PlannerInfo> infos = [] {
    std::vector<PlannerInfo> v;
    for (const auto& e : entries()) v.push_back(e.info);
    return v;
  }();
  return infos;
}

const PlannerInfo* findPlanner(std::string_view name) {
  const PlannerEntry* e = findEntry(name);
  if (!e) return nullptr;
  const auto& all = planners();
  return &all[static_cast<std::size_t>(e - entries().data())];
}

const std::string& defaultPlanner() {
  static const std::string name = "portfolio";
  return name;
}

const std::vector<std::string>& plannerNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> v;
    for (const auto& e : entries()) v.push_back(e.info.name);
    return v;
  }();
  return names;
}

bool isKnownPlanner(const std::string& name) { return findEntry(name) != nullptr; }

std::string plannerTable(bool markdown) {
  auto yesNo = [](bool b) { return b ? "yes" : "no"; };
  std::string out;
  if (markdown) {
    out +=
        "| name | search | heuristic | plans | action costs | proves \"no plan\" | proves \"no "
        "plan "
        "within a bound\" |\n";
    out += "|---|---|---|---|---|---|---|\n";
    for (const auto& p : planners()) {
      out += "| `" + p.name + "`" + (p.name == defaultPlanner() ? " (default)" : "") + " | " +
             p.search + " | " + p.heuristic + " | " + toString(p.plans) + " | " +
             (p.minimisesCost ? "minimised" : "counted 1 each") + " | " + yesNo(p.complete) +
             " | " + yesNo(p.completeUnderBound) + " |\n";
    }
    return out;
  }
  // Plain text: a line of properties per planner, then its synopsis
  // wrapped at 80 columns.
  auto wrapped = [](const std::string& text) {
    std::string lines, line;
    std::size_t start = 0;
    while (start < text.size()) {
      std::size_t end = text.find(' ', start);
      if (end == std::string::npos) end = text.size();
      const std::string word = text.substr(start, end - start);
      if (!line.empty() && line.size() + 1 + word.size() > 76) {
        lines += "    " + line + "\n";
        line.clear();
      }
      line += (line.empty() ? "" : " ") + word;
      start = end + 1;
    }
    if (!line.empty()) lines += "    " + line + "\n";
    return lines;
  };
  for (const auto& p : planners()) {
    out += p.name + (p.name == defaultPlanner() ? " (default)" : "") + ": " + toString(p.plans) +
           "; action costs " + (p.minimisesCost ? "minimised" : "counted 1 each") +
           "; proves \"no plan\": " + yesNo(p.complete) +
           ", within a bound: " + yesNo(p.completeUnderBound) + "\n";
    out += wrapped(p.search + ". Heuristic: " + p.heuristic + ".");
  }
  return out;
}

namespace detail {

std::unique_ptr<Engine> makePlanner(const std::string& name, const Task& task,
                                    const SearchOptions& options) {
  const PlannerEntry* e = findEntry(name);
  return e ? e->make(task, options) : nullptr;
}

}  // namespace detail

}  // namespace tasp::symbolic

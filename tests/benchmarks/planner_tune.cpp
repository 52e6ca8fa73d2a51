// planner_tune: candidate configurations of the default planner on a split
// of the generated families (tests/families), in-process engines built from
// core/symbolic's internal factories, one forked child per run (its own
// address-space limit; a run that blows up cannot take the others along).
// This is how the default was chosen: on the tuning split only. Figures, no
// assertions.
//
//   planner_tune [--split tuning|report] [--time-limit S] [--memory-limit MIB]
//                [--config NAME]...       (default: every candidate below)
//
// Every plan is replayed by the independent validator (core/validate).

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "engine.hpp"
#include "families.hpp"
#include "tasp/grounding/grounder.hpp"
#include "tasp/pddl/load.hpp"
#include "tasp/symbolic/search.hpp"
#include "tasp/validate/plan_file.hpp"
#include "tasp/validate/validator.hpp"

namespace {

using namespace tasp::symbolic;
using namespace tasp::symbolic::detail;
using tasp::testing::families::Instance;
using tasp::testing::families::Split;

using Make = std::function<std::unique_ptr<Engine>(const Task&)>;

PortfolioPart lazyPart(LazyConfig cfg, std::uint64_t slice, std::string label) {
  return {[cfg](const Task& t, std::optional<Cost> bound) {
            LazyConfig c = cfg;
            c.bound = bound;
            return makeLazySearch(t, c);
          },
          slice, std::move(label)};
}

PortfolioPart bfwsPart(std::uint64_t slice) {
  return {[](const Task& t, std::optional<Cost> bound) { return makeBfws(t, bound); }, slice,
          "bfws"};
}

Make portfolio(std::vector<PortfolioPart> parts) {
  return [parts](const Task& t) {
    PortfolioConfig cfg;
    cfg.parts = parts;
    return makePortfolio(t, cfg, std::nullopt);
  };
}

Make lazy(LazyConfig cfg) {
  return [cfg](const Task& t) { return makeLazySearch(t, cfg); };
}

std::vector<std::pair<std::string, Make>> candidates() {
  LazyConfig gbfs;
  LazyConfig stall100 = gbfs;
  stall100.stallExpansions = 100;
  LazyConfig stall0 = gbfs;
  stall0.stallExpansions = 0;
  LazyConfig noNovelty = gbfs;
  noNovelty.noveltyQueue = false;
  LazyConfig shuffled = gbfs;
  shuffled.tieBreakSeed = 1;
  std::vector<std::pair<std::string, Make>> out = {
      {"gbfs", lazy(gbfs)},
      {"gbfs-lm", lazy(noNovelty)},
      {"gbfs-stall100", lazy(stall100)},
      {"gbfs-stall0", lazy(stall0)},
      {"bfws", [](const Task& t) { return makeBfws(t, std::nullopt); }},
  };
  for (auto [a, b] : {std::pair{1, 1}, {4, 1}, {1, 2}, {1, 4}, {1, 8}, {1, 16}}) {
    out.push_back({"gbfs:bfws=" + std::to_string(a) + ":" + std::to_string(b),
                   portfolio({lazyPart(gbfs, static_cast<std::uint64_t>(a), "gbfs"),
                              bfwsPart(static_cast<std::uint64_t>(b))})});
  }
  for (std::uint64_t b : {4, 8}) {
    out.push_back({"gbfs:bfws:shuffled=1:" + std::to_string(b) + ":1",
                   portfolio({lazyPart(gbfs, 1, "gbfs"), bfwsPart(b),
                              lazyPart(shuffled, 1, "gbfs, shuffled ties")})});
  }
  // The registered default (`portfolio`): gbfs:bfws=1:4.
  out.push_back({"portfolio",
                 [](const Task& t) { return makePortfolio(t, defaultPortfolio(), std::nullopt); }});
  return out;
}

struct Outcome {
  int solved = 0;  // 1 plan, 0 none (limit), -1 exhausted, -2 crashed / memory
  double seconds = 0;
  long length = 0;
  long expanded = 0;
  int valid = 0;
};

Outcome runChild(const Instance& in, const Make& make, double limit, long memoryMb) {
  int fds[2];
  if (pipe(fds) != 0) return {-2};
  const pid_t pid = fork();
  if (pid == 0) {
    close(fds[0]);
    rlimit rl{static_cast<rlim_t>(memoryMb) << 20, static_cast<rlim_t>(memoryMb) << 20};
    setrlimit(RLIMIT_AS, &rl);
    Outcome o;
    try {
      auto loaded = tasp::pddl::loadTaskFromText(in.domain, "d.pddl", in.problem, "p.pddl");
      auto g = tasp::grounding::ground(*loaded.domain, *loaded.problem);
      const auto t0 = std::chrono::steady_clock::now();
      auto engine = make(*g.task);
      const tasp::Budget budget = tasp::Budget::seconds(limit);
      Step r = Step::Continue;
      for (std::uint64_t i = 0; r == Step::Continue; ++i) {
        if ((i & 63) == 0 && budget.exhausted() != tasp::StopReason::None) break;
        r = engine->step();
      }
      o.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      o.expanded = static_cast<long>(engine->statistics().expanded);
      o.solved = r == Step::Solved ? 1 : r == Step::Exhausted ? -1 : 0;
      if (engine->plan) {
        tasp::Diagnostics diags;
        const auto plan =
            tasp::validate::parsePlan(formatPlan(*g.task, *engine->plan), "plan", diags);
        o.valid =
            plan && tasp::validate::validatePlan(*loaded.domain, *loaded.problem, *plan).valid;
        for (OpId op : engine->plan->ops) o.length += g.task->ops[op].artificial ? 0 : 1;
      }
    } catch (...) {
      o.solved = -2;
    }
    if (write(fds[1], &o, sizeof o) != static_cast<ssize_t>(sizeof o)) _exit(2);
    _exit(0);
  }
  close(fds[1]);
  Outcome o{-2};
  if (read(fds[0], &o, sizeof o) != static_cast<ssize_t>(sizeof o)) o = Outcome{-2};
  close(fds[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  return o;
}

}  // namespace

int main(int argc, char** argv) {
  Split split = Split::Tuning;
  double limit = 60;
  long memoryMb = 4096;
  std::vector<std::string> only;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string k = argv[i], v = argv[i + 1];
    if (k == "--split")
      split = v == "report" ? Split::Report : Split::Tuning;
    else if (k == "--time-limit")
      limit = std::atof(v.c_str());
    else if (k == "--memory-limit")
      memoryMb = std::atol(v.c_str());
    else if (k == "--config")
      only.push_back(v);
    else {
      std::cerr << "usage: planner_tune [--split tuning|report] [--time-limit S] "
                   "[--memory-limit MIB] [--config NAME]...\n";
      return 30;
    }
  }
  auto configs = candidates();
  if (!only.empty()) {
    std::erase_if(configs, [&](const auto& c) {
      return std::find(only.begin(), only.end(), c.first) == only.end();
    });
  }
  const auto instances = tasp::testing::families::splitInstances(split);
  std::printf("planner_tune: %s split, %zu problems, %.0f s and %ld MiB per run\n",
              tasp::testing::families::toString(split), instances.size(), limit, memoryMb);
  std::printf("config,family,problem,solved,seconds,length,expanded,valid\n");
  std::map<std::string, std::map<std::string, int>> solved;  // config -> family -> count
  std::map<std::string, std::vector<double>> times;
  std::map<std::string, double> penalised;
  std::map<std::string, int> invalid;
  std::map<std::string, int> perFamily;
  for (const auto& in : instances) ++perFamily[in.family];
  for (const auto& [name, make] : configs) {
    for (const auto& in : instances) {
      const Outcome o = runChild(in, make, limit, memoryMb);
      std::printf("%s,%s,%s,%d,%.3f,%ld,%ld,%d\n", name.c_str(), in.family.c_str(), in.name.c_str(),
                  o.solved, o.seconds, o.length, o.expanded, o.valid);
      std::fflush(stdout);
      if (o.solved == 1) {
        ++solved[name][in.family];
        times[name].push_back(o.seconds);
        penalised[name] += o.seconds;
        if (!o.valid) ++invalid[name];
      } else {
        penalised[name] += limit;
      }
    }
  }
  std::printf("\n| config |");
  for (const auto& [f, n] : perFamily) std::printf(" %s |", f.c_str());
  std::printf(" total | median s (solved) | mean s (unsolved = limit) | invalid |\n|---|");
  for (std::size_t i = 0; i < perFamily.size(); ++i) std::printf("---|");
  std::printf("---|---|---|---|\n");
  for (const auto& [name, make] : configs) {
    int total = 0;
    std::printf("| `%s` |", name.c_str());
    for (const auto& [f, n] : perFamily) {
      std::printf(" %d/%d |", solved[name][f], n);
      total += solved[name][f];
    }
    auto& t = times[name];
    std::sort(t.begin(), t.end());
    const double median = t.empty()      ? 0
                          : t.size() % 2 ? t[t.size() / 2]
                                         : (t[t.size() / 2 - 1] + t[t.size() / 2]) / 2;
    std::printf(" %d/%zu | %.2f | %.2f | %d |\n", total, instances.size(), median,
                penalised[name] / static_cast<double>(instances.size()), invalid[name]);
  }
  return 0;
}

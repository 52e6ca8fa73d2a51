// Every staged IPC problem: parse, ground, solve with the default planner and gbfs,
// and confirm the plan with the independent validator (core/validate replays
// it on the parsed task, sharing nothing with the grounder or the search).
// Where Fast Downward's A*/LM-cut solved a problem (baseline.csv), our A*
// must find a plan of exactly that cost.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "tasp/grounding/grounder.hpp"
#include "tasp/pddl/load.hpp"
#include "tasp/symbolic/search.hpp"
#include "tasp/validate/plan_file.hpp"
#include "tasp/validate/validator.hpp"

namespace {

namespace fs = std::filesystem;
const fs::path kIpc = fs::path(TASP_TEST_DATA) / "ipc";

struct Case {
  std::string domain, problem;
};

// Readable test parameters in gtest and ctest output.
void PrintTo(const Case& c, std::ostream* os) { *os << c.domain << "/" << c.problem; }

// Numeric zenotravel is rejected by design (its own test below).
std::vector<Case> allProblems() {
  std::vector<Case> out;
  for (const auto& d : fs::directory_iterator(kIpc)) {
    if (!d.is_directory() || d.path().filename() == "zenotravel-numeric") continue;
    for (const auto& p : fs::directory_iterator(d.path())) {
      const std::string name = p.path().filename().string();
      if (name != "domain.pddl" && p.path().extension() == ".pddl") {
        out.push_back({d.path().filename().string(), name});
      }
    }
  }
  std::sort(out.begin(), out.end(), [](const Case& a, const Case& b) {
    return std::tie(a.domain, a.problem) < std::tie(b.domain, b.problem);
  });
  return out;
}

struct Baseline {
  bool solved = false;
  long cost = 0;
  long expansions = 0;
};

// fd-astar-lmcut rows of baseline.csv:
// domain,problem,planner,solved,plan_cost,time_s,expansions,val_ok
std::map<std::pair<std::string, std::string>, Baseline> optimalBaseline() {
  std::map<std::pair<std::string, std::string>, Baseline> out;
  std::ifstream in(kIpc / "baseline.csv");
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) f.push_back(cell);
    if (f.size() < 7 || f[2] != "fd-astar-lmcut" || f[3] != "1") continue;
    out[{f[0], f[1]}] = Baseline{true, std::stol(f[4]), std::stol(f[6])};
  }
  return out;
}

struct Loaded {
  tasp::pddl::LoadedTask task;
  tasp::symbolic::Task grounded;
};

Loaded loadAndGround(const Case& c) {
  Loaded l;
  l.task = tasp::pddl::loadTask((kIpc / c.domain / "domain.pddl").string(),
                                (kIpc / c.domain / c.problem).string());
  EXPECT_TRUE(l.task.ok()) << l.task.diagnostics.formatAll();
  if (!l.task.ok()) return l;
  auto g = tasp::grounding::ground(*l.task.domain, *l.task.problem);
  EXPECT_TRUE(g.task) << g.diagnostics.formatAll();
  if (g.task) l.grounded = std::move(*g.task);
  return l;
}

// Validates through the plan file format, as `tasp validate` would.
tasp::validate::ValidationResult validateFound(const Loaded& l, const tasp::symbolic::Plan& plan) {
  const std::string text = tasp::symbolic::formatPlan(l.grounded, plan);
  tasp::Diagnostics diags;
  auto parsed = tasp::validate::parsePlan(text, "plan", diags);
  EXPECT_TRUE(parsed) << diags.formatAll();
  if (!parsed) return {};
  return tasp::validate::validatePlan(*l.task.domain, *l.task.problem, *parsed);
}

std::string caseName(const ::testing::TestParamInfo<Case>& info) {
  std::string n = info.param.domain + "_" + fs::path(info.param.problem).stem().string();
  for (auto& ch : n) {
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  }
  return n;
}

class IpcSolve : public ::testing::TestWithParam<Case> {};

void expectValidPlan(const Case& c, const std::string& planner) {
  const Loaded l = loadAndGround(c);
  ASSERT_FALSE(l.grounded.ops.empty());
  tasp::symbolic::SearchOptions o;
  o.planner = planner;
  const auto r = tasp::symbolic::solve(l.grounded, o);
  ASSERT_EQ(r.status, tasp::symbolic::SearchStatus::Solved) << planner;
  ASSERT_TRUE(r.plan);
  const auto v = validateFound(l, *r.plan);
  EXPECT_TRUE(v.valid) << v.reason;
  EXPECT_EQ(static_cast<long>(v.cost), r.plan->cost);
}

// The default planner (`tasp solve` without --planner) ...
TEST_P(IpcSolve, DefaultPlannerPlanIsValid) {
  expectValidPlan(GetParam(), tasp::symbolic::defaultPlanner());
}

// ... and gbfs, the TASP projects' task planner (IPC-tuned, kept as it was).
TEST_P(IpcSolve, SatisficingPlanIsValid) { expectValidPlan(GetParam(), "gbfs"); }

INSTANTIATE_TEST_SUITE_P(Ipc, IpcSolve, ::testing::ValuesIn(allProblems()), caseName);

// BFWS on depot, whose deep crate stacks are plateaus for heuristic search
// (it solves p04 with 9,860 expansions where LAMA-style search needs
// hundreds of thousands), and on logistics, a domain without them.
std::vector<Case> bfwsCases() {
  std::vector<Case> out;
  for (const auto& c : allProblems()) {
    if (c.domain == "depot" || c.domain == "logistics") out.push_back(c);
  }
  return out;
}

class IpcBfws : public ::testing::TestWithParam<Case> {};

TEST_P(IpcBfws, PlanIsValid) {
  const Loaded l = loadAndGround(GetParam());
  tasp::symbolic::SearchOptions o;
  o.planner = "bfws";
  const auto r = tasp::symbolic::solve(l.grounded, o);
  ASSERT_EQ(r.status, tasp::symbolic::SearchStatus::Solved);
  const auto v = validateFound(l, *r.plan);
  EXPECT_TRUE(v.valid) << v.reason;
  EXPECT_EQ(static_cast<long>(v.cost), r.plan->cost);
}

INSTANTIATE_TEST_SUITE_P(Ipc, IpcBfws, ::testing::ValuesIn(bfwsCases()), caseName);

// Every problem FD's A*/LM-cut solved (the largest, gripper p04, takes our
// A* about 40 s and two million expansions).
std::vector<Case> optimalCases() {
  std::vector<Case> out;
  const auto base = optimalBaseline();
  for (const auto& c : allProblems()) {
    if (base.count({c.domain, c.problem})) out.push_back(c);
  }
  return out;
}

class IpcOptimal : public ::testing::TestWithParam<Case> {};

TEST_P(IpcOptimal, AStarCostEqualsFastDownwardLmCut) {
  const auto base = optimalBaseline().at({GetParam().domain, GetParam().problem});
  const Loaded l = loadAndGround(GetParam());
  tasp::symbolic::SearchOptions o;
  o.planner = "astar";
  const auto r = tasp::symbolic::solve(l.grounded, o);
  ASSERT_EQ(r.status, tasp::symbolic::SearchStatus::Solved);
  EXPECT_TRUE(r.provedOptimal);
  EXPECT_EQ(r.plan->cost, base.cost);
  const auto v = validateFound(l, *r.plan);
  EXPECT_TRUE(v.valid) << v.reason;
  EXPECT_EQ(static_cast<long>(v.cost), base.cost);
}

INSTANTIATE_TEST_SUITE_P(Ipc, IpcOptimal, ::testing::ValuesIn(optimalCases()), caseName);

TEST(IpcSet, CoversTheStagedDomains) {
  EXPECT_EQ(allProblems().size(), 150U);  // 15 supported domains x 10 problems
  EXPECT_EQ(optimalCases().size(), 69U);  // fd-astar-lmcut rows with solved = 1
}

TEST(IpcSet, NumericZenotravelIsRejectedNamingTheConstruct) {
  auto t = tasp::pddl::loadTask((kIpc / "zenotravel-numeric" / "domain.pddl").string(),
                                (kIpc / "zenotravel-numeric" / "p01-instance-1.pddl").string());
  ASSERT_TRUE(t.diagnostics.hasErrors());
  const std::string all = t.diagnostics.formatAll();
  EXPECT_NE(all.find("numeric comparison `>=`"), std::string::npos) << all;
  EXPECT_NE(all.find("numeric effect `decrease` on `fuel` is not supported"), std::string::npos)
      << all;
  EXPECT_NE(all.find("this metric is not supported"), std::string::npos) << all;
}

}  // namespace

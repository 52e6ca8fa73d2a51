// The default planner `portfolio` (core/symbolic/src/portfolio.cpp, its
// parts in planner_registry.cpp): it is deterministic for its seed, and on
// a generated family member where the old default `gbfs` runs out of a step
// budget it finds a plan within that budget. Budgets are counted in engine
// steps (one expansion each), never in seconds, so the outcome is the same
// on every machine and under any load.

#include <gtest/gtest.h>

#include <algorithm>

#include "engine.hpp"
#include "families.hpp"
#include "tasp/grounding/grounder.hpp"
#include "tasp/pddl/load.hpp"
#include "tasp/symbolic/planners.hpp"
#include "tasp/validate/plan_file.hpp"
#include "tasp/validate/validator.hpp"

namespace {

using namespace tasp::symbolic;
using namespace tasp::symbolic::detail;
using tasp::testing::families::findFamily;
using tasp::testing::families::Instance;

struct Grounded {
  tasp::pddl::LoadedTask loaded;
  tasp::grounding::GroundingResult ground;
};

Grounded load(const std::string& family, int size, std::uint64_t seed) {
  const Instance in = findFamily(family)->generate(size, seed);
  Grounded g{tasp::pddl::loadTaskFromText(in.domain, "domain.pddl", in.problem, in.name + ".pddl"),
             {}};
  EXPECT_TRUE(g.loaded.ok()) << g.loaded.diagnostics.formatAll();
  g.ground = tasp::grounding::ground(*g.loaded.domain, *g.loaded.problem);
  EXPECT_TRUE(g.ground.task) << g.ground.diagnostics.formatAll();
  return g;
}

// Steps `engine` until it ends or `maxSteps` steps were taken.
Step run(Engine& engine, std::uint64_t maxSteps, std::uint64_t* taken = nullptr) {
  Step r = Step::Continue;
  std::uint64_t i = 0;
  for (; i < maxSteps && r == Step::Continue; ++i) r = engine.step();
  if (taken) *taken = i;
  return r;
}

bool validates(const Grounded& g, const Plan& p) {
  tasp::Diagnostics diags;
  const auto plan = tasp::validate::parsePlan(formatPlan(*g.ground.task, p), "plan", diags);
  return plan && tasp::validate::validatePlan(*g.loaded.domain, *g.loaded.problem, *plan).valid;
}

TEST(Portfolio, IsTheDefaultAndTheOldDefaultKeepsItsName) {
  EXPECT_EQ(defaultPlanner(), "portfolio");
  ASSERT_NE(findPlanner("gbfs"), nullptr);
  EXPECT_TRUE(findPlanner("portfolio")->complete);
  EXPECT_TRUE(findPlanner("portfolio")->completeUnderBound);
}

// The same seed gives the same steps: the same plan after the same number
// of expansions and generations.
TEST(Portfolio, IsDeterministicForItsSeed) {
  const Grounded g = load("pancakes", 2, 1);
  ASSERT_TRUE(g.ground.task);
  auto a = makePortfolio(*g.ground.task, defaultPortfolio(), std::nullopt);
  auto b = makePortfolio(*g.ground.task, defaultPortfolio(), std::nullopt);
  std::uint64_t stepsA = 0, stepsB = 0;
  ASSERT_EQ(run(*a, 1'000'000, &stepsA), Step::Solved);
  ASSERT_EQ(run(*b, 1'000'000, &stepsB), Step::Solved);
  EXPECT_EQ(stepsA, stepsB);
  EXPECT_EQ(a->plan->ops, b->plan->ops);
  EXPECT_EQ(a->statistics().expanded, b->statistics().expanded);
  EXPECT_EQ(a->statistics().generated, b->statistics().generated);
  EXPECT_EQ(a->heuristic(), b->heuristic());
}

// The parts are stepped in turn, each for its slice of steps, each on its
// own states, so a part with slice s that finds a plan in k of its own steps
// makes the portfolio find one within ceil(k / s) rounds of (sum of slices)
// steps. On these members of the tuning split the old default `gbfs` found
// no plan in 10 s (lights-s5-1: 640,192 expansions) and bfws finds one: the
// portfolio must find one within that bound while gbfs has none in it nor
// in kGbfsSteps.
struct Member {
  const char* family;
  int size;
  std::uint64_t seed;
};

class PortfolioWhereGbfsStalls : public ::testing::TestWithParam<Member> {};

TEST_P(PortfolioWhereGbfsStalls, FindsAPlanWithinTheBoundOfItsBfwsPart) {
  const Member m = GetParam();
  const Grounded g = load(m.family, m.size, m.seed);
  ASSERT_TRUE(g.ground.task);
  const Task& task = *g.ground.task;
  const PortfolioConfig cfg = defaultPortfolio();
  std::uint64_t round = 0, bfwsSlice = 0;
  for (const PortfolioPart& p : cfg.parts) {
    round += p.slice;
    if (p.label == "bfws") bfwsSlice = p.slice;
  }
  ASSERT_GT(bfwsSlice, 0U) << "the default has a bfws part";

  auto bfws = makeBfws(task, std::nullopt);
  std::uint64_t k = 0;
  ASSERT_EQ(run(*bfws, 2'000'000, &k), Step::Solved) << "bfws is the part this member needs";
  const std::uint64_t bound = (k + bfwsSlice - 1) / bfwsSlice * round;

  constexpr std::uint64_t kGbfsSteps = 50'000;
  auto gbfs = makePlanner("gbfs", task, SearchOptions{});
  EXPECT_EQ(run(*gbfs, std::max(bound, kGbfsSteps)), Step::Continue)
      << "gbfs (the old default) finds a plan within " << std::max(bound, kGbfsSteps) << " steps";

  auto portfolio = makePortfolio(task, cfg, std::nullopt);
  std::uint64_t taken = 0;
  ASSERT_EQ(run(*portfolio, bound, &taken), Step::Solved) << "no plan in " << bound << " steps";
  EXPECT_TRUE(validates(g, *portfolio->plan));
}

// Ties broken in an order drawn from a seed (a candidate of planner_tune):
// the same seed gives the same search, and the plan is valid.
TEST(LazySearch, TieBreakSeedIsDeterministicAndKeepsPlansValid) {
  const Grounded g = load("vault", 2, 1);
  ASSERT_TRUE(g.ground.task);
  LazyConfig cfg;
  cfg.tieBreakSeed = 3;
  auto a = makeLazySearch(*g.ground.task, cfg);
  auto b = makeLazySearch(*g.ground.task, cfg);
  ASSERT_EQ(run(*a, 1'000'000), Step::Solved);
  ASSERT_EQ(run(*b, 1'000'000), Step::Solved);
  EXPECT_EQ(a->plan->ops, b->plan->ops);
  EXPECT_EQ(a->statistics().expanded, b->statistics().expanded);
  EXPECT_TRUE(validates(g, *a->plan));
}

INSTANTIATE_TEST_SUITE_P(Families, PortfolioWhereGbfsStalls,
                         ::testing::Values(Member{"lights", 5, 1}),
                         [](const ::testing::TestParamInfo<Member>& p) {
                           return std::string(p.param.family) + "_s" +
                                  std::to_string(p.param.size) + "_" + std::to_string(p.param.seed);
                         });

}  // namespace

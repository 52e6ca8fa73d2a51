// core/grounding: reachability, static folding and ADL normalisation.

#include <gtest/gtest.h>

#include <algorithm>

#include "test_tasks.hpp"

namespace {

using tasp::testing::groundText;

bool hasOp(const tasp::symbolic::Task& t, const std::string& name) {
  return std::any_of(t.ops.begin(), t.ops.end(), [&](const auto& o) { return o.name == name; });
}
bool hasFact(const tasp::symbolic::Task& t, const std::string& name) {
  return std::find(t.factNames.begin(), t.factNames.end(), name) != t.factNames.end();
}

TEST(Grounding, OnlyReachableActionsAndStaticsFoldedAway) {
  const char* d = R"((define (domain roads) (:requirements :strips :typing)
    (:types place)
    (:predicates (at ?p - place) (road ?a ?b - place) (visited ?p - place))
    (:action go :parameters (?a ?b - place) :precondition (and (at ?a) (road ?a ?b))
      :effect (and (not (at ?a)) (at ?b) (visited ?b)))))";
  const char* p = R"((define (problem r) (:domain roads) (:objects a b c island - place)
    (:init (at a) (road a b) (road b c) (road c a) (road island a))
    (:goal (visited c))))";
  const auto t = groundText(d, p);
  // `road` is static: no fact of it in the task; `go` only along roads from
  // reachable places: island is never reached, so (go island a) is absent.
  EXPECT_FALSE(hasFact(t, "(road a b)"));
  EXPECT_TRUE(hasOp(t, "(go a b)"));
  EXPECT_TRUE(hasOp(t, "(go c a)"));
  EXPECT_FALSE(hasOp(t, "(go island a)"));
  EXPECT_FALSE(hasOp(t, "(go a c)"));
  EXPECT_EQ(t.ops.size(), 3U);
  EXPECT_FALSE(hasFact(t, "(at island)"));
  EXPECT_EQ(t.goalPos.size(), 1U);
}

TEST(Grounding, EqualityNegationAndConstants) {
  const char* d = R"((define (domain eq) (:requirements :strips :equality :negative-preconditions)
    (:constants home)
    (:predicates (at ?x) (locked))
    (:action move :parameters (?a ?b) :precondition (and (at ?a) (not (= ?a ?b)) (not (locked)))
      :effect (and (not (at ?a)) (at ?b)))
    (:action lock :parameters () :precondition (at home) :effect (locked))))";
  const char* p =
      R"((define (problem e) (:domain eq) (:objects x y) (:init (at x)) (:goal (at home))))";
  const auto t = groundText(d, p);
  EXPECT_FALSE(hasOp(t, "(move x x)"));
  EXPECT_TRUE(hasOp(t, "(move x home)"));
  EXPECT_TRUE(hasOp(t, "(lock)"));
  for (const auto& o : t.ops) {
    if (o.name.rfind("(move", 0) == 0) {
      EXPECT_EQ(o.preNeg.size(), 1U) << o.name;
    }
  }
}

TEST(Grounding, DisjunctionSplitsIntoOneOperatorPerDisjunct) {
  const char* d = R"((define (domain dis) (:requirements :adl)
    (:predicates (a) (b) (c) (g))
    (:action go :parameters () :precondition (or (a) (and (b) (c)) (imply (a) (b)))
      :effect (g))))";
  const char* p = R"((define (problem q) (:domain dis) (:init (a) (b)) (:goal (g))))";
  const auto t = groundText(d, p);
  // No effect mentions a, b or c: all three are static, a is initially
  // true, so the disjunction folds to true and `go` has no precondition.
  ASSERT_EQ(t.ops.size(), 1U);
  EXPECT_TRUE(t.ops[0].prePos.empty());
}

TEST(Grounding, DisjunctionOverFluentsKeepsEachBranch) {
  const char* d = R"((define (domain dis2) (:requirements :adl)
    (:predicates (a) (b) (g))
    (:action flip-a :parameters () :precondition (b) :effect (and (a) (not (b))))
    (:action flip-b :parameters () :precondition (a) :effect (and (b) (not (a))))
    (:action go :parameters () :precondition (or (a) (b)) :effect (g))))";
  const char* p = R"((define (problem q) (:domain dis2) (:init (a)) (:goal (g))))";
  const auto t = groundText(d, p);
  EXPECT_EQ(
      std::count_if(t.ops.begin(), t.ops.end(), [](const auto& o) { return o.name == "(go)"; }), 2);
}

TEST(Grounding, ExistentialBecomesAParameterAndForallExpands) {
  const char* d = R"((define (domain q) (:requirements :adl :typing)
    (:types box)
    (:predicates (full ?b - box) (done) (ready))
    (:action finish :parameters ()
      :precondition (and (exists (?b - box) (full ?b)) (forall (?b - box) (not (full ?b))))
      :effect (done))
    (:action fill :parameters (?b - box) :precondition (ready) :effect (full ?b))
    (:action check :parameters () :precondition (forall (?b - box) (full ?b)) :effect (ready))))";
  const char* p = R"((define (problem q1) (:domain q) (:objects b1 b2 - box) (:init (ready))
    (:goal (done))))";
  const auto t = groundText(d, p);
  // finish needs some full box and no full box: contradictory in every
  // instance, so it is dropped.
  EXPECT_FALSE(hasOp(t, "(finish)"));
  // check needs both boxes full: one operator with two positive preconditions.
  const auto it =
      std::find_if(t.ops.begin(), t.ops.end(), [](const auto& o) { return o.name == "(check)"; });
  ASSERT_NE(it, t.ops.end());
  EXPECT_EQ(it->prePos.size(), 2U);
}

TEST(Grounding, ConditionalEffectsUnderForall) {
  const char* d = R"((define (domain lift) (:requirements :adl :typing)
    (:types floor person)
    (:predicates (lift-at ?f - floor) (in ?p - person) (at ?p - person ?f - floor))
    (:action move :parameters (?f ?g - floor) :precondition (lift-at ?f)
      :effect (and (not (lift-at ?f)) (lift-at ?g)
        (forall (?p - person) (when (in ?p) (and (not (at ?p ?f)) (at ?p ?g))))))
    (:action board :parameters (?p - person ?f - floor) :precondition (and (lift-at ?f) (at ?p ?f))
      :effect (in ?p))))";
  const char* p = R"((define (problem l) (:domain lift) (:objects f1 f2 - floor p1 p2 - person)
    (:init (lift-at f1) (at p1 f1)) (:goal (at p1 f2))))";
  const auto t = groundText(d, p);
  EXPECT_TRUE(t.hasConditionalEffects());
  const auto it = std::find_if(t.ops.begin(), t.ops.end(),
                               [](const auto& o) { return o.name == "(move f1 f2)"; });
  ASSERT_NE(it, t.ops.end());
  // p2 is never in the lift (never at any floor): only p1's effect remains.
  ASSERT_EQ(it->conditional.size(), 1U);
  EXPECT_EQ(t.factNames[it->conditional[0].condPos[0]], "(in p1)");
  EXPECT_FALSE(hasFact(t, "(in p2)"));
}

TEST(Grounding, ActionCostsFromStaticFunctions) {
  const char* d = R"((define (domain c) (:requirements :typing :action-costs)
    (:types n) (:predicates (at ?x - n))
    (:functions (total-cost) - number (dist ?a ?b - n) - number)
    (:action go :parameters (?a ?b - n) :precondition (at ?a)
      :effect (and (not (at ?a)) (at ?b) (increase (total-cost) (dist ?a ?b))))))";
  const char* p = R"((define (problem c1) (:domain c) (:objects x y - n)
    (:init (at x) (= (dist x y) 7) (= (dist y x) 3) (= (dist x x) 0) (= (dist y y) 0))
    (:goal (at y)) (:metric minimize (total-cost))))";
  const auto t = groundText(d, p);
  EXPECT_FALSE(t.unitCost);
  for (const auto& o : t.ops) {
    if (o.name == "(go x y)") {
      EXPECT_EQ(o.cost, 7);
    }
    if (o.name == "(go y x)") {
      EXPECT_EQ(o.cost, 3);
    }
  }
}

TEST(Grounding, MissingCostValueIsALocatedError) {
  const char* d = R"((define (domain c) (:requirements :action-costs)
    (:predicates (at ?x)) (:functions (total-cost) (dist ?a ?b))
    (:action go :parameters (?a ?b) :precondition (at ?a)
      :effect (and (not (at ?a)) (at ?b) (increase (total-cost) (dist ?a ?b))))))";
  const char* p = R"((define (problem c1) (:domain c) (:objects x y) (:init (at x) (= (dist x y) 1))
    (:goal (at y))))";
  auto loaded = tasp::pddl::loadTaskFromText(d, "d.pddl", p, "p.pddl");
  ASSERT_TRUE(loaded.ok());
  auto g = tasp::grounding::ground(*loaded.domain, *loaded.problem);
  EXPECT_FALSE(g.task);
  EXPECT_NE(g.diagnostics.formatAll().find("no value for `(dist x x)`"), std::string::npos)
      << g.diagnostics.formatAll();
}

TEST(Grounding, GoalFoldingToFalseMarksTheTaskImpossible) {
  const char* d = R"((define (domain s) (:requirements :strips) (:predicates (p) (q))
    (:action a :parameters () :precondition (p) :effect (not (p)))))";
  const char* p = R"((define (problem s1) (:domain s) (:init (p)) (:goal (q))))";
  const auto t = groundText(d, p);
  EXPECT_TRUE(t.goalImpossible);
}

TEST(Grounding, DisjunctiveGoalCompilesToAnArtificialGoalAction) {
  const char* d = R"((define (domain s) (:requirements :adl) (:predicates (p) (q) (r))
    (:action mk-p :parameters () :precondition (r) :effect (p))
    (:action mk-q :parameters () :precondition (r) :effect (q))))";
  const char* p = R"((define (problem s1) (:domain s) (:init (r)) (:goal (or (p) (q)))))";
  const auto t = groundText(d, p);
  EXPECT_EQ(std::count_if(t.ops.begin(), t.ops.end(), [](const auto& o) { return o.artificial; }),
            2);
  ASSERT_EQ(t.goalPos.size(), 1U);
}

TEST(Grounding, CancelledBeforeStartReturnsNoTask) {
  tasp::StopSource stop;
  stop.requestStop();
  auto loaded = tasp::pddl::loadTaskFromText(tasp::testing::kBlocks, "d.pddl",
                                             tasp::testing::kSussman, "p.pddl");
  ASSERT_TRUE(loaded.ok());
  auto g = tasp::grounding::ground(*loaded.domain, *loaded.problem,
                                   tasp::Budget().withToken(stop.token()));
  EXPECT_FALSE(g.task);
  EXPECT_EQ(g.stopped, tasp::StopReason::Cancelled);
}

}  // namespace

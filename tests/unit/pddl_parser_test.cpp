// core/pddl: what the parser builds from well-formed input, and that hostile
// input ends in a located error rather than a crash (run under ASan/UBSan).

#include <gtest/gtest.h>

#include <random>

#include "tasp/pddl/checker.hpp"
#include "tasp/pddl/load.hpp"
#include "tasp/pddl/parser.hpp"

namespace {

using namespace tasp::pddl;
using tasp::Diagnostics;

const char* kDomain = R"(
; Comments and UPPER case are fine.
(DEFINE (DOMAIN Logistics-Lite)
  (:requirements :strips :typing :equality :adl)
  (:types truck plane - vehicle  package vehicle - object  city place)
  (:constants HQ - place)
  (:predicates (at ?v - (either vehicle package) ?p - place) (in ?p - package ?v - vehicle)
               (link ?a ?b - place))
  (:action Drive
    :parameters (?t - truck ?from ?to - place)
    :precondition (and (at ?t ?from) (link ?from ?to) (not (= ?from ?to)))
    :effect (and (not (at ?t ?from)) (at ?t ?to)
                 (forall (?p - package) (when (in ?p ?t) (and (not (at ?p ?from)) (at ?p ?to)))))))
)";

TEST(PddlParser, BuildsTheDomainLowerCasedWithRanges) {
  Diagnostics diags;
  auto d = parseDomain(kDomain, "d.pddl", diags);
  ASSERT_TRUE(d);
  EXPECT_FALSE(diags.hasErrors()) << diags.formatAll();
  EXPECT_EQ(d->name.text, "logistics-lite");
  ASSERT_EQ(d->types.size(), 6U);
  EXPECT_EQ(d->types[0].name.text, "truck");
  ASSERT_TRUE(d->types[0].parent);
  EXPECT_EQ(d->types[0].parent->text, "vehicle");
  EXPECT_FALSE(d->types[4].parent);  // city: implicit object
  ASSERT_EQ(d->constants.size(), 1U);
  EXPECT_EQ(d->constants[0].name.text, "hq");
  ASSERT_EQ(d->predicates.size(), 3U);
  ASSERT_EQ(d->predicates[0].params[0].types.size(), 2U);        // either
  EXPECT_EQ(d->predicates[2].params[0].types[0].text, "place");  // `?a ?b - place`
  ASSERT_EQ(d->actions.size(), 1U);
  const ActionDecl& a = d->actions[0];
  EXPECT_EQ(a.name.text, "drive");
  EXPECT_EQ(a.name.range.begin.line, 9U);
  EXPECT_EQ(a.name.range.begin.col, 12U);
  ASSERT_EQ(a.params.size(), 3U);
  EXPECT_EQ(a.precondition.kind, FormulaKind::And);
  ASSERT_EQ(a.precondition.children.size(), 3U);
  EXPECT_EQ(a.precondition.children[2].kind, FormulaKind::Not);
  EXPECT_EQ(a.precondition.children[2].children[0].kind, FormulaKind::Equals);
  ASSERT_EQ(a.effect.children.size(), 3U);
  EXPECT_EQ(a.effect.children[0].kind, EffectKind::Delete);
  EXPECT_EQ(a.effect.children[2].kind, EffectKind::Forall);
  EXPECT_EQ(a.effect.children[2].children[0].kind, EffectKind::When);
}

TEST(PddlParser, CheckerAcceptsAValidTaskAndReportsEveryError) {
  const std::string problem = R"((define (problem p) (:domain logistics-lite)
    (:objects t1 - truck a b - place pk - package)
    (:init (at t1 a) (link a b) (in pk t1))
    (:goal (and (at pk b)))))";
  auto ok = loadTaskFromText(kDomain, "d.pddl", problem, "p.pddl");
  EXPECT_TRUE(ok.ok()) << ok.diagnostics.formatAll();

  const std::string broken = R"((define (problem p) (:domain logistics-lite)
    (:objects t1 - truck a b - place)
    (:init (at t1 zz) (link a) (nope a))
    (:goal (at ?x b))))";
  auto bad = loadTaskFromText(kDomain, "d.pddl", broken, "p.pddl");
  ASSERT_TRUE(bad.diagnostics.hasErrors());
  const std::string all = bad.diagnostics.formatAll();
  EXPECT_NE(all.find("p.pddl:3:19: error: undefined object `zz`"), std::string::npos) << all;
  EXPECT_NE(all.find("p.pddl:3:23: error: wrong number of arguments for predicate `link`"),
            std::string::npos)
      << all;
  EXPECT_NE(all.find("p.pddl:3:33: error: undefined predicate `nope`"), std::string::npos) << all;
  EXPECT_NE(all.find("p.pddl:4:16: error: unbound variable `?x`"), std::string::npos) << all;
}

TEST(PddlParser, ActionCostsAndMetricAreRead) {
  const std::string d = R"((define (domain c) (:requirements :action-costs)
    (:predicates (p) (q ?x)) (:functions (total-cost) - number (w ?x))
    (:action a :parameters (?x) :precondition (q ?x)
      :effect (and (p) (increase (total-cost) (w ?x)) (increase (total-cost) 2)))))";
  const std::string p = R"((define (problem c1) (:domain c) (:objects o)
    (:init (q o) (= (w o) 5) (= (total-cost) 0)) (:goal (p)) (:metric minimize (total-cost))))";
  auto t = loadTaskFromText(d, "d.pddl", p, "p.pddl");
  ASSERT_TRUE(t.ok()) << t.diagnostics.formatAll();
  EXPECT_TRUE(t.domain->usesActionCosts());
  EXPECT_TRUE(t.problem->hasMetric);
  ASSERT_EQ(t.problem->initValues.size(), 2U);
  EXPECT_EQ(t.problem->initValues[0].value, 5);
  const auto& eff = t.domain->actions[0].effect.children;
  ASSERT_EQ(eff.size(), 3U);
  EXPECT_EQ(eff[1].kind, EffectKind::IncreaseCost);
  EXPECT_FALSE(eff[1].cost.isNumber);
  EXPECT_EQ(eff[2].cost.number, 2);
}

TEST(PddlParser, RecoversAndReportsSeveralErrorsInOneRun) {
  const std::string d = R"((define (domain r) (:requirements :strips :bogus)
    (:predicates (p ?x) (p))
    (:action a :parameters (?x) :precondition (and (p ?x ?x) (q)) :effect (r ?y))
    (:action a :parameters () :effect (p))))";
  Diagnostics diags;
  auto dom = parseDomain(d, "r.pddl", diags);
  ASSERT_TRUE(dom);
  checkDomain(*dom, diags);
  EXPECT_GE(diags.errorCount(), 6U) << diags.formatAll();
}

// ---- hostile input: never a crash, always a located error ---------------

void expectCleanError(const std::string& text) {
  Diagnostics diags;
  auto d = parseDomain(text, "x.pddl", diags);
  if (d) checkDomain(*d, diags);
  ASSERT_TRUE(diags.hasErrors());
  EXPECT_LE(diags.errorCount(), kMaxErrorsPerFile + 1);
  for (const auto& e : diags.all()) {
    EXPECT_LT(e.message.size(), 400U);
    EXPECT_EQ(e.format().rfind("x.pddl", 0), 0U);
  }
}

TEST(PddlHostileInput, DeepNestingOf100kParentheses) {
  std::string s = "(define (domain d) (:predicates (p)) (:action a :parameters () :precondition ";
  s += std::string(100000, '(') + "p" + std::string(100000, ')') + "))";
  Diagnostics diags;
  auto d = parseDomain(s, "x.pddl", diags);
  ASSERT_TRUE(diags.hasErrors());
  EXPECT_NE(diags.formatAll().find("nested deeper than"), std::string::npos);
  expectCleanError(s);
  expectCleanError(std::string(100000, '('));
  expectCleanError(std::string(100000, ')'));
}

TEST(PddlHostileInput, HugeIdentifier) {
  std::string s = "(define (domain " + std::string(1 << 20, 'x') + "))";
  Diagnostics diags;
  parseDomain(s, "x.pddl", diags);
  ASSERT_TRUE(diags.hasErrors());
  EXPECT_NE(diags.formatAll().find("name of 1048576 characters"), std::string::npos);
  expectCleanError(s);
}

TEST(PddlHostileInput, BinaryGarbage) {
  std::mt19937 rng(7);
  for (int round = 0; round < 20; ++round) {
    std::string s(4096, '\0');
    for (auto& c : s) c = static_cast<char>(rng() & 0xff);
    expectCleanError(s);
  }
}

TEST(PddlHostileInput, EveryTruncationOfARealDomain) {
  const std::string full = kDomain;
  for (std::size_t n = 0; n + 1 < full.size(); n += 7) {
    const std::string cut = full.substr(0, n);
    Diagnostics diags;
    auto d = parseDomain(cut, "x.pddl", diags);
    if (d) checkDomain(*d, diags);
    // A prefix that ends inside the define form must be an error.
    if (n > 40) {
      EXPECT_TRUE(diags.hasErrors()) << "prefix of " << n << " bytes accepted";
    }
  }
}

}  // namespace

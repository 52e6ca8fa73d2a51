#pragma once
// Small tasks written inline for the grounding and search tests.

#include <gtest/gtest.h>

#include <string>

#include "tasp/grounding/grounder.hpp"
#include "tasp/pddl/load.hpp"

namespace tasp::testing {

inline symbolic::Task groundText(const std::string& domain, const std::string& problem) {
  auto loaded = pddl::loadTaskFromText(domain, "d.pddl", problem, "p.pddl");
  EXPECT_TRUE(loaded.ok()) << loaded.diagnostics.formatAll();
  if (!loaded.ok()) return {};
  auto g = grounding::ground(*loaded.domain, *loaded.problem);
  EXPECT_TRUE(g.task) << g.diagnostics.formatAll();
  return g.task ? *g.task : symbolic::Task{};
}

inline const char* kBlocks = R"((define (domain blocks) (:requirements :strips)
  (:predicates (on ?x ?y) (ontable ?x) (clear ?x) (handempty) (holding ?x))
  (:action pick-up :parameters (?x)
    :precondition (and (clear ?x) (ontable ?x) (handempty))
    :effect (and (not (ontable ?x)) (not (clear ?x)) (not (handempty)) (holding ?x)))
  (:action put-down :parameters (?x) :precondition (holding ?x)
    :effect (and (not (holding ?x)) (clear ?x) (handempty) (ontable ?x)))
  (:action stack :parameters (?x ?y) :precondition (and (holding ?x) (clear ?y))
    :effect (and (not (holding ?x)) (not (clear ?y)) (clear ?x) (handempty) (on ?x ?y)))
  (:action unstack :parameters (?x ?y) :precondition (and (on ?x ?y) (clear ?x) (handempty))
    :effect (and (holding ?x) (clear ?y) (not (clear ?x)) (not (handempty)) (not (on ?x ?y))))))";

// Sussman anomaly: C on A, B on table; goal A on B on C. Optimal: 6 steps.
inline const char* kSussman = R"((define (problem sussman) (:domain blocks)
  (:objects a b c)
  (:init (on c a) (ontable a) (ontable b) (clear c) (clear b) (handempty))
  (:goal (and (on a b) (on b c)))))";

}  // namespace tasp::testing

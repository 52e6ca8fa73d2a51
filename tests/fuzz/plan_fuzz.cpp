// libFuzzer target: the IPC plan-file parser and the validator replaying the
// parsed plan on a fixed small task.
#include <cstddef>
#include <cstdint>
#include <string>

#include "tasp/pddl/load.hpp"
#include "tasp/validate/plan_file.hpp"
#include "tasp/validate/validator.hpp"

namespace {
const char* kDomain = R"((define (domain b) (:requirements :adl)
  (:predicates (on ?x ?y) (clear ?x) (hand))
  (:action move :parameters (?x ?y)
    :precondition (and (clear ?x) (clear ?y) (not (= ?x ?y)) (forall (?z) (not (on ?z ?x))))
    :effect (and (on ?x ?y) (not (clear ?y)) (forall (?z) (when (on ?x ?z) (clear ?z)))))))";
const char* kProblem = R"((define (problem p) (:domain b) (:objects a b c)
  (:init (clear a) (clear b) (clear c)) (:goal (and (on a b) (on b c)))))";
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const auto task = tasp::pddl::loadTaskFromText(kDomain, "d.pddl", kProblem, "p.pddl");
  const std::string text(reinterpret_cast<const char*>(data), size);
  tasp::Diagnostics diags;
  auto plan = tasp::validate::parsePlan(text, "plan", diags);
  if (plan && task.ok()) (void)tasp::validate::validatePlan(*task.domain, *task.problem, *plan);
  return 0;
}

#pragma once
// core/validate plan files: read and write plans in the IPC format that
// planners print and validators (VAL, the studio) read:
//
//   (pick-up a)
//   (stack a b)
//   ; cost = 2 (unit cost)
//
// The plan is kept as plain names, not resolved against a domain, so the
// validator can report "unknown action" with the step's own location instead
// of the parser refusing the file.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "tasp/common/diagnostics.hpp"

namespace tasp::validate {

struct PlanStep {
  std::string action;             // lower-cased (PDDL names are case-insensitive)
  std::vector<std::string> args;  // lower-cased
  SourceRange range;              // from '(' to one past ')'
};

struct Plan {
  std::string file;  // path as given, used in diagnostics
  std::vector<PlanStep> steps;
};

// Errors (unbalanced or unmatched parentheses, nested lists, empty steps,
// text outside parentheses, control characters) are reported to `diags`
// with their line and column; any error makes the result nullopt. Scanning
// is iterative and the number of messages is capped, so hostile input
// (binary data, huge files) can neither overflow the stack nor flood `diags`.
std::optional<Plan> parsePlan(std::string_view text, const std::string& file, Diagnostics& diags);

// One `(action arg ...)` line per step, each ending in '\n'.
std::string formatPlan(const std::vector<PlanStep>& steps);

// `(action arg ...)` without a newline, as used in messages.
std::string formatStep(const PlanStep& step);

}  // namespace tasp::validate

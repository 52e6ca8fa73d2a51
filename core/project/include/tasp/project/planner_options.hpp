#pragma once
// The planner settings described as data: key (as in the project file's
// `planner:` mapping), kind, range, default and help text. The studio
// generates its settings form from this table, and get/set by key let a
// form, a script or a test change one setting without knowing the struct.
#include <optional>
#include <string>
#include <vector>

#include "tasp/project/project.hpp"

namespace tasp::project {

struct PlannerOption {
  enum class Kind { Number, Integer, Boolean, Choice } kind = Kind::Number;
  std::string key;          // "time_limit"
  std::string label;        // "Time limit (s)"
  std::string help;         // one sentence
  double min = 0, max = 0;  // Number and Integer: the accepted range (inclusive)
  // Choice: a name from a list the caller knows (task or motion planners:
  // core/project does not see those tables, the caller fills them in).
  std::string choicesOf;  // "task_planners" | "motion_planners"
};

const std::vector<PlannerOption>& plannerOptions();

// The value as the project file writes it ("60", "true", "gbfs").
std::string optionValue(const PlannerSettings& settings, const std::string& key);
// Sets one setting from its text; an error in words when the key is unknown
// or the value is out of range or not of the option's kind.
std::optional<std::string> setOptionValue(PlannerSettings& settings, const std::string& key,
                                          const std::string& value);

}  // namespace tasp::project

#include "tasp/symbolic/task.hpp"

namespace tasp::symbolic {

bool Task::hasConditionalEffects() const {
  for (const auto& op : ops) {
    if (!op.conditional.empty()) return true;
  }
  return false;
}

bool Task::hasNegativeConditions() const {
  if (!goalNeg.empty()) return true;
  for (const auto& op : ops) {
    if (!op.preNeg.empty()) return true;
    for (const auto& ce : op.conditional) {
      if (!ce.condNeg.empty()) return true;
    }
  }
  return false;
}

Cost planCost(const Task& task, const std::vector<OpId>& ops) {
  Cost c = 0;
  for (OpId o : ops) c += task.ops[o].cost;
  return c;
}

std::string formatPlan(const Task& task, const Plan& plan) {
  std::string out;
  for (OpId o : plan.ops) {
    const Operator& op = task.ops[o];
    if (op.artificial) continue;
    out += op.name;
    out += '\n';
  }
  out += "; cost = " + std::to_string(plan.cost) +
         (task.unitCost ? " (unit cost)\n" : " (general cost)\n");
  return out;
}

}  // namespace tasp::symbolic

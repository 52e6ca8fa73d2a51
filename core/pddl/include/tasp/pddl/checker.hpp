#pragma once
// core/pddl semantic checks: undefined or duplicate names, arity, unknown
// types, unbound variables, objects of the wrong type. Reports everything it
// finds; never stops at the first error.

#include "tasp/common/diagnostics.hpp"
#include "tasp/pddl/ast.hpp"

namespace tasp::pddl {

void checkDomain(const Domain& domain, Diagnostics& diags);
void checkProblem(const Domain& domain, const Problem& problem, Diagnostics& diags);

}  // namespace tasp::pddl

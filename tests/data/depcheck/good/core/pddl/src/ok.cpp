// Fixture for the module dependency check: pddl may include common.
#include "tasp/common/diagnostics.hpp"
#include "tasp/pddl/ast.hpp"

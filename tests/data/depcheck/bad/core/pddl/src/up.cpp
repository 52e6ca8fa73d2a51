// Fixture for the module dependency check: pddl must not include grounding.
#include "tasp/grounding/grounder.hpp"

tasp_core_module(NAME grounding
  SOURCES src/grounder.cpp
  DEPENDS common pddl symbolic)

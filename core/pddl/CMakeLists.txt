tasp_core_module(NAME pddl
  SOURCES src/sexpr.cpp src/parser.cpp src/model.cpp src/checker.cpp src/load.cpp
  DEPENDS common)

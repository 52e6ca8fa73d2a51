tasp_core_module(NAME symbolic
  SOURCES src/task.cpp src/state.cpp src/heuristics.cpp src/landmarks.cpp src/search.cpp
  DEPENDS common)

tasp_core_module(NAME symbolic
  SOURCES src/task.cpp src/state.cpp src/heuristics.cpp src/landmarks.cpp src/mutex.cpp
          src/search.cpp src/bfws.cpp
  DEPENDS common)

# One algorithm per file: the heuristics (blind, hmax: h^max and h^add, ff,
# lmcut over the shared relaxation), landmarks, h^2 mutexes, and one engine
# per search (lazy_search, eager_search, bfws, ehc, anytime, portfolio), each planner and
# heuristic registered once (planner_registry, heuristic_registry).
tasp_core_module(NAME symbolic
  SOURCES src/task.cpp src/state.cpp
          src/relaxation.cpp src/blind.cpp src/hmax.cpp src/ff.cpp src/lmcut.cpp
          src/heuristic_registry.cpp src/landmarks.cpp src/mutex.cpp
          src/lazy_search.cpp src/eager_search.cpp src/bfws.cpp src/ehc.cpp src/anytime.cpp src/portfolio.cpp
          src/planner_registry.cpp src/search.cpp
  DEPENDS common)

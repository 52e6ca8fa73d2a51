tasp_core_module(NAME common
  SOURCES src/diagnostics.cpp src/budget.cpp src/files.cpp src/isolated_call.cpp)

tasp_core_module(NAME validate SOURCES src/plan_file.cpp src/validator.cpp DEPENDS common pddl)

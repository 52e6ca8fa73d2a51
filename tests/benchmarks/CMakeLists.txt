# Benchmarks print figures; they assert nothing and are not CTest tests.
# Build Release: cmake --preset release && cmake --build build/release --target geometry_bench
find_package(fcl REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
add_executable(geometry_bench geometry_bench.cpp)
target_link_libraries(geometry_bench PRIVATE tasp_build_flags tasp::motion tasp::collision tasp::scene
                      fcl Eigen3::Eigen)
target_compile_definitions(geometry_bench PRIVATE TASP_MODELS="${CMAKE_SOURCE_DIR}/projects/models"
                                                   TASP_PROJECTS="${CMAKE_SOURCE_DIR}/projects")

# TASP planning: shipped projects over seeds, and the generated Spot family.
# cmake --build --preset release --target tamp_bench && build/release/tests/benchmarks/tamp_bench
add_executable(tamp_bench tamp_bench.cpp)
target_link_libraries(tamp_bench PRIVATE tasp_build_flags tasp::tamp tasp::project tasp::scene
                      tasp_project_families)
target_compile_definitions(tamp_bench PRIVATE TASP_PROJECTS="${CMAKE_SOURCE_DIR}/projects")

# The task planner's candidate configurations on the generated families
# (tests/families), built from core/symbolic's internal factories: how the
# default planner was chosen (docs/benchmarks.md). Figures only.
#   cmake --build --preset release --target planner_tune && build/release/tests/benchmarks/planner_tune
add_executable(planner_tune planner_tune.cpp)
target_link_libraries(planner_tune PRIVATE tasp_build_flags tasp::symbolic tasp::grounding
                      tasp::validate tasp::pddl tasp_test_families)
target_include_directories(planner_tune PRIVATE ${CMAKE_SOURCE_DIR}/core/symbolic/src)

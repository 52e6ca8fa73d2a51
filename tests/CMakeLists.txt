find_package(GTest REQUIRED)
include(GoogleTest)

add_subdirectory(support)
add_subdirectory(families)
add_subdirectory(unit)
add_subdirectory(integration)
add_subdirectory(benchmarks)
if(TASP_BUILD_STUDIO)
  add_subdirectory(studio)
endif()

# The module dependency check itself: a clean fixture passes, a fixture with
# a backward include and a Qt include fails naming both.
add_test(NAME DependencyCheck.AcceptsAllowedIncludes
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR}/tests/data/depcheck/good
                 -P ${CMAKE_SOURCE_DIR}/cmake/CheckModuleDependencies.cmake)
add_test(NAME DependencyCheck.RejectsBackwardAndQtIncludes
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR}/tests/data/depcheck/bad
                 -P ${CMAKE_SOURCE_DIR}/cmake/CheckModuleDependencies.cmake)
set_tests_properties(DependencyCheck.RejectsBackwardAndQtIncludes PROPERTIES
  PASS_REGULAR_EXPRESSION "qt.cpp: includes <QString>: no Qt.*up.cpp: includes <tasp/grounding/grounder.hpp>.*heavy.hpp: includes <Eigen/Core>: third-party")
# The verifier's per-module rules: only the skill data headers, no calls.
add_test(NAME DependencyCheck.RejectsVerifierHeadersAndCallsOutsideItsAllowList
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR}/tests/data/depcheck/bad
                 -P ${CMAKE_SOURCE_DIR}/cmake/CheckModuleDependencies.cmake)
set_tests_properties(DependencyCheck.RejectsVerifierHeadersAndCallsOutsideItsAllowList PROPERTIES
  PASS_REGULAR_EXPRESSION "reuse.cpp: includes <tasp/skills/refine.hpp>: core/verify.*envelope.hpp.*reuse.cpp: `[^`]*bindArguments")
# The headless CLI: no Qt header, and of the report's plots only the
# Qt-free report_plots.hpp.
add_test(NAME DependencyCheck.RejectsQtInTheCli
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR}/tests/data/depcheck/bad
                 -P ${CMAKE_SOURCE_DIR}/cmake/CheckModuleDependencies.cmake)
set_tests_properties(DependencyCheck.RejectsQtInTheCli PROPERTIES
  PASS_REGULAR_EXPRESSION "plots.cpp: includes <QImage>: no Qt or OpenSceneGraph in app/cli.*plots.cpp: includes <tasp/report_plots/report_charts.hpp>: app/cli.*may include only")

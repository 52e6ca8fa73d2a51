# Qt Test suites for the studio, run in an X server (run-gui-test.sh).
find_package(Qt6 REQUIRED COMPONENTS Test)
# tasp_gui_test(NAME <name> SOURCES ... [LIBS ...]): one Qt Test executable,
# registered with CTest under the label `gui`.
function(tasp_gui_test)
  cmake_parse_arguments(T "" "NAME" "SOURCES;LIBS" ${ARGN})
  add_executable(${T_NAME} ${T_SOURCES})
  set_target_properties(${T_NAME} PROPERTIES AUTOMOC ON)
  target_link_libraries(${T_NAME} PRIVATE tasp::widgets Qt6::Test tasp_build_flags ${T_LIBS})
  target_compile_definitions(${T_NAME} PRIVATE TASP_PROJECTS="${CMAKE_SOURCE_DIR}/projects"
                             TASP_TEST_DATA="${CMAKE_SOURCE_DIR}/tests/data"
                             TASP_ARTIFACTS="${CMAKE_BINARY_DIR}/gui-artifacts")
  add_test(NAME ${T_NAME} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run-gui-test.sh
           $<TARGET_FILE:${T_NAME}>)
  set_tests_properties(${T_NAME} PROPERTIES LABELS gui TIMEOUT 600)
endfunction()
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/gui-artifacts)

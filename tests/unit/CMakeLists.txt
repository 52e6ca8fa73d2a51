# One executable per core module; tests are discovered into CTest.
function(tasp_unit_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE tasp_build_flags ${T_LIBS} GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE TASP_TEST_DATA="${CMAKE_SOURCE_DIR}/tests/data")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

tasp_unit_test(validate_test SOURCES validate_test.cpp LIBS tasp::validate tasp::pddl)

# One executable per core module; tests are discovered into CTest.
function(tasp_unit_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE tasp_build_flags ${T_LIBS} GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE TASP_TEST_DATA="${CMAKE_SOURCE_DIR}/tests/data")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

tasp_unit_test(validate_test SOURCES validate_test.cpp LIBS tasp::validate tasp::pddl)
tasp_unit_test(pddl_bad_corpus_test SOURCES pddl_bad_corpus_test.cpp LIBS tasp::pddl)
tasp_unit_test(pddl_parser_test SOURCES pddl_parser_test.cpp LIBS tasp::pddl)
tasp_unit_test(grounding_test SOURCES grounding_test.cpp LIBS tasp::grounding tasp::pddl)
tasp_unit_test(search_test SOURCES search_test.cpp LIBS tasp::symbolic tasp::grounding tasp::pddl)

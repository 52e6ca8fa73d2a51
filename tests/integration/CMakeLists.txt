add_executable(cli_test cli_test.cpp)
target_link_libraries(cli_test PRIVATE tasp_build_flags GTest::gtest_main)
target_compile_definitions(cli_test PRIVATE TASP_CLI="$<TARGET_FILE:tasp>"
                                            TASP_TEST_DATA="${CMAKE_SOURCE_DIR}/tests/data")
add_dependencies(cli_test tasp)
gtest_discover_tests(cli_test DISCOVERY_TIMEOUT 60)

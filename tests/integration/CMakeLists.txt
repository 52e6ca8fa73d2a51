add_executable(cli_test cli_test.cpp)
target_link_libraries(cli_test PRIVATE tasp_build_flags GTest::gtest_main)
target_compile_definitions(cli_test PRIVATE TASP_CLI="$<TARGET_FILE:tasp>"
                                            TASP_SANITIZED=$<BOOL:${TASP_SANITIZE}>
                                            TASP_TEST_DATA="${CMAKE_SOURCE_DIR}/tests/data")
add_dependencies(cli_test tasp)
gtest_discover_tests(cli_test DISCOVERY_TIMEOUT 60)

# The IPC sweep runs in optimised builds only: under ASan/UBSan it would take
# most of the CI budget. CI runs it in the release configuration.
if(NOT TASP_SANITIZE)
  add_executable(ipc_test ipc_test.cpp)
  target_link_libraries(ipc_test PRIVATE tasp_build_flags tasp::grounding tasp::validate
                        tasp::symbolic tasp::pddl GTest::gtest_main)
  target_compile_definitions(ipc_test PRIVATE TASP_TEST_DATA="${CMAKE_SOURCE_DIR}/tests/data")
  gtest_discover_tests(ipc_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 1500 LABELS ipc)
endif()

find_package(nlohmann_json 3 REQUIRED)
add_executable(geometry_cli_test geometry_cli_test.cpp)
target_link_libraries(geometry_cli_test PRIVATE tasp_build_flags GTest::gtest_main nlohmann_json::nlohmann_json
                      tasp::verify tasp::tamp)
target_compile_definitions(geometry_cli_test PRIVATE TASP_CLI="$<TARGET_FILE:tasp>"
                                                     TASP_TEST_DATA="${CMAKE_SOURCE_DIR}/tests/data"
                                                     TASP_PROJECTS="${CMAKE_SOURCE_DIR}/projects")
add_dependencies(geometry_cli_test tasp)
gtest_discover_tests(geometry_cli_test DISCOVERY_TIMEOUT 60)

# The TASP loop on the shipped projects (fewer seeds under the sanitizers).
add_executable(tamp_test tamp_test.cpp)
target_link_libraries(tamp_test PRIVATE tasp_build_flags tasp::tamp tasp::verify tasp::project
                      tasp::scene GTest::gtest_main)
target_compile_definitions(tamp_test PRIVATE TASP_PROJECTS="${CMAKE_SOURCE_DIR}/projects"
                                             TASP_TEST_DATA="${CMAKE_SOURCE_DIR}/tests/data"
                                             TASP_SANITIZED=$<BOOL:${TASP_SANITIZE}>
                                             TASP_EXAMPLE_SKILL="$<TARGET_FILE:tasp-example-skill>")
add_dependencies(tamp_test tasp-example-skill)
gtest_discover_tests(tamp_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)

# The teaching projects (panda-sussman, obstacle-first, cupboard-fetch).
add_executable(teaching_projects_test teaching_projects_test.cpp)
target_link_libraries(teaching_projects_test PRIVATE tasp_build_flags tasp::tamp tasp::verify
                      tasp::project tasp::scene GTest::gtest_main)
target_compile_definitions(teaching_projects_test PRIVATE TASP_PROJECTS="${CMAKE_SOURCE_DIR}/projects"
                                                          TASP_SANITIZED=$<BOOL:${TASP_SANITIZE}>)
gtest_discover_tests(teaching_projects_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)

# `tasp --version` names the version and the git revision it was built from.
add_test(NAME Cli.VersionNamesGitRevision COMMAND tasp --version)
set_tests_properties(Cli.VersionNamesGitRevision PROPERTIES
  PASS_REGULAR_EXPRESSION "^tasp ${PROJECT_VERSION} \\(git [^)]+\\)")

# The independent verifier on the shipped projects' plans: accepted as
# planned (but for the known planner gaps), and a mutation suite of one
# corruption per check.
add_executable(verify_test verify_test.cpp)
target_link_libraries(verify_test PRIVATE tasp_build_flags tasp::verify tasp::tamp tasp::project
                      tasp::collision tasp::scene nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(verify_test PRIVATE TASP_PROJECTS="${CMAKE_SOURCE_DIR}/projects"
                                               TASP_SANITIZED=$<BOOL:${TASP_SANITIZE}>)
# One process for the whole suite: every test reads the same five plans,
# planned once (per process) by the fixture.
add_test(NAME VerifySuite.ShippedPlansAndMutations COMMAND verify_test)
set_tests_properties(VerifySuite.ShippedPlansAndMutations PROPERTIES TIMEOUT 3000)

# `tasp verify` and `tasp plan`'s verification from the command line.
add_executable(verify_cli_test verify_cli_test.cpp)
target_link_libraries(verify_cli_test PRIVATE tasp_build_flags GTest::gtest_main
                      nlohmann_json::nlohmann_json)
target_compile_definitions(verify_cli_test PRIVATE TASP_CLI="$<TARGET_FILE:tasp>"
                                                   TASP_TEST_DATA="${CMAKE_SOURCE_DIR}/tests/data"
                                                   TASP_PROJECTS="${CMAKE_SOURCE_DIR}/projects")
add_dependencies(verify_cli_test tasp)
gtest_discover_tests(verify_cli_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
# Hostile input, outputs and execution (issue 15): every case runs in a child
# whose time and peak memory the test measures (bounded_run.hpp).
add_executable(hostile_test hostile_test.cpp hostile_output_test.cpp)
target_link_libraries(hostile_test PRIVATE tasp_build_flags tasp::scene tasp::common
                      GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(hostile_test PRIVATE TASP_CLI="$<TARGET_FILE:tasp>"
                                                TASP_SANITIZED=$<BOOL:${TASP_SANITIZE}>
                                                TASP_TEST_DATA="${CMAKE_SOURCE_DIR}/tests/data")
add_dependencies(hostile_test tasp)
gtest_discover_tests(hostile_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

# Adding a skill class: registered once, used by the loader, the planner and
# the plan file.
add_executable(skill_class_test skill_class_test.cpp)
target_link_libraries(skill_class_test PRIVATE tasp_build_flags tasp::tamp tasp::project
                      tasp::skills tasp::scene GTest::gtest_main)
target_compile_definitions(skill_class_test PRIVATE TASP_PROJECTS="${CMAKE_SOURCE_DIR}/projects")
gtest_discover_tests(skill_class_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)

# Robots from ROS packages (issue 16): the ROS teaching projects, projects
# copied outside the checkout, TASP_MODEL_PATH, New Project from Robot's skeletons.
add_executable(ros_projects_test ros_projects_test.cpp)
target_link_libraries(ros_projects_test PRIVATE tasp_build_flags tasp::tamp tasp::verify tasp::project
                      tasp::scene GTest::gtest_main)
target_compile_definitions(ros_projects_test PRIVATE TASP_PROJECTS="${CMAKE_SOURCE_DIR}/projects"
                                                     TASP_SANITIZED=$<BOOL:${TASP_SANITIZE}>)
gtest_discover_tests(ros_projects_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
# `tasp ik` (issue 20).
add_executable(ik_cli_test ik_cli_test.cpp)
target_link_libraries(ik_cli_test PRIVATE tasp_build_flags GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(ik_cli_test PRIVATE TASP_CLI="$<TARGET_FILE:tasp>"
                                               TASP_TEST_DATA="${CMAKE_SOURCE_DIR}/tests/data"
                                               TASP_PROJECTS="${CMAKE_SOURCE_DIR}/projects")
add_dependencies(ik_cli_test tasp)
gtest_discover_tests(ik_cli_test DISCOVERY_TIMEOUT 60)

# The TASP loop on generated project families and one case per gap
# (issue 13): properties the geometry implies, every plan verified.
add_executable(generality_test generality_test.cpp)
target_link_libraries(generality_test PRIVATE tasp_build_flags tasp::tamp tasp::project
                      tasp::scene tasp::verify tasp_project_families GTest::gtest_main)
target_compile_definitions(generality_test PRIVATE TASP_PROJECTS="${CMAKE_SOURCE_DIR}/projects"
                                                   TASP_TEST_DATA="${CMAKE_SOURCE_DIR}/tests/data"
                                                   TASP_SANITIZED=$<BOOL:${TASP_SANITIZE}>)
gtest_discover_tests(generality_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 1500)

# GCC 12 reports -Wmaybe-uninitialized inside libstdc++'s <regex> at the
# sanitizers' -O1 (a false positive in std::function's move); the hostile
# tests match real patterns with std::regex, so the warning is off for them
# there only.
if(TASP_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(hostile_test PRIVATE -Wno-maybe-uninitialized)
endif()

# `tasp batch` on the local pool (issue 19).
add_executable(batch_cli_test batch_cli_test.cpp)
target_link_libraries(batch_cli_test PRIVATE tasp_build_flags GTest::gtest_main
                      nlohmann_json::nlohmann_json)
target_compile_definitions(batch_cli_test PRIVATE TASP_CLI="$<TARGET_FILE:tasp>"
                                                  TASP_SANITIZED=$<BOOL:${TASP_SANITIZE}>
                                                  TASP_TEST_DATA="${CMAKE_SOURCE_DIR}/tests/data"
                                                  TASP_PROJECTS="${CMAKE_SOURCE_DIR}/projects")
add_dependencies(batch_cli_test tasp)
gtest_discover_tests(batch_cli_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

# The batch report's plots (issue 19), where the build has them (the Qt
# part, TASP_BUILD_STUDIO): `tasp batch report` without a display, and the
# pictures' pixels where widgets/report_plots puts the data.
if(TARGET tasp::report_plots)
  add_executable(batch_report_test batch_report_test.cpp)
  target_link_libraries(batch_report_test PRIVATE tasp_build_flags tasp::report_plots tasp::batch
                        GTest::gtest)
  target_compile_definitions(batch_report_test PRIVATE TASP_CLI="$<TARGET_FILE:tasp>"
                                                       TASP_TEST_DATA="${CMAKE_SOURCE_DIR}/tests/data")
  add_dependencies(batch_report_test tasp)
  gtest_discover_tests(batch_report_test DISCOVERY_TIMEOUT 60
                       PROPERTIES TIMEOUT 300 ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
endif()

# `tasp batch slurm` on a real single-node Slurm it starts itself (issue 19):
# needs root and Debian's slurm-wlm and munge (packaging/install-deps.sh).
# Its tests run one at a time: each starts a cluster of its own.
add_executable(slurm_cluster_test slurm_cluster_test.cpp)
target_link_libraries(slurm_cluster_test PRIVATE tasp_build_flags GTest::gtest_main
                      nlohmann_json::nlohmann_json)
target_compile_definitions(slurm_cluster_test PRIVATE TASP_CLI="$<TARGET_FILE:tasp>"
                                                      TASP_TEST_DATA="${CMAKE_SOURCE_DIR}/tests/data"
                                                      TASP_PROJECTS="${CMAKE_SOURCE_DIR}/projects")
add_dependencies(slurm_cluster_test tasp)
gtest_discover_tests(slurm_cluster_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 180 RUN_SERIAL TRUE)

# The skills' Cartesian chains through motion::cartesianPath (issue 20).
add_executable(cartesian_skill_test cartesian_skill_test.cpp)
target_link_libraries(cartesian_skill_test PRIVATE tasp_build_flags tasp::tamp tasp::project
                      tasp::skills tasp::motion tasp::collision tasp::scene GTest::gtest_main)
target_compile_definitions(cartesian_skill_test PRIVATE TASP_PROJECTS="${CMAKE_SOURCE_DIR}/projects"
                                                        TASP_SANITIZED=$<BOOL:${TASP_SANITIZE}>)
gtest_discover_tests(cartesian_skill_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)

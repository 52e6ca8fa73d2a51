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
tasp_unit_test(scene_test SOURCES scene_test.cpp LIBS tasp::scene)
tasp_unit_test(scene_file_test SOURCES scene_file_test.cpp LIBS tasp::scene)
tasp_unit_test(project_test SOURCES project_test.cpp LIBS tasp::project tasp::scene tasp::pddl)
target_compile_definitions(scene_test PRIVATE TASP_MODELS="${CMAKE_SOURCE_DIR}/projects/models")
target_compile_definitions(scene_file_test PRIVATE TASP_MODELS="${CMAKE_SOURCE_DIR}/projects/models")
# ROS robot packages: package:// resolution and MoveIt SRDF files (issue 16).
find_package(tinyxml2 REQUIRED)
tasp_unit_test(package_resolver_test SOURCES package_resolver_test.cpp LIBS tasp::scene)
tasp_unit_test(srdf_test SOURCES srdf_test.cpp LIBS tasp::scene tinyxml2::tinyxml2)
tasp_unit_test(robot_project_test SOURCES robot_project_test.cpp
               LIBS tasp::project tasp::collision tasp::scene)
foreach(t package_resolver_test srdf_test robot_project_test)
  target_compile_definitions(${t} PRIVATE TASP_MODELS="${CMAKE_SOURCE_DIR}/projects/models")
endforeach()
tasp_unit_test(collision_test SOURCES collision_test.cpp LIBS tasp::collision tasp::scene)
tasp_unit_test(collision_proxy_test SOURCES collision_proxy_test.cpp LIBS tasp::collision tasp::scene)
tasp_unit_test(motion_test SOURCES motion_test.cpp LIBS tasp::motion tasp::collision tasp::scene)
tasp_unit_test(navigation_test SOURCES navigation_test.cpp LIBS tasp::motion tasp::collision tasp::scene)
foreach(t collision_test collision_proxy_test motion_test navigation_test)
  target_compile_definitions(${t} PRIVATE TASP_MODELS="${CMAKE_SOURCE_DIR}/projects/models")
endforeach()
# External black-box skills: process runner, tasp.skill/1 protocol, the example skill.
find_package(nlohmann_json 3 REQUIRED)
tasp_unit_test(external_skill_test SOURCES external_skill_test.cpp
               LIBS tasp::skills tasp::scene nlohmann_json::nlohmann_json)
target_compile_definitions(external_skill_test PRIVATE
                           TASP_EXAMPLE_SKILL="$<TARGET_FILE:tasp-example-skill>")
add_dependencies(external_skill_test tasp-example-skill)
tasp_unit_test(yaml_edit_test SOURCES yaml_edit_test.cpp LIBS tasp::project tasp::scene)
# core/tamp's bounded task planning (a module-private header: detail::planFrom).
tasp_unit_test(abstract_state_test SOURCES abstract_state_test.cpp
               LIBS tasp::tamp tasp::grounding tasp::pddl)
target_include_directories(abstract_state_test PRIVATE ${CMAKE_SOURCE_DIR}/core/tamp/src)
# The generated families of tests/families: deterministic, split, solvable.
tasp_unit_test(families_test SOURCES families_test.cpp
               LIBS tasp_test_families tasp::symbolic tasp::grounding tasp::validate tasp::pddl)
# core/verify's plan reader (the verifier itself runs on the shipped
# projects in tests/integration/verify_test.cpp).
tasp_unit_test(verify_reader_test SOURCES verify_reader_test.cpp
               LIBS tasp::verify tasp::project nlohmann_json::nlohmann_json)
# IK near the seed, Cartesian paths, pick family (issue 20).
tasp_unit_test(ik_test SOURCES ik_test.cpp LIBS tasp::motion tasp::collision tasp::scene)
target_compile_definitions(ik_test PRIVATE TASP_MODELS="${CMAKE_SOURCE_DIR}/projects/models")
# Work in a forked, bounded copy of the process (assimp's mesh import).
tasp_unit_test(isolated_call_test SOURCES isolated_call_test.cpp LIBS tasp::common)
# Batch runs on Slurm: slices, job script, squeue/sacct output (issue 19).
tasp_unit_test(batch_slurm_test SOURCES batch_slurm_test.cpp LIBS tasp::batch)

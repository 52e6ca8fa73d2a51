find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

add_executable(tasp main.cpp batch_command.cpp batch_slurm_command.cpp commands.cpp files.cpp geometry_commands.cpp ik_command.cpp limits.cpp
                    plan_commands.cpp verify_command.cpp)
target_link_libraries(tasp PRIVATE tasp_build_flags tasp::pddl tasp::validate tasp::grounding
                      tasp::symbolic tasp::scene tasp::collision tasp::motion tasp::project
                      tasp::tamp tasp::verify tasp::batch CLI11::CLI11
                      nlohmann_json::nlohmann_json)
# tasp_version.hpp: version and git revision for --version.
target_include_directories(tasp PRIVATE ${TASP_GENERATED_DIR})
add_dependencies(tasp tasp_version)
install(TARGETS tasp RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)

find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

add_executable(tasp main.cpp batch_command.cpp commands.cpp files.cpp geometry_commands.cpp ik_command.cpp limits.cpp
                    plan_commands.cpp verify_command.cpp)
target_link_libraries(tasp PRIVATE tasp_build_flags tasp::pddl tasp::validate tasp::grounding
                      tasp::symbolic tasp::scene tasp::collision tasp::motion tasp::project
                      tasp::tamp tasp::verify tasp::batch CLI11::CLI11
                      nlohmann_json::nlohmann_json)
# The batch report's plots (Qt Charts) come with the Qt part of the build
# (TASP_BUILD_STUDIO); without it `tasp batch report` writes the tables only.
# Qt starts only inside `tasp batch report` (widgets/report_plots).
if(TARGET tasp::report_plots)
  target_link_libraries(tasp PRIVATE tasp::report_plots)
  target_compile_definitions(tasp PRIVATE TASP_HAVE_REPORT_PLOTS)
endif()
# tasp_version.hpp: version and git revision for --version.
target_include_directories(tasp PRIVATE ${TASP_GENERATED_DIR})
add_dependencies(tasp tasp_version)
install(TARGETS tasp RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)

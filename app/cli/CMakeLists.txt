find_package(CLI11 CONFIG REQUIRED)

add_executable(tasp main.cpp commands.cpp)
target_link_libraries(tasp PRIVATE tasp_build_flags tasp::pddl tasp::validate tasp::grounding
                      tasp::symbolic CLI11::CLI11)
target_compile_definitions(tasp PRIVATE TASP_VERSION="${PROJECT_VERSION}")

find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

add_executable(tasp main.cpp commands.cpp geometry_commands.cpp plan_commands.cpp)
target_link_libraries(tasp PRIVATE tasp_build_flags tasp::pddl tasp::validate tasp::grounding
                      tasp::symbolic tasp::scene tasp::collision tasp::motion tasp::project
                      tasp::tamp CLI11::CLI11
                      nlohmann_json::nlohmann_json)
target_compile_definitions(tasp PRIVATE TASP_VERSION="${PROJECT_VERSION}")

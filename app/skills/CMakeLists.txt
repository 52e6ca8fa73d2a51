# tasp-example-skill: a small external black-box skill speaking the
# "tasp.skill/1" protocol (docs/skill-protocol.md). It needs no TASP library.
find_package(nlohmann_json 3 REQUIRED)

add_executable(tasp-example-skill example_skill.cpp)
target_link_libraries(tasp-example-skill PRIVATE tasp_build_flags nlohmann_json::nlohmann_json)
install(TARGETS tasp-example-skill RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)

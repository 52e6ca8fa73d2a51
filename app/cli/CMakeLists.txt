find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

add_executable(tasp main.cpp batch_command.cpp batch_slurm_command.cpp commands.cpp files.cpp geometry_commands.cpp ik_command.cpp limits.cpp
                    plan_commands.cpp verify_command.cpp)
target_link_libraries(tasp PRIVATE tasp_build_flags tasp::pddl tasp::validate tasp::grounding
                      tasp::symbolic tasp::scene tasp::collision tasp::motion tasp::project
                      tasp::tamp tasp::verify tasp::batch CLI11::CLI11
                      nlohmann_json::nlohmann_json)
# The batch report's plots (Qt Charts) come with the Qt part of the build
# (TASP_BUILD_STUDIO); without it `tasp batch report` writes the tables only.
# `tasp` links no Qt: it loads the plots module (dlopen) in `tasp batch
# report` alone, from <bindir>/../<libdir>/tasp, in the build tree as
# installed (the module is built where that path points from app/cli).
if(TARGET tasp_report_plots_module)
  file(RELATIVE_PATH plots_dir ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_LIBDIR}/tasp)
  set_target_properties(tasp_report_plots_module PROPERTIES
                        LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/${plots_dir})
  target_compile_definitions(tasp PRIVATE TASP_HAVE_REPORT_PLOTS
    TASP_REPORT_PLOTS_MODULE="${plots_dir}/$<TARGET_FILE_NAME:tasp_report_plots_module>")
  target_include_directories(tasp PRIVATE ${CMAKE_SOURCE_DIR}/widgets/report_plots/include)
  target_link_libraries(tasp PRIVATE ${CMAKE_DL_LIBS})
  add_dependencies(tasp tasp_report_plots_module)
  install(TARGETS tasp_report_plots_module LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/tasp
          COMPONENT runtime)
endif()
# tasp_version.hpp: version and git revision for --version.
target_include_directories(tasp PRIVATE ${TASP_GENERATED_DIR})
add_dependencies(tasp tasp_version)
install(TARGETS tasp RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)

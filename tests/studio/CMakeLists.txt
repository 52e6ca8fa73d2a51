# Qt Test suites for the studio, run in an X server (run-gui-test.sh).
find_package(Qt6 REQUIRED COMPONENTS Test Charts)
# tasp_gui_test(NAME <name> SOURCES ... [LIBS ...]): one Qt Test executable,
# registered with CTest under the label `gui`.
function(tasp_gui_test)
  cmake_parse_arguments(T "" "NAME" "SOURCES;LIBS" ${ARGN})
  add_executable(${T_NAME} ${T_SOURCES})
  set_target_properties(${T_NAME} PROPERTIES AUTOMOC ON)
  target_link_libraries(${T_NAME} PRIVATE tasp::widgets Qt6::Test tasp_build_flags ${T_LIBS})
  target_compile_definitions(${T_NAME} PRIVATE TASP_PROJECTS="${CMAKE_SOURCE_DIR}/projects"
                             TASP_TEST_DATA="${CMAKE_SOURCE_DIR}/tests/data"
                             TASP_ARTIFACTS="${CMAKE_BINARY_DIR}/gui-artifacts")
  add_test(NAME ${T_NAME} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run-gui-test.sh
           $<TARGET_FILE:${T_NAME}>)
  set_tests_properties(${T_NAME} PROPERTIES LABELS gui TIMEOUT 600)
endfunction()
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/gui-artifacts)

# The 3D scene view (widgets/scene_view.hpp).
tasp_gui_test(NAME scene_view_test SOURCES scene_view_test.cpp)

# The whole window (app/studio) and the scripted screenshot mode.
tasp_gui_test(NAME studio_test SOURCES studio_test.cpp LIBS tasp_studio_window)
target_compile_definitions(studio_test PRIVATE TASP_STUDIO="$<TARGET_FILE:tasp-studio>")
add_dependencies(studio_test tasp-studio)
set_tests_properties(studio_test PROPERTIES TIMEOUT 1800)

# The PDDL editor (widgets/src/pddl_editor.cpp).
tasp_gui_test(NAME pddl_editor_test SOURCES pddl_editor_test.cpp)

# Frame times, open time and UI stalls (docs/benchmarks.md); not a test.
add_executable(studio_bench studio_bench.cpp)
set_target_properties(studio_bench PROPERTIES AUTOMOC ON)
target_link_libraries(studio_bench PRIVATE tasp_studio_window tasp_build_flags)
target_compile_definitions(studio_bench PRIVATE TASP_PROJECTS="${CMAKE_SOURCE_DIR}/projects")
tasp_gui_test(NAME authoring_test SOURCES authoring_test.cpp LIBS tasp_studio_window)

# Robots from ROS packages: Open of a URDF, New Project from Robot, the ROS projects.
tasp_gui_test(NAME robot_import_test SOURCES robot_import_test.cpp LIBS tasp_studio_window)

# The scripted mode (tasp-studio PROJECT --screenshot F) as scripts run it:
# child processes, no dialogs, no dependence on the user's settings.
tasp_gui_test(NAME scripted_mode_test SOURCES scripted_mode_test.cpp LIBS tasp_studio_window)
target_compile_definitions(scripted_mode_test PRIVATE TASP_STUDIO="$<TARGET_FILE:tasp-studio>")
add_dependencies(scripted_mode_test tasp-studio)

# One source of truth for the planner settings: the project file's text.
tasp_gui_test(NAME planner_settings_test SOURCES planner_settings_test.cpp LIBS tasp_studio_window)
target_include_directories(planner_settings_test SYSTEM PRIVATE ${QSCINTILLA_INCLUDE_DIR})

# Runs' results tagged with their project; the timeline after a cancel; Space.
tasp_gui_test(NAME run_state_test SOURCES run_state_test.cpp LIBS tasp_studio_window)
target_include_directories(run_state_test SYSTEM PRIVATE ${QSCINTILLA_INCLUDE_DIR})

# File > Save As re-points the project.
tasp_gui_test(NAME save_as_test SOURCES save_as_test.cpp LIBS tasp_studio_window)
target_include_directories(save_as_test SYSTEM PRIVATE ${QSCINTILLA_INCLUDE_DIR})

# Files changed on disk by another program are not silently overwritten.
tasp_gui_test(NAME disk_change_test SOURCES disk_change_test.cpp LIBS tasp_studio_window)
target_include_directories(disk_change_test SYSTEM PRIVATE ${QSCINTILLA_INCLUDE_DIR})

# Autosave copies: only unsaved work, nothing left once undone.
tasp_gui_test(NAME autosave_test SOURCES autosave_test.cpp LIBS tasp_studio_window)
target_include_directories(autosave_test SYSTEM PRIVATE ${QSCINTILLA_INCLUDE_DIR})

# The Batch panel (issue 19): results tables, a batch run from the panel
# (the tasp binary as a child process), Cancel/Resume, a run's plan opened.
tasp_gui_test(NAME batch_panel_test SOURCES batch_panel_test.cpp LIBS tasp_studio_window tasp::batch
              tasp::report_plots)
target_compile_definitions(batch_panel_test PRIVATE TASP_CLI="$<TARGET_FILE:tasp>")
add_dependencies(batch_panel_test tasp)

# Runs: Export Frames on a worker with cancel; run history; the joint plot;
# Find/Replace in the editors.
tasp_gui_test(NAME runs_test SOURCES runs_test.cpp LIBS tasp_studio_window)
target_include_directories(runs_test SYSTEM PRIVATE ${QSCINTILLA_INCLUDE_DIR})
target_link_libraries(runs_test PRIVATE Qt6::Charts)
# The window's structure: the panel table and Reset Layout, the Problems
# panel, the status bar, the welcome page and New Project.
tasp_gui_test(NAME studio_shell_test SOURCES studio_shell_test.cpp LIBS tasp_studio_window)

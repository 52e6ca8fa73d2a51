# tasp-studio: the desktop application (widgets/ assembled into a window).
# The window is a library so the GUI tests drive the very window users get.
file(GLOB TASP_STUDIO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/*.hpp)
list(FILTER TASP_STUDIO_SOURCES EXCLUDE REGEX "/main\\.cpp$")
# The icons, themes and welcome page (resources/, read as :/...), compiled
# in; MainWindow registers them (Q_INIT_RESOURCE: this is a static library).
add_library(tasp_studio_window STATIC ${TASP_STUDIO_SOURCES}
                                      ${CMAKE_SOURCE_DIR}/resources/tasp_studio.qrc)
set_target_properties(tasp_studio_window PROPERTIES AUTOMOC ON AUTORCC ON)
target_include_directories(tasp_studio_window PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(tasp_studio_window SYSTEM PRIVATE ${QSCINTILLA_INCLUDE_DIR})
target_link_libraries(tasp_studio_window PUBLIC tasp::widgets PRIVATE tasp_build_flags)
add_executable(tasp-studio main.cpp)
target_link_libraries(tasp-studio PRIVATE tasp_studio_window tasp_build_flags)
# tasp_version.hpp: version and git revision for --version and the About box.
target_include_directories(tasp-studio PRIVATE ${TASP_GENERATED_DIR})
add_dependencies(tasp-studio tasp_version)
install(TARGETS tasp-studio RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)

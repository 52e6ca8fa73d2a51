# widgets: the studio's Qt 6 panels (3D scene view, PDDL editor, timeline,
# inspectors, the planner runner). Depends on core; nothing in core depends
# on it. Heavy headers (Qt is unavoidable here, but OSG and Eigen are not)
# stay out of the public headers: the 3D view hides OSG behind a pimpl.
find_package(Qt6 6.2 REQUIRED COMPONENTS Core Gui Widgets OpenGL OpenGLWidgets PrintSupport Charts)
find_package(OpenSceneGraph 3.6 REQUIRED COMPONENTS osgViewer osgGA osgDB osgUtil osgText)
# QScintilla for Qt 6 ships no CMake package on Debian 12.
find_library(QSCINTILLA_LIBRARY NAMES qscintilla2_qt6 REQUIRED)
find_path(QSCINTILLA_INCLUDE_DIR Qsci/qsciscintilla.h
          HINTS ${Qt6Core_INCLUDE_DIRS}/.. /usr/include/x86_64-linux-gnu/qt6 REQUIRED)

# Sources are globbed so that panels can be added without touching this file.
file(GLOB TASP_WIDGETS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
file(GLOB TASP_WIDGETS_HEADERS CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/include/tasp/widgets/*.hpp ${CMAKE_CURRENT_SOURCE_DIR}/src/*.hpp)
add_library(tasp_widgets STATIC ${TASP_WIDGETS_SOURCES} ${TASP_WIDGETS_HEADERS})
add_library(tasp::widgets ALIAS tasp_widgets)
set_target_properties(tasp_widgets PROPERTIES AUTOMOC ON POSITION_INDEPENDENT_CODE ON)
target_include_directories(tasp_widgets PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_include_directories(tasp_widgets SYSTEM PRIVATE ${OPENSCENEGRAPH_INCLUDE_DIRS}
                           ${QSCINTILLA_INCLUDE_DIR})
target_link_libraries(tasp_widgets
  PUBLIC Qt6::Widgets Qt6::OpenGLWidgets tasp::tamp tasp::verify tasp::project tasp::pddl tasp::scene
         tasp::batch
  PRIVATE tasp_build_flags Qt6::OpenGL Qt6::PrintSupport Qt6::Charts ${QSCINTILLA_LIBRARY}
          ${OPENSCENEGRAPH_LIBRARIES} tasp::report_plots)
# No QT_NO_KEYWORDS: QScintilla's headers use `signals:` and `slots:`. Our
# own code writes Q_SIGNALS / Q_SLOTS / Q_EMIT all the same.

# The batch report's plots: a library of its own (Qt Charts), loaded by
# `tasp` as a module and linkable by the studio's Batch panel.
add_subdirectory(report_plots)

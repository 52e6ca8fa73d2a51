# widgets/report_plots: the batch report's plots (Qt Charts), for the
# headless `tasp batch report` (PNG/SVG files, offscreen) and the studio's
# Batch panel (charts for a QChartView). Its own library, apart from
# tasp_widgets (no OpenSceneGraph or QScintilla in it); `tasp` loads it as
# a module and includes only the Qt-free report_plots.hpp.
find_package(Qt6 6.2 REQUIRED COMPONENTS Core Gui Widgets Charts Svg)

add_library(tasp_report_plots STATIC src/report_charts.cpp src/chart_image.cpp src/report_plots.cpp
            include/tasp/report_plots/report_charts.hpp include/tasp/report_plots/chart_image.hpp
            include/tasp/report_plots/report_plots.hpp)
add_library(tasp::report_plots ALIAS tasp_report_plots)
set_target_properties(tasp_report_plots PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(tasp_report_plots PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_compile_definitions(tasp_report_plots PRIVATE QT_NO_KEYWORDS)
target_link_libraries(tasp_report_plots
  PUBLIC Qt6::Charts Qt6::Widgets tasp::batch
  PRIVATE tasp_build_flags tasp::common Qt6::Svg)

# The same as a module for `tasp`, which links no Qt and loads it (dlopen)
# only in `tasp batch report`; app/cli/CMakeLists.txt places and installs it.
add_library(tasp_report_plots_module MODULE src/report_plots_module.cpp)
set_target_properties(tasp_report_plots_module PROPERTIES PREFIX "" OUTPUT_NAME tasp-report-plots
                      CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_link_libraries(tasp_report_plots_module PRIVATE tasp_build_flags tasp::report_plots
                      -Wl,--exclude-libs,ALL)

# widgets/report_plots: the batch report's plots (Qt Charts), for the
# headless `tasp batch report` (PNG/SVG files, offscreen) and the studio's
# Batch panel (charts for a QChartView). Its own library, apart from
# tasp_widgets, so that `tasp` links Qt Charts but not OpenSceneGraph or
# QScintilla; app/cli includes only the Qt-free report_plots.hpp.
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

#pragma once
// Renders a chart into an image or a file without showing it (the
// `offscreen` platform works). Needs a QApplication (charts are
// QGraphicsWidgets). The chart stays the caller's.
#include <QtCharts/qchartglobal.h>

#include <QImage>
#include <QSize>
#include <string>

QT_BEGIN_NAMESPACE
class QChart;
QT_END_NAMESPACE

namespace tasp::report_plots {

// The chart laid out at `size` pixels on a white background.
QImage renderImage(QChart& chart, QSize size);
// The chart as a PNG file / an SVG file of `size`, each written atomically;
// the error (naming the file) or "".
std::string renderPng(QChart& chart, QSize size, const std::string& path);
std::string renderSvg(QChart& chart, QSize size, const std::string& path);

}  // namespace tasp::report_plots

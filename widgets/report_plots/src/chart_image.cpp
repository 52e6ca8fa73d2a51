// See chart_image.hpp.
#include "tasp/report_plots/chart_image.hpp"

#include <QBuffer>
#include <QChart>
#include <QCoreApplication>
#include <QGraphicsLayout>
#include <QGraphicsScene>
#include <QPainter>
#include <QSvgGenerator>

#include "tasp/common/files.hpp"

namespace tasp::report_plots {
namespace {

// Paints the chart, laid out at `size`, with `painter`. The chart lives in
// a scene only while it is painted, so it stays the caller's.
void paint(QChart& chart, QSize size, QPainter& painter) {
  QGraphicsScene scene;
  scene.addItem(&chart);
  const QRectF area(QPointF(0, 0), QSizeF(size));
  scene.setSceneRect(area);
  chart.setGeometry(area);
  // A QGraphicsWidget lays itself out on a posted event; without a shown
  // view nothing would deliver it before painting.
  if (chart.layout()) chart.layout()->activate();
  QCoreApplication::processEvents();
  painter.setRenderHint(QPainter::Antialiasing);
  painter.setRenderHint(QPainter::TextAntialiasing);
  scene.render(&painter, area, area);
  scene.removeItem(&chart);
}

std::string write(const std::string& path, const QByteArray& bytes) {
  return writeFileAtomically(
      path, std::string_view(bytes.constData(), static_cast<std::size_t>(bytes.size())));
}

}  // namespace

QImage renderImage(QChart& chart, QSize size) {
  QImage image(size, QImage::Format_ARGB32);
  image.fill(Qt::white);
  QPainter painter(&image);
  paint(chart, size, painter);
  painter.end();
  return image;
}

std::string renderPng(QChart& chart, QSize size, const std::string& path) {
  QByteArray bytes;
  QBuffer buffer(&bytes);
  buffer.open(QIODevice::WriteOnly);
  if (!renderImage(chart, size).save(&buffer, "PNG")) return path + ": could not encode the PNG";
  return write(path, bytes);
}

std::string renderSvg(QChart& chart, QSize size, const std::string& path) {
  QByteArray bytes;
  QBuffer buffer(&bytes);
  buffer.open(QIODevice::WriteOnly);
  QSvgGenerator svg;
  svg.setOutputDevice(&buffer);
  svg.setSize(size);
  svg.setViewBox(QRect(QPoint(0, 0), size));
  svg.setTitle(chart.title());
  QPainter painter;
  if (!painter.begin(&svg)) return path + ": could not start the SVG";
  painter.fillRect(QRect(QPoint(0, 0), size), Qt::white);
  paint(chart, size, painter);
  painter.end();
  return write(path, bytes);
}

}  // namespace tasp::report_plots

#pragma once
// Picture comparisons the GUI tests share: what they assert about the 3D
// view is always "these pixels changed" or "this colour is here".
#include <QColor>
#include <QImage>
#include <cstdlib>

namespace tasp::guitest {

// Pixels whose colours differ by more than 30 (sum over R, G, B) between two
// pictures of the same size; every pixel when the sizes differ.
inline int differingPixels(const QImage& a, const QImage& b) {
  if (a.size() != b.size()) return a.width() * a.height();
  int n = 0;
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x) {
      const QRgb p = a.pixel(x, y), q = b.pixel(x, y);
      if (std::abs(qRed(p) - qRed(q)) + std::abs(qGreen(p) - qGreen(q)) +
              std::abs(qBlue(p) - qBlue(q)) >
          30)
        ++n;
    }
  return n;
}

}  // namespace tasp::guitest

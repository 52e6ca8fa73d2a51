// Navigation, phase 2: the grid as the point robot sees it. An exact
// squared Euclidean distance transform keeps each cell's nearest occupied
// cell (so every blocked cell has an owner), and cells nearer an obstacle
// than the footprint radius are blocked.
#include <algorithm>
#include <cmath>
#include <vector>

#include "navigation_phases.hpp"

namespace tasp::motion::nav {

namespace {

// One line of the squared Euclidean distance transform (Felzenszwalb and
// Huttenlocher's lower envelope of parabolas). f[q] is a squared distance
// or infinity; d[x] = min_q (x - q)^2 + f[q], arg[x] the minimising q (-1
// when every f is infinite).
void envelope1d(const std::vector<double>& f, std::vector<double>& d, std::vector<int>& arg,
                std::vector<int>& v, std::vector<double>& z) {
  const int n = static_cast<int>(f.size());
  v.clear();
  z.clear();  // z[k]: left end of the region where parabola v[k] is lowest
  for (int q = 0; q < n; ++q) {
    const double fq = f[static_cast<std::size_t>(q)];
    if (!std::isfinite(fq)) continue;
    double s = -kInf;
    while (!v.empty()) {
      const int p = v.back();
      const double fp = f[static_cast<std::size_t>(p)];
      s = ((fq + static_cast<double>(q) * q) - (fp + static_cast<double>(p) * p)) / (2.0 * (q - p));
      if (s <= z.back()) {
        v.pop_back();
        z.pop_back();
      } else {
        break;
      }
    }
    if (v.empty()) s = -kInf;
    v.push_back(q);
    z.push_back(s);
  }
  std::size_t k = 0;
  for (int x = 0; x < n; ++x) {
    const auto xi = static_cast<std::size_t>(x);
    if (v.empty()) {
      d[xi] = kInf;
      arg[xi] = -1;
      continue;
    }
    while (k + 1 < v.size() && z[k + 1] <= x) ++k;
    const double dx = x - v[k];
    d[xi] = dx * dx + f[static_cast<std::size_t>(v[k])];
    arg[xi] = v[k];
  }
}

}  // namespace

Inflated inflate(const Grid& g, double radius) {
  const int w = g.spec.width, h = g.spec.height;
  const double res = g.spec.resolution;
  const std::size_t n = g.size();
  Inflated out;
  out.radius = radius;
  out.blocked.assign(n, 0);
  out.clearance.assign(n, kInf);
  out.nearest.assign(n, -1);

  // Pass 1: along columns (squared distances in rows, nearest row).
  std::vector<double> colDist(n, kInf);
  std::vector<int> colArg(n, -1);
  std::vector<int> v;
  std::vector<double> z;
  {
    std::vector<double> f(static_cast<std::size_t>(h)), d(static_cast<std::size_t>(h));
    std::vector<int> arg(static_cast<std::size_t>(h));
    for (int cx = 0; cx < w; ++cx) {
      for (int cy = 0; cy < h; ++cy)
        f[static_cast<std::size_t>(cy)] =
            g.occupied[static_cast<std::size_t>(g.index(cx, cy))] ? 0.0 : kInf;
      envelope1d(f, d, arg, v, z);
      for (int cy = 0; cy < h; ++cy) {
        const auto i = static_cast<std::size_t>(g.index(cx, cy));
        colDist[i] = d[static_cast<std::size_t>(cy)];
        colArg[i] = arg[static_cast<std::size_t>(cy)];
      }
    }
  }
  // Pass 2: along rows, over the column results.
  {
    std::vector<double> f(static_cast<std::size_t>(w)), d(static_cast<std::size_t>(w));
    std::vector<int> arg(static_cast<std::size_t>(w));
    for (int cy = 0; cy < h; ++cy) {
      for (int cx = 0; cx < w; ++cx)
        f[static_cast<std::size_t>(cx)] = colDist[static_cast<std::size_t>(g.index(cx, cy))];
      envelope1d(f, d, arg, v, z);
      for (int cx = 0; cx < w; ++cx) {
        const auto i = static_cast<std::size_t>(g.index(cx, cy));
        const int qx = arg[static_cast<std::size_t>(cx)];
        if (qx < 0) continue;
        const int qy = colArg[static_cast<std::size_t>(g.index(qx, cy))];
        out.nearest[i] = g.index(qx, qy);
        const double centres = std::sqrt(d[static_cast<std::size_t>(cx)]) * res;
        // The obstacle may fill its cell: measure to the cell's edge.
        const double toObstacle = std::max(0.0, centres - res / 2);
        out.clearance[i] = toObstacle - radius;
        out.blocked[i] = g.occupied[i] || toObstacle < radius ? 1 : 0;
      }
    }
  }
  return out;
}

// A copy of the inflated grid in which cells blocked only by inflation (not
// occupied) within `radius` of the given cells are open.
Inflated openEndZones(const Grid& g, const Inflated& inf, const std::vector<int>& ends,
                      double radius) {
  Inflated out = inf;
  const int w = g.spec.width, h = g.spec.height;
  const int reach = static_cast<int>(std::ceil(radius / g.spec.resolution)) + 1;
  for (int e : ends) {
    const int ex = e % w, ey = e / w;
    for (int cy = std::max(0, ey - reach); cy <= std::min(h - 1, ey + reach); ++cy)
      for (int cx = std::max(0, ex - reach); cx <= std::min(w - 1, ex + reach); ++cx) {
        const std::size_t c = static_cast<std::size_t>(cy * w + cx);
        if (g.occupied[c]) continue;
        if (std::hypot(cx - ex, cy - ey) * g.spec.resolution <= radius + g.spec.resolution)
          out.blocked[c] = 0;
      }
  }
  return out;
}

}  // namespace tasp::motion::nav

// Navigation, phase 3: the search on the inflated grid. 8-connected A*
// with a clearance cost, then the path: cell centres, line-of-sight
// shortcuts, and the yaw column (turning evenly, or facing along each
// segment).
#include <algorithm>
#include <cmath>
#include <queue>
#include <utility>
#include <vector>

#include "navigation_phases.hpp"

namespace tasp::motion::nav {

// 8-connected A* with the octile heuristic. A diagonal step needs both
// cells beside it free (no corner cutting).
SearchResult astar(const Grid& g, const Inflated& inf, int start, int goal, double clearanceCost,
                   const Budget& budget) {
  SearchResult r;
  const int w = g.spec.width, h = g.spec.height;
  const double res = g.spec.resolution;
  const double band = std::max(2 * inf.radius, res);
  const std::size_t n = g.size();
  std::vector<double> cost(n, kInf);
  std::vector<int> parent(n, -1);
  std::vector<std::uint8_t> closed(n, 0);
  const int gx = goal % w, gy = goal / w;
  auto heuristic = [&](int c) {
    const int dx = std::abs(c % w - gx), dy = std::abs(c / w - gy);
    return res * (std::max(dx, dy) + (std::sqrt(2.0) - 1) * std::min(dx, dy));
  };
  auto factor = [&](int c) {
    const double cl = inf.clearance[static_cast<std::size_t>(c)];
    return 1 + clearanceCost * std::max(0.0, 1 - cl / band);
  };
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  cost[static_cast<std::size_t>(start)] = 0;
  open.push({heuristic(start), start});
  static constexpr int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
  static constexpr int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  auto passable = [&](int cx, int cy) {
    return cx >= 0 && cy >= 0 && cx < w && cy < h &&
           !inf.blocked[static_cast<std::size_t>(cy * w + cx)];
  };
  while (!open.empty()) {
    const int c = open.top().second;
    open.pop();
    if (closed[static_cast<std::size_t>(c)]) continue;
    closed[static_cast<std::size_t>(c)] = 1;
    if (++r.expansions % kPollInterval == 0) {
      const StopReason stop = budget.exhausted();
      if (stop == StopReason::Cancelled) {
        r.outcome = SearchOutcome::Cancelled;
        return r;
      }
      if (stop == StopReason::TimeLimit) {
        r.outcome = SearchOutcome::TimeLimit;
        return r;
      }
    }
    if (c == goal) {
      for (int p = goal; p >= 0; p = parent[static_cast<std::size_t>(p)]) r.cells.push_back(p);
      std::reverse(r.cells.begin(), r.cells.end());
      r.outcome = SearchOutcome::Found;
      return r;
    }
    const int cx = c % w, cy = c / w;
    for (int k = 0; k < 8; ++k) {
      const int nx = cx + kDx[k], ny = cy + kDy[k];
      if (!passable(nx, ny)) continue;
      const bool diagonal = k >= 4;
      if (diagonal && (!passable(nx, cy) || !passable(cx, ny))) continue;
      const int nc = ny * w + nx;
      if (closed[static_cast<std::size_t>(nc)]) continue;
      const double step = (diagonal ? std::sqrt(2.0) : 1.0) * res * factor(nc);
      const double nextCost = cost[static_cast<std::size_t>(c)] + step;
      if (nextCost < cost[static_cast<std::size_t>(nc)]) {
        cost[static_cast<std::size_t>(nc)] = nextCost;
        parent[static_cast<std::size_t>(nc)] = c;
        open.push({nextCost + heuristic(nc), nc});
      }
    }
  }
  r.outcome = SearchOutcome::NoPath;
  return r;
}

// True when the straight segment stays on unblocked cells (sampled at a
// quarter cell).
bool lineOfSight(const Grid& g, const Inflated& inf, double ax, double ay, double bx, double by) {
  const double len = std::hypot(bx - ax, by - ay);
  const int steps = std::max(1, static_cast<int>(std::ceil(len / (g.spec.resolution / 4))));
  for (int i = 0; i <= steps; ++i) {
    const double t = static_cast<double>(i) / steps;
    const int cx = g.cellX(ax + t * (bx - ax)), cy = g.cellY(ay + t * (by - ay));
    if (!g.inside(cx, cy) || inf.blocked[static_cast<std::size_t>(g.index(cx, cy))]) return false;
  }
  return true;
}

// Cell centres with the exact start and goal at the ends, collinear
// points removed.
std::vector<Point> cellPath(const Grid& g, const std::vector<int>& cells, Point start, Point goal) {
  std::vector<Point> pts;
  const int w = g.spec.width;
  for (int c : cells) pts.push_back({g.centreX(c % w), g.centreY(c / w)});
  if (pts.empty()) return {start, goal};
  pts.front() = start;
  if (pts.size() == 1) pts.push_back(goal);
  pts.back() = goal;
  std::vector<Point> out{pts.front()};
  for (std::size_t i = 1; i + 1 < pts.size(); ++i) {
    const Point& a = out.back();
    const Point& b = pts[i];
    const Point& c = pts[i + 1];
    const double crossZ = (b.x - a.x) * (c.y - b.y) - (b.y - a.y) * (c.x - b.x);
    if (std::abs(crossZ) > 1e-12) out.push_back(b);
  }
  out.push_back(pts.back());
  return out;
}

// Greedy line-of-sight shortcutting on the inflated grid.
std::vector<Point> smooth(const Grid& g, const Inflated& inf, const std::vector<Point>& pts) {
  std::vector<Point> out{pts.front()};
  std::size_t i = 0;
  while (i + 1 < pts.size()) {
    std::size_t j = i + 1;
    while (j + 1 < pts.size() &&
           lineOfSight(g, inf, pts[i].x, pts[i].y, pts[j + 1].x, pts[j + 1].y))
      ++j;
    out.push_back(pts[j]);
    i = j;
  }
  return out;
}

// Rows {x, y, yaw}: yaw turns linearly with the distance travelled.
std::vector<std::vector<double>> withYaw(const std::vector<Point>& pts, double startYaw,
                                         double goalYaw) {
  const double turn = wrapAngle(goalYaw - startYaw);
  double endYaw = startYaw + turn;
  if (std::abs(endYaw - goalYaw) < 1e-9) endYaw = goalYaw;
  double total = 0;
  for (std::size_t i = 1; i < pts.size(); ++i)
    total += std::hypot(pts[i].x - pts[i - 1].x, pts[i].y - pts[i - 1].y);
  std::vector<std::vector<double>> rows;
  double s = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (i > 0) s += std::hypot(pts[i].x - pts[i - 1].x, pts[i].y - pts[i - 1].y);
    double yaw = total > 0 ? startYaw + turn * (s / total) : startYaw;
    if (i + 1 == pts.size()) yaw = endYaw;
    rows.push_back({pts[i].x, pts[i].y, yaw});
  }
  return rows;
}

// Rows {x, y, yaw} that face along each segment: turn on the spot at the
// start, drive straight, turn at each waypoint, turn to the goal yaw at the
// end. Each segment is driven forwards or backwards, whichever needs the
// smaller turn. Yaw values are continuous (no wrap between rows).
std::vector<std::vector<double>> withHeading(const std::vector<Point>& pts, double startYaw,
                                             double goalYaw) {
  std::vector<std::vector<double>> rows;
  double yaw = startYaw;
  auto push = [&](const Point& p, double y) {
    if (!rows.empty() && std::abs(rows.back()[0] - p.x) < 1e-12 &&
        std::abs(rows.back()[1] - p.y) < 1e-12 && std::abs(rows.back()[2] - y) < 1e-9)
      return;
    rows.push_back({p.x, p.y, y});
  };
  push(pts.front(), yaw);
  for (std::size_t i = 1; i < pts.size(); ++i) {
    const double dx = pts[i].x - pts[i - 1].x, dy = pts[i].y - pts[i - 1].y;
    if (std::hypot(dx, dy) < 1e-9) continue;
    const double forward = wrapAngle(std::atan2(dy, dx) - yaw);
    const double backward = wrapAngle(forward + kPi);
    yaw += std::abs(forward) <= std::abs(backward) ? forward : backward;
    push(pts[i - 1], yaw);
    push(pts[i], yaw);
  }
  double endYaw = yaw + wrapAngle(goalYaw - yaw);
  if (std::abs(wrapAngle(endYaw - goalYaw)) < 1e-9 && std::abs(endYaw - goalYaw) < 1e-6)
    endYaw = goalYaw;
  push(pts.back(), endYaw);
  if (rows.size() == 1) rows.push_back(rows.front());
  return rows;
}

}  // namespace tasp::motion::nav

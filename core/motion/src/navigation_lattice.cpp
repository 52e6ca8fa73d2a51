// Navigation, phase 4, a fallback for narrow passages: the SE(2) lattice
// search. The circle the grid plans with says "fits" but the robot's real
// (long) shape only fits at some headings (Spot through a doorway).
#include <algorithm>
#include <cmath>
#include <queue>
#include <utility>
#include <vector>

#include "navigation_phases.hpp"

namespace tasp::motion::nav {

namespace {
constexpr int kHeadings = 8;  // 45 degrees apart; moves stay on the grid
}  // namespace

Footprint baseFootprint(const SceneState& state, int robot, double margin) {
  Footprint f{kInf, -kInf, kInf, -kInf, 0, 0};
  const Transform toBase = state.basePose(robot).inverse();
  forEachRobotHullPoint(state, robot, [&](Vec3 p) {
    const Vec3 b = toBase * p;
    f.x0 = std::min(f.x0, b.x);
    f.x1 = std::max(f.x1, b.x);
    f.y0 = std::min(f.y0, b.y);
    f.y1 = std::max(f.y1, b.y);
  });
  if (f.x0 > f.x1) return {};
  f.x0 -= margin;
  f.x1 += margin;
  f.y0 -= margin;
  f.y1 += margin;
  f.inscribed = std::max(0.0, std::min({-f.x0, f.x1, -f.y0, f.y1}));
  f.circumscribed = std::max(
      std::hypot(f.x0, f.y0),
      std::max(std::hypot(f.x0, f.y1), std::max(std::hypot(f.x1, f.y0), std::hypot(f.x1, f.y1))));
  return f;
}

// A* over (cell, heading): one cell forwards or backwards along the heading,
// or a 45-degree turn on the spot. A state is free when the footprint
// rectangle at that heading covers no occupied cell (quick answers from the
// distance to the nearest obstacle when it is far or near enough); a turn
// also needs the footprint half-way through it free.
LatticeResult latticeSearch(const Grid& g, const Inflated& inf, double inflation,
                            const Footprint& fp, double sx, double sy, double startYaw, double gx,
                            double gy, double goalYaw, double clearanceCost, const Budget& budget) {
  LatticeResult out;
  const int w = g.spec.width;
  const double res = g.spec.resolution;
  // Cell offsets covered at 16 headings (the odd ones are half-turns).
  std::vector<std::vector<std::pair<int, int>>> cover(2 * kHeadings);
  for (int k = 0; k < 2 * kHeadings; ++k) {
    const double yaw = k * kPi / kHeadings;
    const double c = std::cos(yaw), s = std::sin(yaw);
    std::vector<std::pair<int, int>>& cells = cover[static_cast<std::size_t>(k)];
    for (double x = fp.x0; x <= fp.x1 + 1e-9; x += res / 2)
      for (double y = fp.y0; y <= fp.y1 + 1e-9; y += res / 2)
        cells.emplace_back(static_cast<int>(std::lround((c * x - s * y) / res)),
                           static_cast<int>(std::lround((s * x + c * y) / res)));
    std::sort(cells.begin(), cells.end());
    cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
  }
  auto toObstacle = [&](int c) { return inf.clearance[static_cast<std::size_t>(c)] + inflation; };
  auto freeAt = [&](int cx, int cy, int k16) {
    if (!g.inside(cx, cy)) return false;
    const int c = g.index(cx, cy);
    if (g.occupied[static_cast<std::size_t>(c)]) return false;
    const double d = toObstacle(c);
    if (d >= fp.circumscribed + res) return true;
    if (d + res < fp.inscribed) return false;
    for (const auto& [ox, oy] : cover[static_cast<std::size_t>(k16)]) {
      const int x = cx + ox, y = cy + oy;
      if (!g.inside(x, y) || g.occupied[static_cast<std::size_t>(g.index(x, y))]) return false;
    }
    return true;
  };
  auto headingOf = [&](double yaw) {
    const int k = static_cast<int>(std::lround(yaw / (2 * kPi / kHeadings)));
    return ((k % kHeadings) + kHeadings) % kHeadings;
  };
  const int scx = g.cellX(sx), scy = g.cellY(sy), gcx = g.cellX(gx), gcy = g.cellY(gy);
  if (!g.inside(scx, scy) || !g.inside(gcx, gcy)) return out;
  const int k0 = headingOf(startYaw);
  const int kGoal = headingOf(goalYaw);
  if (!freeAt(scx, scy, 2 * k0)) return out;
  const std::size_t n = g.size() * kHeadings;
  std::vector<double> cost(n, kInf);
  std::vector<int> parent(n, -1);
  std::vector<std::uint8_t> closed(n, 0);
  auto id = [&](int cx, int cy, int k) { return g.index(cx, cy) * kHeadings + k; };
  auto heuristic = [&](int cx, int cy) {
    const int dx = std::abs(cx - gcx), dy = std::abs(cy - gcy);
    return res * (std::max(dx, dy) + (std::sqrt(2.0) - 1) * std::min(dx, dy));
  };
  auto factor = [&](int c) {
    const double band = std::max(2 * inflation, res);
    return 1 + clearanceCost * std::max(0.0, 1 - inf.clearance[static_cast<std::size_t>(c)] / band);
  };
  static constexpr int kDx[kHeadings] = {1, 1, 0, -1, -1, -1, 0, 1};
  static constexpr int kDy[kHeadings] = {0, 1, 1, 1, 0, -1, -1, -1};
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  const int s0 = id(scx, scy, k0);
  cost[static_cast<std::size_t>(s0)] = 0;
  open.push({heuristic(scx, scy), s0});
  int reached = -1;
  while (!open.empty()) {
    const int cur = open.top().second;
    open.pop();
    if (closed[static_cast<std::size_t>(cur)]) continue;
    closed[static_cast<std::size_t>(cur)] = 1;
    if (++out.expansions % kPollInterval == 0) {
      const StopReason stop = budget.exhausted();
      if (stop != StopReason::None) {
        out.outcome =
            stop == StopReason::Cancelled ? SearchOutcome::Cancelled : SearchOutcome::TimeLimit;
        return out;
      }
    }
    const int k = cur % kHeadings, c = cur / kHeadings, cx = c % w, cy = c / w;
    // The goal is its cell at the heading nearest the goal yaw, so the last
    // turn (under 22.5 degrees) is small; turning on the spot at the goal is
    // part of the search, where its sweep is checked.
    if (cx == gcx && cy == gcy && k == kGoal) {
      reached = cur;
      break;
    }
    auto relax = [&](int nx, int ny, int nk, double step) {
      const int next = id(nx, ny, nk);
      if (closed[static_cast<std::size_t>(next)]) return;
      const double nc = cost[static_cast<std::size_t>(cur)] + step;
      if (nc < cost[static_cast<std::size_t>(next)]) {
        cost[static_cast<std::size_t>(next)] = nc;
        parent[static_cast<std::size_t>(next)] = cur;
        open.push({nc + heuristic(nx, ny), next});
      }
    };
    const double len = (k % 2 ? std::sqrt(2.0) : 1.0) * res;
    for (int dir : {1, -1}) {
      const int nx = cx + dir * kDx[k], ny = cy + dir * kDy[k];
      if (!freeAt(nx, ny, 2 * k)) continue;
      relax(nx, ny, k, len * factor(g.index(nx, ny)) * (dir > 0 ? 1.0 : 1.5));
    }
    for (int turn : {1, -1}) {
      const int nk = (k + turn + kHeadings) % kHeadings;
      const int half = (2 * k + turn + 2 * kHeadings) % (2 * kHeadings);
      if (!freeAt(cx, cy, half) || !freeAt(cx, cy, 2 * nk)) continue;
      relax(cx, cy, nk, 0.1 + res);
    }
  }
  if (reached < 0) return out;
  std::vector<int> chain;
  for (int p = reached; p >= 0; p = parent[static_cast<std::size_t>(p)]) chain.push_back(p);
  std::reverse(chain.begin(), chain.end());
  // Rows: the exact start, the lattice states (collinear runs merged), the
  // exact goal position, then the goal yaw. Yaw is kept continuous.
  double yaw = startYaw;
  auto pushRow = [&](double x, double y, double targetYaw) {
    yaw += wrapAngle(targetYaw - yaw);
    if (!out.rows.empty()) {
      const auto& b = out.rows.back();
      if (std::abs(b[0] - x) < 1e-12 && std::abs(b[1] - y) < 1e-12 && std::abs(b[2] - yaw) < 1e-9)
        return;
    }
    out.rows.push_back({x, y, yaw});
  };
  pushRow(sx, sy, startYaw);
  for (std::size_t i = 0; i < chain.size(); ++i) {
    const int k = chain[i] % kHeadings, c = chain[i] / kHeadings;
    const bool last = i + 1 == chain.size();
    // Skip the middle of straight runs.
    if (!last && i > 0 && chain[i + 1] % kHeadings == k && chain[i - 1] % kHeadings == k) continue;
    const double x = i == 0 ? sx : (last ? gx : g.centreX(c % w));
    const double y = i == 0 ? sy : (last ? gy : g.centreY(c / w));
    pushRow(x, y, k * 2 * kPi / kHeadings);
  }
  pushRow(gx, gy, goalYaw);
  if (out.rows.size() == 1) out.rows.push_back(out.rows.front());
  out.outcome = SearchOutcome::Found;
  return out;
}

}  // namespace tasp::motion::nav

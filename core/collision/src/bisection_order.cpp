#include "tasp/collision/bisection_order.hpp"

#include <utility>

namespace tasp::collision {

std::vector<std::size_t> bisectionOrder(std::size_t steps) {
  std::vector<std::size_t> out;
  if (steps < 2) return out;
  out.reserve(steps - 1);
  // Breadth first over the intervals, so every level of midpoints comes
  // before the next, finer one.
  std::vector<std::pair<std::size_t, std::size_t>> intervals{{0, steps}};
  intervals.reserve(2 * steps);
  for (std::size_t next = 0; next < intervals.size(); ++next) {
    const auto [lo, hi] = intervals[next];
    if (hi - lo < 2) continue;
    const std::size_t mid = lo + (hi - lo) / 2;
    out.push_back(mid);
    intervals.emplace_back(lo, mid);
    intervals.emplace_back(mid, hi);
  }
  return out;
}

}  // namespace tasp::collision

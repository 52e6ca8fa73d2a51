// Path shortcutting: pick two points on the path at random (seeded), and if
// the straight segment between them is collision-free at the checker's
// resolution, splice it in. Ours rather than OMPL's simplifier so that the
// result depends only on our seed and our collision checks.
#include <algorithm>
#include <cmath>
#include <random>

#include "tasp/motion/motion.hpp"

namespace tasp::motion {

namespace {
std::vector<double> lerp(const std::vector<double>& a, const std::vector<double>& b, double t) {
  std::vector<double> r(a.size());
  for (std::size_t k = 0; k < a.size(); ++k) r[k] = a[k] + t * (b[k] - a[k]);
  return r;
}
}  // namespace

Trajectory shortcut(const collision::CollisionWorld& world, const scene::SceneState& state,
                    int robot, const std::vector<int>& variables, Trajectory path,
                    std::size_t attempts, std::uint64_t seed,
                    const collision::CollisionQuery& query, double resolution) {
  path.times.clear();
  auto& wp = path.waypoints;
  std::mt19937_64 rng(seed);
  for (std::size_t a = 0; a < attempts && wp.size() > 2; ++a) {
    std::uniform_int_distribution<std::size_t> pick(0, wp.size() - 2);
    std::size_t i = pick(rng), j = pick(rng);
    if (i == j) continue;
    if (i > j) std::swap(i, j);
    const double ti = std::uniform_real_distribution<double>(0, 1)(rng);
    const double tj = std::uniform_real_distribution<double>(0, 1)(rng);
    const auto p = lerp(wp[i], wp[i + 1], ti);
    const auto q = lerp(wp[j], wp[j + 1], tj);
    // Check exactly the segments the spliced path will have: the pieces of
    // the old segments up to p and from q are new segments too, sampled at
    // other points than the old ones were.
    // (The answer alone: motionValid fails a shortcut through an obstacle
    // early.)
    if (!world.motionValid(state, robot, variables, {wp[i], p, q, wp[j + 1]}, query, resolution))
      continue;
    // wp[0..i], p, q, wp[j+1..]
    std::vector<std::vector<double>> next(wp.begin(),
                                          wp.begin() + static_cast<std::ptrdiff_t>(i) + 1);
    next.push_back(p);
    next.push_back(q);
    next.insert(next.end(), wp.begin() + static_cast<std::ptrdiff_t>(j) + 1, wp.end());
    wp = std::move(next);
  }
  // Drop waypoints whose neighbours see each other directly.
  for (std::size_t i = 1; i + 1 < wp.size();) {
    if (world.motionValid(state, robot, variables, {wp[i - 1], wp[i + 1]}, query, resolution))
      wp.erase(wp.begin() + static_cast<std::ptrdiff_t>(i));
    else
      ++i;
  }
  return path;
}

}  // namespace tasp::motion

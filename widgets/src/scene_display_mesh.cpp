#include "scene_display_mesh.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <unordered_map>
#include <unordered_set>

namespace tasp::widgets::detail {
namespace {

using Tri = std::array<std::uint32_t, 3>;

struct TriHash {
  std::size_t operator()(const Tri& t) const {
    std::uint64_t h = t[0];
    h = h * 0x9E3779B97F4A7C15ULL + t[1];
    h = h * 0x9E3779B97F4A7C15ULL + t[2];
    return static_cast<std::size_t>(h ^ (h >> 29));
  }
};

// Appends the triangle (a, b, c) unless it is degenerate or already there in
// any winding: clustering folds the two sides of a thin plate onto one
// another, and drawing both would only cost time (OSG does not cull back
// faces by default, so one side shows from both directions).
void addTriangle(std::uint32_t a, std::uint32_t b, std::uint32_t c,
                 std::unordered_set<Tri, TriHash>& seen, std::vector<Tri>& out) {
  if (a == b || b == c || a == c) return;
  Tri key{a, b, c};
  std::sort(key.begin(), key.end());
  if (seen.insert(key).second) out.push_back({a, b, c});
}

DisplayMesh weld(const tasp::scene::TriangleMesh& mesh) {
  struct KeyHash {
    std::size_t operator()(const std::array<std::uint32_t, 3>& k) const { return TriHash{}(k); }
  };
  std::unordered_map<std::array<std::uint32_t, 3>, std::uint32_t, KeyHash> index;
  index.reserve(mesh.vertices.size());
  std::vector<std::uint32_t> remap(mesh.vertices.size());
  DisplayMesh out;
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const auto& v = mesh.vertices[i];
    const std::array<float, 3> f{static_cast<float>(v.x), static_cast<float>(v.y),
                                 static_cast<float>(v.z)};
    // +0.0f: -0 and +0 are one point but not one bit pattern.
    const std::array<std::uint32_t, 3> key{std::bit_cast<std::uint32_t>(f[0] + 0.0f),
                                           std::bit_cast<std::uint32_t>(f[1] + 0.0f),
                                           std::bit_cast<std::uint32_t>(f[2] + 0.0f)};
    auto [it, inserted] = index.try_emplace(key, static_cast<std::uint32_t>(out.vertices.size()));
    if (inserted) out.vertices.push_back(f);
    remap[i] = it->second;
  }
  std::unordered_set<Tri, TriHash> seen;
  seen.reserve(mesh.triangles.size());
  out.triangles.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) {
    if (t[0] >= remap.size() || t[1] >= remap.size() || t[2] >= remap.size()) continue;
    addTriangle(remap[t[0]], remap[t[1]], remap[t[2]], seen, out.triangles);
  }
  return out;
}

// Clusters `in` on a grid of `cells` cells along its longest side.
DisplayMesh cluster(const DisplayMesh& in, const std::array<float, 3>& lo, float extent,
                    std::uint64_t cells) {
  const double cell = static_cast<double>(extent) / static_cast<double>(cells);
  const std::uint64_t stride = cells + 1;
  std::unordered_map<std::uint64_t, std::uint32_t> index;
  index.reserve(in.vertices.size());
  std::vector<std::uint32_t> remap(in.vertices.size());
  std::vector<std::array<double, 3>> sum;
  std::vector<std::uint32_t> count;
  for (std::size_t i = 0; i < in.vertices.size(); ++i) {
    std::uint64_t key = 0;
    for (std::size_t a = 0; a < 3; ++a) {
      const double c = std::floor((in.vertices[i][a] - lo[a]) / cell);
      key =
          key * stride + static_cast<std::uint64_t>(std::clamp(c, 0.0, static_cast<double>(cells)));
    }
    auto [it, inserted] = index.try_emplace(key, static_cast<std::uint32_t>(sum.size()));
    if (inserted) {
      sum.push_back({0, 0, 0});
      count.push_back(0);
    }
    for (std::size_t a = 0; a < 3; ++a) sum[it->second][a] += in.vertices[i][a];
    ++count[it->second];
    remap[i] = it->second;
  }
  DisplayMesh out;
  out.vertices.reserve(sum.size());
  // The mean of a cell's vertices, not its centre: surfaces then stay where
  // they were instead of snapping to the grid.
  for (std::size_t c = 0; c < sum.size(); ++c) {
    const double n = count[c];
    out.vertices.push_back({static_cast<float>(sum[c][0] / n), static_cast<float>(sum[c][1] / n),
                            static_cast<float>(sum[c][2] / n)});
  }
  std::unordered_set<Tri, TriHash> seen;
  seen.reserve(in.triangles.size());
  for (const auto& t : in.triangles)
    addTriangle(remap[t[0]], remap[t[1]], remap[t[2]], seen, out.triangles);
  return out;
}

}  // namespace

DisplayMesh makeDisplayMesh(const tasp::scene::TriangleMesh& mesh, std::size_t maxTriangles) {
  DisplayMesh welded = weld(mesh);
  if (welded.triangles.size() <= maxTriangles || welded.vertices.empty()) return welded;

  std::array<float, 3> lo = welded.vertices.front(), hi = lo;
  for (const auto& v : welded.vertices)
    for (std::size_t a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], v[a]);
      hi[a] = std::max(hi[a], v[a]);
    }
  const float extent = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
  if (!(extent > 0)) return welded;

  // The finest grid that meets the budget. The triangle count grows with
  // the grid resolution (not strictly, but near enough for a bisection);
  // about a dozen passes over the mesh.
  std::uint64_t low = 2, high = 2048;
  while (low < high) {
    const std::uint64_t mid = (low + high + 1) / 2;
    if (cluster(welded, lo, extent, mid).triangles.size() <= maxTriangles)
      low = mid;
    else
      high = mid - 1;
  }
  return cluster(welded, lo, extent, low);
}

}  // namespace tasp::widgets::detail

// The in-memory proxy cache: worlds are built over and over for the same
// models (every plan, every verification, every benchmark run), and a hull
// costs far more than a lookup.
#include "mesh_proxy.hpp"

#include <cstring>
#include <limits>
#include <mutex>
#include <unordered_map>
#include <vector>

#include "tasp/collision/convex_hull.hpp"

namespace tasp::collision {

namespace {

struct Entry {
  std::vector<scene::Vec3> points;            // the scaled vertices the proxy was made from
  std::shared_ptr<const fcl::Convexd> proxy;  // null: the mesh has no volume
  std::uint64_t lastUse = 0;
};

std::uint64_t hashPoints(const std::vector<scene::Vec3>& points) {
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a over the coordinates' bytes
  for (const auto& p : points) {
    const double c[3] = {p.x, p.y, p.z};
    unsigned char bytes[sizeof c];
    std::memcpy(bytes, c, sizeof c);
    for (unsigned char b : bytes) h = (h ^ b) * 1099511628211ull;
  }
  return h;
}

// Kept after the worlds that used them are gone (a planner builds a world
// per run, the verifier another), bounded by the vertices the entries hold:
// past the bound the least recently used entries go.
constexpr std::size_t kMaxCachedPoints = 4'000'000;

std::mutex gMutex;
std::unordered_multimap<std::uint64_t, Entry> gCache;
std::size_t gCachedPoints = 0;
std::uint64_t gClock = 0;

void evictUntil(std::size_t room) {
  while (gCachedPoints + room > kMaxCachedPoints) {
    auto oldest = gCache.end();
    std::uint64_t oldestUse = std::numeric_limits<std::uint64_t>::max();
    for (auto it = gCache.begin(); it != gCache.end(); ++it)
      if (it->second.lastUse < oldestUse) {
        oldestUse = it->second.lastUse;
        oldest = it;
      }
    if (oldest == gCache.end()) return;
    gCachedPoints -= oldest->second.points.size();
    gCache.erase(oldest);
  }
}

}  // namespace

std::shared_ptr<const fcl::Convexd> meshProxy(const scene::TriangleMesh& mesh, scene::Vec3 scale) {
  std::vector<scene::Vec3> points;
  points.reserve(mesh.vertices.size());
  for (const auto& v : mesh.vertices)
    points.push_back({v.x * scale.x, v.y * scale.y, v.z * scale.z});
  const std::uint64_t key = hashPoints(points);
  std::lock_guard lock(gMutex);
  auto [first, last] = gCache.equal_range(key);
  for (auto it = first; it != last; ++it) {
    if (it->second.points != points) continue;
    it->second.lastUse = ++gClock;
    return it->second.proxy;
  }
  Entry entry;
  if (auto hull = enclosingHull(points, kProxyMargin)) {
    auto vertices = std::make_shared<std::vector<Eigen::Vector3d>>();
    vertices->reserve(hull->vertices.size());
    for (const auto& v : hull->vertices) vertices->emplace_back(v.x, v.y, v.z);
    auto faces = std::make_shared<std::vector<int>>();
    faces->reserve(hull->triangles.size() * 4);
    for (const auto& t : hull->triangles) faces->insert(faces->end(), {3, t[0], t[1], t[2]});
    auto convex =
        std::make_shared<fcl::Convexd>(vertices, static_cast<int>(hull->triangles.size()), faces);
    // FCL fills the local bounding box lazily otherwise; done here, before
    // the geometry is shared, so no query ever writes to it.
    convex->computeLocalAABB();
    entry.proxy = std::move(convex);
  }
  entry.lastUse = ++gClock;
  if (points.size() <= kMaxCachedPoints) {
    evictUntil(points.size());
    gCachedPoints += points.size();
    entry.points = std::move(points);
    return gCache.emplace(key, std::move(entry))->second.proxy;
  }
  return entry.proxy;
}

}  // namespace tasp::collision

// The in-memory proxy cache: worlds are built over and over for the same
// models (every plan, every verification, every benchmark run), and a hull
// costs far more than a lookup.
#include "mesh_proxy.hpp"

#include <cstring>
#include <mutex>
#include <unordered_map>
#include <vector>

#include "tasp/collision/convex_hull.hpp"

namespace tasp::collision {

namespace {

struct Entry {
  std::vector<scene::Vec3> points;  // the scaled vertices the proxy was made from
  std::weak_ptr<const fcl::Convexd> proxy;
  bool flat = false;  // no volume: no proxy (kept so the hull is not retried)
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

std::mutex gMutex;
std::unordered_multimap<std::uint64_t, Entry> gCache;

// Bounded by the meshes alive in the process: entries whose proxy no world
// holds any more are dropped as new ones come in.
void pruneExpired() {
  for (auto it = gCache.begin(); it != gCache.end();)
    it = !it->second.flat && it->second.proxy.expired() ? gCache.erase(it) : std::next(it);
  if (gCache.size() > 4096) gCache.clear();  // flat entries only: cheap to recompute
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
    if (it->second.flat) return nullptr;
    if (auto p = it->second.proxy.lock()) return p;
    gCache.erase(it);
    break;
  }
  pruneExpired();
  Entry entry;
  std::shared_ptr<const fcl::Convexd> proxy;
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
    proxy = convex;
  } else {
    entry.flat = true;
  }
  entry.proxy = proxy;
  entry.points = std::move(points);
  gCache.emplace(key, std::move(entry));
  return proxy;
}

}  // namespace tasp::collision

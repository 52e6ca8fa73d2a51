// Convex hulls through qhull's reentrant API (libqhull_r): one qhT per
// call, so hulls may be computed on several threads at once.
#include "tasp/collision/convex_hull.hpp"

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

#include <cmath>
#include <cstdio>
#include <limits>
#include <map>

namespace tasp::collision {

namespace {

// qhull writes its diagnostics to a FILE; core code never prints, so they
// go nowhere.
struct NullFile {
  std::FILE* file = std::fopen("/dev/null", "w");
  ~NullFile() {
    if (file) std::fclose(file);
  }
};

}  // namespace

std::optional<ConvexHull> enclosingHull(std::span<const scene::Vec3> points, double margin) {
  if (points.size() < 4 || !(margin >= 0)) return std::nullopt;
  std::vector<coordT> coords;
  coords.reserve(points.size() * 3);
  for (const auto& p : points) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) return std::nullopt;
    coords.insert(coords.end(), {p.x, p.y, p.z});
  }
  NullFile sink;
  qhT qhStorage;
  qhT* qh = &qhStorage;
  qh_zero(qh, sink.file);
  // Qt: triangulated facets (FCL's convex type wants simple faces).
  char options[] = "qhull Qt";
  const int failed = qh_new_qhull(qh, 3, static_cast<int>(points.size()), coords.data(), False,
                                  options, nullptr, sink.file);
  std::optional<ConvexHull> out;
  if (!failed) {
    ConvexHull hull;
    std::map<int, int> index;  // qhull point id -> hull vertex
    vertexT* vertex = nullptr;
    FORALLvertices {
      const int id = qh_pointid(qh, vertex->point);
      index[id] = static_cast<int>(hull.vertices.size());
      hull.vertices.push_back(points[static_cast<std::size_t>(id)]);
    }
    facetT* facet = nullptr;
    FORALLfacets {
      if (qh_setsize(qh, facet->vertices) != 3) continue;
      std::array<int, 3> tri{};
      for (int k = 0; k < 3; ++k) {
        auto* v = static_cast<vertexT*>(facet->vertices->e[k].p);
        tri[static_cast<std::size_t>(k)] = index.at(qh_pointid(qh, v->point));
      }
      const scene::Vec3 n{facet->normal[0], facet->normal[1], facet->normal[2]};
      const auto& a = hull.vertices[static_cast<std::size_t>(tri[0])];
      const auto& b = hull.vertices[static_cast<std::size_t>(tri[1])];
      const auto& c = hull.vertices[static_cast<std::size_t>(tri[2])];
      if (scene::dot(scene::cross(b - a, c - a), n) < 0) std::swap(tri[1], tri[2]);
      hull.triangles.push_back(tri);
      hull.normals.push_back(n);
      hull.offsets.push_back(facet->offset);
    }
    if (hull.triangles.size() >= 4) out = std::move(hull);
  }
  qh_freeqhull(qh, !qh_ALL);
  int curlong = 0, totlong = 0;
  qh_memfreeshort(qh, &curlong, &totlong);
  if (!out) return out;

  // Grow: scale about the vertices' mean (strictly inside a hull with
  // volume) so that the nearest face plane moves out by `margin`; every
  // other plane, being farther from the centre, moves out by more.
  ConvexHull& hull = *out;
  scene::Vec3 centre{};
  for (const auto& v : hull.vertices) centre = centre + v;
  centre = (1.0 / static_cast<double>(hull.vertices.size())) * centre;
  double nearest = std::numeric_limits<double>::infinity();
  for (std::size_t f = 0; f < hull.normals.size(); ++f)
    nearest = std::min(nearest, -(scene::dot(hull.normals[f], centre) + hull.offsets[f]));
  // A sliver (centre within a micrometre of a face) would need a huge
  // scale: treat it as flat.
  if (!(nearest > 1e-6)) return std::nullopt;
  const double s = 1 + margin / nearest;
  for (auto& v : hull.vertices) v = centre + s * (v - centre);
  for (std::size_t f = 0; f < hull.normals.size(); ++f) {
    // Plane n.x + o = 0 scaled about c: n.x + (s o - (1 - s) n.c) = 0.
    hull.offsets[f] = s * hull.offsets[f] - (1 - s) * scene::dot(hull.normals[f], centre);
  }
  return out;
}

}  // namespace tasp::collision

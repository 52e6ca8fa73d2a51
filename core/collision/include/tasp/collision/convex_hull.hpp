#pragma once
// core/collision: convex hulls of point sets (qhull behind this interface),
// the conservative collision proxies of mesh geometry
// (CollisionWorld::Options::geometry).
//
// A proxy must enclose its mesh, or a check on proxies could clear a pair
// whose meshes meet. The hull of the mesh's vertices encloses the mesh's
// triangles; `margin` then pushes every face plane out by at least that
// distance (the hull is scaled about an interior point), so that the
// tolerances of the convex-convex test (GJK stops within ~1e-6) cannot turn
// touching meshes into separated proxies.

#include <array>
#include <optional>
#include <span>
#include <vector>

#include "tasp/scene/transform.hpp"

namespace tasp::collision {

struct ConvexHull {
  std::vector<scene::Vec3> vertices;
  std::vector<std::array<int, 3>> triangles;  // counter-clockwise seen from outside
  // One outward unit normal and offset per triangle: n.x + offset <= 0 inside.
  std::vector<scene::Vec3> normals;
  std::vector<double> offsets;
};

// The convex hull of `points` grown by `margin` (metres, >= 0). nullopt when
// the points span no volume (fewer than four, or all on a plane or a line):
// such a mesh has no proxy and is always checked exactly.
std::optional<ConvexHull> enclosingHull(std::span<const scene::Vec3> points, double margin);

}  // namespace tasp::collision

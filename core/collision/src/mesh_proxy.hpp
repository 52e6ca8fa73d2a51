#pragma once
// Private to core/collision: the conservative collision proxy of a mesh
// (its convex hull grown by kProxyMargin, as FCL's convex type), shared by
// every CollisionWorld of the process that uses the same mesh.
#include <fcl/geometry/shape/convex.h>

#include <memory>

#include "tasp/scene/geometry.hpp"

namespace tasp::collision {

// How far the proxy's faces lie outside the mesh's hull, metres: well above
// the convex-convex test's tolerance (FCL's GJK, ~1e-6), so touching meshes
// never have separated proxies; small enough to clear near misses.
inline constexpr double kProxyMargin = 1e-4;

// The proxy of `mesh` scaled by `scale`, or null when the mesh spans no
// volume (it is then always checked exactly). Computed once per mesh content
// and scale and kept for the process (keyed by a hash of the scaled
// vertices, compared in full on a hit; at most 4 M vertices' worth of
// entries, least recently used dropped first); thread-safe.
std::shared_ptr<const fcl::Convexd> meshProxy(const scene::TriangleMesh& mesh, scene::Vec3 scale);

}  // namespace tasp::collision

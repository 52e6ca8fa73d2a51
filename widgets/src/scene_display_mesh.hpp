#pragma once
// Private to widgets/: the copy of a visual mesh the 3D view draws. Mesa's
// software renderer draws only a few million triangles a second, and the
// iiwa's visual meshes alone have over 400 000, so large meshes are reduced
// by vertex clustering: vertices that fall into one cell of a uniform grid
// merge into their mean, and triangles that collapse are dropped. It is
// fast (linear, a few milliseconds per mesh), needs no connectivity, and
// keeps silhouettes within one cell, which is what a viewport needs;
// edge-collapse simplifiers look better per triangle but take seconds on
// these meshes. No OSG here so that it can be tested on its own.

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "tasp/scene/geometry.hpp"

namespace tasp::widgets::detail {

struct DisplayMesh {
  std::vector<std::array<float, 3>> vertices;
  std::vector<std::array<std::uint32_t, 3>> triangles;
};

// Exact duplicates welded (STL files repeat every vertex per triangle, which
// would leave smoothing nothing to average), and clustered down to at most
// `maxTriangles` when the mesh has more.
DisplayMesh makeDisplayMesh(const tasp::scene::TriangleMesh& mesh, std::size_t maxTriangles);

}  // namespace tasp::widgets::detail

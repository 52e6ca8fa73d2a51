#pragma once
// core/scene mesh loading (assimp behind this interface). Only the formats
// robot descriptions use are accepted: STL (binary and ASCII), COLLADA (.dae)
// and Wavefront OBJ. The file's extension must name one of them and its first
// bytes must look like it, so a file never reaches one of assimp's other
// importers. COLLADA files are read the way ROS reads them: the <up_axis>
// tag is ignored (see projects/models/README.md).
//
// Bounds: an importer's time and memory grow with the size of its input, so
// the loader refuses files over MeshLimits::maxFileBytes before importing and
// meshes over MeshLimits::maxTriangles after; a binary STL whose header
// disagrees with its size is refused without importing.

#include <cstddef>
#include <memory>
#include <mutex>
#include <string>
#include <unordered_map>

#include "tasp/scene/geometry.hpp"

namespace tasp::scene {

struct MeshLimits {
  std::size_t maxFileBytes = std::size_t{64} << 20;  // 64 MiB
  std::size_t maxTriangles = 4'000'000;
};

struct MeshLoadResult {
  std::shared_ptr<const TriangleMesh> mesh;  // null on error
  std::string error;                         // why, when mesh is null
};

// Reads every mesh in the file, with node transforms applied, as one
// triangle soup. An empty mesh (no triangles) is an error.
MeshLoadResult loadMesh(const std::string& path, const MeshLimits& limits = {});

// Loads each file once; thread-safe. Robots and scenes that share a cache
// share the mesh data.
class MeshCache {
 public:
  explicit MeshCache(MeshLimits limits = {}) : limits_(limits) {}
  MeshLoadResult load(const std::string& resolvedPath);

 private:
  MeshLimits limits_;
  std::mutex mutex_;
  std::unordered_map<std::string, MeshLoadResult> loaded_;
};

}  // namespace tasp::scene

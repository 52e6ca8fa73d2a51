#pragma once
// core/scene mesh loading (assimp behind this interface). Only the formats
// robot descriptions use are accepted: STL (binary and ASCII), COLLADA (.dae)
// and Wavefront OBJ. The file's extension must name one of them and its first
// bytes must look like it, so a file never reaches one of assimp's other
// importers. COLLADA files are read the way ROS reads them: the <up_axis>
// tag is ignored (see projects/models/README.md).
//
// Bounds: an importer's time and memory grow with what it builds, so before
// assimp sees a file the loader reads it (a regular file of at most
// MeshLimits::maxFileBytes, never a FIFO or a device) and counts what it will
// build from the text itself: a binary STL's header must agree with its
// size; ASCII STL facets, OBJ faces and COLLADA primitives (with every
// <instance_node> and <instance_geometry> expanded) give at most
// maxTriangles triangles; OBJ objects, groups and materials, COLLADA nodes
// after instancing, and COLLADA primitive elements number at most maxNodes;
// COLLADA instancing is at most maxDepth deep and has no cycle (assimp would
// recurse on one until the stack overflows). Assimp reads the file from that
// memory copy and can open no other file (an OBJ's `mtllib` is ignored:
// collision needs no materials). After import, vertices must be finite and
// within kMaxMagnitude.
//
// What the pre-checks cannot foresee is contained: assimp imports in a
// forked copy of the process, bounded by MeshLimits::importSeconds and
// importMemoryBytes, and hands the triangles back through a pipe. An
// importer that crashes (Debian's assimp 5.2 does, on some malformed
// COLLADA), runs out of memory or time ends that copy only, and the load
// fails with the reason. A MeshCache also bounds the triangles of all the
// meshes it holds together (maxCachedTriangles) and reads a file reached
// through two paths (a symlink, a hard link) once.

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
  std::size_t maxNodes = 100'000;
  std::size_t maxDepth = 200;
  std::size_t maxCachedTriangles = 16'000'000;  // MeshCache: all meshes together
  // The import itself runs in a forked copy of the process with these
  // bounds (tasp/common/isolated_call.hpp).
  double importSeconds = 60;
  std::size_t importMemoryBytes = std::size_t{4} << 30;  // 4 GiB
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
  // The same file by identity (device, inode, size, modification time).
  std::unordered_map<std::string, MeshLoadResult> byIdentity_;
  std::size_t cachedTriangles_ = 0;
};

}  // namespace tasp::scene

// libFuzzer target: mesh import on arbitrary bytes. The first byte picks
// the format (COLLADA, STL, OBJ). Our pre-checks (mesh_precheck.hpp) run on
// the bytes directly; then the whole import (pre-checks, then assimp's
// importer in its forked, bounded copy of the process) from a scratch file
// of that extension, because the loader reads files only. Neither may crash
// or hang this process on anything.
//
// Debian 12's assimp 5.2 crashes on fuzzed input: mesh_fuzz found SEGVs
// inside libassimp within a minute (an OBJ face naming an undefined vertex,
// now refused by the OBJ pre-check; a COLLADA float_array shorter than its
// accessor, tests/data/hostile/mesh/importer_crash.dae) and files that make
// it allocate gigabytes. Those end the importer's copy, not the fuzzer,
// since the import runs isolated (tasp/common/isolated_call.hpp).
// TASP_FUZZ_ASSIMP=0 fuzzes the pre-checks only (much faster: no fork).
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <string>

#include "mesh_precheck.hpp"
#include "tasp/scene/mesh.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  tasp::scene::MeshLimits limits;
  limits.maxTriangles = 20'000;
  limits.maxNodes = 2'000;
  limits.maxDepth = 50;
  limits.importSeconds = 10;
  limits.importMemoryBytes = std::size_t{1} << 30;
  const std::string_view text(reinterpret_cast<const char*>(data + 1), size - 1);
  switch (data[0] % 3) {
    case 0: (void)tasp::scene::detail::precheckCollada(text, limits); break;
    case 1: (void)tasp::scene::detail::precheckStl(text, limits); break;
    default: (void)tasp::scene::detail::precheckObj(text, limits); break;
  }
  static const bool withAssimp = [] {
    const char* v = std::getenv("TASP_FUZZ_ASSIMP");
    return !(v && std::string(v) == "0");
  }();
  if (!withAssimp) return 0;
  static const char* kExtensions[] = {".dae", ".stl", ".obj"};
  const std::string path =
      "/tmp/tasp-mesh-fuzz-" + std::to_string(::getpid()) + kExtensions[data[0] % 3];
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data + 1), static_cast<std::streamsize>(size - 1));
  }
  const auto r = tasp::scene::loadMesh(path, limits);
  if (r.mesh) {
    // Whatever loads is within the limits and indexes its own vertices.
    if (r.mesh->triangles.size() > limits.maxTriangles) __builtin_trap();
    for (const auto& t : r.mesh->triangles)
      for (std::uint32_t i : t)
        if (i >= r.mesh->vertices.size()) __builtin_trap();
  }
  return 0;
}

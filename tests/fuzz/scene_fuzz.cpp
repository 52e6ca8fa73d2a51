// libFuzzer target: the scene-file loader (YAML, every key's checks, poses,
// regions, locations). Relative paths resolve into an empty directory, so
// URDFs, meshes and maps are reported missing rather than read.
#include <cstddef>
#include <cstdint>
#include <string>

#include "tasp/scene/scene_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static tasp::scene::MeshCache meshes;
  const std::string text(reinterpret_cast<const char*>(data), size);
  auto r = tasp::scene::loadSceneFromString(text, "fuzz.yaml", "/nonexistent-tasp-fuzz", meshes);
  if (r.scene) tasp::scene::SceneState state(r.scene);
  return 0;
}

// libFuzzer target: the URDF loader (tinyxml2 pre-pass, urdfdom, conversion
// and checks). Mesh paths resolve into an empty directory, so meshes are
// reported missing rather than read.
#include <cstddef>
#include <cstdint>
#include <string>

#include "tasp/scene/robot.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static tasp::scene::MeshCache meshes;
  const std::string text(reinterpret_cast<const char*>(data), size);
  auto r = tasp::scene::loadRobotFromString(text, "fuzz.urdf", "/nonexistent-tasp-fuzz", meshes);
  if (r.robot) {
    // Whatever loads must be usable: FK over the neutral configuration.
    std::vector<tasp::scene::Transform> poses;
    r.robot->forwardKinematics(tasp::scene::Transform::identity(), r.robot->neutralConfiguration(),
                               poses);
  }
  return 0;
}

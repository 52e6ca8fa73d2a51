#pragma once
// widgets/SceneStory: what a project's 3D view is about. The robot that
// acts, the objects its goal names (`(erased b1)`: b1) and every scene part
// that is a PDDL object or constant (the ones worth a label). The view
// frames the robot and the goal's objects by default, draws the goal's
// objects in their own colour and labels the PDDL objects.

#include <string>
#include <vector>

namespace tasp::project {
struct LoadedProject;
}

namespace tasp::widgets {

struct SceneStory {
  std::string robot;               // scene name of the project's robot, or ""
  std::vector<std::string> goal;   // scene parts the goal names, in goal order
  std::vector<std::string> named;  // scene parts that are PDDL objects/constants
  [[nodiscard]] bool empty() const { return robot.empty() && goal.empty() && named.empty(); }
  bool operator==(const SceneStory&) const = default;
};

// The story of a loaded project: only names of robots, furniture and objects
// of its scene are kept (a PDDL room or location has no body to frame).
// Parts of a project that did not load are left out.
[[nodiscard]] SceneStory storyOf(const project::LoadedProject& project);

}  // namespace tasp::widgets

#include "tasp/widgets/scene_story.hpp"

#include <algorithm>
#include <cctype>

#include "tasp/pddl/ast.hpp"
#include "tasp/project/project.hpp"
#include "tasp/scene/scene.hpp"

namespace tasp::widgets {
namespace {

// PDDL names are lower-cased when read; scene names keep their case.
bool samePddlName(const std::string& pddl, const std::string& scene) {
  return pddl.size() == scene.size() &&
         std::equal(pddl.begin(), pddl.end(), scene.begin(), [](char a, char b) {
           return a == static_cast<char>(std::tolower(static_cast<unsigned char>(b)));
         });
}

// The scene's own spelling of a PDDL name, or "" when no part has it.
std::string scenePart(const scene::Scene& scene, const std::string& pddl) {
  for (const auto& r : scene.robots)
    if (samePddlName(pddl, r.name)) return r.name;
  for (const auto& o : scene.objects)
    if (samePddlName(pddl, o.name)) return o.name;
  return {};
}

void addOnce(std::vector<std::string>& list, std::string name) {
  if (!name.empty() && std::find(list.begin(), list.end(), name) == list.end())
    list.push_back(std::move(name));
}

// Objects named by the goal's atoms, wherever they sit in the formula
// (and, or, not, quantifiers); variables are skipped.
void goalObjects(const pddl::Formula& f, const scene::Scene& scene, std::vector<std::string>& out) {
  if (f.kind == pddl::FormulaKind::Atom || f.kind == pddl::FormulaKind::Equals)
    for (const pddl::Term& t : f.atom.args)
      if (!t.isVariable) addOnce(out, scenePart(scene, t.name.text));
  for (const pddl::Formula& c : f.children) goalObjects(c, scene, out);
}

}  // namespace

SceneStory storyOf(const project::LoadedProject& loaded) {
  SceneStory story;
  if (!loaded.scene) return story;
  const scene::Scene& scene = *loaded.scene;
  if (loaded.project && scene.findRobot(loaded.project->robot)) story.robot = loaded.project->robot;
  if (loaded.problem) {
    goalObjects(loaded.problem->goal, scene, story.goal);
    for (const pddl::TypedName& o : loaded.problem->objects)
      addOnce(story.named, scenePart(scene, o.name.text));
  }
  if (loaded.domain)
    for (const pddl::TypedName& c : loaded.domain->constants)
      addOnce(story.named, scenePart(scene, c.name.text));
  return story;
}

}  // namespace tasp::widgets

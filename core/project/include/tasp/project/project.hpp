#pragma once
// core/project: a TASP project file (YAML) names the PDDL domain and problem,
// the scene, the robot whose skills these are, the skill inventory with
// envelopes, per-object grasp and placement sets, and planner settings.
// Format: docs/project-format.md. Loading checks every named file and the
// agreement between them (skill <-> PDDL action, problem objects <-> scene
// entities) with located diagnostics; saving writes back what was loaded.
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tasp/common/budget.hpp"
#include "tasp/common/diagnostics.hpp"
#include "tasp/pddl/ast.hpp"
#include "tasp/scene/package_resolver.hpp"
#include "tasp/scene/scene.hpp"
#include "tasp/skills/skill_spec.hpp"

namespace tasp::scene {
class MeshCache;
}

namespace tasp::project {

// The skill inventory's data types live in core/skills (the skills refine
// with them); the project reads and writes them.
using skills::Execution;
using skills::ObjectSpec;
using skills::SkillSpec;

struct PlannerSettings {
  double timeLimit = 60;  // seconds for the whole run
  std::uint64_t seed = 1;
  int samplesPerAction = 20;  // initiation samples tried per action refinement
  int maxReplans = 20;        // task plans tried
  // A* (LM-cut): the shortest task plans on every shipped project and
  // generated family member (tamp_bench --task-planners), where greedy
  // searches add detours (issue 13); shipped projects name their own.
  std::string taskPlanner = "astar";
  std::string motionPlanner = "rrtconnect";
  double motionTimeLimit = 2.0;  // seconds per head/tail motion plan
  double resolution = 0.02;      // collision-check resolution of trajectories
  // A released object must rest on a support at most this far below it
  // (docs/tasp-plan.md, "Supported placements"), metres.
  double placementTolerance = 0.005;
  bool failureReasoning = true;
  // Anytime: after the first refined plan, keep looking for refined plans
  // with fewer actions until none exists or the time limit is reached.
  bool anytime = false;
};

struct Project {
  std::string path;        // the project file
  std::string domainFile;  // as written (relative to the project file)
  std::string problemFile;
  std::string sceneFile;
  std::string robot;                            // scene robot that executes the skills
  std::vector<std::string> packages;            // `packages:` folders, as written (relative)
  std::string obstructionPredicate = "blocks";  // (blocks ?obstacle ?target)
  PlannerSettings planner;
  std::vector<SkillSpec> skills;
  std::vector<ObjectSpec> objects;

  [[nodiscard]] const SkillSpec* findSkillForAction(std::string_view action) const;
  [[nodiscard]] const ObjectSpec* findObject(std::string_view name) const;
  // A file named in the project, resolved against the project's folder.
  [[nodiscard]] std::string resolve(const std::string& relative) const;
};

// A project and everything it names, loaded and cross-checked.
struct LoadedProject {
  std::optional<Project> project;  // present unless the file could not be read/parsed
  std::optional<pddl::Domain> domain;
  std::optional<pddl::Problem> problem;
  std::shared_ptr<const scene::Scene> scene;  // null when the scene failed to load
  Diagnostics diagnostics;                    // of the project file and every file it names
  [[nodiscard]] bool ok() const {
    return project && domain && problem && scene && !diagnostics.hasErrors();
  }
};

// `path` is the project file (commands that take a folder holding
// project.yaml turn it into the file first: projectFilePath). The scene's
// models and package:// URIs are found through `packages` with the
// project's own `packages:` folders added (projectPackages); the overloads
// without one search the environment's folders.
//
// `budget` is polled while the project and every file it names load: a
// stop request (Ctrl-C) or the end of its time ends loading with an error.
// Files a project names outside its own folder (absolute paths, `../`,
// symlinks out) are warnings: a downloaded project can name any file the
// user can read.
LoadedProject loadProject(const std::string& path, scene::MeshCache& meshes,
                          const Budget& budget = {});
LoadedProject loadProject(const std::string& path, scene::MeshCache& meshes,
                          const scene::PackageResolver& packages, const Budget& budget = {});
// For tests and the studio's unsaved buffers: the project text given, the
// files it names read from disk relative to `displayPath`'s folder.
LoadedProject loadProjectFromString(const std::string& yamlText, const std::string& displayPath,
                                    scene::MeshCache& meshes, const Budget& budget = {});
LoadedProject loadProjectFromString(const std::string& yamlText, const std::string& displayPath,
                                    scene::MeshCache& meshes,
                                    const scene::PackageResolver& packages,
                                    const Budget& budget = {});

// The project file a command names: `fileOrFolder` itself, or
// FOLDER/project.yaml when it is a folder.
std::string projectFilePath(const std::string& fileOrFolder);
// `base` with the project's `packages:` folders (those that exist) added:
// what its scene is loaded with.
scene::PackageResolver projectPackages(const Project& project, const scene::PackageResolver& base);

// The project as YAML, in the format loadProject reads; loading the result
// gives an equal Project (round trip).
std::string writeProject(const Project& project);

}  // namespace tasp::project

// A project skeleton made from a robot (robot_project.hpp). The files are
// written as text with comments, not through writeProject, because they are
// a starting point for a person to edit: they say what each part is for.
#include "tasp/project/robot_project.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <variant>

#include "tasp/common/files.hpp"
#include "tasp/scene/scene_file.hpp"

namespace tasp::project {

namespace {

namespace fs = std::filesystem;
using scene::Transform;
using scene::Vec3;

constexpr double kPi = 3.14159265358979323846;
constexpr double kGap = 0.002;  // between a resting object and what it rests on

// Millimetre text: "0.4500" -> "0.45".
std::string mm(double v) {
  if (std::abs(v) < 5e-5) v = 0;
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4f", v);
  std::string s = buf;
  while (!s.empty() && s.back() == '0') s.pop_back();
  if (!s.empty() && s.back() == '.') s.pop_back();
  return s == "-0" ? "0" : s;
}

std::string vec(const Vec3& v) { return "[" + mm(v.x) + ", " + mm(v.y) + ", " + mm(v.z) + "]"; }

// Points a shape contributes to extents: mesh vertices (scaled), box
// corners, the corners of a sphere's or cylinder's bounding box.
std::vector<Vec3> samplePoints(const scene::Shape& shape) {
  std::vector<Vec3> out;
  auto corners = [&](Vec3 half) {
    for (int i = 0; i < 8; ++i)
      out.push_back({i & 1 ? half.x : -half.x, i & 2 ? half.y : -half.y, i & 4 ? half.z : -half.z});
  };
  if (const auto* b = std::get_if<scene::Box>(&shape)) corners(0.5 * b->size);
  if (const auto* s = std::get_if<scene::Sphere>(&shape))
    corners({s->radius, s->radius, s->radius});
  if (const auto* c = std::get_if<scene::Cylinder>(&shape))
    corners({c->radius, c->radius, 0.5 * c->length});
  if (const auto* m = std::get_if<scene::MeshShape>(&shape))
    if (m->mesh)
      for (const Vec3& v : m->mesh->vertices)
        out.push_back({v.x * m->scale.x, v.y * m->scale.y, v.z * m->scale.z});
  return out;
}

bool isBelow(const scene::RobotModel& m, int link, int ancestor) {
  for (int cur = link; cur >= 0;) {
    if (cur == ancestor) return true;
    const int pj = m.links()[static_cast<std::size_t>(cur)].parentJoint;
    cur = pj < 0 ? -1 : m.joints()[static_cast<std::size_t>(pj)].parentLink;
  }
  return false;
}

// package://NAME/rest when `file` lies in a package the resolver knows,
// else `file` relative to `folder`.
std::string uriFor(const std::string& file, const std::string& folder,
                   const scene::PackageResolver& packages) {
  // The innermost package holding the file (projects/models/ros/... is in
  // both tasp_models and its own ROS package).
  const fs::path f = fs::path(file).lexically_normal();
  std::string best, bestRel;
  for (const auto& [name, dir] : packages.packages()) {
    const fs::path rel = f.lexically_relative(dir);
    if (rel.empty() || *rel.begin() == ".." ||
        (!best.empty() && rel.string().size() >= bestRel.size()))
      continue;
    best = name;
    bestRel = rel.string();
  }
  if (!best.empty()) return "package://" + best + "/" + bestRel;
  return fs::path(file).lexically_relative(fs::absolute(folder).lexically_normal()).string();
}

// Each file whole or not at all (writeFileAtomically): an interrupted
// write never leaves a half-written project file behind.
bool writeText(const fs::path& p, const std::string& text, std::string& why) {
  why = writeFileAtomically(p.string(), text);
  return why.empty();
}

const char* kDomain = R"(; A pick domain made with the project (File > New Project from Robot).
; Add actions here and bind each to a skill in project.yaml. The TASP loop
; adds (blocks ?obstacle ?target) when a refinement fails because of an object.
(define (domain pick-from-table)
  (:requirements :strips :typing :negative-preconditions :universal-preconditions
                 :conditional-effects)
  (:types item surface - object)
  (:predicates
    (on ?i - item ?s - surface)
    (holding ?i - item)
    (hand-empty)
    (blocks ?obstacle - item ?target - item))

  (:action pick
    :parameters (?i - item ?s - surface)
    :precondition (and (on ?i ?s) (hand-empty)
                       (forall (?o - item) (not (blocks ?o ?i))))
    :effect (and (holding ?i) (not (hand-empty)) (not (on ?i ?s))
                 (forall (?t - item) (not (blocks ?i ?t))))))
)";

const char* kProblem = R"(; Pick up the box from the table.
(define (problem pick-the-box)
  (:domain pick-from-table)
  (:objects box - item table - surface)
  (:init (on box table) (hand-empty))
  (:goal (holding box)))
)";

}  // namespace

std::optional<RobotProjectLayout> suggestLayout(const scene::RobotInstance& robot,
                                                const RobotProjectOptions& options) {
  if (!robot.model) return std::nullopt;
  const scene::RobotModel& m = *robot.model;
  const scene::JointGroup* group = robot.findGroup(options.group);
  if (!group || group->base || group->variables.empty()) return std::nullopt;
  int eeLink = -1;
  Transform tip;
  if (!options.toolLink.empty()) {
    auto l = m.findLink(options.toolLink);
    if (!l) return std::nullopt;
    eeLink = *l;
  } else {
    const scene::EndEffector* ee = robot.findEndEffector(options.endEffector);
    if (!ee) return std::nullopt;
    eeLink = ee->link;
    tip = ee->tip;
  }
  std::vector<double> q = robot.initial;
  if (q.size() != m.dof()) q = m.neutralConfiguration();
  std::vector<Transform> poses;
  m.forwardKinematics(Transform{}, q, poses);

  // The group's first joint: where the arm starts.
  const int firstVar = *std::min_element(group->variables.begin(), group->variables.end());
  const scene::Joint& first =
      m.joints()[static_cast<std::size_t>(m.variables()[static_cast<std::size_t>(firstVar)].joint)];
  const Vec3 shoulder =
      (poses[static_cast<std::size_t>(first.parentLink)] * first.origin).translation;
  // Reach: the link offsets from there to the tool point.
  double reach = scene::norm(tip.translation);
  for (int cur = eeLink; cur >= 0 && cur != first.childLink;) {
    const int pj = m.links()[static_cast<std::size_t>(cur)].parentJoint;
    if (pj < 0) break;
    const scene::Joint& j = m.joints()[static_cast<std::size_t>(pj)];
    reach += scene::norm(j.origin.translation);
    cur = j.parentLink;
  }

  // How far the tool's links (fingers) reach past its frame along its z.
  const Transform toolInv = (poses[static_cast<std::size_t>(eeLink)] * tip).inverse();
  double toolLength = 0;
  // The bottom of the base and its footprint: the links welded to the root.
  double baseBottom = 0, footprint = 0;
  bool haveBase = false;
  const int rootBody = m.links().front().rigidBody;
  for (std::size_t l = 0; l < m.links().size(); ++l) {
    const bool inTool = isBelow(m, static_cast<int>(l), eeLink);
    const bool inBase = m.links()[l].rigidBody == rootBody;
    if (!inTool && !inBase) continue;
    for (const scene::Geometry& g : m.links()[l].collisions) {
      const Transform world = poses[l] * g.origin;
      for (const Vec3& p : samplePoints(g.shape)) {
        const Vec3 w = world * p;
        if (inTool) toolLength = std::max(toolLength, (toolInv * w).z);
        if (inBase) {
          baseBottom = haveBase ? std::min(baseBottom, w.z) : w.z;
          footprint = std::max(footprint, std::hypot(w.x, w.y));
          haveBase = true;
        }
      }
    }
  }

  RobotProjectLayout out;
  out.tip = tip.translation;
  const double half = 0.5 * out.boxSize;
  const bool gripper = toolLength > 0.02;
  if (gripper) {
    // The tool point 12 mm inside the fingertips, at the box's centre.
    out.tip = tip.translation + Vec3{0, 0, toolLength - 0.012};
    out.grasp = Transform{scene::fromRpy(kPi, 0, 0), {0, 0, 0}};
  } else {
    // A bare flange (a vacuum cup): 5 mm above the top face.
    out.grasp = Transform{scene::fromRpy(kPi, 0, 0), {0, 0, half + 0.005}};
  }
  const double tableTop = (haveBase ? baseBottom : 0) - 0.005;
  const double distance = std::clamp(0.45 * reach, 0.25, 1.5);
  out.boxCentre = {shoulder.x + distance, shoulder.y, tableTop + kGap + half};
  const double nearEdge = std::max(footprint + 0.05, out.boxCentre.x - 0.25);
  const double farEdge = out.boxCentre.x + 0.25;
  out.tableSize = {std::max(0.1, farEdge - nearEdge), 0.8, 0.05};
  out.tableCentre = {0.5 * (nearEdge + farEdge), shoulder.y, tableTop - 0.025};
  return out;
}

RobotProjectResult writeRobotProject(const scene::RobotInstance& robot,
                                     const RobotProjectOptions& o, const RobotProjectLayout& layout,
                                     const scene::PackageResolver& packages) {
  RobotProjectResult r;
  const fs::path folder = fs::absolute(o.folder).lexically_normal();
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec) {
    r.error = "cannot create " + folder.string() + ": " + ec.message();
    return r;
  }
  if (fs::exists(folder / "project.yaml", ec)) {
    r.error = folder.string() + " already holds a project.yaml";
    return r;
  }
  const std::string name = o.robotName.empty() ? "robot" : o.robotName;
  const std::string acmFile = name + ".acm.yaml";

  std::string sceneText =
      "# The robot " + name +
      " and a box to pick from a table in front of it, made with\n"
      "# File > New Project from Robot (docs/scene-format.md). Move things, add objects,\n"
      "# and keep `tasp scene check` (or the studio's Problems) clean.\n";
  sceneText += "robots:\n  - name: " + name + "\n";
  sceneText += "    urdf: " + uriFor(o.urdf, folder.string(), packages) + "\n";
  if (!o.srdf.empty()) sceneText += "    srdf: " + uriFor(o.srdf, folder.string(), packages) + "\n";
  if (!o.initialStates.empty()) {
    sceneText += "    initial: [";
    for (std::size_t i = 0; i < o.initialStates.size(); ++i)
      sceneText += (i ? ", " : "") + o.initialStates[i];
    sceneText += "]\n";
  }
  if (!o.groupJoints.empty()) {
    sceneText += "    groups:\n      " + o.group + ": {joints: [";
    for (std::size_t i = 0; i < o.groupJoints.size(); ++i)
      sceneText += (i ? ", " : "") + o.groupJoints[i];
    sceneText += "]}\n";
  }
  std::string eeName = o.endEffector.empty() ? "tool" : o.endEffector;
  sceneText +=
      "    # The end effector that picks (the first one is the skills' default); its\n"
      "    # tip is the tool point, where a grasp pose puts the box.\n";
  sceneText += "    end_effectors:\n      " + eeName + ": {";
  if (!o.toolLink.empty()) sceneText += "link: " + o.toolLink + ", group: " + o.group + ", ";
  sceneText += "tip: {xyz: " + vec(layout.tip) + "}}\n";
  if (o.allowed) sceneText += "    allowed_collisions: " + acmFile + "\n";
  sceneText += "objects:\n";
  sceneText += "  - name: table\n    pose: {xyz: " + vec(layout.tableCentre) +
               "}\n    box: " + vec(layout.tableSize) + "\n";
  sceneText += "  - name: box\n    movable: true\n    pose: {xyz: " + vec(layout.boxCentre) +
               "}\n    box: " + vec({layout.boxSize, layout.boxSize, layout.boxSize}) + "\n";

  const Vec3 g = layout.grasp.translation;
  std::string projectText =
      "# A project made from the robot " + name +
      " (File > New Project from Robot,\n"
      "# docs/project-format.md): pick the box from the table. Edit the PDDL files,\n"
      "# the scene and the skills; the Problems panel lists what does not fit.\n"
      "domain: domain.pddl\nproblem: problem.pddl\nscene: scene.yaml\nrobot: " +
      name + "\n";
  if (!o.packageFolders.empty()) {
    projectText += "packages: [";
    for (std::size_t i = 0; i < o.packageFolders.size(); ++i)
      projectText +=
          (i ? ", " : "") + fs::path(o.packageFolders[i]).lexically_relative(folder).string();
    projectText += "]\n";
  }
  projectText +=
      "obstruction_predicate: blocks\n"
      "planner: {time_limit: 60, seed: 1, samples_per_action: 8, max_replans: 5,\n"
      "          task_planner: astar, motion_planner: rrtconnect, motion_time_limit: 2,\n"
      "          resolution: 0.02, failure_reasoning: true}\n"
      "objects:\n"
      "  # Top-down grasps: the tool's z axis down, in two headings.\n"
      "  box:\n    grasps:\n"
      "      - {xyz: " +
      vec(g) + ", rpy: [3.14159265, 0, 0]}\n      - {xyz: " + vec(g) +
      ", rpy: [3.14159265, 0, 1.5707963]}\n"
      "skills:\n"
      "  - name: Pick\n    action: pick\n    class: motion\n    parameters: [?i, ?s]\n"
      "    initiation: {hand_empty: true}\n    termination: {attach: ?i}\n"
      "    obstruction_target: ?i\n";

  std::string why;
  if (!writeText(folder / "domain.pddl", kDomain, why) ||
      !writeText(folder / "problem.pddl", kProblem, why) ||
      !writeText(folder / "scene.yaml", sceneText, why) ||
      !writeText(folder / "project.yaml", projectText, why)) {
    r.error = "cannot write the project files into " + folder.string() + ": " + why;
    return r;
  }
  if (o.allowed) {
    scene::RobotInstance inst = robot;
    inst.name = name;
    inst.allowed = *o.allowed;
    if (std::string err = scene::writeAllowedCollisions((folder / acmFile).string(), inst);
        !err.empty()) {
      r.error = err;
      return r;
    }
  }
  r.projectFile = (folder / "project.yaml").string();
  return r;
}

}  // namespace tasp::project

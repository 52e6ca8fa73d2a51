// Project files (YAML), documented in docs/project-format.md. The loader reads
// the project with the scene loader's strict Reader (unknown keys, wrong
// types and non-finite numbers are located errors), loads the domain, problem
// and scene it names, and then checks that they agree: every skill binds a
// domain action with the right arity, every parameter an envelope names is
// one of the skill's, furniture joint values are within limits, problem
// objects are scene entities, and so on. It keeps going after an error, so
// one run lists as many problems as it can.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <climits>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "tasp/common/files.hpp"
#include "tasp/pddl/load.hpp"
#include "tasp/pddl/model.hpp"
#include "tasp/project/project.hpp"
#include "tasp/scene/detail/yaml_reader.hpp"
#include "tasp/scene/package_resolver.hpp"
#include "tasp/scene/scene_file.hpp"
#include "tasp/skills/skill_class.hpp"

namespace tasp::project {

namespace {

namespace fs = std::filesystem;
using scene::detail::Fields;
using scene::detail::joined;
using scene::detail::Keys;
using scene::detail::num;
using scene::detail::posText;
using scene::detail::rangeOf;
using scene::detail::Reader;
using scene::detail::Value;

constexpr double kLimitTolerance = 1e-9;
constexpr double kMinResolution = 1e-4, kMaxResolution = 1.0;  // m or rad

constexpr std::array<std::string_view, 9> kTopKeys{
    "domain",  "problem", "scene",  "robot",   "obstruction_predicate",
    "planner", "objects", "skills", "packages"};
constexpr std::array<std::string_view, 11> kPlannerKeys{
    "time_limit",        "seed",         "samples_per_action",
    "max_replans",       "task_planner", "motion_planner",
    "motion_time_limit", "resolution",   "placement_tolerance",
    "failure_reasoning", "anytime"};
constexpr std::array<std::string_view, 2> kObjectKeys{"grasps", "placements"};
constexpr std::array<std::string_view, 12> kSkillKeys{
    "name",        "action",    "class", "parameters",         "initiation",
    "termination", "path_file", "path",  "obstruction_target", "touches",
    "tail",        "execution"};
constexpr std::array<std::string_view, 5> kInitiationKeys{"base", "end_effector", "holding",
                                                          "hand_empty", "gripper_opening"};
constexpr std::array<std::string_view, 6> kTerminationKeys{"base",   "end_effector", "furniture",
                                                           "attach", "detach",       "place_on"};
constexpr std::array<std::string_view, 7> kBaseKeys{"relative_to",   "x",     "y", "facing", "yaw",
                                                    "yaw_tolerance", "within"};
constexpr std::array<std::string_view, 5> kEndEffectorKeys{
    "name", "relative_to", "poses", "position_tolerance", "orientation_tolerance"};
constexpr std::array<std::string_view, 3> kFurnitureKeys{"furniture", "joint", "value"};
constexpr std::array<std::string_view, 6> kExecutionKeys{"builtin", "noise", "failure_rate",
                                                         "program", "args",  "timeout"};

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

std::string plural(std::size_t n, std::string_view word) {
  return std::to_string(n) + " " + std::string(word) + (n == 1 ? "" : "s");
}

// "a, b" or "none".
std::string listOrNone(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out.empty() ? "none" : out;
}

bool isExecutable(const fs::path& p) {
  std::error_code ec;
  if (!fs::is_regular_file(p, ec)) return false;
  const fs::perms perms = fs::status(p, ec).permissions();
  if (ec) return false;
  return (perms & (fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec)) !=
         fs::perms::none;
}

// The folder a file is really in, symlinks resolved as far as they exist.
fs::path realPath(const fs::path& p) {
  std::error_code ec;
  fs::path a = fs::absolute(p, ec);
  if (ec) a = p;
  fs::path c = fs::weakly_canonical(a, ec);
  return (ec ? a : c).lexically_normal();
}

bool isInside(const fs::path& file, const fs::path& folder) {
  const fs::path rel = file.lexically_relative(folder);
  return !rel.empty() && *rel.begin() != ".." && !rel.is_absolute();
}

class ProjectLoader {
 public:
  ProjectLoader(const Reader& reader, scene::MeshCache& meshes,
                const scene::PackageResolver& packages, LoadedProject& out, const Budget& budget)
      : r_(reader), meshes_(meshes), packages_(packages), out_(out), budget_(budget) {}

  void load(const YAML::Node& root) {
    if (root.IsNull()) {
      r_.error(root.Mark().is_null() ? YAML::Mark() : root.Mark(),
               "the project file is empty; expected a mapping with " + joined(kTopKeys));
      return;
    }
    auto top = r_.topMapping(root, "the project", "project file", Keys(kTopKeys));
    if (!top) return;
    out_.project.emplace();
    p_ = &*out_.project;
    p_->path = r_.file();
    rootMark_ = top->mark;
    folder_ = realPath(fs::path(p_->path).parent_path().empty() ? fs::path(".")
                                                                : fs::path(p_->path).parent_path());

    const Value* domain = required(*top, "domain");
    const Value* problem = required(*top, "problem");
    const Value* sceneFile = required(*top, "scene");
    const Value* robot = required(*top, "robot");
    const bool domainExists = domain && fileName(*domain, "domain file", p_->domainFile);
    const bool problemExists = problem && fileName(*problem, "problem file", p_->problemFile);
    const bool sceneExists = sceneFile && fileName(*sceneFile, "scene file", p_->sceneFile);
    if (const Value* v = top->get("packages")) packageFolders(*v);
    if (domainExists && !stopped(domain->mark)) loadPddl(*domain, problemExists);
    if (sceneExists && !stopped(sceneFile->mark)) loadSceneFile(*sceneFile);
    if (robot) robotName(*robot);
    if (const Value* v = top->get("obstruction_predicate"))
      if (auto s = r_.name(*v)) p_->obstructionPredicate = lower(*s);
    if (const Value* v = top->get("planner")) planner(*v);
    if (const Value* v = top->get("objects")) objects(*v);
    if (const Value* v = top->get("skills"))
      if (auto items = r_.list(*v, "skills"))
        for (const Value& item : *items) skill(item);

    if (stopped(top->mark)) return;
    crossCheckObjects(sceneFile);
    crossCheckRoles();
    actionsWithoutSkill();
    obstructionPredicate(top->get("obstruction_predicate"));
    sceneFilesOutside(sceneFile);
  }

 private:
  // True (after one error saying so) once the budget says stop.
  bool stopped(const YAML::Mark& at) {
    if (stopReported_) return true;
    const StopReason why = budget_.exhausted();
    if (why == StopReason::None) return false;
    r_.error(at, why == StopReason::Cancelled ? "stopped while loading the project (cancelled)"
                                              : "stopped while loading the project (time limit)");
    stopReported_ = true;
    return true;
  }

  // A warning when `path` (a file the project names, resolved) lies outside
  // the project's folder.
  void warnIfOutside(const Value& v, std::string_view key, const std::string& path) {
    const fs::path real = realPath(path);
    if (isInside(real, folder_)) return;
    r_.warning(v.mark, "`" + std::string(key) + "` names a file outside the project folder " +
                           tasp::quoted(folder_.string()) + ": " + tasp::quoted(real.string()));
  }

  // One warning at `scene:` listing the files the scene (its URDFs, meshes,
  // map, allowed-collision files) reads outside the project folder.
  void sceneFilesOutside(const Value* sceneValue) {
    const scene::Scene* sc = out_.scene.get();
    if (!sc || !sceneValue) return;
    std::vector<std::string> files, meshes;  // outside the folder, each once
    auto note = [&](const std::string& path, std::vector<std::string>& into) {
      if (path.empty()) return;
      const std::string real = realPath(path).string();
      if (isInside(real, folder_)) return;
      if (std::find(into.begin(), into.end(), real) == into.end()) into.push_back(real);
    };
    auto shapes = [&](const std::vector<scene::Geometry>& gs) {
      for (const scene::Geometry& g : gs)
        if (const auto* m = std::get_if<scene::MeshShape>(&g.shape); m && m->mesh)
          note(m->mesh->sourcePath, meshes);
    };
    for (const scene::RobotInstance& r : sc->robots) {
      if (r.model) {
        note(r.model->sourcePath(), files);
        for (const scene::Link& l : r.model->links()) {
          shapes(l.visuals);
          shapes(l.collisions);
        }
      }
      note(r.allowedCollisionsPath, files);
    }
    for (const scene::SceneObject& o : sc->objects) {
      if (o.model) note(o.model->sourcePath(), files);
      shapes(o.geometry);
    }
    if (sc->map) note(sc->map->sourcePath, files);
    if (files.empty() && meshes.empty()) return;
    std::string list;
    for (std::size_t i = 0; i < files.size() && i < 3; ++i)
      list += (i ? ", " : "") + tasp::quoted(files[i]);
    if (files.size() > 3) list += " and " + std::to_string(files.size() - 3) + " more";
    if (!meshes.empty())
      list += (list.empty() ? "" : ", and ") + plural(meshes.size(), "mesh file");
    r_.warning(sceneValue->mark,
               sceneLabel() + " reads " + plural(files.size() + meshes.size(), "file") +
                   " outside the project folder " + tasp::quoted(folder_.string()) + ": " + list);
  }
  // ---- top level -----------------------------------------------------------

  const Value* required(const Fields& f, std::string_view key) {
    const Value* v = f.get(key);
    if (!v) r_.error(f.mark, "the project has no `" + std::string(key) + "`");
    return v;
  }

  // Reads a file name; true when the file it names exists.
  bool fileName(const Value& v, std::string_view what, std::string& out) {
    auto s = r_.name(v);
    if (!s) return false;
    out = *s;
    const std::string path = p_->resolve(*s);
    if (std::string why = notARegularFile(path); !why.empty()) {
      // A missing file keeps the short message; a FIFO, device or folder says
      // what it is (none of them is ever opened).
      r_.error(v.mark, "cannot open " + std::string(what) + " " + tasp::quoted(path) +
                           (why == "does not exist" || why == "is a directory" ? std::string()
                                                                               : ": it " + why));
      return false;
    }
    warnIfOutside(v, what, path);
    return true;
  }

  void loadPddl(const Value& domainValue, bool withProblem) {
    pddl::LoadedTask task = pddl::loadTask(
        p_->resolve(p_->domainFile), withProblem ? p_->resolve(p_->problemFile) : "", budget_);
    r_.diagnostics().append(task.diagnostics);
    if (!task.domain)
      r_.error(domainValue.mark, "the domain " + tasp::quoted(p_->domainFile) +
                                     " could not be loaded (" +
                                     plural(task.diagnostics.errorCount(), "error") + ")");
    out_.domain = std::move(task.domain);
    out_.problem = std::move(task.problem);
    if (out_.domain)
      objects_ = pddl::ObjectTable(*out_.domain, out_.problem ? &*out_.problem : nullptr);
  }

  // `packages:`: folders searched for ROS packages by the scene (after the
  // command line's); a folder that does not exist is a warning, so that a
  // project copied elsewhere still loads through the other folders.
  void packageFolders(const Value& v) {
    auto items = r_.list(v, "package folders");
    if (!items) return;
    for (const Value& item : *items) {
      auto rel = r_.name(item);
      if (!rel) continue;
      p_->packages.push_back(*rel);
      std::error_code ec;
      if (!fs::is_directory(p_->resolve(*rel), ec))
        r_.warning(item.mark, "package folder " + tasp::quoted(p_->resolve(*rel)) +
                                  " does not exist; skipped");
    }
  }

  void loadSceneFile(const Value& v) {
    scene::SceneLoadResult res = scene::loadScene(p_->resolve(p_->sceneFile), meshes_,
                                                  projectPackages(*p_, packages_), budget_);
    r_.diagnostics().append(res.diagnostics);
    if (!res.scene)
      r_.error(v.mark, "the scene " + tasp::quoted(p_->sceneFile) + " could not be loaded (" +
                           plural(res.diagnostics.errorCount(), "error") + ")");
    out_.scene = std::move(res.scene);
  }

  [[nodiscard]] std::string sceneLabel() const { return "scene " + tasp::quoted(p_->sceneFile); }

  void robotName(const Value& v) {
    auto name = r_.name(v);
    if (!name) return;
    p_->robot = *name;
    const scene::Scene* s = out_.scene.get();
    if (!s) return;
    auto idx = s->findRobot(*name);
    std::vector<std::string> robots;
    for (const scene::RobotInstance& ri : s->robots)
      if (!ri.articulated) robots.push_back(ri.name);
    if (!idx) {
      r_.error(v.mark, tasp::quoted(*name) + " is not a robot of " + sceneLabel() +
                           " (robots: " + listOrNone(robots) + ")");
      return;
    }
    const scene::RobotInstance& ri = s->robots[static_cast<std::size_t>(*idx)];
    if (ri.articulated) {
      r_.error(v.mark, tasp::quoted(*name) + " is articulated furniture in " + sceneLabel() +
                           ", not a robot (robots: " + listOrNone(robots) + ")");
      return;
    }
    robot_ = &ri;
  }

  void planner(const Value& v) {
    auto f = r_.mapping(v, "planner", Keys(kPlannerKeys));
    if (!f) return;
    PlannerSettings& ps = p_->planner;
    if (const Value* x = f->get("time_limit"))
      if (auto d = r_.seconds(*x)) ps.timeLimit = *d;
    if (const Value* x = f->get("seed"))
      if (auto s = r_.unsignedInteger(*x)) ps.seed = *s;
    if (const Value* x = f->get("samples_per_action"))
      if (auto i = r_.integer(*x, 1, INT_MAX)) ps.samplesPerAction = static_cast<int>(*i);
    if (const Value* x = f->get("max_replans"))
      if (auto i = r_.integer(*x, 0, INT_MAX)) ps.maxReplans = static_cast<int>(*i);
    if (const Value* x = f->get("task_planner"))
      if (auto s = r_.name(*x)) ps.taskPlanner = *s;
    if (const Value* x = f->get("motion_planner"))
      if (auto s = r_.name(*x)) ps.motionPlanner = *s;
    if (const Value* x = f->get("motion_time_limit"))
      if (auto d = r_.seconds(*x)) ps.motionTimeLimit = *d;
    if (const Value* x = f->get("resolution")) {
      // Trajectories are checked every `resolution`: a tiny one is a check
      // that never ends.
      if (auto d = r_.positive(*x)) {
        if (*d < kMinResolution || *d > kMaxResolution)
          r_.error(x->mark, "`resolution` must be between " + num(kMinResolution) + " and " +
                                num(kMaxResolution) + ", got " + num(*d));
        else
          ps.resolution = *d;
      }
    }
    if (const Value* x = f->get("placement_tolerance"))
      if (auto d = r_.positive(*x)) ps.placementTolerance = *d;
    if (const Value* x = f->get("failure_reasoning"))
      if (auto b = r_.boolean(*x)) ps.failureReasoning = *b;
    if (const Value* x = f->get("anytime"))
      if (auto b = r_.boolean(*x)) ps.anytime = *b;
  }

  // A non-empty list of poses; nullopt after reporting when it is not.
  std::optional<std::vector<scene::Transform>> poses(const Value& v, const Reader& reader,
                                                     std::string_view what) {
    auto items = reader.list(v, "poses");
    if (!items) return std::nullopt;
    if (items->empty()) {
      reader.error(v.mark, std::string(what) + " must not be empty; give at least one pose");
      return std::nullopt;
    }
    std::vector<scene::Transform> out;
    bool ok = true;
    for (const Value& item : *items) {
      auto t = reader.pose(item);
      ok = ok && t.has_value();
      if (t) out.push_back(*t);
    }
    if (!ok) return std::nullopt;
    return out;
  }

  void objects(const Value& v) {
    auto f = r_.mapping(v, "objects", std::nullopt, "object");
    if (!f) return;
    for (const Fields::Entry& e : f->entries) {
      ObjectSpec spec;
      spec.name = e.key;
      spec.where = rangeOf(e.keyMark, e.key.size());
      if (const scene::Scene* s = out_.scene.get(); s && !s->findObject(e.key))
        r_.error(e.keyMark, tasp::quoted(e.key) + " is not an object of " + sceneLabel());
      auto parts = r_.mapping(e.value, "object", Keys(kObjectKeys));
      if (!parts) continue;
      const std::string owner = " of object " + tasp::quoted(e.key);
      if (const Value* g = parts->get("grasps"))
        if (auto ps = poses(*g, r_, "`grasps`" + owner)) spec.grasps = std::move(*ps);
      if (const Value* pl = parts->get("placements"))
        if (auto ps = poses(*pl, r_, "`placements`" + owner)) spec.placements = std::move(*ps);
      p_->objects.push_back(std::move(spec));
    }
  }

  // ---- skills ----------------------------------------------------------------

  // A parameter an envelope part names: must be one of the skill's.
  // What an envelope uses a parameter as; checked against the PDDL types
  // of the action's parameter once the problem and scene are loaded.
  enum class Role { Any, Region, EndEffector, Movable, Furniture };
  struct RoleUse {
    std::size_t skill = 0;  // index in p_->skills (the skill being read)
    std::string param, key;
    Role role = Role::Any;
    YAML::Mark mark;
  };

  std::string paramRef(const Value& v, const SkillSpec& s, const std::string& label,
                       Role role = Role::Any) {
    auto n = r_.name(v);
    if (!n) return "";
    if (std::find(s.parameters.begin(), s.parameters.end(), *n) == s.parameters.end())
      r_.error(v.mark, tasp::quoted(*n) + " is not a parameter of " + label +
                           " (parameters: " + listOrNone(s.parameters) + ")");
    else if (role != Role::Any) {
      std::string key = v.name;  // "`attach`": the key as messages quote it
      key.erase(std::remove(key.begin(), key.end(), '`'), key.end());
      roleUses_.push_back({p_->skills.size(), *n, key, role, v.mark});
    }
    return *n;
  }

  std::optional<skills::Interval> interval(const Value& v) {
    auto n = r_.numbers(v, 2);
    if (!n) return std::nullopt;
    if ((*n)[0] > (*n)[1]) {
      r_.error(v.mark, v.name + " must be [min, max] with min <= max, got [" + num((*n)[0]) + ", " +
                           num((*n)[1]) + "]");
      return std::nullopt;
    }
    return skills::Interval{(*n)[0], (*n)[1]};
  }

  std::optional<skills::BaseEnvelope> base(const Value& v, const SkillSpec& s,
                                           const std::string& label) {
    auto f = r_.mapping(v, "base", Keys(kBaseKeys));
    if (!f) return std::nullopt;
    skills::BaseEnvelope b;
    b.where = rangeOf(v.mark);
    if (const Value* x = f->get("relative_to"))
      b.relativeTo = paramRef(*x, s, label);
    else
      r_.error(v.mark, "`base` of " + label + " has no `relative_to`");
    if (const Value* x = f->get("x"))
      if (auto i = interval(*x)) b.x = *i;
    if (const Value* x = f->get("y"))
      if (auto i = interval(*x)) b.y = *i;
    if (const Value* x = f->get("facing"))
      if (auto d = r_.boolean(*x)) b.facing = *d;
    if (const Value* x = f->get("yaw"))
      if (auto d = r_.number(*x)) b.yaw = *d;
    if (const Value* x = f->get("yaw_tolerance"))
      if (auto d = r_.nonNegative(*x)) b.yawTolerance = *d;
    if (const Value* x = f->get("within")) b.within = paramRef(*x, s, label, Role::Region);
    return b;
  }

  std::optional<skills::EndEffectorEnvelope> endEffector(const Value& v, const SkillSpec& s,
                                                         const std::string& label) {
    auto f = r_.mapping(v, "end_effector", Keys(kEndEffectorKeys));
    if (!f) return std::nullopt;
    skills::EndEffectorEnvelope e;
    e.where = rangeOf(v.mark);
    if (const Value* x = f->get("name")) {
      if (auto n = r_.name(*x); n && !n->empty() && (*n)[0] == '?') {
        e.endEffector =
            paramRef(*x, s, label, Role::EndEffector);  // bound to an end effector by the action
      } else if (n) {
        e.endEffector = *n;
        if (robot_ && !robot_->findEndEffector(*n)) {
          std::vector<std::string> names;
          for (const scene::EndEffector& ee : robot_->endEffectors) names.push_back(ee.name);
          r_.error(x->mark, "robot " + tasp::quoted(robot_->name) + " has no end effector " +
                                tasp::quoted(*n) + " (end effectors: " + listOrNone(names) + ")");
        }
      }
    } else {
      r_.error(v.mark, "`end_effector` of " + label + " has no `name`");
    }
    if (const Value* x = f->get("relative_to"))
      e.relativeTo = paramRef(*x, s, label);
    else
      r_.error(v.mark, "`end_effector` of " + label + " has no `relative_to`");
    if (const Value* x = f->get("poses")) {
      if (auto ps = poses(*x, r_, "`poses` of the end effector of " + label)) e.poses = *ps;
    } else {
      r_.error(v.mark, "`end_effector` of " + label + " has no `poses`");
    }
    if (const Value* x = f->get("position_tolerance"))
      if (auto d = r_.nonNegative(*x)) e.positionTolerance = *d;
    if (const Value* x = f->get("orientation_tolerance"))
      if (auto d = r_.nonNegative(*x)) e.orientationTolerance = *d;
    return e;
  }

  void initiation(const Value& v, SkillSpec& s, const std::string& label) {
    auto f = r_.mapping(v, "initiation", Keys(kInitiationKeys));
    if (!f) return;
    skills::InitiationEnvelope& in = s.initiation;
    if (const Value* x = f->get("base")) in.base = base(*x, s, label);
    if (const Value* x = f->get("end_effector")) in.endEffector = endEffector(*x, s, label);
    if (const Value* x = f->get("holding")) in.holding = paramRef(*x, s, label, Role::Movable);
    if (const Value* x = f->get("hand_empty"))
      if (auto b = r_.boolean(*x)) in.handEmpty = *b;
    if (const Value* x = f->get("gripper_opening"))
      if (auto d = r_.nonNegative(*x)) in.gripperOpening = *d;
    if (in.handEmpty && !in.holding.empty())
      r_.error(f->find("hand_empty")->keyMark,
               label + ": `hand_empty: true` contradicts `holding: " + in.holding + "`");
  }

  void furnitureChanges(const Value& v, SkillSpec& s, const std::string& label,
                        const pddl::ActionDecl* action) {
    auto items = r_.list(v, "furniture changes");
    if (!items) return;
    for (const Value& item : *items) {
      auto f = r_.mapping(item, "furniture change", Keys(kFurnitureKeys));
      if (!f) continue;
      skills::FurnitureChange c;
      c.where = rangeOf(item.mark);
      bool ok = true;
      const Value* furniture = f->get("furniture");
      const Value* joint = f->get("joint");
      const Value* value = f->get("value");
      for (auto [key, val] : {std::pair{"furniture", furniture}, std::pair{"joint", joint},
                              std::pair{"value", value}}) {
        if (!val) {
          r_.error(item.mark, "a furniture change of " + label + " has no `" + key + "`");
          ok = false;
        }
      }
      if (furniture) c.furniture = paramRef(*furniture, s, label, Role::Furniture);
      if (joint) {
        auto j = r_.name(*joint);
        ok = ok && j.has_value();
        if (j) c.joint = *j;
      }
      if (value) {
        auto d = r_.number(*value);
        ok = ok && d.has_value();
        if (d) c.value = *d;
      }
      if (ok && furniture && joint && value)
        checkFurniture(c, s, action, *furniture, *joint, *value);
      s.termination.furniture.push_back(std::move(c));
    }
  }

  // For every problem object that fits the furniture parameter's type and is
  // articulated furniture in the scene: the joint exists and the value is
  // within its limits.
  void checkFurniture(const skills::FurnitureChange& c, const SkillSpec& s,
                      const pddl::ActionDecl* action, const Value& furnitureValue,
                      const Value& jointValue, const Value& valueValue) {
    const scene::Scene* sc = out_.scene.get();
    if (!action || !sc || !out_.domain) return;
    auto it = std::find(s.parameters.begin(), s.parameters.end(), c.furniture);
    if (it == s.parameters.end()) return;
    const auto index = static_cast<std::size_t>(it - s.parameters.begin());
    if (index >= action->params.size()) return;
    const std::vector<pddl::Name>& types = action->params[index].types;
    bool anyFurniture = false;
    const std::vector<std::string> fitting = objects_.objectsFitting(types);
    for (const std::string& object : fitting) {
      auto idx = sc->findRobot(object);
      if (!idx) continue;
      const scene::RobotInstance& ri = sc->robots[static_cast<std::size_t>(*idx)];
      if (!ri.articulated || !ri.model) continue;
      anyFurniture = true;
      auto var = ri.model->findVariable(c.joint);
      if (!var) {
        std::vector<std::string> joints;
        for (const scene::Variable& v : ri.model->variables()) joints.push_back(v.name);
        r_.error(jointValue.mark, "furniture " + tasp::quoted(object) + " has no joint " +
                                      tasp::quoted(c.joint) + " (joints: " + listOrNone(joints) +
                                      ")");
        continue;
      }
      const scene::Variable& v = ri.model->variables()[static_cast<std::size_t>(*var)];
      if (!v.continuous &&
          (c.value < v.lower - kLimitTolerance || c.value > v.upper + kLimitTolerance))
        r_.error(valueValue.mark, "value " + num(c.value) + " of joint " + tasp::quoted(c.joint) +
                                      " of furniture " + tasp::quoted(object) +
                                      " is outside its limits [" + num(v.lower) + ", " +
                                      num(v.upper) + "]");
    }
    // No object fits at all: the action never grounds in this problem (one
    // domain serves many), so there is nothing to check. Objects that fit
    // but none articulated is the author's slip.
    if (!anyFurniture && !fitting.empty())
      r_.error(furnitureValue.mark, "no object that fits parameter " + tasp::quoted(c.furniture) +
                                        " (type " + pddl::typeListText(types) + ") of action " +
                                        tasp::quoted(action->name.text) +
                                        " is articulated furniture in " + sceneLabel());
  }

  void termination(const Value& v, SkillSpec& s, const std::string& label,
                   const pddl::ActionDecl* action) {
    auto f = r_.mapping(v, "termination", Keys(kTerminationKeys));
    if (!f) return;
    skills::TerminationEnvelope& t = s.termination;
    if (const Value* x = f->get("base")) t.base = base(*x, s, label);
    if (const Value* x = f->get("end_effector")) t.endEffector = endEffector(*x, s, label);
    if (const Value* x = f->get("furniture")) furnitureChanges(*x, s, label, action);
    if (const Value* x = f->get("attach")) t.attach = paramRef(*x, s, label, Role::Movable);
    if (const Value* x = f->get("detach")) t.detach = paramRef(*x, s, label, Role::Movable);
    if (const Fields::Entry* x = f->find("place_on")) {
      t.placeOn = paramRef(x->value, s, label);
      if (!f->find("detach"))
        r_.error(x->keyMark, label + ": `place_on` needs `detach` (the object put down)");
    }
  }

  void pathFile(const Value& v, SkillSpec& s) {
    auto rel = r_.name(v);
    if (!rel) return;
    s.pathFile = *rel;
    const std::string path = p_->resolve(*rel);
    warnIfOutside(v, "path_file", path);
    auto text = scene::detail::readText(path, r_.diagnostics(), r_.file(), v.mark, "path file");
    if (!text) return;
    const Reader reader(path, r_.diagnostics());
    auto root = scene::detail::parseYaml(*text, reader);
    if (!root) return;
    if (!root->IsNull() && !root->IsSequence()) {
      reader.error(root->Mark(), "the path file must be a list of poses, got " +
                                     scene::detail::describeKind(*root));
      return;
    }
    if (auto ps = poses(Value{*root, root->Mark(), "the path file"}, reader, "the path file"))
      s.path = std::move(*ps);
  }

  void execution(const Value& v, SkillSpec& s, const std::string& label) {
    auto f = r_.mapping(v, "execution", Keys(kExecutionKeys));
    if (!f) return;
    Execution& e = s.execution;
    e.where = rangeOf(v.mark);
    const Fields::Entry* builtin = f->find("builtin");
    const Fields::Entry* program = f->find("program");
    std::optional<bool> b;
    if (builtin) b = r_.boolean(builtin->value);
    if (const Value* x = f->get("noise"))
      if (auto d = r_.nonNegative(*x)) e.noise = *d;
    if (const Value* x = f->get("failure_rate")) {
      if (auto d = r_.number(*x)) {
        if (*d < 0 || *d > 1)
          r_.error(x->mark, "`failure_rate` must be between 0 and 1, got " + num(*d));
        else
          e.failureRate = *d;
      }
    }
    if (program) {
      if (auto p = r_.name(program->value)) {
        e.program = *p;
        const std::string path = p_->resolve(*p);
        std::error_code ec;
        if (fs::exists(path, ec)) warnIfOutside(program->value, "program", path);
        if (!fs::exists(path, ec))
          r_.error(program->value.mark,
                   "the program " + tasp::quoted(path) + " of " + label + " does not exist");
        else if (!isExecutable(path))
          r_.error(program->value.mark, "the program " + tasp::quoted(path) + " of " + label +
                                            " is not an executable file");
      }
    }
    if (const Value* x = f->get("args")) {
      if (auto items = r_.list(*x, "arguments")) {
        for (const Value& item : *items)
          if (auto a = r_.string(item)) e.args.push_back(*a);
      }
    }
    if (const Value* x = f->get("timeout"))
      if (auto d = r_.seconds(*x)) e.timeout = *d;
    if (b && *b && program) {
      r_.error(program->keyMark, label + ": `builtin: true` and `program` exclude each other");
    } else if (b && !*b && !program) {
      r_.error(builtin->value.mark, label + ": `builtin: false` needs a `program`");
    }
    e.builtin = b ? *b : !program;
  }

  void skill(const Value& v) {
    auto f = r_.mapping(v, "skill", Keys(kSkillKeys));
    if (!f) return;
    SkillSpec s;
    s.where = rangeOf(v.mark);
    s.execution.where = s.where;
    if (const Value* x = f->get("name")) {
      if (auto n = r_.name(*x)) {
        s.name = *n;
        auto [it, inserted] = skillNames_.emplace(*n, x->mark);
        if (!inserted)
          r_.error(x->mark, "duplicate skill name " + tasp::quoted(*n) + " (first at " +
                                posText(it->second) + ")");
      }
    } else {
      r_.error(v.mark, "a skill has no `name`");
    }
    const std::string label =
        "skill " + (s.name.empty() ? std::string("at ") + posText(v.mark) : tasp::quoted(s.name));

    const pddl::ActionDecl* action = nullptr;
    if (const Value* x = f->get("action")) {
      if (auto a = r_.name(*x)) {
        s.action = lower(*a);
        if (out_.domain) {
          for (const pddl::ActionDecl& decl : out_.domain->actions)
            if (decl.name.text == s.action) action = &decl;
          if (!action) r_.error(x->mark, label + " binds unknown action " + tasp::quoted(*a));
        }
        auto [it, inserted] = boundActions_.emplace(s.action, std::pair{s.name, x->mark});
        if (!inserted)
          r_.error(x->mark, label + " binds action " + tasp::quoted(s.action) + ", which skill " +
                                tasp::quoted(it->second.first) + " (at " +
                                posText(it->second.second) + ") binds already");
      }
    } else {
      r_.error(v.mark, label + " has no `action`");
    }

    YAML::Mark kindMark = v.mark;
    if (const Value* x = f->get("class")) {
      kindMark = x->mark;
      if (auto c = r_.name(*x)) {
        if (skills::findSkillClass(*c)) {
          s.skillClass = *c;
        } else {
          std::vector<std::string_view> names;
          for (const skills::SkillClass* k : skills::skillClasses()) names.push_back(k->name());
          r_.error(x->mark, "unknown skill class " + tasp::quoted(*c) + " of " + label +
                                "; allowed: " + joined(names));
        }
      }
    }

    const Fields::Entry* params = f->find("parameters");
    if (params) {
      if (auto items = r_.list(params->value, "parameter names")) {
        for (const Value& item : *items) {
          auto n = r_.name(item);
          if (!n) continue;
          if ((*n)[0] != '?') {
            r_.error(item.mark,
                     "parameter " + tasp::quoted(*n) + " of " + label + " must start with `?`");
          } else if (std::find(s.parameters.begin(), s.parameters.end(), *n) !=
                     s.parameters.end()) {
            r_.error(item.mark, "parameter " + tasp::quoted(*n) + " is twice in " + label);
          }
          s.parameters.push_back(*n);
        }
      }
    }
    if (action && action->params.size() != s.parameters.size()) {
      r_.error(params ? params->keyMark : v.mark,
               label + " binds action " + tasp::quoted(action->name.text) + " with " +
                   plural(action->params.size(), "parameter") + " but the envelope expects " +
                   std::to_string(s.parameters.size()));
      action = nullptr;  // no per-parameter checks against a mismatched action
    }

    if (const Value* x = f->get("initiation")) initiation(*x, s, label);
    if (const Value* x = f->get("termination")) termination(*x, s, label, action);

    const Fields::Entry* pathFileEntry = f->find("path_file");
    const Fields::Entry* pathEntry = f->find("path");
    if (pathFileEntry && pathEntry) {
      r_.error(pathEntry->keyMark, label + " has both `path_file` and `path`; give one");
    } else if (pathFileEntry) {
      pathFile(pathFileEntry->value, s);
    } else if (pathEntry) {
      if (auto ps = poses(pathEntry->value, r_, "`path` of " + label)) s.path = std::move(*ps);
    }
    const skills::SkillClass* cls = skills::findSkillClass(s.skillClass);
    if ((pathFileEntry || pathEntry) && cls && !cls->followsPath())
      r_.error((pathFileEntry ? pathFileEntry : pathEntry)->keyMark,
               label + " is a " + s.skillClass + " skill; only " + pathClasses() +
                   " skills follow a path");

    if (const Value* x = f->get("obstruction_target")) s.obstructionTarget = paramRef(*x, s, label);
    if (const Value* x = f->get("touches"))
      if (auto items = r_.list(*x, "parameters"))
        for (const Value& item : *items) s.touches.push_back(paramRef(item, s, label));
    if (const Value* x = f->get("tail")) {
      if (auto t = r_.name(*x)) {
        if (*t == "rest" || *t == "hold")
          s.tailToRest = *t == "rest";
        else
          r_.error(x->mark,
                   "`tail` of " + label + " must be `rest` or `hold`, got " + tasp::quoted(*t));
      }
    }
    if (const Value* x = f->get("execution")) execution(*x, s, label);

    kindChecks(s, label, *f, kindMark);
    p_->skills.push_back(std::move(s));
  }

  // What only the skill's class can check (skill_class.hpp).
  void kindChecks(const SkillSpec& s, const std::string& label, const Fields& f,
                  const YAML::Mark& kindMark) {
    const skills::SkillClass* cls = skills::findSkillClass(s.skillClass);
    if (!cls) return;
    skills::SkillSpecContext c;
    c.label = label;
    if (robot_) {
      c.robot = robot_->name;
      c.robotMobile = robot_->mobile;
    }
    c.sceneLabel = sceneLabel();
    c.hasPath = f.find("path_file") || f.find("path");
    std::vector<skills::SkillSpecProblem> problems;
    cls->checkSpec(s, c, problems);
    for (const auto& p : problems)
      r_.error(p.at == skills::SkillSpecProblem::At::ClassKey ? kindMark : f.mark, p.message);
  }

  static std::string pathClasses() {
    std::string out;
    for (const skills::SkillClass* k : skills::skillClasses())
      if (k->followsPath()) out += (out.empty() ? "" : " or ") + std::string(k->name());
    return out;
  }

  // ---- agreement between the files -------------------------------------------

  [[nodiscard]] bool isSceneEntity(const std::string& name) const {
    const scene::Scene& s = *out_.scene;
    return s.findRobot(name) || s.findObject(name) || s.findLocation(name) || s.findRegion(name) ||
           (robot_ && robot_->findEndEffector(name));
  }

  // An envelope and its PDDL action must agree on what a parameter can be:
  // every object the action's parameter type admits must be able to play
  // the part the envelope gives it (furniture with joints, a movable
  // object, an end effector, a region).
  void crossCheckRoles() {
    if (!out_.scene || !out_.domain || !out_.problem) return;
    const pddl::ObjectTable objects(*out_.domain, &*out_.problem);
    const scene::Scene& sc = *out_.scene;
    for (const RoleUse& u : roleUses_) {
      if (u.skill >= p_->skills.size()) continue;
      const SkillSpec& s = p_->skills[u.skill];
      const pddl::ActionDecl* action = nullptr;
      for (const auto& a : out_.domain->actions)
        if (a.name.text == s.action) action = &a;
      const auto it = std::find(s.parameters.begin(), s.parameters.end(), u.param);
      if (!action || it == s.parameters.end()) continue;
      const auto index = static_cast<std::size_t>(it - s.parameters.begin());
      if (index >= action->params.size()) continue;
      const pddl::TypedName& param = action->params[index];
      auto plays = [&](const std::string& o) {
        switch (u.role) {
          case Role::Region: return sc.findRegion(o) != nullptr;
          case Role::EndEffector: return robot_ && robot_->findEndEffector(o) != nullptr;
          case Role::Movable: {
            auto oi = sc.findObject(o);
            return oi && sc.objects[static_cast<std::size_t>(*oi)].movable;
          }
          case Role::Furniture: {
            auto ri = sc.findRobot(o);
            return ri && sc.robots[static_cast<std::size_t>(*ri)].articulated;
          }
          case Role::Any: return true;
        }
        return true;
      };
      const char* part = u.role == Role::Region        ? "a region"
                         : u.role == Role::EndEffector ? "an end effector of the robot"
                         : u.role == Role::Movable     ? "a movable object"
                                                       : "articulated furniture";
      std::vector<std::string> misfits;
      for (const std::string& o : objects.objectsFitting(param.types))
        if (isSceneEntity(o) && !plays(o)) misfits.push_back(o);  // non-entities: reported above
      if (misfits.empty()) continue;
      std::string typeText;
      for (const auto& t : param.types) typeText += (typeText.empty() ? "" : " or ") + t.text;
      if (typeText.empty()) typeText = "object";
      std::string names;
      for (std::size_t i = 0; i < misfits.size() && i < 3; ++i)
        names += (i ? ", " : "") + tasp::quoted(misfits[i]);
      if (misfits.size() > 3) names += " and " + std::to_string(misfits.size() - 3) + " more";
      // A warning, not an error: a scene may fix an object on purpose (a
      // jar glued to the table), and planning then ends with the refinement
      // failure that names it.
      r_.warning(u.mark, "`" + u.key + ": " + u.param + "` of skill " + tasp::quoted(s.name) +
                             " needs " + part + ", but action " + tasp::quoted(action->name.text) +
                             " types " + u.param + " as `" + typeText + "`, which admits " + names +
                             " (not " + part + " of " + sceneLabel() +
                             "); refining it with those will fail");
    }
  }

  void crossCheckObjects(const Value* sceneValue) {
    if (!out_.scene || !out_.domain) return;
    const std::string tail =
        " is not a robot, furniture, object, location, region or end effector of " + sceneLabel();
    for (const pddl::TypedName& c : out_.domain->constants)
      if (!isSceneEntity(c.name.text))
        r_.diagnostics().error(out_.domain->file, c.name.range,
                               "constant " + tasp::quoted(c.name.text) + tail);
    if (!out_.problem) return;
    for (const pddl::TypedName& o : out_.problem->objects)
      if (!isSceneEntity(o.name.text))
        r_.diagnostics().error(out_.problem->file, o.name.range,
                               "object " + tasp::quoted(o.name.text) + tail);
    // A movable object the task does not know of cannot be named by failure
    // reasoning (`(blocks e2 b1)`), nor moved by a plan.
    for (const scene::SceneObject& o : out_.scene->objects)
      if (o.movable && !objects_.contains(o.name))
        r_.warning(sceneValue ? sceneValue->mark : rootMark_,
                   "movable object " + tasp::quoted(o.name) + " of " + sceneLabel() +
                       " is not an object of the problem or a constant of the domain; plans "
                       "cannot move it and failure reasoning cannot name it");
  }

  void actionsWithoutSkill() {
    if (!out_.domain) return;
    for (const pddl::ActionDecl& a : out_.domain->actions)
      if (!p_->findSkillForAction(a.name.text))
        r_.diagnostics().warning(out_.domain->file, a.name.range,
                                 "action " + tasp::quoted(a.name.text) +
                                     " has no skill: it is planned symbolically only");
  }

  void obstructionPredicate(const Value* written) {
    if (!out_.domain || !p_->planner.failureReasoning) return;
    const YAML::Mark at = written ? written->mark : rootMark_;
    const std::string& name = p_->obstructionPredicate;
    for (const pddl::PredicateDecl& pred : out_.domain->predicates) {
      if (pred.name.text != name) continue;
      if (pred.params.size() != 2)
        r_.error(at, "the obstruction predicate " + tasp::quoted(name) + " has " +
                         plural(pred.params.size(), "parameter") + "; it must have 2, (" + name +
                         " ?obstacle ?target)");
      return;
    }
    r_.error(at, "the obstruction predicate " + tasp::quoted(name) +
                     " is not a predicate of the domain; declare (" + name +
                     " ?obstacle ?target) or set `failure_reasoning: false` under `planner`");
  }

  const Reader& r_;
  scene::MeshCache& meshes_;
  const scene::PackageResolver& packages_;
  LoadedProject& out_;
  const Budget& budget_;
  bool stopReported_ = false;
  fs::path folder_;  // the project file's folder, symlinks resolved
  Project* p_ = nullptr;
  YAML::Mark rootMark_;
  pddl::ObjectTable objects_;
  std::vector<RoleUse> roleUses_;
  const scene::RobotInstance* robot_ = nullptr;
  std::map<std::string, YAML::Mark, std::less<>> skillNames_;
  std::map<std::string, std::pair<std::string, YAML::Mark>, std::less<>> boundActions_;
};

}  // namespace

scene::PackageResolver projectPackages(const Project& project, const scene::PackageResolver& base) {
  std::vector<std::string> folders;
  for (const std::string& rel : project.packages) {
    std::error_code ec;
    const std::string dir = project.resolve(rel);
    if (fs::is_directory(dir, ec)) folders.push_back(dir);
  }
  return base.withFileFolders(folders);
}

LoadedProject loadProjectFromString(const std::string& yamlText, const std::string& displayPath,
                                    scene::MeshCache& meshes, const Budget& budget) {
  return loadProjectFromString(yamlText, displayPath, meshes,
                               scene::PackageResolver::fromEnvironment(), budget);
}

LoadedProject loadProjectFromString(const std::string& yamlText, const std::string& displayPath,
                                    scene::MeshCache& meshes,
                                    const scene::PackageResolver& packages, const Budget& budget) {
  LoadedProject result;
  const Reader reader(displayPath, result.diagnostics);
  try {
    if (auto root = scene::detail::parseYaml(yamlText, reader,
                                             {.questionMarksInFlow = true, .budget = &budget}))
      ProjectLoader(reader, meshes, packages, result, budget).load(*root);
  } catch (const YAML::Exception& e) {
    // Not expected: every access above is checked first. Still a located error.
    reader.error(e.mark, std::string("cannot read the project: ") + e.msg);
  }
  return result;
}

LoadedProject loadProject(const std::string& path, scene::MeshCache& meshes, const Budget& budget) {
  return loadProject(path, meshes, scene::PackageResolver::fromEnvironment(), budget);
}

LoadedProject loadProject(const std::string& path, scene::MeshCache& meshes,
                          const scene::PackageResolver& packages, const Budget& budget) {
  LoadedProject result;
  auto text = scene::detail::readText(path, result.diagnostics, path, YAML::Mark::null_mark(),
                                      "project file");
  if (!text) return result;
  return loadProjectFromString(*text, path, meshes, packages, budget);
}

std::string projectFilePath(const std::string& fileOrFolder) {
  std::error_code ec;
  if (fs::is_directory(fileOrFolder, ec))
    return (fs::path(fileOrFolder) / "project.yaml").lexically_normal().string();
  return fileOrFolder;
}

}  // namespace tasp::project

// Project files (core/project): loading the fixture in tests/data/projects/mini,
// the round trip through writeProject, and one test per diagnostic of
// docs/project-format.md, each checking the message and its file:line:col.
// Bad variants are project texts loaded with loadProjectFromString from the
// fixture's folder (so the files they name resolve), or, when the domain,
// problem or scene must differ too, a copy of the fixture in a temporary
// folder.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <string_view>

#include "tasp/project/planner_options.hpp"
#include "tasp/project/project.hpp"
#include "tasp/scene/robot.hpp"
#include "tasp/scene/scene_file.hpp"

namespace {

namespace fs = std::filesystem;
using namespace tasp;
using namespace tasp::project;

const fs::path kMini = fs::path(TASP_TEST_DATA) / "projects" / "mini";
const std::string kMiniProject = (kMini / "project.yaml").string();

scene::MeshCache& meshes() {
  static scene::MeshCache cache;
  return cache;
}

std::string readFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

LoadedProject loadText(const std::string& text, const std::string& path = kMiniProject) {
  return loadProjectFromString(text, path, meshes());
}

// The first four lines of most variants; what follows starts on line 5.
const std::string kHead =
    "domain: domain.pddl\n"
    "problem: problem.pddl\n"
    "scene: scene.yaml\n"
    "robot: spot\n";

const Diagnostic* findMessage(const Diagnostics& d, std::string_view message) {
  for (const Diagnostic& x : d.all())
    if (x.message == message) return &x;
  return nullptr;
}

// Exactly this message, at this line and column of the file whose name ends
// with `fileSuffix`.
void expectDiagnostic(const LoadedProject& r, Severity severity, std::string_view fileSuffix,
                      std::uint32_t line, std::uint32_t col, std::string_view message) {
  const Diagnostic* d = findMessage(r.diagnostics, message);
  ASSERT_NE(d, nullptr) << "no diagnostic `" << message << "` among:\n"
                        << r.diagnostics.formatAll();
  EXPECT_EQ(d->severity, severity) << d->format();
  EXPECT_TRUE(d->file.size() >= fileSuffix.size() &&
              d->file.compare(d->file.size() - fileSuffix.size(), fileSuffix.size(), fileSuffix) ==
                  0)
      << d->file << " does not end with " << fileSuffix;
  EXPECT_EQ(d->range.begin.line, line) << d->format();
  EXPECT_EQ(d->range.begin.col, col) << d->format();
}

void expectError(const LoadedProject& r, std::uint32_t line, std::uint32_t col,
                 std::string_view message, std::string_view fileSuffix = "project.yaml") {
  expectDiagnostic(r, Severity::Error, fileSuffix, line, col, message);
}

std::size_t errorCount(const LoadedProject& r) { return r.diagnostics.errorCount(); }

// A copy of the fixture folder in a temporary directory, for variants whose
// domain, problem or scene differ.
class MiniCopy {
 public:
  MiniCopy() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = fs::temp_directory_path() / ("tasp_project_test_" + std::to_string(::getpid()) + "_" +
                                         info->test_suite_name() + "_" + info->name());
    fs::remove_all(path_);
    fs::copy(kMini, path_, fs::copy_options::recursive);
  }
  ~MiniCopy() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  MiniCopy(const MiniCopy&) = delete;
  MiniCopy& operator=(const MiniCopy&) = delete;

  void write(const std::string& name, const std::string& text) const {
    std::ofstream out(path_ / name, std::ios::binary | std::ios::trunc);
    out << text;
  }
  [[nodiscard]] std::string project() const { return (path_ / "project.yaml").string(); }
  [[nodiscard]] LoadedProject load(const std::string& text) const {
    return loadText(text, project());
  }

 private:
  fs::path path_;
};

void expectNear(const scene::Transform& a, const scene::Transform& b, double tol = 1e-6) {
  EXPECT_EQ(a.translation, b.translation);
  EXPECT_LT(scene::angleBetween(a.rotation, b.rotation), tol);
}

void expectPosesNear(const std::vector<scene::Transform>& a,
                     const std::vector<scene::Transform>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) expectNear(a[i], b[i]);
}

// ---- the fixture --------------------------------------------------------------

TEST(ProjectLoad, FixtureLoadsWithoutDiagnostics) {
  LoadedProject r = loadProject(kMiniProject, meshes());
  ASSERT_TRUE(r.ok()) << r.diagnostics.formatAll();
  EXPECT_TRUE(r.diagnostics.empty()) << r.diagnostics.formatAll();
  ASSERT_TRUE(r.domain && r.problem && r.scene);
  EXPECT_EQ(r.domain->name.text, "mini");
  EXPECT_EQ(r.problem->name.text, "mini-1");
  EXPECT_TRUE(r.scene->findRobot("spot"));

  const Project& p = *r.project;
  EXPECT_EQ(p.path, kMiniProject);
  EXPECT_EQ(p.domainFile, "domain.pddl");
  EXPECT_EQ(p.problemFile, "problem.pddl");
  EXPECT_EQ(p.sceneFile, "scene.yaml");
  EXPECT_EQ(p.resolve(p.sceneFile), (kMini / "scene.yaml").lexically_normal().string());
  EXPECT_EQ(p.robot, "spot");
  EXPECT_EQ(p.obstructionPredicate, "blocks");

  EXPECT_EQ(p.planner.timeLimit, 30);
  EXPECT_EQ(p.planner.seed, 7u);
  EXPECT_EQ(p.planner.samplesPerAction, 10);
  EXPECT_EQ(p.planner.maxReplans, 5);
  EXPECT_EQ(p.planner.taskPlanner, "astar");
  EXPECT_EQ(p.planner.motionPlanner, "prm");
  EXPECT_EQ(p.planner.motionTimeLimit, 1.5);
  EXPECT_EQ(p.planner.resolution, 0.01);
  EXPECT_TRUE(p.planner.failureReasoning);
  EXPECT_FALSE(p.planner.anytime);  // off unless asked for

  ASSERT_EQ(p.objects.size(), 2u);
  const ObjectSpec* e1 = p.findObject("e1");
  ASSERT_NE(e1, nullptr);
  ASSERT_EQ(e1->grasps.size(), 2u);
  EXPECT_TRUE(e1->placements.empty());
  expectNear(e1->grasps[0], {scene::fromRpy(0, 1.5708, 0), {0, 0, 0.05}}, 1e-12);
  expectNear(e1->grasps[1], {scene::fromRpy(0, 1.5708, 3.14159), {0, 0, 0.05}}, 1e-12);
  EXPECT_EQ(e1->where.begin, (SourcePos{11, 3}));
  const ObjectSpec* f1 = p.findObject("f1");
  ASSERT_NE(f1, nullptr);
  ASSERT_EQ(f1->placements.size(), 1u);
  EXPECT_EQ(f1->placements[0].translation, (scene::Vec3{0, 0, 0.275}));

  ASSERT_EQ(p.skills.size(), 5u);
  const SkillSpec& go = p.skills[0];
  EXPECT_EQ(go.name, "GoTo");
  EXPECT_EQ(go.action, "goto");
  EXPECT_EQ(go.skillClass, "navigation");
  EXPECT_EQ(go.parameters, (std::vector<std::string>{"?r", "?from", "?to", "?room"}));
  EXPECT_EQ(go.where.begin, (SourcePos{14, 5}));
  EXPECT_FALSE(go.initiation.base);
  ASSERT_TRUE(go.termination.base);
  const skills::BaseEnvelope& gb = *go.termination.base;
  EXPECT_EQ(gb.relativeTo, "?to");
  EXPECT_EQ(gb.x.min, -0.1);
  EXPECT_EQ(gb.x.max, 0.1);
  EXPECT_EQ(gb.y.min, -0.05);
  EXPECT_EQ(gb.y.max, 0.05);
  EXPECT_FALSE(gb.facing);
  EXPECT_EQ(gb.yaw, 0.5);
  EXPECT_EQ(gb.yawTolerance, 0.3);
  EXPECT_EQ(gb.within, "?room");
  EXPECT_EQ(gb.where.begin, (SourcePos{19, 13}));
  EXPECT_TRUE(go.execution.builtin);
  EXPECT_EQ(go.execution.noise, 0.01);
  EXPECT_EQ(go.execution.failureRate, 0.1);
  EXPECT_EQ(go.execution.where.begin, (SourcePos{21, 16}));

  const SkillSpec& open = p.skills[1];
  EXPECT_EQ(open.action, "open-door");
  EXPECT_EQ(open.skillClass, "playback");
  ASSERT_TRUE(open.initiation.base);
  EXPECT_TRUE(open.initiation.base->facing);
  EXPECT_EQ(open.initiation.base->x.min, 0.6);
  EXPECT_EQ(open.initiation.base->within, "");
  ASSERT_TRUE(open.initiation.endEffector);
  const skills::EndEffectorEnvelope& oe = *open.initiation.endEffector;
  EXPECT_EQ(oe.endEffector, "gripper");
  EXPECT_EQ(oe.relativeTo, "?d");
  ASSERT_EQ(oe.poses.size(), 1u);
  expectNear(oe.poses[0], {scene::fromRpy(0, 0, 3.14159), {0.1, 0.7, 1.0}}, 1e-12);
  EXPECT_EQ(oe.positionTolerance, 0.02);
  EXPECT_EQ(oe.orientationTolerance, 0.1);
  EXPECT_TRUE(open.initiation.handEmpty);
  EXPECT_EQ(open.initiation.gripperOpening, 0.05);
  ASSERT_EQ(open.termination.furniture.size(), 1u);
  EXPECT_EQ(open.termination.furniture[0].furniture, "?d");
  EXPECT_EQ(open.termination.furniture[0].joint, "hinge");
  EXPECT_EQ(open.termination.furniture[0].value, 1.5);
  EXPECT_EQ(open.pathFile, "paths/open.yaml");
  ASSERT_EQ(open.path.size(), 3u);
  expectNear(open.path[1], {scene::fromRpy(0, 0, 2.6), {0.35, 0.6, 1.0}}, 1e-12);
  expectNear(open.path[2], {scene::fromRpy(0, 0, 2 * std::acos(0.5)), {0.55, 0.35, 1.0}}, 1e-9);
  EXPECT_EQ(open.obstructionTarget, "?d");
  EXPECT_TRUE(open.execution.builtin);  // the default

  const SkillSpec& pick = p.skills[2];
  EXPECT_EQ(pick.skillClass, "motion");
  EXPECT_EQ(pick.parameters, (std::vector<std::string>{"?r", "?i", "?s"}));
  EXPECT_TRUE(pick.initiation.handEmpty);
  EXPECT_EQ(pick.termination.attach, "?i");
  const SkillSpec& place = p.skills[3];
  EXPECT_EQ(place.initiation.holding, "?i");
  EXPECT_EQ(place.termination.detach, "?i");
  EXPECT_EQ(place.termination.placeOn, "?s");

  const SkillSpec& wipe = p.skills[4];
  EXPECT_EQ(wipe.skillClass, "black_box");
  ASSERT_TRUE(wipe.initiation.endEffector && wipe.termination.endEffector);
  EXPECT_EQ(wipe.termination.endEffector->positionTolerance, 0.05);
  EXPECT_EQ(wipe.termination.endEffector->orientationTolerance, 0.05);  // default
  expectNear(wipe.initiation.endEffector->poses[0], {scene::fromQuat({0, 1, 0, 0}), {0, 0, 0.3}},
             1e-12);
  EXPECT_FALSE(wipe.execution.builtin);
  EXPECT_EQ(wipe.execution.program, "skills/wipe");
  EXPECT_EQ(wipe.execution.args, (std::vector<std::string>{"--fast", "two words"}));
  EXPECT_EQ(wipe.execution.timeout, 5);

  EXPECT_EQ(p.findSkillForAction("pick"), &p.skills[2]);
  EXPECT_EQ(p.findSkillForAction("nothing"), nullptr);
}

// ---- round trip ---------------------------------------------------------------

void expectSameBase(const std::optional<skills::BaseEnvelope>& a,
                    const std::optional<skills::BaseEnvelope>& b) {
  ASSERT_EQ(a.has_value(), b.has_value());
  if (!a) return;
  EXPECT_EQ(a->relativeTo, b->relativeTo);
  EXPECT_EQ(a->x.min, b->x.min);
  EXPECT_EQ(a->x.max, b->x.max);
  EXPECT_EQ(a->y.min, b->y.min);
  EXPECT_EQ(a->y.max, b->y.max);
  EXPECT_EQ(a->facing, b->facing);
  EXPECT_EQ(a->yaw, b->yaw);
  EXPECT_EQ(a->yawTolerance, b->yawTolerance);
  EXPECT_EQ(a->within, b->within);
}

void expectSameEndEffector(const std::optional<skills::EndEffectorEnvelope>& a,
                           const std::optional<skills::EndEffectorEnvelope>& b) {
  ASSERT_EQ(a.has_value(), b.has_value());
  if (!a) return;
  EXPECT_EQ(a->endEffector, b->endEffector);
  EXPECT_EQ(a->relativeTo, b->relativeTo);
  expectPosesNear(a->poses, b->poses);
  EXPECT_EQ(a->positionTolerance, b->positionTolerance);
  EXPECT_EQ(a->orientationTolerance, b->orientationTolerance);
}

// Every field except the source ranges; rotations within 1e-6 rad (the
// writer rounds roll, pitch and yaw to 1e-8 and folds the roll into the yaw
// within 1e-6 of gimbal lock), everything else exactly.
void expectSameProject(const Project& a, const Project& b) {
  EXPECT_EQ(a.path, b.path);
  EXPECT_EQ(a.domainFile, b.domainFile);
  EXPECT_EQ(a.problemFile, b.problemFile);
  EXPECT_EQ(a.sceneFile, b.sceneFile);
  EXPECT_EQ(a.robot, b.robot);
  EXPECT_EQ(a.obstructionPredicate, b.obstructionPredicate);
  EXPECT_EQ(a.planner.timeLimit, b.planner.timeLimit);
  EXPECT_EQ(a.planner.seed, b.planner.seed);
  EXPECT_EQ(a.planner.samplesPerAction, b.planner.samplesPerAction);
  EXPECT_EQ(a.planner.maxReplans, b.planner.maxReplans);
  EXPECT_EQ(a.planner.taskPlanner, b.planner.taskPlanner);
  EXPECT_EQ(a.planner.motionPlanner, b.planner.motionPlanner);
  EXPECT_EQ(a.planner.motionTimeLimit, b.planner.motionTimeLimit);
  EXPECT_EQ(a.planner.resolution, b.planner.resolution);
  EXPECT_EQ(a.planner.failureReasoning, b.planner.failureReasoning);
  EXPECT_EQ(a.planner.anytime, b.planner.anytime);
  ASSERT_EQ(a.objects.size(), b.objects.size());
  for (std::size_t i = 0; i < a.objects.size(); ++i) {
    EXPECT_EQ(a.objects[i].name, b.objects[i].name);
    expectPosesNear(a.objects[i].grasps, b.objects[i].grasps);
    expectPosesNear(a.objects[i].placements, b.objects[i].placements);
  }
  ASSERT_EQ(a.skills.size(), b.skills.size());
  for (std::size_t i = 0; i < a.skills.size(); ++i) {
    const SkillSpec& x = a.skills[i];
    const SkillSpec& y = b.skills[i];
    SCOPED_TRACE(x.name);
    EXPECT_EQ(x.name, y.name);
    EXPECT_EQ(x.action, y.action);
    EXPECT_EQ(x.skillClass, y.skillClass);
    EXPECT_EQ(x.parameters, y.parameters);
    expectSameBase(x.initiation.base, y.initiation.base);
    expectSameEndEffector(x.initiation.endEffector, y.initiation.endEffector);
    EXPECT_EQ(x.initiation.holding, y.initiation.holding);
    EXPECT_EQ(x.initiation.handEmpty, y.initiation.handEmpty);
    EXPECT_EQ(x.initiation.gripperOpening, y.initiation.gripperOpening);
    expectSameBase(x.termination.base, y.termination.base);
    expectSameEndEffector(x.termination.endEffector, y.termination.endEffector);
    ASSERT_EQ(x.termination.furniture.size(), y.termination.furniture.size());
    for (std::size_t k = 0; k < x.termination.furniture.size(); ++k) {
      EXPECT_EQ(x.termination.furniture[k].furniture, y.termination.furniture[k].furniture);
      EXPECT_EQ(x.termination.furniture[k].joint, y.termination.furniture[k].joint);
      EXPECT_EQ(x.termination.furniture[k].value, y.termination.furniture[k].value);
    }
    EXPECT_EQ(x.termination.attach, y.termination.attach);
    EXPECT_EQ(x.termination.detach, y.termination.detach);
    EXPECT_EQ(x.termination.placeOn, y.termination.placeOn);
    expectPosesNear(x.path, y.path);
    EXPECT_EQ(x.pathFile, y.pathFile);
    EXPECT_EQ(x.obstructionTarget, y.obstructionTarget);
    EXPECT_EQ(x.execution.builtin, y.execution.builtin);
    EXPECT_EQ(x.execution.noise, y.execution.noise);
    EXPECT_EQ(x.execution.failureRate, y.execution.failureRate);
    EXPECT_EQ(x.execution.program, y.execution.program);
    EXPECT_EQ(x.execution.args, y.execution.args);
    EXPECT_EQ(x.execution.timeout, y.execution.timeout);
  }
}

TEST(ProjectWrite, RoundTripOfTheFixture) {
  LoadedProject first = loadProject(kMiniProject, meshes());
  ASSERT_TRUE(first.ok()) << first.diagnostics.formatAll();
  const std::string written = writeProject(*first.project);
  LoadedProject second = loadText(written);
  ASSERT_TRUE(second.ok()) << second.diagnostics.formatAll() << "\n" << written;
  EXPECT_TRUE(second.diagnostics.empty()) << second.diagnostics.formatAll();
  expectSameProject(*first.project, *second.project);
  // write -> load -> write is a fixed point.
  EXPECT_EQ(writeProject(*second.project), written);
  // Paths as written, flow style for poses and intervals.
  EXPECT_NE(written.find("domain: domain.pddl\n"), std::string::npos) << written;
  EXPECT_NE(written.find("path_file: paths/open.yaml\n"), std::string::npos) << written;
  EXPECT_NE(written.find("parameters: [?r, ?from, ?to, ?room]\n"), std::string::npos) << written;
  EXPECT_NE(written.find("x: [-0.1, 0.1]"), std::string::npos) << written;
  EXPECT_NE(written.find("- {xyz: [0, 0, 0.275]}\n"), std::string::npos) << written;
  // Rotations read back as written (not as the other decomposition).
  EXPECT_NE(written.find("- {xyz: [0, 0, 0.05], rpy: [0, 1.5708, 0]}\n"), std::string::npos)
      << written;
  EXPECT_NE(written.find("program: skills/wipe, args: [\"--fast\", \"two words\"], timeout: 5"),
            std::string::npos)
      << written;
}

TEST(ProjectWrite, RoundTripOfEdgeCases) {
  LoadedProject first = loadProject(kMiniProject, meshes());
  ASSERT_TRUE(first.ok()) << first.diagnostics.formatAll();
  Project p = *first.project;
  // Inline path, odd strings, exact numbers, a rotation at gimbal lock.
  SkillSpec& open = p.skills[1];
  open.pathFile.clear();
  open.path.push_back({scene::fromRpy(0.3, 1.5707963267948966, -0.2), {0.1, 1e-300, -2.5e-7}});
  open.path.push_back({scene::fromRpy(0.1, -0.7, 2.9), {1.0 / 3.0, 2.0 / 3.0, 0.1 + 0.2}});
  // Random rotations, and ones near gimbal lock and near +-pi.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-std::numbers::pi, std::numbers::pi);
  const double halfPi = std::numbers::pi / 2;
  for (int i = 0; i < 200; ++i)
    open.path.push_back({scene::fromRpy(angle(rng), angle(rng) / 2, angle(rng)), {}});
  for (double d : {0.0, 1e-9, 1e-7, 2e-6, 1e-5, 1e-3, -1e-7, -1e-5})
    for (double sign : {1.0, -1.0}) {
      open.path.push_back({scene::fromRpy(0.4, sign * (halfPi + d), -1.1), {}});
      open.path.push_back({scene::fromRpy(sign * (std::numbers::pi - std::abs(d)), 0.2,
                                          -sign * (std::numbers::pi - std::abs(d))),
                           {}});
    }
  p.skills[0].name = "Go: to \"there\" # now";
  p.skills[4].execution.args = {"", "a\\b", "tab\there", "null", "-", "?"};
  p.skills[4].execution.timeout = 0.1 + 0.7;
  p.planner.seed = 18446744073709551615u;
  p.planner.timeLimit = 1e-3;
  p.planner.failureReasoning = false;
  p.planner.anytime = true;
  p.obstructionPredicate = "on";
  p.objects.push_back({"e1", {}, {}, {}});  // neither grasps nor placements
  p.objects.erase(p.objects.begin());
  const std::string written = writeProject(p);
  LoadedProject second = loadText(written);
  ASSERT_FALSE(second.diagnostics.hasErrors()) << second.diagnostics.formatAll() << "\n" << written;
  expectSameProject(p, *second.project);
  const std::string again = writeProject(*second.project);
  EXPECT_EQ(again, written);
  LoadedProject third = loadText(again);
  EXPECT_EQ(writeProject(*third.project), written);
}

TEST(ProjectWrite, EmptyProject) {
  Project p;
  p.domainFile = "d.pddl";
  const std::string written = writeProject(p);
  EXPECT_NE(written.find("skills: []\n"), std::string::npos) << written;
  EXPECT_EQ(written.find("objects:"), std::string::npos) << written;
}

// ---- reading the file -----------------------------------------------------------

TEST(ProjectDiagnostics, MissingProjectFile) {
  const std::string path = (kMini / "no_such_project.yaml").string();
  LoadedProject r = loadProject(path, meshes());
  EXPECT_FALSE(r.project);
  EXPECT_FALSE(r.ok());
  ASSERT_EQ(r.diagnostics.all().size(), 1u);
  const Diagnostic& d = r.diagnostics.all()[0];
  EXPECT_EQ(d.message, "cannot open project file `" + path + "`");
  EXPECT_EQ(d.file, path);
  EXPECT_EQ(d.range.begin.line, 0u);
}

TEST(ProjectDiagnostics, ProjectFileIsADirectory) {
  LoadedProject r = loadProject(kMini.string(), meshes());
  EXPECT_FALSE(r.project);
  ASSERT_EQ(errorCount(r), 1u);
  EXPECT_EQ(r.diagnostics.all()[0].message, "cannot open project file `" + kMini.string() + "`");
}

TEST(ProjectDiagnostics, MalformedYaml) {
  LoadedProject r = loadText(kHead + "skills: [\n  {name: x\n");
  EXPECT_FALSE(r.project);
  ASSERT_EQ(errorCount(r), 1u);
  const Diagnostic& d = r.diagnostics.all()[0];
  EXPECT_EQ(d.message.rfind("malformed YAML: ", 0), 0u) << d.message;
  EXPECT_EQ(d.file, kMiniProject);
  EXPECT_GE(d.range.begin.line, 5u) << d.format();
}

TEST(ProjectDiagnostics, StrayCommaIsLocatedNotALoop) {
  // yaml-cpp's LoadAll would loop on this (jbeder/yaml-cpp#1040).
  LoadedProject r = loadText(",\n");
  EXPECT_FALSE(r.project);
  expectError(r, 1, 1, "malformed YAML: unexpected `,`");
  LoadedProject list = loadText("- a\n,\n");
  EXPECT_FALSE(list.project);
  expectError(list, 2, 1, "malformed YAML: unexpected `,`");
}

TEST(ProjectDiagnostics, EmptyAndNotAMapping) {
  LoadedProject empty = loadText("# nothing\n");
  EXPECT_FALSE(empty.project);
  ASSERT_EQ(errorCount(empty), 1u);
  EXPECT_EQ(empty.diagnostics.all()[0].message,
            "the project file is empty; expected a mapping with domain, problem, scene, robot, "
            "obstruction_predicate, planner, objects, skills, packages");
  LoadedProject list = loadText("- a\n- b\n");
  EXPECT_FALSE(list.project);
  expectError(list, 1, 1, "the project must be a mapping, got a list of 2");
}

TEST(ProjectDiagnostics, UnknownKeys) {
  LoadedProject r = loadText(kHead +
                             "domian: x\n"
                             "planner: {time_limt: 3}\n"
                             "skills:\n"
                             "  - name: Wipe\n"
                             "    action: wipe\n"
                             "    parameters: [?r, ?s]\n"
                             "    initiaton: {}\n"
                             "    termination: {base: {relative_to: ?s, z: [0, 1]}}\n"
                             "    execution: {buildin: true}\n");
  ASSERT_TRUE(r.project);
  expectError(r, 5, 1,
              "unknown key `domian` in project file; allowed keys: domain, problem, scene, robot, "
              "obstruction_predicate, planner, objects, skills, packages");
  expectError(r, 6, 11,
              "unknown key `time_limt` in planner; allowed keys: time_limit, seed, "
              "samples_per_action, max_replans, task_planner, motion_planner, motion_time_limit, "
              "resolution, placement_tolerance, failure_reasoning, anytime");
  expectError(
      r, 11, 5,
      "unknown key `initiaton` in skill; allowed keys: name, action, class, parameters, "
      "initiation, termination, path_file, path, obstruction_target, touches, tail, execution");
  expectError(r, 12, 43,
              "unknown key `z` in base; allowed keys: relative_to, x, y, facing, yaw, "
              "yaw_tolerance, within");
  expectError(r, 13, 17,
              "unknown key `buildin` in execution; allowed keys: builtin, noise, failure_rate, "
              "program, args, timeout");
  EXPECT_EQ(errorCount(r), 5u) << r.diagnostics.formatAll();
}

TEST(ProjectDiagnostics, RequiredKeys) {
  LoadedProject r = loadText("planner: {}\n");
  ASSERT_TRUE(r.project);
  expectError(r, 1, 1, "the project has no `domain`");
  expectError(r, 1, 1, "the project has no `problem`");
  expectError(r, 1, 1, "the project has no `scene`");
  expectError(r, 1, 1, "the project has no `robot`");
}

TEST(ProjectDiagnostics, WrongTypesNanAndNegativeBudgets) {
  LoadedProject r = loadText(kHead +
                             "planner:\n"
                             "  time_limit: abc\n"
                             "  seed: -1\n"
                             "  samples_per_action: 0\n"
                             "  max_replans: -1\n"
                             "  motion_time_limit: .nan\n"
                             "  resolution: -0.5\n"
                             "  failure_reasoning: maybe\n"
                             "  task_planner: [gbfs]\n"
                             "  motion_planner: \"\"\n");
  expectError(r, 6, 15, "`time_limit` must be a number, got `abc`");
  expectError(r, 7, 9, "`seed` must be a whole number from 0 to 18446744073709551615, got `-1`");
  expectError(r, 8, 23, "`samples_per_action` must be at least 1, got 0");
  expectError(r, 9, 16, "`max_replans` must be at least 0, got -1");
  expectError(r, 10, 22, "`motion_time_limit` is not a finite number: `.nan`");
  expectError(r, 11, 15, "`resolution` must be positive, got -0.5");
  expectError(r, 12, 22, "`failure_reasoning` must be true or false, got `maybe`");
  expectError(r, 13, 17, "`task_planner` must be a string, got a list of 1");
  expectError(r, 14, 19, "`motion_planner` must not be empty");
  EXPECT_EQ(errorCount(r), 9u) << r.diagnostics.formatAll();
  // The defaults stay where a value was wrong.
  EXPECT_EQ(r.project->planner.timeLimit, PlannerSettings{}.timeLimit);
}

TEST(ProjectDiagnostics, QuotedNumberIsAString) {
  LoadedProject r = loadText(kHead + "planner: {time_limit: \"5\"}\n");
  expectError(r, 5, 23, "`time_limit` must be a number, got the string `5`");
}

// ---- the files it names -----------------------------------------------------------

TEST(ProjectDiagnostics, MissingDomainFile) {
  LoadedProject r = loadText(
      "domain: nothere.pddl\nproblem: problem.pddl\n"
      "scene: scene.yaml\nrobot: spot\n");
  expectError(r, 1, 9, "cannot open domain file `" + (kMini / "nothere.pddl").string() + "`");
  EXPECT_FALSE(r.domain);
  EXPECT_TRUE(r.scene);  // the rest is still loaded
  EXPECT_EQ(errorCount(r), 1u) << r.diagnostics.formatAll();
}

TEST(ProjectDiagnostics, MissingProblemAndSceneFiles) {
  LoadedProject r = loadText(
      "domain: domain.pddl\nproblem: p/missing.pddl\n"
      "scene: ../mini/none.yaml\nrobot: spot\n");
  expectError(r, 2, 10, "cannot open problem file `" + (kMini / "p/missing.pddl").string() + "`");
  expectError(r, 3, 8, "cannot open scene file `" + (kMini / "none.yaml").string() + "`");
  EXPECT_TRUE(r.domain);  // loaded alone
  EXPECT_FALSE(r.problem);
  EXPECT_FALSE(r.scene);
}

TEST(ProjectDiagnostics, ErrorsOfNamedFilesAreAppended) {
  MiniCopy dir;
  dir.write("problem.pddl",
            "(define (problem p) (:domain mini)\n  (:objects spot - robt)\n"
            "  (:init) (:goal (and)))\n");
  dir.write("scene.yaml", "robots: 3\n");
  LoadedProject r = dir.load(readFile(kMini / "project.yaml"));
  const Diagnostic* pddl = nullptr;
  for (const Diagnostic& d : r.diagnostics.all())
    if (d.file.ends_with("problem.pddl") && d.severity == Severity::Error) pddl = &d;
  ASSERT_NE(pddl, nullptr) << r.diagnostics.formatAll();
  EXPECT_EQ(pddl->range.begin.line, 2u);
  expectError(r, 1, 9, "`robots` must be a list of robots, got `3`", "scene.yaml");
  expectError(r, 4, 8, "the scene `scene.yaml` could not be loaded (1 error)");
  EXPECT_FALSE(r.scene);
  EXPECT_FALSE(r.ok());
}

TEST(ProjectDiagnostics, RobotMustBeASceneRobot) {
  LoadedProject absent = loadText(
      "domain: domain.pddl\nproblem: problem.pddl\n"
      "scene: scene.yaml\nrobot: atlas\n");
  expectError(absent, 4, 8, "`atlas` is not a robot of scene `scene.yaml` (robots: spot)");
  LoadedProject furniture = loadText(
      "domain: domain.pddl\nproblem: problem.pddl\n"
      "scene: scene.yaml\nrobot: d1\n");
  expectError(furniture, 4, 8,
              "`d1` is articulated furniture in scene `scene.yaml`, not a robot (robots: spot)");
}

// ---- skills -------------------------------------------------------------------------

TEST(ProjectDiagnostics, UnknownClassDuplicateNamesAndActions) {
  LoadedProject r = loadText(kHead +
                             "skills:\n"
                             "  - {name: A, action: wipe, class: teleport, parameters: [?r, ?s]}\n"
                             "  - {name: A, action: WIPE, parameters: [?r, ?s]}\n"
                             "  - {action: pick, parameters: [?r, ?i, ?s]}\n");
  expectError(r, 6, 36,
              "unknown skill class `teleport` of skill `A`; allowed: navigation, motion, "
              "playback, black_box");
  expectError(r, 7, 12, "duplicate skill name `A` (first at 6:12)");
  expectError(r, 7, 23, "skill `A` binds action `wipe`, which skill `A` (at 6:23) binds already");
  expectError(r, 8, 5, "a skill has no `name`");
  EXPECT_EQ(r.project->skills[1].action, "wipe");  // PDDL names are lower-cased
}

TEST(ProjectDiagnostics, UnknownAction) {
  LoadedProject r = loadText(kHead +
                             "skills:\n"
                             "  - name: Erase\n"
                             "    action: erse\n"
                             "    parameters: [?board]\n");
  expectError(r, 7, 13, "skill `Erase` binds unknown action `erse`");
  EXPECT_EQ(errorCount(r), 1u) << r.diagnostics.formatAll();
}

// A domain with a one-parameter action `erase`, for the messages of the
// format document.
void writeEraseTask(const MiniCopy& dir) {
  dir.write("domain.pddl",
            "(define (domain mini)\n"
            "  (:requirements :strips :typing)\n"
            "  (:types surface)\n"
            "  (:predicates (clean ?s - surface) (blocks ?a ?b))\n"
            "  (:action erase :parameters (?b - surface) :effect (clean ?b)))\n");
  dir.write("problem.pddl",
            "(define (problem p) (:domain mini)\n"
            "  (:objects f1 - surface)\n"
            "  (:init) (:goal (clean f1)))\n");
}

TEST(ProjectDiagnostics, ArityMismatch) {
  MiniCopy dir;
  writeEraseTask(dir);
  LoadedProject r = dir.load(kHead +
                             "skills:\n"
                             "  - name: Erase\n"
                             "    action: erase\n"
                             "    parameters: [?robot, ?board]\n"
                             "  - name: Wipe\n"
                             "    action: erase\n");
  expectError(r, 8, 5,
              "skill `Erase` binds action `erase` with 1 parameter but the envelope expects 2");
  // Without `parameters`, at the skill.
  expectError(r, 9, 5,
              "skill `Wipe` binds action `erase` with 1 parameter but the envelope expects 0");

  LoadedProject plural = loadText(kHead +
                                  "skills:\n"
                                  "  - name: W\n"
                                  "    action: wipe\n"
                                  "    parameters: [?s]\n");
  expectError(plural, 8, 5,
              "skill `W` binds action `wipe` with 2 parameters but the envelope expects 1");
}

TEST(ProjectDiagnostics, ParameterNames) {
  LoadedProject r = loadText(kHead +
                             "skills:\n"
                             "  - name: W\n"
                             "    action: wipe\n"
                             "    parameters: [r, ?r]\n"
                             "  - name: P\n"
                             "    action: pick\n"
                             "    parameters: [?r, ?i, ?r]\n");
  expectError(r, 8, 18, "parameter `r` of skill `W` must start with `?`");
  expectError(r, 11, 26, "parameter `?r` is twice in skill `P`");
}

TEST(ProjectDiagnostics, EnvelopeNamesAParameterOfTheSkill) {
  MiniCopy dir;
  writeEraseTask(dir);
  LoadedProject r = dir.load(kHead +
                             "skills:\n"
                             "  - name: Erase\n"
                             "    action: erase\n"
                             "    parameters: [?board]\n"
                             "    initiation:\n"
                             "      base: {relative_to: ?x, within: ?room}\n"
                             "      holding: ?e\n"
                             "    termination:\n"
                             "      end_effector: {name: gripper, relative_to: ?b, poses: [{}]}\n"
                             "      attach: ?o\n"
                             "      detach: ?board\n"
                             "      place_on: ?s\n"
                             "    obstruction_target: ?t\n");
  const std::string tail = " is not a parameter of skill `Erase` (parameters: ?board)";
  expectError(r, 10, 27, "`?x`" + tail);
  expectError(r, 10, 39, "`?room`" + tail);
  expectError(r, 11, 16, "`?e`" + tail);
  expectError(r, 13, 50, "`?b`" + tail);
  expectError(r, 14, 15, "`?o`" + tail);
  expectError(r, 16, 17, "`?s`" + tail);
  expectError(r, 17, 25, "`?t`" + tail);
}

TEST(ProjectDiagnostics, FurnitureParameterMustBeAParameter) {
  LoadedProject r = loadText(kHead +
                             "skills:\n"
                             "  - name: OpenDoor\n"
                             "    action: open-door\n"
                             "    parameters: [?r, ?d]\n"
                             "    termination: {furniture: [{furniture: ?door, joint: hinge, "
                             "value: 1}]}\n");
  expectError(r, 9, 43, "`?door` is not a parameter of skill `OpenDoor` (parameters: ?r, ?d)");
}

TEST(ProjectDiagnostics, EndEffectorOfTheRobot) {
  LoadedProject r = loadText(kHead +
                             "skills:\n"
                             "  - name: W\n"
                             "    action: wipe\n"
                             "    parameters: [?r, ?s]\n"
                             "    initiation:\n"
                             "      end_effector: {name: claw, relative_to: ?s, poses: [{}],\n"
                             "                     position_tolerance: -1}\n"
                             "    termination:\n"
                             "      end_effector: {relative_to: ?s, poses: []}\n");
  expectError(r, 10, 28, "robot `spot` has no end effector `claw` (end effectors: gripper)");
  expectError(r, 11, 42, "`position_tolerance` must not be negative, got -1");
  expectError(r, 13, 21, "`end_effector` of skill `W` has no `name`");
  expectError(r, 13, 46,
              "`poses` of the end effector of skill `W` must not be empty; give at least one "
              "pose");
}

TEST(ProjectDiagnostics, BaseEnvelopeValues) {
  LoadedProject r = loadText(kHead +
                             "skills:\n"
                             "  - name: G\n"
                             "    action: goto\n"
                             "    class: navigation\n"
                             "    parameters: [?r, ?a, ?b, ?g]\n"
                             "    initiation:\n"
                             "      base: {x: [0.9, 0.6], y: [1], yaw: .inf, yaw_tolerance: -0.1,\n"
                             "             facing: 1}\n");
  expectError(r, 11, 13, "`base` of skill `G` has no `relative_to`");
  expectError(r, 11, 17, "`x` must be [min, max] with min <= max, got [0.9, 0.6]");
  expectError(r, 11, 32, "`y` must be a list of 2 numbers, got a list of 1");
  expectError(r, 11, 42, "`yaw` is not a finite number: `.inf`");
  expectError(r, 11, 63, "`yaw_tolerance` must not be negative, got -0.1");
  expectError(r, 12, 22, "`facing` must be true or false, got `1`");
}

TEST(ProjectDiagnostics, FurnitureJointAndLimits) {
  LoadedProject r = loadText(kHead +
                             "skills:\n"
                             "  - name: OpenDoor\n"
                             "    action: open-door\n"
                             "    parameters: [?r, ?d]\n"
                             "    termination:\n"
                             "      furniture:\n"
                             "        - {furniture: ?d, joint: knob, value: 1}\n"
                             "        - {furniture: ?d, joint: hinge, value: 2.8}\n"
                             "        - {furniture: ?r, joint: hinge, value: 1}\n"
                             "        - {joint: hinge}\n");
  expectError(r, 11, 34, "furniture `d1` has no joint `knob` (joints: hinge)");
  expectError(r, 12, 48,
              "value 2.8 of joint `hinge` of furniture `d1` is outside its limits [0, 2]");
  expectError(r, 13, 23,
              "no object that fits parameter `?r` (type robot) of action `open-door` is "
              "articulated furniture in scene `scene.yaml`");
  expectError(r, 14, 11, "a furniture change of skill `OpenDoor` has no `furniture`");
  expectError(r, 14, 11, "a furniture change of skill `OpenDoor` has no `value`");
}

// One domain serves many problems: a problem with no object of the furniture
// parameter's type never grounds the action, so its furniture change has
// nothing to check (the spot-rooms family's eraser-on-table members have no
// chest, yet share the domain's open-drawer).
TEST(ProjectDiagnostics, FurnitureChangeOfAnActionNoObjectFitsIsNotAnError) {
  MiniCopy dir;
  dir.write("problem.pddl",
            "(define (problem mini-no-door) (:domain mini)\n"
            "  (:objects spot - robot table_front - location room_a - region\n"
            "            e1 - item f1 - surface)\n"
            "  (:init (at spot home) (hand-empty spot) (on e1 f1))\n"
            "  (:goal (and (clean f1) (on e1 f1))))\n");
  // A hinge value outside the door's limits: checked only where a door is.
  const std::string skill =
      "skills:\n"
      "  - name: OpenDoor\n"
      "    action: open-door\n"
      "    parameters: [?r, ?d]\n"
      "    termination:\n"
      "      furniture:\n"
      "        - {furniture: ?d, joint: hinge, value: 9}\n";
  LoadedProject r = dir.load(kHead + skill);
  for (const Diagnostic& d : r.diagnostics.all())
    EXPECT_EQ(d.message.find("no object that fits"), std::string::npos) << d.message;
  // The same skill with a door in the problem is checked as before: a value
  // outside the hinge's limits is still an error.
  MiniCopy withDoor;
  LoadedProject checked = withDoor.load(kHead + skill);
  expectError(checked, 11, 48,
              "value 9 of joint `hinge` of furniture `d1` is outside its limits [0, 2]");
}

TEST(ProjectDiagnostics, NavigationNeedsABaseEnvelopeAndAMobileRobot) {
  LoadedProject r = loadText(kHead +
                             "skills:\n"
                             "  - name: GoTo\n"
                             "    action: goto\n"
                             "    class: navigation\n"
                             "    parameters: [?r, ?from, ?to, ?g]\n");
  expectError(r, 6, 5,
              "navigation skill `GoTo` needs a base envelope (`initiation.base` or "
              "`termination.base`)");
  EXPECT_EQ(errorCount(r), 1u) << r.diagnostics.formatAll();

  MiniCopy dir;
  std::string sceneText = readFile(kMini / "scene.yaml");
  const auto at = sceneText.find("mobile: true");
  ASSERT_NE(at, std::string::npos);
  sceneText.replace(at, 12, "mobile: false");
  sceneText.replace(sceneText.find("      base: {base: true}\n"), 25, "");
  sceneText.replace(sceneText.find("    footprint_radius: 0.4\n"), 26, "");
  dir.write("scene.yaml", sceneText);
  LoadedProject fixed = dir.load(kHead +
                                 "skills:\n"
                                 "  - name: GoTo\n"
                                 "    action: goto\n"
                                 "    class: navigation\n"
                                 "    parameters: [?r, ?from, ?to, ?g]\n"
                                 "    termination: {base: {relative_to: ?to}}\n");
  ASSERT_TRUE(fixed.scene) << fixed.diagnostics.formatAll();
  expectError(fixed, 8, 12,
              "navigation skill `GoTo` needs a mobile robot, but `spot` is not mobile in scene "
              "`scene.yaml`");
}

TEST(ProjectDiagnostics, PlaybackNeedsAPathAndAnEndEffector) {
  LoadedProject r = loadText(kHead +
                             "skills:\n"
                             "  - name: OpenDoor\n"
                             "    action: open-door\n"
                             "    class: playback\n"
                             "    parameters: [?r, ?d]\n");
  expectError(r, 6, 5, "playback skill `OpenDoor` needs a path (`path_file` or `path`)");
  expectError(r, 6, 5,
              "playback skill `OpenDoor` needs `initiation.end_effector` (the path is in the "
              "frame of its `relative_to`)");
  EXPECT_EQ(errorCount(r), 2u) << r.diagnostics.formatAll();
}

TEST(ProjectDiagnostics, PathFileAndInlinePath) {
  LoadedProject r = loadText(kHead +
                             "skills:\n"
                             "  - name: OpenDoor\n"
                             "    action: open-door\n"
                             "    class: playback\n"
                             "    parameters: [?r, ?d]\n"
                             "    initiation: {end_effector: {name: gripper, relative_to: ?d, "
                             "poses: [{}]}}\n"
                             "    path_file: paths/none.yaml\n"
                             "  - name: Wipe\n"
                             "    action: wipe\n"
                             "    parameters: [?r, ?s]\n"
                             "    path: [{xyz: [0, 0, 0]}]\n"
                             "  - name: Pick\n"
                             "    action: pick\n"
                             "    class: motion\n"
                             "    parameters: [?r, ?i, ?s]\n"
                             "    termination: {attach: ?i}\n"
                             "    path: [{xyz: [1, 2]}]\n"
                             "    path_file: paths/open.yaml\n");
  expectError(r, 11, 16, "cannot open path file `" + (kMini / "paths/none.yaml").string() + "`");
  expectError(r, 15, 5, "skill `Wipe` is a black_box skill; only playback skills follow a path");
  expectError(r, 21, 5, "skill `Pick` has both `path_file` and `path`; give one");
}

TEST(ProjectDiagnostics, ErrorsInThePathFileAreLocatedThere) {
  MiniCopy dir;
  dir.write("paths/open.yaml", "- {xyz: [0, 0, 0]}\n- {xyz: [0, 0], rpy: [0, 0, 0]}\n");
  LoadedProject r = dir.load(readFile(kMini / "project.yaml"));
  expectError(r, 2, 9, "`xyz` must be a list of 3 numbers, got a list of 2", "paths/open.yaml");
}

TEST(ProjectDiagnostics, MotionNeedsAttachOrDetachAndPlaceOnNeedsDetach) {
  LoadedProject r = loadText(kHead +
                             "skills:\n"
                             "  - name: Pick\n"
                             "    action: pick\n"
                             "    class: motion\n"
                             "    parameters: [?r, ?i, ?s]\n"
                             "  - name: Place\n"
                             "    action: place\n"
                             "    parameters: [?r, ?i, ?s]\n"
                             "    termination: {place_on: ?s}\n");
  expectError(r, 6, 5, "motion skill `Pick` needs `termination.attach` or `termination.detach`");
  expectError(r, 13, 19, "skill `Place`: `place_on` needs `detach` (the object put down)");
  EXPECT_EQ(errorCount(r), 2u) << r.diagnostics.formatAll();
}

TEST(ProjectDiagnostics, HandEmptyContradictsHolding) {
  LoadedProject r =
      loadText(kHead +
               "skills:\n"
               "  - name: Place\n"
               "    action: place\n"
               "    parameters: [?r, ?i, ?s]\n"
               "    initiation: {holding: ?i, hand_empty: true, gripper_opening: -1}\n");
  expectError(r, 9, 31, "skill `Place`: `hand_empty: true` contradicts `holding: ?i`");
  expectError(r, 9, 66, "`gripper_opening` must not be negative, got -1");
}

// ---- objects --------------------------------------------------------------------------

TEST(ProjectDiagnostics, ObjectsMustBeSceneObjectsWithPoses) {
  LoadedProject r = loadText(kHead +
                             "objects:\n"
                             "  ghost: {grasps: [{}]}\n"
                             "  e1: {grasps: []}\n"
                             "  f1: {placements: {xyz: [0, 0, 0]}, grasps: [{xyz: [0, 0]}]}\n"
                             "  d1: {}\n"
                             "  e1: {}\n");
  expectError(r, 6, 3, "`ghost` is not an object of scene `scene.yaml`");
  expectError(r, 7, 16, "`grasps` of object `e1` must not be empty; give at least one pose");
  expectError(r, 8, 20, "`placements` must be a list of poses, got a mapping");
  expectError(r, 8, 53, "`xyz` must be a list of 3 numbers, got a list of 2");
  expectError(r, 9, 3, "`d1` is not an object of scene `scene.yaml`");
  expectError(r, 10, 3, "duplicate object `e1` (first at 7:3)");
}

// ---- execution ------------------------------------------------------------------------

TEST(ProjectDiagnostics, Execution) {
  LoadedProject r = loadText(kHead +
                             "skills:\n"
                             "  - name: A\n"
                             "    action: wipe\n"
                             "    parameters: [?r, ?s]\n"
                             "    execution: {program: skills/nothing, timeout: 0}\n"
                             "  - name: B\n"
                             "    action: pick\n"
                             "    parameters: [?r, ?i, ?s]\n"
                             "    execution: {program: skills/not_executable, builtin: true}\n"
                             "  - name: C\n"
                             "    action: place\n"
                             "    parameters: [?r, ?i, ?s]\n"
                             "    execution: {builtin: false, failure_rate: 1.5, noise: -0.1}\n"
                             "  - name: D\n"
                             "    action: goto\n"
                             "    parameters: [?r, ?a, ?b, ?g]\n"
                             "    execution: {program: skills/wipe, args: [a, [b]]}\n");
  expectError(
      r, 9, 26,
      "the program `" + (kMini / "skills/nothing").string() + "` of skill `A` does not exist");
  expectError(r, 9, 51, "`timeout` must be positive, got 0");
  expectError(r, 13, 26,
              "the program `" + (kMini / "skills/not_executable").string() +
                  "` of skill `B` is not an executable file");
  expectError(r, 13, 17, "skill `B`: `builtin: true` and `program` exclude each other");
  expectError(r, 17, 26, "skill `C`: `builtin: false` needs a `program`");
  expectError(r, 17, 47, "`failure_rate` must be between 0 and 1, got 1.5");
  expectError(r, 17, 59, "`noise` must not be negative, got -0.1");
  expectError(r, 21, 49, "element 2 of `args` must be a string, got a list of 1");
  EXPECT_EQ(errorCount(r), 8u) << r.diagnostics.formatAll();
  EXPECT_FALSE(r.project->skills[3].execution.builtin);  // a program means not built-in
}

// ---- problem objects and scene entities -------------------------------------------------

TEST(ProjectDiagnostics, UnknownProblemObjectIsLocatedInTheProblem) {
  MiniCopy dir;
  dir.write("problem.pddl",
            "(define (problem mini-1) (:domain mini)\n"
            "  (:objects spot - robot table_front - location room_a - region\n"
            "            d1 - door f1 - surface\n"
            "            ghost - item)\n"
            "  (:init (hand-empty spot)) (:goal (open d1)))\n");
  LoadedProject r = dir.load(readFile(kMini / "project.yaml"));
  expectError(
      r, 4, 13,
      "object `ghost` is not a robot, furniture, object, location, region or end effector of scene "
      "`scene.yaml`",
      "problem.pddl");
  // e1 is movable in the scene but not in the problem: a warning at `scene:`.
  expectDiagnostic(r, Severity::Warning, "project.yaml", 4, 8,
                   "movable object `e1` of scene `scene.yaml` is not an object of the problem or "
                   "a constant of the domain; plans cannot move it and failure reasoning cannot "
                   "name it");
  EXPECT_EQ(errorCount(r), 1u) << r.diagnostics.formatAll();
}

TEST(ProjectDiagnostics, DomainConstantMustBeASceneEntity) {
  MiniCopy dir;
  std::string domain = readFile(kMini / "domain.pddl");
  domain.replace(domain.find("(:constants home - location)"), 28,
                 "(:constants home attic - location)");
  dir.write("domain.pddl", domain);
  LoadedProject r = dir.load(readFile(kMini / "project.yaml"));
  expectError(r, 5, 20,
              "constant `attic` is not a robot, furniture, object, location, region or end "
              "effector of scene "
              "`scene.yaml`",
              "domain.pddl");
  EXPECT_EQ(errorCount(r), 1u) << r.diagnostics.formatAll();
}

TEST(ProjectDiagnostics, ActionWithoutSkillIsAWarning) {
  LoadedProject r = loadText(kHead);
  EXPECT_FALSE(r.diagnostics.hasErrors()) << r.diagnostics.formatAll();
  EXPECT_TRUE(r.ok());
  expectDiagnostic(r, Severity::Warning, "domain.pddl", 30, 12,
                   "action `wipe` has no skill: it is planned symbolically only");
  expectDiagnostic(r, Severity::Warning, "domain.pddl", 14, 12,
                   "action `goto` has no skill: it is planned symbolically only");
  EXPECT_EQ(r.diagnostics.all().size(), 5u) << r.diagnostics.formatAll();
}

TEST(ProjectDiagnostics, ObstructionPredicate) {
  LoadedProject missing = loadText(kHead + "obstruction_predicate: Obstructs\n");
  expectError(missing, 5, 24,
              "the obstruction predicate `obstructs` is not a predicate of the domain; declare "
              "(obstructs ?obstacle ?target) or set `failure_reasoning: false` under `planner`");
  LoadedProject unary = loadText(kHead + "obstruction_predicate: open\n");
  expectError(unary, 5, 24,
              "the obstruction predicate `open` has 1 parameter; it must have 2, (open ?obstacle "
              "?target)");
  LoadedProject off = loadText(kHead +
                               "obstruction_predicate: open\n"
                               "planner: {failure_reasoning: false}\n");
  EXPECT_FALSE(off.diagnostics.hasErrors()) << off.diagnostics.formatAll();

  // The default `blocks` must exist too.
  MiniCopy dir;
  std::string domain = readFile(kMini / "domain.pddl");
  domain.replace(domain.find("(blocks ?obstacle - object ?target - object)"), 44, "");
  dir.write("domain.pddl", domain);
  LoadedProject absent = dir.load(kHead);
  expectError(absent, 1, 1,
              "the obstruction predicate `blocks` is not a predicate of the domain; declare "
              "(blocks ?obstacle ?target) or set `failure_reasoning: false` under `planner`");
}

// ---- YAML details -------------------------------------------------------------------------

TEST(ProjectYaml, QuestionMarksInFlowCollections) {
  // yaml-cpp 0.7 alone rejects `?x` inside [...] and {...}; the loader reads
  // them, and leaves quoted strings, comments and block scalars alone.
  LoadedProject r = loadText(kHead +
                             "skills:\n"
                             "  - {name: \"Q?\", action: place, parameters: [?r, \"?i\", '?s'],\n"
                             "     initiation: {holding: ?i},  # a comment? [?x\n"
                             "     termination: {detach: ?i, place_on: ?s}}\n"
                             "  - name: |\n"
                             "      [Pick?] {x?y\n"
                             "    action: pick\n"
                             "    class: motion\n"
                             "    parameters: [?r,?i , ?s]\n"
                             "    termination: {attach: ?i}\n");
  ASSERT_FALSE(r.diagnostics.hasErrors()) << r.diagnostics.formatAll();
  ASSERT_EQ(r.project->skills.size(), 2u);
  EXPECT_EQ(r.project->skills[0].name, "Q?");
  EXPECT_EQ(r.project->skills[0].parameters, (std::vector<std::string>{"?r", "?i", "?s"}));
  EXPECT_EQ(r.project->skills[0].termination.placeOn, "?s");
  EXPECT_EQ(r.project->skills[1].name, "[Pick?] {x?y\n");
  EXPECT_EQ(r.project->skills[1].parameters, (std::vector<std::string>{"?r", "?i", "?s"}));
}

}  // namespace

// The planner settings as data (the studio's settings form): every option
// set through the table survives writing and loading the project, and
// values the form must refuse are refused with the key named.
TEST(PlannerOptions, EveryOptionRoundTripsThroughTheProjectFile) {
  LoadedProject lp = loadText(readFile(kMiniProject));
  ASSERT_TRUE(lp.project);
  const std::map<std::string, std::string> values{{"time_limit", "12.5"},
                                                  {"seed", "77"},
                                                  {"samples_per_action", "3"},
                                                  {"max_replans", "4"},
                                                  {"task_planner", "eager-gbfs"},
                                                  {"motion_planner", "rrtstar"},
                                                  {"motion_time_limit", "0.75"},
                                                  {"resolution", "0.005"},
                                                  {"placement_tolerance", "0.002"},
                                                  {"failure_reasoning", "false"},
                                                  {"anytime", "true"}};
  ASSERT_EQ(tasp::project::plannerOptions().size(), values.size());
  tasp::project::Project p = *lp.project;
  for (const auto& o : tasp::project::plannerOptions()) {
    SCOPED_TRACE(o.key);
    ASSERT_TRUE(values.count(o.key));
    EXPECT_FALSE(o.label.empty());
    EXPECT_FALSE(o.help.empty());
    EXPECT_NE(tasp::project::optionValue(p.planner, o.key), values.at(o.key));
    const auto err = tasp::project::setOptionValue(p.planner, o.key, values.at(o.key));
    EXPECT_FALSE(err) << *err;
  }
  LoadedProject again = loadText(writeProject(p));
  ASSERT_TRUE(again.project) << again.diagnostics.formatAll();
  for (const auto& [key, value] : values)
    EXPECT_EQ(tasp::project::optionValue(again.project->planner, key), value) << key;
}

TEST(PlannerOptions, RefusesValuesTheProjectFileWouldRefuse) {
  tasp::project::PlannerSettings s;
  const auto before = s.timeLimit;
  auto e = tasp::project::setOptionValue(s, "time_limit", "0");
  ASSERT_TRUE(e);
  EXPECT_NE(e->find("time_limit"), std::string::npos) << *e;
  EXPECT_EQ(s.timeLimit, before);
  EXPECT_TRUE(tasp::project::setOptionValue(s, "samples_per_action", "2.5"));
  EXPECT_TRUE(tasp::project::setOptionValue(s, "seed", "-1"));
  EXPECT_TRUE(tasp::project::setOptionValue(s, "anytime", "maybe"));
  EXPECT_TRUE(tasp::project::setOptionValue(s, "resolution", "abc"));
  EXPECT_TRUE(tasp::project::setOptionValue(s, "task_planner", ""));
  const auto unknown = tasp::project::setOptionValue(s, "time_limt", "1");
  ASSERT_TRUE(unknown);
  EXPECT_NE(unknown->find("unknown planner setting"), std::string::npos);
}

// The envelope and the PDDL action must agree on types: a parameter the
// envelope attaches must only admit movable objects, one it moves as
// furniture only articulated furniture; located at the envelope's key.
TEST(ProjectDiagnostics, EnvelopeRolesAgreeWithTheActionsTypes) {
  std::string text = readFile(kMini / "project.yaml");
  const std::string attach = "termination: {attach: ?i}";
  const std::string furniture = "furniture: [{furniture: ?d, joint: hinge";
  ASSERT_NE(text.find(attach), std::string::npos);
  ASSERT_NE(text.find(furniture), std::string::npos);
  text.replace(text.find(attach), attach.size(), "termination: {attach: ?s}");
  text.replace(text.find(furniture), furniture.size(), "furniture: [{furniture: ?r, joint: hinge");
  LoadedProject r = loadText(text);
  const std::string all = r.diagnostics.formatAll();
  auto find = [&](std::string_view needle) -> const Diagnostic* {
    for (const Diagnostic& d : r.diagnostics.all())
      if (d.message.find(needle) != std::string::npos) return &d;
    return nullptr;
  };
  const Diagnostic* movable = find("needs a movable object");
  ASSERT_NE(movable, nullptr) << all;
  EXPECT_NE(movable->message.find("`attach: ?s` of skill `Pick`"), std::string::npos)
      << movable->message;
  EXPECT_NE(movable->message.find("`f1`"), std::string::npos) << movable->message;
  EXPECT_EQ(movable->file, kMiniProject);
  // A warning: a scene may fix an object on purpose, and planning then says
  // which refinement failed (BimanualVariants.JarFixedToTheTable...).
  EXPECT_EQ(movable->severity, tasp::Severity::Warning);
  EXPECT_GT(movable->range.begin.line, 0u);
  const Diagnostic* furn = find("needs articulated furniture");
  ASSERT_NE(furn, nullptr) << all;
  EXPECT_NE(furn->message.find("`spot`"), std::string::npos) << furn->message;
  // The fixture as shipped has no such disagreement.
  LoadedProject ok = loadText(readFile(kMini / "project.yaml"));
  for (const Diagnostic& d : ok.diagnostics.all())
    EXPECT_EQ(d.message.find("needs a"), std::string::npos) << d.message;
}

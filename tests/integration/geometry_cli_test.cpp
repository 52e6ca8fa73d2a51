// `tasp robot`, `tasp scene check|acm` and `tasp motion` as a user runs them,
// on the shipped scenes in projects/scenes and on broken input.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli_run.hpp"
#include "known_planner_gaps.hpp"

namespace {

using tasp::test::CliRun;
using tasp::test::kData;
using tasp::test::run;
using tasp::test::slurp;
namespace fs = std::filesystem;
const fs::path kProjects = TASP_PROJECTS;

std::string models(const std::string& rel) { return (kProjects / "models" / rel).string(); }
std::string scenes(const std::string& rel) { return (kProjects / "scenes" / rel).string(); }

// `tasp plan` verified the plan it wrote: passed, or (for a project with
// known planner gaps) failed with exactly those gaps and exit 40.
void expectVerified(const CliRun& r, const std::string& project) {
  const auto gaps = tasp::test::gapsOf(project);
  if (gaps.empty()) {
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.err.find("independent check passed (tasp verify:"), std::string::npos) << r.err;
    return;
  }
  EXPECT_EQ(r.code, 40) << r.err;
  EXPECT_NE(r.err.find("independent check FAILED (tasp verify"), std::string::npos) << r.err;
  std::istringstream in(r.err);
  std::size_t failures = 0;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("  action ", 0) != 0) continue;
    ++failures;
    bool known = false;
    for (const auto* g : gaps)
      known |= line.find("(" + std::string(g->action) + " ") != std::string::npos &&
               line.find(std::string(": ") + tasp::verify::checkName(g->check) + ": ") !=
                   std::string::npos &&
               line.find(g->contact) != std::string::npos;
    EXPECT_TRUE(known) << "not a known planner gap: " << line;
  }
  EXPECT_GE(failures, 1u) << r.err;
}

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("tasp-geo-cli-" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d / name;
}

}  // namespace

TEST(GeometryCli, RobotDescribesTheUrdf) {
  const CliRun r = run("robot " + models("franka_panda/panda.urdf"));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("links 12, joints 11, dof 8"), std::string::npos) << r.out;
  EXPECT_NE(
      r.out.find(
          "panda_finger_joint2  prismatic  panda_hand -> panda_rightfinger  [0, 0.04]  mimics "
          "panda_finger_joint1"),
      std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("meshes/visual/link0.dae (20483 triangles)"), std::string::npos) << r.out;
}

TEST(GeometryCli, RobotJsonHasGroupsFromAScene) {
  const CliRun r = run("robot " + scenes("spot_two_rooms.yaml") + " --robot spot --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["dof"], 19);
  EXPECT_EQ(j["links"].size(), 22u);
  ASSERT_EQ(j["groups"].size(), 2u);
  EXPECT_EQ(j["groups"][0]["name"], "base");
  EXPECT_EQ(j["groups"][1]["joints"].size(), 6u);
  EXPECT_EQ(j["end_effectors"][0]["link"], "arm_link_wr1");
  EXPECT_GT(j["triangles"]["collision"].get<int>(), 0);
}

TEST(GeometryCli, RobotErrorsAreLocated) {
  const fs::path bad = scratch("bad.urdf");
  std::ofstream(bad)
      << "<robot name=\"r\">\n  <link name=\"a\">\n    <visual><geometry>"
         "<mesh filename=\"meshes/none.stl\"/></geometry></visual>\n  </link>\n</robot>\n";
  const CliRun r = run("robot " + bad.string());
  EXPECT_EQ(r.code, 31);
  EXPECT_TRUE(r.out.empty()) << r.out;
  const std::string resolved = (bad.parent_path() / "meshes/none.stl").string();
  EXPECT_NE(
      r.err.find(bad.string() + ":3:1: error: link 'a': mesh '" + resolved + "': file not found"),
      std::string::npos)
      << r.err;
  std::ofstream(bad) << "<robot name=\"r\"><link name=\"a\"></robot>";
  const CliRun xml = run("robot " + bad.string());
  EXPECT_EQ(xml.code, 31);
  EXPECT_NE(xml.err.find(bad.string() + ":1:1: error: malformed XML"), std::string::npos)
      << xml.err;
  EXPECT_EQ(run("robot /nonexistent.urdf").code, 31);
  EXPECT_EQ(run("robot").code, 30);
}

TEST(GeometryCli, SceneCheckAcceptsTheShippedScenes) {
  for (const char* s : {"iiwa_table.yaml", "spot_two_rooms.yaml", "dual_iiwa_table.yaml"}) {
    const CliRun r = run("scene check " + scenes(s));
    EXPECT_EQ(r.code, 0) << s << "\n" << r.err;
    EXPECT_NE(r.err.find("initial state collision-free"), std::string::npos) << r.err;
  }
  const CliRun j = run("scene check " + scenes("spot_two_rooms.yaml") + " --json");
  ASSERT_EQ(j.code, 0);
  const auto js = nlohmann::json::parse(j.out);
  EXPECT_EQ(js["robots"][1]["name"], "d1");
  EXPECT_EQ(js["robots"][1]["articulated"], true);
  EXPECT_TRUE(js["initial_contacts"].empty());
}

TEST(GeometryCli, SceneCheckReportsLocatedErrorsAndInitialCollisions) {
  const fs::path bad = scratch("bad_scene.yaml");
  std::ofstream(bad) << "objects:\n  - name: b\n    box: [1, 1]\n    colour: red\n";
  const CliRun r = run("scene check " + bad.string());
  EXPECT_EQ(r.code, 31);
  EXPECT_NE(r.err.find(bad.string() + ":3:10: error:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(bad.string() + ":4:5: error: unknown key `colour`"), std::string::npos)
      << r.err;
  // Collision-free geometry placed into the robot: an error naming the pair.
  const fs::path hit = scratch("hit_scene.yaml");
  std::ofstream(hit)
      << "robots:\n  - name: iiwa\n    urdf: " << models("kuka_iiwa7/iiwa7.urdf")
      << "\nobjects:\n  - name: block\n    pose: {xyz: [0, 0, 0.6]}\n    box: [0.3, 0.3, 0.1]\n";
  const CliRun h = run("scene check " + hit.string());
  EXPECT_EQ(h.code, 31);
  EXPECT_NE(h.err.find("the initial state is in collision: iiwa/iiwa_link_"), std::string::npos)
      << h.err;
  EXPECT_NE(h.err.find(" vs block"), std::string::npos) << h.err;
}

TEST(GeometryCli, SceneAcmWritesTheMatrixTheSceneThenUses) {
  const fs::path dir = scratch("acm");
  fs::create_directories(dir);
  const fs::path scene = dir / "panda.yaml";
  std::ofstream(scene) << "robots:\n  - name: panda\n    urdf: "
                       << models("franka_panda/panda.urdf")
                       << "\n    allowed_collisions: panda.acm.yaml\n";
  std::ofstream(dir / "panda.acm.yaml") << "robot: panda\npairs: []\n";
  // All-zero joints: the Panda touches itself (projects/models/README.md).
  const CliRun before = run("scene check " + scene.string());
  EXPECT_EQ(before.code, 31);
  EXPECT_NE(before.err.find("panda/panda_link5 vs panda/panda_link7"), std::string::npos)
      << before.err;
  const CliRun acm = run("scene acm " + scene.string() + " --robot panda --samples 200");
  ASSERT_EQ(acm.code, 0) << acm.err;
  EXPECT_NE(acm.out.find("written to " + (dir / "panda.acm.yaml").string()), std::string::npos)
      << acm.out;
  EXPECT_NE(acm.out.find("default 3"), std::string::npos) << acm.out;
  const std::string written = slurp(dir / "panda.acm.yaml");
  EXPECT_NE(written.find("[panda_link5, panda_link7, default]"), std::string::npos) << written;
  const CliRun after = run("scene check " + scene.string());
  EXPECT_EQ(after.code, 0) << after.err;
}

TEST(GeometryCli, MotionPlansTheArmAndWritesThePath) {
  const fs::path out = scratch("arm_path.json");
  const CliRun r =
      run("motion " + scenes("iiwa_table.yaml") +
          " --group arm --pose 0.5,-0.3,0.8,3.14159,0,0 --seed 3 --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("path: "), std::string::npos);
  EXPECT_NE(r.err.find("status=success"), std::string::npos) << r.err;
  const auto j = nlohmann::json::parse(slurp(out));
  EXPECT_EQ(j["schema"], "tasp.path/1");
  EXPECT_EQ(j["status"], "success");
  EXPECT_EQ(j["variables"].size(), 7u);
  ASSERT_GE(j["waypoints"].size(), 2u);
  EXPECT_EQ(j["waypoints"].size(), j["times"].size());
  // Same seed, same path.
  const fs::path again = scratch("arm_path2.json");
  ASSERT_EQ(run("motion " + scenes("iiwa_table.yaml") +
                " --group arm --pose 0.5,-0.3,0.8,3.14159,0,0 --seed 3 --out " + again.string())
                .code,
            0);
  EXPECT_EQ(nlohmann::json::parse(slurp(again))["waypoints"], j["waypoints"]);
}

TEST(GeometryCli, MotionPlansEachArmOfTheDualIiwa) {
  for (const char* arm : {"left", "right"}) {
    const std::string y = std::string(arm) == "left" ? "0.35" : "-0.35";
    const fs::path out = scratch(std::string(arm) + "_arm.json");
    const CliRun r = run("motion " + scenes("dual_iiwa_table.yaml") + " --group " + arm +
                         "_arm --pose 0.55," + y + ",0.8,3.14159,0,0 --out " + out.string());
    ASSERT_EQ(r.code, 0) << arm << ": " << r.err;
    const auto j = nlohmann::json::parse(slurp(out));
    EXPECT_EQ(j["robot"], "dual");
    EXPECT_EQ(j["variables"][0], std::string(arm) + "_iiwa_joint_1");
    EXPECT_EQ(j["variables"].size(), 7u);
  }
}

TEST(GeometryCli, MotionNavigatesThroughTheOpenDoorOnly) {
  const CliRun closed =
      run("motion " + scenes("spot_two_rooms.yaml") + " --group base --goal 2,0,0");
  EXPECT_EQ(closed.code, 10) << closed.err;
  EXPECT_NE(closed.err.find("blocked by d1/panel"), std::string::npos) << closed.err;
  const fs::path out = scratch("base_path.json");
  const CliRun open = run("motion " + scenes("spot_two_rooms.yaml") +
                          " --group base --goal 2,0,0 --set d1/hinge=1.57 --out " + out.string());
  ASSERT_EQ(open.code, 0) << open.err;
  const auto j = nlohmann::json::parse(slurp(out));
  EXPECT_EQ(j["variables"], (nlohmann::json{"base_x", "base_y", "base_yaw"}));
  EXPECT_EQ(j["waypoints"].back(), (nlohmann::json{2.0, 0.0, 0.0}));
}

TEST(GeometryCli, MotionBadRequestsAreClearErrors) {
  const std::string s = scenes("iiwa_table.yaml");
  const CliRun group = run("motion " + s + " --group legs --goal 0");
  EXPECT_EQ(group.code, 31);
  EXPECT_NE(group.err.find("unknown group `legs` (groups: iiwa/arm)"), std::string::npos)
      << group.err;
  const CliRun limits = run("motion " + s + " --group arm --goal 0,0,0,3,0,0,0");
  EXPECT_EQ(limits.code, 31);
  EXPECT_NE(limits.err.find("outside its limits"), std::string::npos) << limits.err;
  EXPECT_EQ(run("motion " + s + " --group arm").code, 30);  // neither --goal nor --pose
  EXPECT_EQ(run("motion " + s + " --group arm --goal 0 --planner kpiece").code, 30);
  const CliRun far = run("motion " + s + " --group arm --pose 3,0,1");
  EXPECT_EQ(far.code, 10);
  EXPECT_NE(far.err.find("status=no_ik"), std::string::npos) << far.err;
  const CliRun set = run("motion " + scenes("spot_two_rooms.yaml") +
                         " --group base --goal 2,0,0 --set d1/hinge=9");
  EXPECT_EQ(set.code, 31);
  EXPECT_NE(set.err.find("outside the limits [0, 2.75]"), std::string::npos) << set.err;
}

// ------------------------------------------------------------- tasp plan

TEST(PlanCli, SpotPlansPrintsTheIpcPlanAndWritesTheDocuments) {
  const fs::path out = fs::temp_directory_path() / ("tasp-plan-" + std::to_string(::getpid()));
  fs::remove_all(out);
  const CliRun r =
      run("plan " + (fs::path(TASP_PROJECTS) / "spot-erase-board" / "project.yaml").string() +
          " --seed 2 --out " + out.string());
  expectVerified(r, "spot-erase-board");
  int lines = 0;
  std::istringstream in(r.out);
  for (std::string line; std::getline(in, line);)
    if (!line.empty() && line[0] == '(') ++lines;
  EXPECT_EQ(lines, 14);
  EXPECT_NE(r.out.find("; cost = 14"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("learned: (blocks d1 b1)"), std::string::npos) << r.err;
  const auto plan = nlohmann::json::parse(slurp(out / "plan.json"));
  EXPECT_EQ(plan["schema"], "tasp.refined-plan/2");
  EXPECT_EQ(plan["actions"].size(), 14u);
  const auto log = nlohmann::json::parse(slurp(out / "log.json"));
  EXPECT_EQ(log["schema"], "tasp.refinement-log/1");
  EXPECT_EQ(log["learned"][0]["fact"], "(blocks d1 b1)");

  // The plan runs in simulation, with noise on the black boxes.
  const CliRun ex =
      run("execute " + (fs::path(TASP_PROJECTS) / "spot-erase-board" / "project.yaml").string() +
          " --plan " + (out / "plan.json").string() + " --noise 0.02");
  EXPECT_EQ(ex.code, 0) << ex.err;
  EXPECT_NE(ex.out.find("(erase b1 e1) ; Erase:"), std::string::npos) << ex.out;
  const CliRun failing =
      run("execute " + (fs::path(TASP_PROJECTS) / "spot-erase-board" / "project.yaml").string() +
          " --plan " + (out / "plan.json").string() + " --failure-rate 1");
  EXPECT_EQ(failing.code, 13) << failing.err;
  EXPECT_NE(failing.err.find("(open-door d1 r1)"), std::string::npos) << failing.err;
  fs::remove_all(out);
}

TEST(PlanCli, AnytimeWritesTheBestPlanAndSaysWhyItStopped) {
  const fs::path out = fs::temp_directory_path() / ("tasp-any-" + std::to_string(::getpid()));
  fs::remove_all(out);
  const CliRun r =
      run("plan " + (fs::path(TASP_PROJECTS) / "spot-erase-board" / "project.yaml").string() +
          " --anytime --out " + out.string());
  expectVerified(r, "spot-erase-board");
  EXPECT_NE(r.out.find("; cost = 13"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("anytime: 2 plan(s), actions 14 -> 13"), std::string::npos) << r.err;
  const auto plan = nlohmann::json::parse(slurp(out / "plan.json"));
  EXPECT_EQ(plan["actions"].size(), 13u);
  const auto log = nlohmann::json::parse(slurp(out / "log.json"));
  ASSERT_EQ(log["improvements"].size(), 2u);
  EXPECT_EQ(log["improvements"][0]["actions"], 14);
  EXPECT_TRUE(log.contains("anytime_end"));
  fs::remove_all(out);
}

// The collision proxies only skip mesh tests whose answer they know, so
// planning on the exact geometry gives the same refined plan for a seed,
// failure reasoning and backtracking included (Spot learns (blocks d1 b1)).
TEST(PlanCli, ExactGeometryGivesTheSamePlanAsTheDefaultProxies) {
  const std::string project =
      (fs::path(TASP_PROJECTS) / "spot-erase-board" / "project.yaml").string();
  std::string plans[2];
  std::size_t attempts[2] = {0, 0};
  const char* modes[2] = {"", " --geometry exact"};
  for (int m = 0; m < 2; ++m) {
    const fs::path out = fs::temp_directory_path() /
                         ("tasp-geometry-" + std::to_string(m) + "-" + std::to_string(::getpid()));
    fs::remove_all(out);
    const CliRun r = run("plan " + project + " --seed 3 --out " + out.string() + modes[m]);
    expectVerified(r, "spot-erase-board");
    plans[m] = slurp(out / "plan.json");
    attempts[m] = nlohmann::json::parse(slurp(out / "log.json"))["attempts"].size();
    fs::remove_all(out);
  }
  EXPECT_FALSE(plans[0].empty());
  EXPECT_EQ(plans[0], plans[1]);
  EXPECT_EQ(attempts[0], attempts[1]);
  EXPECT_GT(attempts[0], 14u);  // failed samples and the learned fact's re-runs among them
  const CliRun bad = run("plan " + project + " --geometry hulls");
  EXPECT_EQ(bad.code, 30) << bad.err;  // a usage error
  EXPECT_NE(bad.err.find("--geometry"), std::string::npos) << bad.err;
}

TEST(PlanCli, WithoutFailureReasoningExitsTwelveWithTheReason) {
  const CliRun r =
      run("plan " + (fs::path(TASP_PROJECTS) / "spot-erase-board" / "project.yaml").string() +
          " --no-failure-reasoning");
  EXPECT_EQ(r.code, 12) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_NE(r.err.find("d1/panel"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("failure reasoning is off"), std::string::npos) << r.err;
}

TEST(PlanCli, BadProjectsGetLocatedDiagnostics) {
  const std::string bad = (kData / "projects" / "bad" / "wrong-arity.yaml").string();
  for (const std::string cmd : {"project check ", "plan "}) {
    const CliRun r = run(cmd + bad);
    EXPECT_EQ(r.code, 31) << cmd << r.err;
    EXPECT_NE(r.err.find(bad + ":17:5: error: skill `GoTo` binds action `goto` with 4 parameters "
                               "but the envelope expects 5"),
              std::string::npos)
        << r.err;
  }
  // A mesh the scene names is missing: located in the scene file, and the
  // project says which of its files failed.
  const std::string noMesh = (kData / "projects" / "bad" / "missing-mesh.yaml").string();
  const CliRun mesh = run("project check " + noMesh);
  EXPECT_EQ(mesh.code, 31);
  EXPECT_NE(mesh.err.find("scene-missing-mesh.yaml:28:18: error: cannot load mesh"),
            std::string::npos)
      << mesh.err;
  EXPECT_NE(mesh.err.find(noMesh + ":4:8: error: the scene `scene-missing-mesh.yaml` could not be "
                                   "loaded (1 error)"),
            std::string::npos)
      << mesh.err;
  const CliRun missing = run("plan " + (kData / "projects" / "nope.yaml").string());
  EXPECT_EQ(missing.code, 31);
  EXPECT_NE(missing.err.find("nope.yaml"), std::string::npos) << missing.err;
  const CliRun noPlan = run("execute " + bad + " --plan /nonexistent.json");
  EXPECT_EQ(noPlan.code, 31);
}

// ---- robots from ROS packages (issue 16) ------------------------------------

namespace {

// A ROS workspace in a temporary folder: the shipped Panda packages copied
// into two folders, so that where a package is found shows which folder won.
struct RosWorkspace {
  fs::path root = scratch("ros-ws");
  RosWorkspace() {
    fs::remove_all(root);
    fs::create_directories(root / "a" / "src");
    fs::create_directories(root / "b");
    const fs::path ros = kProjects / "models" / "ros";
    fs::copy(ros / "panda_description", root / "a" / "src" / "panda_description",
             fs::copy_options::recursive);
    fs::copy(ros / "panda_moveit_config", root / "b" / "panda_moveit_config",
             fs::copy_options::recursive);
  }
  ~RosWorkspace() { fs::remove_all(root); }
  std::string urdf() const { return (root / "a/src/panda_description/urdf/panda.urdf").string(); }
  std::string srdf() const { return (root / "b/panda_moveit_config/config/panda.srdf").string(); }
};

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (auto p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

// Groups defined (not the self-closing references to subgroups inside them).
int groupDefinitions(const std::string& srdf) {
  int n = 0;
  for (auto p = srdf.find("<group name="); p != std::string::npos;
       p = srdf.find("<group name=", p + 1)) {
    const auto close = srdf.find('>', p);
    if (close != std::string::npos && srdf[close - 1] != '/') ++n;
  }
  return n;
}

}  // namespace

TEST(GeometryCli, RobotWithSrdfAndPackagePaths) {
  const RosWorkspace ws;
  const std::string srdfText = slurp(ws.srdf());
  const CliRun r =
      run("robot " + ws.urdf() + " --srdf " + ws.srdf() + " --package-path " +
          (ws.root / "b").string() + " --package-path " + (ws.root / "a").string() + " --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  // What the SRDF declares, counted in the file itself.
  EXPECT_EQ(static_cast<int>(j["groups"].size()), groupDefinitions(srdfText));
  EXPECT_EQ(static_cast<int>(j["named_states"].size()), count(srdfText, "<group_state "));
  EXPECT_EQ(static_cast<int>(j["allowed_collision_pairs"]),
            count(srdfText, "<disable_collisions "));
  EXPECT_EQ(static_cast<int>(j["end_effectors"].size()), count(srdfText, "<end_effector "));
  ASSERT_FALSE(j["groups"].empty());
  EXPECT_EQ(j["groups"][0]["name"], "panda_arm");
  EXPECT_EQ(j["groups"][0]["joints"].size(), 7u);
  EXPECT_EQ(j["end_effectors"][0]["srdf_group"], "hand");
  EXPECT_EQ(j["virtual_joints"][0]["type"], "floating");
  // The meshes came from the workspace (--package-path is searched before
  // the shipped models, which hold the same package).
  for (const auto& link : j["links"]) {
    for (const auto& g : link["collision"]) {
      if (g.contains("file")) {
        EXPECT_EQ(fs::canonical(g["file"].get<std::string>())
                      .string()
                      .rfind(fs::canonical(ws.root / "a").string(), 0),
                  0u)
            << g["file"];
      }
    }
  }
}

TEST(GeometryCli, RosPackagePathFromTheEnvironment) {
  const RosWorkspace ws;
  const std::string old = std::getenv("ROS_PACKAGE_PATH") ? std::getenv("ROS_PACKAGE_PATH") : "";
  ::setenv("ROS_PACKAGE_PATH", (ws.root / "a").string().c_str(), 1);
  const CliRun r = run("robot " + ws.urdf() + " --json");
  ::setenv("ROS_PACKAGE_PATH", old.c_str(), 1);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const auto file = j["links"][0]["collision"][0]["file"].get<std::string>();
  EXPECT_EQ(fs::canonical(file).string().rfind(fs::canonical(ws.root / "a").string(), 0), 0u)
      << file;
}

TEST(GeometryCli, XacroAndBadSrdfAreLocatedErrors) {
  const fs::path xacro = scratch("arm.urdf.xacro");
  std::ofstream(xacro) << "<robot xmlns:xacro=\"http://www.ros.org/wiki/xacro\"/>";
  const CliRun x = run("robot " + xacro.string());
  EXPECT_EQ(x.code, 31);
  EXPECT_NE(x.err.find("xacro arm.urdf.xacro > arm.urdf"), std::string::npos) << x.err;
  const fs::path srdf = scratch("bad.srdf");
  std::ofstream(srdf) << "<robot name=\"panda\">\n<group name=\"arm\">\n  <chain "
                         "base_link=\"panda_link0\" tip_link=\"x\"/>\n</group>\n</robot>\n";
  const CliRun s =
      run("robot " + models("ros/panda_description/urdf/panda.urdf") + " --srdf " + srdf.string());
  EXPECT_EQ(s.code, 31);
  EXPECT_NE(s.err.find(srdf.string() + ":3:1: error: group 'arm': chain tip 'x' is not a link"),
            std::string::npos)
      << s.err;
}

TEST(GeometryCli, PlanAndCheckTakeAProjectFolder) {
  const std::string folder = (kProjects / "ros-panda-pick").string();
  const CliRun check = run("project check " + folder);
  EXPECT_EQ(check.code, 0) << check.err;
  EXPECT_NE(check.err.find("ros-panda-pick/project.yaml: ok"), std::string::npos) << check.err;
  const CliRun plan =
      run("plan " + folder + " --package-path " + (kProjects / "models" / "ros").string());
  EXPECT_EQ(plan.code, 0) << plan.err;
  EXPECT_NE(plan.out.find("(place cube tray)"), std::string::npos) << plan.out;
}

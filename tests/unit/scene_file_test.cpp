// Scene files, allowed-collision files and ROS maps (core/scene/src/scene_file.cpp
// and occupancy_map.cpp). Test data: tests/data/scenes/ (good.yaml, maps/,
// meshes/) and the bad corpus in tests/data/scenes/bad/, where every file
// lists the errors it must produce in `# expect:` lines:
//   # expect: L:C: message fragment          (in the scene file itself)
//   # expect: FILE:L:C: message fragment     (in FILE, relative to bad/)
//   # expect: FILE: message fragment         (in FILE, no location)
// Every error the loader reports for a corpus file must be one of them.

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <numbers>
#include <sstream>

#include "tasp/scene/scene_file.hpp"

namespace {

namespace fs = std::filesystem;
using namespace tasp::scene;

const fs::path kScenes = fs::path(TASP_TEST_DATA) / "scenes";
const fs::path kBad = kScenes / "bad";
const fs::path kMaps = kScenes / "maps";
const fs::path kModels = fs::path(TASP_MODELS);

std::string normal(const fs::path& p) { return p.lexically_normal().string(); }

// A fresh directory for files a test writes, removed afterwards.
class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = fs::temp_directory_path() / ("tasp_scene_file_test_" + std::to_string(::getpid()) +
                                         "_" + info->test_suite_name() + "_" + info->name());
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  [[nodiscard]] const fs::path& path() const { return path_; }
  fs::path write(const std::string& name, const std::string& bytes) const {
    const fs::path p = path_ / name;
    std::ofstream out(p, std::ios::binary);
    out << bytes;
    return p;
  }

 private:
  fs::path path_;
};

// The diagnostic at file:line:col whose message contains `fragment`, or null.
const tasp::Diagnostic* findDiagnostic(const tasp::Diagnostics& diags, const std::string& file,
                                       std::uint32_t line, std::uint32_t col,
                                       const std::string& fragment) {
  for (const auto& d : diags.all())
    if (normal(d.file) == normal(file) && d.range.begin.line == line && d.range.begin.col == col &&
        d.message.find(fragment) != std::string::npos)
      return &d;
  return nullptr;
}

#define EXPECT_DIAG(diags, file, line, col, fragment)                                    \
  EXPECT_NE(findDiagnostic(diags, file, line, col, fragment), nullptr)                   \
      << "expected " << (file) << ":" << (line) << ":" << (col) << ": ..." << (fragment) \
      << "...\ngot:\n"                                                                   \
      << (diags).formatAll()

bool near(double a, double b, double tol = 1e-9) { return std::abs(a - b) <= tol; }

// --- the bad corpus --------------------------------------------------------

struct Expectation {
  std::string file;  // absolute, normalised
  std::uint32_t line = 0, col = 0;
  std::string message;
};

bool startsWithDigit(const std::string& s) { return !s.empty() && s[0] >= '0' && s[0] <= '9'; }

// "L:C: message" -> line, col, message.
void parseLocated(const std::string& s, Expectation& e) {
  std::istringstream ss(s);
  char colon = 0;
  ss >> e.line >> colon >> e.col >> colon;
  std::getline(ss, e.message);
  if (!e.message.empty() && e.message[0] == ' ') e.message.erase(0, 1);
}

std::vector<Expectation> readExpectations(const fs::path& file) {
  std::vector<Expectation> out;
  std::ifstream in(file);
  const std::string tag = "# expect: ";
  for (std::string line; std::getline(in, line);) {
    if (line.rfind(tag, 0) != 0) continue;
    const std::string rest = line.substr(tag.size());
    Expectation e;
    if (startsWithDigit(rest)) {
      e.file = normal(file);
      parseLocated(rest, e);
    } else {
      const std::size_t c = rest.find(':');
      e.file = normal(kBad / rest.substr(0, c));
      const std::string tail = rest.substr(c + 1);
      if (startsWithDigit(tail)) {
        parseLocated(tail, e);
      } else {
        e.message = tail.substr(tail.find_first_not_of(' '));
      }
    }
    out.push_back(e);
  }
  return out;
}

std::vector<fs::path> badCorpus() {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(kBad)) {
    const std::string name = entry.path().filename().string();
    if (entry.path().extension() == ".yaml" && name.find(".acm.") == std::string::npos)
      files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

class BadScenes : public ::testing::TestWithParam<fs::path> {};

TEST_P(BadScenes, ReportEveryExpectedErrorAtItsLocationAndNoOther) {
  const fs::path file = GetParam();
  const std::vector<Expectation> want = readExpectations(file);
  ASSERT_FALSE(want.empty()) << file << " has no `# expect:` lines";
  MeshCache meshes;
  const SceneLoadResult r = loadScene(file.string(), meshes);
  EXPECT_EQ(r.scene, nullptr) << file;
  EXPECT_TRUE(r.diagnostics.hasErrors()) << file;
  for (const Expectation& e : want)
    EXPECT_NE(findDiagnostic(r.diagnostics, e.file, e.line, e.col, e.message), nullptr)
        << "missing " << e.file << ":" << e.line << ":" << e.col << ": " << e.message << "\ngot:\n"
        << r.diagnostics.formatAll();
  for (const auto& d : r.diagnostics.all()) {
    if (d.severity != tasp::Severity::Error) continue;
    const bool expected = std::any_of(want.begin(), want.end(), [&](const Expectation& e) {
      return e.file == normal(d.file) && e.line == d.range.begin.line && e.col == d.range.begin.col;
    });
    EXPECT_TRUE(expected) << "unexpected error: " << d.format();
  }
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadScenes, ::testing::ValuesIn(badCorpus()),
                         [](const ::testing::TestParamInfo<fs::path>& param) {
                           std::string n = param.param.stem().string();
                           std::replace(n.begin(), n.end(), '-', '_');
                           return n;
                         });

// --- a good scene ----------------------------------------------------------

class GoodScene : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    meshes_ = new MeshCache;
    result_ = new SceneLoadResult(loadScene((kScenes / "good.yaml").string(), *meshes_));
  }
  static void TearDownTestSuite() {
    delete result_;
    delete meshes_;
  }
  static const Scene& scene() { return *result_->scene; }
  void SetUp() override { ASSERT_NE(result_->scene, nullptr) << result_->diagnostics.formatAll(); }
  static MeshCache* meshes_;
  static SceneLoadResult* result_;
};
MeshCache* GoodScene::meshes_ = nullptr;
SceneLoadResult* GoodScene::result_ = nullptr;

TEST_F(GoodScene, LoadsWithoutDiagnostics) {
  EXPECT_TRUE(result_->diagnostics.empty()) << result_->diagnostics.formatAll();
  EXPECT_EQ(scene().sourcePath, (kScenes / "good.yaml").string());
  ASSERT_EQ(scene().robots.size(), 2U);
  EXPECT_EQ(scene().robots[0].name, "iiwa");
  EXPECT_EQ(scene().robots[1].name, "d1");
  ASSERT_EQ(scene().objects.size(), 5U);
  EXPECT_EQ(scene().objects[0].name, "table");
  EXPECT_EQ(scene().objects[1].name, "b1");
  EXPECT_EQ(scene().objects[2].name, "jar");
  EXPECT_EQ(scene().objects[3].name, "peg");
  EXPECT_EQ(scene().objects[4].name, "ball");
  EXPECT_EQ(scene().findRobot("d1"), 1);
  EXPECT_EQ(scene().findObject("ball"), 4);
}

TEST_F(GoodScene, RobotPoseAndInitialConfiguration) {
  const RobotInstance& iiwa = scene().robots[0];
  ASSERT_NE(iiwa.model, nullptr);
  EXPECT_EQ(iiwa.model->name(), "iiwa7");
  EXPECT_FALSE(iiwa.mobile);
  EXPECT_FALSE(iiwa.articulated);
  EXPECT_EQ(iiwa.footprintRadius, 0);
  EXPECT_TRUE(near(iiwa.basePose.translation.x, 0.5));
  EXPECT_TRUE(near(iiwa.basePose.translation.y, -0.25));
  EXPECT_TRUE(near(iiwa.basePose.translation.z, 0.8));
  // yaw = pi/2: x -> y, y -> -x.
  EXPECT_TRUE(near(iiwa.basePose.rotation(0, 0), 0));
  EXPECT_TRUE(near(iiwa.basePose.rotation(0, 1), -1));
  EXPECT_TRUE(near(iiwa.basePose.rotation(1, 0), 1));
  EXPECT_TRUE(near(iiwa.basePose.rotation(2, 2), 1));

  const RobotModel& m = *iiwa.model;
  ASSERT_EQ(iiwa.initial.size(), 7U);
  EXPECT_EQ(iiwa.initial[static_cast<std::size_t>(*m.findVariable("iiwa_joint_2"))], 0.5);
  EXPECT_EQ(iiwa.initial[static_cast<std::size_t>(*m.findVariable("iiwa_joint_4"))], -1.2);
  for (const char* j :
       {"iiwa_joint_1", "iiwa_joint_3", "iiwa_joint_5", "iiwa_joint_6", "iiwa_joint_7"})
    EXPECT_EQ(iiwa.initial[static_cast<std::size_t>(*m.findVariable(j))], 0) << j;
}

TEST_F(GoodScene, GroupsAndEndEffectors) {
  const RobotInstance& iiwa = scene().robots[0];
  const RobotModel& m = *iiwa.model;
  ASSERT_EQ(iiwa.groups.size(), 2U);
  const JointGroup* arm = iiwa.findGroup("arm");
  ASSERT_NE(arm, nullptr);
  EXPECT_FALSE(arm->base);
  std::vector<int> want;
  for (int i = 1; i <= 7; ++i) want.push_back(*m.findVariable("iiwa_joint_" + std::to_string(i)));
  EXPECT_EQ(arm->variables, want);
  const JointGroup* wrist = iiwa.findGroup("wrist");
  ASSERT_NE(wrist, nullptr);
  EXPECT_EQ(wrist->variables,
            (std::vector<int>{*m.findVariable("iiwa_joint_7"), *m.findVariable("iiwa_joint_6")}));

  ASSERT_EQ(iiwa.endEffectors.size(), 1U);
  const EndEffector* tool = iiwa.findEndEffector("tool");
  ASSERT_NE(tool, nullptr);
  EXPECT_EQ(tool->link, *m.findLink("iiwa_link_ee"));
  EXPECT_EQ(tool->group, "arm");
  EXPECT_TRUE(near(tool->tip.translation.z, 0.1));
  EXPECT_TRUE(near(tool->tip.translation.x, 0));
  EXPECT_TRUE(near(tool->tip.rotation(0, 0), 1));
}

TEST_F(GoodScene, AllowedCollisionsAreReadFromTheNamedFile) {
  const RobotInstance& iiwa = scene().robots[0];
  const RobotModel& m = *iiwa.model;
  const auto& entries = iiwa.allowed.entries;
  ASSERT_EQ(entries.size(), 3U);
  for (const auto& e : entries) EXPECT_LT(e.first, e.second);
  const int world = *m.findLink("world"), l0 = *m.findLink("iiwa_link_0"),
            l1 = *m.findLink("iiwa_link_1"), l2 = *m.findLink("iiwa_link_2"),
            l7 = *m.findLink("iiwa_link_7");
  EXPECT_TRUE(iiwa.allowed.allowed(l1, l0));
  EXPECT_TRUE(iiwa.allowed.allowed(l2, l1));
  EXPECT_TRUE(iiwa.allowed.allowed(world, l7));
  EXPECT_FALSE(iiwa.allowed.allowed(l0, l2));
  for (const auto& e : entries) {
    if (e.first == std::min(world, l7) && e.second == std::max(world, l7))
      EXPECT_EQ(e.reason, "user");
    else
      EXPECT_EQ(e.reason, "adjacent");
  }
}

TEST_F(GoodScene, ArticulatedDoor) {
  const RobotInstance& door = scene().robots[1];
  EXPECT_TRUE(door.articulated);
  EXPECT_FALSE(door.mobile);
  ASSERT_NE(door.model, nullptr);
  ASSERT_EQ(door.initial.size(), 1U);
  EXPECT_EQ(door.initial[0], 0.3);
  EXPECT_TRUE(near(door.basePose.translation.x, 2));
  EXPECT_TRUE(near(door.basePose.translation.y, 0));
  EXPECT_TRUE(door.groups.empty());
  EXPECT_TRUE(door.allowed.entries.empty());
}

TEST_F(GoodScene, ObjectsFromAUrdfAndPrimitives) {
  const SceneObject& table = scene().objects[0];
  ASSERT_NE(table.model, nullptr);
  EXPECT_EQ(table.model->dof(), 0U);
  EXPECT_FALSE(table.movable);
  EXPECT_TRUE(near(table.pose.translation.x, 1));
  EXPECT_TRUE(near(table.pose.translation.y, 1));
  ASSERT_EQ(table.geometry.size(), 1U);  // table.urdf has one collision box
  const Box* top = std::get_if<Box>(&table.geometry[0].shape);
  ASSERT_NE(top, nullptr);
  EXPECT_EQ(top->size, (Vec3{1.5, 1, 0.05}));
  EXPECT_TRUE(near(table.geometry[0].origin.translation.z, 0.6));

  const SceneObject& b1 = scene().objects[1];
  EXPECT_TRUE(b1.movable);
  ASSERT_EQ(b1.geometry.size(), 1U);
  EXPECT_EQ(std::get<Box>(b1.geometry[0].shape).size, (Vec3{0.02, 1.0, 0.6}));
  EXPECT_TRUE(near(b1.pose.translation.x, 0.3));
  EXPECT_TRUE(near(b1.pose.translation.y, 0.4));
  EXPECT_TRUE(near(b1.pose.translation.z, 0.5));
  // quat [0, 0, 0, 2] is normalised to a half turn about z.
  EXPECT_TRUE(near(b1.pose.rotation(0, 0), -1));
  EXPECT_TRUE(near(b1.pose.rotation(1, 1), -1));
  EXPECT_TRUE(near(b1.pose.rotation(2, 2), 1));
  EXPECT_TRUE(near(b1.pose.rotation(0, 1), 0));
  EXPECT_EQ(b1.model, nullptr);

  const SceneObject& jar = scene().objects[2];
  ASSERT_EQ(jar.geometry.size(), 1U);
  const MeshShape* mesh = std::get_if<MeshShape>(&jar.geometry[0].shape);
  ASSERT_NE(mesh, nullptr);
  ASSERT_NE(mesh->mesh, nullptr);
  EXPECT_EQ(mesh->scale, (Vec3{2, 3, 4}));
  EXPECT_EQ(mesh->mesh->triangles.size(), 4U);
  double maxCoord = 0;
  for (const Vec3& v : mesh->mesh->vertices) maxCoord = std::max({maxCoord, v.x, v.y, v.z});
  EXPECT_TRUE(near(maxCoord, 1));  // the file's own units; the scale is kept separately
  EXPECT_EQ(mesh->mesh->sourcePath, normal(kScenes / "meshes" / "tetra.stl"));
  EXPECT_TRUE(jar.movable);

  const Cylinder* peg = std::get_if<Cylinder>(&scene().objects[3].geometry[0].shape);
  ASSERT_NE(peg, nullptr);
  EXPECT_EQ(peg->radius, 0.03);
  EXPECT_EQ(peg->length, 0.1);
  const Sphere* ball = std::get_if<Sphere>(&scene().objects[4].geometry[0].shape);
  ASSERT_NE(ball, nullptr);
  EXPECT_EQ(ball->radius, 0.05);
}

TEST_F(GoodScene, LocationsAndRegions) {
  ASSERT_EQ(scene().locations.size(), 2U);
  const NamedPose* home = scene().findLocation("home");
  ASSERT_NE(home, nullptr);
  EXPECT_TRUE(near(home->pose.rotation(1, 0), std::sin(1.57)));
  EXPECT_TRUE(near(home->pose.rotation(0, 0), std::cos(1.57)));
  const NamedPose* front = scene().findLocation("door_front");
  ASSERT_NE(front, nullptr);
  EXPECT_EQ(front->pose.translation, (Vec3{2, -1, 0}));
  EXPECT_TRUE(near(front->pose.rotation(0, 0), 1));

  ASSERT_EQ(scene().regions.size(), 2U);
  const Region* room = scene().findRegion("room_a");
  ASSERT_NE(room, nullptr);
  EXPECT_EQ(room->min, (Vec3{-3, -2, 0}));
  EXPECT_EQ(room->max, (Vec3{0, 2, 2}));
  EXPECT_TRUE(room->contains({-1, 0, 1}));
  EXPECT_FALSE(room->contains({1, 0, 1}));
  const Region* shelf = scene().findRegion("shelf");
  ASSERT_NE(shelf, nullptr);  // min == max on z is allowed (a flat region)
  EXPECT_EQ(shelf->min.z, shelf->max.z);
}

TEST_F(GoodScene, MapIsLoadedAndFlipped) {
  ASSERT_TRUE(scene().map.has_value());
  const OccupancyGrid& g = *scene().map;
  EXPECT_EQ(g.width, 4);
  EXPECT_EQ(g.height, 3);
  EXPECT_EQ(g.resolution, 0.5);
  EXPECT_EQ(g.originX, -1.0);
  EXPECT_EQ(g.originY, 2.0);
  EXPECT_EQ(g.sourcePath, normal(kMaps / "tiny.pgm"));
  EXPECT_TRUE(g.at(0, 2));  // the top-left pixel (0) is in the top row
  EXPECT_FALSE(g.at(0, 1));
  EXPECT_TRUE(g.at(0, 0));
}

// --- footprints --------------------------------------------------------------

SceneLoadResult loadInline(const std::string& yaml, const fs::path& base, MeshCache& meshes) {
  return loadSceneFromString(yaml, "inline.yaml", base.string(), meshes);
}

std::string spotScene(const std::string& arm) {
  return "robots:\n"
         "  - name: spot\n"
         "    urdf: spot_arm/spot_arm.urdf\n"
         "    mobile: true\n"
         "    base: {xyz: [0, 0, 0.52]}\n"
         "    initial: {fl_hy: 0.8, fl_kn: -1.6, fr_hy: 0.8, fr_kn: -1.6,\n"
         "              hl_hy: 0.8, hl_kn: -1.6, hr_hy: 0.8, hr_kn: -1.6" +
         arm +
         "}\n"
         "    groups:\n"
         "      base: {base: true}\n"
         "      arm: {joints: [arm_sh0, arm_sh1, arm_el0, arm_el1, arm_wr0, arm_wr1]}\n"
         "    end_effectors:\n"
         "      hand: {link: arm_link_wr1, group: arm, tip: {xyz: [0.2, 0, 0], rpy: [0, 0, 0]}}\n";
}

TEST(Footprint, SpotArmAsAMobileBase) {
  MeshCache meshes;
  // All arm joints at 0: the arm points straight ahead from the shoulder
  // (x = 0.292): 0.34 + 0.40 m of links plus the wrist and gripper.
  const auto out = loadInline(spotScene(""), kModels, meshes);
  ASSERT_NE(out.scene, nullptr) << out.diagnostics.formatAll();
  const RobotInstance& spot = out.scene->robots[0];
  EXPECT_TRUE(spot.mobile);
  std::cout << "spot_arm footprint radius, arm out: " << spot.footprintRadius << " m\n";
  EXPECT_GT(spot.footprintRadius, 1.1);
  EXPECT_LT(spot.footprintRadius, 1.4);
  const JointGroup* base = spot.findGroup("base");
  ASSERT_NE(base, nullptr);
  EXPECT_TRUE(base->base);
  EXPECT_TRUE(base->variables.empty());
  EXPECT_EQ(spot.findGroup("arm")->variables.size(), 6U);
  EXPECT_EQ(spot.findEndEffector("hand")->link, *spot.model->findLink("arm_link_wr1"));
  EXPECT_TRUE(near(spot.findEndEffector("hand")->tip.translation.x, 0.2));

  // Stowed (shoulder back, elbow folded): the arm lies over the body, and
  // the body (about 1.1 m long) decides the radius.
  const auto stowed = loadInline(spotScene(", arm_sh1: -3.1, arm_el0: 3.1"), kModels, meshes);
  ASSERT_NE(stowed.scene, nullptr) << stowed.diagnostics.formatAll();
  const double r = stowed.scene->robots[0].footprintRadius;
  std::cout << "spot_arm footprint radius, arm stowed: " << r << " m\n";
  EXPECT_GT(r, 0.4);
  EXPECT_LT(r, 0.8);
  EXPECT_LT(r, spot.footprintRadius);
}

TEST(Footprint, OneBoxIsExact) {
  MeshCache meshes;
  for (const char* base : {"{}", "{xyz: [3, 2, 0.1], rpy: [0, 0, 0.7]}"}) {
    const auto r = loadInline(std::string("robots:\n"
                                          "  - name: box\n"
                                          "    urdf: box_robot.urdf\n"
                                          "    mobile: true\n"
                                          "    base: ") +
                                  base + "\n",
                              kScenes, meshes);
    ASSERT_NE(r.scene, nullptr) << r.diagnostics.formatAll();
    // Box 1.0 x 0.6 centred at x = 0.1: the far corners are at (0.6, +-0.3).
    EXPECT_TRUE(near(r.scene->robots[0].footprintRadius, std::sqrt(0.45), 1e-12)) << base;
  }
}

TEST(Footprint, GivenRadiusWinsAndNonMobileRobotsHaveNone) {
  MeshCache meshes;
  auto r = loadInline(
      "robots:\n"
      "  - {name: a, urdf: box_robot.urdf, mobile: true, footprint_radius: 0.9}\n"
      "  - {name: b, urdf: box_robot.urdf}\n",
      kScenes, meshes);
  ASSERT_NE(r.scene, nullptr) << r.diagnostics.formatAll();
  EXPECT_EQ(r.scene->robots[0].footprintRadius, 0.9);
  EXPECT_EQ(r.scene->robots[1].footprintRadius, 0);
  EXPECT_TRUE(r.diagnostics.empty()) << r.diagnostics.formatAll();
}

TEST(Footprint, WarningOnlyForARadiusOfANonMobileRobot) {
  MeshCache meshes;
  auto r = loadInline("robots:\n  - {name: a, urdf: box_robot.urdf, footprint_radius: 0.9}\n",
                      kScenes, meshes);
  ASSERT_NE(r.scene, nullptr) << r.diagnostics.formatAll();  // warnings do not fail a scene
  EXPECT_FALSE(r.diagnostics.hasErrors());
  EXPECT_DIAG(r.diagnostics, "inline.yaml", 2, 37, "only used for mobile robots");
}

TEST(Footprint, SpheresCylindersAndTheInitialConfiguration) {
  TempDir tmp;
  tmp.write("round.urdf", R"(<robot name="round">
  <link name="base">
    <collision><origin xyz="0 0.3 0"/><geometry><sphere radius="0.25"/></geometry></collision>
    <collision><origin xyz="-0.4 0 0"/><geometry><cylinder radius="0.2" length="0.5"/></geometry></collision>
  </link>
</robot>
)");
  tmp.write("arm.urdf", R"(<robot name="arm">
  <link name="base">
    <collision><geometry><box size="0.2 0.2 0.2"/></geometry></collision>
  </link>
  <link name="boom">
    <collision><origin xyz="0.6 0 0"/><geometry><box size="0.8 0.1 0.1"/></geometry></collision>
  </link>
  <joint name="pitch" type="revolute">
    <parent link="base"/><child link="boom"/><axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="1" velocity="1"/>
  </joint>
</robot>
)");
  MeshCache meshes;
  auto r = loadInline(
      "robots:\n"
      "  - {name: round, urdf: round.urdf, mobile: true}\n"
      "  - {name: out, urdf: arm.urdf, mobile: true}\n"
      "  - {name: up, urdf: arm.urdf, mobile: true, initial: {pitch: 1.5707963267948966}}\n",
      tmp.path(), meshes);
  ASSERT_NE(r.scene, nullptr) << r.diagnostics.formatAll();
  // Sphere reaches 0.3 + 0.25; the upright cylinder's rim reaches 0.4 + 0.2.
  EXPECT_TRUE(near(r.scene->robots[0].footprintRadius, 0.6, 1e-12));
  // Boom straight out: its far corners at (1.0, +-0.05).
  EXPECT_TRUE(near(r.scene->robots[1].footprintRadius, std::hypot(1.0, 0.05), 1e-12));
  // Boom pitched up: only the base box's corners (0.1, 0.1) remain.
  EXPECT_TRUE(near(r.scene->robots[2].footprintRadius, std::hypot(0.1, 0.1), 1e-9));
}

// --- inline scenes, sources and files -------------------------------------

TEST(SceneFromString, SourcePathIsTheDisplayPathAndRelativePathsUseTheBaseDirectory) {
  MeshCache meshes;
  auto r = loadSceneFromString("objects:\n  - {name: jar, mesh: {file: meshes/tetra.stl}}\n",
                               "virtual/scene.yaml", kScenes.string(), meshes);
  ASSERT_NE(r.scene, nullptr) << r.diagnostics.formatAll();
  EXPECT_EQ(r.scene->sourcePath, "virtual/scene.yaml");
  EXPECT_EQ(std::get<MeshShape>(r.scene->objects[0].geometry[0].shape).scale, (Vec3{1, 1, 1}));
}

TEST(SceneFromString, AnEmptyMappingIsAnEmptyScene) {
  MeshCache meshes;
  auto r = loadSceneFromString("{}\n", "empty.yaml", ".", meshes);
  ASSERT_NE(r.scene, nullptr) << r.diagnostics.formatAll();
  EXPECT_TRUE(r.scene->robots.empty());
  EXPECT_FALSE(r.scene->map.has_value());
}

TEST(SceneFromString, MalformedYamlIsALocatedErrorNotACrash) {
  MeshCache meshes;
  for (const char* text :
       {"objects: [{name: b1, box: [1, 1, 1]\n", "objects:\n  - {name: b1\n", "a: 'unterminated\n",
        "robots:\n\t- name: x\n", "[[[[[[[[[[\n", "objects: *nowhere\n", "? [a\n"}) {
    auto r = loadSceneFromString(text, "m.yaml", ".", meshes);
    EXPECT_EQ(r.scene, nullptr) << text;
    ASSERT_TRUE(r.diagnostics.hasErrors()) << text;
    const auto& d = r.diagnostics.all()[0];
    EXPECT_EQ(d.file, "m.yaml");
    EXPECT_GT(d.range.begin.line, 0U) << text << "\n" << r.diagnostics.formatAll();
    EXPECT_GT(d.range.begin.col, 0U) << text;
  }
  // An unclosed bracket is noticed where the input ends.
  auto r = loadSceneFromString("objects: [b1, b2\n", "m.yaml", ".", meshes);
  EXPECT_DIAG(r.diagnostics, "m.yaml", 2, 1, "malformed YAML: end of sequence flow not found");
  r = loadSceneFromString("objects:\n  - {name: b1\n", "m.yaml", ".", meshes);
  EXPECT_DIAG(r.diagnostics, "m.yaml", 3, 1, "malformed YAML: end of map flow not found");
}

// yaml-cpp 0.7's LoadAll never returns on these (jbeder/yaml-cpp#1040).
TEST(SceneFromString, AStrayCommaIsAnErrorNotAnEndlessLoop) {
  MeshCache meshes;
  auto r = loadSceneFromString(",\n", "c.yaml", ".", meshes);
  EXPECT_EQ(r.scene, nullptr);
  EXPECT_DIAG(r.diagnostics, "c.yaml", 1, 1, "malformed YAML: unexpected `,`");
  r = loadSceneFromString("objects:\n- {name: a, sphere: 1}\n, b\n", "c.yaml", ".", meshes);
  EXPECT_EQ(r.scene, nullptr);
  EXPECT_DIAG(r.diagnostics, "c.yaml", 3, 1, "malformed YAML");
  r = loadSceneFromString("- a\n,\n", "c.yaml", ".", meshes);
  EXPECT_DIAG(r.diagnostics, "c.yaml", 2, 1, "malformed YAML: unexpected `,`");
  // The same in an allowed-collision file.
  TempDir tmp;
  tmp.write("a.acm.yaml", ",\n");
  r = loadInline(
      "robots:\n  - name: iiwa\n    urdf: " + (kModels / "kuka_iiwa7" / "iiwa7.urdf").string() +
          "\n    allowed_collisions: a.acm.yaml\n",
      tmp.path(), meshes);
  EXPECT_EQ(r.scene, nullptr);
  EXPECT_DIAG(r.diagnostics, (tmp.path() / "a.acm.yaml").string(), 1, 1,
              "malformed YAML: unexpected `,`");
  // A map file is read with YAML::Load, which stops after one document.
  auto m = loadOccupancyMap(tmp.write("m.yaml", ",\n").string());
  EXPECT_FALSE(m.grid.has_value());
  EXPECT_TRUE(m.diagnostics.hasErrors());
}

TEST(SceneFromString, DeepNestingIsAnErrorNotAStackOverflow) {
  MeshCache meshes;
  const std::string deep = "objects: " + std::string(5000, '[') + std::string(5000, ']') + "\n";
  auto r = loadSceneFromString(deep, "deep.yaml", ".", meshes);
  EXPECT_EQ(r.scene, nullptr);
  EXPECT_TRUE(r.diagnostics.hasErrors());
}

TEST(SceneFromString, KeysThatAreNotNames) {
  MeshCache meshes;
  auto r = loadSceneFromString("locations:\n  [a, b]: {}\n", "k.yaml", ".", meshes);
  EXPECT_EQ(r.scene, nullptr);
  EXPECT_DIAG(r.diagnostics, "k.yaml", 2, 3, "must be a name");
}

TEST(SceneFile, MissingFile) {
  MeshCache meshes;
  const std::string path = (kScenes / "no_such_scene.yaml").string();
  auto r = loadScene(path, meshes);
  EXPECT_EQ(r.scene, nullptr);
  ASSERT_EQ(r.diagnostics.errorCount(), 1U);
  EXPECT_EQ(r.diagnostics.all()[0].file, path);
  EXPECT_NE(r.diagnostics.all()[0].message.find("cannot open scene file"), std::string::npos);
}

TEST(SceneFile, UrdfErrorsAreAppendedFromTheRobotLoader) {
  MeshCache meshes;
  auto r = loadScene((kBad / "urdf_errors.yaml").string(), meshes);
  // The loader's own message, located in the URDF (line 3: the unclosed <link>)...
  const auto* xml =
      findDiagnostic(r.diagnostics, (kBad / "broken.urdf").string(), 3, 1, "malformed XML");
  ASSERT_NE(xml, nullptr) << r.diagnostics.formatAll();
  // ...and one error at the scene's `urdf:` key naming the robot.
  EXPECT_DIAG(r.diagnostics, (kBad / "urdf_errors.yaml").string(), 5, 11,
              "robot `broken`: the URDF");
}

TEST(SceneFile, MissingMeshNamesTheResolvedPath) {
  MeshCache meshes;
  auto r = loadScene((kBad / "missing_mesh.yaml").string(), meshes);
  EXPECT_DIAG(r.diagnostics, (kBad / "missing_mesh.yaml").string(), 3, 18,
              "cannot load mesh `" + normal(kScenes / "meshes" / "no_such_mesh.stl") + "`");
}

// --- allowed-collision files -----------------------------------------------

TEST(AllowedCollisionFile, WriteThenLoadRoundTrips) {
  MeshCache meshes;
  auto good = loadScene((kScenes / "good.yaml").string(), meshes);
  ASSERT_NE(good.scene, nullptr) << good.diagnostics.formatAll();
  RobotInstance iiwa = good.scene->robots[0];
  const RobotModel& m = *iiwa.model;
  iiwa.allowed.entries.push_back({*m.findLink("iiwa_link_5"), *m.findLink("iiwa_link_6"), "never"});
  iiwa.allowed.entries.push_back(
      {*m.findLink("iiwa_link_3"), *m.findLink("iiwa_link_4"), "always"});

  TempDir tmp;
  const fs::path acm = tmp.path() / "iiwa.acm.yaml";
  ASSERT_EQ(writeAllowedCollisions(acm.string(), iiwa), "");
  std::ifstream in(acm);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str().rfind("# generated by `tasp scene acm`", 0), 0U) << text.str();
  EXPECT_NE(text.str().find("robot: iiwa"), std::string::npos) << text.str();
  EXPECT_NE(text.str().find("[iiwa_link_5, iiwa_link_6, never]"), std::string::npos) << text.str();

  const fs::path scenePath = tmp.write(
      "scene.yaml",
      "robots:\n  - name: iiwa\n    urdf: " + (kModels / "kuka_iiwa7" / "iiwa7.urdf").string() +
          "\n    allowed_collisions: iiwa.acm.yaml\n");
  auto again = loadScene(scenePath.string(), meshes);
  ASSERT_NE(again.scene, nullptr) << again.diagnostics.formatAll();
  EXPECT_TRUE(again.diagnostics.empty()) << again.diagnostics.formatAll();
  auto key = [](const AllowedCollisions::Entry& e) {
    return std::tuple(e.first, e.second, e.reason);
  };
  std::vector<std::tuple<int, int, std::string>> want, got;
  for (const auto& e : iiwa.allowed.entries) want.push_back(key(e));
  for (const auto& e : again.scene->robots[0].allowed.entries) got.push_back(key(e));
  std::sort(want.begin(), want.end());
  std::sort(got.begin(), got.end());
  EXPECT_EQ(got, want);
  EXPECT_EQ(got.size(), 5U);
}

TEST(AllowedCollisionFile, WriteErrors) {
  RobotInstance none;
  none.name = "ghost";
  EXPECT_NE(writeAllowedCollisions("/tmp/never_written.acm.yaml", none), "");

  MeshCache meshes;
  auto good = loadScene((kScenes / "good.yaml").string(), meshes);
  ASSERT_NE(good.scene, nullptr);
  RobotInstance iiwa = good.scene->robots[0];
  EXPECT_NE(writeAllowedCollisions("/nonexistent_dir/x/iiwa.acm.yaml", iiwa), "");
  RobotInstance badIndex = iiwa;
  badIndex.allowed.entries.push_back({0, 999, "user"});
  EXPECT_NE(writeAllowedCollisions("/tmp/never_written.acm.yaml", badIndex).find("names no link"),
            std::string::npos);
  RobotInstance badReason = iiwa;
  badReason.allowed.entries.push_back({0, 1, "sometimes"});
  EXPECT_NE(writeAllowedCollisions("/tmp/never_written.acm.yaml", badReason).find("reason"),
            std::string::npos);
  EXPECT_FALSE(fs::exists("/tmp/never_written.acm.yaml"));
}

TEST(AllowedCollisionFile, OtherRobotNameIsAWarning) {
  TempDir tmp;
  tmp.write("a.acm.yaml", "robot: someone_else\npairs:\n  - [iiwa_link_0, iiwa_link_1, never]\n");
  MeshCache meshes;
  auto r = loadInline(
      "robots:\n  - name: iiwa\n    urdf: " + (kModels / "kuka_iiwa7" / "iiwa7.urdf").string() +
          "\n    allowed_collisions: a.acm.yaml\n",
      tmp.path(), meshes);
  ASSERT_NE(r.scene, nullptr) << r.diagnostics.formatAll();
  EXPECT_EQ(r.scene->robots[0].allowed.entries.size(), 1U);
  EXPECT_DIAG(r.diagnostics, (tmp.path() / "a.acm.yaml").string(), 1, 8,
              "this file is for robot `someone_else`");
}

TEST(AllowedCollisionFile, NotWrittenYetIsAWarningAndTheSceneLoads) {
  TempDir tmp;
  MeshCache meshes;
  auto r = loadInline(
      "robots:\n  - name: iiwa\n    urdf: " + (kModels / "kuka_iiwa7" / "iiwa7.urdf").string() +
          "\n    allowed_collisions: later.acm.yaml\n",
      tmp.path(), meshes);
  ASSERT_NE(r.scene, nullptr) << r.diagnostics.formatAll();
  EXPECT_TRUE(r.scene->robots[0].allowed.entries.empty());
  EXPECT_EQ(r.scene->robots[0].allowedCollisionsPath, (tmp.path() / "later.acm.yaml").string());
  EXPECT_DIAG(r.diagnostics, "inline.yaml", 4, 25, "does not exist yet");
}

// --- ROS maps ------------------------------------------------------------------

// Rows top to bottom as the image shows them ('1' = occupied).
std::vector<std::string> picture(const OccupancyGrid& g) {
  std::vector<std::string> rows;
  for (int y = g.height - 1; y >= 0; --y) {
    std::string row;
    for (int x = 0; x < g.width; ++x) row += g.at(x, y) ? '1' : '0';
    rows.push_back(row);
  }
  return rows;
}

using Rows = std::vector<std::string>;

TEST(OccupancyMap, PlainPgmIsFlippedAndThresholded) {
  auto r = loadOccupancyMap((kMaps / "tiny.yaml").string());
  ASSERT_TRUE(r.grid.has_value()) << r.diagnostics.formatAll();
  EXPECT_TRUE(r.diagnostics.empty());
  const OccupancyGrid& g = *r.grid;
  EXPECT_EQ(g.width, 4);
  EXPECT_EQ(g.height, 3);
  EXPECT_EQ(g.occupied.size(), 12U);
  // Image (top row first): 0 255 205 206 / 255 255 255 0 / 10 240 128 100.
  // occ = (255 - p) / 255: 205 -> 0.19608 is not below free_thresh 0.196
  // (unknown, so occupied), 206 -> 0.19216 is free; 128 is unknown.
  EXPECT_EQ(picture(g), (Rows{"1010", "0001", "1011"}));
  // Row 0 of the grid is the image's bottom row.
  EXPECT_TRUE(g.at(0, 0));   // 10
  EXPECT_FALSE(g.at(1, 0));  // 240
  EXPECT_TRUE(g.at(3, 1));   // 0
  EXPECT_TRUE(g.at(0, 2));   // 0, top-left of the image
  EXPECT_FALSE(g.at(3, 2));  // 206
  EXPECT_EQ(g.resolution, 0.5);
  EXPECT_EQ(g.originX, -1.0);
  EXPECT_EQ(g.originY, 2.0);
  EXPECT_EQ(g.sourcePath, normal(kMaps / "tiny.pgm"));
}

TEST(OccupancyMap, NegateAndFreeThreshold) {
  auto neg = loadOccupancyMap((kMaps / "tiny_negate.yaml").string());
  ASSERT_TRUE(neg.grid.has_value()) << neg.diagnostics.formatAll();
  // occ = p / 255: 0 and 10 are free, 128 and 100 unknown (occupied).
  EXPECT_EQ(picture(*neg.grid), (Rows{"0111", "1110", "0111"}));

  auto free05 = loadOccupancyMap((kMaps / "tiny_free05.yaml").string());
  ASSERT_TRUE(free05.grid.has_value()) << free05.diagnostics.formatAll();
  // free_thresh 0.5: 205, 206 and 128 (0.498) become free; 100 (0.608) stays unknown.
  EXPECT_EQ(picture(*free05.grid), (Rows{"1000", "0001", "1001"}));
  EXPECT_EQ(free05.grid->resolution, 0.1);
}

TEST(OccupancyMap, SmallMaxvalIsScaled) {
  auto r = loadOccupancyMap((kMaps / "maxval15.yaml").string());
  ASSERT_TRUE(r.grid.has_value()) << r.diagnostics.formatAll();
  // maxval 15: 0 occupied, 15 free, 7 (occ 0.53) unknown, 13 (occ 0.13) free.
  EXPECT_EQ(picture(*r.grid), (Rows{"10", "10"}));
}

const std::string kMapYaml = "image: map.pgm\nresolution: 0.25\norigin: [1.5, -2.5, 0]\n";

TEST(OccupancyMap, BinaryPgm) {
  TempDir tmp;
  // The first pixel is byte 10 ('\n'): exactly one whitespace byte ends the header.
  const std::string pixels{'\x0a', '\xff', '\x64', '\xfa', '\x00', '\xcd'};
  tmp.write("map.pgm", "P5\n# written by scene_file_test\n3 2\n255\n" + pixels);
  const fs::path yaml = tmp.write("map.yaml", kMapYaml);
  auto r = loadOccupancyMap(yaml.string());
  ASSERT_TRUE(r.grid.has_value()) << r.diagnostics.formatAll();
  // Top row 10 255 100, bottom row 250 0 205.
  EXPECT_EQ(picture(*r.grid), (Rows{"101", "011"}));
  EXPECT_EQ(r.grid->originX, 1.5);
  EXPECT_EQ(r.grid->originY, -2.5);
  EXPECT_EQ(r.grid->resolution, 0.25);
  EXPECT_EQ(r.grid->sourcePath, normal(tmp.path() / "map.pgm"));
}

TEST(OccupancyMap, BinaryPgmErrors) {
  TempDir tmp;
  const fs::path yaml = tmp.write("map.yaml", kMapYaml);
  const std::string pgm = normal(tmp.path() / "map.pgm");

  tmp.write("map.pgm", std::string("P5\n3 2\n255\n") + "abcd");
  auto r = loadOccupancyMap(yaml.string());
  EXPECT_FALSE(r.grid.has_value());
  EXPECT_DIAG(r.diagnostics, pgm, 0, 0,
              "truncated PGM: 3 x 2 pixels need 6 bytes of pixel data, the file has 4");

  tmp.write("map.pgm", "P5\n3 2\n65535\n" + std::string(12, '\0'));
  r = loadOccupancyMap(yaml.string());
  EXPECT_FALSE(r.grid.has_value());
  EXPECT_DIAG(r.diagnostics, pgm, 3, 1, "maxval 65535 is not supported");

  tmp.write("map.pgm", "P5\n3 2\n0\n" + std::string(6, '\0'));
  r = loadOccupancyMap(yaml.string());
  EXPECT_DIAG(r.diagnostics, pgm, 3, 1, "maxval 0 is not supported");

  tmp.write("map.pgm", "P5\n3 2\n15\n" + std::string(6, '\x10'));
  r = loadOccupancyMap(yaml.string());
  EXPECT_DIAG(r.diagnostics, pgm, 0, 0, "pixel value 16 exceeds maxval 15");

  tmp.write("map.pgm", "P5\n0 2\n255\n");
  r = loadOccupancyMap(yaml.string());
  EXPECT_DIAG(r.diagnostics, pgm, 1, 1, "it must not be empty");

  tmp.write("map.pgm", "P5\n3 99999999999999999999\n255\n");
  r = loadOccupancyMap(yaml.string());
  EXPECT_DIAG(r.diagnostics, pgm, 1, 1, "the limit is 20000 x 20000");

  tmp.write("map.pgm", "P5\n3");
  r = loadOccupancyMap(yaml.string());
  EXPECT_DIAG(r.diagnostics, pgm, 2, 2, "truncated PGM: the header ends before the height");

  tmp.write("map.pgm", "P5\n3 x\n");
  r = loadOccupancyMap(yaml.string());
  EXPECT_DIAG(r.diagnostics, pgm, 2, 3, "expected the height");

  tmp.write("map.pgm", "");
  r = loadOccupancyMap(yaml.string());
  EXPECT_DIAG(r.diagnostics, pgm, 1, 1, "not a PGM image");
}

TEST(OccupancyMap, PlainPgmErrors) {
  TempDir tmp;
  const fs::path yaml = tmp.write("map.yaml", kMapYaml);
  const std::string pgm = normal(tmp.path() / "map.pgm");

  tmp.write("map.pgm", "P2\n2 1\n255\n0 300\n");
  auto r = loadOccupancyMap(yaml.string());
  EXPECT_FALSE(r.grid.has_value());
  EXPECT_DIAG(r.diagnostics, pgm, 4, 3, "pixel value exceeds maxval 255");

  tmp.write("map.pgm", "P2\n2 1\n255\n0 x1\n");
  r = loadOccupancyMap(yaml.string());
  EXPECT_DIAG(r.diagnostics, pgm, 4, 3, "expected a pixel value");
}

TEST(OccupancyMap, FileErrors) {
  auto r = loadOccupancyMap((kMaps / "truncated.yaml").string());
  EXPECT_FALSE(r.grid.has_value());
  EXPECT_DIAG(r.diagnostics, (kMaps / "truncated.pgm").string(), 6, 1,
              "truncated PGM: 4 x 3 pixels need 12 values, the file has 6");

  r = loadOccupancyMap((kMaps / "bad_magic.yaml").string());
  EXPECT_FALSE(r.grid.has_value());
  EXPECT_DIAG(r.diagnostics, (kMaps / "bad_magic.pgm").string(), 1, 1,
              "not a PGM image: it starts with `P6`");

  r = loadOccupancyMap((kMaps / "over_limit.yaml").string());
  EXPECT_FALSE(r.grid.has_value());
  EXPECT_DIAG(r.diagnostics, (kMaps / "over_limit.pgm").string(), 1, 1,
              "the image is 30000 x 10 pixels; the limit is 20000 x 20000");

  r = loadOccupancyMap((kMaps / "rotated.yaml").string());
  EXPECT_FALSE(r.grid.has_value());
  EXPECT_DIAG(r.diagnostics, (kMaps / "rotated.yaml").string(), 3, 20,
              "rotated maps are not supported");

  r = loadOccupancyMap((kMaps / "missing_image.yaml").string());
  EXPECT_FALSE(r.grid.has_value());
  EXPECT_DIAG(r.diagnostics, (kMaps / "missing_image.yaml").string(), 1, 8,
              "cannot open the map image `" + normal(kMaps / "no_such_image.pgm") + "`");

  r = loadOccupancyMap((kMaps / "no_such_map.yaml").string());
  EXPECT_FALSE(r.grid.has_value());
  EXPECT_DIAG(r.diagnostics, (kMaps / "no_such_map.yaml").string(), 0, 0, "cannot open map file");
}

TEST(OccupancyMap, YamlErrorsAreAllReported) {
  const std::string yaml = (kMaps / "bad_keys.yaml").string();
  auto r = loadOccupancyMap(yaml);
  EXPECT_FALSE(r.grid.has_value());
  EXPECT_EQ(r.diagnostics.errorCount(), 6U) << r.diagnostics.formatAll();
  EXPECT_DIAG(r.diagnostics, yaml, 2, 13, "`resolution` must be positive, got -0.05");
  EXPECT_DIAG(r.diagnostics, yaml, 3, 9, "`origin` must be a list of 3 numbers [x, y, yaw]");
  EXPECT_DIAG(r.diagnostics, yaml, 4, 9, "`negate` must be 0 or 1");
  EXPECT_DIAG(r.diagnostics, yaml, 5, 7, "`mode` `scale` is not supported; only `trinary` is");
  EXPECT_DIAG(r.diagnostics, yaml, 6, 18, "`occupied_thresh` must be between 0 and 1");
  EXPECT_DIAG(r.diagnostics, yaml, 7, 1, "unknown key `colour` in map file; allowed keys: image");
}

TEST(OccupancyMap, MissingKeysAndMalformedYaml) {
  TempDir tmp;
  auto r = loadOccupancyMap(tmp.write("a.yaml", "negate: 0\n").string());
  EXPECT_EQ(r.diagnostics.errorCount(), 3U) << r.diagnostics.formatAll();
  EXPECT_DIAG(r.diagnostics, (tmp.path() / "a.yaml").string(), 1, 1, "has no `image`");
  EXPECT_DIAG(r.diagnostics, (tmp.path() / "a.yaml").string(), 1, 1, "has no `resolution`");
  EXPECT_DIAG(r.diagnostics, (tmp.path() / "a.yaml").string(), 1, 1, "has no `origin`");

  r = loadOccupancyMap(tmp.write("b.yaml", "image: [x\n").string());
  EXPECT_FALSE(r.grid.has_value());
  EXPECT_DIAG(r.diagnostics, (tmp.path() / "b.yaml").string(), 2, 1, "malformed YAML");

  r = loadOccupancyMap(
      tmp.write("c.yaml", "image: m.pgm\nresolution: .nan\norigin: [0, 0, 0]\nfree_thresh: 0.9\n")
          .string());
  EXPECT_DIAG(r.diagnostics, (tmp.path() / "c.yaml").string(), 2, 13,
              "`resolution` is not a finite number");
  EXPECT_DIAG(r.diagnostics, (tmp.path() / "c.yaml").string(), 4, 14,
              "`free_thresh` 0.9 is above `occupied_thresh` 0.65");
}

}  // namespace

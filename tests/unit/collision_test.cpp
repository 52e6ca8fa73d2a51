// core/collision: known colliding and free configurations of real robots
// against furniture, the names of the colliding pairs, attached objects,
// resolution of motion checks, broadphase against brute force, the
// allowed-collision matrix, and concurrent use from several threads.
#include <gtest/gtest.h>

#include <algorithm>
#include <numbers>
#include <random>
#include <set>
#include <thread>

#include "scene_fixtures.hpp"
#include "tasp/collision/collision.hpp"

using namespace tasp;
using namespace tasp::scene;
using collision::CollisionQuery;
using collision::CollisionWorld;

namespace {

std::set<std::pair<std::string, std::string>> pairs(const collision::CollisionReport& r) {
  std::set<std::pair<std::string, std::string>> s;
  for (const auto& c : r.contacts) s.insert(std::minmax(c.firstName, c.secondName));
  return s;
}

CollisionQuery all() {
  CollisionQuery q;
  q.allContacts = true;
  return q;
}

bool anyPair(const collision::CollisionReport& r, const std::string& aPrefix,
             const std::string& b) {
  for (const auto& c : r.contacts) {
    if (c.firstName.rfind(aPrefix, 0) == 0 && c.secondName == b) return true;
    if (c.secondName.rfind(aPrefix, 0) == 0 && c.firstName == b) return true;
  }
  return false;
}

// Dual iiwa 7 with BarrettHands at the origin, the Bullet table in front.
std::shared_ptr<Scene> dualIiwaAtTable() {
  auto s = std::make_shared<Scene>();
  s->robots.push_back(test::robot("dual", "kuka_iiwa7/dual_iiwa7_bhand.urdf"));
  s->objects.push_back(test::urdfObject("table", "furniture/bullet_table/table.urdf", {0.9, 0, 0}));
  return s;
}

void setJoint(SceneState& st, int robot, const std::string& name, double v) {
  const auto var = st.scene().robots[static_cast<std::size_t>(robot)].model->findVariable(name);
  ASSERT_TRUE(var) << name;
  st.setVariable(robot, *var, v);
}

}  // namespace

TEST(Collision, DualIiwaFreeAboveTableAndCollidingWhenReachingIntoIt) {
  auto scene = dualIiwaAtTable();
  CollisionWorld world(scene);
  SceneState st(scene);
  auto free = world.check(st, all());
  EXPECT_FALSE(free.collision) << free.describe();

  // Left shoulder forward by 1.3 rad: the forearm and hand dip into the table top.
  setJoint(st, 0, "left_iiwa_joint_2", 1.3);
  auto hit = world.check(st, all());
  ASSERT_TRUE(hit.collision);
  EXPECT_TRUE(anyPair(hit, "dual/left_", "table")) << hit.describe();
  for (const auto& c : hit.contacts) {
    EXPECT_EQ(c.firstName.rfind("dual/left_", 0), 0u) << hit.describe();  // the right arm is clear
    EXPECT_EQ(c.secondName, "table");
  }
  // The same motion of the right arm collides on the right side only.
  setJoint(st, 0, "left_iiwa_joint_2", 0);
  setJoint(st, 0, "right_iiwa_joint_2", 1.3);
  auto right = world.check(st, all());
  EXPECT_TRUE(anyPair(right, "dual/right_", "table")) << right.describe();
  EXPECT_FALSE(anyPair(right, "dual/left_", "table"));
}

TEST(Collision, ArmsCollideWithEachOther) {
  auto scene = dualIiwaAtTable();
  CollisionWorld world(scene);
  SceneState st(scene);
  // Arms 0.8 m apart; both turned 90 deg towards each other at the elbow.
  setJoint(st, 0, "left_iiwa_joint_1", std::numbers::pi / 2);
  setJoint(st, 0, "left_iiwa_joint_4", std::numbers::pi / 2);
  setJoint(st, 0, "right_iiwa_joint_1", -std::numbers::pi / 2);
  setJoint(st, 0, "right_iiwa_joint_4", std::numbers::pi / 2);
  auto r = world.check(st, all());
  ASSERT_TRUE(r.collision);
  bool leftVsRight = false;
  for (const auto& c : r.contacts)
    leftVsRight |= (c.firstName.find("/left_") != std::string::npos &&
                    c.secondName.find("/right_") != std::string::npos) ||
                   (c.firstName.find("/right_") != std::string::npos &&
                    c.secondName.find("/left_") != std::string::npos);
  EXPECT_TRUE(leftVsRight) << r.describe();
  // Both arms are one robot (one URDF), so this is self-collision: turned
  // off, nothing is left (the table is out of reach).
  CollisionQuery noSelf = all();
  noSelf.selfCollision = false;
  EXPECT_FALSE(world.check(st, noSelf).collision);
}

TEST(Collision, PandaDefaultPoseSelfContactsAreTheKnownPairs) {
  // projects/models/README.md: at all-zero joints the Panda shows link5-link7,
  // hand-link5 and the two closed fingers touching.
  auto s = std::make_shared<Scene>();
  s->robots.push_back(test::robot("panda", "franka_panda/panda.urdf"));
  CollisionWorld world(s);
  SceneState st(s);
  const auto got = pairs(world.check(st, all()));
  const std::set<std::pair<std::string, std::string>> expected{
      std::minmax(std::string("panda/panda_link5"), std::string("panda/panda_link7")),
      std::minmax(std::string("panda/panda_hand"), std::string("panda/panda_link5")),
      std::minmax(std::string("panda/panda_leftfinger"), std::string("panda/panda_rightfinger"))};
  EXPECT_EQ(got, expected);
}

TEST(Collision, AllowedCollisionMatrixRemovesDefaultContacts) {
  auto s = std::make_shared<Scene>();
  s->robots.push_back(test::robot("panda", "franka_panda/panda.urdf"));
  collision::AcmOptions opt;
  opt.samples = 300;
  const AllowedCollisions acm = collision::computeAllowedCollisions(*s, 0, opt);
  const auto& model = *s->robots[0].model;
  auto reason = [&](const char* a, const char* b) {
    int ia = *model.findLink(a), ib = *model.findLink(b);
    if (ia > ib) std::swap(ia, ib);
    for (const auto& e : acm.entries)
      if (e.first == ia && e.second == ib) return e.reason;
    return std::string("(checked)");
  };
  EXPECT_EQ(reason("panda_link0", "panda_link1"), "adjacent");
  EXPECT_EQ(reason("panda_link5", "panda_link7"), "default");
  EXPECT_EQ(reason("panda_leftfinger", "panda_rightfinger"), "default");
  EXPECT_EQ(reason("panda_link0", "panda_link7"), "(checked)") << "the hand can reach the base";
  s->robots[0].allowed = acm;
  CollisionWorld world(s);
  EXPECT_FALSE(world.check(SceneState(s), all()).collision);
  // Deterministic for a seed.
  EXPECT_EQ(collision::computeAllowedCollisions(*s, 0, opt).entries.size(), acm.entries.size());
}

TEST(Collision, AttachedObjectCollidesWhenCarriedIntoTheTable) {
  auto scene = std::make_shared<Scene>();
  scene->robots.push_back(test::robot("dual", "kuka_iiwa7/dual_iiwa7_bhand.urdf"));
  // A low table (a box top) under the left arm's reach, and a 40 cm bar.
  scene->objects.push_back(test::box("table", {0.8, 0.8, 0.05}, {1.1, 0.4, -1.0}));
  scene->objects.push_back(test::box("bar", {0.04, 0.04, 0.4}, {0, 0, 0}, true));
  const int table = 0, bar = 1;
  CollisionWorld world(scene);
  SceneState st(scene);
  // Arm straight out along +x, then the wrist turned so the flange (and the
  // bar held along its z axis) points straight down.
  setJoint(st, 0, "left_iiwa_joint_2", std::numbers::pi / 2);
  const int ee = *scene->robots[0].model->findLink("left_iiwa_link_ee");
  bool down = false;
  for (double q6 : {std::numbers::pi / 2, -std::numbers::pi / 2}) {
    setJoint(st, 0, "left_iiwa_joint_6", q6);
    down = (st.linkPose(0, ee).rotation * Vec3{0, 0, 1}).z < -0.99;
    if (down) break;
  }
  ASSERT_TRUE(down);
  const Transform flange = st.linkPose(0, ee);
  st.setObjectPose(bar, flange * Transform::fromTranslation({0, 0, 0.25}));
  st.attach(bar, 0, ee);
  auto held = world.check(st, all());
  EXPECT_FALSE(held.collision) << "held, above the table: " << held.describe();
  // Raise the table until something touches: the bar's tip comes first.
  const double tip = st.objectPose(bar).translation.z - 0.2;
  collision::CollisionReport r;
  double z = -1.0;
  while (z < 0.5 && !(r = world.check(st, all())).collision) {
    z += 0.01;
    st.setObjectPose(table, Transform::fromTranslation({1.1, 0.4, z}));
  }
  ASSERT_TRUE(r.collision);
  EXPECT_EQ(pairs(r), (std::set<std::pair<std::string, std::string>>{{"bar", "table"}}))
      << r.describe();
  EXPECT_NEAR(z + 0.025, tip, 0.011);  // the table top met the tip
  // The bar moves with the hand: the same table is clear once the arm is up.
  setJoint(st, 0, "left_iiwa_joint_2", 0.3);
  EXPECT_FALSE(world.check(st, all()).collision);
  // Without the bar the arm is free at the contact pose.
  setJoint(st, 0, "left_iiwa_joint_2", std::numbers::pi / 2);
  CollisionQuery noBar = all();
  noBar.ignoredObjects = {bar};
  EXPECT_FALSE(world.check(st, noBar).collision);
}

TEST(Collision, SpotAgainstAClosedAndAnOpenDoor) {
  auto s = std::make_shared<Scene>();
  // Spot standing across the doorway line, facing +y, body centre 0.45 m
  // along the door (door panel: x in [0, 0.9] at y = 0 when closed).
  s->robots.push_back(
      test::robot("spot", "spot_arm/spot_arm.urdf", Transform::planar(0.45, 0, 1.5708, 0.6)));
  s->robots[0].mobile = true;
  RobotInstance door = test::robot("d1", "furniture/bullet_door/door.urdf");
  door.articulated = true;
  s->robots.push_back(door);
  CollisionWorld world(s);
  SceneState st(s);
  auto closed = world.check(st, all());
  EXPECT_TRUE(anyPair(closed, "spot/body", "d1/childA")) << closed.describe();
  st.setVariable(1, 0, std::numbers::pi / 2);  // swing the panel open about its hinge
  auto open = world.check(st, all());
  for (const auto& c : open.contacts) EXPECT_NE(c.secondName, "d1/childA") << open.describe();
  // Furniture ignored entirely: nothing of the door is reported.
  CollisionQuery noDoor = all();
  noDoor.ignoredRobots = {1};
  st.setVariable(1, 0, 0);
  for (const auto& c : world.check(st, noDoor).contacts)
    EXPECT_EQ(c.secondName.rfind("d1/", 0), std::string::npos);
}

TEST(Collision, PenetrationAndDistanceOnPrimitives) {
  auto s = std::make_shared<Scene>();
  s->robots.push_back(test::slider("s", 0.2, -5, 5));
  s->objects.push_back(test::box("wall", {0.2, 1, 1}, {1, 0, 0}));
  CollisionWorld world(s);
  SceneState st(s);
  auto d = world.distance(st);
  ASSERT_TRUE(d.valid);
  EXPECT_NEAR(d.distance, 0.8, 1e-6);  // faces at 0.1 and 0.9
  EXPECT_EQ(d.closest.secondName, "wall");
  st.setVariable(0, 0, 0.85);  // overlap of 0.05
  CollisionQuery q = all();
  q.computePenetration = true;
  auto r = world.check(st, q);
  ASSERT_EQ(r.contacts.size(), 1u);
  EXPECT_EQ(r.contacts[0].firstName, "s/block");
  EXPECT_EQ(r.contacts[0].secondName, "wall");
  EXPECT_NEAR(r.contacts[0].penetration, 0.05, 1e-6);
}

TEST(Collision, MotionChecksAtTheStatedResolution) {
  auto s = std::make_shared<Scene>();
  s->robots.push_back(test::slider("s", 0.2, -5, 5));
  s->objects.push_back(test::box("thin", {0.02, 1, 1}, {0.55, 0, 0}));
  CollisionWorld world(s);
  SceneState st(s);
  const std::vector<int> vars{0};
  // Steps of 1.0 check x = 0, 1, 2 only and step over the thin wall...
  EXPECT_TRUE(world.checkMotion(st, 0, vars, {{0.0}, {2.0}}, {}, 1.0).valid);
  // ...steps of 0.02 find it between x = 0.44 and 0.66.
  auto r = world.checkMotion(st, 0, vars, {{0.0}, {2.0}}, {}, 0.02);
  ASSERT_FALSE(r.valid);
  EXPECT_EQ(r.segment, 0u);
  EXPECT_NEAR(r.configuration[0], 0.44, 0.021);
  EXPECT_EQ(r.report.contacts.at(0).secondName, "thin");
  // Multi-segment: the failure is reported on the segment that has it.
  auto r2 = world.checkMotion(st, 0, vars, {{-1.0}, {0.0}, {2.0}}, {}, 0.02);
  ASSERT_FALSE(r2.valid);
  EXPECT_EQ(r2.segment, 1u);
}

TEST(Collision, BroadphaseAgreesWithObjectByObjectChecks) {
  auto s = std::make_shared<Scene>();
  s->robots.push_back(test::robot("iiwa", "kuka_iiwa7/iiwa7.urdf"));
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1, 1), h(0, 1.4);
  for (int i = 0; i < 200; ++i)
    s->objects.push_back(
        test::box("o" + std::to_string(i), {0.05, 0.05, 0.05}, {u(rng), u(rng), h(rng)}));
  CollisionWorld world(s);
  SceneState st(s);
  std::size_t colliding = 0;
  for (int trial = 0; trial < 5; ++trial) {
    std::vector<double> q(7);
    for (std::size_t k = 0; k < 7; ++k) {
      const auto& v = s->robots[0].model->variables()[k];
      q[k] = std::uniform_real_distribution<double>(v.lower, v.upper)(rng);
    }
    st.setConfiguration(0, q);
    CollisionQuery q1 = all();
    q1.maxContacts = 1000;
    q1.selfCollision = false;
    std::set<std::string> hitObjects;
    for (const auto& c : world.check(st, q1).contacts) hitObjects.insert(c.secondName);
    for (int i = 0; i < 200; ++i) {
      CollisionQuery only;
      only.selfCollision = false;
      for (int j = 0; j < 200; ++j)
        if (j != i) only.ignoredObjects.push_back(j);
      const bool hit = world.check(st, only).collision;
      EXPECT_EQ(hit, hitObjects.count("o" + std::to_string(i)) == 1) << "object o" << i;
    }
    colliding += hitObjects.size();
  }
  EXPECT_GT(colliding, 0u) << "the test scene should produce some contacts";
}

TEST(Collision, OneWorldFromSeveralThreadsGivesTheSequentialAnswers) {
  auto scene = dualIiwaAtTable();
  CollisionWorld world(scene);
  std::mt19937_64 rng(11);
  const auto& model = *scene->robots[0].model;
  std::vector<SceneState> states;
  for (int i = 0; i < 200; ++i) {
    SceneState st(scene);
    std::vector<double> q(model.dof());
    for (std::size_t k = 0; k < q.size(); ++k)
      q[k] = std::uniform_real_distribution<double>(model.variables()[k].lower,
                                                    model.variables()[k].upper)(rng);
    st.setConfiguration(0, q);
    states.push_back(st);
  }
  std::vector<std::set<std::pair<std::string, std::string>>> expected;
  for (const auto& st : states) expected.push_back(pairs(world.check(st, all())));
  std::size_t colliding = 0;
  for (const auto& e : expected) colliding += e.empty() ? 0 : 1;
  EXPECT_GT(colliding, 10u);
  EXPECT_LT(colliding, states.size());
  std::vector<int> mismatches(4, 0);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      for (int round = 0; round < 3; ++round)
        for (std::size_t i = static_cast<std::size_t>(t); i < states.size(); i += 2)
          if (pairs(world.check(states[i], all())) != expected[i])
            ++mismatches[static_cast<std::size_t>(t)];
    });
  for (auto& th : threads) th.join();
  for (int m : mismatches) EXPECT_EQ(m, 0);
}

// A query that says which variables move checks only what they move; from a
// start checked in full it gives the full answer, faster.
TEST(Collision, MovingVariablesGiveTheFullAnswerFromACheckedStart) {
  auto scene = dualIiwaAtTable();
  CollisionWorld world(scene);
  SceneState st(scene);
  ASSERT_FALSE(world.check(st, all()).collision);
  const auto& model = *scene->robots[0].model;
  std::vector<int> left;
  for (int j = 1; j <= 7; ++j)
    left.push_back(*model.findVariable("left_iiwa_joint_" + std::to_string(j)));
  collision::CollisionQuery moving = all();
  moving.movingRobot = 0;
  moving.movingVariables = left;
  std::mt19937_64 rng(7);
  int collisions = 0;
  for (int i = 0; i < 300; ++i) {
    SceneState probe = st;
    for (int v : left) {
      const auto& var = model.variables()[static_cast<std::size_t>(v)];
      probe.setVariable(0, v, std::uniform_real_distribution<double>(var.lower, var.upper)(rng));
    }
    const auto full = world.check(probe, all());
    const auto part = world.check(probe, moving);
    ASSERT_EQ(full.collision, part.collision) << full.describe() << " | " << part.describe();
    EXPECT_EQ(pairs(full), pairs(part));
    collisions += full.collision ? 1 : 0;
  }
  EXPECT_GT(collisions, 30);  // the samples exercise both answers
  EXPECT_LT(collisions, 290);
}

// What does not move is not looked at: a query restricted to the left arm
// misses the right arm in the table, so checkMotion checks its first
// waypoint in full before it restricts.
TEST(Collision, MovingVariablesSkipWhatDoesNotMoveButMotionChecksStartInFull) {
  auto scene = dualIiwaAtTable();
  CollisionWorld world(scene);
  SceneState st(scene);
  setJoint(st, 0, "right_iiwa_joint_2", 1.3);  // right arm in the table
  ASSERT_TRUE(world.check(st, all()).collision);
  const auto& model = *scene->robots[0].model;
  const int leftWrist = *model.findVariable("left_iiwa_joint_7");
  collision::CollisionQuery moving = all();
  moving.movingRobot = 0;
  moving.movingVariables = {leftWrist};
  EXPECT_FALSE(world.check(st, moving).collision);
  const auto m = world.checkMotion(st, 0, std::vector<int>{leftWrist}, {{0.0}, {0.5}}, all());
  EXPECT_FALSE(m.valid);
  EXPECT_EQ(m.segment, 0u);
  EXPECT_EQ(m.fraction, 0.0);
}

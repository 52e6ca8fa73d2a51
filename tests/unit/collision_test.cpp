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
#include "tasp/collision/bisection_order.hpp"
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

// ------------------------------------------------------------------------
// Moving furniture, contact bodies, static checks, the downward probe and
// body bounds (the collision semantics of docs/tasp-plan.md).

namespace {

// Furniture built in code: a base box (link 0) with a sliding drawer (link
// 1, prismatic along x, variable 0) that carries a handle (link 2, fixed to
// the drawer), and a flap (link 3) on a second prismatic joint along y
// (variable 1) whose mimic follower (link 4) moves along z with twice its
// value. Each box is 0.2 m; base at the origin, drawer at x = 0.5, handle at
// x = 0.75, flap at x = -0.5, follower at x = -1.
RobotInstance cabinet(const std::string& name) {
  std::vector<Link> links(5);
  const char* names[] = {"base", "drawer", "handle", "flap", "follower"};
  for (std::size_t i = 0; i < links.size(); ++i) {
    links[i].name = names[i];
    links[i].collisions.push_back({Box{{0.2, 0.2, 0.2}}, Transform::identity(), ""});
  }
  auto prismatic = [](const char* n, int parent, int child, Vec3 at, Vec3 axis) {
    Joint j;
    j.name = n;
    j.type = JointType::Prismatic;
    j.parentLink = parent;
    j.childLink = child;
    j.origin = Transform::fromTranslation(at);
    j.axis = axis;
    j.limits = {-2, 2, 1, 1};
    return j;
  };
  std::vector<Joint> joints;
  joints.push_back(prismatic("slide", 0, 1, {0.5, 0, 0}, {1, 0, 0}));
  Joint handle;
  handle.name = "handle_joint";
  handle.type = JointType::Fixed;
  handle.parentLink = 1;
  handle.childLink = 2;
  handle.origin = Transform::fromTranslation({0.25, 0, 0});
  joints.push_back(handle);
  joints.push_back(prismatic("flap_joint", 0, 3, {-0.5, 0, 0}, {0, 1, 0}));
  Joint follower = prismatic("follower_joint", 0, 4, {-1, 0, 0}, {0, 0, 1});
  follower.mimicLeader = 2;  // flap_joint
  follower.mimicMultiplier = 2;
  joints.push_back(follower);
  std::string error;
  RobotInstance r;
  r.name = name;
  r.model = RobotModel::build("cabinet", "", links, joints, error);
  EXPECT_TRUE(r.model) << error;
  r.articulated = true;
  if (r.model) r.initial.assign(r.model->dof(), 0.0);
  return r;
}

int variableOf(const Scene& s, int robot, const std::string& joint) {
  return *s.robots[static_cast<std::size_t>(robot)].model->findVariable(joint);
}

CollisionQuery movingAll(const Scene& s, int furniture) {
  CollisionQuery q = all();
  CollisionQuery::MovingFurniture m;
  m.robot = furniture;
  for (std::size_t v = 0; v < s.robots[static_cast<std::size_t>(furniture)].model->dof(); ++v)
    m.variables.push_back(static_cast<int>(v));
  q.movingFurniture.push_back(m);
  return q;
}

}  // namespace

TEST(CollisionSemantics, MovingFurnitureLinksAreCheckedAgainstObjectsButNotTheirOwnFurniture) {
  auto s = std::make_shared<Scene>();
  s->robots.push_back(cabinet("c1"));
  // A fixed post where the drawer slides to (x = 1.0 .. 1.2 reached by the
  // drawer's far face at slide = 0.5), and one that overlaps the base.
  s->objects.push_back(test::box("post", {0.2, 0.2, 0.2}, {1.2, 0, 0}));
  s->objects.push_back(test::box("stub", {0.05, 0.05, 0.05}, {-0.07, 0, 0}));
  CollisionWorld world(s);
  SceneState st(s);
  const int slide = variableOf(*s, 0, "slide");
  const int flap = variableOf(*s, 0, "flap_joint");
  // Closed: the handle (x 0.65..0.85) is clear of the post (1.1..1.3).
  EXPECT_FALSE(world.check(st, movingAll(*s, 0)).collision);
  st.setVariable(0, slide, 0.3);  // handle 0.95..1.15: into the post
  // A plain query checks robots only: furniture against objects is the
  // environment against itself.
  EXPECT_FALSE(world.check(st, all()).collision);
  CollisionQuery q = all();
  q.movingFurniture.push_back({0, {slide}});
  const auto r = world.check(st, q);
  EXPECT_EQ(pairs(r), (std::set<std::pair<std::string, std::string>>{
                          std::minmax(std::string("c1/handle"), std::string("post"))}))
      << r.describe();
  // The roles of a plain query are cached: the one after it is plain again.
  EXPECT_FALSE(world.check(st, all()).collision);
  EXPECT_TRUE(world.check(st, q).collision);
  // The flap's joint does not move the handle: with only it moving the
  // handle is environment again (and the fixed stub in the base is never a
  // moving pair).
  CollisionQuery flapOnly = all();
  flapOnly.movingFurniture.push_back({0, {flap}});
  EXPECT_FALSE(world.check(st, flapOnly).collision) << world.check(st, flapOnly).describe();
  // The drawer slid half into the base (x 0.05..0.25), clear of the stub:
  // links of one piece of furniture are never a pair.
  st.setVariable(0, slide, -0.35);
  EXPECT_FALSE(world.check(st, movingAll(*s, 0)).collision)
      << world.check(st, movingAll(*s, 0)).describe();
}

TEST(CollisionSemantics, MovingFurnitureIncludesMimicFollowersAndAttachedObjects) {
  auto s = std::make_shared<Scene>();
  s->robots.push_back(cabinet("c1"));
  // A box above the follower (at x = -1, z 0.5): reached when the flap
  // moves by 0.2 (the follower by 0.4 along z).
  s->objects.push_back(test::box("shelf", {0.2, 0.2, 0.2}, {-1, 0, 0.55}));
  // A movable box in the drawer, attached to it, and a fixed wall beside
  // where the drawer slides (y offset so the drawer itself misses it).
  s->objects.push_back(test::box("eraser", {0.1, 0.1, 0.1}, {0.5, 0, 0}, true));
  s->objects.push_back(test::box("wall", {0.2, 0.2, 0.2}, {0.95, 0.18, 0}));
  const int eraser = 1;
  CollisionWorld world(s);
  SceneState st(s);
  const int drawer = *s->robots[0].model->findLink("drawer");
  st.attach(eraser, 0, drawer);
  const int flap = variableOf(*s, 0, "flap_joint");
  const int slide = variableOf(*s, 0, "slide");
  st.setVariable(0, flap, 0.2);
  CollisionQuery q = all();
  q.movingFurniture.push_back({0, {flap}});
  const auto r = world.check(st, q);
  EXPECT_TRUE(r.collision);
  EXPECT_TRUE(anyPair(r, "c1/follower", "shelf")) << r.describe();
  // The flap itself (at y = 0.2) meets nothing.
  EXPECT_FALSE(anyPair(r, "c1/flap", "shelf")) << r.describe();
  // The drawer slid by 0.45: the eraser (0.9..1.0 in x, y -0.05..0.05) is
  // clear of the wall (y 0.08..0.28) but the drawer (y -0.1..0.1) is not.
  st.setVariable(0, flap, 0);
  st.setVariable(0, slide, 0.45);
  CollisionQuery d = all();
  d.movingFurniture.push_back({0, {slide}});
  auto rd = world.check(st, d);
  EXPECT_TRUE(anyPair(rd, "c1/drawer", "wall")) << rd.describe();
  EXPECT_FALSE(anyPair(rd, "eraser", "wall")) << rd.describe();
  // Moved to the wall's y, the eraser in the drawer meets it too.
  st.setVariable(0, slide, 0.45);
  SceneState shifted = st;
  shifted.detach(eraser);
  shifted.setObjectPose(eraser, Transform::fromTranslation({0.95, 0.1, 0}));
  shifted.attach(eraser, 0, drawer);
  rd = world.check(shifted, d);
  bool eraserWall = false;
  for (const auto& c : rd.contacts)
    eraserWall |= std::minmax(c.firstName, c.secondName) ==
                  std::minmax(std::string("eraser"), std::string("wall"));
  EXPECT_TRUE(eraserWall) << rd.describe();
}

TEST(CollisionSemantics, MovingFurnitureAgainstARobotIsReportedOnce) {
  auto s = std::make_shared<Scene>();
  s->robots.push_back(test::slider("s", 0.2, -5, 5));  // block at the origin
  RobotInstance c = cabinet("c1");
  c.basePose = Transform::fromTranslation({-0.5, 1, 0});  // drawer at (0, 1)
  s->robots.push_back(c);
  CollisionWorld world(s);
  SceneState st(s);
  EXPECT_FALSE(world.check(st, movingAll(*s, 1)).collision);
  // The cabinet moved so that its drawer (y 0..0.2) overlaps the block.
  SceneState at = st;
  at.setBasePose(1, Transform::fromTranslation({-0.5, 0.1, 0}));
  const auto plain = world.check(at, all());
  const auto moving = world.check(at, movingAll(*s, 1));
  EXPECT_TRUE(plain.collision);
  EXPECT_EQ(pairs(plain), pairs(moving));
  EXPECT_EQ(moving.contacts.size(), pairs(moving).size()) << moving.describe();
  EXPECT_TRUE(anyPair(moving, "s/block", "c1/drawer")) << moving.describe();
}

TEST(CollisionSemantics, ContactBodiesAreExemptFromTheRobotOnly) {
  auto s = std::make_shared<Scene>();
  s->robots.push_back(test::slider("s", 0.2, -5, 5));
  RobotInstance c = cabinet("c1");
  c.basePose = Transform::fromTranslation({-0.5, 1, 0});  // drawer at (0, 1)
  s->robots.push_back(c);
  // The jar (z -0.2..0) overlaps the block (z -0.1..0.1); the table top is
  // at z -0.25; the crate is beyond the drawer's handle (x 0.15..0.35).
  s->objects.push_back(test::box("jar", {0.2, 0.2, 0.2}, {0.15, 0, -0.1}, true));
  s->objects.push_back(test::box("table", {2, 2, 0.1}, {0, 0, -0.3}));
  s->objects.push_back(test::box("crate", {0.2, 0.2, 0.2}, {0.5, 1, 0}, true));
  const int jar = 0, crate = 2;
  CollisionWorld world(s);
  SceneState st(s);
  // The block touches the jar.
  auto plain = world.check(st, all());
  EXPECT_TRUE(anyPair(plain, "s/block", "jar")) << plain.describe();
  CollisionQuery contact = all();
  contact.contactObjects = {jar};
  EXPECT_FALSE(world.check(st, contact).collision) << world.check(st, contact).describe();
  // A plain query after the contact query (cached roles) still sees it.
  EXPECT_EQ(pairs(world.check(st, all())), pairs(plain));
  // Held and lowered by 0.1 (the block clear of the table, the jar in it),
  // the jar still collides with the table.
  st.attach(jar, 0, 1);
  SceneState low = st;
  low.setBasePose(0, Transform::fromTranslation({0, 0, -0.1}));
  const auto held = world.check(low, contact);
  EXPECT_EQ(pairs(held), (std::set<std::pair<std::string, std::string>>{
                             std::minmax(std::string("jar"), std::string("table")),
                         }))
      << held.describe();
  // Contact furniture: the block against the drawer is exempt, the
  // drawer's handle pushed into the crate is not.
  SceneState door(s);
  door.setBasePose(0, Transform::fromTranslation({0, 0.95, 0}));
  door.setObjectPose(jar, Transform::fromTranslation({5, 5, 5}));
  // Drawer x 0.05..0.25 (on the block), handle 0.3..0.5 (into the crate).
  door.setVariable(1, variableOf(*s, 1, "slide"), 0.15);
  CollisionQuery furniture = movingAll(*s, 1);
  const auto before = world.check(door, furniture);
  EXPECT_TRUE(anyPair(before, "s/block", "c1/drawer")) << before.describe();
  EXPECT_TRUE(anyPair(before, "c1/handle", "crate")) << before.describe();
  furniture.contactRobots = {1};
  const auto r = world.check(door, furniture);
  EXPECT_FALSE(anyPair(r, "s/block", "c1/drawer")) << r.describe();
  EXPECT_TRUE(anyPair(r, "c1/handle", "crate")) << r.describe();
  // The crate as a contact object of the robot does not hide it from the
  // furniture.
  furniture.contactObjects = {crate};
  EXPECT_TRUE(anyPair(world.check(door, furniture), "c1/handle", "crate"));
}

TEST(CollisionSemantics, StaticCheckFindsMovableAndFurnitureOverlapsButNotFixedOnes) {
  auto s = std::make_shared<Scene>();
  s->robots.push_back(cabinet("c1"));
  s->objects.push_back(test::box("wall_a", {1, 0.1, 1}, {3, 0, 0}));
  s->objects.push_back(test::box("wall_b", {0.1, 1, 1}, {3, 0, 0}));           // meets wall_a
  s->objects.push_back(test::box("stub", {0.1, 0.1, 0.1}, {0.05, 0, 0}));      // in the base
  s->objects.push_back(test::box("box", {0.2, 0.2, 0.2}, {3, 0.5, 0}, true));  // in wall_b
  s->objects.push_back(test::box("pin", {0.05, 0.05, 0.05}, {0.75, 0, 0}));    // in the handle
  s->objects.push_back(test::box("free", {0.1, 0.1, 0.1}, {5, 5, 5}, true));
  CollisionWorld world(s);
  SceneState st(s);
  const auto r = world.checkStatic(st);
  EXPECT_EQ(pairs(r), (std::set<std::pair<std::string, std::string>>{
                          std::minmax(std::string("box"), std::string("wall_b")),
                          std::minmax(std::string("c1/handle"), std::string("pin")),
                      }))
      << r.describe();
}

TEST(CollisionSemantics, ProbeDownFindsTheFirstSupportAndItsGap) {
  auto s = std::make_shared<Scene>();
  s->robots.push_back(test::slider("s", 0.2, -5, 5));  // block 0.2 m at the origin
  RobotInstance c = cabinet("c1");
  c.basePose = Transform::fromTranslation({2, 0, 0});                 // base top at z 0.1
  s->objects.push_back(test::box("table", {1, 1, 0.1}, {0, 0, -1}));  // top at -0.95
  s->objects.push_back(test::box("mug", {0.1, 0.1, 0.1}, {0.3, 0, -0.9}, true));
  s->robots.push_back(c);
  CollisionWorld world(s);
  SceneState st(s);
  // Above the table beside the block: 0.0123 m above its top.
  auto hit = world.probeDown(st, {0.3, 0.3, -0.95 + 0.0123}, 1.0);
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->name, "table");
  EXPECT_NEAR(hit->gap, 0.0123, 1e-4);
  // Over the block: the robot's link is not a support; the table below it is.
  hit = world.probeDown(st, {0, 0, 0.5}, 2.0);
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->name, "table");
  EXPECT_NEAR(hit->gap, 1.45, 1e-4);
  // Over the mug (top at -0.85): the mug first, unless it is left out.
  hit = world.probeDown(st, {0.3, 0, -0.8}, 1.0);
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->name, "mug");
  EXPECT_NEAR(hit->gap, 0.05, 1e-4);
  CollisionQuery noMug;
  noMug.ignoredObjects = {1};
  hit = world.probeDown(st, {0.3, 0, -0.8}, 1.0, noMug);
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->name, "table");
  EXPECT_NEAR(hit->gap, 0.15, 1e-4);
  // Furniture links are supports.
  hit = world.probeDown(st, {2, 0, 0.13}, 1.0);
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->name, "c1/base");
  EXPECT_NEAR(hit->gap, 0.03, 1e-4);
  EXPECT_EQ(hit->body.kind, collision::BodyId::Kind::RobotLink);
  // Left out with its robot.
  CollisionQuery noCabinet;
  noCabinet.ignoredRobots = {1};
  EXPECT_FALSE(world.probeDown(st, {2, 0, 0.13}, 1.0, noCabinet));
  // Inside a body: gap 0. Beyond the drop, or nothing below: none.
  hit = world.probeDown(st, {0, 0.3, -0.97}, 1.0);
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->name, "table");
  EXPECT_EQ(hit->gap, 0.0);
  EXPECT_FALSE(world.probeDown(st, {0, 0.3, -0.9}, 0.04));
  EXPECT_FALSE(world.probeDown(st, {9, 9, 0}, 5.0));
  EXPECT_FALSE(world.probeDown(st, {0, 0.3, -0.9}, -1.0));
  // Over the table's edge (x = 0.5): the probe through x = 0.5002 misses.
  EXPECT_TRUE(world.probeDown(st, {0.4998, 0.3, -0.9}, 1.0));
  EXPECT_FALSE(world.probeDown(st, {0.5002, 0.3, -0.9}, 1.0));
}

TEST(CollisionSemantics, BodyBoundsAreTightForRotatedShapesAndMeshes) {
  auto s = std::make_shared<Scene>();
  s->robots.push_back(test::slider("s", 0.2, -5, 5));
  SceneObject cube = test::box("cube", {1, 1, 1}, {0, 0, 0});
  cube.pose.rotation = axisAngle({0, 0, 1}, std::numbers::pi / 4);
  s->objects.push_back(cube);
  // A cylinder of radius 0.1 and length 1 lying along x, at (0, 2, 0).
  SceneObject rod;
  rod.name = "rod";
  rod.geometry.push_back({Cylinder{0.1, 1.0}, Transform::identity(), ""});
  rod.pose = Transform::fromTranslation({0, 2, 0});
  rod.pose.rotation = axisAngle({0, 1, 0}, std::numbers::pi / 2);
  s->objects.push_back(rod);
  // A mesh tetrahedron, scaled by 2 along z.
  auto mesh = std::make_shared<TriangleMesh>();
  mesh->vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  mesh->triangles = {{0, 1, 2}, {0, 1, 3}, {0, 2, 3}, {1, 2, 3}};
  SceneObject tet;
  tet.name = "tet";
  tet.geometry.push_back({MeshShape{mesh, {1, 1, 2}}, Transform::identity(), ""});
  tet.pose = Transform::fromTranslation({5, 0, 0});
  s->objects.push_back(tet);
  CollisionWorld world(s);
  SceneState st(s);
  Vec3 mn, mx;
  world.bodyBounds(st, {collision::BodyId::Kind::Object, 0, -1}, mn, mx);
  EXPECT_NEAR(mx.x, std::sqrt(0.5), 1e-9);
  EXPECT_NEAR(mn.y, -std::sqrt(0.5), 1e-9);
  EXPECT_NEAR(mx.z, 0.5, 1e-9);
  world.bodyBounds(st, {collision::BodyId::Kind::Object, 1, -1}, mn, mx);
  EXPECT_NEAR(mn.x, -0.5, 1e-9);
  EXPECT_NEAR(mx.x, 0.5, 1e-9);
  EXPECT_NEAR(mn.y, 1.9, 1e-9);
  EXPECT_NEAR(mx.z, 0.1, 1e-9);
  world.bodyBounds(st, {collision::BodyId::Kind::Object, 2, -1}, mn, mx);
  EXPECT_NEAR(mn.x, 5, 1e-12);
  EXPECT_NEAR(mx.x, 6, 1e-12);
  EXPECT_NEAR(mx.z, 2, 1e-12);
  // A link: the slider's block moved to x = 1.
  st.setVariable(0, 0, 1.0);
  world.bodyBounds(st, {collision::BodyId::Kind::RobotLink, 0, 1}, mn, mx);
  EXPECT_NEAR(mn.x, 0.9, 1e-12);
  EXPECT_NEAR(mx.x, 1.1, 1e-12);
  // A link without geometry, and no such body: empty.
  world.bodyBounds(st, {collision::BodyId::Kind::RobotLink, 0, 0}, mn, mx);
  EXPECT_GT(mn.x, mx.x);
  world.bodyBounds(st, {collision::BodyId::Kind::Object, 9, -1}, mn, mx);
  EXPECT_GT(mn.x, mx.x);
}

// Motion checks keep the new fields: contact bodies stay exempt from the
// moving robot, furniture made active is checked against it on every step.
TEST(CollisionSemantics, MotionChecksHonourContactBodiesAndMovingFurniture) {
  auto s = std::make_shared<Scene>();
  s->robots.push_back(test::slider("s", 0.2, -5, 5));
  s->objects.push_back(test::box("jar", {0.1, 1, 1}, {1, 0, 0}, true));
  RobotInstance c = cabinet("c1");
  c.basePose = Transform::fromTranslation({-3, 0, 0});  // drawer at x -2.5
  s->robots.push_back(c);
  CollisionWorld world(s);
  SceneState st(s);
  const std::vector<int> vars{0};
  EXPECT_FALSE(world.checkMotion(st, 0, vars, {{0.0}, {2.0}}, all(), 0.02).valid);
  CollisionQuery contact = all();
  contact.contactObjects = {0};
  EXPECT_TRUE(world.checkMotion(st, 0, vars, {{0.0}, {2.0}}, contact, 0.02).valid);
  // The drawer pulled into a fixed post: nothing a plain motion check
  // looks at, but with the drawer moving its handle meets the post from the
  // first state on.
  s->objects.push_back(test::box("post", {0.2, 0.2, 0.2}, {-2.0, 0, 0}));
  CollisionWorld world2(s);
  SceneState pulled(s);
  pulled.setVariable(1, variableOf(*s, 1, "slide"), 0.2);  // handle x -2.15..-1.95
  EXPECT_TRUE(world2.checkMotion(pulled, 0, vars, {{0.0}, {1.0}}, contact, 0.02).valid);
  CollisionQuery drawer = contact;
  drawer.movingFurniture.push_back({1, {variableOf(*s, 1, "slide")}});
  const auto r = world2.checkMotion(pulled, 0, vars, {{0.0}, {1.0}}, drawer, 0.02);
  ASSERT_FALSE(r.valid);
  EXPECT_EQ(r.segment, 0u);
  EXPECT_EQ(r.fraction, 0.0);
  EXPECT_EQ(pairs(r.report), (std::set<std::pair<std::string, std::string>>{
                                 std::minmax(std::string("c1/handle"), std::string("post"))}))
      << r.report.describe();
}

// An object held by links that move is checked against the robot's links
// that do not move: a motion check restricted to one arm still sees the
// tool it holds run into the other arm.
TEST(Collision, HeldObjectAgainstTheRobotsStillLinksInARestrictedMotionCheck) {
  std::vector<Link> links(3);
  links[0].name = "rail";
  links[1].name = "left";
  links[2].name = "right";
  for (int i : {1, 2})
    links[static_cast<std::size_t>(i)].collisions.push_back(
        {Box{{0.2, 0.2, 0.2}}, Transform::identity(), ""});
  auto slide = [](const char* n, int child, double y) {
    Joint j;
    j.name = n;
    j.type = JointType::Prismatic;
    j.parentLink = 0;
    j.childLink = child;
    j.origin = Transform::fromTranslation({0, y, 0});
    j.axis = {1, 0, 0};
    j.limits = {-5, 5, 1, 1};
    return j;
  };
  std::string error;
  RobotInstance twin;
  twin.name = "twin";
  twin.model = RobotModel::build("twin", "", links, {slide("a", 1, 0), slide("b", 2, 1)}, error);
  ASSERT_TRUE(twin.model) << error;
  twin.initial = {0, 0};
  auto s = std::make_shared<Scene>();
  s->robots.push_back(twin);
  // A knife held 0.85 m to the side of the left block: it reaches the right
  // block (y 0.9..1.1) when the left block is level with it.
  s->objects.push_back(test::box("knife", {0.2, 0.2, 0.2}, {-2, 0.85, 0}, true));
  CollisionWorld world(s);
  SceneState st(s);
  const int a = *twin.model->findVariable("a");
  st.setVariable(0, a, -2);
  st.attach(0, 0, *s->robots[0].model->findLink("left"));
  ASSERT_FALSE(world.check(st, all()).collision);
  SceneState level = st;
  level.setVariable(0, a, 0);
  const auto full = world.check(level, all());
  EXPECT_EQ(pairs(full), (std::set<std::pair<std::string, std::string>>{
                             std::minmax(std::string("knife"), std::string("twin/right"))}))
      << full.describe();
  CollisionQuery restricted = all();
  restricted.movingRobot = 0;
  restricted.movingVariables = {a};
  EXPECT_EQ(pairs(world.check(level, restricted)), pairs(full));
  const auto m = world.checkMotion(st, 0, std::vector<int>{a}, {{-2.0}, {0.0}}, all(), 0.02);
  EXPECT_FALSE(m.valid);
  EXPECT_NEAR(m.configuration[a], -0.2, 0.021);  // the faces meet at x = -0.2
}

TEST(MotionCheckOrder, BisectionOrderVisitsEveryInteriorStateOnceMiddleFirst) {
  for (std::size_t steps = 0; steps <= 130; ++steps) {
    const auto order = collision::bisectionOrder(steps);
    std::vector<std::size_t> sorted = order;
    std::sort(sorted.begin(), sorted.end());
    std::vector<std::size_t> interior;
    for (std::size_t i = 1; i < steps; ++i) interior.push_back(i);
    EXPECT_EQ(sorted, interior) << steps;
    if (steps >= 2) {
      EXPECT_EQ(order.front(), steps / 2) << steps;
    }
  }
}

// motionValid answers like checkMotion on random motions of both iiwa arms
// over the table (many through it), and where checkMotion reports a failure
// the configuration it names is in collision.
TEST(MotionCheckOrder, MotionValidAnswersLikeTheOrderedSweepOnRandomMotions) {
  auto s = dualIiwaAtTable();
  CollisionWorld world(s);
  const SceneState st(s);
  const auto& model = *s->robots[0].model;
  std::vector<int> vars;
  for (std::size_t v = 0; v < model.variables().size(); ++v)
    if (model.variables()[v].name.find("finger") == std::string::npos)
      vars.push_back(static_cast<int>(v));
  std::mt19937_64 rng(5);
  std::size_t valid = 0, invalid = 0;
  for (int i = 0; i < 120; ++i) {
    std::vector<std::vector<double>> waypoints(2 + i % 3, std::vector<double>(vars.size()));
    for (auto& w : waypoints)
      for (std::size_t k = 0; k < vars.size(); ++k) {
        const auto& var = model.variables()[static_cast<std::size_t>(vars[k])];
        w[k] = std::uniform_real_distribution<double>(var.lower, var.upper)(rng) * 0.6;
      }
    const auto sweep = world.checkMotion(st, 0, vars, waypoints, all(), 0.05);
    EXPECT_EQ(world.motionValid(st, 0, vars, waypoints, all(), 0.05), sweep.valid) << i;
    if (sweep.valid) {
      ++valid;
      continue;
    }
    ++invalid;
    SceneState at = st;
    at.setConfiguration(0, sweep.configuration);
    EXPECT_TRUE(world.check(at, all()).collision) << i;
  }
  EXPECT_GT(valid, 10u);
  EXPECT_GT(invalid, 10u);
}

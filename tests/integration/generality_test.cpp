// The TASP loop on projects nobody shipped (issue 13): generated families
// (tests/support/project_families.hpp) varied by seed, and hand-written
// cases for one gap each. The assertions are properties the geometry implies
// by construction (which door lies in front of the board, which obstacles
// stand between the robot and the target), never fixed action lists; every
// plan found must pass the independent verifier (core/verify).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <memory>
#include <mutex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "known_planner_gaps.hpp"
#include "project_families.hpp"
#include "tasp/project/project.hpp"
#include "tasp/scene/mesh.hpp"
#include "tasp/skills/attempt.hpp"
#include "tasp/skills/refine.hpp"
#include "tasp/skills/refinement.hpp"
#include "tasp/skills/skill_class.hpp"
#include "tasp/tamp/tamp.hpp"

namespace {

namespace fs = std::filesystem;
using tasp::testing::Obstacles;
const fs::path kProjects = TASP_PROJECTS;
const fs::path kTestData = TASP_TEST_DATA;

#if TASP_SANITIZED
const std::vector<std::uint64_t> kSeeds{1};
#else
const std::vector<std::uint64_t> kSeeds{1, 2, 3};
#endif

fs::path scratch(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("tasp-generality-" + std::to_string(::getpid()) + "-" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

tasp::project::LoadedProject load(const fs::path& project) {
  static tasp::scene::MeshCache meshes;
  auto lp = tasp::project::loadProject(project.string(), meshes);
  EXPECT_TRUE(lp.ok()) << lp.diagnostics.formatAll();
  return lp;
}

tasp::tamp::PlanResult planWith(const tasp::project::LoadedProject& lp, std::uint64_t seed = 1) {
  tasp::tamp::PlanOptions o;
  o.seed = seed;
#if TASP_SANITIZED
  o.timeLimit = 1800;  // instrumented builds are tens of times slower
#endif
  return tasp::tamp::plan(lp, o);
}

void expectVerified(const tasp::project::LoadedProject& lp, const tasp::tamp::RefinedPlan& p) {
  const auto v = tasp::test::verifyAsWritten("generated", lp, p, p.resolution);
  EXPECT_TRUE(v.result.valid) << v.firstUnexpected();
}

// The obstacle of each learned fact "(blocks X Y)".
std::vector<std::pair<std::string, std::string>> learned(const tasp::tamp::RefinedPlan& p) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const std::string& f : p.learnedFacts) {
    std::string s = f.substr(1, f.size() - 2);
    const auto a = s.find(' '), b = s.find(' ', a + 1);
    out.emplace_back(s.substr(a + 1, b - a - 1), s.substr(b + 1));
  }
  return out;
}

bool contains(const std::vector<std::string>& v, const std::string& x) {
  return std::find(v.begin(), v.end(), x) != v.end();
}

// Item 7: every learned fact's `because` traces to the re-run that proved
// it. Each "; "-separated part reads "<skill>[ toward <envelope>] fails
// (sample K: <check>: <message>) and succeeds without 'X'[ and 'Y']": the
// failed sample K of that step is in the log with that check and message,
// a re-run of the same sample without exactly those objects succeeded, and
// a GoTo sampled toward another skill's envelope names it.
void expectReasonsTraceToTheirReRuns(const tasp::tamp::RefinementLog& log) {
  for (const auto& l : log.learned) {
    SCOPED_TRACE(l.fact + " because " + l.because);
    const std::string obstacle = l.fact.substr(
        l.fact.find(' ') + 1, l.fact.find(' ', l.fact.find(' ') + 1) - l.fact.find(' ') - 1);
    bool named = false;
    std::size_t from = 0;
    while (from < l.because.size()) {
      std::size_t end = l.because.find("; ", from);
      if (end == std::string::npos) end = l.because.size();
      const std::string part = l.because.substr(from, end - from);
      from = end + 2;
      const auto at = part.find("(sample ");
      const auto without = part.rfind(" and succeeds without ");
      ASSERT_NE(at, std::string::npos);
      ASSERT_NE(without, std::string::npos);
      std::set<std::string> set;
      for (std::size_t q = part.find('\'', without); q != std::string::npos;) {
        const auto close = part.find('\'', q + 1);
        set.insert(part.substr(q + 1, close - q - 1));
        q = part.find('\'', close + 1);
      }
      if (!set.count(obstacle)) continue;
      named = true;
      const int sample = std::stoi(part.substr(at + 8)) - 1;
      const tasp::tamp::LogAttempt* failed = nullptr;
      const tasp::tamp::LogAttempt* rerun = nullptr;
      for (const auto& a : log.attempts) {
        if (a.taskPlan != l.taskPlan || a.step != l.step || a.attempt.sample != sample) continue;
        if (!a.explanation && !a.attempt.success) failed = &a;
        if (a.explanation && a.attempt.success &&
            std::set<std::string>(a.ignored.begin(), a.ignored.end()) == set)
          rerun = &a;
      }
      ASSERT_NE(failed, nullptr) << "no failed sample " << sample + 1 << " at that step";
      EXPECT_NE(part.find(std::string(tasp::skills::toString(failed->attempt.check)) + ": " +
                          failed->attempt.message),
                std::string::npos)
          << "the quoted sample is not the logged one: " << failed->attempt.message;
      EXPECT_NE(rerun, nullptr) << "no successful re-run of sample " << sample + 1
                                << " without exactly the objects named";
      if (!failed->attempt.envelope.empty()) {
        EXPECT_NE(part.find(" toward " + failed->attempt.envelope), std::string::npos)
            << "the envelope the sample was heading for is not named";
      }
    }
    EXPECT_TRUE(named) << "no part of `because` names " << obstacle;
  }
}

// A copy of a shipped project in a scratch folder, its scene's model paths
// made absolute, and `edit` applied to the named file's text.
fs::path copyProject(const std::string& shipped, const std::string& name, const std::string& file,
                     const std::string& from, const std::string& to) {
  const fs::path d = scratch(name);
  fs::copy(kProjects / shipped, d, fs::copy_options::recursive);
  auto edit = [&](const fs::path& p, const std::string& a, const std::string& b) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    std::string text = ss.str();
    const auto at = text.find(a);
    EXPECT_NE(at, std::string::npos) << p << ": no `" << a << "`";
    if (at != std::string::npos) text.replace(at, a.size(), b);
    std::ofstream(p, std::ios::binary) << text;
  };
  std::ifstream in(d / "scene.yaml", std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  std::string scene = ss.str();
  for (std::size_t at; (at = scene.find("../models/")) != std::string::npos;)
    scene.replace(at, 10, (kProjects / "models").string() + "/");
  std::ofstream(d / "scene.yaml", std::ios::binary) << scene;
  edit(d / file, from, to);
  return d / "project.yaml";
}

// ------------------------------------------------------------ spot-rooms

struct Grid {
  int columns, rows;
};

// A spot-rooms member with the eraser on a table and doors Spot opens with
// it in hand (the board beside the entry door's swing), written under
// `name`, planned with astar, the default task planner.
struct HoldingMember {
  tasp::testing::SpotRooms fam;
  tasp::project::LoadedProject lp;
};
HoldingMember holdingMember(const std::string& name, Grid g, std::uint64_t seed, bool emptyChest) {
  tasp::testing::SpotRoomsSpec spec;
  spec.columns = g.columns;
  spec.rows = g.rows;
  spec.seed = seed;
  spec.boardBesideDoor = true;
  spec.eraserOnTable = true;
  spec.opensDoorsHoldingThings = true;
  spec.emptyChest = emptyChest;
  HoldingMember m{tasp::testing::writeSpotRooms(scratch(name), spec, kProjects), {}};
  m.lp = load(m.fam.project);
  if (m.lp.project) m.lp.project->planner.taskPlanner = "astar";
  return m;
}

// Spot in a grid of rooms. Whatever the grid and the doors' swings, the plan
// is found and verified; where the goal room's entry door, open wide, lies
// in front of the board, what is learned is that a door blocks the board,
// and only doors that do (item 3: the door Spot stands at when it fails is
// an argument of its GoTo and is blamed all the same); with the board on a
// far wall nothing is learned.
TEST(Generality, SpotInAGridOfRoomsLearnsOnlyTheDoorsInFrontOfTheBoard) {
  for (const Grid g : {Grid{2, 1}, Grid{2, 2}, Grid{3, 1}}) {
    for (const bool beside : {true, false}) {
      for (const std::uint64_t seed : kSeeds) {
        const std::string name = std::to_string(g.columns) + "x" + std::to_string(g.rows) +
                                 (beside ? "-beside-" : "-far-") + std::to_string(seed);
        SCOPED_TRACE(name);
        tasp::testing::SpotRoomsSpec spec;
        spec.columns = g.columns;
        spec.rows = g.rows;
        spec.seed = seed;
        spec.boardBesideDoor = beside;
        const auto fam = tasp::testing::writeSpotRooms(scratch(name), spec, kProjects);
        const auto lp = load(fam.project);
        ASSERT_TRUE(lp.ok());
        const auto r = planWith(lp, seed);
        ASSERT_EQ(r.status, tasp::tamp::PlanStatus::Solved) << r.reason;
        ASSERT_TRUE(r.plan);
        for (const auto& [obstacle, target] : learned(*r.plan)) {
          EXPECT_TRUE(contains(fam.doorsBlockingBoard, obstacle))
              << "learned (blocks " << obstacle << " " << target << ")";
        }
        if (fam.boardInEntrySwing) {
          EXPECT_FALSE(r.plan->learnedFacts.empty()) << "the entry door's swing was not learned";
        }
        if (fam.doorsBlockingBoard.empty()) {
          EXPECT_TRUE(r.plan->learnedFacts.empty());
        }
        expectReasonsTraceToTheirReRuns(r.log);
        expectVerified(lp, *r.plan);
      }
    }
  }
}

// Item 3, where it separates: the eraser on a table and doors Spot opens
// with the eraser in its hand, so the shortest task plan (astar, the
// default) picks first, opens the entry door and heads for the board from
// the door it stands at. That door is the GoTo's own ?from, and open wide it
// stands in front of the board. Every step whose GoTo failed with its own
// ?from among the contacts, where that object lies in front of the board,
// learns that this object blocks the target at that same step (the rule
// before this wave left the action's arguments out of the candidates and
// learned nothing there). Such a step must occur, or the test proves
// nothing.
TEST(Generality, TheDoorSpotStandsAtIsBlamedWhenItBlocksTheWayOut) {
  int separating = 0;
  for (const Grid g : {Grid{2, 1}, Grid{2, 2}}) {
    for (const std::uint64_t seed : kSeeds) {
      const std::string name = "table-" + std::to_string(g.columns) + "x" + std::to_string(g.rows) +
                               "-" + std::to_string(seed);
      SCOPED_TRACE(name);
      const auto [fam, lp] = holdingMember(name, g, seed, false);
      ASSERT_TRUE(lp.ok());
      const auto robot = lp.scene->findRobot(lp.project->robot);
      ASSERT_TRUE(robot);
      const auto r = planWith(lp, seed);
      ASSERT_EQ(r.status, tasp::tamp::PlanStatus::Solved) << r.reason;
      ASSERT_TRUE(r.plan);
      for (const auto& [obstacle, target] : learned(*r.plan))
        EXPECT_TRUE(contains(fam.doorsBlockingBoard, obstacle))
            << "learned (blocks " << obstacle << " " << target << ")";
      for (const auto& a : r.log.attempts) {
        if (a.explanation || a.attempt.success || !a.action.starts_with("(goto ")) continue;
        const auto first = a.action.find(' ') + 1;
        const std::string from = a.action.substr(first, a.action.find(' ', first) - first);
        if (!contains(fam.doorsBlockingBoard, from)) continue;
        const auto touched = tasp::skills::contactEntities(*lp.scene, *robot, a.attempt.contacts);
        if (!contains(touched, from)) continue;
        bool stepFailed = true;
        for (const auto& b : r.log.attempts)
          if (!b.explanation && b.attempt.success && b.taskPlan == a.taskPlan && b.step == a.step)
            stepFailed = false;
        if (!stepFailed) continue;
        ++separating;
        bool blamed = false;
        for (const auto& l : r.log.learned)
          blamed = blamed || (l.taskPlan == a.taskPlan && l.step == a.step &&
                              l.fact.starts_with("(blocks " + from + " "));
        EXPECT_TRUE(blamed) << a.action << " failed against " << from
                            << ", the door it stands at, and nothing blames it there";
      }
      expectReasonsTraceToTheirReRuns(r.log);
      expectVerified(lp, *r.plan);
    }
  }
  EXPECT_GT(separating, 0) << "no GoTo failed leaving a door in front of the board";
}

// Anytime on the same members (item 6 and backtracking). Every plan it
// reports verifies: a backtracked branch must not keep a GoTo whose end was
// drawn for a skill that no longer follows it. And "no plan of fewer than
// n actions" is claimed only from a search from the start that assumed no
// learned fact that does not hold there: the entry door is closed at the
// start, so knowing that it blocks the board rules out the ways through
// other doors that never open it.
TEST(Generality, AnytimeOnlyProvesWhatItSearchedAndEveryPlanVerifies) {
  for (const std::uint64_t seed : kSeeds) {
    const std::string name = "anytime-2x2-" + std::to_string(seed);
    SCOPED_TRACE(name);
    const auto [fam, lp] = holdingMember(name, Grid{2, 2}, seed, true);
    ASSERT_TRUE(lp.ok());
    tasp::tamp::PlanOptions o;
    o.seed = seed;
    o.anytime = true;
#if TASP_SANITIZED
    o.timeLimit = 1800;
#endif
    std::vector<tasp::tamp::RefinedPlan> reported;
    o.onPlan = [&](const tasp::tamp::RefinedPlan& p) { reported.push_back(p); };
    const auto r = tasp::tamp::plan(lp, o);
    ASSERT_EQ(r.status, tasp::tamp::PlanStatus::Solved) << r.reason;
    ASSERT_FALSE(reported.empty());
    for (const auto& p : reported) {
      SCOPED_TRACE(std::to_string(p.actions.size()) + " actions");
      expectVerified(lp, p);
    }
    ASSERT_FALSE(r.log.taskPlans.empty());
    const auto& last = r.log.taskPlans.back();
    if (r.log.anytimeEnd.find("actions): proof: ") != std::string::npos) {
      EXPECT_EQ(last.fromStep, 0) << r.log.anytimeEnd;
      for (const std::string& f : last.addedFacts)
        for (const std::string& d : fam.doors)
          EXPECT_EQ(f.find("(blocks " + d + " "), std::string::npos)
              << r.log.anytimeEnd << ": assumed " << f << " with every door closed";
    }
  }
}

// -------------------------------------------------------------- tabletop

// A Panda at a table, a target anywhere across it. What is learned names
// only obstacles between the robot and the target (never one off to the
// side, never the target itself); one in front is learned; two in a row,
// which block only together, are both learned (item 4: pairs).
TEST(Generality, TabletopLearnsExactlyTheObstaclesInFront) {
  for (const Obstacles kind :
       {Obstacles::None, Obstacles::OneInFront, Obstacles::TwoInARow, Obstacles::OffToTheSide}) {
    for (const std::uint64_t seed : kSeeds) {
      const std::string name =
          "tabletop-" + std::to_string(static_cast<int>(kind)) + "-" + std::to_string(seed);
      SCOPED_TRACE(name);
      tasp::testing::TabletopSpec spec;
      spec.seed = seed;
      spec.obstacles = kind;
      const auto fam = tasp::testing::writeTabletop(scratch(name), spec, kProjects);
      const auto lp = load(fam.project);
      ASSERT_TRUE(lp.ok());
      const auto r = planWith(lp, seed);
      ASSERT_EQ(r.status, tasp::tamp::PlanStatus::Solved) << r.reason;
      ASSERT_TRUE(r.plan);
      std::set<std::string> blamed;
      for (const auto& [obstacle, target] : learned(*r.plan)) {
        EXPECT_TRUE(contains(fam.inFront, obstacle))
            << "learned (blocks " << obstacle << " " << target << ")";
        blamed.insert(obstacle);
      }
      for (const std::string& o : fam.inFront) {
        EXPECT_TRUE(blamed.count(o)) << o << " stands in front of the target but was not learned";
      }
      expectReasonsTraceToTheirReRuns(r.log);
      expectVerified(lp, *r.plan);
    }
  }
}

// --------------------------------------------- budgets are not obstacles

// A black box whose search fails the first time each of its first samples
// is tried, "colliding" with a door, and succeeds whenever run again: what
// a motion planner out of time on a loaded machine looks like. Then it
// holds still and has its nominal effect.
class FlakyEraseSkill final : public tasp::skills::SkillClass {
 public:
  static inline std::mutex mutex;
  static inline std::set<int> tried;
  static inline std::string door;

  std::string_view name() const override { return "flaky_erase"; }
  std::string_view summary() const override {
    return "fails each sample's first call (a budget), then holds still";
  }
  tasp::skills::RefineOutcome refine(tasp::skills::Refinement& r,
                                     const tasp::scene::SceneState& before) const override {
    {
      std::lock_guard lock(mutex);
      if (r.sample() < 12 && tried.insert(r.sample()).second) {
        const auto& robots = r.request().world->scene().robots;
        int doorIndex = -1;
        for (std::size_t i = 0; i < robots.size(); ++i)
          if (robots[i].name == door) doorIndex = static_cast<int>(i);
        tasp::collision::CollisionReport report;
        report.collision = true;
        tasp::collision::Contact c;
        c.first = {tasp::collision::BodyId::Kind::RobotLink, r.robotIndex(), 0};
        c.second = {tasp::collision::BodyId::Kind::RobotLink, doorIndex, 1};
        c.firstName = "spot/body";
        c.secondName = door + "/panel";
        report.contacts.push_back(c);
        return r.fail(tasp::skills::Stage::Skill, tasp::skills::Check::NoPath,
                      "the motion planner ran out of time", report);
      }
    }
    tasp::skills::Segment seg;
    seg.kind = tasp::skills::SegmentKind::Skill;
    seg.robot = r.robotIndex();
    seg.start = before;
    seg.trajectory.waypoints = {{}, {}};
    seg.trajectory.times = {0, 1};
    seg.note = "flaky erase";
    tasp::scene::SceneState after = before;
    applyNominalEffects(after, r.robotIndex(), r.spec(), r.request().args);
    std::vector<tasp::skills::Segment> segments;
    segments.push_back(std::move(seg));
    return r.succeed(std::move(segments), std::move(after));
  }
  bool runsAtExecution() const override { return false; }
};

// A sample that fails for its budget, not its geometry, succeeds when run
// again with everything in place; so its contacts explain nothing, and no
// fact about the door it touched may be learned (the board hangs on a far
// wall: no door is in its way). The control re-runs are in the log.
TEST(Generality, AFailureOfABudgetTeachesNothingAboutWhatItTouched) {
  static const bool registered =
      tasp::skills::registerSkillClass(std::make_unique<FlakyEraseSkill>());
  ASSERT_TRUE(registered || tasp::skills::findSkillClass("flaky_erase"));
  tasp::testing::SpotRoomsSpec spec;
  spec.columns = 2;
  spec.rows = 1;
  spec.seed = 1;
  spec.boardBesideDoor = false;
  const auto fam = tasp::testing::writeSpotRooms(scratch("flaky"), spec, kProjects);
  ASSERT_TRUE(fam.doorsBlockingBoard.empty());
  ASSERT_FALSE(fam.doors.empty());
  {
    std::ifstream in(fam.project);
    std::stringstream ss;
    ss << in.rdbuf();
    std::string y = ss.str();
    const std::string erase = "name: Erase\n    action: erase\n    class: black_box";
    const auto at = y.find(erase);
    ASSERT_NE(at, std::string::npos);
    y.replace(at, erase.size(), "name: Erase\n    action: erase\n    class: flaky_erase");
    std::ofstream(fam.project) << y;
  }
  {
    std::lock_guard lock(FlakyEraseSkill::mutex);
    FlakyEraseSkill::tried.clear();
    FlakyEraseSkill::door = fam.entryDoor;
  }
  const auto lp = load(fam.project);
  ASSERT_TRUE(lp.ok());
  const auto r = planWith(lp, 1);
  ASSERT_EQ(r.status, tasp::tamp::PlanStatus::Solved) << r.reason;
  EXPECT_TRUE(r.plan->learnedFacts.empty())
      << "learned " << r.plan->learnedFacts.front() << " from a budget's failure";
  int reruns = 0, controls = 0;
  for (const auto& a : r.log.attempts)
    if (a.explanation && a.skill == "Erase") {
      ++reruns;
      if (a.ignored.empty()) ++controls;
    }
  EXPECT_GT(reruns, 0) << "Erase's failures were never explained: the case tests nothing";
  EXPECT_GT(controls, 0) << "no control re-run with everything in place";
}

// ------------------------------------------- collision semantics, support

// Item 1: furniture a skill moves is checked against what stands in its
// way. A fixed box stands where the Spot door's panel sweeps on its way to
// wide open (hinge at (0.03, -0.5), panel 0.96 m; at 2 rad the panel passes
// (0.48, -0.71)), clear of the door closed and wide open and of the
// doorway. Opening the door must fail with the panel against the box, and
// no plan can be found (the box is no PDDL object: nothing can move it).
TEST(Generality, FurnitureSweepingThroughABoxIsNoPlan) {
  const auto project = copyProject(
      "spot-erase-board", "door-sweep", "scene.yaml", "objects:\n",
      "objects:\n  - {name: x1, pose: {xyz: [0.48, -0.71, 0.3]}, box: [0.1, 0.1, 0.6]}\n");
  const auto lp = load(project);
  ASSERT_TRUE(lp.ok());
  tasp::tamp::PlanOptions o;
  o.timeLimit = 300;
  const auto r = tasp::tamp::plan(lp, o);
  EXPECT_NE(r.status, tasp::tamp::PlanStatus::Solved);
  bool sweepHit = false;
  for (const auto& a : r.log.attempts) {
    if (a.skill != "OpenDoor" || a.attempt.success) continue;
    for (const auto& c : a.attempt.contacts.contacts)
      sweepHit = sweepHit || ((c.firstName.rfind("d1", 0) == 0 && c.secondName == "x1") ||
                              (c.secondName.rfind("d1", 0) == 0 && c.firstName == "x1"));
  }
  EXPECT_TRUE(sweepHit) << "no OpenDoor attempt failed with the door against x1";
}

// Item 2: a released object must rest on a support. The obstacle-first
// project with its table placements 6 cm above the table top: every Place
// fails with check `unsupported` naming the gap, and there is no plan.
TEST(Generality, APlacementAboveTheTableIsUnsupported) {
  const auto project = copyProject("obstacle-first", "floating", "project.yaml",
                                   "{xyz: [-0.05, 0.3, 0.127]}", "{xyz: [-0.05, 0.3, 0.187]}");
  std::ifstream in(project, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  const std::string other = "{xyz: [-0.05, -0.3, 0.127]}";
  ASSERT_NE(text.find(other), std::string::npos);
  text.replace(text.find(other), other.size(), "{xyz: [-0.05, -0.3, 0.187]}");
  std::ofstream(project, std::ios::binary) << text;
  const auto lp = load(project);
  ASSERT_TRUE(lp.ok());
  const auto r = planWith(lp);
  EXPECT_NE(r.status, tasp::tamp::PlanStatus::Solved);
  int places = 0;
  for (const auto& a : r.log.attempts) {
    if (a.skill != "Place" || a.explanation) continue;
    ++places;
    EXPECT_FALSE(a.attempt.success);
    EXPECT_EQ(a.attempt.check, tasp::skills::Check::Unsupported) << a.attempt.message;
  }
  EXPECT_GT(places, 0);
}

// ------------------------------------------------------- gratuitous cup

// Item 5: the greedy task plan puts the cup back on the table's one free
// spot before the planner learns that the obstacle in front of the target
// needs that spot. Replanning from the failing step alone cannot succeed;
// backtracking into the prefix without the action that put the cup in the
// way (the cup to the tray instead) does.
TEST(Generality, BacktrackingRevisitsAPrefixActionThatPutSomethingInTheWay) {
  const auto lp = load(kTestData / "projects" / "gratuitous-cup" / "project.yaml");
  ASSERT_TRUE(lp.ok());
  const auto r = planWith(lp);
  ASSERT_EQ(r.status, tasp::tamp::PlanStatus::Solved) << r.reason;
  ASSERT_TRUE(r.plan);
  std::vector<std::string> actions;
  for (const auto& a : r.plan->actions) actions.push_back(a.text());
  EXPECT_TRUE(contains(actions, "(place cup tray)"));
  EXPECT_FALSE(contains(actions, "(place cup table)"));
  bool backtracked = false;
  for (const auto& tp : r.log.taskPlans)
    backtracked = backtracked || tp.why.find("without (place cup table)") != std::string::npos;
  EXPECT_TRUE(backtracked) << "no task plan was planned without the cup's first placement";
  expectVerified(lp, *r.plan);
}

}  // namespace

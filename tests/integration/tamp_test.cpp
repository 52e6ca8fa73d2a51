// The TASP loop end to end on the shipped projects: plan shape, failure
// reasoning, the independent verifier, determinism, cancellation and
// failures that must end with a reason.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "known_planner_gaps.hpp"
#include "tasp/motion/motion.hpp"
#include "tasp/project/project.hpp"
#include "tasp/scene/mesh.hpp"
#include "tasp/tamp/playback.hpp"
#include "tasp/tamp/tamp.hpp"

namespace {

namespace fs = std::filesystem;
const fs::path kProjects = TASP_PROJECTS;
const fs::path kData = TASP_TEST_DATA;

#if TASP_SANITIZED
const std::vector<std::uint64_t> kSeeds{1};
// Under ASan/UBSan the runs are tens of times slower: the projects' time
// limits are for people, not for instrumented builds.
constexpr double kTimeLimit = 1800;
#else
const std::vector<std::uint64_t> kSeeds{1, 2, 3, 4};
constexpr double kTimeLimit = 120;
#endif

tasp::tamp::PlanOptions options() {
  tasp::tamp::PlanOptions o;
  o.timeLimit = kTimeLimit;
  return o;
}

tasp::project::LoadedProject load(const fs::path& path) {
  static tasp::scene::MeshCache meshes;
  auto lp = tasp::project::loadProject(path.string(), meshes);
  EXPECT_TRUE(lp.ok()) << lp.diagnostics.formatAll();
  return lp;
}

const tasp::project::LoadedProject& spot() {
  static const auto lp = load(kProjects / "spot-erase-board" / "project.yaml");
  return lp;
}

tasp::tamp::PlanResult planSpot(std::uint64_t seed, std::optional<bool> reasoning = {}) {
  tasp::tamp::PlanOptions o = options();
  o.seed = seed;
  o.failureReasoning = reasoning;
  return tasp::tamp::plan(spot(), o);
}

std::vector<std::string> skillsOf(const tasp::tamp::RefinedPlan& p) {
  std::vector<std::string> out;
  for (const auto& a : p.actions) out.push_back(a.skill);
  return out;
}

TEST(SpotEraseBoard, HasThePapersPlanShapeForSeveralSeeds) {
  for (std::uint64_t seed : kSeeds) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const auto r = planSpot(seed);
    ASSERT_EQ(r.status, tasp::tamp::PlanStatus::Solved) << r.reason;
    ASSERT_TRUE(r.plan);
    const auto skills = skillsOf(*r.plan);
    EXPECT_EQ(skills.size(), 14u);
    EXPECT_EQ(std::count(skills.begin(), skills.end(), "GoTo"), 7);
    std::vector<std::string> others;
    for (const auto& s : skills)
      if (s != "GoTo") others.push_back(s);
    const std::vector<std::string> paper{"OpenDrawer", "OpenDoor", "Pick", "Place",
                                         "CloseDoor",  "Pick",     "Erase"};
    EXPECT_EQ(others, paper);
    // Every action has motion and a place on the timeline.
    for (const auto& a : r.plan->actions) {
      EXPECT_FALSE(a.segments.empty()) << a.text();
      EXPECT_LE(a.start, a.end);
    }
    const auto check = tasp::test::verifyAsWritten("spot-erase-board", spot(), *r.plan);
    EXPECT_TRUE(check.unexpected.empty()) << check.firstUnexpected();
    EXPECT_GT(check.result.statesChecked, 1000u);
  }
}

TEST(SpotEraseBoard, LearnsThatTheOpenDoorBlocksTheBoard) {
  const auto r = planSpot(1);
  ASSERT_EQ(r.status, tasp::tamp::PlanStatus::Solved) << r.reason;
  ASSERT_EQ(r.log.learned.size(), 1u);
  EXPECT_EQ(r.log.learned[0].fact, "(blocks d1 b1)");
  EXPECT_EQ(r.plan->learnedFacts, std::vector<std::string>{"(blocks d1 b1)"});
  // The first task plan failed at GoTo(b1) against the open door's panel.
  ASSERT_GE(r.log.taskPlans.size(), 2u);
  EXPECT_EQ(r.log.taskPlans[0].outcome.rfind("learned (blocks d1 b1)", 0), 0u)
      << r.log.taskPlans[0].outcome;
  EXPECT_EQ(r.log.taskPlans[1].addedFacts, std::vector<std::string>{"(blocks d1 b1)"});
  bool doorInTheWay = false;
  for (const auto& a : r.log.attempts) {
    if (a.attempt.success || a.explanation || a.action.find(" b1 ") == std::string::npos) continue;
    for (const auto& c : a.attempt.contacts.contacts)
      doorInTheWay = doorInTheWay || c.secondName == "d1/panel" || c.firstName == "d1/panel";
  }
  EXPECT_TRUE(doorInTheWay);
  // The explanation re-ran the failure without the door, and that worked.
  bool explained = false;
  for (const auto& a : r.log.attempts)
    explained = explained ||
                (a.explanation && a.attempt.success && a.ignored == std::vector<std::string>{"d1"});
  EXPECT_TRUE(explained);
  // The door is shut when Spot goes to the board in the end.
  const auto& acts = r.plan->actions;
  auto close =
      std::find_if(acts.begin(), acts.end(), [](const auto& a) { return a.skill == "CloseDoor"; });
  ASSERT_NE(close, acts.end());
  EXPECT_NE(std::find(close->worldChanges.begin(), close->worldChanges.end(), "d1.hinge: 2.7 -> 0"),
            close->worldChanges.end());
}

TEST(SpotEraseBoard, SameSeedSamePlanAndTrajectories) {
  const auto a = planSpot(2), b = planSpot(2);
  ASSERT_TRUE(a.plan && b.plan);
  EXPECT_EQ(tasp::tamp::refinedPlanJson(*a.plan), tasp::tamp::refinedPlanJson(*b.plan));
}

TEST(SpotEraseBoard, WithoutFailureReasoningReportsWhyInsteadOfAWrongPlan) {
  const auto r = planSpot(1, false);
  EXPECT_EQ(r.status, tasp::tamp::PlanStatus::Failed);
  EXPECT_FALSE(r.plan);
  EXPECT_NE(r.reason.find("(goto c1 b1 r1 r2)"), std::string::npos) << r.reason;
  EXPECT_NE(r.reason.find("d1/panel"), std::string::npos) << r.reason;
  EXPECT_TRUE(r.log.learned.empty());
}

TEST(SpotEraseBoard, CancelledRunEndsPromptlyWithItsPartialLog) {
  tasp::StopSource stop;
  std::atomic<int> refined{0};
  tasp::tamp::PlanOptions o = options();
  o.budget = tasp::Budget().withToken(stop.token());
  o.progress = [&](const tasp::ProgressEvent& e) {
    if (e.kind == "tamp.refined" && ++refined == 3) stop.requestStop();
  };
  const auto r = tasp::tamp::plan(spot(), o);
  EXPECT_EQ(r.status, tasp::tamp::PlanStatus::Cancelled) << r.reason;
  EXPECT_FALSE(r.plan);
  EXPECT_GE(r.log.attempts.size(), 3u);
  EXPECT_EQ(refined.load(), 3);  // nothing refined after the stop
}

// Anytime: the first plan is the paper's 14 actions; the second pass starts
// knowing (blocks d1 b1), picks the eraser before it goes through the door
// and saves a GoTo. A pass that knows the fact from the start and finds
// nothing shorter proves nothing: the door is closed at the start, where
// the fact does not hold, so that search ruled out plans the problem
// allows (item 6). The run searches again without it, and claims a proof
// only from a search from the start that assumed nothing.
TEST(SpotEraseBoard, AnytimeImprovesOnThePapersPlanAndEndsWithTheBest) {
  tasp::tamp::PlanOptions o = options();
  o.anytime = true;
  std::vector<std::size_t> reported;
  o.onPlan = [&](const tasp::tamp::RefinedPlan& p) { reported.push_back(p.actions.size()); };
  const auto r = tasp::tamp::plan(spot(), o);
  ASSERT_EQ(r.status, tasp::tamp::PlanStatus::Solved) << r.reason;
  ASSERT_TRUE(r.plan);
  ASSERT_GE(r.log.improvements.size(), 2u);
  EXPECT_EQ(r.log.improvements.front().actions, 14u);
  EXPECT_EQ(r.log.improvements.front().pass, 1);
  for (std::size_t i = 1; i < r.log.improvements.size(); ++i)
    EXPECT_LT(r.log.improvements[i].actions, r.log.improvements[i - 1].actions);
  EXPECT_EQ(r.plan->actions.size(), r.log.improvements.back().actions);
  EXPECT_LT(r.plan->actions.size(), 14u);
  ASSERT_EQ(reported.size(), r.log.improvements.size());
  EXPECT_EQ(reported.back(), r.plan->actions.size());
  // The pass that knew (blocks d1 b1) from the start and found nothing is
  // followed by a pass from the start that does not assume it.
  int assumedPass = 0, freePass = 0;
  for (const auto& tp : r.log.taskPlans) {
    if (tp.fromStep != 0) continue;
    const bool assumes = std::find(tp.addedFacts.begin(), tp.addedFacts.end(), "(blocks d1 b1)") !=
                         tp.addedFacts.end();
    if (assumes && tp.outcome == "unsolvable" && !assumedPass) assumedPass = tp.pass;
    if (!assumes && assumedPass && tp.pass > assumedPass) freePass = tp.pass;
  }
  EXPECT_GT(assumedPass, 1) << "no pass knew the fact from the start and found nothing";
  EXPECT_GT(freePass, assumedPass) << "the search was not made again without the fact";
  // A proof is claimed only when the last search, from the start, assumed
  // nothing that does not hold there. ("actions): proof: ", as "no proof:"
  // also contains the word.)
  ASSERT_FALSE(r.log.taskPlans.empty());
  const auto& last = r.log.taskPlans.back();
  if (r.log.anytimeEnd.find("actions): proof: ") != std::string::npos) {
    EXPECT_EQ(last.fromStep, 0) << r.log.anytimeEnd;
    EXPECT_TRUE(last.addedFacts.empty()) << r.log.anytimeEnd;
  } else {
    EXPECT_NE(r.log.anytimeEnd.find("actions): no proof: "), std::string::npos) << r.log.anytimeEnd;
  }
  // The better plan is a real one: the verifier replays it on the problem
  // as written (without the carried fact) and every motion is collision-free.
  const auto check = tasp::test::verifyAsWritten("spot-erase-board", spot(), *r.plan);
  EXPECT_TRUE(check.unexpected.empty()) << check.firstUnexpected();
  const auto skills = skillsOf(*r.plan);
  const auto pick = std::find(skills.begin(), skills.end(), "Pick");
  const auto place = std::find(skills.begin(), skills.end(), "Place");
  ASSERT_NE(pick, skills.end());
  EXPECT_LT(pick, place);
  for (const auto& t : r.log.taskPlans) EXPECT_GE(t.pass, 1);
  EXPECT_NE(tasp::tamp::refinementLogJson(r.log).find("\"improvements\""), std::string::npos);
}

TEST(SpotEraseBoard, CancellingAnAnytimeRunKeepsTheBestPlanSoFar) {
  tasp::StopSource stop;
  tasp::tamp::PlanOptions o = options();
  o.anytime = true;
  o.budget = tasp::Budget().withToken(stop.token());
  o.onPlan = [&](const tasp::tamp::RefinedPlan&) { stop.requestStop(); };
  const auto r = tasp::tamp::plan(spot(), o);
  ASSERT_EQ(r.status, tasp::tamp::PlanStatus::Solved) << r.reason;
  ASSERT_TRUE(r.plan);
  EXPECT_EQ(r.plan->actions.size(), 14u);
  EXPECT_EQ(r.log.improvements.size(), 1u);
  EXPECT_NE(r.log.anytimeEnd.find("no proof: cancelled"), std::string::npos) << r.log.anytimeEnd;
}

TEST(SpotEraseBoard, TimeLimitEndsTheRun) {
  tasp::tamp::PlanOptions o;
  o.budget = tasp::Budget::seconds(0.05);
  const auto r = tasp::tamp::plan(spot(), o);
  EXPECT_EQ(r.status, tasp::tamp::PlanStatus::TimeLimit) << r.reason;
  EXPECT_FALSE(r.plan);
}

// The board walled in by a panel that is not a PDDL object: no object
// explanation exists, so the loop must give up with the reason.
TEST(SpotVariants, UnreachableBoardEndsWithAReason) {
  const auto lp = load(kData / "projects" / "spot-variants" / "board-unreachable.yaml");
  ASSERT_TRUE(lp.ok());
  const auto r = tasp::tamp::plan(lp, options());
  EXPECT_EQ(r.status, tasp::tamp::PlanStatus::Failed) << r.reason;
  EXPECT_NE(r.reason.find("b1"), std::string::npos) << r.reason;
  EXPECT_NE(r.reason.find("guard"), std::string::npos) << r.reason;
}

// Symbolically impossible (nothing can close the door, so the
// board stays blocked once that is known): the task planner proves it
// once the obstruction is known.
TEST(SpotVariants, SymbolicallyImpossibleIsUnsolvable) {
  const auto lp = load(kData / "projects" / "spot-variants" / "door-cannot-close.yaml");
  ASSERT_TRUE(lp.ok());
  const auto r = tasp::tamp::plan(lp, options());
  EXPECT_EQ(r.status, tasp::tamp::PlanStatus::Unsolvable) << r.reason;
  EXPECT_NE(r.reason.find("(blocks d1 b1)"), std::string::npos) << r.reason;
}

}  // namespace

namespace {

const tasp::project::LoadedProject& bimanual() {
  static const auto lp = load(kProjects / "bimanual-peanut-butter" / "project.yaml");
  return lp;
}

TEST(BimanualPeanutButter, HasThePapersPlanForSeveralSeeds) {
  for (std::uint64_t seed : kSeeds) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    tasp::tamp::PlanOptions o = options();
    o.seed = seed;
    const auto r = tasp::tamp::plan(bimanual(), o);
    ASSERT_EQ(r.status, tasp::tamp::PlanStatus::Solved) << r.reason;
    std::vector<std::string> steps;
    for (const auto& a : r.plan->actions) steps.push_back(a.text());
    const std::vector<std::string> paper{"(grasp left_hand j0)", "(open-jar right_hand j0)",
                                         "(grasp right_hand k0)", "(scoop right_hand k0 j0)",
                                         "(spread right_hand k0 b0)"};
    EXPECT_EQ(steps, paper);
    EXPECT_EQ(skillsOf(*r.plan),
              (std::vector<std::string>{"Grasp", "Open", "Grasp", "Scoop", "Spread"}));
    const auto check = tasp::test::verifyAsWritten("bimanual-peanut-butter", bimanual(), *r.plan);
    EXPECT_TRUE(check.unexpected.empty()) << check.firstUnexpected();
    // The left hand still holds the jar when the right hand spreads.
    EXPECT_NE(
        std::find(r.plan->actions[0].worldChanges.begin(), r.plan->actions[0].worldChanges.end(),
                  "j0 attached to dual/left_iiwa_link_ee"),
        r.plan->actions[0].worldChanges.end());
  }
}

TEST(BimanualVariants, JarFixedToTheTableEndsWithTheReason) {
  const auto lp = load(kData / "projects" / "bimanual-variants" / "jar-fixed.yaml");
  ASSERT_TRUE(lp.ok());
  const auto r = tasp::tamp::plan(lp, options());
  EXPECT_EQ(r.status, tasp::tamp::PlanStatus::Failed);
  EXPECT_NE(r.reason.find("'j0' is fixed in the scene"), std::string::npos) << r.reason;
}

// A shipped project written back and read again is the same project.
TEST(ShippedProjects, RoundTripThroughTheWriter) {
  for (const auto& entry : fs::directory_iterator(kProjects)) {
    const fs::path file = entry.path() / "project.yaml";
    if (!fs::exists(file)) continue;
    SCOPED_TRACE(file.string());
    const auto lp = load(file);
    ASSERT_TRUE(lp.project);
    const std::string once = tasp::project::writeProject(*lp.project);
    static tasp::scene::MeshCache meshes;
    const auto again = tasp::project::loadProjectFromString(once, file.string(), meshes);
    EXPECT_TRUE(again.ok()) << again.diagnostics.formatAll();
    ASSERT_TRUE(again.project);
    EXPECT_EQ(tasp::project::writeProject(*again.project), once);
  }
}

}  // namespace

namespace {

// ------------------------------------------------------------ execution

const tasp::tamp::RefinedPlan& spotPlan() {
  static const auto plan = [] {
    auto r = planSpot(1);
    EXPECT_TRUE(r.plan) << r.reason;
    return *r.plan;
  }();
  return plan;
}

// Playback: the world at a time on the timeline, as the studio scrubs it.
TEST(Playback, WorldAtFollowsThePlanFromStartToEnd) {
  const auto& plan = spotPlan();
  const auto& sc = *plan.scene;
  const int spotIndex = *sc.findRobot("spot");
  const int door = *sc.findRobot("d1");
  const auto start = tasp::tamp::worldAt(plan, 0);
  ASSERT_TRUE(start);
  const tasp::scene::SceneState initial(plan.scene);
  EXPECT_NEAR(tasp::skills::basePoseOf(*start, spotIndex).x,
              tasp::skills::basePoseOf(initial, spotIndex).x, 1e-9);
  // Times before 0 and after the end are clamped, not errors.
  EXPECT_EQ(tasp::tamp::locate(plan, -5).action, 0);
  EXPECT_EQ(tasp::tamp::locate(plan, plan.duration + 5).action,
            static_cast<int>(plan.actions.size()) - 1);
  // Halfway through the first GoTo's base segment Spot is between its ends.
  const auto& go = plan.actions[0];
  ASSERT_EQ(go.skill, "GoTo");
  const auto& seg = go.segments.front();
  ASSERT_TRUE(seg.base);
  const auto& w0 = seg.trajectory.waypoints.front();
  const auto& w1 = seg.trajectory.waypoints.back();
  const auto mid = tasp::tamp::worldAt(plan, go.start + seg.trajectory.duration() / 2);
  ASSERT_TRUE(mid);
  const auto p = tasp::skills::basePoseOf(*mid, spotIndex);
  const double total = std::hypot(w1[0] - w0[0], w1[1] - w0[1]);
  ASSERT_GT(total, 0.1);
  EXPECT_GT(std::hypot(p.x - w0[0], p.y - w0[1]), 0.05 * total);
  EXPECT_GT(std::hypot(p.x - w1[0], p.y - w1[1]), 0.05 * total);
  // The door opens during OpenDoor and is open right after it.
  const auto open = std::find_if(plan.actions.begin(), plan.actions.end(),
                                 [](const auto& a) { return a.skill == "OpenDoor"; });
  ASSERT_NE(open, plan.actions.end());
  const auto after = tasp::tamp::worldAt(plan, open->end);
  ASSERT_TRUE(after);
  EXPECT_NEAR(after->configuration(door)[0], 2.7, 1e-6);
  const auto before = tasp::tamp::worldAt(plan, open->start);
  ASSERT_TRUE(before);
  EXPECT_NEAR(before->configuration(door)[0], 0.0, 1e-6);
  // At the end Spot is at the board, the eraser in its hand.
  const auto end = tasp::tamp::worldAt(plan, plan.duration);
  ASSERT_TRUE(end);
  const int eraser = *sc.findObject("e1");
  EXPECT_TRUE(end->attachment(eraser).has_value());
  // locate walks forward with time.
  int last = 0;
  for (double t = 0; t <= plan.duration; t += plan.duration / 200) {
    const auto c = tasp::tamp::locate(plan, t);
    EXPECT_GE(c.action, last);
    last = c.action;
  }
}

TEST(Execute, NominalBlackBoxesPlayThePlanAsPlanned) {
  const auto r = tasp::tamp::execute(spot(), spotPlan(), {});
  ASSERT_TRUE(r.success) << r.reason;
  ASSERT_EQ(r.actions.size(), 14u);
  for (const auto& a : r.actions) EXPECT_EQ(a.outcome, "as planned") << a.action;
  EXPECT_EQ(r.refinedAgain, 0);
}

TEST(Execute, NoisyBlackBoxesGetTheNextHeadReplanned) {
  tasp::tamp::ExecuteOptions o;
  o.noise = 0.03;
  o.seed = 1;
  const auto r = tasp::tamp::execute(spot(), spotPlan(), o);
  ASSERT_TRUE(r.success) << r.reason;
  EXPECT_GT(r.refinedAgain, 0);
  // OpenDoor (a black box) ends away from its nominal effect; the GoTo after
  // it is not played as planned.
  ASSERT_GE(r.actions.size(), 5u);
  EXPECT_EQ(r.actions[3].skill, "OpenDoor");
  EXPECT_GT(r.actions[3].deviation, 0);
  EXPECT_NE(r.actions[4].outcome, "as planned");
}

TEST(Execute, AFailingBlackBoxStopsTheRunWithItsReason) {
  tasp::tamp::ExecuteOptions o;
  o.failureRate = 1.0;
  const auto r = tasp::tamp::execute(spot(), spotPlan(), o);
  EXPECT_FALSE(r.success);
  ASSERT_FALSE(r.actions.empty());
  EXPECT_EQ(r.actions.back().action, "(open-door d1 r1)");
  EXPECT_EQ(r.actions.back().outcome, "failed");
  EXPECT_NE(r.reason.find("failed"), std::string::npos) << r.reason;
}

// The Spot project with Erase run as an external program.
tasp::project::LoadedProject spotWithExternalErase(const std::string& program) {
  const fs::path file = kProjects / "spot-erase-board" / "project.yaml";
  std::string text;
  {
    std::ifstream in(file);
    std::stringstream ss;
    ss << in.rdbuf();
    text = ss.str();
  }
  const std::string erase = "    # Force-controlled wiping";
  const auto at = text.find(erase);
  EXPECT_NE(at, std::string::npos);
  const auto exec = text.find("    execution: {builtin: true, noise: 0.0, failure_rate: 0.0}", at);
  EXPECT_NE(exec, std::string::npos);
  text.replace(exec,
               std::string("    execution: {builtin: true, noise: 0.0, failure_rate: 0.0}").size(),
               "    execution: {program: " + program + ", timeout: 5}");
  static tasp::scene::MeshCache meshes;
  auto lp = tasp::project::loadProjectFromString(text, file.string(), meshes);
  EXPECT_TRUE(lp.ok()) << lp.diagnostics.formatAll();
  return lp;
}

TEST(Execute, ExternalSkillOverTheProtocol) {
  const auto lp = spotWithExternalErase(TASP_EXAMPLE_SKILL);
  const auto r = tasp::tamp::execute(lp, spotPlan(), {});
  ASSERT_TRUE(r.success) << r.reason;
  EXPECT_NE(r.actions.back().message.find("external skill"), std::string::npos)
      << r.actions.back().message;
}

TEST(Execute, CrashingExternalSkillIsAnOutcomeNotACrash) {
  const auto lp = spotWithExternalErase((kData / "skills" / "crash.sh").string());
  const auto r = tasp::tamp::execute(lp, spotPlan(), {});
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.actions.back().action, "(erase b1 e1)");
  EXPECT_NE(r.reason.find("crashed"), std::string::npos) << r.reason;
}

TEST(Execute, HangingExternalSkillTimesOut) {
  const auto lp = spotWithExternalErase((kData / "skills" / "hang.sh").string());
  const auto r = tasp::tamp::execute(lp, spotPlan(), {});
  EXPECT_FALSE(r.success);
  EXPECT_NE(r.reason.find("timed-out"), std::string::npos) << r.reason;
}

// Task-level replanning at execution (issue 13, item 8): a black box that
// fails on its first try is explained and planned around from the world as
// it is, and execution goes on; without replanning the run stops there.
TEST(Execute, ASkillThatFailsOnceIsReplannedAtTheTaskLevel) {
  const fs::path marker = fs::temp_directory_path() / "tasp-fail-once-marker";
  fs::remove(marker);
  auto lp = spotWithExternalErase((kData / "skills" / "fail_once.sh").string() + ", args: [" +
                                  marker.string() + "]");
  tasp::tamp::ExecuteOptions off;
  off.replan = false;
  const auto stopped = tasp::tamp::execute(lp, spotPlan(), off);
  EXPECT_FALSE(stopped.success);
  EXPECT_NE(stopped.reason.find("first try"), std::string::npos) << stopped.reason;
  EXPECT_TRUE(stopped.replans.empty());

  fs::remove(marker);
  const auto r = tasp::tamp::execute(lp, spotPlan(), {});
  ASSERT_TRUE(r.success) << r.reason;
  ASSERT_EQ(r.replans.size(), 1u);
  EXPECT_EQ(r.replans[0].status, "solved");
  EXPECT_NE(r.replans[0].reason.find("first try"), std::string::npos) << r.replans[0].reason;
  EXPECT_GE(r.replans[0].actions, 1u);
  // The erase failed once, and the last action run is an erase that worked.
  int erases = 0;
  for (const auto& a : r.actions) erases += a.action == "(erase b1 e1)";
  EXPECT_EQ(erases, 2);
  EXPECT_EQ(r.actions.back().action, "(erase b1 e1)");
  EXPECT_NE(r.actions.back().message.find("second try"), std::string::npos);
  fs::remove(marker);
}

// Someone puts the obstacle back in front of the target after the robot
// moved it away: picking the target cannot be refined again, so execution
// replans from the world as it is, failure reasoning learns that the
// obstacle blocks the target there, and the new plan moves it again.
TEST(Execute, ADisturbanceInTheWayIsExplainedAndPlannedAround) {
  const auto lp = load(kProjects / "obstacle-first" / "project.yaml");
  const auto planned = tasp::tamp::plan(lp, options());
  ASSERT_EQ(planned.status, tasp::tamp::PlanStatus::Solved) << planned.reason;
  const auto& plan = *planned.plan;
  ASSERT_EQ(plan.actions.back().action, "pick");
  ASSERT_EQ(plan.actions.back().args.front(), "target");
  const auto obstacle = lp.scene->findObject("obstacle");
  ASSERT_TRUE(obstacle);
  tasp::tamp::ExecuteOptions o;
  // Before the last action (picking the target): back where it stood.
  o.disturbances.push_back({plan.actions.size() - 1, "obstacle",
                            tasp::scene::SceneState(lp.scene).objectPose(*obstacle)});
  const auto r = tasp::tamp::execute(lp, plan, o);
  ASSERT_TRUE(r.success) << r.reason;
  ASSERT_EQ(r.replans.size(), 1u);
  EXPECT_EQ(r.replans[0].atAction, plan.actions.size() - 1);
  EXPECT_NE(std::find(r.replans[0].learned.begin(), r.replans[0].learned.end(),
                      "(blocks obstacle target)"),
            r.replans[0].learned.end());
  // After the replan the obstacle was picked again before the target.
  std::vector<std::string> after;
  for (std::size_t k = r.replans[0].atAction + 1; k < r.actions.size(); ++k)
    after.push_back(r.actions[k].action);
  ASSERT_GE(after.size(), 2u);
  EXPECT_EQ(after.front(), "(pick obstacle table)");
  EXPECT_EQ(after.back(), "(pick target table)");

  o.replan = false;
  EXPECT_FALSE(tasp::tamp::execute(lp, plan, o).success);
}

// ------------------------------------------------------- plan documents

TEST(PlanDocument, ReadBackGivesTheSamePlanAndPassesTheVerifier) {
  const std::string json = tasp::tamp::refinedPlanJson(spotPlan());
  std::string error;
  const auto back = tasp::tamp::readRefinedPlan(json, spot(), error);
  ASSERT_TRUE(back) << error;
  EXPECT_EQ(tasp::tamp::refinedPlanJson(*back), json);
  const auto check = tasp::test::verifyAsWritten("spot-erase-board", spot(), *back);
  EXPECT_TRUE(check.unexpected.empty()) << check.firstUnexpected();
}

TEST(PlanDocument, BadDocumentsAreRefusedWithWhere) {
  std::string error;
  EXPECT_FALSE(tasp::tamp::readRefinedPlan("{ nope", spot(), error));
  EXPECT_NE(error.find("not a JSON document"), std::string::npos) << error;
  std::string json = tasp::tamp::refinedPlanJson(spotPlan());
  const auto at = json.find("\"arm_sh0\"");
  ASSERT_NE(at, std::string::npos);
  json.replace(at, 9, "\"arm_xx0\"");
  EXPECT_FALSE(tasp::tamp::readRefinedPlan(json, spot(), error));
  EXPECT_NE(error.find("no variable 'arm_xx0'"), std::string::npos) << error;
  EXPECT_NE(error.find("action "), std::string::npos) << error;
}

}  // namespace

namespace {

// A black box with a termination end-effector envelope: the skill segment
// ends with the tool where the envelope says.
TEST(BlackBox, TerminationEndEffectorIsWhereTheSkillEnds) {
  const fs::path file = kProjects / "spot-erase-board" / "project.yaml";
  std::ifstream in(file);
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  const std::string anchor = "    execution: {builtin: true, noise: 0.0, failure_rate: 0.0}";
  const auto at = text.rfind(anchor);  // Erase is the last skill
  ASSERT_NE(at, std::string::npos);
  text.insert(
      at,
      "    termination:\n"
      "      end_effector: {name: gripper, relative_to: ?b, poses: [{xyz: [0.075, -0.1, 0.05], "
      "rpy: [0, 0, 3.1416]}], position_tolerance: 0.01, orientation_tolerance: 0.05}\n"
      "    touches: [?b]\n");
  static tasp::scene::MeshCache meshes;
  const auto lp = tasp::project::loadProjectFromString(text, file.string(), meshes);
  ASSERT_TRUE(lp.ok()) << lp.diagnostics.formatAll();
  auto o = options();
  const auto r = tasp::tamp::plan(lp, o);
  ASSERT_EQ(r.status, tasp::tamp::PlanStatus::Solved) << r.reason;
  const auto& erase = r.plan->actions.back();
  ASSERT_EQ(erase.skill, "Erase");
  const auto skill = std::find_if(erase.segments.begin(), erase.segments.end(), [](const auto& s) {
    return s.kind == tasp::skills::SegmentKind::Skill;
  });
  ASSERT_NE(skill, erase.segments.end());
  tasp::scene::SceneState end = *skill->start;
  for (std::size_t k = 0; k < skill->variables.size(); ++k)
    end.setVariable(skill->robot, skill->variables[k], skill->trajectory.waypoints.back()[k]);
  const auto& inst = lp.scene->robots[static_cast<std::size_t>(skill->robot)];
  const auto tool =
      tasp::motion::endEffectorPose(end, skill->robot, *inst.findEndEffector("gripper"));
  const auto board = tasp::skills::entityPose(end, "b1");
  ASSERT_TRUE(board);
  EXPECT_TRUE(tasp::skills::endEffectorSatisfies(*lp.project->skills.back().termination.endEffector,
                                                 *board, tool));
  // The verifier sees the tool where the termination envelope says.
  const auto check = tasp::test::verifyAsWritten("spot-erase-board", lp, *r.plan);
  EXPECT_TRUE(check.unexpected.empty()) << check.firstUnexpected();
}

}  // namespace

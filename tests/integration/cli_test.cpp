// `tasp` as a user runs it: exit codes, stdout/stderr split, plan files,
// cancellation by signal.

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "cli_run.hpp"

namespace {

using tasp::test::CliRun;
using tasp::test::kData;
using tasp::test::kTasp;
using tasp::test::run;
using tasp::test::slurp;
namespace fs = std::filesystem;

std::string ipc(const std::string& domain, const std::string& file) {
  return (kData / "ipc" / domain / file).string();
}

TEST(Cli, SolvePrintsAnIpcPlanAndASummary) {
  const CliRun r =
      run("solve " + ipc("blocks", "domain.pddl") + " " + ipc("blocks", "p01-probBLOCKS-4-0.pddl"));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("(", 0), 0U) << r.out;
  EXPECT_NE(r.out.find("; cost = "), std::string::npos);
  EXPECT_NE(r.err.find("tasp: status=solved"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("expanded="), std::string::npos);
  EXPECT_EQ(r.out.find("status="), std::string::npos);  // summaries never on stdout
}

TEST(Cli, OptimalPlanFileValidatesWithTheBaselineCost) {
  const fs::path plan = fs::temp_directory_path() / ("tasp-plan-" + std::to_string(::getpid()));
  const std::string d = ipc("blocks", "domain.pddl"), p = ipc("blocks", "p01-probBLOCKS-4-0.pddl");
  const CliRun s = run("solve --planner astar --plan-file " + plan.string() + " " + d + " " + p);
  ASSERT_EQ(s.code, 0) << s.err;
  EXPECT_EQ(slurp(plan), s.out);
  const CliRun v = run("validate " + d + " " + p + " " + plan.string());
  EXPECT_EQ(v.code, 0) << v.out << v.err;
  EXPECT_EQ(v.out, "valid: 6 steps, cost 6\n");  // fd-astar-lmcut: cost 6
  fs::remove(plan);
}

TEST(Cli, ValidateReportsTheFirstFailingStep) {
  const fs::path plan = fs::temp_directory_path() / ("tasp-bad-plan-" + std::to_string(::getpid()));
  std::ofstream(plan) << "(pick-up a)\n(pick-up b)\n";
  const CliRun v = run("validate " + ipc("blocks", "domain.pddl") + " " +
                       ipc("blocks", "p01-probBLOCKS-4-0.pddl") + " " + plan.string());
  EXPECT_EQ(v.code, 11);
  EXPECT_EQ(v.out.rfind("invalid: step 2 (pick-up b): precondition not satisfied", 0), 0U) << v.out;
  fs::remove(plan);
}

TEST(Cli, ExitCodesForInputErrorsAndUsage) {
  const CliRun bad = run("check " + (kData / "bad" / "bad_arity.pddl").string());
  EXPECT_EQ(bad.code, 31);
  EXPECT_NE(bad.err.find("bad_arity.pddl:7:19: error: wrong number of arguments"),
            std::string::npos)
      << bad.err;
  EXPECT_TRUE(bad.out.empty());
  const CliRun missing = run("solve /nonexistent/d.pddl /nonexistent/p.pddl");
  EXPECT_EQ(missing.code, 31);
  EXPECT_NE(missing.err.find("/nonexistent/d.pddl: error: cannot open file"), std::string::npos)
      << missing.err;
  EXPECT_EQ(run("solve").code, 30);
  EXPECT_EQ(run("frobnicate").code, 30);
  EXPECT_EQ(run("solve --planner nope a b").code, 30);
  const CliRun numeric = run("check " + ipc("zenotravel-numeric", "domain.pddl"));
  EXPECT_EQ(numeric.code, 31);
  EXPECT_NE(numeric.err.find("numeric effect"), std::string::npos) << numeric.err;
}

TEST(Cli, CheckIsCleanOnAGoodTaskAndHelpListsEveryCommand) {
  const CliRun c =
      run("check " + ipc("gripper", "domain.pddl") + " " + ipc("gripper", "p01-prob01.pddl"));
  EXPECT_EQ(c.code, 0) << c.err;
  EXPECT_EQ(c.out.rfind("ok: domain gripper-strips", 0), 0U) << c.out;
  const CliRun h = run("--help");
  EXPECT_EQ(h.code, 0);
  for (const char* word : {"solve", "validate", "check", "Exit codes", "31"}) {
    EXPECT_NE(h.out.find(word), std::string::npos) << word;
  }
  for (const char* cmd : {"solve", "validate", "check"}) {
    EXPECT_EQ(run(std::string(cmd) + " --help").code, 0) << cmd;
  }
}

TEST(Cli, UnsolvableIsProved) {
  const fs::path dir = fs::temp_directory_path();
  const fs::path p = dir / ("tasp-unsolvable-" + std::to_string(::getpid()) + ".pddl");
  std::ofstream(p) << "(define (problem loop) (:domain blocks) (:objects a b)\n"
                      "(:init (ontable a) (ontable b) (clear a) (clear b) (handempty))\n"
                      "(:goal (and (on a b) (on b a))))\n";
  const CliRun r = run("solve " + ipc("blocks", "domain.pddl") + " " + p.string());
  EXPECT_EQ(r.code, 10) << r.err;
  EXPECT_TRUE(r.out.empty());
  fs::remove(p);
}

TEST(Cli, AnIncompletePlannerThatGivesUpExitsTwelveNotTen) {
  // Enforced hill-climbing commits to the detour's airfield (see
  // tests/unit/test_tasks.hpp) and runs out of states without a proof.
  const fs::path dir = fs::temp_directory_path() / ("tasp-ehc-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "d.pddl") << R"((define (domain detour) (:requirements :strips)
  (:predicates (at ?p) (road ?a ?b) (pump ?p) (airfield ?p) (fuelled) (tow-to ?p) (depot ?p)
               (tower ?p))
  (:action move :parameters (?a ?b) :precondition (and (at ?a) (road ?a ?b))
    :effect (and (at ?b) (not (at ?a))))
  (:action refuel :parameters (?p ?d) :precondition (and (at ?p) (pump ?p) (depot ?d))
    :effect (and (fuelled) (at ?d) (not (at ?p))))
  (:action tow :parameters (?d ?p) :precondition (and (at ?d) (depot ?d) (tow-to ?p))
    :effect (and (at ?p) (not (at ?d)) (not (fuelled))))
  (:action fly :parameters (?p ?t) :precondition (and (at ?p) (airfield ?p) (fuelled) (tower ?t))
    :effect (and (at ?t) (not (at ?p))))))";
  std::ofstream(dir / "p.pddl") << R"((define (problem p) (:domain detour)
  (:objects start a1 a2 hub c1 c2 c3 goal depot)
  (:init (at start) (road start hub) (road start a1) (road a1 a2) (road a2 hub)
         (road hub c1) (road c1 c2) (road c2 c3) (road c3 goal)
         (pump start) (pump a1) (pump a2) (airfield a2) (depot depot) (tower goal)
         (tow-to start) (tow-to a1) (tow-to a2))
  (:goal (at goal))))";
  const std::string files = (dir / "d.pddl").string() + " " + (dir / "p.pddl").string();
  const CliRun ehc = run("solve -q --planner ehc " + files);
  EXPECT_EQ(ehc.code, 12) << ehc.err;
  EXPECT_NE(ehc.err.find("status=incomplete"), std::string::npos) << ehc.err;
  EXPECT_TRUE(ehc.out.empty());
  EXPECT_EQ(run("solve -q " + files).code, 0);  // the default is complete
  fs::remove_all(dir);
}

TEST(Cli, ListPlannersNeedsNoFilesAndTheReadmeTableIsItsOutput) {
  const CliRun text = run("solve --list-planners");
  ASSERT_EQ(text.code, 0) << text.err;
  const CliRun md = run("solve --list-planners --markdown");
  ASSERT_EQ(md.code, 0) << md.err;
  for (const char* name : {"gbfs", "bfws", "astar", "anytime", "ehc"}) {
    // The text form opens each planner's entry with "NAME:" (or
    // "NAME (default):") at the start of a line.
    const std::string n = "\n" + std::string(name);
    const std::string all = "\n" + text.out;
    EXPECT_TRUE(all.find(n + ":") != std::string::npos ||
                all.find(n + " (default):") != std::string::npos)
        << name;
    EXPECT_NE(md.out.find("| `" + std::string(name) + "`"), std::string::npos) << name;
  }
  // README.md's planner table is this output, verbatim: regenerate it with
  // `tasp solve --list-planners --markdown` when the registry changes.
  const std::string readme = slurp(kData.parent_path().parent_path() / "README.md");
  const std::string header = md.out.substr(0, md.out.find('\n') + 1);
  const auto begin = readme.find(header);
  ASSERT_NE(begin, std::string::npos) << "README.md has no planner table";
  const auto end = readme.find("\n\n", begin);
  ASSERT_NE(end, std::string::npos);
  EXPECT_EQ(readme.substr(begin, end + 1 - begin), md.out);
  // The --planner help names every planner and the default (portfolio since
  // issue 17; gbfs before).
  const CliRun help = run("solve --help");
  EXPECT_NE(help.out.find("--list-planners"), std::string::npos) << help.out;
  EXPECT_NE(help.out.find("default portfolio"), std::string::npos) << help.out;
}

#if !TASP_SANITIZED  // ASan reserves terabytes of address space: RLIMIT_AS breaks it
TEST(Cli, MemoryLimitEndsTheRunWithItsExitCode) {
  const CliRun r =
      run("solve -q --planner astar-blind --memory-limit 100 " + ipc("blocks", "domain.pddl") +
          " " + ipc("blocks", "p10-probBLOCKS-17-0.pddl"));
  EXPECT_EQ(r.code, 21) << r.err;
  EXPECT_NE(r.err.find("status=memory limit"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty());
}
#endif

TEST(Cli, SigintCancelsARunningSearch) {
  // Blind A* on a 17-block problem runs for minutes; interrupt it.
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const int devnull = ::open("/dev/null", O_WRONLY);
    ::dup2(devnull, 1);
    ::dup2(devnull, 2);
    const std::string d = ipc("blocks", "domain.pddl"),
                      p = ipc("blocks", "p10-probBLOCKS-17-0.pddl");
    ::execl(kTasp.c_str(), "tasp", "solve", "--planner", "astar-blind", d.c_str(), p.c_str(),
            static_cast<char*>(nullptr));
    ::_exit(127);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  ::kill(pid, SIGINT);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 22);
}

}  // namespace

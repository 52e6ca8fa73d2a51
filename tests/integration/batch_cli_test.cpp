// `tasp batch` on the local pool (issue 19): every run its own process,
// its status recorded whatever it did, results.jsonl complete lines only,
// --resume after Ctrl-C, the same seeds giving the same plans, and located
// errors for bad batch files.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>

#include <chrono>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <thread>

#include "batch_results.hpp"
#include "bounded_run.hpp"
#include "cli_run.hpp"

namespace tasp::test {
namespace {

using json = nlohmann::json;
const fs::path kProjects = TASP_PROJECTS;

// A fresh folder per test, holding the batch file and its output.
fs::path freshDir(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("tasp-batch-" + std::to_string(::getpid()) + "-" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

void write(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

BoundedRun tasp(const std::vector<std::string>& args, double killAfter = 300) {
  RunOptions o;
  o.killAfter = killAfter;
  return runProgram(kTasp, args, o);
}

// Two small shipped projects: both plan in about a second.
std::string twoProjects() {
  return "projects:\n  - " + (kProjects / "panda-sussman").string() + "\n  - " +
         (kProjects / "obstacle-first").string() + "\n";
}

TEST(BatchRun, ShippedProjectsTimesSeedsTimesSettingsAllComplete) {
  const fs::path d = freshDir("matrix");
  write(d / "b.yaml", twoProjects() +
                          "seeds: 1..3\nsettings:\n  samples_per_action: [10, 20]\n"
                          "time_limit: 120\noutput: out\n");
  const auto r = tasp({"batch", "run", (d / "b.yaml").string(), "-j", "2"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto rs = batchResults(d / "out");
  ASSERT_EQ(rs.size(), 12u);
  std::set<std::tuple<std::string, std::uint64_t, std::string>> combos;
  for (const json& x : rs) {
    combos.insert({x["label"].get<std::string>(), x["seed"].get<std::uint64_t>(),
                   x["settings"]["samples_per_action"].get<std::string>()});
    EXPECT_EQ(x["status"], "ok") << x.dump();
    EXPECT_EQ(x["exit_code"], 0);
    EXPECT_EQ(x["verify"], true) << "tasp plan's independent check ran and passed";
    EXPECT_GT(x["plan_length"].get<int>(), 0);
    EXPECT_GT(x["peak_memory_kb"].get<long>(), 0);
    const json& t = x["timings"];
    // The planner's own clock runs inside the process's wall time, and its
    // parts add up to at most its total.
    EXPECT_LE(t["total"].get<double>(), x["wall_seconds"].get<double>());
    EXPECT_LE(t["task_planning"].get<double>() + t["refinement"].get<double>() +
                  t["explanation"].get<double>(),
              t["total"].get<double>() + 1e-6);
    EXPECT_GE(x["task_plans"].get<int>(), 1);
  }
  // Every combination once: 2 projects x 3 seeds x 2 settings.
  EXPECT_EQ(combos.size(), 12u);
  EXPECT_FALSE(fs::exists(d / "out" / "runs" / rs[0]["id"].get<std::string>()))
      << "without keep_plans a run's folder is removed";

  const auto st = tasp({"batch", "status", (d / "out").string()});
  EXPECT_EQ(st.code, 0) << st.err;
  EXPECT_NE(st.out.find("runs: 12, recorded: 12, missing: 0"), std::string::npos) << st.out;
  EXPECT_NE(st.out.find("ok: 12"), std::string::npos) << st.out;
  const auto csv = tasp({"batch", "collect", (d / "out").string(), "--format", "csv"});
  EXPECT_EQ(csv.code, 0) << csv.err;
  EXPECT_EQ(std::count(csv.out.begin(), csv.out.end(), '\n'), 13) << "a header and 12 rows";
  EXPECT_EQ(csv.out.rfind("id,kind,label,project,seed,samples_per_action,status", 0), 0u);
  const auto js = tasp({"batch", "collect", (d / "out").string()});
  ASSERT_EQ(js.code, 0) << js.err;
  EXPECT_EQ(json::parse(js.out).size(), 12u);

  // The same batch again into the same folder is refused (not appended twice).
  const auto again = tasp({"batch", "run", (d / "b.yaml").string()});
  EXPECT_NE(again.code, 0);
  EXPECT_NE(again.err.find("--resume"), std::string::npos) << again.err;
  EXPECT_EQ(batchResults(d / "out").size(), 12u);
}

// A wrapper that injects faults into chosen runs of real projects: the
// obstacle-first run of seed 2 dies of SIGSEGV, the panda-sussman run of
// seed 2 hangs; every other run goes on to tasp.
const char* kFaultWrapper =
    "#!/bin/sh\n"
    "case \"$*\" in\n"
    "  *obstacle-first*\"--seed 2 \"*) ulimit -c 0; kill -s SEGV $$ ;;\n"
    "  *panda-sussman*\"--seed 2 \"*) exec sleep 600 ;;\n"
    "esac\n"
    "exec \"$@\"\n";

TEST(BatchRun, CrashHangAndBadProjectAreRecordedWhileTheOthersComplete) {
  const fs::path d = freshDir("faults");
  write(d / "wrap.sh", kFaultWrapper);
  fs::permissions(d / "wrap.sh", fs::perms::owner_all);
  // Long enough for the runs that do plan (about a second each, several
  // under the sanitizers); the hung run is killed a few seconds after it.
  const double limit = TASP_SANITIZED ? 40 : 8;
  write(d / "b.yaml", twoProjects() + "  - " +
                          (kData / "projects" / "bad" / "wrong-arity.yaml").string() +
                          "\nseeds: [1, 2]\ntime_limit: " + std::to_string(limit) +
                          "\noutput: out\nwrapper: [./wrap.sh]\n");
  // The wrapper is a program the batch file runs: not without consent.
  const auto refused = tasp({"batch", "run", (d / "b.yaml").string()});
  EXPECT_EQ(refused.code, 32) << refused.err;
  EXPECT_NE(refused.err.find("wrap.sh"), std::string::npos) << refused.err;
  EXPECT_FALSE(fs::exists(d / "out" / "results.jsonl"));

  const auto r = tasp({"batch", "run", (d / "b.yaml").string(), "-j", "2", "--allow-programs"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto rs = byId(batchResults(d / "out"));
  ASSERT_EQ(rs.size(), 6u);
  const json& crash = rs.at("002-obstacle-first-s2-m1");
  EXPECT_EQ(crash["status"], "crash");
  EXPECT_EQ(crash["signal"], SIGSEGV);
  EXPECT_TRUE(crash["exit_code"].is_null());
  const json& hang = rs.at("001-panda-sussman-s2-m1");
  EXPECT_EQ(hang["status"], "timeout");
  EXPECT_GE(hang["wall_seconds"].get<double>(), limit) << "killed only after its limit";
  EXPECT_LT(hang["wall_seconds"].get<double>(), 120) << "and not left to sleep for 600 s";
  for (const char* id : {"003-wrong-arity-s1-m1", "003-wrong-arity-s2-m1"}) {
    EXPECT_EQ(rs.at(id)["status"], "bad-input");
    EXPECT_EQ(rs.at(id)["exit_code"], 31);
    EXPECT_NE(rs.at(id)["message"].get<std::string>().find("wrong-arity.yaml:"), std::string::npos)
        << "the located error of the project: " << rs.at(id)["message"];
  }
  for (const char* id : {"001-panda-sussman-s1-m1", "002-obstacle-first-s1-m1"}) {
    EXPECT_EQ(rs.at(id)["status"], "ok") << rs.at(id).dump();
    EXPECT_EQ(rs.at(id)["verify"], true);
  }
  // Nothing of the hung run is left running.
  const int left = std::system("pgrep -f '^sleep 600$' >/dev/null");
  EXPECT_NE(WEXITSTATUS(left), 0) << "the hung run's process was killed";
}

TEST(BatchRun, MemoryLimitIsRecordedAsMemory) {
  if (TASP_SANITIZED)
    GTEST_SKIP() << "address-space limits and ASan's shadow memory exclude "
                    "each other";
  // Blind A* on a large IPC depot task: its open list outgrows 100 MiB long
  // before the search could end (a second at most on this machine).
  const fs::path d = freshDir("memory");
  const fs::path depot = kData / "ipc" / "depot";
  write(d / "b.yaml", "projects:\n  - {domain: " + (depot / "domain.pddl").string() +
                          ", problem: " + (depot / "p10-instance-22.pddl").string() +
                          "}\nseeds: 1\nsettings: {task_planner: astar-blind}\n"
                          "memory_limit: 100\ntime_limit: 120\noutput: out\n");
  const auto r = tasp({"batch", "run", (d / "b.yaml").string()});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto rs = batchResults(d / "out");
  ASSERT_EQ(rs.size(), 1u);
  EXPECT_EQ(rs[0]["status"], "memory") << rs[0].dump();
  EXPECT_EQ(rs[0]["exit_code"], 21);
  EXPECT_NE(rs[0]["message"].get<std::string>().find("status=memory limit"), std::string::npos)
      << rs[0]["message"];
  EXPECT_LE(rs[0]["peak_memory_kb"].get<long>(), 100L * 1024) << "within its address space";
}

TEST(BatchRun, ResumeAfterSigintFinishesWithoutRepeatingRuns) {
  const fs::path d = freshDir("resume");
  write(d / "b.yaml", twoProjects() +
                          "seeds: 1..3\nsettings: {task_planner: [gbfs, bfws]}\n"
                          "time_limit: 120\noutput: out\n");
  RunOptions o;
  o.killAfter = 300;
  // Ctrl-C once at least two runs are recorded.
  o.whileRunning = [&](pid_t pid) {
    const auto t0 = std::chrono::steady_clock::now();
    for (;;) {
      std::ifstream in(d / "out" / "results.jsonl");
      const auto lines = std::count(std::istreambuf_iterator<char>(in), {}, '\n');
      if (lines >= 2 || std::chrono::steady_clock::now() - t0 > std::chrono::seconds(200)) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    ::kill(pid, SIGINT);
  };
  const auto stopped = runProgram(kTasp, {"batch", "run", (d / "b.yaml").string(), "-j", "1"}, o);
  EXPECT_EQ(stopped.code, 22) << stopped.err;
  const auto first = batchResults(d / "out");  // complete lines only, or this throws
  ASSERT_GE(first.size(), 2u);
  ASSERT_LT(first.size(), 12u) << "the batch must still have been running when stopped";
  EXPECT_TRUE(fs::is_empty(d / "out" / "runs")) << "nothing of the stopped run stays behind";

  const auto status = tasp({"batch", "status", (d / "out").string()});
  EXPECT_NE(status.out.find("missing: " + std::to_string(12 - first.size())), std::string::npos)
      << status.out;

  const auto resumed = tasp({"batch", "run", (d / "b.yaml").string(), "-j", "2", "--resume"});
  ASSERT_EQ(resumed.code, 0) << resumed.err;
  const auto all = batchResults(d / "out");
  EXPECT_EQ(all.size(), 12u) << "each run recorded once";
  std::set<std::string> ids;
  for (const json& x : all) ids.insert(x["id"]);
  EXPECT_EQ(ids.size(), 12u);
  for (std::size_t i = 0; i < first.size(); ++i) EXPECT_EQ(all[i], first[i]);
}

// Slices (the tasks of `tasp batch slurm`) of one batch run at once into
// one folder: each holds its own slice's lock, so a second pool on the
// same slice, or on the whole batch, is refused while the other slice runs
// alongside; results.jsonl ends with every run once, complete lines only.
TEST(BatchRun, SlicesRunAtOnceIntoOneFolderAndASliceRunsOnlyOnce) {
  const fs::path d = freshDir("slices");
  write(d / "b.yaml", twoProjects() + "seeds: 1..3\ntime_limit: 120\noutput: out\n");
  const std::string file = (d / "b.yaml").string();
  BoundedRun sameSlice, wholeBatch, otherSlice;
  RunOptions o;
  o.killAfter = 300;
  // Once slice 0's pool holds its locks (it has opened results.jsonl).
  o.whileRunning = [&](pid_t) {
    const auto t0 = std::chrono::steady_clock::now();
    while (!fs::exists(d / "out" / "results.jsonl") &&
           std::chrono::steady_clock::now() - t0 < std::chrono::seconds(60))
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    sameSlice = tasp({"batch", "run", file, "--slice", "0/2", "--resume"});
    wholeBatch = tasp({"batch", "run", file, "--resume"});
    otherSlice = tasp({"batch", "run", file, "--slice", "1/2", "-j", "1"});
  };
  const auto first = runProgram(kTasp, {"batch", "run", file, "--slice", "0/2", "-j", "1"}, o);
  EXPECT_EQ(first.code, 0) << first.err;
  EXPECT_NE(first.err.find("3 runs (slice 0/2 of the batch's 6)"), std::string::npos) << first.err;
  EXPECT_NE(sameSlice.code, 0);
  EXPECT_NE(sameSlice.err.find("another `tasp batch run` is writing these runs"), std::string::npos)
      << sameSlice.err;
  EXPECT_NE(wholeBatch.code, 0);
  EXPECT_NE(wholeBatch.err.find("another `tasp batch run` is writing"), std::string::npos)
      << wholeBatch.err;
  EXPECT_EQ(otherSlice.code, 0) << otherSlice.err;
  const auto rs = batchResults(d / "out");
  EXPECT_EQ(rs.size(), 6u);
  EXPECT_EQ(byId(rs).size(), 6u) << "each run once";
  for (const json& x : rs) EXPECT_EQ(x["status"], "ok") << x.dump();
  const auto bad = tasp({"batch", "run", file, "--slice", "2/2"});
  EXPECT_EQ(bad.code, 30) << "slice 2 of 2 does not exist";
  EXPECT_NE(bad.err.find("0 <= I < N"), std::string::npos) << bad.err;
}

TEST(BatchRun, SameSeedsGiveIdenticalPlans) {
  const fs::path d = freshDir("same");
  const std::string body = "projects: [" + (kProjects / "obstacle-first").string() +
                           "]\nseeds: [1, 2]\nsettings: {task_planner: [gbfs, bfws]}\n"
                           "time_limit: 120\nkeep_plans: true\n";
  write(d / "a.yaml", body + "output: a\n");
  write(d / "b.yaml", body + "output: b\n");
  ASSERT_EQ(tasp({"batch", "run", (d / "a.yaml").string(), "-j", "2"}).code, 0);
  ASSERT_EQ(tasp({"batch", "run", (d / "b.yaml").string(), "-j", "1"}).code, 0);
  const auto a = byId(batchResults(d / "a")), b = byId(batchResults(d / "b"));
  ASSERT_EQ(a.size(), 4u);
  ASSERT_EQ(b.size(), 4u);
  for (const auto& [id, x] : a) {
    ASSERT_TRUE(b.count(id)) << id;
    EXPECT_EQ(x["status"], "ok");
    EXPECT_EQ(x["plan_length"], b.at(id)["plan_length"]) << id;
    EXPECT_EQ(x["learned"], b.at(id)["learned"]) << id;
    const std::string pa = slurp(d / "a" / "runs" / id / "plan.txt");
    EXPECT_FALSE(pa.empty()) << id;
    EXPECT_EQ(pa, slurp(d / "b" / "runs" / id / "plan.txt")) << id;
    EXPECT_TRUE(fs::exists(d / "a" / "runs" / id / "plan.json"));
    EXPECT_TRUE(fs::exists(d / "a" / "runs" / id / "log.json"));
  }
}

TEST(BatchRun, PddlTaskRunsAsSolveAndItsPlanValidates) {
  const fs::path d = freshDir("pddl");
  const fs::path blocks = kProjects / "classical" / "blocks";
  write(d / "b.yaml", "projects:\n  - {domain: " + (blocks / "domain.pddl").string() +
                          ", problem: " + (blocks / "problem.pddl").string() +
                          "}\nseeds: 1\nsettings: {task_planner: [gbfs, bfws]}\n"
                          "keep_plans: true\noutput: out\n");
  const auto r = tasp({"batch", "run", (d / "b.yaml").string()});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto rs = batchResults(d / "out");
  ASSERT_EQ(rs.size(), 2u);
  for (const json& x : rs) {
    EXPECT_EQ(x["status"], "ok") << x.dump();
    EXPECT_EQ(x["kind"], "pddl");
    EXPECT_GT(x["plan_length"].get<int>(), 0);
    const fs::path plan = d / "out" / "runs" / x["id"].get<std::string>() / "plan.txt";
    const auto v = tasp({"validate", (blocks / "domain.pddl").string(),
                         (blocks / "problem.pddl").string(), plan.string()});
    EXPECT_EQ(v.code, 0) << v.out << v.err;
  }
}

// `tasp plan --set`, the override a batch run is given: checked against the
// planner option table like the project file's own `planner:` values.
TEST(PlanSet, OverridesAreCheckedLikeTheProjectFile) {
  const std::string p = (kProjects / "panda-sussman").string();
  const auto bad = tasp({"plan", p, "--set", "task_planner=nope"});
  EXPECT_EQ(bad.code, 30) << bad.err;
  EXPECT_NE(bad.err.find("`nope` is not a Task planner"), std::string::npos) << bad.err;
  const auto range = tasp({"plan", p, "--set", "samples_per_action=0"});
  EXPECT_EQ(range.code, 30) << range.err;
  EXPECT_NE(range.err.find("`samples_per_action` must be in [1, 100000], got 0"), std::string::npos)
      << range.err;
  const auto unknown = tasp({"plan", p, "--set", "colour=red"});
  EXPECT_EQ(unknown.code, 30);
  EXPECT_NE(unknown.err.find("unknown planner setting `colour`"), std::string::npos);
  const auto noEq = tasp({"plan", p, "--set", "anytime"});
  EXPECT_EQ(noEq.code, 30);
  EXPECT_NE(noEq.err.find("KEY=VALUE"), std::string::npos);
  // A setting that changes what is written: failure reasoning off means
  // nothing is learned on obstacle-first, which needs a learned fact.
  const fs::path d = freshDir("planset");
  const auto off = tasp({"plan", (kProjects / "obstacle-first").string(), "--set",
                         "failure_reasoning=false", "--out", (d / "off").string()});
  const auto on =
      tasp({"plan", (kProjects / "obstacle-first").string(), "--out", (d / "on").string()});
  ASSERT_EQ(on.code, 0) << on.err;
  const json logOn = json::parse(slurp(d / "on" / "log.json"));
  const json logOff = json::parse(slurp(d / "off" / "log.json"));
  EXPECT_FALSE(logOn["learned"].empty());
  EXPECT_TRUE(logOff["learned"].empty()) << "--set failure_reasoning=false took effect";
}

// The report of a fixed results file (tests/data/batch/fixed, its figures
// worked out by hand in its README) is the stored table.
TEST(BatchReport, FixedResultsGiveTheStoredTable) {
  const fs::path fixed = kData / "batch" / "fixed";
  const fs::path d = freshDir("report");
  const auto r = tasp({"batch", "report", fixed.string(), "--html", (d / "r.html").string()});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out, slurp(fixed / "report.txt"));
  const std::string page = slurp(d / "r.html");
  EXPECT_EQ(page.rfind("<!DOCTYPE html>", 0), 0u);
  std::size_t rows = 0;
  for (auto at = page.find("<tr>"); at != std::string::npos; at = page.find("<tr>", at + 1)) ++rows;
  EXPECT_EQ(rows, 5u) << "a header and one row per project x setting";
  EXPECT_NE(page.find("(blocks a b) x2, (blocks c d) x1"), std::string::npos);
}

// Bad batch files: each a located error naming the mistake, nothing run.
TEST(BatchFile, MistakesAreLocatedErrors) {
  const fs::path d = freshDir("diag");
  const std::string p = (kProjects / "panda-sussman").string();
  struct Case {
    std::string text, expected;
  };
  const std::vector<Case> cases{
      {"projects: [" + p + "]\nseeds: 1\noutput: o\ncolour: red\n",
       "b.yaml:4:1: error: unknown key `colour`"},
      {"projects: [" + p + "]\nseeds: 1\noutput: o\nsettings:\n  sample_per_action: [1]\n",
       "b.yaml:5:3: error: unknown planner setting `sample_per_action`"},
      {"projects: [" + p + "]\nseeds: 1\noutput: o\nsettings:\n  samples_per_action: [10, 0]\n",
       "b.yaml:5:28: error: `samples_per_action` must be in [1, 100000], got 0"},
      {"projects: [" + p + "]\nseeds: 1\noutput: o\nsettings:\n  task_planner: [gbfs, nope]\n",
       "b.yaml:5:24: error: `task_planner` must be one of portfolio, gbfs, "},
      {"projects: [" + p + "]\nseeds: 1\noutput: o\nsettings:\n  seed: [1, 2]\n",
       "b.yaml:5:3: error: `seed` is not a setting of the matrix"},
      {"projects: [" + p + "]\nseeds: [1, 9..3]\noutput: o\n",
       "b.yaml:2:12: error: a seed range must be `A..B` with whole numbers A <= B"},
      {"projects: [" + p + "]\nseeds: -4\noutput: o\n", "b.yaml:2:8: error:"},
      {"projects:\n  - no/such/project\nseeds: 1\noutput: o\n",
       "b.yaml:2:5: error: the project `no/such/project` does not exist"},
      {"projects:\n  - '" + (kProjects / "no-such-*").string() + "'\nseeds: 1\noutput: o\n",
       "b.yaml:2:5: error: the pattern"},
      {"projects:\n  - {domain: d.pddl}\nseeds: 1\noutput: o\n",
       "b.yaml:2:5: error: a PDDL task needs `domain` and `problem`; `problem` is missing"},
      {"projects: [" + p + "]\noutput: o\n", "b.yaml:1:1: error: the batch file has no `seeds`"},
      {"projects: [" + p + "]\nseeds: 1..2000000\noutput: o\n",
       "b.yaml:2:8: error: the seed range `1..2000000` holds more than"},
      {"projects: [" + p + "]\nseeds: 1\noutput: o\ntime_limit: -1\n", "b.yaml:4:13: error:"},
      {"projects: [" + p + "]\nseeds: [1\n", "b.yaml:"},
  };
  for (const Case& c : cases) {
    write(d / "b.yaml", c.text);
    const auto r = tasp({"batch", "run", (d / "b.yaml").string()}, 60);
    EXPECT_EQ(r.code, 31) << c.text << r.err;
    EXPECT_NE(r.err.find(c.expected), std::string::npos) << "expected `" << c.expected << "` for\n"
                                                         << c.text << "got:\n"
                                                         << r.err;
    EXPECT_FALSE(fs::exists(d / "o")) << "nothing runs from a bad batch file";
  }
}

}  // namespace
}  // namespace tasp::test

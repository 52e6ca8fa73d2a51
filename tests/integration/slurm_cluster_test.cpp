// `tasp batch slurm` on a real Slurm (issue 19): each test starts a
// single-node cluster of its own from Debian's slurm-wlm and munge, in a
// temporary folder (munged with its own key and socket, slurmctld and
// slurmd on free localhost ports, a generated slurm.conf that SLURM_CONF
// points sbatch, squeue and scancel to), submits a batch through `tasp
// batch slurm`, and shuts the cluster down whatever happened (TearDown).
// It needs root (slurmd starts jobs as their user) and the packages
// (packaging/install-deps.sh); without them it fails saying so, it does
// not skip: CI has both.
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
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
using Clock = std::chrono::steady_clock;
const fs::path kProjects = TASP_PROJECTS;

void write(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

// The program's path from PATH ("" when absent): runProgram execs a path.
std::string which(const std::string& name) {
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "/usr/bin:/bin";
  dirs += ":/usr/sbin:/sbin";
  std::size_t at = 0;
  while (at <= dirs.size()) {
    const std::size_t end = std::min(dirs.find(':', at), dirs.size());
    const fs::path p = fs::path(dirs.substr(at, end - at)) / name;
    if (::access(p.c_str(), X_OK) == 0) return p.string();
    at = end + 1;
  }
  return "";
}

// A localhost TCP port no one listens on now.
int freePort() {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t len = sizeof a;
  int port = -1;
  if (::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0 &&
      ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len) == 0)
    port = ntohs(a.sin_port);
  ::close(fd);
  return port;
}

pid_t pidFrom(const fs::path& pidFile) {
  std::ifstream in(pidFile);
  long pid = 0;
  in >> pid;
  return pid > 1 ? static_cast<pid_t>(pid) : 0;
}

bool alive(pid_t pid) { return pid > 0 && ::kill(pid, 0) == 0; }

// The actions of a kept plan, as their text: "(pick c a)".
std::vector<std::string> actions(const fs::path& out, const std::string& id) {
  std::ifstream in(out / "runs" / id / "plan.json");
  std::vector<std::string> a;
  if (!in) return a;
  const json plan = json::parse(in);
  for (const json& x : plan.at("actions")) a.push_back(x.at("text").get<std::string>());
  return a;
}

class SlurmCluster : public ::testing::Test {
 protected:
  fs::path dir;
  std::string sbatch, squeue, scancel, sinfo, scontrol;

  void SetUp() override {
    ASSERT_EQ(::geteuid(), 0u)
        << "this test starts slurmctld and slurmd, which must run as root to start jobs; "
           "run it as root (CI does)";
    const std::string munged = which("munged"), slurmctld = which("slurmctld"),
                      slurmd = which("slurmd");
    sbatch = which("sbatch");
    squeue = which("squeue");
    scancel = which("scancel");
    sinfo = which("sinfo");
    scontrol = which("scontrol");
    for (const auto& [name, path] :
         std::vector<std::pair<std::string, std::string>>{{"munged", munged},
                                                          {"slurmctld", slurmctld},
                                                          {"slurmd", slurmd},
                                                          {"sbatch", sbatch},
                                                          {"squeue", squeue},
                                                          {"scancel", scancel},
                                                          {"sinfo", sinfo},
                                                          {"scontrol", scontrol}})
      ASSERT_FALSE(path.empty()) << name << " is not installed: install Debian's slurm-wlm and "
                                 << "munge (packaging/install-deps.sh)";

    // A short name: slurmstepd puts Unix sockets in the spool folder, whose
    // paths may not exceed 108 bytes.
    std::string tmpl = (fs::temp_directory_path() / "tasp-slurm-XXXXXX").string();
    ASSERT_NE(::mkdtemp(tmpl.data()), nullptr) << "cannot create a temporary folder";
    dir = tmpl;
    for (const char* d : {"state", "spool", "log", "run", "batch"}) fs::create_directories(dir / d);
    // munge: a key of our own (1 KiB of random bytes, mode 0600) and a
    // socket of our own, so no other munged on the machine is involved.
    {
      std::ifstream rnd("/dev/urandom", std::ios::binary);
      std::string key(1024, '\0');
      rnd.read(key.data(), static_cast<std::streamsize>(key.size()));
      write(dir / "munge.key", key);
      fs::permissions(dir / "munge.key", fs::perms::owner_read | fs::perms::owner_write);
    }
    const fs::path sock = dir / "run" / "munge.sock";
    const std::string d = dir.string();
    // --force: munged refuses a socket folder under /tmp (world-writable,
    // sticky) without it; this folder is ours.
    ASSERT_EQ(std::system((munged + " --force --key-file=" + d +
                           "/munge.key --socket=" + sock.string() + " --pid-file=" + d +
                           "/run/munged.pid --log-file=" + d + "/log/munged.log --seed-file=" + d +
                           "/run/munge.seed >" + d + "/log/munged.out 2>&1")
                              .c_str()),
              0)
        << "munged did not start: " << slurp(dir / "log" / "munged.out")
        << slurp(dir / "log" / "munged.log");

    const int ctldPort = freePort(), slurmdPort = freePort();
    ASSERT_GT(ctldPort, 0);
    ASSERT_GT(slurmdPort, 0);
    ASSERT_NE(ctldPort, slurmdPort);
    const unsigned cpus = std::max(1u, std::thread::hardware_concurrency());
    write(dir / "slurm.conf",
          "ClusterName=tasptest\n"
          "SlurmctldHost=localhost\n"
          "SlurmctldPort=" +
              std::to_string(ctldPort) + "\nSlurmdPort=" + std::to_string(slurmdPort) +
              "\n"
              "SlurmUser=root\nSlurmdUser=root\n"
              "AuthType=auth/munge\nCredType=cred/munge\nAuthInfo=socket=" +
              sock.string() + "\nStateSaveLocation=" + d + "/state\nSlurmdSpoolDir=" + d +
              "/spool\nSlurmctldPidFile=" + d + "/run/slurmctld.pid\nSlurmdPidFile=" + d +
              "/run/slurmd.pid\nSlurmctldLogFile=" + d + "/log/slurmctld.log\nSlurmdLogFile=" + d +
              "/log/slurmd.log\n"
              "ProctrackType=proctrack/linuxproc\nTaskPlugin=task/none\n"
              "SelectType=select/cons_tres\nSelectTypeParameters=CR_CPU\n"
              "SchedulerType=sched/backfill\n"
              // No slurmdbd: sacct has nothing to say; squeue --states=all
              // keeps finished tasks for MinJobAge seconds.
              "AccountingStorageType=accounting_storage/none\n"
              "JobAcctGatherType=jobacct_gather/none\nJobCompType=jobcomp/none\n"
              "MpiDefault=none\nReturnToService=2\nMinJobAge=600\n"
              "NodeName=localhost CPUs=" +
              std::to_string(cpus) +
              " State=UNKNOWN\n"
              "PartitionName=debug Nodes=localhost Default=YES MaxTime=INFINITE State=UP\n");
    ::setenv("SLURM_CONF", (dir / "slurm.conf").c_str(), 1);
    ASSERT_EQ(std::system((slurmctld + " -i >" + d + "/log/slurmctld.out 2>&1").c_str()), 0)
        << "slurmctld did not start: " << slurp(dir / "log" / "slurmctld.out")
        << slurp(dir / "log" / "slurmctld.log");
    ASSERT_EQ(std::system((slurmd + " >" + d + "/log/slurmd.out 2>&1").c_str()), 0)
        << "slurmd did not start: " << slurp(dir / "log" / "slurmd.out")
        << slurp(dir / "log" / "slurmd.log");
    // The node is up once sinfo calls it idle.
    std::string state;
    for (const auto t0 = Clock::now(); Clock::now() - t0 < std::chrono::seconds(30);) {
      state = tool(sinfo, {"--noheader", "--format=%t"}).out;
      if (state.rfind("idle", 0) == 0) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(250));
    }
    ASSERT_EQ(state.rfind("idle", 0), 0u)
        << "the node did not come up within 30 s (sinfo: " << state << ")\nslurmctld.log:\n"
        << slurp(dir / "log" / "slurmctld.log") << "\nslurmd.log:\n"
        << slurp(dir / "log" / "slurmd.log");
  }

  void TearDown() override {
    if (dir.empty()) return;
    if (!scancel.empty() && fs::exists(dir / "run" / "slurmctld.pid")) {
      tool(scancel, {"--user=root"});
      // Let the tasks end before their slurmd does.
      for (const auto t0 = Clock::now(); Clock::now() - t0 < std::chrono::seconds(15);) {
        if (tool(squeue, {"--noheader"}).out.empty()) break;
        std::this_thread::sleep_for(std::chrono::milliseconds(200));
      }
    }
    for (const char* daemon : {"slurmd", "slurmctld", "munged"}) {
      const pid_t pid = pidFrom(dir / "run" / (std::string(daemon) + ".pid"));
      if (!alive(pid)) continue;
      ::kill(pid, SIGTERM);
      const auto t0 = Clock::now();
      while (alive(pid) && Clock::now() - t0 < std::chrono::seconds(10))
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
      if (alive(pid)) ::kill(pid, SIGKILL);
    }
    ::unsetenv("SLURM_CONF");
    if (!HasFailure()) fs::remove_all(dir);  // kept, with its logs, when the test failed
  }

  static BoundedRun tool(const std::string& program, const std::vector<std::string>& args) {
    RunOptions o;
    o.killAfter = 60;
    return runProgram(program, args, o);
  }

  static BoundedRun tasp(const std::vector<std::string>& args) {
    RunOptions o;
    o.killAfter = 120;
    return runProgram(kTasp, args, o);
  }

  // A batch file of two small shipped projects x 2 seeds, kept plans.
  fs::path batchFile(const std::string& name, const std::string& output) {
    const fs::path p = dir / "batch" / (name + ".yaml");
    write(p, "projects:\n  - " + (kProjects / "panda-sussman").string() + "\n  - " +
                 (kProjects / "obstacle-first").string() +
                 "\nseeds: [1, 2]\ntime_limit: 60\nkeep_plans: true\noutput: " + output + "\n");
    return p;
  }

  // Polls `tasp batch status` until it reports every run recorded and no
  // task pending or running, for at most `seconds`.
  std::string waitForBatch(const fs::path& out, std::size_t runs, double seconds) {
    std::string last;
    for (const auto t0 = Clock::now();
         Clock::now() - t0 < std::chrono::duration<double>(seconds);) {
      last = tasp({"batch", "status", out.string()}).out;
      const bool done = last.find("recorded: " + std::to_string(runs) + ",") != std::string::npos;
      if (done && last.find(": pending") == std::string::npos &&
          last.find(": running") == std::string::npos)
        return last;
      std::this_thread::sleep_for(std::chrono::milliseconds(500));
    }
    ADD_FAILURE() << "the batch did not finish within " << seconds << " s; last status:\n"
                  << last << "\nslurmctld.log:\n"
                  << slurp(dir / "log" / "slurmctld.log");
    return last;
  }
};

TEST_F(SlurmCluster, JobArrayResultsEqualALocalRunOfTheSameBatch) {
  const fs::path slurmFile = batchFile("slurm", "out-slurm");
  const fs::path out = dir / "batch" / "out-slurm";
  // --dry-run writes the script and submits nothing.
  const auto dry = tasp({"batch", "slurm", slurmFile.string(), "--dry-run"});
  ASSERT_EQ(dry.code, 0) << dry.err;
  EXPECT_TRUE(fs::exists(out / "slurm" / "job.sh"));
  EXPECT_NE(dry.out.find("sbatch --parsable --array=0-3"), std::string::npos) << dry.out;
  EXPECT_FALSE(fs::exists(out / "slurm" / "jobs.json")) << "a dry run records no job";
  EXPECT_TRUE(tool(squeue, {"--noheader"}).out.empty()) << "a dry run submits nothing";

  // Two tasks of two runs each, one task at a time: both slices of the
  // same array write the same results.jsonl.
  const auto sub =
      tasp({"batch", "slurm", slurmFile.string(), "--tasks", "2", "--array-limit", "1"});
  ASSERT_EQ(sub.code, 0) << sub.err;
  const json jobs = json::parse(slurp(out / "slurm" / "jobs.json"));
  ASSERT_EQ(jobs.at("jobs").size(), 1u);
  const std::string jobId = jobs["jobs"][0]["job_id"].get<std::string>();
  EXPECT_EQ(jobs["jobs"][0]["tasks"], json::array({0, 1}));
  EXPECT_NE(sub.out.find("submitted job " + jobId), std::string::npos) << sub.out;
  // Slurm knows the job under the id tasp recorded.
  EXPECT_NE(tool(squeue, {"--noheader", "--states=all", "--jobs=" + jobId, "--format=%F"})
                .out.find(jobId),
            std::string::npos);

  const std::string status = waitForBatch(out, 4, 100);
  EXPECT_NE(status.find("runs: 4, recorded: 4, missing: 0"), std::string::npos) << status;
  EXPECT_NE(status.find("task 0 (runs 1-2): completed, 0 missing"), std::string::npos) << status;
  EXPECT_NE(status.find("task 1 (runs 3-4): completed, 0 missing"), std::string::npos) << status;
  // Each task ran its own slice (its log names it).
  EXPECT_NE(slurp(out / "slurm" / ("task-" + jobId + "_0.log")).find("slice 0/2"),
            std::string::npos);
  EXPECT_NE(slurp(out / "slurm" / ("task-" + jobId + "_1.log")).find("slice 1/2"),
            std::string::npos);

  // The same batch on the local pool.
  const fs::path localFile = batchFile("local", "out-local");
  const auto local = tasp({"batch", "run", localFile.string(), "-j", "2"});
  ASSERT_EQ(local.code, 0) << local.err;
  const auto viaSlurm = byId(batchResults(out));
  const auto here = byId(batchResults(dir / "batch" / "out-local"));
  ASSERT_EQ(viaSlurm.size(), 4u);
  ASSERT_EQ(here.size(), 4u);
  for (const auto& [id, h] : here) {
    ASSERT_TRUE(viaSlurm.count(id)) << id << " was not run through Slurm";
    const json& s = viaSlurm.at(id);
    EXPECT_EQ(s["status"], "ok") << s.dump();
    for (const char* k : {"status", "plan_length", "verify", "learned", "task_plans", "attempts",
                          "seed", "settings", "project"})
      EXPECT_EQ(s[k], h[k]) << id << ": " << k;
    const auto a = actions(out, id);
    EXPECT_FALSE(a.empty()) << id;
    EXPECT_EQ(a, actions(dir / "batch" / "out-local", id)) << id << ": the plans differ";
  }
  const auto collected = tasp({"batch", "collect", out.string()});
  ASSERT_EQ(collected.code, 0) << collected.err;
  EXPECT_EQ(json::parse(collected.out).size(), 4u);
}

TEST_F(SlurmCluster, CancelledTasksAreShownAndResumeSubmitsOnlyTheMissingSlices) {
  const fs::path file = batchFile("b", "out");
  const fs::path out = dir / "batch" / "out";
  // A partition that is down holds the tasks pending, so they are cancelled
  // before any of them ran, whatever the machine's speed.
  ASSERT_EQ(tool(scontrol, {"update", "PartitionName=debug", "State=DOWN"}).code, 0);
  const auto sub = tasp({"batch", "slurm", file.string(), "--tasks", "2"});
  ASSERT_EQ(sub.code, 0) << sub.err;
  const auto pending = tasp({"batch", "status", out.string()});
  EXPECT_NE(pending.out.find("task 0 (runs 1-2): pending, 2 missing"), std::string::npos)
      << pending.out;
  // A second submission of a batch with jobs is refused without --resume.
  const auto twice = tasp({"batch", "slurm", file.string(), "--tasks", "2"});
  EXPECT_NE(twice.code, 0);
  EXPECT_NE(twice.err.find("--resume"), std::string::npos) << twice.err;
  // --resume while both tasks are still queued submits nothing.
  const auto early = tasp({"batch", "slurm", file.string(), "--resume"});
  EXPECT_EQ(early.code, 0) << early.err;
  EXPECT_NE(early.err.find("nothing to submit"), std::string::npos) << early.err;

  const auto cancel = tasp({"batch", "cancel", out.string()});
  ASSERT_EQ(cancel.code, 0) << cancel.err;
  std::string status;
  for (const auto t0 = Clock::now(); Clock::now() - t0 < std::chrono::seconds(20);) {
    status = tasp({"batch", "status", out.string()}).out;
    if (status.find(": pending") == std::string::npos) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  EXPECT_NE(status.find("task 0 (runs 1-2): cancelled, 2 missing: resumable"), std::string::npos)
      << status;
  EXPECT_NE(status.find("task 1 (runs 3-4): cancelled, 2 missing: resumable"), std::string::npos)
      << status;
  EXPECT_NE(status.find("missing: 4"), std::string::npos) << status;

  // Slice 0 done on this machine instead; --resume then submits slice 1 only.
  const auto slice0 = tasp({"batch", "run", file.string(), "--slice", "0/2", "--resume"});
  ASSERT_EQ(slice0.code, 0) << slice0.err;
  EXPECT_EQ(batchResults(out).size(), 2u);
  ASSERT_EQ(tool(scontrol, {"update", "PartitionName=debug", "State=UP"}).code, 0);
  const auto resume = tasp({"batch", "slurm", file.string(), "--resume"});
  ASSERT_EQ(resume.code, 0) << resume.err;
  const json jobs = json::parse(slurp(out / "slurm" / "jobs.json"));
  ASSERT_EQ(jobs.at("jobs").size(), 2u);
  EXPECT_EQ(jobs["jobs"][1]["tasks"], json::array({1})) << "slice 0 was recorded already";
  EXPECT_EQ(jobs["jobs"][1]["slices"], 2);

  status = waitForBatch(out, 4, 100);
  const std::string second = jobs["jobs"][1]["job_id"].get<std::string>();
  EXPECT_NE(status.find("slurm job " + second), std::string::npos) << status;
  EXPECT_EQ(status.find("resumable"), std::string::npos) << status;
  const auto rs = batchResults(out);
  EXPECT_EQ(rs.size(), 4u) << "no run recorded twice";
  std::set<std::string> ids;
  for (const json& r : rs) {
    ids.insert(r["id"].get<std::string>());
    EXPECT_EQ(r["status"], "ok") << r.dump();
  }
  EXPECT_EQ(ids.size(), 4u);
}

}  // namespace
}  // namespace tasp::test

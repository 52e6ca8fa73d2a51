// See pool.hpp. One process per run, started with fork/exec: the run is
// its own process group (the pool's Ctrl-C is the pool's to handle, and a
// kill reaches what a wrapper started too), its memory limit is RLIMIT_AS
// set between fork and exec, and its time limit is given to it (it stops
// itself and reports its timings) and enforced on the wall clock: SIGTERM
// `grace` seconds after the limit, SIGKILL `killAfterTerm` seconds later.
#include "tasp/batch/pool.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <thread>

#include "tasp/common/files.hpp"

namespace tasp::batch {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;
using Clock = std::chrono::steady_clock;

// Exit codes of `tasp` (app/cli/exit_codes.hpp) the pool tells apart.
constexpr int kExitTimeLimit = 20, kExitMemoryLimit = 21, kExitCancelled = 22, kExitUsage = 30,
              kExitInput = 31, kExitCannotStart = 127;
constexpr std::size_t kMaxOutputFileBytes = std::size_t{256} << 20;

std::string number(double v) {
  std::ostringstream o;
  o.precision(15);
  o << v;
  return o.str();
}

struct Running {
  const Run* run = nullptr;
  pid_t pid = -1;
  Clock::time_point start;
  std::string folder;
  bool timedOut = false;  // the pool ended it for its time limit
  std::optional<Clock::time_point> termSentAt;
};

std::optional<json> readJson(const fs::path& p) {
  FileText f = readRegularFile(p.string(), kMaxOutputFileBytes);
  if (!f.text) return std::nullopt;
  try {
    return json::parse(*f.text);
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

// What a failed run said: its first error line, else its last line.
std::string whatItSaid(const fs::path& p) {
  FileText f = readRegularFile(p.string(), kMaxOutputFileBytes);
  if (!f.text) return "";
  std::istringstream in(*f.text);
  std::string line, last, firstError;
  while (std::getline(in, line)) {
    if (line.find_first_not_of(" \t\r") != std::string::npos) last = line;
    if (firstError.empty() && line.find("error:") != std::string::npos) firstError = line;
  }
  return tasp::printable(firstError.empty() ? last : firstError, 300);
}

// What the run wrote into its folder: timings, plan length, learned facts.
void readOutputs(const Task& task, const fs::path& folder, RunRecord& r) {
  if (task.kind == Task::Kind::Pddl) {
    FileText f = readRegularFile((folder / "plan.txt").string(), kMaxOutputFileBytes);
    if (f.text && r.exitCode == 0) {
      std::istringstream in(*f.text);
      std::string line;
      std::size_t n = 0;
      while (std::getline(in, line))
        if (line.find('(') != std::string::npos && line.find_first_not_of(" \t") == line.find('('))
          ++n;
      r.planLength = n;
    }
    return;
  }
  if (auto log = readJson(folder / "log.json")) {
    try {
      const json& t = log->at("timings");
      r.total = t.at("total").get<double>();
      r.taskPlanning = t.at("task_planning").get<double>();
      r.refinement = t.at("refinement").get<double>();
      r.explanation = t.at("explanation").get<double>();
      r.taskPlans = log->at("task_plans").size();
      r.attempts = log->at("attempts").size();
      for (const json& l : log->at("learned")) r.learned.push_back(l.at("fact").get<std::string>());
    } catch (const std::exception&) {
      r.message = "log.json is not a refinement log";
    }
  }
  if (auto plan = readJson(folder / "plan.json")) {
    if (plan->contains("actions") && (*plan)["actions"].is_array())
      r.planLength = (*plan)["actions"].size();
  }
  if (auto status = readJson(folder / "status.json")) {
    const std::string s = status->value("status", "");
    if (s == "check-failed")
      r.verified = false;
    else if (r.exitCode == 0 && status->value("plan", false))
      r.verified = true;
  }
}

RunRecord finishRecord(const BatchFile& file, const Running& job, int status, const rusage& ru,
                       double wall) {
  const Run& run = *job.run;
  const Task& task = file.tasks[run.task];
  RunRecord r;
  r.id = run.id;
  r.kind = task.kind == Task::Kind::Pddl ? "pddl" : "project";
  r.project = task.kind == Task::Kind::Pddl ? task.problem : task.project;
  r.domain = task.domain;
  r.label = task.label;
  r.seed = run.seed;
  r.settings = run.settings;
  r.peakMemoryKb = ru.ru_maxrss;
  r.wallSeconds = wall;
  if (WIFEXITED(status)) r.exitCode = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) r.signal = WTERMSIG(status);
  if (job.timedOut) {
    r.status = RunStatus::Timeout;
  } else if (r.signal != 0) {
    r.status = RunStatus::Crash;
  } else {
    switch (*r.exitCode) {
      case 0: r.status = RunStatus::Ok; break;
      case kExitTimeLimit: r.status = RunStatus::Timeout; break;
      case kExitMemoryLimit: r.status = RunStatus::Memory; break;
      case kExitUsage:
      case kExitInput: r.status = RunStatus::BadInput; break;
      default: r.status = RunStatus::Failed; break;
    }
  }
  readOutputs(task, job.folder, r);
  if (r.status != RunStatus::Ok) {
    std::string why = whatItSaid(fs::path(job.folder) / "stderr.txt");
    if (job.timedOut)
      why = "killed after the time limit of " + number(file.timeLimit) + " s" +
            (why.empty() ? "" : "; last said: " + why);
    else if (r.signal != 0)
      why = std::string("ended by signal ") + std::to_string(r.signal) + " (" +
            ::strsignal(r.signal) + ")" + (why.empty() ? "" : "; last said: " + why);
    else if (r.exitCode == kExitCannotStart && why.empty())
      why = "the run could not be started";
    else if (r.exitCode == kExitCancelled && why.empty())
      why = "cancelled from outside the batch";
    if (r.message.empty()) r.message = why;
  }
  return r;
}

std::string writeLine(int fd, const std::string& line) {
  // One write of the whole line: O_APPEND makes it land after every other
  // complete line, even from another process (a Slurm task) on the folder.
  const ssize_t n = ::write(fd, line.data(), line.size());
  if (n != static_cast<ssize_t>(line.size()))
    return std::string("cannot append to results.jsonl: ") +
           (n < 0 ? std::strerror(errno) : "short write");
  return "";
}

void killGroup(pid_t pid, int sig) {
  if (pid > 0) ::kill(-pid, sig);
}

}  // namespace

std::vector<std::string> runArguments(const BatchFile& file, const Run& run,
                                      const std::string& runFolder) {
  const Task& task = file.tasks[run.task];
  std::vector<std::string> a;
  if (task.kind == Task::Kind::Pddl) {
    a = {"solve",        task.domain,
         task.problem,   "--quiet",
         "--time-limit", number(file.timeLimit),
         "--plan-file",  (fs::path(runFolder) / "plan.txt").string()};
    for (const auto& [k, v] : run.settings)
      if (k == "task_planner") a.insert(a.end(), {"--planner", v});
  } else {
    a = {"plan",         task.project,           "--seed", std::to_string(run.seed),
         "--time-limit", number(file.timeLimit), "--out",  runFolder};
    for (const auto& [k, v] : run.settings) a.insert(a.end(), {"--set", k + "=" + v});
  }
  if (file.memoryLimitMb > 0) a.insert(a.end(), {"--memory-limit", number(file.memoryLimitMb)});
  return a;
}

PoolResult runPool(const BatchFile& file, const PoolOptions& o) {
  PoolResult result;
  const fs::path out(file.output);
  std::error_code ec;
  fs::create_directories(out / "runs", ec);
  if (ec) {
    result.error = "cannot create the output folder " + out.string() + ": " + ec.message();
    return result;
  }
  // One pool per output folder at a time, or one per slice: a whole-batch
  // pool holds .pool.lock exclusively; a slice's pool (a Slurm array task,
  // several of which may share a node) holds it shared and its own slice's
  // lock exclusively. Results from several pools meet in results.jsonl
  // through single O_APPEND writes of whole lines and distinct run ids.
  const bool slice = o.first > 0 || o.count > 0;
  auto lock = [&](const fs::path& p, int how) {
    const int fd = ::open(p.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd >= 0 && ::flock(fd, how | LOCK_NB) == 0) return fd;
    if (fd >= 0) ::close(fd);
    return -1;
  };
  struct CloseLocks {
    std::vector<int> fds;
    ~CloseLocks() {
      for (int fd : fds) ::close(fd);
    }
  } locks;
  const int batchLock = lock(out / ".pool.lock", slice ? LOCK_SH : LOCK_EX);
  const int sliceLock = batchLock < 0 || !slice
                            ? batchLock
                            : lock(out / (".pool-" + std::to_string(o.first) + "-" +
                                          std::to_string(o.count) + ".lock"),
                                   LOCK_EX);
  for (int fd : {batchLock, sliceLock})
    if (fd >= 0 && (locks.fds.empty() || locks.fds.back() != fd)) locks.fds.push_back(fd);
  if (batchLock < 0 || sliceLock < 0) {
    result.error = std::string("another `tasp batch run` is writing ") +
                   (slice ? "these runs of " : "") + out.string();
    return result;
  }

  const std::vector<Run> all = expandRuns(file);
  if (std::string why = writeFileAtomically((out / "runs.json").string(), manifestJson(file, all));
      !why.empty()) {
    result.error = why;
    return result;
  }
  std::size_t first = std::min(o.first, all.size());
  std::size_t last = o.count == 0 ? all.size() : std::min(all.size(), first + o.count);

  const std::string resultsPath = (out / "results.jsonl").string();
  const ResultsFile existing = readResults(resultsPath);
  if (!existing.errors.empty()) {
    result.error = existing.errors.front();
    return result;
  }
  std::set<std::string> done;
  for (const RunRecord& r : existing.records) done.insert(r.id);
  std::vector<const Run*> pending;
  std::size_t already = 0;
  for (std::size_t i = first; i < last; ++i) {
    if (done.count(all[i].id)) {
      ++already;
      continue;
    }
    pending.push_back(&all[i]);
  }
  if (already > 0 && !o.resume) {
    result.error = out.string() + " already holds the results of " + std::to_string(already) +
                   " of these runs; --resume runs the others, or choose another output folder";
    return result;
  }
  result.skipped = already;

  const int resultsFd =
      ::open(resultsPath.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0644);
  if (resultsFd < 0) {
    result.error = "cannot open " + resultsPath + ": " + std::strerror(errno);
    return result;
  }
  struct CloseResults {
    int fd;
    ~CloseResults() { ::close(fd); }
  } closeResults{resultsFd};

  const bool keep = o.keepPlans || file.keepPlans;
  const int jobs = std::max(1, o.jobs);
  const auto t0 = Clock::now();
  PoolProgress progress;
  progress.total = pending.size();
  progress.skipped = already;
  std::vector<Running> running;
  std::size_t next = 0;

  auto start = [&](const Run& run) -> std::string {
    Running job;
    job.run = &run;
    job.folder = (out / "runs" / run.id).string();
    fs::remove_all(job.folder, ec);
    fs::create_directories(job.folder, ec);
    if (ec) return "cannot create " + job.folder + ": " + ec.message();
    std::vector<std::string> words = file.wrapper;
    words.push_back(o.taspExecutable);
    for (auto& w : runArguments(file, run, job.folder)) words.push_back(std::move(w));
    std::vector<char*> argv;
    for (auto& w : words) argv.push_back(w.data());
    argv.push_back(nullptr);
    const int outFd = ::open((fs::path(job.folder) / "stdout.txt").c_str(),
                             O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    const int errFd = ::open((fs::path(job.folder) / "stderr.txt").c_str(),
                             O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    const int inFd = ::open("/dev/null", O_RDONLY | O_CLOEXEC);
    if (outFd < 0 || errFd < 0 || inFd < 0) {
      for (int fd : {outFd, errFd, inFd})
        if (fd >= 0) ::close(fd);
      return "cannot create the output files in " + job.folder + ": " + std::strerror(errno);
    }
    const rlim_t limit = static_cast<rlim_t>(file.memoryLimitMb * 1024.0 * 1024.0);
    job.start = Clock::now();
    const pid_t parent = ::getpid();
    const pid_t pid = ::fork();
    if (pid == 0) {
      // Only async-signal-safe calls from here to exec.
      ::setpgid(0, 0);
      // A pool that dies (killed, or a second Ctrl-C) takes its runs along.
      ::prctl(PR_SET_PDEATHSIG, SIGKILL);
      if (::getppid() != parent) ::_exit(kExitCannotStart);
      ::dup2(inFd, 0);
      ::dup2(outFd, 1);
      ::dup2(errFd, 2);
      ::signal(SIGINT, SIG_DFL);
      ::signal(SIGTERM, SIG_DFL);
      if (limit > 0) {
        const rlimit lim{limit, limit};
        ::setrlimit(RLIMIT_AS, &lim);
      }
      ::execvp(argv[0], argv.data());
      const char msg[] = "tasp batch: the run could not be started (exec failed)\n";
      [[maybe_unused]] const ssize_t n = ::write(2, msg, sizeof msg - 1);
      ::_exit(kExitCannotStart);
    }
    ::close(outFd);
    ::close(errFd);
    ::close(inFd);
    if (pid < 0) return std::string("cannot start a run: fork failed: ") + std::strerror(errno);
    ::setpgid(pid, pid);  // also here: whichever of the two runs first
    job.pid = pid;
    running.push_back(std::move(job));
    return "";
  };

  auto stopAll = [&]() {
    for (Running& j : running) killGroup(j.pid, SIGTERM);
    const auto termAt = Clock::now();
    while (!running.empty()) {
      for (auto it = running.begin(); it != running.end();) {
        int status = 0;
        if (::waitpid(it->pid, &status, WNOHANG) == it->pid) {
          killGroup(it->pid, SIGKILL);
          fs::remove_all(it->folder, ec);  // nothing half-done stays behind
          it = running.erase(it);
        } else {
          ++it;
        }
      }
      if (Clock::now() - termAt > std::chrono::duration<double>(o.killAfterTerm))
        for (Running& j : running) killGroup(j.pid, SIGKILL);
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  };

  for (;;) {
    if (o.stop.stopRequested()) {
      stopAll();
      result.stopped = true;
      break;
    }
    while (static_cast<int>(running.size()) < jobs && next < pending.size()) {
      if (std::string why = start(*pending[next]); !why.empty()) {
        result.error = why;
        stopAll();
        return result;
      }
      ++next;
    }
    if (running.empty()) break;
    bool reaped = false;
    for (auto it = running.begin(); it != running.end();) {
      const auto now = Clock::now();
      const double elapsed = std::chrono::duration<double>(now - it->start).count();
      int status = 0;
      rusage ru{};
      if (::wait4(it->pid, &status, WNOHANG, &ru) == it->pid) {
        killGroup(it->pid, SIGKILL);  // whatever the run left running
        const RunRecord rec = finishRecord(file, *it, status, ru, elapsed);
        if (!keep) fs::remove_all(it->folder, ec);
        if (std::string why = writeLine(resultsFd, recordJson(rec) + "\n"); !why.empty()) {
          result.error = why;
          it = running.erase(it);
          stopAll();
          return result;
        }
        ++result.ran;
        ++progress.done;
        if (rec.status != RunStatus::Ok) {
          ++result.failures;
          ++progress.failures;
        }
        progress.elapsed = std::chrono::duration<double>(Clock::now() - t0).count();
        progress.finished = &rec;
        if (o.progress) o.progress(progress);
        progress.finished = nullptr;
        it = running.erase(it);
        reaped = true;
        continue;
      }
      if (!it->termSentAt && elapsed > file.timeLimit + o.grace) {
        it->timedOut = true;
        it->termSentAt = now;
        killGroup(it->pid, SIGTERM);
      } else if (it->termSentAt &&
                 now - *it->termSentAt > std::chrono::duration<double>(o.killAfterTerm)) {
        killGroup(it->pid, SIGKILL);
      }
      ++it;
    }
    if (!reaped) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return result;
}

}  // namespace tasp::batch

// See batch_slurm_command.hpp. Slurm's programs run through
// skills::runProcess (argument vectors, a time limit, bounded output); the
// job script, the slices and the parsing of what the programs print are
// core/batch's (slurm.hpp).
#include "batch_slurm_command.hpp"

#include <sys/stat.h>

#include <algorithm>
#include <cctype>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <map>

#include "batch_command.hpp"
#include "exit_codes.hpp"
#include "plan_commands.hpp"
#include "tasp/batch/batch_file.hpp"
#include "tasp/batch/slurm.hpp"
#include "tasp/common/files.hpp"
#include "tasp/project/trust.hpp"
#include "tasp/skills/external.hpp"

namespace tasp::cli {
namespace {

namespace fs = std::filesystem;

// sbatch and friends answer in well under a second; a controller that is
// down makes them retry for a while, which this bounds.
constexpr double kToolSeconds = 60;
// sbatch refuses larger arrays by default (MaxArraySize 1001).
constexpr std::size_t kDefaultMaxTasks = 1000;

struct ToolRun {
  bool ok = false;  // it ran and exited 0
  std::string out;  // its stdout
  std::string why;  // when not ok: what went wrong, for people
};

ToolRun runTool(const std::string& program, const std::vector<std::string>& args) {
  const skills::ProcessResult p = skills::runProcess(program, args, "", kToolSeconds, "");
  ToolRun r;
  r.out = p.out;
  if (p.status == skills::ProcessResult::Status::Exited && p.exitCode == 0) {
    r.ok = true;
    return r;
  }
  if (p.status == skills::ProcessResult::Status::SpawnFailed) {
    r.why = program + " could not be started (" + p.message + "): is Slurm installed here?";
    return r;
  }
  std::string said = tasp::printable(p.err.empty() ? p.out : p.err, 400);
  while (!said.empty() && (said.back() == '\n' || said.back() == ' ')) said.pop_back();
  r.why = program + " " + p.message + (said.empty() ? "" : ": " + said);
  return r;
}

std::string utcNow() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  ::gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

std::string selfExecutable() {
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("/proc/self/exe") : p.string();
}

// A Slurm file name pattern that names `path` itself ('%' starts a
// replacement there: "%%" is a '%'), with the task's "%A_%a" added.
std::string logPattern(const fs::path& dir) {
  std::string d;
  for (char c : dir.string()) d += c == '%' ? std::string("%%") : std::string(1, c);
  return d + "/task-%A_%a.log";
}

// The states Slurm still knows of one job's array tasks: squeue (while the
// controller remembers the job), then sacct (where accounting is kept).
struct JobStates {
  std::map<std::size_t, std::string> states;  // task index -> Slurm's state name
  std::vector<std::string> notes;             // why a source said nothing
};

JobStates jobStates(const batch::SlurmJob& job) {
  JobStates js;
  const ToolRun q = runTool(
      "squeue", {"--noheader", "--array", "--states=all", "--jobs=" + job.id, "--format=%K|%T"});
  if (q.ok)
    js.states = batch::parseSqueueStates(q.out);
  else
    js.notes.push_back(q.why);
  const bool allKnown = std::all_of(job.indices.begin(), job.indices.end(),
                                    [&](std::size_t i) { return js.states.count(i) > 0; });
  if (allKnown) return js;
  const ToolRun a = runTool("sacct", {"--noheader", "--parsable2", "--allocations",
                                      "--jobs=" + job.id, "--format=JobID,State"});
  if (a.ok) {
    for (const auto& [i, s] : batch::parseSacctStates(a.out, job.id)) js.states.emplace(i, s);
  } else {
    js.notes.push_back(a.why);
  }
  return js;
}

bool active(batch::TaskState s) {
  return s == batch::TaskState::Pending || s == batch::TaskState::Running;
}

std::string runRange(const batch::Slice& s) {
  if (s.count == 0) return "no runs";
  if (s.count == 1) return "run " + std::to_string(s.first + 1);
  return "runs " + std::to_string(s.first + 1) + "-" + std::to_string(s.first + s.count);
}

}  // namespace

int runBatchSlurm(const BatchSlurmOptions& o) {
  const std::string batchPath = fs::absolute(o.file).lexically_normal().string();
  const batch::LoadedBatch lb = batch::loadBatchFile(batchPath, plannerChoices);
  if (!lb.diagnostics.empty()) std::cerr << lb.diagnostics.formatAll();
  if (!lb.file) return kInputError;
  const batch::BatchFile& file = *lb.file;
  if (const int code = checkWrapperAllowed(o.file, file.wrapper, o.allowPrograms); code != 0)
    return code;

  const fs::path out(file.output), slurmDir = out / "slurm";
  std::error_code ec;
  fs::create_directories(slurmDir, ec);
  if (ec) {
    std::cerr << "tasp batch slurm: error: cannot create " << slurmDir.string() << ": "
              << ec.message() << "\n";
    return kOutputError;
  }
  const std::string jobsPath = (slurmDir / "jobs.json").string();
  batch::SlurmJobs jobs = batch::readSlurmJobs(jobsPath);
  if (!jobs.error.empty()) {
    std::cerr << "tasp batch slurm: error: " << jobs.error << "\n";
    return kInputError;
  }
  const batch::ResultsFile rf = batch::readResults((out / "results.jsonl").string());
  if (!rf.errors.empty()) {
    for (const auto& e : rf.errors) std::cerr << e << "\n";
    return kInputError;
  }
  std::set<std::string> recorded;
  for (const auto& r : rf.records) recorded.insert(r.id);

  const std::vector<batch::Run> runs = batch::expandRuns(file);
  const int cpus = std::max(1, o.cpusPerTask);
  std::size_t parts = 0;
  if (!jobs.jobs.empty()) {
    parts = jobs.jobs.back().slices;  // the cut the earlier tasks ran
    if (o.tasks > 0 && static_cast<std::size_t>(o.tasks) != parts) {
      std::cerr << "tasp batch slurm: error: this batch was submitted in " << parts
                << " slices; --tasks must stay " << parts << " (or use another output folder)\n";
      return kUsageError;
    }
  } else if (o.tasks > 0) {
    parts = static_cast<std::size_t>(o.tasks);
  } else {
    parts = std::min(kDefaultMaxTasks, (runs.size() + cpus - 1) / cpus);
  }
  const std::vector<batch::Slice> cut = batch::slices(runs.size(), parts);
  parts = cut.size();

  if (!o.resume && (!recorded.empty() || !jobs.jobs.empty())) {
    std::cerr << "tasp batch slurm: error: " << out.string() << " already holds "
              << (jobs.jobs.empty() ? "results" : "Slurm jobs") << " of this batch; --resume "
              << "submits the runs not recorded, or choose another output folder\n";
    return kUsageError;
  }
  // The slices to submit: all, or (--resume) those with runs missing whose
  // tasks Slurm is not still running or about to run.
  std::vector<std::size_t> indices;
  std::set<std::size_t> busy;
  if (o.resume)
    for (const batch::SlurmJob& job : jobs.jobs) {
      const JobStates js = jobStates(job);
      if (js.states.empty())
        for (const std::string& n : js.notes)
          std::cerr << "tasp batch slurm: warning: cannot tell whether job " << job.id
                    << " still runs: " << n << "\n";
      for (const auto& [i, s] : js.states)
        if (active(batch::taskStateFromSlurm(s)) &&
            std::find(job.indices.begin(), job.indices.end(), i) != job.indices.end())
          busy.insert(i);
    }
  for (std::size_t i = 0; i < cut.size(); ++i) {
    bool missing = false;
    for (std::size_t k = cut[i].first; k < cut[i].first + cut[i].count; ++k)
      missing = missing || !recorded.count(runs[k].id);
    if (!missing) continue;
    if (busy.count(i)) {
      std::cerr << "tasp batch slurm: slice " << i << " is still pending or running: not "
                << "submitted again\n";
      continue;
    }
    indices.push_back(i);
  }
  if (indices.empty()) {
    std::cerr << "tasp batch slurm: nothing to submit: every run of " << batchPath
              << " is recorded or still queued\n";
    return kSuccess;
  }

  if (std::string why =
          writeFileAtomically((out / "runs.json").string(), batch::manifestJson(file, runs));
      !why.empty()) {
    std::cerr << "tasp batch slurm: error: " << why << "\n";
    return kOutputError;
  }
  batch::SlurmScript spec;
  spec.tasp = selfExecutable();
  spec.batchFile = batchPath;
  spec.slices = parts;
  spec.jobsPerTask = cpus;
  spec.allowPrograms = !file.wrapper.empty();  // allowed here, above
  std::string scriptError;
  const std::string script = batch::slurmJobScript(spec, scriptError);
  if (script.empty()) {
    std::cerr << "tasp batch slurm: error: " << scriptError << "\n";
    return kInputError;
  }
  const fs::path scriptPath = slurmDir / "job.sh";
  if (std::string why = writeFileAtomically(scriptPath.string(), script); !why.empty()) {
    std::cerr << "tasp batch slurm: error: " << why << "\n";
    return kOutputError;
  }
  ::chmod(scriptPath.c_str(), 0755);

  std::size_t largest = 0;
  for (std::size_t i : indices) largest = std::max(largest, cut[i].count);
  std::vector<std::string> args = {
      "--parsable",
      "--array=" + batch::arraySpec(indices, o.arrayLimit),
      "--job-name=tasp-batch",
      "--output=" + logPattern(slurmDir),
      "--cpus-per-task=" + std::to_string(cpus),
      "--time=" + std::to_string(batch::taskMinutes(largest, cpus, file.timeLimit))};
  if (!o.partition.empty()) args.push_back("--partition=" + o.partition);
  args.push_back(scriptPath.string());

  std::string commandLine = "sbatch";
  for (const auto& a : args) commandLine += " " + batch::shellWord(a).value_or(a);
  if (o.dryRun) {
    std::cout << "wrote " << scriptPath.string() << "\n"
              << "would submit " << indices.size() << " of " << parts << " slices (" << runs.size()
              << " runs):\n  " << commandLine << "\n";
    return kSuccess;
  }
  const ToolRun sb = runTool("sbatch", args);
  if (!sb.ok) {
    std::cerr << "tasp batch slurm: error: nothing submitted: " << sb.why << "\n";
    return kOutputError;
  }
  // --parsable: "ID" or "ID;CLUSTER".
  std::string id = sb.out.substr(0, sb.out.find_first_of(";\n"));
  if (id.empty() || id.find_first_not_of("0123456789") != std::string::npos) {
    std::cerr << "tasp batch slurm: error: sbatch printed no job id: "
              << tasp::printable(sb.out, 200) << "\n";
    return kOutputError;
  }
  batch::SlurmJob job;
  job.id = id;
  job.slices = parts;
  job.indices = indices;
  job.submitted = utcNow();
  job.sbatch = args;
  jobs.jobs.push_back(job);
  if (std::string why = writeFileAtomically(jobsPath, batch::slurmJobsJson(jobs)); !why.empty()) {
    std::cerr << "tasp batch slurm: error: job " << id << " was submitted, but " << why << "\n";
    return kOutputError;
  }
  std::cout << "submitted job " << id << ": " << indices.size() << " tasks (slices of " << parts
            << ", " << runs.size() << " runs); `tasp batch status " << out.string()
            << "` shows them\n";
  return kSuccess;
}

int runBatchCancel(const std::string& out) {
  const std::string jobsPath = (fs::path(out) / "slurm" / "jobs.json").string();
  if (!fs::exists(jobsPath)) {
    std::cerr << "tasp batch cancel: error: " << out << " holds no Slurm jobs (slurm/jobs.json)\n";
    return kInputError;
  }
  const batch::SlurmJobs jobs = batch::readSlurmJobs(jobsPath);
  if (!jobs.error.empty()) {
    std::cerr << "tasp batch cancel: error: " << jobs.error << "\n";
    return kInputError;
  }
  std::vector<std::string> ids;
  for (const batch::SlurmJob& job : jobs.jobs) {
    const JobStates js = jobStates(job);
    for (const std::string& n : js.notes) std::cerr << "tasp batch cancel: " << n << "\n";
    const bool any = std::any_of(js.states.begin(), js.states.end(), [](const auto& e) {
      return active(batch::taskStateFromSlurm(e.second));
    });
    if (any) ids.push_back(job.id);
  }
  if (ids.empty()) {
    std::cout << "no job of " << out << " is pending or running\n";
    return kSuccess;
  }
  const ToolRun sc = runTool("scancel", ids);
  if (!sc.ok) {
    std::cerr << "tasp batch cancel: error: " << sc.why << "\n";
    return kOutputError;
  }
  for (const auto& id : ids) std::cout << "cancelled job " << id << "\n";
  return kSuccess;
}

bool printSlurmStatus(const std::string& out, const batch::Manifest& manifest,
                      const std::set<std::string>& recorded, std::ostream& os) {
  const std::string jobsPath = (fs::path(out) / "slurm" / "jobs.json").string();
  if (!fs::exists(jobsPath)) return true;
  const batch::SlurmJobs jobs = batch::readSlurmJobs(jobsPath);
  if (!jobs.error.empty()) {
    std::cerr << "tasp batch status: error: " << jobs.error << "\n";
    return false;
  }
  std::set<std::size_t> resumable;
  std::map<std::size_t, const batch::SlurmJob*> latest;  // the last job that ran each slice
  for (const batch::SlurmJob& job : jobs.jobs)
    for (std::size_t i : job.indices) latest[i] = &job;
  for (const batch::SlurmJob& job : jobs.jobs) {
    const std::vector<batch::Slice> cut = batch::slices(manifest.runs.size(), job.slices);
    const JobStates js = jobStates(job);
    os << "slurm job " << job.id << ": " << job.indices.size() << " tasks (slices of " << job.slices
       << "), submitted " << job.submitted << "\n";
    for (const std::string& n : js.notes) os << "  (" << n << ")\n";
    for (std::size_t i : job.indices) {
      const batch::Slice s = i < cut.size() ? cut[i] : batch::Slice{};
      std::size_t missing = 0;
      for (std::size_t k = s.first; k < s.first + s.count && k < manifest.runs.size(); ++k)
        missing += recorded.count(manifest.runs[k].id) ? 0 : 1;
      os << "  task " << i << " (" << runRange(s) << "): ";
      const auto it = js.states.find(i);
      batch::TaskState state = batch::TaskState::Unknown;
      if (it != js.states.end()) {
        state = batch::taskStateFromSlurm(it->second);
        std::string raw = it->second;
        for (char& c : raw) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        os << batch::toString(state)
           << (raw == batch::toString(state) ? "" : " (" + it->second + ")");
      } else {
        // Slurm no longer knows it (and keeps no accounting): its slice's
        // results say what it did.
        os << (missing == 0 ? "completed (all its runs recorded)" : "ended (not known to Slurm)");
      }
      os << ", " << missing << " missing";
      if (missing > 0 && !active(state)) {
        if (latest[i] != &job) {
          os << " (submitted again in job " << latest[i]->id << ")";
        } else {
          os << ": resumable";
          resumable.insert(i);
        }
      }
      os << "\n";
    }
  }
  if (!resumable.empty())
    os << "resumable: " << resumable.size()
       << " slices (tasp batch slurm FILE --resume submits their missing runs)\n";
  return true;
}

}  // namespace tasp::cli

// See slurm.hpp.
#include "tasp/batch/slurm.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string_view>

#include "tasp/common/diagnostics.hpp"
#include "tasp/common/files.hpp"

namespace tasp::batch {
namespace {

using json = nlohmann::json;

constexpr std::size_t kMaxJobsFileBytes = std::size_t{64} << 20;

// The pool's grace after a run's time limit and its SIGKILL delay
// (PoolOptions::grace, killAfterTerm), as a task must allow for them.
constexpr double kPoolOverrunSeconds = 5 + 3;

std::optional<std::size_t> wholeNumber(const std::string& s) {
  if (s.empty() || s.size() > 9 || s.find_first_not_of("0123456789") != std::string::npos)
    return std::nullopt;
  return static_cast<std::size_t>(std::stoul(s));
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r\n") - b + 1);
}

// "3", "0-3", "0-3,7", "[0-3,7%2]": the indices named; empty when it is
// none of those.
std::vector<std::size_t> indexList(std::string s) {
  if (!s.empty() && s.front() == '[' && s.back() == ']') s = s.substr(1, s.size() - 2);
  if (const auto pct = s.find('%'); pct != std::string::npos) s.resize(pct);
  std::vector<std::size_t> out;
  std::istringstream in(s);
  std::string part;
  while (std::getline(in, part, ',')) {
    const auto dash = part.find('-');
    const auto a = wholeNumber(part.substr(0, dash));
    const auto b = dash == std::string::npos ? a : wholeNumber(part.substr(dash + 1));
    if (!a || !b || *b < *a || *b - *a > 1'000'000) return {};
    for (std::size_t i = *a; i <= *b; ++i) out.push_back(i);
  }
  return out;
}

}  // namespace

std::vector<Slice> slices(std::size_t runs, std::size_t parts) {
  parts = std::clamp<std::size_t>(parts, 1, std::max<std::size_t>(runs, 1));
  std::vector<Slice> out;
  const std::size_t base = runs / parts, larger = runs % parts;
  std::size_t first = 0;
  for (std::size_t i = 0; i < parts; ++i) {
    const std::size_t n = base + (i < larger ? 1 : 0);
    out.push_back({first, n});
    first += n;
  }
  return out;
}

std::optional<std::pair<std::size_t, std::size_t>> parseSliceSpec(const std::string& spec) {
  const auto slash = spec.find('/');
  if (slash == std::string::npos) return std::nullopt;
  const auto i = wholeNumber(spec.substr(0, slash)), n = wholeNumber(spec.substr(slash + 1));
  if (!i || !n || *n == 0 || *i >= *n) return std::nullopt;
  return std::make_pair(*i, *n);
}

std::optional<std::string> shellWord(const std::string& word) {
  if (word.find('\n') != std::string::npos || word.find('\r') != std::string::npos ||
      word.find('\0') != std::string::npos)
    return std::nullopt;
  const bool plain = !word.empty() && std::all_of(word.begin(), word.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) ||
           std::string_view("/._-+=:,@").find(c) != std::string_view::npos;
  });
  if (plain) return word;
  std::string out = "'";
  for (char c : word) {
    if (c == '\'')
      out += "'\\''";
    else
      out += c;
  }
  return out + "'";
}

std::string slurmJobScript(const SlurmScript& s, std::string& error) {
  const auto tasp = shellWord(s.tasp), file = shellWord(s.batchFile);
  if (!tasp || !file) {
    error = "a path holds a line break, which a job script line cannot carry: " +
            tasp::printable(tasp ? s.batchFile : s.tasp, 200);
    return "";
  }
  std::string out =
      "#!/bin/sh\n"
      "# Written by `tasp batch slurm` (docs/batch-format.md): each task of this\n"
      "# Slurm job array runs one slice of the batch with the local runner, into\n"
      "# the batch's output folder. --resume: a task run again (requeued, or a\n"
      "# `tasp batch slurm --resume`) skips the runs its slice has recorded.\n"
      "#SBATCH --job-name=tasp-batch\n"
      "if [ -z \"$SLURM_ARRAY_TASK_ID\" ]; then\n"
      "  echo 'tasp batch: this script is a Slurm job array: submit it with sbatch --array' >&2\n"
      "  exit 2\n"
      "fi\n";
  out += "exec " + *tasp + " batch run " + *file + " --resume --slice \"$SLURM_ARRAY_TASK_ID/" +
         std::to_string(s.slices) + "\" -j " + std::to_string(std::max(1, s.jobsPerTask)) +
         (s.allowPrograms ? " --allow-programs" : "") + "\n";
  return out;
}

std::string arraySpec(const std::vector<std::size_t>& indices, int limit) {
  std::vector<std::size_t> v = indices;
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  std::string out;
  for (std::size_t i = 0; i < v.size();) {
    std::size_t j = i;
    while (j + 1 < v.size() && v[j + 1] == v[j] + 1) ++j;
    if (!out.empty()) out += ",";
    out += std::to_string(v[i]);
    if (j > i) out += "-" + std::to_string(v[j]);
    i = j + 1;
  }
  if (limit > 0) out += "%" + std::to_string(limit);
  return out;
}

long taskMinutes(std::size_t runsInSlice, int jobsPerTask, double timeLimit) {
  const std::size_t per = static_cast<std::size_t>(std::max(1, jobsPerTask));
  const double waves = static_cast<double>((runsInSlice + per - 1) / per);
  return static_cast<long>(std::ceil((waves * (timeLimit + kPoolOverrunSeconds) + 60) / 60));
}

SlurmJobs readSlurmJobs(const std::string& path) {
  SlurmJobs out;
  if (notARegularFile(path) == "does not exist") return out;
  FileText f = readRegularFile(path, kMaxJobsFileBytes);
  if (!f.text) {
    out.error = path + ": cannot read it: it " + f.error;
    return out;
  }
  try {
    const json j = json::parse(*f.text);
    for (const json& e : j.at("jobs")) {
      SlurmJob job;
      job.id = e.at("job_id").get<std::string>();
      job.slices = e.at("slices").get<std::size_t>();
      job.indices = e.at("tasks").get<std::vector<std::size_t>>();
      if (e.contains("submitted")) job.submitted = e.at("submitted").get<std::string>();
      if (e.contains("sbatch")) job.sbatch = e.at("sbatch").get<std::vector<std::string>>();
      out.jobs.push_back(std::move(job));
    }
  } catch (const std::exception& e) {
    out.jobs.clear();
    out.error = path + ": not a list of Slurm jobs: " + tasp::printable(e.what(), 200);
  }
  return out;
}

std::string slurmJobsJson(const SlurmJobs& jobs) {
  json a = json::array();
  for (const SlurmJob& j : jobs.jobs)
    a.push_back({{"job_id", j.id},
                 {"slices", j.slices},
                 {"tasks", j.indices},
                 {"submitted", j.submitted},
                 {"sbatch", j.sbatch}});
  json j{{"schema", "tasp.batch-slurm/1"}, {"jobs", a}};
  return j.dump(1, ' ', false, json::error_handler_t::replace) + "\n";
}

const char* toString(TaskState s) {
  switch (s) {
    case TaskState::Pending: return "pending";
    case TaskState::Running: return "running";
    case TaskState::Completed: return "completed";
    case TaskState::Failed: return "failed";
    case TaskState::Cancelled: return "cancelled";
    case TaskState::Unknown: return "unknown";
  }
  return "unknown";
}

TaskState taskStateFromSlurm(const std::string& slurmState) {
  std::string s = trim(slurmState);
  if (const auto sp = s.find(' '); sp != std::string::npos) s.resize(sp);  // "CANCELLED by 0"
  if (s == "PENDING" || s == "CONFIGURING" || s == "REQUEUED" || s == "REQUEUE_HOLD" ||
      s == "REQUEUE_FED" || s == "RESV_DEL_HOLD" || s == "SUSPENDED" || s == "STOPPED")
    return TaskState::Pending;
  if (s == "RUNNING" || s == "COMPLETING" || s == "RESIZING" || s == "SIGNALING" ||
      s == "STAGE_OUT")
    return TaskState::Running;
  if (s == "COMPLETED") return TaskState::Completed;
  if (s == "CANCELLED" || s == "PREEMPTED" || s == "REVOKED") return TaskState::Cancelled;
  if (s == "FAILED" || s == "TIMEOUT" || s == "NODE_FAIL" || s == "OUT_OF_MEMORY" ||
      s == "BOOT_FAIL" || s == "DEADLINE" || s == "SPECIAL_EXIT")
    return TaskState::Failed;
  return TaskState::Unknown;
}

std::map<std::size_t, std::string> parseSqueueStates(const std::string& text) {
  std::map<std::size_t, std::string> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    const auto bar = line.find('|');
    if (bar == std::string::npos) continue;
    for (std::size_t i : indexList(trim(line.substr(0, bar)))) out[i] = trim(line.substr(bar + 1));
  }
  return out;
}

std::map<std::size_t, std::string> parseSacctStates(const std::string& text,
                                                    const std::string& jobId) {
  std::map<std::size_t, std::string> out;
  std::istringstream in(text);
  std::string line;
  const std::string prefix = jobId + "_";
  while (std::getline(in, line)) {
    const auto bar = line.find('|');
    if (bar == std::string::npos || line.compare(0, prefix.size(), prefix) != 0) continue;
    // "42_3.batch" is a step of task 3: the allocation line says the task's state.
    std::string task = line.substr(prefix.size(), bar - prefix.size());
    if (task.find('.') != std::string::npos) continue;
    std::string state = trim(line.substr(bar + 1));
    if (const auto bar2 = state.find('|'); bar2 != std::string::npos) state.resize(bar2);
    for (std::size_t i : indexList(task)) out[i] = state;
  }
  return out;
}

}  // namespace tasp::batch

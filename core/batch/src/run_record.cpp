// See run_record.hpp.
#include "tasp/batch/run_record.hpp"

#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "tasp/common/files.hpp"

namespace tasp::batch {
namespace {

using json = nlohmann::json;

constexpr std::size_t kMaxResultsBytes = std::size_t{1} << 30;

const char* kStatusNames[] = {"ok", "failed", "timeout", "crash", "memory", "bad-input"};

json optionalNumber(const std::optional<double>& v) { return v ? json(*v) : json(nullptr); }

json settingsJson(const std::vector<Setting>& s) {
  json j = json::object();
  for (const auto& [k, v] : s) j[k] = v;
  return j;
}

std::vector<Setting> settingsFrom(const json& j) {
  std::vector<Setting> out;
  if (j.is_object())
    for (auto it = j.begin(); it != j.end(); ++it)
      out.emplace_back(it.key(),
                       it.value().is_string() ? it.value().get<std::string>() : it.value().dump());
  return out;
}

RunRecord recordFrom(const json& j) {
  RunRecord r;
  r.id = j.at("id").get<std::string>();
  r.kind = j.value("kind", "project");
  r.project = j.value("project", "");
  r.domain = j.value("domain", "");
  r.label = j.value("label", "");
  r.seed = j.value("seed", std::uint64_t{0});
  r.settings = settingsFrom(j.value("settings", json::object()));
  if (j.contains("status")) {
    const auto s = runStatusFromString(j.at("status").get<std::string>());
    if (!s) throw std::runtime_error("unknown status " + j.at("status").dump());
    r.status = *s;
  }
  if (j.contains("exit_code") && j["exit_code"].is_number_integer())
    r.exitCode = j["exit_code"].get<int>();
  r.signal = j.value("signal", 0);
  r.peakMemoryKb = j.value("peak_memory_kb", 0L);
  r.wallSeconds = j.value("wall_seconds", 0.0);
  if (j.contains("timings") && j["timings"].is_object()) {
    const json& t = j["timings"];
    auto get = [&](const char* k) -> std::optional<double> {
      if (t.contains(k) && t[k].is_number()) return t[k].get<double>();
      return std::nullopt;
    };
    r.total = get("total");
    r.taskPlanning = get("task_planning");
    r.refinement = get("refinement");
    r.explanation = get("explanation");
  }
  if (j.contains("plan_length") && j["plan_length"].is_number_unsigned())
    r.planLength = j["plan_length"].get<std::size_t>();
  r.taskPlans = j.value("task_plans", std::size_t{0});
  r.attempts = j.value("attempts", std::size_t{0});
  if (j.contains("learned") && j["learned"].is_array())
    for (const json& f : j["learned"]) r.learned.push_back(f.get<std::string>());
  if (j.contains("verify") && j["verify"].is_boolean()) r.verified = j["verify"].get<bool>();
  r.message = j.value("message", "");
  return r;
}

std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

std::string number(double v) {
  std::ostringstream o;
  o.precision(6);
  o << v;
  return o.str();
}

}  // namespace

const char* toString(RunStatus s) { return kStatusNames[static_cast<int>(s)]; }

std::optional<RunStatus> runStatusFromString(const std::string& s) {
  for (int i = 0; i < 6; ++i)
    if (s == kStatusNames[i]) return static_cast<RunStatus>(i);
  return std::nullopt;
}

std::string recordJson(const RunRecord& r) {
  json j;
  j["schema"] = "tasp.batch-run/1";
  j["id"] = r.id;
  j["kind"] = r.kind;
  j["project"] = r.project;
  if (!r.domain.empty()) j["domain"] = r.domain;
  j["label"] = r.label;
  j["seed"] = r.seed;
  j["settings"] = settingsJson(r.settings);
  j["status"] = toString(r.status);
  j["exit_code"] = r.exitCode ? json(*r.exitCode) : json(nullptr);
  j["signal"] = r.signal;
  j["peak_memory_kb"] = r.peakMemoryKb;
  j["wall_seconds"] = r.wallSeconds;
  if (r.total)
    j["timings"] = {{"total", optionalNumber(r.total)},
                    {"task_planning", optionalNumber(r.taskPlanning)},
                    {"refinement", optionalNumber(r.refinement)},
                    {"explanation", optionalNumber(r.explanation)}};
  else
    j["timings"] = nullptr;
  j["plan_length"] = r.planLength ? json(*r.planLength) : json(nullptr);
  j["task_plans"] = r.taskPlans;
  j["attempts"] = r.attempts;
  j["learned"] = r.learned;
  j["verify"] = r.verified ? json(*r.verified) : json(nullptr);
  j["message"] = r.message;
  return j.dump(-1, ' ', false, json::error_handler_t::replace);
}

ResultsFile readResults(const std::string& path) {
  ResultsFile out;
  if (!notARegularFile(path).empty() && notARegularFile(path) == "does not exist") return out;
  FileText f = readRegularFile(path, kMaxResultsBytes);
  if (!f.text) {
    out.errors.push_back(path + ": cannot read it: it " + f.error);
    return out;
  }
  std::map<std::string, std::size_t> at;
  std::istringstream in(*f.text);
  std::string line;
  std::size_t n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line.empty()) continue;
    try {
      RunRecord r = recordFrom(json::parse(line));
      if (auto it = at.find(r.id); it != at.end()) {
        out.records[it->second] = std::move(r);
      } else {
        at[r.id] = out.records.size();
        out.records.push_back(std::move(r));
      }
    } catch (const std::exception& e) {
      // A last line with no newline that is not a record yet is one being
      // appended right now by another process (a Slurm task of the same
      // batch): not recorded so far, and no error.
      if (in.eof() && !f.text->empty() && f.text->back() != '\n') break;
      out.errors.push_back(path + ":" + std::to_string(n) +
                           ": not a run record: " + tasp::printable(e.what(), 200));
    }
  }
  return out;
}

std::string manifestJson(const BatchFile& file, const std::vector<Run>& runs) {
  json j;
  j["schema"] = "tasp.batch-manifest/1";
  j["batch_file"] = file.path;
  j["time_limit"] = file.timeLimit;
  j["memory_limit"] = file.memoryLimitMb;
  json rs = json::array();
  for (const Run& r : runs) {
    const Task& t = file.tasks[r.task];
    json e;
    e["id"] = r.id;
    e["kind"] = t.kind == Task::Kind::Pddl ? "pddl" : "project";
    e["project"] = t.kind == Task::Kind::Pddl ? t.problem : t.project;
    if (t.kind == Task::Kind::Pddl) e["domain"] = t.domain;
    e["label"] = t.label;
    e["seed"] = r.seed;
    e["settings"] = settingsJson(r.settings);
    rs.push_back(e);
  }
  j["runs"] = rs;
  return j.dump(1, ' ', false, json::error_handler_t::replace) + "\n";
}

Manifest readManifest(const std::string& path) {
  Manifest m;
  FileText f = readRegularFile(path, kMaxResultsBytes);
  if (!f.text) {
    m.error = path + ": cannot read it: it " + f.error;
    return m;
  }
  try {
    const json j = json::parse(*f.text);
    for (const json& e : j.at("runs")) m.runs.push_back(recordFrom(e));
  } catch (const std::exception& e) {
    m.error = path + ": not a batch manifest: " + tasp::printable(e.what(), 200);
  }
  return m;
}

std::string resultsJson(const std::vector<RunRecord>& records) {
  json a = json::array();
  for (const RunRecord& r : records) a.push_back(json::parse(recordJson(r)));
  return a.dump(1, ' ', false, json::error_handler_t::replace) + "\n";
}

std::string resultsCsv(const std::vector<RunRecord>& records) {
  std::vector<std::string> keys;
  std::set<std::string> seen;
  for (const RunRecord& r : records)
    for (const auto& [k, v] : r.settings)
      if (seen.insert(k).second) keys.push_back(k);
  std::string out = "id,kind,label,project,seed";
  for (const auto& k : keys) out += "," + csvField(k);
  out +=
      ",status,exit_code,signal,peak_memory_kb,wall_seconds,total,task_planning,refinement,"
      "explanation,plan_length,task_plans,attempts,learned,verify,message\n";
  auto opt = [](const std::optional<double>& v) { return v ? number(*v) : std::string(); };
  for (const RunRecord& r : records) {
    out += csvField(r.id) + "," + r.kind + "," + csvField(r.label) + "," + csvField(r.project) +
           "," + std::to_string(r.seed);
    for (const auto& k : keys) {
      std::string v;
      for (const auto& [sk, sv] : r.settings)
        if (sk == k) v = sv;
      out += "," + csvField(v);
    }
    std::string learned;
    for (const auto& f : r.learned) learned += (learned.empty() ? "" : " ") + f;
    out += std::string(",") + toString(r.status) + "," +
           (r.exitCode ? std::to_string(*r.exitCode) : "") + "," + std::to_string(r.signal) + "," +
           std::to_string(r.peakMemoryKb) + "," + number(r.wallSeconds) + "," + opt(r.total) + "," +
           opt(r.taskPlanning) + "," + opt(r.refinement) + "," + opt(r.explanation) + "," +
           (r.planLength ? std::to_string(*r.planLength) : "") + "," + std::to_string(r.taskPlans) +
           "," + std::to_string(r.attempts) + "," + csvField(learned) + "," +
           (r.verified ? (*r.verified ? "true" : "false") : "") + "," + csvField(r.message) + "\n";
  }
  return out;
}

}  // namespace tasp::batch

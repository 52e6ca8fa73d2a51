// See report_series.hpp.
#include "tasp/batch/report_series.hpp"

#include <algorithm>
#include <map>

namespace tasp::batch {

double solveSeconds(const RunRecord& r) { return r.total ? *r.total : r.wallSeconds; }

std::string settingsLabel(const std::vector<Setting>& s) {
  if (s.empty()) return "(project's)";
  std::string out;
  for (const auto& [k, v] : s) out += (out.empty() ? "" : " ") + k + "=" + v;
  return out;
}

std::vector<SettingSeries> seriesBySetting(const std::vector<RunRecord>& records) {
  struct Group {
    std::string firstId;
    SettingSeries series;
  };
  std::map<std::string, Group> groups;
  for (const RunRecord& r : records) {
    const std::string label = settingsLabel(r.settings);
    Group& g = groups[label];
    if (g.series.runs == 0 || r.id < g.firstId) g.firstId = r.id;
    g.series.settings = label;
    ++g.series.runs;
    if (r.status == RunStatus::Ok)
      g.series.solved.push_back({r.project, r.label, solveSeconds(r), r.planLength});
  }
  std::vector<Group*> ordered;
  for (auto& [label, g] : groups) ordered.push_back(&g);
  std::sort(ordered.begin(), ordered.end(),
            [](const Group* a, const Group* b) { return a->firstId < b->firstId; });
  std::vector<SettingSeries> out;
  for (Group* g : ordered) out.push_back(std::move(g->series));
  return out;
}

double solvedWithin(const SettingSeries& s, double seconds) {
  if (s.runs == 0) return 0;
  const auto n = std::count_if(s.solved.begin(), s.solved.end(),
                               [&](const SolvedRun& r) { return r.seconds <= seconds; });
  return static_cast<double>(n) / static_cast<double>(s.runs);
}

}  // namespace tasp::batch

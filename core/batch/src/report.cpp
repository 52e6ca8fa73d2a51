// See report.hpp.
#include "tasp/batch/report.hpp"

#include "tasp/batch/report_series.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

namespace tasp::batch {
namespace {

std::string fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

std::string learnedText(const ReportRow& r) {
  if (r.learned.empty()) return "-";
  std::string out;
  for (const auto& [fact, n] : r.learned)
    out += (out.empty() ? "" : ", ") + fact + " x" + std::to_string(n);
  return out;
}

std::string html(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '&': out += "&amp;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

}  // namespace

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (pos - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

std::vector<ReportRow> reportRows(const std::vector<RunRecord>& records) {
  struct Group {
    std::string firstId;
    ReportRow row;
    std::vector<double> times, lengths, attempts;
    std::map<std::string, std::size_t> learnedAt;
  };
  std::map<std::pair<std::string, std::string>, Group> groups;
  for (const RunRecord& r : records) {
    const std::string st = settingsLabel(r.settings);
    Group& g = groups[{r.project, st}];
    if (g.row.runs == 0 || r.id < g.firstId) g.firstId = r.id;
    g.row.label = r.label;
    g.row.project = r.project;
    g.row.settings = st;
    ++g.row.runs;
    g.attempts.push_back(static_cast<double>(r.attempts));
    if (r.status == RunStatus::Ok) {
      ++g.row.solved;
      g.times.push_back(solveSeconds(r));
      if (r.planLength) g.lengths.push_back(static_cast<double>(*r.planLength));
    }
    std::vector<std::string> seen;  // a fact counts once per run
    for (const std::string& f : r.learned) {
      if (std::find(seen.begin(), seen.end(), f) != seen.end()) continue;
      seen.push_back(f);
      auto it = g.learnedAt.find(f);
      if (it == g.learnedAt.end()) {
        g.learnedAt[f] = g.row.learned.size();
        g.row.learned.emplace_back(f, 1);
      } else {
        ++g.row.learned[it->second].second;
      }
    }
  }
  std::vector<Group*> ordered;
  for (auto& [key, g] : groups) {
    g.row.median = quantile(g.times, 0.5);
    g.row.iqr = quantile(g.times, 0.75) - quantile(g.times, 0.25);
    g.row.p90 = quantile(g.times, 0.9);
    g.row.medianLength = quantile(g.lengths, 0.5);
    g.row.medianAttempts = quantile(g.attempts, 0.5);
    ordered.push_back(&g);
  }
  std::sort(ordered.begin(), ordered.end(),
            [](const Group* a, const Group* b) { return a->firstId < b->firstId; });
  std::vector<ReportRow> rows;
  for (const Group* g : ordered) rows.push_back(g->row);
  return rows;
}

std::string reportText(const std::vector<ReportRow>& rows) {
  std::size_t wl = 7, ws = 8;  // "project", "settings"
  for (const auto& r : rows) {
    wl = std::max(wl, r.label.size());
    ws = std::max(ws, r.settings.size());
  }
  char buf[512];
  auto pad = [](const std::string& s, std::size_t w) { return s + std::string(w - s.size(), ' '); };
  std::string out = pad("project", wl) + "  " + pad("settings", ws) +
                    "  runs solved   median      IQR      p90  length attempts  learned\n";
  for (const auto& r : rows) {
    // Nothing solved: no time or length to show.
    auto solvedOnly = [&](double v, int digits) { return r.solved ? fixed(v, digits) : "-"; };
    std::snprintf(buf, sizeof buf, "  %4zu %6zu %8s %8s %8s %7s %8s  ", r.runs, r.solved,
                  solvedOnly(r.median, 3).c_str(), solvedOnly(r.iqr, 3).c_str(),
                  solvedOnly(r.p90, 3).c_str(), solvedOnly(r.medianLength, 1).c_str(),
                  fixed(r.medianAttempts, 1).c_str());
    out += pad(r.label, wl) + "  " + pad(r.settings, ws) + buf + learnedText(r) + "\n";
  }
  return out;
}

std::string reportHtml(const std::vector<ReportRow>& rows, const std::vector<RunRecord>& records,
                       const std::string& title, const std::vector<ReportFigure>& figures) {
  std::map<std::string, std::size_t> counts;
  for (const RunRecord& r : records) ++counts[toString(r.status)];
  std::string out =
      "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>" + html(title) +
      "</title>\n<style>body{font-family:sans-serif}table{border-collapse:collapse}"
      "td,th{border:1px solid #999;padding:2px 6px}td.n{text-align:right}</style></head>\n"
      "<body>\n<h1>" +
      html(title) + "</h1>\n<p>" + std::to_string(records.size()) + " runs:";
  for (const char* s : {"ok", "failed", "timeout", "crash", "memory", "bad-input"})
    out += std::string(" ") + s + " " + std::to_string(counts[s]) + ";";
  out +=
      "</p>\n<p>Times are seconds to solve (the planner's total), over the solved runs; IQR is "
      "the interquartile range, p90 the 90th percentile; length and attempts are medians.</p>\n"
      "<table>\n<tr><th>project</th><th>settings</th><th>runs</th><th>solved</th><th>median</th>"
      "<th>IQR</th><th>p90</th><th>length</th><th>attempts</th><th>learned</th></tr>\n";
  for (const auto& r : rows) {
    auto solvedOnly = [&](double v, int digits) { return r.solved ? fixed(v, digits) : "-"; };
    out += "<tr><td title=\"" + html(r.project) + "\">" + html(r.label) + "</td><td>" +
           html(r.settings) + "</td><td class=n>" + std::to_string(r.runs) + "</td><td class=n>" +
           std::to_string(r.solved) + "</td><td class=n>" + solvedOnly(r.median, 3) +
           "</td><td class=n>" + solvedOnly(r.iqr, 3) + "</td><td class=n>" + solvedOnly(r.p90, 3) +
           "</td><td class=n>" + solvedOnly(r.medianLength, 1) + "</td><td class=n>" +
           fixed(r.medianAttempts, 1) + "</td><td>" + html(learnedText(r)) + "</td></tr>\n";
  }
  out += "</table>\n";
  for (const ReportFigure& f : figures)
    out += "<figure><img src=\"" + html(f.file) + "\" alt=\"" + html(f.caption) +
           "\"><figcaption>" + html(f.caption) + "</figcaption></figure>\n";
  out += "</body></html>\n";
  return out;
}

}  // namespace tasp::batch

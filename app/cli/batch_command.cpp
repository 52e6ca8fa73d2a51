#include "batch_command.hpp"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <set>
#include <thread>

#include "batch_slurm_command.hpp"
#include "exit_codes.hpp"
#include "plan_commands.hpp"
#include "tasp/batch/batch_file.hpp"
#include "tasp/batch/pool.hpp"
#include "tasp/batch/report.hpp"
#include "tasp/batch/run_record.hpp"
#include "tasp/batch/slurm.hpp"
#include "tasp/common/files.hpp"
#include "tasp/project/trust.hpp"
#ifdef TASP_HAVE_REPORT_PLOTS
#include <dlfcn.h>

#include "tasp/report_plots/report_plots.hpp"
#endif

namespace tasp::cli {
namespace {

namespace fs = std::filesystem;

std::string clock(double s) {
  if (!(s >= 0) || s > 1e7) return "--:--:--";
  const long t = static_cast<long>(s + 0.5);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%02ld:%02ld:%02ld", t / 3600, t / 60 % 60, t % 60);
  return buf;
}

std::string fixed(double v, int digits) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

// The executable a run starts: this very `tasp` (a PATH lookup could find
// another version).
std::string selfExecutable() {
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("/proc/self/exe") : p.string();
}

}  // namespace

int checkWrapperAllowed(const std::string& batchPath, const std::vector<std::string>& wrapper,
                        bool allowPrograms) {
  // Consent: a wrapper is a program the batch file makes us run.
  if (wrapper.empty() || allowPrograms) return kSuccess;
  const std::vector<std::string> args(wrapper.begin() + 1, wrapper.end());
  const std::string line = project::commandLine(wrapper.front(), args);
  const project::TrustList trusted = project::readTrustFile(project::trustFilePath());
  if (!trusted.error.empty()) std::cerr << "tasp batch: warning: " << trusted.error << "\n";
  if (trusted.commandLines.count(line)) return kSuccess;
  std::cerr << batchPath << ": error: the batch file starts every run through a program you "
            << "have not allowed; nothing was run:\n  " << line << "\n"
            << "tasp batch: run it with --allow-programs, or add that line to "
            << (project::trustFilePath().empty() ? std::string("the trust file")
                                                 : project::trustFilePath())
            << "\n";
  return kNotTrusted;
}

int runBatchRun(const BatchRunOptions& o, const StopToken& stop) {
  const batch::LoadedBatch lb = batch::loadBatchFile(o.file, plannerChoices);
  if (!lb.diagnostics.empty()) std::cerr << lb.diagnostics.formatAll();
  if (!lb.file) return kInputError;
  const batch::BatchFile& file = *lb.file;
  if (const int code = checkWrapperAllowed(o.file, file.wrapper, o.allowPrograms); code != 0)
    return code;
  batch::PoolOptions po;
  po.taspExecutable = selfExecutable();
  po.jobs =
      o.jobs > 0 ? o.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  po.resume = o.resume;
  po.keepPlans = o.keepPlans;
  po.stop = stop;
  const std::size_t runCount = batch::expandRuns(file).size();
  if (!o.slice.empty()) {
    const auto spec = batch::parseSliceSpec(o.slice);
    if (!spec) {
      std::cerr << "tasp batch: error: --slice " << o.slice
                << ": give I/N with 0 <= I < N (slice I of N)\n";
      return kUsageError;
    }
    const std::vector<batch::Slice> parts = batch::slices(runCount, spec->second);
    if (spec->first >= parts.size() || parts[spec->first].count == 0) {
      std::cerr << "tasp batch: slice " << o.slice << " holds no runs (the batch has " << runCount
                << ")\n";
      return kSuccess;
    }
    po.first = parts[spec->first].first;
    po.count = parts[spec->first].count;
  }
  const bool tty = ::isatty(2) == 1;
  bool drewLine = false;
  po.progress = [&](const batch::PoolProgress& p) {
    const double rate = p.elapsed > 0 ? p.done / p.elapsed : 0;  // runs per second
    const double eta = rate > 0 ? (p.total - p.done) / rate : -1;
    const batch::RunRecord& r = *p.finished;
    if (tty) {
      if (r.status != batch::RunStatus::Ok) {
        std::cerr << "\r\033[K" << r.id << ": " << batch::toString(r.status)
                  << (r.message.empty() ? "" : ": " + r.message) << "\n";
      }
      std::cerr << "\r\033[K[" << p.done << "/" << p.total << "] " << fixed(rate * 60, 1)
                << " runs/min, ETA " << clock(eta) << ", " << p.failures << " failed" << std::flush;
      drewLine = true;
    } else {
      std::cerr << "tasp batch: [" << p.done << "/" << p.total << "] " << r.id << " "
                << batch::toString(r.status) << " " << fixed(r.wallSeconds, 2) << " s"
                << (r.message.empty() ? "" : " (" + r.message + ")") << "\n";
    }
  };
  std::cerr << "tasp batch: " << (po.count ? po.count : runCount) << " runs"
            << (po.count
                    ? " (slice " + o.slice + " of the batch's " + std::to_string(runCount) + ")"
                    : "")
            << ", " << po.jobs << " at a time, into " << file.output << "\n";
  const batch::PoolResult r = batch::runPool(file, po);
  if (drewLine) std::cerr << "\n";
  if (!r.error.empty()) {
    std::cerr << "tasp batch: error: " << r.error << "\n";
    return kOutputError;
  }
  std::cerr << "tasp batch: " << r.ran << " runs done, " << r.failures << " not ok"
            << (r.skipped ? ", " + std::to_string(r.skipped) + " already done (--resume)" : "")
            << (r.stopped ? "; stopped: the unfinished runs were not recorded (--resume runs them)"
                          : "")
            << "; results in " << (fs::path(file.output) / "results.jsonl").string() << "\n";
  if (r.stopped) return kCancelled;
  return kSuccess;
}

int runBatchStatus(const std::string& out) {
  const batch::Manifest m = batch::readManifest((fs::path(out) / "runs.json").string());
  if (!m.error.empty()) {
    std::cerr << "tasp batch status: error: " << m.error << "\n";
    return kInputError;
  }
  const batch::ResultsFile rf = batch::readResults((fs::path(out) / "results.jsonl").string());
  for (const auto& e : rf.errors) std::cerr << e << "\n";
  std::map<std::string, std::size_t> counts;
  std::set<std::string> have;
  for (const auto& r : rf.records) {
    have.insert(r.id);
    ++counts[batch::toString(r.status)];
  }
  std::vector<std::string> missing;
  for (const auto& r : m.runs)
    if (!have.count(r.id)) missing.push_back(r.id);
  std::cout << "runs: " << m.runs.size() << ", recorded: " << (m.runs.size() - missing.size())
            << ", missing: " << missing.size() << "\n";
  for (const char* s : {"ok", "failed", "timeout", "crash", "memory", "bad-input"})
    std::cout << "  " << s << ": " << counts[s] << "\n";
  const bool slurmOk = printSlurmStatus(out, m, have, std::cout);
  for (const auto& id : missing) std::cout << "missing " << id << "\n";
  return rf.errors.empty() && slurmOk ? kSuccess : kInputError;
}

int runBatchCollect(const std::string& out, const std::string& format) {
  const batch::ResultsFile rf = batch::readResults((fs::path(out) / "results.jsonl").string());
  for (const auto& e : rf.errors) std::cerr << e << "\n";
  if (!fs::exists(fs::path(out) / "results.jsonl")) {
    std::cerr << "tasp batch collect: error: " << out << " holds no results.jsonl\n";
    return kInputError;
  }
  std::cout << (format == "csv" ? batch::resultsCsv(rf.records) : batch::resultsJson(rf.records));
  return rf.errors.empty() ? kSuccess : kInputError;
}

namespace {

#ifdef TASP_HAVE_REPORT_PLOTS
// writeReportPlots from the plots module beside this program
// (TASP_REPORT_PLOTS_MODULE, relative to its folder: app/cli/CMakeLists.txt),
// or null with `error` set. Loaded once, never unloaded (Qt stays up).
report_plots::WriteReportPlots loadReportPlots(std::string& error) {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  const fs::path module = (self.parent_path() / TASP_REPORT_PLOTS_MODULE).lexically_normal();
  void* handle = ::dlopen(module.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* why = ::dlerror();
    error = "cannot load the plots (" + module.string() + "): " + (why ? why : "unknown error");
    return nullptr;
  }
  using Entry = report_plots::WriteReportPlots (*)();
  auto entry = reinterpret_cast<Entry>(::dlsym(handle, report_plots::kReportPlotsEntry));
  if (!entry) {
    error = module.string() + " holds no " + report_plots::kReportPlotsEntry;
    return nullptr;
  }
  return entry();
}
#endif

// The plots for `tasp batch report`: written into their folder, listed as
// the page's figures (relative to the page). Without Qt Charts in the build
// there are none, and the page says nothing of them.
// Returns an exit code (kSuccess when written or not asked for).
int writePlots(const BatchReportOptions& o, const std::vector<batch::RunRecord>& records,
               std::vector<batch::ReportFigure>& figures) {
  if (o.noPlots || (o.html.empty() && o.plots.empty())) return kSuccess;
  const fs::path page = fs::absolute(o.html.empty() ? fs::path("report.html") : fs::path(o.html));
  const fs::path folder = o.plots.empty() ? page.parent_path() : fs::absolute(o.plots);
#ifdef TASP_HAVE_REPORT_PLOTS
  const std::string stem = page.stem().string();
  std::string loadError;
  const report_plots::WriteReportPlots write = loadReportPlots(loadError);
  if (!write) {
    std::cerr << "tasp batch report: error: " << loadError << "\n";
    return kInternalError;
  }
  const report_plots::PlotFiles pf =
      write(records, folder.string(), stem.empty() ? "report" : stem, 900, 600);
  if (!pf.error.empty()) {
    std::cerr << "tasp batch report: error: " << pf.error << "\n";
    return kOutputError;
  }
  for (const auto& f : pf.files) {
    const fs::path rel = (folder / f.png).lexically_relative(page.parent_path());
    figures.push_back({rel.generic_string(), f.caption});
  }
  return kSuccess;
#else
  (void)records;
  (void)figures;
  std::cerr << "tasp batch report: " << (o.plots.empty() ? "note" : "error")
            << ": this tasp was built without the plots (Qt Charts; configure with "
               "TASP_BUILD_STUDIO=ON)\n";
  return o.plots.empty() ? kSuccess : kUsageError;
#endif
}

}  // namespace

int runBatchReport(const BatchReportOptions& o) {
  const fs::path results = fs::path(o.out) / "results.jsonl";
  if (!fs::exists(results)) {
    std::cerr << "tasp batch report: error: " << o.out << " holds no results.jsonl\n";
    return kInputError;
  }
  const batch::ResultsFile rf = batch::readResults(results.string());
  for (const auto& e : rf.errors) std::cerr << e << "\n";
  const auto rows = batch::reportRows(rf.records);
  std::cout << batch::reportText(rows);
  std::vector<batch::ReportFigure> figures;
  if (const int code = writePlots(o, rf.records, figures); code != kSuccess) return code;
  if (!o.html.empty()) {
    if (std::string why = writeFileAtomically(
            o.html, batch::reportHtml(rows, rf.records, "tasp batch report: " + o.out, figures));
        !why.empty()) {
      std::cerr << "tasp batch report: error: " << why << "\n";
      return kOutputError;
    }
  }
  return rf.errors.empty() ? kSuccess : kInputError;
}

}  // namespace tasp::cli

// TASP planning benchmark. Prints figures, asserts nothing (not a CTest test).
//   cmake --preset release && cmake --build --preset release --target tamp_bench
//   build/release/tests/benchmarks/tamp_bench [--seeds N] [--project NAME]
//       [--scaling-seeds K] [--rooms A..B] [--no-projects] [--no-scaling]
//       [--keep-family DIR] [--no-sampling] [--sample-hz HZ] [--time-limit S]
//       [--family-seeds K] [--no-families] [--task-planners gbfs,eager-gbfs,...]
//       [--geometry proxy|exact|both]
//
// 1. Every shipped project (TASP_PROJECTS/*/project.yaml, found at run time)
//    planned with seeds 1..N: success rate, total planning time (median, min,
//    max, IQR), the medians of tamp::Timings' parts, plan length, refinement
//    attempts, and the share of CPU time spent inside core/collision.
// 2. Scaling: the Spot erase-board problem generated with N rooms in a row
//    (docs/benchmarks.md describes the family), checked like
//    `tasp project check` does, then planned with K seeds per N.
//    With --geometry both, the shipped projects are planned twice per seed,
//    on the exact geometry and with the collision proxies, side by side:
//    both medians, their ratio, and on how many seeds the two gave the same
//    refined plan and the same attempts (they should on all).
// 3. Generated families (tests/support/project_families.hpp): spot-rooms
//    grids and tabletop obstacle layouts, members 1..K (the member's seed is
//    also the planner's): success rate, time, length, task plans (replans),
//    attempts, and how many runs learned what the geometry implies (the
//    doors in front of the board only, exactly the obstacles in front).
//
// Collision share. CollisionWorld exposes no timers, so the share is
// measured from the outside by sampling: a SIGPROF timer (process CPU time,
// --sample-hz per second) records, while tamp::plan runs, whether any frame
// of the interrupted call stack lies in a function of namespace
// tasp::collision (CollisionWorld and its internals; FCL is only reached from
// there). Samples inside CollisionWorld's constructor (building the world,
// before Timings.total starts) are left out. Function extents come from this
// executable's ELF symbol table; without it the share is "not measured".
#include <elf.h>
#include <execinfo.h>
#include <fcntl.h>
#include <link.h>
#include <signal.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <sys/time.h>
#include <ucontext.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "project_families.hpp"
#include "tasp/collision/collision.hpp"
#include "tasp/project/project.hpp"
#include "tasp/scene/mesh.hpp"
#include "tasp/tamp/tamp.hpp"

using namespace tasp;
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

const std::string kProjects = TASP_PROJECTS;

// ------------------------------------------------------------ sampling
namespace sampler {

struct Range {
  std::uintptr_t lo = 0, hi = 0;  // [lo, hi) at run time
  bool setup = false;             // a CollisionWorld constructor
};
std::vector<Range> gRanges;  // sorted, read-only once the timer runs
std::atomic<bool> gActive{false};
// Samples while tamp::plan runs; of those, inside CollisionWorld's
// constructor (building the world: not checking), and inside tasp::collision
// otherwise.
std::atomic<std::uint64_t> gTotal{0}, gSetup{0}, gCollision{0};
bool gEnabled = false;
std::string gStatus = "not measured";

// The range holding pc, or null: binary search over sorted, non-overlapping
// ranges (async-signal-safe).
const Range* find(std::uintptr_t pc) {
  std::size_t lo = 0, hi = gRanges.size();
  while (lo < hi) {
    const std::size_t mid = (lo + hi) / 2;
    if (pc < gRanges[mid].lo)
      hi = mid;
    else if (pc >= gRanges[mid].hi)
      lo = mid + 1;
    else
      return &gRanges[mid];
  }
  return nullptr;
}

void onSample(int, siginfo_t*, void* context) {
  if (!gActive.load(std::memory_order_relaxed)) return;
  const int savedErrno = errno;
  bool hit = false, setup = false;
  auto note = [&](std::uintptr_t pc) {
    if (const Range* r = find(pc)) {
      hit = true;
      setup = setup || r->setup;
    }
  };
  const auto* uc = static_cast<const ucontext_t*>(context);
#if defined(__x86_64__)
  note(static_cast<std::uintptr_t>(uc->uc_mcontext.gregs[REG_RIP]));
#else
  (void)uc;
#endif
  void* frames[128];
  const int n = backtrace(frames, 128);
  // Return addresses point after the call: look one byte back.
  for (int i = 0; i < n && !setup; ++i) note(reinterpret_cast<std::uintptr_t>(frames[i]) - 1);
  gTotal.fetch_add(1, std::memory_order_relaxed);
  if (setup)
    gSetup.fetch_add(1, std::memory_order_relaxed);
  else if (hit)
    gCollision.fetch_add(1, std::memory_order_relaxed);
  errno = savedErrno;
}

int findBias(dl_phdr_info* info, std::size_t, void* out) {
  // The first object is the executable itself.
  *static_cast<std::uintptr_t*>(out) = info->dlpi_addr;
  return 1;
}

bool startsWith(const char* s, const char* prefix) {
  return std::strncmp(s, prefix, std::strlen(prefix)) == 0;
}

// Collects the extents of every function of namespace tasp::collision from
// the ELF symbol table of /proc/self/exe.
bool loadRanges() {
  const int fd = ::open("/proc/self/exe", O_RDONLY | O_CLOEXEC);
  if (fd < 0) return false;
  struct stat st {};
  if (::fstat(fd, &st) != 0 || st.st_size < static_cast<off_t>(sizeof(Elf64_Ehdr))) {
    ::close(fd);
    return false;
  }
  const auto size = static_cast<std::size_t>(st.st_size);
  void* map = ::mmap(nullptr, size, PROT_READ, MAP_PRIVATE, fd, 0);
  ::close(fd);
  if (map == MAP_FAILED) return false;
  const auto* base = static_cast<const unsigned char*>(map);
  const auto* eh = reinterpret_cast<const Elf64_Ehdr*>(base);
  bool ok = std::memcmp(eh->e_ident, ELFMAG, SELFMAG) == 0 && eh->e_ident[EI_CLASS] == ELFCLASS64 &&
            eh->e_shoff != 0 && eh->e_shoff + eh->e_shnum * sizeof(Elf64_Shdr) <= size;
  std::uintptr_t bias = 0;
  dl_iterate_phdr(findBias, &bias);
  if (ok) {
    const auto* sh = reinterpret_cast<const Elf64_Shdr*>(base + eh->e_shoff);
    for (int pass = 0; pass < 2 && gRanges.empty(); ++pass) {
      const Elf64_Word want = pass == 0 ? SHT_SYMTAB : SHT_DYNSYM;
      for (int i = 0; i < eh->e_shnum; ++i) {
        if (sh[i].sh_type != want || sh[i].sh_link >= eh->e_shnum) continue;
        const Elf64_Shdr& strs = sh[sh[i].sh_link];
        if (sh[i].sh_offset + sh[i].sh_size > size || strs.sh_offset + strs.sh_size > size)
          continue;
        const auto* syms = reinterpret_cast<const Elf64_Sym*>(base + sh[i].sh_offset);
        const std::size_t count = sh[i].sh_size / sizeof(Elf64_Sym);
        const char* names = reinterpret_cast<const char*>(base + strs.sh_offset);
        for (std::size_t k = 0; k < count; ++k) {
          const Elf64_Sym& s = syms[k];
          if (ELF64_ST_TYPE(s.st_info) != STT_FUNC || s.st_size == 0 || s.st_value == 0 ||
              s.st_name >= strs.sh_size)
            continue;
          const char* name = names + s.st_name;
          // Functions, members, local entities and lambdas of tasp::collision
          // (and their .cold parts), by their mangled prefix.
          if (startsWith(name, "_ZN4tasp9collision") || startsWith(name, "_ZNK4tasp9collision") ||
              startsWith(name, "_ZZN4tasp9collision") || startsWith(name, "_ZZNK4tasp9collision"))
            gRanges.push_back({bias + s.st_value, bias + s.st_value + s.st_size,
                               startsWith(name, "_ZN4tasp9collision14CollisionWorldC")});
        }
      }
    }
  }
  ::munmap(map, size);
  std::sort(gRanges.begin(), gRanges.end(),
            [](const Range& a, const Range& b) { return a.lo < b.lo; });
  // Merge overlaps (aliases of one function).
  std::vector<Range> merged;
  for (const Range& r : gRanges) {
    if (!merged.empty() && r.lo < merged.back().hi) {
      merged.back().hi = std::max(merged.back().hi, r.hi);
      merged.back().setup = merged.back().setup || r.setup;
    } else {
      merged.push_back(r);
    }
  }
  gRanges = std::move(merged);
  return !gRanges.empty();
}

void start(double hz) {
  if (hz <= 0) {
    gStatus = "not measured (sampling off)";
    return;
  }
  if (!loadRanges()) {
    gStatus = "not measured (no symbol table for tasp::collision in this executable)";
    return;
  }
  // Sanity check: a known function of tasp::collision must be in a range.
  const auto probe = reinterpret_cast<std::uintptr_t>(&collision::computeAllowedCollisions);
  if (!find(probe)) {
    gStatus = "not measured (symbol table does not match the loaded code)";
    gRanges.clear();
    return;
  }
  void* warm[4];
  (void)backtrace(warm, 4);  // loads the unwinder outside the signal handler
  struct sigaction sa {};
  sa.sa_sigaction = onSample;
  sa.sa_flags = SA_SIGINFO | SA_RESTART;
  sigemptyset(&sa.sa_mask);
  if (sigaction(SIGPROF, &sa, nullptr) != 0) {
    gStatus = "not measured (sigaction failed)";
    return;
  }
  const long usec = std::max(1L, static_cast<long>(1e6 / hz));
  itimerval it{};
  it.it_interval.tv_sec = usec / 1000000;
  it.it_interval.tv_usec = usec % 1000000;
  it.it_value = it.it_interval;
  if (setitimer(ITIMER_PROF, &it, nullptr) != 0) {
    gStatus = "not measured (setitimer failed)";
    return;
  }
  gEnabled = true;
  char buf[160];
  std::snprintf(buf, sizeof buf,
                "sampled: SIGPROF every %ld us of CPU time, stack walked, %zu function ranges of "
                "tasp::collision",
                usec, gRanges.size());
  gStatus = buf;
}

void stop() {
  if (!gEnabled) return;
  itimerval it{};
  setitimer(ITIMER_PROF, &it, nullptr);
  gActive = false;
}

}  // namespace sampler

// ------------------------------------------------------------- helpers
double secondsSince(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// Linear-interpolated quantile (type 7).
double quantile(std::vector<double> v, double q) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const auto i = static_cast<std::size_t>(pos);
  const double f = pos - static_cast<double>(i);
  return i + 1 < v.size() ? v[i] * (1 - f) + v[i + 1] * f : v[i];
}
double median(const std::vector<double>& v) { return quantile(v, 0.5); }

std::string num(double v, const char* format = "%.3f") {
  if (std::isnan(v)) return "-";
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

bool writeFile(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  return static_cast<bool>(out);
}

// One seeded run of tamp::plan.
struct Run {
  tamp::PlanStatus status = tamp::PlanStatus::Failed;
  std::string reason;
  tamp::Timings timings;
  double wall = 0;  // the whole tamp::plan call (collision world set-up included)
  double cpu = 0;   // process CPU time over that call
  std::size_t length = 0, taskPlans = 0, attempts = 0, explanationAttempts = 0;
  std::uint64_t samples = 0, setupSamples = 0, collisionSamples = 0;
};

double cpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}
double gWallSum = 0, gCpuSum = 0;  // over every tamp::plan call

double gTimeLimit = 0;        // --time-limit: seconds per run on top of the project's, 0 = none
bool gExactGeometry = false;  // --geometry exact: PlanOptions::exactGeometry for every run

// `result`, when given, receives the plan result (the family table checks
// what was learned).
Run planOnce(const project::LoadedProject& lp, std::uint64_t seed,
             tamp::PlanResult* result = nullptr, std::optional<bool> exactGeometry = {}) {
  tamp::PlanOptions po;
  po.seed = seed;
  po.exactGeometry = exactGeometry.value_or(gExactGeometry);
  if (gTimeLimit > 0) po.budget = Budget::seconds(gTimeLimit);
  const std::uint64_t t0 = sampler::gTotal.load(), s0 = sampler::gSetup.load(),
                      c0 = sampler::gCollision.load();
  const double cpu0 = cpuSeconds();
  const auto w0 = Clock::now();
  sampler::gActive = true;
  tamp::PlanResult r = tamp::plan(lp, po);
  sampler::gActive = false;
  Run run;
  run.wall = secondsSince(w0);
  run.cpu = cpuSeconds() - cpu0;
  gWallSum += run.wall;
  gCpuSum += run.cpu;
  run.samples = sampler::gTotal.load() - t0;
  run.setupSamples = sampler::gSetup.load() - s0;
  run.collisionSamples = sampler::gCollision.load() - c0;
  run.status = r.status;
  run.reason = r.reason;
  run.timings = r.log.timings;
  run.taskPlans = r.log.taskPlans.size();
  run.attempts = r.log.attempts.size();
  for (const auto& a : r.log.attempts) run.explanationAttempts += a.explanation ? 1 : 0;
  if (r.plan) run.length = r.plan->actions.size();
  if (result) *result = std::move(r);
  return run;
}

struct Summary {
  std::size_t runs = 0, solved = 0;
  double totalMed = 0, totalMin = 0, totalMax = 0, totalIqr = 0;
  double taskMed = 0, refineMed = 0, explainMed = 0, setupMed = 0;
  double lengthMed = 0, lengthMin = 0, lengthMax = 0, attemptsMed = 0, explAttemptsMed = 0;
  double perActionMed = 0;
  std::uint64_t samples = 0, collisionSamples = 0;  // setup samples left out
  std::string firstFailure;
};

Summary summarize(const std::vector<Run>& runs) {
  Summary s;
  s.runs = runs.size();
  std::vector<double> total, task, refine, explain, setup, length, attempts, expl, perAction;
  for (const Run& r : runs) {
    total.push_back(r.timings.total);
    task.push_back(r.timings.taskPlanning);
    refine.push_back(r.timings.refinement);
    explain.push_back(r.timings.explanation);
    setup.push_back(r.wall - r.timings.total);
    attempts.push_back(static_cast<double>(r.attempts));
    expl.push_back(static_cast<double>(r.explanationAttempts));
    s.samples += r.samples - r.setupSamples;
    s.collisionSamples += r.collisionSamples;
    if (r.status == tamp::PlanStatus::Solved) {
      ++s.solved;
      length.push_back(static_cast<double>(r.length));
      perAction.push_back(r.timings.total /
                          static_cast<double>(std::max<std::size_t>(1, r.length)));
    } else if (s.firstFailure.empty()) {
      s.firstFailure = std::string(tamp::toString(r.status)) + ": " + r.reason;
    }
  }
  s.totalMed = median(total);
  s.totalMin = total.empty() ? 0 : *std::min_element(total.begin(), total.end());
  s.totalMax = total.empty() ? 0 : *std::max_element(total.begin(), total.end());
  s.totalIqr = quantile(total, 0.75) - quantile(total, 0.25);
  s.taskMed = median(task);
  s.refineMed = median(refine);
  s.explainMed = median(explain);
  s.setupMed = median(setup);
  s.lengthMed = median(length);
  s.lengthMin = length.empty() ? std::nan("") : *std::min_element(length.begin(), length.end());
  s.lengthMax = length.empty() ? std::nan("") : *std::max_element(length.begin(), length.end());
  s.attemptsMed = median(attempts);
  s.explAttemptsMed = median(expl);
  s.perActionMed = median(perAction);
  return s;
}

std::string collisionShare(const Summary& s) {
  if (!sampler::gEnabled) return "n/m";
  if (s.samples == 0) return "-";
  return num(100.0 * static_cast<double>(s.collisionSamples) / static_cast<double>(s.samples),
             "%.0f%%") +
         " (" + std::to_string(s.samples) + ")";
}

std::string lengthText(const Summary& s) {
  if (s.solved == 0) return "-";
  std::string t = num(s.lengthMed, "%.0f");
  if (s.lengthMin != s.lengthMax)
    t += " [" + num(s.lengthMin, "%.0f") + "-" + num(s.lengthMax, "%.0f") + "]";
  return t;
}

// `tasp project check` on a loaded project: its diagnostics, then the
// scene's initial state checked for collisions like `tasp scene check`.
bool checkProject(const std::string& path, const project::LoadedProject& lp) {
  if (!lp.diagnostics.empty()) std::printf("%s", lp.diagnostics.formatAll().c_str());
  if (!lp.ok()) {
    std::printf("%s: project check FAILED\n", path.c_str());
    return false;
  }
  collision::CollisionWorld world(lp.scene);
  collision::CollisionQuery q;
  q.allContacts = true;
  const collision::CollisionReport rep = world.check(scene::SceneState(lp.scene), q);
  if (rep.collision) {
    std::printf("%s: the initial state is in collision: %s\n", path.c_str(),
                rep.describe().c_str());
    return false;
  }
  return true;
}

// ------------------------------------------------------ shipped projects
// Every projects/*/project.yaml in name order; with `only`, just that one.
std::vector<fs::path> shippedProjects(const std::string& only) {
  std::vector<fs::path> files;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(kProjects, ec)) {
    const fs::path p = e.path() / "project.yaml";
    if (e.is_directory() && fs::exists(p)) files.push_back(p);
  }
  std::sort(files.begin(), files.end());
  if (!only.empty())
    std::erase_if(files, [&](const fs::path& p) { return p.parent_path().filename() != only; });
  return files;
}

void projectTable(int seeds, const std::string& only) {
  const std::vector<fs::path> files = shippedProjects(only);
  if (files.empty() && !only.empty()) {
    std::printf("no project `%s` under %s\n", only.c_str(), kProjects.c_str());
    return;
  }
  std::printf("\n## Shipped projects (%s/*/project.yaml), seeds 1..%d\n\n", kProjects.c_str(),
              seeds);
  std::printf(
      "Times in seconds (tamp::Timings, all runs); length over solved runs; attempts = refinement\n"
      "attempts in the log (explanation re-runs in parentheses); setup = tamp::plan wall time\n"
      "outside Timings.total (building the collision world); coll = share of sampled CPU\n"
      "time of tamp::plan spent inside tasp::collision, world building left out (samples).\n\n");
  std::printf(
      "| %-24s | %7s | %6s | %6s | %6s | %6s | %6s | %6s | %7s | %6s | %6s | %9s | %-12s |\n",
      "project", "solved", "median", "min", "max", "IQR", "task", "refine", "explain", "setup",
      "length", "attempts", "coll");
  std::printf(
      "|--------------------------|---------|--------|--------|--------|--------|--------|"
      "--------|---------|--------|--------|-----------|--------------|\n");
  std::vector<std::string> notes;
  for (const fs::path& file : files) {
    const std::string name = file.parent_path().filename().string();
    scene::MeshCache meshes;
    const project::LoadedProject lp = project::loadProject(file.string(), meshes);
    if (!lp.ok()) {
      std::printf("| %-24s | %7s |%s\n", name.c_str(), "no load",
                  " - | - | - | - | - | - | - | - | - | - | - |");
      std::fflush(stdout);
      notes.push_back(name + ": does not load:\n" + lp.diagnostics.formatAll());
      continue;
    }
    std::vector<Run> runs;
    for (int s = 1; s <= seeds; ++s) {
      runs.push_back(planOnce(lp, static_cast<std::uint64_t>(s)));
      std::fprintf(stderr, "%s seed %d: %s %.3f s\n", name.c_str(), s,
                   tamp::toString(runs.back().status), runs.back().timings.total);
    }
    const Summary m = summarize(runs);
    const std::string solved = std::to_string(m.solved) + "/" + std::to_string(m.runs);
    const std::string att =
        num(m.attemptsMed, "%.0f") + " (" + num(m.explAttemptsMed, "%.0f") + ")";
    std::printf(
        "| %-24s | %7s | %6s | %6s | %6s | %6s | %6s | %6s | %7s | %6s | %6s | %9s | %-12s |\n",
        name.c_str(), solved.c_str(), num(m.totalMed).c_str(), num(m.totalMin).c_str(),
        num(m.totalMax).c_str(), num(m.totalIqr).c_str(), num(m.taskMed).c_str(),
        num(m.refineMed).c_str(), num(m.explainMed).c_str(), num(m.setupMed).c_str(),
        lengthText(m).c_str(), att.c_str(), collisionShare(m).c_str());
    std::fflush(stdout);
    if (m.solved < m.runs) notes.push_back(name + ": first failure: " + m.firstFailure);
  }
  if (!notes.empty()) {
    std::printf("\n");
    for (const auto& n : notes) std::printf("%s\n", n.c_str());
  }
}

// ---------------------------------------------- exact vs proxy geometry
// Every shipped project planned per seed on the exact geometry, then with
// the proxies (alternating, so both see the same machine load).
void geometryTable(int seeds, const std::string& only) {
  const std::vector<fs::path> files = shippedProjects(only);
  std::printf("\n## Exact geometry vs collision proxies, seeds 1..%d\n\n", seeds);
  std::printf(
      "Median Timings.total and setup (tamp::plan wall time outside it: building the world) in\n"
      "seconds; ratio = exact / proxy (above 1: the proxies are faster); same = seeds whose two\n"
      "runs gave the same refined plan (tasp.refined-plan JSON) and the same attempts.\n\n");
  std::printf("| %-24s | %7s | %7s | %7s | %7s | %6s | %7s | %7s | %6s |\n", "project", "solved",
              "solved", "exact", "proxy", "ratio", "setup", "setup", "same");
  std::printf("| %-24s | %7s | %7s | %7s | %7s | %6s | %7s | %7s | %6s |\n", "", "exact", "proxy",
              "median", "median", "", "exact", "proxy", "");
  std::printf(
      "|--------------------------|---------|---------|---------|---------|--------|---------|"
      "---------|--------|\n");
  for (const fs::path& file : files) {
    const std::string name = file.parent_path().filename().string();
    scene::MeshCache meshes;
    const project::LoadedProject lp = project::loadProject(file.string(), meshes);
    if (!lp.ok()) {
      std::printf("| %-24s | no load |\n", name.c_str());
      continue;
    }
    std::vector<Run> exact, proxy;
    int same = 0;
    for (int s = 1; s <= seeds; ++s) {
      tamp::PlanResult re, rp;
      exact.push_back(planOnce(lp, static_cast<std::uint64_t>(s), &re, true));
      proxy.push_back(planOnce(lp, static_cast<std::uint64_t>(s), &rp, false));
      const bool plansEqual =
          re.plan && rp.plan ? tamp::refinedPlanJson(*re.plan) == tamp::refinedPlanJson(*rp.plan)
                             : !re.plan && !rp.plan;
      if (plansEqual && re.log.attempts.size() == rp.log.attempts.size()) ++same;
      std::fprintf(stderr, "%s seed %d: exact %s %.3f s, proxy %s %.3f s%s\n", name.c_str(), s,
                   tamp::toString(exact.back().status), exact.back().timings.total,
                   tamp::toString(proxy.back().status), proxy.back().timings.total,
                   plansEqual ? "" : " (plans differ)");
    }
    const Summary e = summarize(exact), p = summarize(proxy);
    const auto solved = [](const Summary& m) {
      return std::to_string(m.solved) + "/" + std::to_string(m.runs);
    };
    std::printf("| %-24s | %7s | %7s | %7s | %7s | %6s | %7s | %7s | %6s |\n", name.c_str(),
                solved(e).c_str(), solved(p).c_str(), num(e.totalMed).c_str(),
                num(p.totalMed).c_str(),
                num(p.totalMed > 0 ? e.totalMed / p.totalMed : std::nan(""), "%.2f").c_str(),
                num(e.setupMed).c_str(), num(p.setupMed).c_str(),
                (std::to_string(same) + "/" + std::to_string(seeds)).c_str());
    std::fflush(stdout);
  }
}

// ------------------------------------------------------------- scaling
// The Spot erase-board problem with `rooms` 4 m x 4 m rooms in a row along
// x: room ri spans x in [4(i-2), 4(i-1)], y in [-4, 4] (r1 and r2 are the
// shipped scene's rooms). Between ri and ri+1 a wall at x = 4(i-1) with a
// 1.2 m door frame centred on y = 0 holds door di (room_door.urdf, closed,
// swinging into ri+1; opened from ri, closed from ri+1). Spot's dock and the
// chest of drawers c1 with the eraser e1 in its top drawer are in r1; the
// board b1 hangs beside the last door in the last room, where that door lies
// when open, and the filing cabinet f1 stands near it. rooms = 2 gives the
// shipped problem and scene.
struct Family {
  std::string domain;       // the shipped domain.pddl, used unchanged
  project::Project skills;  // the shipped project: skills, objects, planner settings
};

std::string sceneText(int rooms, const std::string& models, const std::string& acm) {
  std::ostringstream s;
  const double xWest = -4, xEast = 4.0 * (rooms - 1);
  const double xLast = 4.0 * (rooms - 2);  // the last door's wall
  s << "# Spot erase-board family, " << rooms << " rooms (generated by tamp_bench).\n"
    << "robots:\n"
    << "  - name: spot\n"
    << "    urdf: " << models << "/spot_arm/spot_arm.urdf\n"
    << "    base: {xyz: [-3.0, -2.5, 0.51]}\n"
    << "    mobile: true\n"
    << "    footprint_radius: 0.3\n"
    << "    initial: {fl_hy: 0.8, fl_kn: -1.6, fr_hy: 0.8, fr_kn: -1.6,\n"
    << "              hl_hy: 0.8, hl_kn: -1.6, hr_hy: 0.8, hr_kn: -1.6,\n"
    << "              arm_sh1: -3.1, arm_el0: 3.1}\n"
    << "    groups:\n"
    << "      base: {base: true}\n"
    << "      arm: {joints: [arm_sh0, arm_sh1, arm_el0, arm_el1, arm_wr0, arm_wr1]}\n"
    << "    end_effectors:\n"
    << "      gripper: {link: arm_link_wr1, group: arm, tip: {xyz: [0.19, 0, 0]}}\n"
    << "    allowed_collisions: " << acm << "\n"
    << "articulated:\n";
  for (int k = 1; k < rooms; ++k)
    s << "  - name: d" << k << "\n"
      << "    urdf: " << models << "/furniture/room_door/room_door.urdf\n"
      << "    base: {xyz: [" << 4 * (k - 1) << ", 0, 0]}\n"
      << "    joints: {hinge: 0.0}\n";
  s << "  - name: c1\n"
    << "    urdf: " << models << "/furniture/drawer_cabinet/drawer_cabinet.urdf\n"
    << "    base: {xyz: [-3.2, 1.8, 0]}\n"
    << "objects:\n";
  for (int k = 1; k < rooms; ++k) {
    const int x = 4 * (k - 1);
    s << "  - {name: wall_s" << k << ", pose: {xyz: [" << x
      << ", -2.3, 1.05]}, box: [0.1, 3.4, 2.1]}\n"
      << "  - {name: wall_n" << k << ", pose: {xyz: [" << x
      << ", 2.3, 1.05]}, box: [0.1, 3.4, 2.1]}\n";
  }
  s << "  - {name: wall_west, pose: {xyz: [" << xWest - 0.05
    << ", 0, 1.05]}, box: [0.1, 8.2, 2.1]}\n"
    << "  - {name: wall_east, pose: {xyz: [" << xEast + 0.05
    << ", 0, 1.05]}, box: [0.1, 8.2, 2.1]}\n"
    << "  - {name: wall_south, pose: {xyz: [" << (xWest + xEast) / 2 << ", -4.05, 1.05]}, box: ["
    << xEast - xWest << ", 0.1, 2.1]}\n"
    << "  - {name: wall_north, pose: {xyz: [" << (xWest + xEast) / 2 << ", 4.05, 1.05]}, box: ["
    << xEast - xWest << ", 0.1, 2.1]}\n"
    << "  - {name: b1, pose: {xyz: [" << xLast + 0.06 << ", -1.15, 1.2]}, box: [0.02, 0.8, 0.6]}\n"
    << "  - {name: f1, pose: {xyz: [" << xLast + 1.2
    << ", -3.3, 0.36], rpy: [0, 0, 1.5708]}, box: [0.5, 0.5, 0.72]}\n"
    << "  - name: e1\n"
    << "    pose: {xyz: [-3.184, 1.8, 0.369]}\n"
    << "    box: [0.12, 0.05, 0.06]\n"
    << "    movable: true\n"
    << "    attached_to: {robot: c1, link: drawer_top}\n"
    << "locations:\n"
    << "  dock: {xyz: [-3.0, -2.5, 0]}\n"
    << "regions:\n";
  for (int i = 1; i <= rooms; ++i)
    s << "  r" << i << ": {min: [" << 4 * (i - 2) << ", -4, 0], max: [" << 4 * (i - 1)
      << ", 4, 2.1]}\n";
  return s.str();
}

// The facts in the shipped problem's order, so that rooms = 2 is that problem.
std::string problemText(int rooms) {
  std::ostringstream s;
  const std::string last = "r" + std::to_string(rooms);
  s << "; Spot erase-board family, " << rooms << " rooms (generated by tamp_bench).\n"
    << "(define (problem erase-board-" << rooms << "-rooms)\n"
    << "  (:domain spot-erase)\n"
    << "  (:objects dock - dock c1 - chest";
  for (int k = 1; k < rooms; ++k) s << " d" << k;
  s << " - door f1 - surface b1 - board e1 - eraser\n           ";
  for (int i = 1; i <= rooms; ++i) s << " r" << i;
  s << " - room)\n"
    << "  (:init (at dock) (robot-in r1) (hand-empty)\n"
    << "         (in-room dock r1) (in-room c1 r1)";
  for (int k = 1; k < rooms; ++k)
    s << "\n         (in-room d" << k << " r" << k << ") (in-room d" << k << " r" << k + 1 << ")";
  s << "\n         (in-room f1 " << last << ") (in-room b1 " << last << ")";
  for (int k = 1; k < rooms; ++k)
    s << "\n         (connects d" << k << " r" << k << " r" << k + 1 << ") (connects d" << k << " r"
      << k + 1 << " r" << k << ")";
  for (int k = 1; k < rooms; ++k)
    s << "\n         (opens-from d" << k << " r" << k << ") (closes-from d" << k << " r" << k + 1
      << ")";
  s << "\n         (in e1 c1))\n"
    << "  (:goal (erased b1)))\n";
  return s.str();
}

// Writes the family member into `dir`; returns the project file.
std::string writeFamilyMember(const fs::path& dir, int rooms, const Family& family) {
  fs::create_directories(dir);
  const std::string models = kProjects + "/models";
  const std::string acm = family.skills.resolve("spot.acm.yaml");
  project::Project p = family.skills;
  p.path = (dir / "project.yaml").string();
  p.domainFile = family.domain;
  p.problemFile = "problem.pddl";
  p.sceneFile = "scene.yaml";
  for (auto& skill : p.skills) {
    if (!skill.pathFile.empty()) skill.pathFile = family.skills.resolve(skill.pathFile);
    if (!skill.execution.program.empty())
      skill.execution.program = family.skills.resolve(skill.execution.program);
  }
  if (!writeFile(dir / "scene.yaml", sceneText(rooms, models, acm)) ||
      !writeFile(dir / "problem.pddl", problemText(rooms)) ||
      !writeFile(
          dir / "project.yaml",
          "# Spot erase-board family, " + std::to_string(rooms) +
              " rooms (generated by tamp_bench from the shipped spot-erase-board project)\n" +
              project::writeProject(p)))
    return "";
  return p.path;
}

void scalingTable(int seeds, int minRooms, int maxRooms, const std::string& keepDir) {
  std::printf("\n## Scaling: Spot erase-board with N rooms in a row, seeds 1..%d\n\n", seeds);
  const std::string shipped = kProjects + "/spot-erase-board/project.yaml";
  scene::MeshCache shippedMeshes;
  const project::LoadedProject base = project::loadProject(shipped, shippedMeshes);
  if (!base.ok()) {
    std::printf("cannot generate the family: %s does not load:\n%s", shipped.c_str(),
                base.diagnostics.formatAll().c_str());
    return;
  }
  Family family{base.project->resolve(base.project->domainFile), *base.project};

  fs::path root;
  bool temporary = keepDir.empty();
  if (temporary) {
    std::string tmpl = (fs::temp_directory_path() / "tamp_bench_XXXXXX").string();
    if (!::mkdtemp(tmpl.data())) {
      std::printf("cannot create a temporary directory\n");
      return;
    }
    root = tmpl;
  } else {
    root = keepDir;
  }
  std::printf(
      "Generated into %s%s; domain %s (unchanged); skills, objects and planner settings\n"
      "of %s.\n\n",
      root.c_str(), temporary ? " (removed at exit)" : "", family.domain.c_str(), shipped.c_str());
  std::printf("| %2s | %5s | %7s | %-9s | %6s | %6s | %6s | %10s | %5s | %8s | %-12s |\n", "N",
              "doors", "solved", "length", "median", "min", "max", "per action", "plans",
              "attempts", "coll");
  std::printf(
      "|----|-------|---------|-----------|--------|--------|--------|------------|-------|"
      "----------|--------------|\n");
  std::vector<double> logLength, logTime;
  std::vector<std::string> notes;
  for (int n = minRooms; n <= maxRooms; ++n) {
    const fs::path dir = root / ("rooms-" + std::to_string(n));
    const std::string file = writeFamilyMember(dir, n, family);
    if (file.empty()) {
      std::printf("| %2d | cannot write %s\n", n, dir.c_str());
      continue;
    }
    scene::MeshCache meshes;
    const project::LoadedProject lp = project::loadProject(file, meshes);
    if (!checkProject(file, lp)) continue;
    std::vector<Run> runs;
    std::vector<double> plans;
    for (int s = 1; s <= seeds; ++s) {
      runs.push_back(planOnce(lp, static_cast<std::uint64_t>(s)));
      plans.push_back(static_cast<double>(runs.back().taskPlans));
      std::fprintf(stderr, "rooms %d seed %d: %s %.3f s, %zu actions\n", n, s,
                   tamp::toString(runs.back().status), runs.back().timings.total,
                   runs.back().length);
    }
    const Summary m = summarize(runs);
    const std::string solved = std::to_string(m.solved) + "/" + std::to_string(m.runs);
    std::printf("| %2d | %5d | %7s | %-9s | %6s | %6s | %6s | %10s | %5s | %8s | %-12s |\n", n,
                n - 1, solved.c_str(), lengthText(m).c_str(), num(m.totalMed).c_str(),
                num(m.totalMin).c_str(), num(m.totalMax).c_str(), num(m.perActionMed).c_str(),
                num(median(plans), "%.0f").c_str(), num(m.attemptsMed, "%.0f").c_str(),
                collisionShare(m).c_str());
    std::fflush(stdout);
    if (m.solved > 0 && m.totalMed > 0) {
      logLength.push_back(std::log(m.lengthMed));
      logTime.push_back(std::log(m.totalMed));
    }
    if (m.solved < m.runs) notes.push_back("N = " + std::to_string(n) + ": " + m.firstFailure);
  }
  if (logLength.size() >= 2) {
    // Least squares on log(time) = a + b log(length): time ~ length^b.
    const double k = static_cast<double>(logLength.size());
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (std::size_t i = 0; i < logLength.size(); ++i) {
      sx += logLength[i];
      sy += logTime[i];
      sxx += logLength[i] * logLength[i];
      sxy += logLength[i] * logTime[i];
    }
    const double den = k * sxx - sx * sx;
    if (den > 0)
      std::printf(
          "\nFit of median time against median plan length: time ~ length^%.2f "
          "(1 = linear)\n",
          (k * sxy - sx * sy) / den);
  }
  if (!notes.empty()) {
    std::printf("\n");
    for (const auto& n : notes) std::printf("%s\n", n.c_str());
  }
  if (temporary) {
    std::error_code ec;
    fs::remove_all(root, ec);
  }
}

// ------------------------------------------------------------ families
// Whether what a run learned is what the member's geometry implies.
struct Expectation {
  std::vector<std::string> allowed;   // obstacles that may be learned
  std::vector<std::string> required;  // obstacles that must be
  bool somethingRequired = false;     // at least one fact must be learned
};

bool asExpected(const tamp::PlanResult& r, const Expectation& e) {
  if (!r.plan) return false;
  std::vector<std::string> learned;
  for (const std::string& f : r.plan->learnedFacts) {
    const auto a = f.find(' '), b = f.find(' ', a + 1);
    if (a == std::string::npos || b == std::string::npos) return false;
    learned.push_back(f.substr(a + 1, b - a - 1));
  }
  auto has = [](const std::vector<std::string>& v, const std::string& x) {
    return std::find(v.begin(), v.end(), x) != v.end();
  };
  for (const auto& o : learned)
    if (!has(e.allowed, o)) return false;
  for (const auto& o : e.required)
    if (!has(learned, o)) return false;
  return !e.somethingRequired || !learned.empty();
}

void familyTable(int members) {
  struct Config {
    std::string name;
    bool rooms;
    testing::SpotRoomsSpec spot;
    testing::TabletopSpec table;
  };
  std::vector<Config> configs;
  for (const auto& [c, r] : std::vector<std::pair<int, int>>{{2, 2}, {3, 2}, {3, 3}})
    for (const bool beside : {true, false}) {
      Config k{"spot-rooms " + std::to_string(c) + "x" + std::to_string(r) +
                   (beside ? " beside" : " far"),
               true,
               {},
               {}};
      k.spot.columns = c;
      k.spot.rows = r;
      k.spot.boardBesideDoor = beside;
      configs.push_back(k);
    }
  const std::pair<testing::Obstacles, const char*> layouts[] = {
      {testing::Obstacles::None, "none"},
      {testing::Obstacles::OneInFront, "one"},
      {testing::Obstacles::TwoInARow, "two"},
      {testing::Obstacles::OffToTheSide, "aside"}};
  for (const auto& [kind, label] : layouts) {
    Config k{std::string("tabletop ") + label, false, {}, {}};
    k.table.obstacles = kind;
    configs.push_back(k);
  }
  std::printf("\n## Generated families (tests/support/project_families.hpp), members 1..%d\n\n",
              members);
  std::printf(
      "Member k is generated with seed k and planned with seed k. task plans = the loop's task\n"
      "plans (1: no replanning); expected = runs whose learned facts are what the geometry\n"
      "implies (spot-rooms: only doors that lie in front of the board, at least one when the\n"
      "entry door does; tabletop: exactly the obstacles in front of the target).\n\n");
  std::printf("| %-20s | %6s | %6s | %6s | %6s | %6s | %9s | %10s | %9s | %8s |\n", "family",
              "solved", "median", "min", "max", "IQR", "length", "task plans", "attempts",
              "expected");
  std::printf(
      "|----------------------|--------|--------|--------|--------|--------|-----------|"
      "------------|-----------|----------|\n");
  const fs::path root =
      fs::temp_directory_path() / ("tamp-bench-families-" + std::to_string(::getpid()));
  for (const Config& k : configs) {
    std::vector<Run> runs;
    std::vector<double> taskPlans;
    int expected = 0;
    std::string firstFailure;
    for (int m = 1; m <= members; ++m) {
      const fs::path dir = root / (k.name + "-" + std::to_string(m));
      fs::remove_all(dir);
      fs::create_directories(dir);
      Expectation e;
      fs::path project;
      try {
        if (k.rooms) {
          testing::SpotRoomsSpec spec = k.spot;
          spec.seed = static_cast<std::uint64_t>(m);
          const auto fam = testing::writeSpotRooms(dir, spec, kProjects);
          project = fam.project;
          e.allowed = fam.doorsBlockingBoard;
          e.somethingRequired = fam.boardInEntrySwing;
        } else {
          testing::TabletopSpec spec = k.table;
          spec.seed = static_cast<std::uint64_t>(m);
          const auto fam = testing::writeTabletop(dir, spec, kProjects);
          project = fam.project;
          e.allowed = fam.inFront;
          e.required = fam.inFront;
        }
      } catch (const std::exception& ex) {
        if (firstFailure.empty()) firstFailure = std::string("generator: ") + ex.what();
        continue;
      }
      scene::MeshCache meshes;
      const project::LoadedProject lp = project::loadProject(project.string(), meshes);
      if (!lp.ok()) {
        if (firstFailure.empty()) firstFailure = "does not load: " + lp.diagnostics.formatAll();
        continue;
      }
      tamp::PlanResult r;
      const Run run = planOnce(lp, static_cast<std::uint64_t>(m), &r);
      taskPlans.push_back(static_cast<double>(run.taskPlans));
      if (asExpected(r, e)) ++expected;
      std::fprintf(stderr, "%s member %d: %s %.3f s\n", k.name.c_str(), m, tamp::toString(r.status),
                   run.timings.total);
      runs.push_back(run);
    }
    const Summary s = summarize(runs);
    const std::string solved = std::to_string(s.solved) + "/" + std::to_string(members);
    const std::string tp =
        num(median(taskPlans), "%.0f") + " [" +
        num(taskPlans.empty() ? std::nan("")
                              : *std::min_element(taskPlans.begin(), taskPlans.end()),
            "%.0f") +
        "-" +
        num(taskPlans.empty() ? std::nan("")
                              : *std::max_element(taskPlans.begin(), taskPlans.end()),
            "%.0f") +
        "]";
    const std::string att =
        num(s.attemptsMed, "%.0f") + " (" + num(s.explAttemptsMed, "%.0f") + ")";
    const std::string exp = std::to_string(expected) + "/" + std::to_string(members);
    std::printf("| %-20s | %6s | %6s | %6s | %6s | %6s | %9s | %10s | %9s | %8s |\n",
                k.name.c_str(), solved.c_str(), num(s.totalMed).c_str(), num(s.totalMin).c_str(),
                num(s.totalMax).c_str(), num(s.totalIqr).c_str(), lengthText(s).c_str(), tp.c_str(),
                att.c_str(), exp.c_str());
    std::fflush(stdout);
    if (s.solved < static_cast<std::size_t>(members)) {
      const std::string why = !s.firstFailure.empty() ? s.firstFailure : firstFailure;
      std::printf("  %s: first failure: %s\n", k.name.c_str(), why.c_str());
    }
  }
  std::error_code ec;
  fs::remove_all(root, ec);
}

[[noreturn]] void usage(const char* argv0, int code) {
  std::fprintf(code ? stderr : stdout,
               "usage: %s [--seeds N] [--project NAME] [--scaling-seeds K] [--rooms A..B]\n"
               "          [--no-projects] [--no-scaling] [--keep-family DIR] [--no-sampling]\n"
               "          [--sample-hz HZ] [--time-limit S] [--family-seeds K] [--no-families]\n"
               "          [--task-planners gbfs,eager-gbfs,...] [--geometry proxy|exact|both]\n"
               "  --seeds N          seeds 1..N per shipped project (default 20)\n"
               "  --project NAME     only projects/NAME\n"
               "  --scaling-seeds K  seeds 1..K per family member (default 5)\n"
               "  --rooms A..B       family sizes (default 2..8)\n"
               "  --keep-family DIR  write the generated family into DIR and keep it\n"
               "  --no-sampling      do not sample the collision-check share\n"
               "  --sample-hz HZ     samples per CPU second (default 1000)\n"
               "  --time-limit S     cap each run at S seconds (default: the project's)\n"
               "  --family-seeds K   members 1..K per generated family (default 5)\n"
               "  --no-families      do not run the generated families\n"
               "  --task-planners L  also plan every project and family member 1..K with each\n"
               "                     task planner of the comma-separated list L (seed 1)\n"
               "  --geometry G       proxy (default) or exact collision geometry for every\n"
               "                     run; both: the shipped projects with each, side by side\n",
               argv0);
  std::exit(code);
}

int intArg(const char* argv0, const char* text) {
  char* end = nullptr;
  const long v = std::strtol(text, &end, 10);
  if (!end || *end || v < 1 || v > 100000) usage(argv0, 2);
  return static_cast<int>(v);
}

}  // namespace

// --task-planners: the same projects planned with each task planner (the
// project's own setting replaced), for choosing the default (issue 13):
// plan length (actions) and total time per run, seed 1, on the shipped
// projects and on generated family members 1..K.
void taskPlannerTable(const std::vector<std::string>& planners, int members) {
  std::vector<std::pair<std::string, fs::path>> cases;
  std::error_code ec;
  std::vector<fs::path> shipped;
  for (const auto& e : fs::directory_iterator(kProjects, ec))
    if (fs::exists(e.path() / "project.yaml")) shipped.push_back(e.path() / "project.yaml");
  std::sort(shipped.begin(), shipped.end());
  for (const auto& f : shipped) cases.emplace_back(f.parent_path().filename().string(), f);
  const fs::path root =
      fs::temp_directory_path() / ("tamp-bench-planners-" + std::to_string(::getpid()));
  for (int m = 1; m <= members; ++m) {
    testing::SpotRoomsSpec spot;
    spot.columns = 2;
    spot.rows = 2;
    spot.seed = static_cast<std::uint64_t>(m);
    const fs::path d = root / ("spot-rooms-2x2-" + std::to_string(m));
    fs::create_directories(d);
    cases.emplace_back("spot-rooms 2x2 #" + std::to_string(m),
                       testing::writeSpotRooms(d, spot, kProjects).project);
    for (const auto kind : {testing::Obstacles::OneInFront, testing::Obstacles::TwoInARow}) {
      testing::TabletopSpec table;
      table.seed = static_cast<std::uint64_t>(m);
      table.obstacles = kind;
      const std::string label = kind == testing::Obstacles::OneInFront ? "one" : "two";
      const fs::path t = root / ("tabletop-" + label + "-" + std::to_string(m));
      fs::create_directories(t);
      cases.emplace_back("tabletop " + label + " #" + std::to_string(m),
                         testing::writeTabletop(t, table, kProjects).project);
    }
  }
  std::printf("\n## Task planners (the project's task_planner replaced), seed 1\n\n");
  std::printf("Each cell: actions of the refined plan (total seconds); - = not solved.\n\n");
  std::printf("| %-24s |", "project");
  for (const auto& p : planners) std::printf(" %-16s |", p.c_str());
  std::printf("\n|--------------------------|");
  for (std::size_t i = 0; i < planners.size(); ++i) std::printf("------------------|");
  std::printf("\n");
  std::vector<std::vector<double>> lengths(planners.size()), times(planners.size());
  std::vector<int> solved(planners.size(), 0), shortest(planners.size(), 0);
  for (const auto& [name, file] : cases) {
    scene::MeshCache meshes;
    const project::LoadedProject lp = project::loadProject(file.string(), meshes);
    if (!lp.ok()) {
      std::printf("| %-24s | does not load |\n", name.c_str());
      continue;
    }
    std::vector<Run> runs;
    for (const auto& p : planners) {
      project::LoadedProject with = lp;
      with.project->planner.taskPlanner = p;
      runs.push_back(planOnce(with, 1));
      std::fprintf(stderr, "%s with %s: %s %.3f s\n", name.c_str(), p.c_str(),
                   tamp::toString(runs.back().status), runs.back().timings.total);
    }
    std::size_t best = SIZE_MAX;
    for (const Run& r : runs)
      if (r.status == tamp::PlanStatus::Solved) best = std::min(best, r.length);
    std::printf("| %-24s |", name.c_str());
    for (std::size_t i = 0; i < runs.size(); ++i) {
      const Run& r = runs[i];
      if (r.status != tamp::PlanStatus::Solved) {
        std::printf(" %-16s |", "-");
        continue;
      }
      ++solved[i];
      if (r.length == best) ++shortest[i];
      lengths[i].push_back(static_cast<double>(r.length));
      times[i].push_back(r.timings.total);
      const std::string cell = std::to_string(r.length) + " (" + num(r.timings.total, "%.2f") + ")";
      std::printf(" %-16s |", cell.c_str());
    }
    std::printf("\n");
    std::fflush(stdout);
  }
  std::printf("| %-24s |", "solved / shortest");
  for (std::size_t i = 0; i < planners.size(); ++i) {
    const std::string cell = std::to_string(solved[i]) + " / " + std::to_string(shortest[i]);
    std::printf(" %-16s |", cell.c_str());
  }
  std::printf("\n| %-24s |", "median time");
  for (std::size_t i = 0; i < planners.size(); ++i)
    std::printf(" %-16s |", num(median(times[i]), "%.2f").c_str());
  std::printf("\n(%zu projects; shortest = solved with the fewest actions any planner found)\n",
              cases.size());
  fs::remove_all(root, ec);
}

int main(int argc, char** argv) {
  int seeds = 20, scalingSeeds = 5, minRooms = 2, maxRooms = 8, familySeeds = 5;
  bool families = true;
  std::vector<std::string> taskPlanners;
  double hz = 1000;
  bool projects = true, scaling = true, compareGeometry = false;
  std::string only, keep;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> const char* {
      if (i + 1 >= argc) usage(argv[0], 2);
      return argv[++i];
    };
    if (a == "--seeds") {
      seeds = intArg(argv[0], value());
    } else if (a == "--project") {
      only = value();
    } else if (a == "--scaling-seeds") {
      scalingSeeds = intArg(argv[0], value());
    } else if (a == "--rooms") {
      const std::string r = value();
      const auto dots = r.find("..");
      if (dots == std::string::npos) {
        minRooms = maxRooms = intArg(argv[0], r.c_str());
      } else {
        minRooms = intArg(argv[0], r.substr(0, dots).c_str());
        maxRooms = intArg(argv[0], r.substr(dots + 2).c_str());
      }
      if (minRooms < 2 || maxRooms < minRooms) usage(argv[0], 2);
    } else if (a == "--no-projects") {
      projects = false;
    } else if (a == "--no-scaling") {
      scaling = false;
    } else if (a == "--keep-family") {
      keep = value();
    } else if (a == "--time-limit") {
      gTimeLimit = intArg(argv[0], value());
    } else if (a == "--family-seeds") {
      familySeeds = intArg(argv[0], value());
    } else if (a == "--no-families") {
      families = false;
    } else if (a == "--task-planners") {
      std::stringstream list(value());
      for (std::string p; std::getline(list, p, ',');)
        if (!p.empty()) taskPlanners.push_back(p);
    } else if (a == "--geometry") {
      const std::string g = value();
      if (g != "proxy" && g != "exact" && g != "both") usage(argv[0], 2);
      gExactGeometry = g == "exact";
      compareGeometry = g == "both";
    } else if (a == "--no-sampling") {
      hz = 0;
    } else if (a == "--sample-hz") {
      hz = intArg(argv[0], value());
    } else if (a == "--help" || a == "-h") {
      usage(argv[0], 0);
    } else {
      std::fprintf(stderr, "%s: unknown option %s\n", argv[0], a.c_str());
      usage(argv[0], 2);
    }
  }

  std::string command;
  for (int i = 0; i < argc; ++i) {
    const std::string a = argv[i];
    const bool quote = a.empty() || a.find_first_of(" \t'\"$\\") != std::string::npos;
    command += (i ? " " : "") + (quote ? "'" + a + "'" : a);
  }
  std::printf("$ %s\n", command.c_str());
  char date[64];
  const std::time_t now = std::time(nullptr);
  std::strftime(date, sizeof date, "%Y-%m-%d %H:%M:%S %Z", std::localtime(&now));
  double load[3] = {0, 0, 0};
  if (getloadavg(load, 3) < 0) load[0] = load[1] = load[2] = std::nan("");
#ifdef NDEBUG
  const char* build = "Release (NDEBUG)";
#else
  const char* build = "NOT a release build (assertions on): figures are not comparable";
#endif
  std::printf("%s; %ld cores online; load average %.2f %.2f %.2f; build %s\n", date,
              sysconf(_SC_NPROCESSORS_ONLN), load[0], load[1], load[2], build);

  sampler::start(hz);
  std::printf("collision share: %s\n", sampler::gStatus.c_str());
  if (projects && compareGeometry) geometryTable(seeds, only);
  if (projects && !compareGeometry) projectTable(seeds, only);
  if (scaling) scalingTable(scalingSeeds, minRooms, maxRooms, keep);
  if (families) familyTable(familySeeds);
  if (!taskPlanners.empty()) taskPlannerTable(taskPlanners, familySeeds);
  sampler::stop();
  if (getloadavg(load, 3) < 0) load[0] = load[1] = load[2] = std::nan("");
  std::printf(
      "\nEnd: load average %.2f %.2f %.2f; tamp::plan CPU time %.1f s over %.1f s wall "
      "(%.0f%%; below 100%% the process waited for a core)\n",
      load[0], load[1], load[2], gCpuSum, gWallSum, gWallSum > 0 ? 100 * gCpuSum / gWallSum : 0.0);
  return 0;
}

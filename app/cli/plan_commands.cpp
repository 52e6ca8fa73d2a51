#include "plan_commands.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>

#include "exit_codes.hpp"
#include "files.hpp"
#include "tasp/collision/collision.hpp"
#include "tasp/common/files.hpp"
#include "tasp/motion/motion.hpp"
#include "tasp/project/planner_options.hpp"
#include "tasp/project/project.hpp"
#include "tasp/project/trust.hpp"
#include "tasp/scene/mesh.hpp"
#include "tasp/scene/package_resolver.hpp"
#include "tasp/symbolic/search.hpp"
#include "tasp/tamp/tamp.hpp"
#include "tasp/verify/verify.hpp"

namespace tasp::cli {
namespace {

// A refined plan document larger than this is refused before it is parsed.
constexpr std::size_t kMaxPlanBytes = std::size_t{64} << 20;

int exitFor(tamp::PlanStatus s) {
  switch (s) {
    case tamp::PlanStatus::Solved: return kSuccess;
    case tamp::PlanStatus::Unsolvable: return kUnsolvable;
    case tamp::PlanStatus::Failed: return kNoPlanFound;
    case tamp::PlanStatus::TimeLimit: return kTimeLimit;
    case tamp::PlanStatus::Cancelled: return kCancelled;
    case tamp::PlanStatus::InputError: return kInputError;
  }
  return kInternalError;
}

std::string seconds(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f s", s);
  return buf;
}

// The project (a file, or a folder holding project.yaml) loaded under the
// run's stop token, its packages found through `packagePaths` first; an exit
// code when it cannot be used (cancelled while loading: 22).
std::optional<int> loadProjectOrFail(const std::string& path,
                                     const std::vector<std::string>& packagePaths,
                                     scene::MeshCache& meshes, const StopToken& stop,
                                     project::LoadedProject& out) {
  out = project::loadProject(project::projectFilePath(path), meshes,
                             scene::PackageResolver::fromEnvironment(packagePaths),
                             Budget().withToken(stop));
  if (!out.diagnostics.empty()) std::cerr << out.diagnostics.formatAll();
  if (stop.stopRequested()) return kCancelled;
  if (!out.ok()) return kInputError;
  return std::nullopt;
}

// The hook where `tasp execute` checks a plan before any of it runs: a plan
// file is a document like any other, and a tampered one (reversed times, an
// arm at 100 rad, a base path through a wall) must be refused, not played.
// What it checks now: times finite, from 0, increasing (a zero time step
// only where nothing moves), actions in time order; every value finite and
// within the scene's magnitude; joint values within their limits; the
// recorded resolution sane; then the independent verifier (core/verify, as
// `tasp verify`: collisions, continuity, envelopes, effects), at the
// project's own resolution. Names were
// checked when the plan was read (tamp::readRefinedPlan).
bool verifyPlanBeforeExecution(const project::LoadedProject& lp, const tamp::RefinedPlan& plan,
                               std::string& error) {
  constexpr double kMaxSeconds = 1e9;
  const scene::Scene& sc = *lp.scene;
  auto bad = [&](std::string why) {
    error = std::move(why);
    return false;
  };
  if (!std::isfinite(plan.duration) || plan.duration < 0 || plan.duration > kMaxSeconds)
    return bad("the plan's duration is not a sane number of seconds");
  if (!std::isfinite(plan.resolution) || plan.resolution < 1e-4 || plan.resolution > 1)
    return bad("the plan's resolution is not within [1e-4, 1]");
  double lastEnd = 0;
  for (std::size_t i = 0; i < plan.actions.size(); ++i) {
    const tamp::RefinedAction& a = plan.actions[i];
    const std::string where = "action " + std::to_string(i + 1) + " " + a.text();
    if (!std::isfinite(a.start) || !std::isfinite(a.end) || a.start < 0 || a.end > kMaxSeconds ||
        a.end < a.start)
      return bad(where + ": its start and end times are not in order");
    if (a.start < lastEnd - 1e-6)
      return bad(where + ": it starts before the action before it ends");
    lastEnd = a.end;
    for (std::size_t k = 0; k < a.segments.size(); ++k) {
      const skills::Segment& seg = a.segments[k];
      const std::string at = where + ", segment " + std::to_string(k + 1);
      const auto& times = seg.trajectory.times;
      const auto& wps = seg.trajectory.waypoints;
      if (!times.empty() && times.size() != wps.size())
        return bad(at + ": " + std::to_string(times.size()) + " times for " +
                   std::to_string(wps.size()) + " waypoints");
      for (std::size_t w = 0; w < times.size(); ++w) {
        if (!std::isfinite(times[w]) || times[w] < 0 || times[w] > kMaxSeconds)
          return bad(at + ": time " + std::to_string(w + 1) + " is not a sane number of seconds");
        if (w > 0 && times[w] < times[w - 1])
          return bad(at + ": its times run backwards at waypoint " + std::to_string(w + 1));
        if (w > 0 && times[w] == times[w - 1] && wps[w] != wps[w - 1])
          return bad(at + ": waypoint " + std::to_string(w + 1) +
                     " moves in no time (its time does not increase)");
      }
      const auto& model = *sc.robots[static_cast<std::size_t>(seg.robot)].model;
      for (std::size_t w = 0; w < wps.size(); ++w) {
        for (std::size_t v = 0; v < wps[w].size(); ++v) {
          const double x = wps[w][v];
          if (!std::isfinite(x) || std::abs(x) > scene::kMaxMagnitude)
            return bad(at + ": waypoint " + std::to_string(w + 1) + " holds a value beyond 1e6");
          if (seg.base || v >= seg.variables.size()) continue;
          const scene::Variable& var =
              model.variables()[static_cast<std::size_t>(seg.variables[v])];
          if (!var.continuous && (x < var.lower - 1e-6 || x > var.upper + 1e-6))
            return bad(at + ": waypoint " + std::to_string(w + 1) + " puts joint " +
                       tasp::quoted(var.name) + " at " + std::to_string(x) +
                       ", outside its limits");
        }
      }
    }
  }
  verify::VerifyOptions vo;
  vo.resolution = lp.project->planner.resolution;
  const verify::VerifyResult v = verify::verifyPlanText(lp, tamp::refinedPlanJson(plan), vo);
  if (!v.valid) {
    std::string problems;
    for (std::size_t i = 0; i < v.failures.size() && i < 5; ++i)
      problems += "\n  " + verify::formatFailure(v.failures[i]);
    if (v.failures.size() > 5)
      problems += "\n  ... and " + std::to_string(v.failures.size() - 5) + " more";
    return bad("the plan does not pass the independent check (tasp verify):" + problems);
  }
  return true;
}

// The programs the project would run, with what the trust file says.
void printPrograms(const std::vector<project::ProgramUse>& uses,
                   const project::TrustList& trusted) {
  if (uses.empty()) return;
  std::cout << "programs (tasp execute runs them only with --allow-programs or when trusted in "
            << (project::trustFilePath().empty() ? std::string("the trust file")
                                                 : project::trustFilePath())
            << "):\n";
  for (const project::ProgramUse& u : uses)
    std::cout << "  " << u.commandLine << "    # skill " << u.skill
              << (trusted.commandLines.count(u.commandLine) ? ", trusted" : ", not trusted")
              << "\n";
}

// Applies `--set KEY=VALUE` overrides to the loaded project's planner
// settings; "" or what is wrong with one of them.
std::string applySettings(const std::vector<std::string>& sets, project::PlannerSettings& s) {
  for (const std::string& kv : sets) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos || eq == 0) return "--set takes KEY=VALUE, got " + tasp::quoted(kv);
    const std::string key = kv.substr(0, eq), value = kv.substr(eq + 1);
    for (const auto& o : project::plannerOptions()) {
      if (o.key != key || o.kind != project::PlannerOption::Kind::Choice) continue;
      const auto names = plannerChoices(o.choicesOf);
      if (std::find(names.begin(), names.end(), value) == names.end())
        return tasp::quoted(value) + " is not a " + o.label + " (--set " + key + "=...)";
    }
    if (auto why = project::setOptionValue(s, key, value)) return *why + " (--set)";
  }
  return "";
}

}  // namespace

std::vector<std::string> plannerChoices(const std::string& choicesOf) {
  if (choicesOf == "task_planners") return symbolic::plannerNames();
  if (choicesOf == "motion_planners") return motion::plannerNames();
  return {};
}

int runProjectCheck(const std::string& path, const std::vector<std::string>& packagePaths,
                    const StopToken& stop) {
  scene::MeshCache meshes;
  project::LoadedProject lp;
  if (auto rc = loadProjectOrFail(path, packagePaths, meshes, stop, lp)) return *rc;
  // The initial state under the collision semantics' load-time rule.
  const collision::CollisionWorld world(lp.scene);
  if (const auto r = world.checkStatic(scene::SceneState(lp.scene)); r.collision) {
    std::cerr << lp.project->resolve(lp.project->sceneFile)
              << ": error: the initial state is in collision: " << r.describe() << "\n";
    return kInputError;
  }
  const auto trusted = project::readTrustFile(project::trustFilePath());
  if (!trusted.error.empty()) std::cerr << "tasp: warning: " << trusted.error << "\n";
  printPrograms(project::programsOf(*lp.project), trusted);
  std::cerr << project::projectFilePath(path) << ": ok (" << lp.project->skills.size()
            << " skills, " << lp.problem->objects.size() << " objects)\n";
  return kSuccess;
}

int runPlan(const PlanCommandOptions& o, const StopToken& stop) {
  // The output folder first: a run that cannot write its result fails now,
  // not after minutes of planning.
  std::optional<PlanOutputs> outputs;
  if (!o.outDir.empty()) {
    outputs.emplace(o.outDir);
    if (std::string why = outputs->prepare(); !why.empty()) {
      std::cerr << "tasp plan: error: " << why << "\n";
      return kOutputError;
    }
  }
  scene::MeshCache meshes;
  project::LoadedProject lp;
  if (auto rc = loadProjectOrFail(o.project, o.packagePaths, meshes, stop, lp)) return *rc;
  if (std::string why = applySettings(o.sets, lp.project->planner); !why.empty()) {
    std::cerr << "tasp plan: error: " << why << "\n";
    return kUsageError;
  }

  tamp::PlanOptions po;
  po.budget = Budget().withToken(stop);
  po.timeLimit = o.timeLimit;  // 0: no limit at all
  po.seed = o.seed;
  if (o.noFailureReasoning) po.failureReasoning = false;
  if (o.anytime) po.anytime = true;
  po.exactGeometry = o.geometry == "exact";
  if (o.verbose)
    po.progress = [](const ProgressEvent& e) {
      std::cerr << "[" << e.kind << "] " << e.message << "\n";
    };
  std::string outputError;
  auto noteOutput = [&](std::string why) {
    if (!why.empty() && outputError.empty()) outputError = std::move(why);
  };
  if (outputs) {
    // Every better plan is on disk as soon as it is found: an anytime run
    // stopped hard (kill) keeps its best plan.
    po.onPlan = [&](const tamp::RefinedPlan& plan) {
      noteOutput(outputs->commitPlan(tamp::refinedPlanJson(plan), plan.symbolicPlan()));
    };
  }
  const tamp::PlanResult r = tamp::plan(lp, po);

  // The run's outputs as one set, the status last.
  auto commitEnd = [&](const std::string& status, const std::string& message) {
    if (!outputs) return;
    const std::string planJson = r.plan ? tamp::refinedPlanJson(*r.plan) : std::string();
    const std::string planText = r.plan ? r.plan->symbolicPlan() : std::string();
    noteOutput(outputs->commitEnd(tamp::refinementLogJson(r.log), r.plan ? &planJson : nullptr,
                                  r.plan ? &planText : nullptr, status, message));
  };
  auto finish = [&](int code) -> int {
    if (!outputError.empty()) {
      std::cerr << "tasp plan: error: " << outputError << "\n";
      return kOutputError;
    }
    return code;
  };

  const auto& t = r.log.timings;
  const std::string timing = seconds(t.total) + " (task planning " + seconds(t.taskPlanning) +
                             ", refinement " + seconds(t.refinement) + ", explanation " +
                             seconds(t.explanation) + ")";
  // Each fact once, though branches of the refinement graph may learn it
  // again (the log keeps every learning).
  std::string learned;
  std::set<std::string> said;
  for (const auto& l : r.log.learned)
    if (said.insert(l.fact).second) learned += " " + l.fact;
  if (!r.plan) {
    std::cerr << "tasp plan: " << tamp::toString(r.status) << ": " << r.reason << "\n"
              << "tasp plan: " << r.log.taskPlans.size() << " task plans, " << r.log.attempts.size()
              << " refinement attempts, learned:" << (learned.empty() ? " nothing" : learned)
              << "; " << timing << "\n";
    commitEnd(tamp::toString(r.status), r.reason);
    return finish(exitFor(r.status));
  }
  std::cout << r.plan->symbolicPlan();
  std::map<std::string, int> perSkill;
  for (const auto& a : r.plan->actions) ++perSkill[a.skill.empty() ? "(symbolic)" : a.skill];
  std::string skills;
  for (const auto& [k, v] : perSkill)
    skills += (skills.empty() ? "" : ", ") + std::to_string(v) + " " + k;
  std::cerr << "tasp plan: solved, " << r.plan->actions.size() << " actions (" << skills << "), "
            << r.log.taskPlans.size()
            << " task plans, learned:" << (learned.empty() ? " nothing" : learned) << "; " << timing
            << "; " << seconds(r.plan->duration) << " of motion\n";
  if (!r.log.anytimeEnd.empty()) {
    std::string sizes;
    for (const auto& i : r.log.improvements)
      sizes += (sizes.empty() ? "" : " -> ") + std::to_string(i.actions);
    std::cerr << "tasp plan: anytime: " << r.log.improvements.size() << " plan(s), actions "
              << sizes << "; stopped at " << r.log.anytimeEnd << "\n";
  }
  if (o.check) {
    // The verifier reads the plan as written (plan.json from disk with
    // --out: onPlan committed it), never the planner's memory: what a user
    // gets is what is checked.
    std::string text = tamp::refinedPlanJson(*r.plan);
    if (outputs) {
      std::ifstream in(std::filesystem::path(o.outDir) / "plan.json", std::ios::binary);
      std::stringstream written;
      written << in.rdbuf();
      if (in) text = written.str();
    }
    verify::VerifyOptions vo;
    vo.resolution = r.plan->resolution;
    vo.budget = Budget().withToken(stop);
    const verify::VerifyResult v = verify::verifyPlanText(lp, text, vo);
    if (!v.valid) {
      std::cerr << "tasp plan: the independent check FAILED (tasp verify, " << v.failures.size()
                << " failure(s)):\n";
      for (const auto& f : v.failures) std::cerr << "  " << verify::formatFailure(f) << "\n";
      if (v.stopped != StopReason::None) std::cerr << "  (stopped before the end of the plan)\n";
      commitEnd("check-failed", "the refined plan failed the independent check");
      return finish(kInternalError);
    }
    std::cerr << "tasp plan: independent check passed (tasp verify: " << v.segmentsChecked
              << " segments, " << v.statesChecked << " states at " << v.resolution << ")\n";
  }
  commitEnd(tamp::toString(r.status), "");
  return finish(kSuccess);
}

int runExecute(const ExecuteCommandOptions& o, const StopToken& stop) {
  scene::MeshCache meshes;
  project::LoadedProject lp;
  if (auto rc = loadProjectOrFail(o.project, o.packagePaths, meshes, stop, lp)) return *rc;
  // Consent: the project's programs run only when the user said so.
  const std::vector<project::ProgramUse> uses = project::programsOf(*lp.project);
  if (!uses.empty() && !o.allowPrograms) {
    const std::string trustFile = project::trustFilePath();
    const project::TrustList trusted = project::readTrustFile(trustFile);
    if (!trusted.error.empty()) std::cerr << "tasp execute: warning: " << trusted.error << "\n";
    const auto refused = project::untrusted(uses, trusted);
    if (!refused.empty()) {
      std::cerr << "tasp execute: error: the project runs " << refused.size()
                << (refused.size() == 1 ? " program" : " programs")
                << " you have not allowed; nothing was run:\n";
      for (const auto& u : refused)
        std::cerr << "  " << u.commandLine << "    # skill " << u.skill << "\n";
      std::cerr << "tasp execute: run them with --allow-programs, or add each line to "
                << (trustFile.empty() ? std::string("the trust file") : trustFile)
                << " (the studio's \"Trust this project's programs?\" does)\n";
      return kNotTrusted;
    }
  }
  FileText file = readRegularFile(o.plan, kMaxPlanBytes);
  if (!file.text) {
    std::cerr << "tasp execute: error: cannot read " << o.plan << ": it " << file.error << "\n";
    return kInputError;
  }
  std::string error;
  const auto plan = tamp::readRefinedPlan(*file.text, lp, error);
  if (!plan) {
    std::cerr << o.plan << ": error: " << tasp::printable(error, 400) << "\n";
    return kInputError;
  }
  if (!verifyPlanBeforeExecution(lp, *plan, error)) {
    std::cerr << o.plan << ": error: refusing to execute: " << error << "\n";
    return kInputError;
  }
  tamp::ExecuteOptions eo;
  eo.noise = o.noise;
  eo.failureRate = o.failureRate;
  eo.seed = o.seed;
  eo.replan = o.replan;
  eo.budget = o.timeLimit && *o.timeLimit > 0 ? Budget::seconds(*o.timeLimit, stop)
                                              : Budget().withToken(stop);
  if (o.verbose)
    eo.progress = [](const ProgressEvent& e) {
      std::cerr << "[" << e.kind << "] " << e.message << "\n";
    };
  const tamp::ExecuteResult r = tamp::execute(lp, *plan, eo);
  for (const auto& a : r.actions) {
    std::cout << a.action << " ; " << (a.skill.empty() ? "symbolic" : a.skill) << ": " << a.outcome;
    if (a.deviation > 0) std::cout << ", deviation " << a.deviation;
    if (!a.message.empty()) std::cout << " (" << a.message << ")";
    std::cout << "\n";
  }
  for (const auto& rp : r.replans) {
    std::cerr << "tasp execute: replanned at action " << rp.atAction + 1 << " (" << rp.reason
              << "): " << rp.status;
    if (rp.actions > 0) std::cerr << ", " << rp.actions << " actions";
    for (const auto& f : rp.learned) std::cerr << ", learned " << f;
    if (!rp.message.empty()) std::cerr << ": " << rp.message;
    std::cerr << "\n";
  }
  if (!r.success) {
    std::cerr << "tasp execute: failed: " << r.reason << "\n";
    if (stop.stopRequested()) return kCancelled;
    if (eo.budget.exhausted() == StopReason::TimeLimit) return kTimeLimit;
    return kExecutionFailed;
  }
  std::cerr
      << "tasp execute: done, " << r.actions.size() << " actions, " << r.refinedAgain
      << " replanned (head or whole action) after a skill ended away from its nominal effect, "
      << r.replans.size() << " task-level replans\n";
  return kSuccess;
}

}  // namespace tasp::cli

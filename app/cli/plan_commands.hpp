#pragma once
// `tasp plan` and `tasp project check`: the TASP planner on a project file.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "tasp/common/budget.hpp"

namespace tasp::cli {

struct PlanCommandOptions {
  std::string project;
  std::optional<double> timeLimit;    // overrides the project's planner.time_limit
  std::optional<std::uint64_t> seed;  // overrides planner.seed
  std::string outDir;                 // plan.json, log.json, plan.txt
  bool noFailureReasoning = false;
  bool anytime = false;            // keep improving until the time limit (planner.anytime)
  std::string geometry = "proxy";  // --geometry proxy|exact (tamp::PlanOptions::exactGeometry)
  bool check = true;     // verify the written plan with the independent verifier (core/verify)
  bool verbose = false;  // progress events on stderr
  std::vector<std::string> packagePaths;  // --package-path, in order
  // --set KEY=VALUE: planner settings of the project overridden by key
  // (project::plannerOptions(), the table the studio's form is made from).
  std::vector<std::string> sets;
};
// The names a planner setting of kind Choice accepts (task or motion planners).
std::vector<std::string> plannerChoices(const std::string& choicesOf);
int runPlan(const PlanCommandOptions& o, const StopToken& stop);

struct ExecuteCommandOptions {
  std::string project;
  std::string plan;  // plan.json written by `tasp plan --out`
  std::optional<double> noise, failureRate, timeLimit;
  std::uint64_t seed = 1;
  bool verbose = false;
  bool allowPrograms = false;             // run the project's programs without the trust file
  bool replan = true;                     // replan at the task level when an action cannot go on
  std::vector<std::string> packagePaths;  // --package-path, in order
};
int runExecute(const ExecuteCommandOptions& o, const StopToken& stop);
// Also lists the programs the project would run (`tasp execute` asks first).
int runProjectCheck(const std::string& project, const std::vector<std::string>& packagePaths,
                    const StopToken& stop);

}  // namespace tasp::cli

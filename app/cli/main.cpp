// `tasp`: the headless front end of TASP Studio. Thin: parses the command
// line (CLI11) and calls the core through commands.cpp.

#include <csignal>
#include <exception>
#include <iostream>

#include <CLI/CLI.hpp>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "tasp/symbolic/search.hpp"

namespace {

tasp::StopSource* gStop = nullptr;

extern "C" void onSignal(int) {
  // Lock-free atomic store: safe in a signal handler. The search sees it at
  // its next budget poll and returns its best result so far.
  if (gStop) gStop->requestStop();
}

std::string plannerList() {
  std::string s;
  for (const auto& n : tasp::symbolic::plannerNames()) s += (s.empty() ? "" : ", ") + n;
  return s;
}

const char* kExitCodes =
    "Exit codes:\n"
    "  0   solved / plan valid / no errors\n"
    "  10  unsolvable (proved)          11  plan invalid (validate)\n"
    "  20  time limit, no plan          21  memory limit, no plan\n"
    "  22  cancelled, no plan\n"
    "  30  usage error                  31  input error (file, syntax, semantics,\n"
    "                                       unsupported construct)\n"
    "  40  internal error\n";

}  // namespace

int main(int argc, char** argv) {
  using namespace tasp::cli;
  tasp::StopSource stop;
  gStop = &stop;
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);

  CLI::App app{
      "tasp: Task and Skill Planning, headless.\n"
      "Classical PDDL planning, plan validation and diagnostics.",
      "tasp"};
  app.footer(kExitCodes);
  app.set_version_flag("--version", std::string("tasp ") + TASP_VERSION);
  app.require_subcommand(1);

  SolveOptions so;
  auto* solve = app.add_subcommand("solve", "Find a plan; print it in IPC format on stdout");
  solve->add_option("domain", so.domain, "PDDL domain file")->required();
  solve->add_option("problem", so.problem, "PDDL problem file")->required();
  solve->add_option("--planner", so.planner, "Search: " + plannerList())
      ->check(CLI::IsMember(tasp::symbolic::plannerNames()))
      ->capture_default_str();
  solve->add_option("--time-limit", so.timeLimit, "Seconds for grounding and search (0: none)")
      ->check(CLI::NonNegativeNumber);
  solve->add_option("--memory-limit", so.memoryLimitMb, "Address-space limit in MiB (0: none)")
      ->check(CLI::NonNegativeNumber);
  solve->add_option("--plan-file", so.planFile,
                    "Also write the plan here (anytime: rewritten on every better plan)");
  solve->add_flag("--quiet,-q", so.quiet, "No progress lines on stderr");
  solve->footer(kExitCodes);

  std::string vDomain, vProblem, vPlan;
  auto* validate = app.add_subcommand(
      "validate", "Check a plan on the task as written; report the first failing step");
  validate->add_option("domain", vDomain, "PDDL domain file")->required();
  validate->add_option("problem", vProblem, "PDDL problem file")->required();
  validate->add_option("plan", vPlan, "Plan file, IPC format: one (action args) per line")
      ->required();
  validate->footer(kExitCodes);

  std::string cDomain, cProblem;
  auto* check = app.add_subcommand("check", "Report diagnostics only; exit 0 when clean");
  check->add_option("domain", cDomain, "PDDL domain file")->required();
  check->add_option("problem", cProblem, "PDDL problem file (optional)");
  check->footer(kExitCodes);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kUsageError;
  }

  try {
    if (*solve) return runSolve(so, stop.token());
    if (*validate) return runValidate(vDomain, vProblem, vPlan);
    if (*check) return runCheck(cDomain, cProblem);
  } catch (const std::bad_alloc&) {
    std::cerr << "tasp: error: out of memory\n";
    return kMemoryLimit;
  } catch (const std::exception& e) {
    std::cerr << "tasp: internal error: " << e.what() << "\n";
    return kInternalError;
  }
  return kUsageError;
}

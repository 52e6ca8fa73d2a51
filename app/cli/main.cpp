// `tasp`: the headless front end of TASP Studio. Thin: parses the command
// line (CLI11) and calls the core through commands.cpp.

#include <unistd.h>

#include <csignal>
#include <exception>
#include <iostream>
#include <optional>

#include <CLI/CLI.hpp>

#include "batch_command.hpp"
#include "batch_slurm_command.hpp"
#include "commands.hpp"
#include "exit_codes.hpp"
#include "geometry_commands.hpp"
#include "ik_command.hpp"
#include "limits.hpp"
#include "plan_commands.hpp"
#include "tasp/motion/motion.hpp"
#include "tasp/symbolic/search.hpp"
#include "tasp_version.hpp"
#include "verify_command.hpp"

namespace {

tasp::StopSource* gStop = nullptr;
volatile std::sig_atomic_t gSignals = 0;  // signals received so far

extern "C" void onSignal(int) {
  // Lock-free atomic store: safe in a signal handler. The search sees it at
  // its next budget poll and returns its best result so far. A second
  // signal ends the run at once (a phase that does not poll, such as a mesh
  // import, cannot hold a user who asks twice); external skills die with us.
  if (gSignals > 0) ::_exit(tasp::cli::kCancelled);
  gSignals = 1;
  if (gStop) gStop->requestStop();
}

std::string plannerList() {
  std::string s;
  for (const auto& n : tasp::symbolic::plannerNames()) s += (s.empty() ? "" : ", ") + n;
  return s + " (default " + tasp::symbolic::defaultPlanner() + "; --list-planners describes them)";
}

// `tasp solve --list-planners [--markdown]`: the planner registry, printed
// before the required files are checked (so no files are needed).
struct ListPlanners : CLI::Success {};

const char* kExitCodes =
    "Exit codes:\n"
    "  0   solved / plan valid / no errors\n"
    "  10  unsolvable (proved)          11  plan invalid (validate, verify)\n"
    "  12  no plan found, not proved impossible (plan: refinement failed)\n"
    "  13  execute: a skill failed, or an action could not be refined again\n"
    "  20  time limit, no plan          21  memory limit, no plan\n"
    "  22  cancelled, no plan\n"
    "  30  usage error                  31  input error (file, syntax, semantics,\n"
    "                                       unsupported construct)\n"
    "  32  execute: the project runs programs that are not trusted\n"
    "      (--allow-programs, or the trust file)\n"
    "  40  internal error               41  an output file could not be written\n";

}  // namespace

int main(int argc, char** argv) {
  using namespace tasp::cli;
  tasp::StopSource stop;
  gStop = &stop;
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  // A file-size limit (ulimit -f) makes a write fail with EFBIG, reported
  // as exit 41, instead of killing the run.
  std::signal(SIGXFSZ, SIG_IGN);

  CLI::App app{
      "tasp: Task and Skill Planning, headless.\n"
      "Classical PDDL planning, plan validation and diagnostics; robots, scenes,\n"
      "collision checking and motion planning.",
      "tasp"};
  app.footer(kExitCodes);
  app.set_version_flag("--version", std::string("tasp ") + TASP_VERSION_STRING);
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
  const char* kMemoryHelp =
      "Address-space limit in MiB (0: none; default: 3/4 of the physical memory)";
  auto* solveMemOpt = solve->add_option("--memory-limit", so.memoryLimitMb, kMemoryHelp)
                          ->check(CLI::NonNegativeNumber);
  solve->add_option("--plan-file", so.planFile,
                    "Also write the plan here (anytime: rewritten on every better plan)");
  solve->add_flag("--quiet,-q", so.quiet, "No progress lines on stderr");
  bool listMarkdown = false;
  solve->add_flag("--markdown", listMarkdown, "With --list-planners: a Markdown table");
  solve->add_flag_callback(
      "--list-planners",
      [&listMarkdown]() {
        std::cout << tasp::symbolic::plannerTable(listMarkdown);
        throw ListPlanners();
      },
      "Describe every planner (name, search, heuristic, properties) and exit");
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

  // --package-path on every command that loads robots: where package://
  // URIs and scene model paths are looked for first (before the project's
  // and scene's `packages:`, ROS_PACKAGE_PATH and AMENT_PREFIX_PATH).
  auto packagePath = [](CLI::App* cmd, std::vector<std::string>& into) {
    cmd->add_option("--package-path", into,
                    "Folder searched (recursively) for ROS packages named by package:// URIs "
                    "and model paths; repeatable, searched first, in order")
        ->take_all()
        ->allow_extra_args(false);
  };

  RobotOptions ro;
  auto* robot = app.add_subcommand("robot", "Describe a robot: links, joints, DOF, groups, meshes");
  robot->add_option("file", ro.file, "URDF file, or a scene file (.yaml) with --robot")->required();
  robot->add_option("--robot", ro.robot, "Robot name inside a scene file");
  robot->add_option("--srdf", ro.srdf,
                    "MoveIt SRDF of the URDF: groups, end effectors, named states, disabled "
                    "collision pairs");
  packagePath(robot, ro.packagePaths);
  robot->add_flag("--json", ro.json, "JSON on stdout");
  robot->footer(kExitCodes);

  auto* sceneCmd = app.add_subcommand("scene", "Scene files: check, allowed-collision matrix");
  sceneCmd->require_subcommand(1);
  std::string checkScene;
  bool checkJson = false;
  auto* sceneCheck = sceneCmd->add_subcommand(
      "check", "Load a scene, report errors, and check the initial state for collisions");
  sceneCheck->add_option("scene", checkScene, "Scene file (YAML)")->required();
  sceneCheck->add_flag("--json", checkJson, "JSON summary on stdout");
  std::vector<std::string> checkPackages;
  packagePath(sceneCheck, checkPackages);
  sceneCheck->footer(kExitCodes);
  AcmOptions ao;
  auto* sceneAcm = sceneCmd->add_subcommand(
      "acm",
      "Compute a robot's allowed-collision matrix (adjacent, default, always, never) and "
      "write it to the file its allowed_collisions: key names");
  sceneAcm->add_option("scene", ao.scene, "Scene file (YAML)")->required();
  sceneAcm->add_option("--robot", ao.robot, "Robot name in the scene")->required();
  sceneAcm->add_option("--samples", ao.samples, "Random configurations to sample")
      ->capture_default_str();
  sceneAcm->add_option("--seed", ao.seed, "Random seed")->capture_default_str();
  sceneAcm->add_option("--out", ao.out,
                       "Write here instead of the scene's allowed_collisions file");
  packagePath(sceneAcm, ao.packagePaths);
  sceneAcm->footer(kExitCodes);

  MotionOptions mo;
  auto* motionCmd = app.add_subcommand(
      "motion", "Plan a collision-free motion for a joint group or a mobile base");
  motionCmd->add_option("scene", mo.scene, "Scene file (YAML)")->required();
  motionCmd->add_option("--group", mo.group, "Joint group (a base group plans navigation)")
      ->required();
  motionCmd->add_option("--robot", mo.robot, "Robot name (default: the robot with that group)");
  motionCmd
      ->add_option("--goal", mo.goal, "Goal joint values (comma-separated), or x,y,yaw for a base")
      ->delimiter(',');
  motionCmd
      ->add_option("--pose", mo.pose, "End-effector goal x,y,z[,roll,pitch,yaw] (solved by IK)")
      ->delimiter(',');
  motionCmd->add_option("--ee", mo.endEffector, "End effector for --pose (default: the group's)");
  std::string motionPlanners;
  for (const auto& n : tasp::motion::plannerNames())
    motionPlanners += (motionPlanners.empty() ? "" : ", ") + n;
  motionCmd->add_option("--planner", mo.planner, "Joint planner: " + motionPlanners)
      ->check(CLI::IsMember(tasp::motion::plannerNames()))
      ->capture_default_str();
  motionCmd->add_option("--time-limit", mo.timeLimit, "Seconds (0: none)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  motionCmd->add_option("--seed", mo.seed, "Random seed")->capture_default_str();
  motionCmd->add_option("--resolution", mo.resolution,
                        "Collision-check step along motions, rad or m (default 0.02)");
  motionCmd->add_option(
      "--set", mo.set,
      "Start-state joint value ROBOT/JOINT=VALUE (repeatable), e.g. d1/hinge=1.57");
  motionCmd->add_option("--out", mo.out, "Write the result and path as JSON (schema tasp.path/1)");
  packagePath(motionCmd, mo.packagePaths);
  motionCmd->footer(kExitCodes);

  IkOptions io;
  auto* ikCmd = app.add_subcommand(
      "ik",
      "Inverse kinematics: the solutions of an end-effector pose, nearest the seed "
      "configuration first, with their costs (distance, joint-limit margin, manipulability)");
  ikCmd->add_option("scene", io.scene, "Scene file (YAML)")->required();
  ikCmd->add_option("--group", io.group, "Joint group (an arm)")->required();
  ikCmd->add_option("--pose", io.pose, "Tool pose x,y,z[,roll,pitch,yaw] (3 values: position only)")
      ->delimiter(',')
      ->required();
  ikCmd->add_option("--ee", io.endEffector, "End effector (default: the group's)");
  ikCmd->add_option("--robot", io.robot, "Robot name (default: the robot with that group)");
  ikCmd
      ->add_option("--seed-config", io.seedConfig,
                   "Seed configuration, one value per group joint (default: the scene's initial)")
      ->delimiter(',');
  ikCmd->add_option("--count", io.count, "Distinct solutions wanted")->capture_default_str();
  ikCmd->add_option("--seed", io.seed, "Random seed of the restarts")->capture_default_str();
  ikCmd->add_option("--time-limit", io.timeLimit, "Seconds (0: none)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  ikCmd->add_option("--position-tolerance", io.positionTolerance, "Metres")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  ikCmd->add_option("--orientation-tolerance", io.orientationTolerance, "Radians")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  ikCmd->add_option("--ignore", io.ignore,
                    "Object left out of collision checks (repeatable), e.g. the one grasped");
  ikCmd->add_flag("--json", io.json, "JSON on stdout (schema tasp.ik/1)");
  packagePath(ikCmd, io.packagePaths);
  ikCmd->footer(kExitCodes);

  PlanCommandOptions po;
  double planTime = 0;
  std::uint64_t planSeed = 0;
  auto* planCmd = app.add_subcommand(
      "plan",
      "Run the TASP planner on a project: task plan, refine every action as a skill "
      "(head, skill, tail), learn obstructions from failures and replan");
  planCmd
      ->add_option("project", po.project,
                   "Project file (YAML, docs/project-format.md), or a folder holding project.yaml")
      ->required();
  packagePath(planCmd, po.packagePaths);
  auto* planTimeOpt = planCmd->add_option("--time-limit", planTime,
                                          "Seconds for the whole run (default: the project's)");
  auto* planSeedOpt =
      planCmd->add_option("--seed", planSeed, "Random seed (default: the project's)");
  planCmd->add_option("--out", po.outDir,
                      "Write plan.json (tasp.refined-plan/2), log.json (tasp.refinement-log/1) "
                      "and plan.txt into this folder");
  planCmd->add_flag("--no-failure-reasoning", po.noFailureReasoning,
                    "Do not explain failures with obstruction facts (for comparison)");
  planCmd->add_flag("--anytime", po.anytime,
                    "After the first refined plan, look for ones with fewer actions until none "
                    "exists or the time limit is reached; --out is rewritten on every better plan");
  planCmd
      ->add_option("--geometry", po.geometry,
                   "Collision geometry while planning: proxy (default; meshes first tested on "
                   "their convex hulls, the same answers faster) or exact (the meshes alone)")
      ->check(CLI::IsMember({"proxy", "exact"}));
  planCmd->add_option("--set", po.sets,
                      "Override a planner setting of the project, KEY=VALUE (repeatable; keys as "
                      "in the project file's planner: mapping, e.g. task_planner=bfws)");
  bool noCheck = false;
  planCmd->add_flag("--no-check", noCheck,
                    "Skip the independent verification (tasp verify) of the refined plan");
  planCmd->add_flag("-v,--verbose", po.verbose, "Print progress events on stderr");
  double planMemory = 0;
  auto* planMemOpt =
      planCmd->add_option("--memory-limit", planMemory, kMemoryHelp)->check(CLI::NonNegativeNumber);
  planCmd->footer(kExitCodes);

  ExecuteCommandOptions eo;
  double exNoise = 0, exFailure = 0, exTime = 0;
  auto* executeCmd =
      app.add_subcommand("execute",
                         "Run a refined plan in simulation through the skills; black boxes run as "
                         "their execution says, and the next action is refined again when one ends "
                         "away from its nominal effect");
  executeCmd->add_option("project", eo.project, "Project file, or a folder holding project.yaml")
      ->required();
  packagePath(executeCmd, eo.packagePaths);
  executeCmd->add_option("--plan", eo.plan, "plan.json written by `tasp plan --out`")->required();
  auto* noiseOpt = executeCmd->add_option(
      "--noise", exNoise, "Standard deviation (m, rad) of the built-in black boxes' end states");
  auto* failOpt = executeCmd->add_option("--failure-rate", exFailure,
                                         "Probability that a built-in black box fails");
  auto* exTimeOpt = executeCmd->add_option("--time-limit", exTime, "Seconds (0: none)");
  executeCmd->add_option("--seed", eo.seed, "Random seed of the simulation")->capture_default_str();
  executeCmd->add_flag("-v,--verbose", eo.verbose, "Print progress events on stderr");
  executeCmd->add_flag("--allow-programs", eo.allowPrograms,
                       "Run the programs the project's skills name without asking (otherwise "
                       "each exact command line must be in the trust file, "
                       "$XDG_CONFIG_HOME/tasp/trusted-programs, by default "
                       "~/.config/tasp/trusted-programs)");
  double executeMemory = 0;
  auto* executeMemOpt = executeCmd->add_option("--memory-limit", executeMemory, kMemoryHelp)
                            ->check(CLI::NonNegativeNumber);
  executeCmd->add_flag("--replan,!--no-replan", eo.replan,
                       "When a skill fails or an action cannot be refined again, explain it and "
                       "run the TASP loop from the world as it is (default: on)");
  executeCmd->footer(kExitCodes);

  VerifyCommandOptions vo;
  auto* verifyCmd = app.add_subcommand(
      "verify",
      "Verify a refined plan against its project with the independent verifier: every "
      "check of the plan's envelopes, motions, collisions and symbolic steps; the first "
      "failing check on stdout (exit 11)");
  verifyCmd->add_option("project", vo.project, "Project file, or a folder holding project.yaml")
      ->required();
  verifyCmd->add_option("plan", vo.plan, "plan.json (tasp.refined-plan/1 or /2)")->required();
  verifyCmd
      ->add_option("--resolution", vo.resolution,
                   "Largest step (rad or m) between checked states (default: the "
                   "project's planner.resolution)")
      ->check(CLI::PositiveNumber);
  verifyCmd->add_flag("--json", vo.json, "Every failure as JSON (tasp.verify/1) on stdout");
  packagePath(verifyCmd, vo.packagePaths);
  verifyCmd->footer(kExitCodes);

  std::string projectCheckPath;
  auto* projectCmd = app.add_subcommand("project", "Project files");
  projectCmd->require_subcommand(1);
  auto* projectCheck = projectCmd->add_subcommand(
      "check", "Load a project and every file it names; print diagnostics; exit 0 when clean");
  projectCheck
      ->add_option("project", projectCheckPath, "Project file, or a folder holding project.yaml")
      ->required();
  std::vector<std::string> projectCheckPackages;
  packagePath(projectCheck, projectCheckPackages);

  BatchRunOptions bo;
  auto* batchCmd = app.add_subcommand(
      "batch",
      "Many planner runs from a batch file: projects x seeds x settings (each run its "
      "own process), their status and their results");
  batchCmd->require_subcommand(1);
  auto* batchRun = batchCmd->add_subcommand(
      "run",
      "Run every run of a batch file on this machine, one process per run; results in "
      "OUT/results.jsonl (docs/batch-format.md)");
  batchRun->add_option("file", bo.file, "Batch file (YAML, docs/batch-format.md)")->required();
  batchRun->add_option("-j,--jobs", bo.jobs, "Runs at a time (default: the number of cores)")
      ->check(CLI::PositiveNumber);
  batchRun->add_flag("--resume", bo.resume,
                     "Skip the runs OUT/results.jsonl already holds and run the others");
  batchRun->add_flag("--keep-plans", bo.keepPlans,
                     "Keep each run's plan.json, log.json and output under OUT/runs/<id>/");
  batchRun->add_flag("--allow-programs", bo.allowPrograms,
                     "Start the runs through the batch file's `wrapper` without asking "
                     "(otherwise its command line must be in the trust file)");
  batchRun->add_option("--slice", bo.slice,
                       "Run only slice I of N (I/N, 0 <= I < N: the runs cut into N "
                       "contiguous parts, as the tasks of `tasp batch slurm` do)");
  batchRun->footer(kExitCodes);
  BatchSlurmOptions bso;
  auto* batchSlurm = batchCmd->add_subcommand(
      "slurm",
      "Submit a batch to Slurm as one job array (sbatch): each task runs a slice of the runs "
      "with `tasp batch run --slice` into the shared output folder");
  batchSlurm->add_option("file", bso.file, "Batch file (YAML, docs/batch-format.md)")->required();
  batchSlurm->add_option("--partition", bso.partition, "Slurm partition (default: the cluster's)");
  batchSlurm->add_option("--array-limit", bso.arrayLimit, "At most K array tasks at a time")
      ->check(CLI::PositiveNumber);
  batchSlurm
      ->add_option("--tasks", bso.tasks,
                   "Array tasks, each running one slice of the runs (default: one per "
                   "--cpus-per-task runs, at most 1000)")
      ->check(CLI::PositiveNumber);
  batchSlurm
      ->add_option("--cpus-per-task", bso.cpusPerTask,
                   "CPUs each task asks for, and its runs at a time")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  batchSlurm->add_flag("--dry-run", bso.dryRun,
                       "Write OUT/slurm/job.sh and print the sbatch command; submit nothing");
  batchSlurm->add_flag("--resume", bso.resume,
                       "Submit only the slices with runs not recorded (after cancelled or "
                       "failed tasks)");
  batchSlurm->add_flag("--allow-programs", bso.allowPrograms,
                       "Start the runs through the batch file's `wrapper` without asking "
                       "(otherwise its command line must be in the trust file)");
  batchSlurm->footer(kExitCodes);
  std::string batchOut;
  auto* batchCancel = batchCmd->add_subcommand(
      "cancel", "Cancel a batch's Slurm jobs still pending or running (scancel)");
  batchCancel->add_option("out", batchOut, "The batch's output folder")->required();
  auto* batchStatus = batchCmd->add_subcommand(
      "status",
      "Count a batch's results by status, list the runs not recorded yet and, for a "
      "Slurm batch, each array task's state");
  batchStatus->add_option("out", batchOut, "The batch's output folder")->required();
  std::string collectFormat = "json";
  auto* batchCollect =
      batchCmd->add_subcommand("collect", "Every run's result of a batch as one table on stdout");
  batchCollect->add_option("out", batchOut, "The batch's output folder")->required();
  batchCollect->add_option("--format", collectFormat, "json (an array) or csv")
      ->check(CLI::IsMember({"json", "csv"}))
      ->capture_default_str();
  BatchReportOptions reportOpts;
  auto* batchReport = batchCmd->add_subcommand(
      "report",
      "A batch's results per project and setting combination: runs, solved, median, "
      "IQR and p90 time, plan length, attempts, learned facts");
  batchReport->add_option("out", reportOpts.out, "The batch's output folder")->required();
  batchReport->add_option("--html", reportOpts.html,
                          "Also write the table and the plots as an HTML page here (the plots "
                          "as PNG and SVG files next to it)");
  auto* plotsOpt = batchReport->add_option(
      "--plots", reportOpts.plots,
      "Write the plots (time distributions, solved within a time limit, time against plan "
      "length) into this folder instead (with or without --html)");
  batchReport->add_flag("--no-plots", reportOpts.noPlots, "Only the table, no plots")
      ->excludes(plotsOpt);

  try {
    app.parse(argc, argv);
  } catch (const ListPlanners&) {
    return kSuccess;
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

  // Every command runs under a memory limit (the default unless given).
  std::optional<double> memoryLimit;
  if (*solve && *solveMemOpt) memoryLimit = so.memoryLimitMb;
  if (*planCmd && *planMemOpt) memoryLimit = planMemory;
  if (*executeCmd && *executeMemOpt) memoryLimit = executeMemory;
  if (std::string warning = applyMemoryLimit(memoryLimit); !warning.empty())
    std::cerr << "tasp: warning: " << warning << "\n";

  try {
    if (*solve) return runSolve(so, stop.token());
    if (*validate) return runValidate(vDomain, vProblem, vPlan);
    if (*check) return runCheck(cDomain, cProblem);
    if (*robot) return runRobot(ro, stop.token());
    if (*sceneCheck) return runSceneCheck(checkScene, checkJson, checkPackages, stop.token());
    if (*sceneAcm) return runSceneAcm(ao, stop.token());
    if (*planCmd) {
      if (*planTimeOpt) po.timeLimit = planTime;
      if (*planSeedOpt) po.seed = planSeed;
      po.check = !noCheck;
      return runPlan(po, stop.token());
    }
    if (*projectCheck) return runProjectCheck(projectCheckPath, projectCheckPackages, stop.token());
    if (*verifyCmd) return runVerify(vo, stop.token());
    if (*executeCmd) {
      if (*noiseOpt) eo.noise = exNoise;
      if (*failOpt) eo.failureRate = exFailure;
      if (*exTimeOpt) eo.timeLimit = exTime;
      return runExecute(eo, stop.token());
    }
    if (*ikCmd) return runIk(io, stop.token());
    if (*batchRun) return runBatchRun(bo, stop.token());
    if (*batchSlurm) return runBatchSlurm(bso);
    if (*batchCancel) return runBatchCancel(batchOut);
    if (*batchStatus) return runBatchStatus(batchOut);
    if (*batchCollect) return runBatchCollect(batchOut, collectFormat);
    if (*batchReport) return runBatchReport(reportOpts);
    if (*motionCmd) {
      if (mo.goal.empty() == mo.pose.empty()) {
        std::cerr << "tasp: error: give exactly one of --goal and --pose\n";
        return kUsageError;
      }
      return runMotion(mo, stop.token());
    }
  } catch (const std::bad_alloc&) {
    std::cerr << "tasp: error: out of memory\n";
    return kMemoryLimit;
  } catch (const std::exception& e) {
    std::cerr << "tasp: internal error: " << e.what() << "\n";
    return kInternalError;
  }
  return kUsageError;
}

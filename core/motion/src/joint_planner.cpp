// Joint-group planning with OMPL. OMPL types stay in this file. Sampling
// uses our own seeded sampler so a seed reproduces a plan; motions are
// checked by our own validator at the documented L-infinity resolution;
// the final path is shortcut (shortcut.cpp), checked once more from end to
// end and timed.
#include <ompl/base/MotionValidator.h>
#include <ompl/base/ProjectionEvaluator.h>
#include <ompl/base/StateSampler.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/kpiece/BKPIECE1.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <mutex>
#include <random>
#include <vector>

#include "tasp/collision/bisection_order.hpp"
#include "tasp/motion/motion.hpp"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace tasp::motion {

namespace {

class SeededSampler : public ob::StateSampler {
 public:
  SeededSampler(const ob::StateSpace* space, std::shared_ptr<std::mt19937_64> rng)
      : ob::StateSampler(space), gen_(std::move(rng)) {}
  void sampleUniform(ob::State* state) override {
    const auto& b = space_->as<ob::RealVectorStateSpace>()->getBounds();
    auto* v = state->as<ob::RealVectorStateSpace::StateType>()->values;
    for (std::size_t i = 0; i < b.low.size(); ++i)
      v[i] = std::uniform_real_distribution<double>(b.low[i], b.high[i])(*gen_);
  }
  void sampleUniformNear(ob::State* state, const ob::State* near, double distance) override {
    const auto& b = space_->as<ob::RealVectorStateSpace>()->getBounds();
    auto* v = state->as<ob::RealVectorStateSpace::StateType>()->values;
    const auto* c = near->as<ob::RealVectorStateSpace::StateType>()->values;
    for (std::size_t i = 0; i < b.low.size(); ++i)
      v[i] = std::clamp(c[i] + std::uniform_real_distribution<double>(-distance, distance)(*gen_),
                        b.low[i], b.high[i]);
  }
  void sampleGaussian(ob::State* state, const ob::State* mean, double stdDev) override {
    const auto& b = space_->as<ob::RealVectorStateSpace>()->getBounds();
    auto* v = state->as<ob::RealVectorStateSpace::StateType>()->values;
    const auto* c = mean->as<ob::RealVectorStateSpace::StateType>()->values;
    for (std::size_t i = 0; i < b.low.size(); ++i)
      v[i] = std::clamp(c[i] + std::normal_distribution<double>(0, stdDev)(*gen_), b.low[i],
                        b.high[i]);
  }

 private:
  std::shared_ptr<std::mt19937_64> gen_;
};

// Checks a straight motion at states no more than `resolution` apart in
// every variable (the collision module's documented rule).
class LinfMotionValidator : public ob::MotionValidator {
 public:
  LinfMotionValidator(const ob::SpaceInformationPtr& si, double resolution)
      : ob::MotionValidator(si), resolution_(resolution) {}
  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    std::pair<ob::State*, double> unused{nullptr, 0};
    return check(s1, s2, unused, false);
  }
  bool checkMotion(const ob::State* s1, const ob::State* s2,
                   std::pair<ob::State*, double>& lastValid) const override {
    return check(s1, s2, lastValid, true);
  }

 private:
  bool check(const ob::State* s1, const ob::State* s2, std::pair<ob::State*, double>& lastValid,
             bool report) const {
    const auto* a = s1->as<ob::RealVectorStateSpace::StateType>()->values;
    const auto* b = s2->as<ob::RealVectorStateSpace::StateType>()->values;
    const unsigned n = si_->getStateDimension();
    double span = 0;
    for (unsigned i = 0; i < n; ++i) span = std::max(span, std::abs(b[i] - a[i]));
    const auto steps =
        std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(span / resolution_)));
    ob::State* tmp = si_->allocState();
    auto* v = tmp->as<ob::RealVectorStateSpace::StateType>()->values;
    bool ok = si_->isValid(s2);
    if (!report) {
      // Only the answer is wanted: the same states, midpoints first
      // (bisection order), so a motion through an obstacle fails after a
      // few checks instead of after the sweep up to it.
      ok = ok && bisectionValid(a, b, n, steps, tmp, v);
      si_->freeState(tmp);
      ++(ok ? valid_ : invalid_);
      return ok;
    }
    double lastT = 0;
    for (std::size_t st = 1; ok && st < steps; ++st) {
      const double t = static_cast<double>(st) / static_cast<double>(steps);
      for (unsigned i = 0; i < n; ++i) v[i] = a[i] + t * (b[i] - a[i]);
      if (!si_->isValid(tmp))
        ok = false;
      else
        lastT = t;
    }
    if (!ok && report) {
      if (lastValid.first != nullptr) {
        for (unsigned i = 0; i < n; ++i) v[i] = a[i] + lastT * (b[i] - a[i]);
        si_->copyState(lastValid.first, tmp);
      }
      lastValid.second = lastT;
    }
    si_->freeState(tmp);
    if (ok)
      ++valid_;
    else
      ++invalid_;
    return ok;
  }
  // Whether states 1..steps-1 of the sweep from a to b are all valid, in
  // bisection order (bisection_order.hpp): the same states as the sweep.
  bool bisectionValid(const double* a, const double* b, unsigned n, std::size_t steps,
                      ob::State* tmp, double* v) const {
    for (const std::size_t st : collision::bisectionOrder(steps)) {
      const double t = static_cast<double>(st) / static_cast<double>(steps);
      for (unsigned i = 0; i < n; ++i) v[i] = a[i] + t * (b[i] - a[i]);
      if (!si_->isValid(tmp)) return false;
    }
    return true;
  }
  double resolution_;
};

// BKPIECE needs a projection; OMPL's default one trips an Eigen assertion
// with Eigen 3.4 (DEVELOPERS.md), so we give it the first two variables.
class LeadingVariablesProjection : public ob::ProjectionEvaluator {
 public:
  explicit LeadingVariablesProjection(const ob::StateSpace* space)
      : ob::ProjectionEvaluator(space), dims_(std::min(2u, space->getDimension())) {}
  unsigned int getDimension() const override { return dims_; }
  void defaultCellSizes() override { cellSizes_.assign(dims_, 0.1); }
  void project(const ob::State* state, Eigen::Ref<Eigen::VectorXd> projection) const override {
    const auto* v = state->as<ob::RealVectorStateSpace::StateType>()->values;
    for (unsigned i = 0; i < dims_; ++i) projection(i) = v[i];
  }

 private:
  unsigned dims_;
};

// The joint space. OMPL's RealVectorStateSpace registers a random linear
// projection when it is set up; with Debian's OMPL 1.5.2 and Eigen 3.4 that
// object's Eigen storage is allocated and freed with different alignment
// rules (AddressSanitizer reports a free of memory not from malloc; the
// developers' notes report an Eigen assertion). We register our own
// projection instead, so OMPL's is never built.
class JointSpace : public ob::RealVectorStateSpace {
 public:
  using ob::RealVectorStateSpace::RealVectorStateSpace;
  void registerProjections() override {
    registerDefaultProjection(std::make_shared<LeadingVariablesProjection>(this));
  }
};

void silenceOmpl() {
  static std::once_flag once;
  std::call_once(once, [] { ompl::msg::noOutputHandler(); });
}

// The planners `planJoints` offers, by name: one table for the names and
// the constructors.
using PlannerFactory = ob::PlannerPtr (*)(const ob::SpaceInformationPtr&);
template <class P>
ob::PlannerPtr make(const ob::SpaceInformationPtr& si) {
  return std::make_shared<P>(si);
}
const std::vector<std::pair<std::string, PlannerFactory>>& planners() {
  static const std::vector<std::pair<std::string, PlannerFactory>> table{
      {"rrtconnect", make<og::RRTConnect>}, {"rrt", make<og::RRT>},
      {"rrtstar", make<og::RRTstar>},       {"prm", make<og::PRM>},
      {"bitstar", make<og::BITstar>},       {"bkpiece", make<og::BKPIECE1>}};
  return table;
}

PlannerFactory findPlanner(const std::string& name) {
  for (const auto& [n, f] : planners())
    if (n == name) return f;
  return nullptr;
}

}  // namespace

std::vector<std::string> plannerNames() {
  std::vector<std::string> names;
  for (const auto& entry : planners()) names.push_back(entry.first);
  return names;
}

MotionResult planJoints(const collision::CollisionWorld& world, const scene::SceneState& start,
                        const JointPlanRequest& request, const Budget& budget) {
  const auto t0 = std::chrono::steady_clock::now();
  MotionResult out;
  auto finish = [&](MotionStatus status, std::string message) {
    out.status = status;
    out.message = std::move(message);
    out.planningSeconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (status != MotionStatus::Success) out.path = {};
    return out;
  };
  const auto& sc = world.scene();
  if (request.robot < 0 || static_cast<std::size_t>(request.robot) >= sc.robots.size())
    return finish(MotionStatus::InvalidRequest, "unknown robot");
  const auto& inst = sc.robots[static_cast<std::size_t>(request.robot)];
  const scene::JointGroup* group = inst.findGroup(request.group);
  if (group == nullptr)
    return finish(MotionStatus::InvalidRequest,
                  "robot '" + inst.name + "' has no joint group '" + request.group + "'");
  if (group->base)
    return finish(MotionStatus::InvalidRequest,
                  "group '" + request.group + "' is a mobile base: use navigation");
  const auto& model = *inst.model;
  const std::vector<int>& vars = group->variables;
  if (request.goal.size() != vars.size())
    return finish(MotionStatus::InvalidRequest, "goal has " + std::to_string(request.goal.size()) +
                                                    " values, group '" + request.group + "' has " +
                                                    std::to_string(vars.size()) + " variables");
  for (std::size_t k = 0; k < vars.size(); ++k) {
    const auto& var = model.variables()[static_cast<std::size_t>(vars[k])];
    const double g = request.goal[k];
    if (!std::isfinite(g))
      return finish(MotionStatus::InvalidRequest, "goal value of '" + var.name + "' is not finite");
    if (!var.continuous && (g < var.lower - 1e-9 || g > var.upper + 1e-9))
      return finish(MotionStatus::InvalidRequest, "goal value " + std::to_string(g) + " of '" +
                                                      var.name + "' is outside its limits [" +
                                                      std::to_string(var.lower) + ", " +
                                                      std::to_string(var.upper) + "]");
  }
  const PlannerFactory makePlanner = findPlanner(request.planner);
  if (makePlanner == nullptr) {
    std::string names;
    for (const auto& n : plannerNames()) names += (names.empty() ? "" : ", ") + n;
    return finish(MotionStatus::InvalidRequest,
                  "unknown planner '" + request.planner + "' (known: " + names + ")");
  }
  const double resolution =
      request.resolution > 0 ? request.resolution : world.options().defaultResolution;

  std::vector<double> startValues(vars.size());
  const auto q0 = start.configuration(request.robot);
  for (std::size_t k = 0; k < vars.size(); ++k) {
    const auto& var = model.variables()[static_cast<std::size_t>(vars[k])];
    startValues[k] = q0[static_cast<std::size_t>(vars[k])];
    if (!var.continuous && (startValues[k] < var.lower - 1e-9 || startValues[k] > var.upper + 1e-9))
      return finish(MotionStatus::InvalidRequest,
                    "start value of '" + var.name + "' is outside its limits");
  }
  if (auto r = world.check(start, request.query); r.collision) {
    out.contacts = r;
    return finish(MotionStatus::StartInCollision, "start is in collision: " + r.describe());
  }
  scene::SceneState goalState = start;
  {
    std::vector<double> q(q0.begin(), q0.end());
    for (std::size_t k = 0; k < vars.size(); ++k)
      q[static_cast<std::size_t>(vars[k])] = request.goal[k];
    goalState.setConfiguration(request.robot, q);
    if (auto r = world.check(goalState, request.query); r.collision) {
      out.contacts = r;
      return finish(MotionStatus::GoalInCollision, "goal is in collision: " + r.describe());
    }
  }

  silenceOmpl();
  const auto n = static_cast<unsigned>(vars.size());
  auto space = std::make_shared<JointSpace>(n);
  ob::RealVectorBounds bounds(n);
  for (unsigned k = 0; k < n; ++k) {
    const auto& var = model.variables()[static_cast<std::size_t>(vars[k])];
    bounds.setLow(k, var.lower);
    bounds.setHigh(k, var.upper);
  }
  space->setBounds(bounds);
  auto rng = std::make_shared<std::mt19937_64>(request.seed);
  space->setStateSamplerAllocator(
      [rng](const ob::StateSpace* s) { return std::make_shared<SeededSampler>(s, rng); });

  og::SimpleSetup setup(space);
  auto si = setup.getSpaceInformation();
  scene::SceneState probe = start;
  std::vector<double> q(q0.begin(), q0.end());
  collision::CollisionQuery yesNo = request.query;
  yesNo.reportContacts = false;  // the planner needs only yes or no
  // The start was checked in full above: from here only the group's links
  // (and what they hold) can change.
  yesNo.movingRobot = request.robot;
  yesNo.movingVariables = vars;
  setup.setStateValidityChecker([&](const ob::State* st) {
    const auto* v = st->as<ob::RealVectorStateSpace::StateType>()->values;
    for (std::size_t k = 0; k < vars.size(); ++k) q[static_cast<std::size_t>(vars[k])] = v[k];
    probe.setConfiguration(request.robot, q);
    return !world.check(probe, yesNo).collision;
  });
  si->setMotionValidator(std::make_shared<LinfMotionValidator>(si, resolution));
  ob::ScopedState<> s0(space), g0(space);
  for (unsigned k = 0; k < n; ++k) {
    s0[k] = startValues[k];
    g0[k] = request.goal[k];
  }
  setup.setStartAndGoalStates(s0, g0);
  setup.setPlanner(makePlanner(si));
  setup.setup();

  ob::PlannerTerminationCondition ptc([&] { return budget.exhausted() != StopReason::None; });
  const ob::PlannerStatus status = setup.solve(ptc);
  if (budget.exhausted() == StopReason::Cancelled)
    return finish(MotionStatus::Cancelled, "cancelled");
  if (status != ob::PlannerStatus::EXACT_SOLUTION || !setup.haveExactSolutionPath())
    return finish(MotionStatus::NoPath,
                  "no path found by " + request.planner + " within the budget");

  Trajectory path;
  for (int v : vars)
    path.variableNames.push_back(model.variables()[static_cast<std::size_t>(v)].name);
  for (const ob::State* st : setup.getSolutionPath().getStates()) {
    const auto* v = st->as<ob::RealVectorStateSpace::StateType>()->values;
    path.waypoints.emplace_back(v, v + n);
  }
  // Exact start and goal (OMPL copies, but keep them bit-identical).
  path.waypoints.front() = startValues;
  path.waypoints.back() = request.goal;
  const Trajectory planned = path;  // every segment already checked by our motion validator
  if (request.simplify)
    path = shortcut(world, start, request.robot, vars, std::move(path), 100, request.seed,
                    request.query, resolution);
  // Independent of the planner's own checks: the whole path once more. The
  // shortcut path is made of checked segments, so this holds unless a check
  // disagrees with itself; then the planner's own path is used.
  auto verify =
      world.checkMotion(start, request.robot, vars, path.waypoints, request.query, resolution);
  if (!verify.valid && request.simplify) {
    path = planned;
    verify =
        world.checkMotion(start, request.robot, vars, path.waypoints, request.query, resolution);
  }
  if (!verify.valid) {
    out.contacts = verify.report;
    return finish(MotionStatus::NoPath,
                  "planned path failed the final check: " + verify.report.describe());
  }
  std::vector<double> vmax;
  for (int v : vars) vmax.push_back(model.variables()[static_cast<std::size_t>(v)].maxVelocity);
  timeParameterize(path, vmax);
  out.path = std::move(path);
  return finish(MotionStatus::Success,
                "path with " + std::to_string(out.path.waypoints.size()) + " waypoints");
}

}  // namespace tasp::motion

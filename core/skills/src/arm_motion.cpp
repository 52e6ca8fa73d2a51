#include "tasp/skills/arm_motion.hpp"

#include "tasp/skills/refine.hpp"

#include <algorithm>
#include <cmath>

namespace tasp::skills {
namespace {

std::vector<std::string> variableNames(const Refinement& r, const scene::JointGroup& group) {
  std::vector<std::string> out;
  for (int v : group.variables)
    out.push_back(r.robot().model->variables()[static_cast<std::size_t>(v)].name);
  return out;
}

}  // namespace

std::vector<double> groupValues(const scene::SceneState& state, int robot,
                                const scene::JointGroup& g) {
  const auto q = state.configuration(robot);
  std::vector<double> out;
  out.reserve(g.variables.size());
  for (int v : g.variables) out.push_back(q[static_cast<std::size_t>(v)]);
  return out;
}

void setGroup(scene::SceneState& state, int robot, const scene::JointGroup& g,
              const std::vector<double>& values) {
  for (std::size_t i = 0; i < g.variables.size(); ++i)
    state.setVariable(robot, g.variables[i], values[i]);
}

std::optional<Segment> planArm(Refinement& r, const scene::SceneState& from,
                               const scene::JointGroup& group, const std::vector<double>& goal,
                               SegmentKind kind, Stage stage, std::string note) {
  Segment seg;
  seg.kind = kind;
  seg.robot = r.robotIndex();
  seg.group = group.name;
  seg.variables = group.variables;
  seg.start = from;
  seg.query = r.query();
  seg.note = std::move(note);
  const std::vector<double> start = groupValues(from, r.robotIndex(), group);
  double dist = 0;
  for (std::size_t i = 0; i < goal.size(); ++i) dist = std::max(dist, std::abs(goal[i] - start[i]));
  if (dist < 1e-9) {
    seg.trajectory.waypoints = {start};
    seg.trajectory.times = {0};
    seg.trajectory.variableNames = variableNames(r, group);
    return seg;
  }
  motion::JointPlanRequest jr;
  jr.robot = r.robotIndex();
  jr.group = group.name;
  jr.goal = goal;
  jr.planner = r.request().motionPlanner;
  jr.seed = r.rng()();
  jr.resolution = r.request().resolution;
  jr.query = seg.query;
  motion::MotionResult res = motion::planJoints(r.world(), from, jr, r.stepBudget());
  if (res.status != motion::MotionStatus::Success) {
    r.fail(stage, motionCheck(res.status), res.message, res.contacts, goal);
    return std::nullopt;
  }
  seg.trajectory = std::move(res.path);
  return seg;
}

std::optional<Segment> straightArm(Refinement& r, const scene::SceneState& from,
                                   const scene::JointGroup& group,
                                   std::vector<std::vector<double>> waypoints,
                                   const collision::CollisionQuery& query, Stage stage,
                                   std::string note) {
  Segment seg;
  seg.kind = SegmentKind::Skill;
  seg.robot = r.robotIndex();
  seg.group = group.name;
  seg.variables = group.variables;
  seg.start = from;
  seg.query = query;
  seg.note = std::move(note);
  seg.trajectory.variableNames = variableNames(r, group);
  seg.trajectory.waypoints = std::move(waypoints);
  const auto check = r.world().checkMotion(from, r.robotIndex(), group.variables,
                                           seg.trajectory.waypoints, query, r.request().resolution);
  if (!check.valid) {
    r.fail(stage, Check::PathInCollision, seg.note + ": " + check.report.describe(), check.report,
           check.configuration);
    return std::nullopt;
  }
  std::vector<double> vmax;
  for (int v : group.variables)
    vmax.push_back(r.robot().model->variables()[static_cast<std::size_t>(v)].maxVelocity);
  motion::timeParameterize(seg.trajectory, vmax, 1.0, 0.5);
  return seg;
}

bool tailToRest(Refinement& r, const scene::JointGroup& group, std::vector<Segment>& segments,
                scene::SceneState& state) {
  const auto rest = restConfiguration(r.scene(), r.robotIndex(), group);
  auto tail = planArm(r, state, group, rest, SegmentKind::Tail, Stage::Tail, "back to rest");
  if (!tail) return false;
  setGroup(state, r.robotIndex(), group, rest);
  segments.push_back(std::move(*tail));
  return true;
}

std::optional<std::vector<double>> toolIk(Refinement& r, const scene::SceneState& seedState,
                                          const scene::EndEffector& ee,
                                          const scene::Transform& target,
                                          const collision::CollisionQuery& query, Stage stage,
                                          const std::string& what, const ToolIk& options) {
  motion::IkRequest req;
  req.robot = r.robotIndex();
  req.endEffector = ee.name;
  req.target.pose = target;
  req.target.positionTolerance = options.positionTolerance;
  req.target.orientationTolerance = options.orientationTolerance;
  req.restarts = options.restarts;
  req.seed = r.rng()();
  req.query = query;
  motion::IkResult res = motion::solveIk(r.world(), seedState, req, r.stepBudget());
  if (res.status != motion::MotionStatus::Success || res.solutions.empty()) {
    const scene::Vec3 p = target.translation;
    r.fail(stage, res.status == motion::MotionStatus::Cancelled ? Check::Cancelled : Check::NoIk,
           "no collision-free IK for " + what + " at (" + std::to_string(p.x) + ", " +
               std::to_string(p.y) + ", " + std::to_string(p.z) + "): " + res.message,
           res.lastContacts);
    return std::nullopt;
  }
  return res.solutions.front();
}

std::optional<motion::CartesianPathResult> trackTool(Refinement& r, const scene::SceneState& state,
                                                     motion::CartesianPathRequest request,
                                                     Stage stage, const std::string& what) {
  request.robot = r.robotIndex();
  request.seed = r.rng()();
  request.maxJointStep = kMaxTrackingJump;
  motion::CartesianPathResult res =
      motion::cartesianPath(r.world(), state, request, r.stepBudget());
  if (res.status != motion::MotionStatus::Success) {
    r.fail(stage, motionCheck(res.status), what + ": " + res.message, res.contacts);
    return std::nullopt;
  }
  return res;
}

std::vector<collision::CollisionQuery::MovingFurniture> movingFurniture(
    const std::vector<Segment::FurnitureMotion>& motions) {
  std::vector<collision::CollisionQuery::MovingFurniture> out;
  for (const auto& m : motions) {
    auto it =
        std::find_if(out.begin(), out.end(), [&](const auto& f) { return f.robot == m.robot; });
    if (it == out.end()) {
      out.push_back({m.robot, {}});
      it = out.end() - 1;
    }
    if (std::find(it->variables.begin(), it->variables.end(), m.variable) == it->variables.end())
      it->variables.push_back(m.variable);
  }
  return out;
}

collision::MotionCheckResult checkTimedSegment(const Refinement& r, const Segment& seg,
                                               collision::CollisionQuery query) {
  const auto moving = movingFurniture(seg.furniture);
  query.movingFurniture.insert(query.movingFurniture.end(), moving.begin(), moving.end());
  collision::MotionCheckResult out;
  const auto& w = seg.trajectory.waypoints;
  const auto& times = seg.trajectory.times;
  if (w.empty() || !seg.start) return out;
  const double res = r.request().resolution > 0 ? r.request().resolution : 0.02;
  const double total = seg.trajectory.duration();
  auto at = [&](std::size_t k, double u) {
    scene::SceneState s = *seg.start;
    const std::vector<double>& a = w[k];
    const std::vector<double>& b = w[std::min(k + 1, w.size() - 1)];
    for (std::size_t v = 0; v < seg.variables.size() && v < a.size(); ++v)
      s.setVariable(seg.robot, seg.variables[v], a[v] + u * (b[v] - a[v]));
    double t = 0;
    if (times.size() == w.size() && k + 1 < w.size())
      t = times[k] + u * (times[k + 1] - times[k]);
    else if (times.size() == w.size())
      t = times.back();
    const double frac = total > 0 ? std::clamp(t / total, 0.0, 1.0) : 1.0;
    for (const auto& f : seg.furniture)
      s.setVariable(f.robot, f.variable, f.from + frac * (f.to - f.from));
    return s;
  };
  auto checkState = [&](std::size_t k, double u) {
    const scene::SceneState s = at(k, u);
    collision::CollisionReport rep = r.world().check(s, query);
    if (!rep.collision) return true;
    out.valid = false;
    out.segment = k;
    out.fraction = u;
    out.configuration.clear();
    const auto q = s.configuration(seg.robot);
    for (int v : seg.variables) out.configuration.push_back(q[static_cast<std::size_t>(v)]);
    out.report = std::move(rep);
    return false;
  };
  if (!checkState(0, 0)) return out;
  for (std::size_t k = 0; k + 1 < w.size(); ++k) {
    double step = 0;
    for (std::size_t v = 0; v < w[k].size() && v < w[k + 1].size(); ++v)
      step = std::max(step, std::abs(w[k + 1][v] - w[k][v]));
    if (total > 0 && times.size() == w.size())
      for (const auto& f : seg.furniture)
        step = std::max(step, std::abs(f.to - f.from) * (times[k + 1] - times[k]) / total);
    const int n = std::max(1, static_cast<int>(std::ceil(step / res)));
    for (int j = 1; j <= n; ++j)
      if (!checkState(k, static_cast<double>(j) / n)) return out;
  }
  return out;
}

collision::MotionCheckResult checkFurnitureSweep(
    const Refinement& r, const scene::SceneState& start,
    const std::vector<Segment::FurnitureMotion>& motions, collision::CollisionQuery query) {
  const auto moving = movingFurniture(motions);
  query.movingFurniture.insert(query.movingFurniture.end(), moving.begin(), moving.end());
  collision::MotionCheckResult out;
  const double res = r.request().resolution > 0 ? r.request().resolution : 0.02;
  double span = 0;
  for (const auto& m : motions) span = std::max(span, std::abs(m.to - m.from));
  const int n = std::max(1, static_cast<int>(std::ceil(span / res)));
  for (int j = 0; j <= n; ++j) {
    const double u = static_cast<double>(j) / n;
    scene::SceneState s = start;
    for (const auto& m : motions) s.setVariable(m.robot, m.variable, m.from + u * (m.to - m.from));
    collision::CollisionReport rep = r.world().check(s, query);
    if (!rep.collision) continue;
    out.valid = false;
    out.fraction = u;
    for (const auto& m : motions) out.configuration.push_back(m.from + u * (m.to - m.from));
    out.report = std::move(rep);
    return out;
  }
  return out;
}

scene::Vec3 approachAxis(const scene::EndEffector& ee) {
  const double n = scene::norm(ee.tip.translation);
  if (n < 1e-9) return {0, 0, 1};
  return (1.0 / n) * ee.tip.translation;
}

scene::Transform backedOff(const scene::Transform& tool, const scene::EndEffector& ee,
                           double distance) {
  return tool * scene::Transform::fromTranslation(-distance * approachAxis(ee));
}

}  // namespace tasp::skills

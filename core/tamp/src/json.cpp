// JSON forms of the results (docs/plan-format.md).
#include <nlohmann/json.hpp>

#include "tasp/tamp/tamp.hpp"

namespace tasp::tamp {
namespace {

using nlohmann::json;

json names(const scene::Scene& sc, const std::vector<int>& idx, bool robots) {
  json a = json::array();
  for (int i : idx) {
    if (i < 0) continue;
    a.push_back(robots ? sc.robots[static_cast<std::size_t>(i)].name
                       : sc.objects[static_cast<std::size_t>(i)].name);
  }
  return a;
}

json contactsJson(const collision::CollisionReport& r) {
  json a = json::array();
  for (const auto& c : r.contacts) {
    json e = {{"first", c.firstName}, {"second", c.secondName}};
    if (c.penetration != 0) e["penetration"] = c.penetration;
    a.push_back(e);
  }
  return a;
}

json segmentJson(const scene::Scene& sc, const skills::Segment& s) {
  json j;
  j["kind"] = skills::segmentName(s.kind);
  j["robot"] = sc.robots[static_cast<std::size_t>(s.robot)].name;
  j["group"] = s.group;
  j["base"] = s.base;
  j["variables"] = s.trajectory.variableNames;
  j["times"] = s.trajectory.times;
  j["waypoints"] = s.trajectory.waypoints;
  j["note"] = s.note;
  j["ignored_objects"] = names(sc, s.query.ignoredObjects, false);
  j["ignored_robots"] = names(sc, s.query.ignoredRobots, true);
  json f = json::array();
  for (const auto& m : s.furniture) {
    const auto& inst = sc.robots[static_cast<std::size_t>(m.robot)];
    f.push_back({{"furniture", inst.name},
                 {"joint", inst.model->variables()[static_cast<std::size_t>(m.variable)].name},
                 {"from", m.from},
                 {"to", m.to}});
  }
  j["furniture"] = f;
  return j;
}

json attemptJson(const skills::Attempt& a) {
  return {{"sample", a.sample},
          {"success", a.success},
          {"stage", a.stage},
          {"check", a.check},
          {"message", a.message},
          {"contacts", contactsJson(a.contacts)},
          {"configuration", a.configuration},
          {"seconds", a.seconds}};
}

}  // namespace

std::string refinedPlanJson(const RefinedPlan& plan) {
  const scene::Scene& sc = *plan.scene;
  json j;
  j["schema"] = "tasp.refined-plan/1";
  j["robot"] = sc.robots[static_cast<std::size_t>(plan.robot)].name;
  j["seed"] = plan.seed;
  j["resolution"] = plan.resolution;
  j["duration"] = plan.duration;
  j["learned_facts"] = plan.learnedFacts;
  json actions = json::array();
  for (std::size_t i = 0; i < plan.actions.size(); ++i) {
    const RefinedAction& a = plan.actions[i];
    json ja;
    ja["index"] = i + 1;
    ja["action"] = a.action;
    ja["args"] = a.args;
    ja["text"] = a.text();
    ja["skill"] = a.skill;
    ja["class"] = a.skill.empty() ? "symbolic" : skills::kindName(a.kind);
    ja["sample"] = a.sample;
    ja["start"] = a.start;
    ja["end"] = a.end;
    ja["state_before"] = a.stateBefore;
    ja["state_after"] = a.stateAfter;
    ja["world_changes"] = a.worldChanges;
    json segs = json::array();
    for (const auto& s : a.segments) segs.push_back(segmentJson(sc, s));
    ja["segments"] = segs;
    actions.push_back(ja);
  }
  j["actions"] = actions;
  return j.dump(1) + "\n";
}

std::string refinementLogJson(const RefinementLog& log) {
  json j;
  j["schema"] = "tasp.refinement-log/1";
  j["seed"] = log.seed;
  j["timings"] = {{"total", log.timings.total},
                  {"task_planning", log.timings.taskPlanning},
                  {"refinement", log.timings.refinement},
                  {"explanation", log.timings.explanation}};
  json tps = json::array();
  for (const auto& t : log.taskPlans)
    tps.push_back({{"index", t.index},
                   {"from_step", t.fromStep + 1},
                   {"actions", t.actions},
                   {"added_facts", t.addedFacts},
                   {"seconds", t.seconds},
                   {"outcome", t.outcome}});
  j["task_plans"] = tps;
  json at = json::array();
  for (const auto& a : log.attempts) {
    json e = attemptJson(a.attempt);
    e["task_plan"] = a.taskPlan;
    e["step"] = a.step + 1;
    e["action"] = a.action;
    e["skill"] = a.skill;
    e["explanation"] = a.explanation;
    e["ignored"] = a.ignored;
    at.push_back(e);
  }
  j["attempts"] = at;
  json le = json::array();
  for (const auto& l : log.learned)
    le.push_back({{"task_plan", l.taskPlan},
                  {"step", l.step + 1},
                  {"fact", l.fact},
                  {"because", l.because}});
  j["learned"] = le;
  return j.dump(1) + "\n";
}

}  // namespace tasp::tamp

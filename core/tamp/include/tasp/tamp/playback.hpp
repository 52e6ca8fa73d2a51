#pragma once
// Playing a refined plan back: the world at any time on the plan's timeline
// (the studio's scrubbing, frame export, documentation screenshots).
//
// Every segment of a plan the planner returned carries the world at its
// start; the world inside a segment is that start with the trajectory
// interpolated (linearly between waypoints, yaw the short way round) and the
// furniture it moves at the same progress. Attachments change at segment
// boundaries, which is where the planner applies them.
#include <optional>

#include "tasp/scene/scene.hpp"
#include "tasp/tamp/tamp.hpp"

namespace tasp::tamp {

// Where a time falls on the timeline.
struct PlanCursor {
  int action = -1;   // index into plan.actions; -1 for an empty plan
  int segment = -1;  // index into that action's segments; -1 when it has none
  double local = 0;  // seconds since the segment's start
};

// Clamped to [0, plan.duration]; zero-length segments are never returned
// unless the whole action has no motion.
PlanCursor locate(const RefinedPlan& plan, double t);

// The world at time t. A plan read from JSON has no segment start states:
// then nullopt (plan it, or run `tasp execute`, to have them).
std::optional<scene::SceneState> worldAt(const RefinedPlan& plan, double t);

// The start time of every action and the end of the plan, for stepping.
double actionStart(const RefinedPlan& plan, int action);

}  // namespace tasp::tamp

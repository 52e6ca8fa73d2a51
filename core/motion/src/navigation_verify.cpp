// Navigation, phase 5: the path's full collision checks, and the names and
// contacts that say which body blocks the way when there is no path.
#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "navigation_phases.hpp"

namespace tasp::motion::nav {

namespace {
constexpr double kCheckStep = 0.05;   // metres between verified poses
constexpr double kCheckAngle = 0.05;  // radians between verified poses
}  // namespace

// Full collision checks of the robot at poses along the rows, at most
// kCheckStep metres and kCheckAngle radians apart.
Verification verify(const CollisionWorld& world, const SceneState& start, int robot, double z,
                    const std::vector<std::vector<double>>& rows, const CollisionQuery& query,
                    const Budget& budget) {
  Verification out;
  SceneState s = start;
  auto checkAt = [&](double x, double y, double yaw) {
    s.setBasePose(robot, Transform::planar(x, y, yaw, z));
    ++out.checks;
    if (!world.inCollision(s, query)) return true;
    CollisionQuery all = query;
    all.allContacts = true;
    out.ok = false;
    out.pose = {x, y, yaw};
    out.report = world.check(s, all);
    return false;
  };
  if (rows.empty()) return out;
  if (!checkAt(rows[0][0], rows[0][1], rows[0][2])) return out;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const auto& a = rows[i - 1];
    const auto& b = rows[i];
    const double len = std::hypot(b[0] - a[0], b[1] - a[1]);
    const double turn = std::abs(b[2] - a[2]);
    const int steps = std::max(
        1, static_cast<int>(std::ceil(std::max(len / kCheckStep, turn / kCheckAngle) - 1e-9)));
    for (int k = 1; k <= steps; ++k) {
      const StopReason stop = budget.exhausted();
      if (stop != StopReason::None) {
        out.ok = false;
        out.cancelled = stop == StopReason::Cancelled;
        out.timeLimit = stop == StopReason::TimeLimit;
        return out;
      }
      const double t = static_cast<double>(k) / steps;
      if (!checkAt(a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2])))
        return out;
    }
  }
  return out;
}

std::string ownerName(const CollisionWorld& world, const Grid& g, int owner) {
  if (owner == kMapOwner) {
    const auto& map = world.scene().map;
    return map && !map->sourcePath.empty() ? "the map " + map->sourcePath : "the map";
  }
  if (owner < 0 || static_cast<std::size_t>(owner) >= g.bodies.size()) return "an obstacle";
  return world.bodyName(g.bodies[static_cast<std::size_t>(owner)]);
}

// Owner of the obstacle nearest to a cell (-1 when there is none).
int nearestOwner(const Grid& g, const Inflated& inf, int cell) {
  const int n = inf.nearest[static_cast<std::size_t>(cell)];
  return n < 0 ? -1 : g.owner[static_cast<std::size_t>(n)];
}

// Records "the robot's base vs the body owning an obstacle" in a report.
// The map is not a body: it is named in messages only.
void addBlocker(collision::CollisionReport& report, const CollisionWorld& world, const Grid& g,
                int robot, int owner) {
  if (owner < 0 || static_cast<std::size_t>(owner) >= g.bodies.size()) return;
  collision::Contact c;
  c.first = {BodyId::Kind::RobotLink, robot, 0};
  c.firstName = world.bodyName(c.first);
  c.second = g.bodies[static_cast<std::size_t>(owner)];
  c.secondName = world.bodyName(c.second);
  report.collision = true;
  report.contacts.push_back(std::move(c));
}

}  // namespace tasp::motion::nav

// Trajectory timing: rest-to-rest trapezoidal (or triangular) velocity
// profiles per segment, all variables synchronised on the slowest one.
#include <algorithm>
#include <cmath>

#include "tasp/motion/motion.hpp"

namespace tasp::motion {

const char* statusName(MotionStatus status) {
  switch (status) {
    case MotionStatus::Success: return "success";
    case MotionStatus::NoIk: return "no_ik";
    case MotionStatus::StartInCollision: return "start_in_collision";
    case MotionStatus::GoalInCollision: return "goal_in_collision";
    case MotionStatus::InvalidRequest: return "invalid_request";
    case MotionStatus::NoPath: return "no_path";
    case MotionStatus::Cancelled: return "cancelled";
  }
  return "unknown";
}

double Trajectory::length() const {
  double total = 0;
  for (std::size_t i = 1; i < waypoints.size(); ++i) {
    const auto& a = waypoints[i - 1];
    const auto& b = waypoints[i];
    const std::size_t n = std::min(a.size(), b.size());
    double sq = 0;
    for (std::size_t k = 0; k < n; ++k) sq += (b[k] - a[k]) * (b[k] - a[k]);
    total += std::sqrt(sq);
  }
  return total;
}

namespace {

// Time to cover `distance` from rest to rest with speed limit `velocity`
// and acceleration `acceleration`: a triangular profile when the peak speed
// stays below the limit, else a trapezoid. Without a usable acceleration
// the move is at constant speed.
double restToRestTime(double distance, double velocity, double acceleration) {
  if (!(distance > 0)) return 0;
  if (!(acceleration > 0) || !std::isfinite(acceleration)) return distance / velocity;
  // Accelerating to `velocity` and braking again covers velocity^2 / a.
  if (distance <= velocity * velocity / acceleration) return 2 * std::sqrt(distance / acceleration);
  return distance / velocity + velocity / acceleration;
}

}  // namespace

void timeParameterize(Trajectory& path, const std::vector<double>& maxVelocity, double acceleration,
                      double defaultVelocity) {
  path.times.clear();
  if (path.waypoints.empty()) return;
  if (!(defaultVelocity > 0) || !std::isfinite(defaultVelocity)) defaultVelocity = 1.0;
  path.times.reserve(path.waypoints.size());
  path.times.push_back(0);
  for (std::size_t i = 1; i < path.waypoints.size(); ++i) {
    const auto& a = path.waypoints[i - 1];
    const auto& b = path.waypoints[i];
    const std::size_t n = std::min(a.size(), b.size());
    double duration = 0;
    for (std::size_t k = 0; k < n; ++k) {
      double v = k < maxVelocity.size() ? maxVelocity[k] : 0;
      if (!(v > 0) || !std::isfinite(v)) v = defaultVelocity;
      duration = std::max(duration, restToRestTime(std::abs(b[k] - a[k]), v, acceleration));
    }
    path.times.push_back(path.times.back() + duration);
  }
}

}  // namespace tasp::motion

// Inverse kinematics: damped least squares on an analytic Jacobian, with
// random restarts inside the joint limits. Our own solver rather than KDL:
// it works directly on RobotModel (mimic joints, fixed-joint chains, the
// planar base left out), needs no second kinematic model built from the
// URDF, and checks collisions through our CollisionWorld as it goes.
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "tasp/motion/motion.hpp"

namespace tasp::motion {

using scene::Transform;
using scene::Vec3;

scene::Transform endEffectorPose(const scene::SceneState& state, int robot,
                                 const scene::EndEffector& ee) {
  return state.linkPose(robot, ee.link) * ee.tip;
}

namespace {

// Rotation vector (axis * angle) of R.
Eigen::Vector3d logMap(const scene::Mat3& r) {
  const double c = std::clamp((r(0, 0) + r(1, 1) + r(2, 2) - 1) / 2, -1.0, 1.0);
  const double angle = std::acos(c);
  Eigen::Vector3d w(r(2, 1) - r(1, 2), r(0, 2) - r(2, 0), r(1, 0) - r(0, 1));
  if (angle < 1e-9) return 0.5 * w;
  if (std::numbers::pi - angle < 1e-6) {
    // Near pi: the axis comes from the diagonal.
    Eigen::Vector3d axis(std::sqrt(std::max(0.0, (r(0, 0) + 1) / 2)),
                         std::sqrt(std::max(0.0, (r(1, 1) + 1) / 2)),
                         std::sqrt(std::max(0.0, (r(2, 2) + 1) / 2)));
    if (r(0, 1) < 0) axis.y() = -axis.y();
    if (r(0, 2) < 0) axis.z() = -axis.z();
    return angle * axis.normalized();
  }
  return angle / (2 * std::sin(angle)) * w;
}

// Which group column (if any) each joint on the chain to the end effector
// moves, with the mimic multiplier.
struct ChainJoint {
  int joint = -1;
  int column = -1;
  double multiplier = 1;
};

std::vector<ChainJoint> chainFor(const scene::RobotModel& model, int link,
                                 const std::vector<int>& groupVariables) {
  std::vector<ChainJoint> chain;
  int cur = link;
  while (model.links()[static_cast<std::size_t>(cur)].parentJoint >= 0) {
    const int j = model.links()[static_cast<std::size_t>(cur)].parentJoint;
    const auto& jt = model.joints()[static_cast<std::size_t>(j)];
    if (jt.type != scene::JointType::Fixed) {
      int leader = j;
      double mult = 1;
      while (model.joints()[static_cast<std::size_t>(leader)].mimicLeader >= 0) {
        mult *= model.joints()[static_cast<std::size_t>(leader)].mimicMultiplier;
        leader = model.joints()[static_cast<std::size_t>(leader)].mimicLeader;
      }
      const int var = model.joints()[static_cast<std::size_t>(leader)].variable;
      auto it = std::find(groupVariables.begin(), groupVariables.end(), var);
      if (it != groupVariables.end())
        chain.push_back({j, static_cast<int>(it - groupVariables.begin()), mult});
    }
    cur = jt.parentLink;
  }
  return chain;
}

}  // namespace

IkResult solveIk(const collision::CollisionWorld& world, const scene::SceneState& start,
                 const IkRequest& request, const Budget& budget) {
  IkResult out;
  const auto& sc = world.scene();
  if (request.robot < 0 || static_cast<std::size_t>(request.robot) >= sc.robots.size()) {
    out.status = MotionStatus::InvalidRequest;
    out.message = "unknown robot";
    return out;
  }
  const auto& inst = sc.robots[static_cast<std::size_t>(request.robot)];
  const scene::EndEffector* ee = inst.findEndEffector(request.endEffector);
  if (ee == nullptr) {
    out.status = MotionStatus::InvalidRequest;
    out.message = "robot '" + inst.name + "' has no end effector '" + request.endEffector + "'";
    return out;
  }
  const scene::JointGroup* group = inst.findGroup(ee->group);
  if (group == nullptr || group->base) {
    out.status = MotionStatus::InvalidRequest;
    out.message = "end effector '" + ee->name + "' names no joint group";
    return out;
  }
  if (!scene::isFinite(request.target.pose)) {
    out.status = MotionStatus::InvalidRequest;
    out.message = "target pose is not finite";
    return out;
  }
  const auto& model = *inst.model;
  const std::vector<int>& vars = group->variables;
  const auto chain = chainFor(model, ee->link, vars);
  const bool positionOnly = request.target.orientationTolerance >= std::numbers::pi;
  const int rows = positionOnly ? 3 : 6;
  const auto n = static_cast<Eigen::Index>(vars.size());

  scene::SceneState s = start;
  std::vector<double> q(start.configuration(request.robot).begin(),
                        start.configuration(request.robot).end());
  const std::vector<double> q0 = q;
  std::vector<Transform> poses;
  std::mt19937_64 rng(request.seed);

  auto clampVar = [&](std::size_t k, double v) {
    const auto& var = model.variables()[static_cast<std::size_t>(vars[k])];
    if (var.continuous) return std::remainder(v, 2 * std::numbers::pi);
    return std::clamp(v, var.lower, var.upper);
  };

  const double lambda = 0.05;
  for (std::size_t attempt = 0; attempt <= request.restarts; ++attempt) {
    if (const StopReason why = budget.exhausted(); why != StopReason::None) {
      if (out.solutions.empty()) {
        out.status = why == StopReason::Cancelled ? MotionStatus::Cancelled : MotionStatus::NoIk;
        out.message = why == StopReason::Cancelled ? "cancelled" : "time limit reached";
      }
      break;
    }
    ++out.attempts;
    if (attempt > 0) {
      for (std::size_t k = 0; k < vars.size(); ++k) {
        const auto& var = model.variables()[static_cast<std::size_t>(vars[k])];
        q[static_cast<std::size_t>(vars[k])] =
            std::uniform_real_distribution<double>(var.lower, var.upper)(rng);
      }
    } else {
      for (std::size_t k = 0; k < vars.size(); ++k)
        q[static_cast<std::size_t>(vars[k])] = clampVar(k, q0[static_cast<std::size_t>(vars[k])]);
    }
    bool converged = false;
    for (std::size_t it = 0; it < request.iterations; ++it) {
      model.forwardKinematics(start.basePose(request.robot), q, poses);
      const Transform cur = poses[static_cast<std::size_t>(ee->link)] * ee->tip;
      const Vec3 dp = request.target.pose.translation - cur.translation;
      const Eigen::Vector3d ew = logMap(request.target.pose.rotation * cur.rotation.transposed());
      const double perr = scene::norm(dp);
      const double oerr = ew.norm();
      if (perr <= request.target.positionTolerance &&
          (positionOnly || oerr <= request.target.orientationTolerance)) {
        converged = true;
        break;
      }
      Eigen::MatrixXd jac = Eigen::MatrixXd::Zero(rows, n);
      for (const ChainJoint& cj : chain) {
        const auto& jt = model.joints()[static_cast<std::size_t>(cj.joint)];
        const Transform& frame = poses[static_cast<std::size_t>(jt.childLink)];
        const Vec3 z = frame.rotation * jt.axis;
        if (jt.type == scene::JointType::Prismatic) {
          jac(0, cj.column) += cj.multiplier * z.x;
          jac(1, cj.column) += cj.multiplier * z.y;
          jac(2, cj.column) += cj.multiplier * z.z;
        } else {
          const Vec3 v = scene::cross(z, cur.translation - frame.translation);
          jac(0, cj.column) += cj.multiplier * v.x;
          jac(1, cj.column) += cj.multiplier * v.y;
          jac(2, cj.column) += cj.multiplier * v.z;
          if (!positionOnly) {
            jac(3, cj.column) += cj.multiplier * z.x;
            jac(4, cj.column) += cj.multiplier * z.y;
            jac(5, cj.column) += cj.multiplier * z.z;
          }
        }
      }
      Eigen::VectorXd err(rows);
      err.head<3>() = Eigen::Vector3d(dp.x, dp.y, dp.z);
      if (!positionOnly) err.tail<3>() = ew;
      const Eigen::MatrixXd jjt =
          jac * jac.transpose() + lambda * lambda * Eigen::MatrixXd::Identity(rows, rows);
      Eigen::VectorXd dq = jac.transpose() * jjt.ldlt().solve(err);
      // Limit the step so the linearisation stays meaningful.
      const double biggest = dq.cwiseAbs().maxCoeff();
      if (biggest > 0.3) dq *= 0.3 / biggest;
      if (!dq.allFinite()) break;
      for (std::size_t k = 0; k < vars.size(); ++k) {
        auto& v = q[static_cast<std::size_t>(vars[k])];
        v = clampVar(k, v + dq(static_cast<Eigen::Index>(k)));
      }
    }
    if (!converged) continue;
    std::vector<double> sol(vars.size());
    for (std::size_t k = 0; k < vars.size(); ++k) sol[k] = q[static_cast<std::size_t>(vars[k])];
    const bool duplicate =
        std::any_of(out.solutions.begin(), out.solutions.end(), [&](const auto& other) {
          double d = 0;
          for (std::size_t k = 0; k < sol.size(); ++k) d = std::max(d, std::abs(sol[k] - other[k]));
          return d < request.distinctThreshold;
        });
    if (duplicate) continue;
    if (request.collisionFree) {
      s.setConfiguration(request.robot, q);
      auto report = world.check(s, request.query);
      if (report.collision) {
        out.lastContacts = std::move(report);
        continue;
      }
    }
    out.solutions.push_back(std::move(sol));
    if (out.solutions.size() >= request.maxSolutions) break;
  }
  if (!out.solutions.empty()) {
    auto dist = [&](const std::vector<double>& sol) {
      double d = 0;
      for (std::size_t k = 0; k < sol.size(); ++k)
        d += std::pow(sol[k] - q0[static_cast<std::size_t>(vars[k])], 2);
      return d;
    };
    std::stable_sort(out.solutions.begin(), out.solutions.end(),
                     [&](const auto& a, const auto& b) { return dist(a) < dist(b); });
    out.status = MotionStatus::Success;
    out.message = std::to_string(out.solutions.size()) + " solution(s)";
  } else if (out.status != MotionStatus::Cancelled) {
    out.status = MotionStatus::NoIk;
    if (out.message.empty())
      out.message = out.lastContacts.collision
                        ? "every solution found is in collision: " + out.lastContacts.describe()
                        : "no configuration reaches the target within tolerance";
  }
  return out;
}

}  // namespace tasp::motion

#include "cipher/kinodynamic/lockstep.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "kino_util.hpp"

namespace cipher::kino {

namespace {

using detail::kPi;
using detail::wrapAngle;

/// Displacements at most this long are no motion (the next step corrects what is left).
constexpr double kStill = 1e-12;
/// Turns at most this large are none: the unicycle drives the step along the heading it has (the
/// step's projection on it), at most 1e-7 of the step's length off its end, which the next step
/// aims from. Smaller turns come from rounding in the geometric plan (a straight segment's samples
/// are not exactly collinear).
constexpr double kNoTurn = 1e-7;
/// Slack on speed bounds and step counts (rounding only).
constexpr double kSlack = 1e-9;

bool isUnicycle(const RobotType& type) {
  return type.dynamics == Dynamics::UnicycleFirstOrder;
}

/// One robot's realisation as it is built.
struct Follower {
  const RobotType* type = nullptr;
  Trajectory out;
  double turn = 0.0;   ///< the turn of the coming pause (rad)
  double speed = 0.0;  ///< signed speed of the coming step (unicycles)

  const Eigen::VectorXd& state() const { return out.states.back(); }
  void act(const Eigen::VectorXd& action, double dt) {
    out.states.push_back(type->propagate(state(), action, dt));
    out.actions.push_back(action);
  }
  Eigen::VectorXd zero() const {
    return Eigen::VectorXd::Zero(static_cast<Eigen::Index>(type->actionLower.size()));
  }
  /// Steps needed for `turn` at the type's turn rate in its direction.
  int turnSteps(double dt) const {
    if (turn == 0.0) return 0;
    const double rate = turn > 0.0 ? type->actionUpper[1] : -type->actionLower[1];
    return static_cast<int>(std::ceil(std::abs(turn) / (rate * dt) - kSlack));
  }
};

/// Every follower turns its `turn` in `steps` equal steps (the others wait), then the turns are reset.
void pause(std::vector<Follower>& robots, int steps, double dt) {
  for (int s = 0; s < steps; ++s) {
    for (Follower& f : robots) {
      Eigen::VectorXd action = f.zero();
      if (isUnicycle(*f.type)) action[1] = f.turn / (steps * dt);
      f.act(action, dt);
    }
  }
  for (Follower& f : robots) f.turn = 0.0;
}

/// Sets `f`'s turn and speed for the step to `target`; an error if its type cannot make it.
std::string aim(Follower& f, const Eigen::Vector2d& target, double dt, int robot) {
  const RobotType& type = *f.type;
  const Eigen::Vector2d d = target - f.state().head<2>();
  const double length = d.norm();
  f.turn = 0.0;
  f.speed = 0.0;
  if (length <= kStill) return {};
  const double v = length / dt;
  if (!isUnicycle(type)) {
    for (int c = 0; c < 2; ++c) {
      const double vc = d[c] / dt;
      const auto ci = static_cast<std::size_t>(c);
      if (vc > type.actionUpper[ci] + kSlack || vc < type.actionLower[ci] - kSlack) {
        return fmt::format(
            "robot {} moves at {:.4g} m/s along {} in one step; type '{}' allows [{:.4g}, {:.4g}]", robot, vc,
            c == 0 ? "x" : "y", type.name, type.actionLower[ci], type.actionUpper[ci]);
      }
    }
    return {};
  }
  const double yaw = f.state()[type.yawIndex];
  const double heading = std::atan2(d.y(), d.x());
  const bool forwardOk = v <= type.actionUpper[0] + kSlack;
  const bool backwardOk = v <= -type.actionLower[0] + kSlack;
  if (!forwardOk && !backwardOk) {
    return fmt::format("robot {} moves at {:.4g} m/s in one step; type '{}' drives at most {:.4g} m/s", robot,
                       v, type.name, std::max(type.actionUpper[0], -type.actionLower[0]));
  }
  const double forward = wrapAngle(heading - yaw);
  const double backward = wrapAngle(heading + kPi - yaw);
  const bool back = backwardOk && (!forwardOk || std::abs(backward) < std::abs(forward));
  f.turn = back ? backward : forward;
  f.speed = back ? -v : v;
  if (std::abs(f.turn) <= kNoTurn) {
    f.turn = 0.0;
    f.speed = (d.x() * std::cos(yaw) + d.y() * std::sin(yaw)) / dt;
  }
  return {};
}

/// Every robot's step: the unicycles drive straight at their speed, the others take theirs.
void drive(std::vector<Follower>& robots, const std::vector<Eigen::Vector2d>& targets, double dt) {
  for (std::size_t i = 0; i < robots.size(); ++i) {
    Follower& f = robots[i];
    Eigen::VectorXd action = f.zero();
    if (isUnicycle(*f.type)) {
      action[0] = f.speed;
    } else if ((targets[i] - f.state().head<2>()).norm() > kStill) {
      action = (targets[i] - f.state().head<2>()) / dt;
    }
    f.act(action, dt);
  }
}

/// Drops the steps at rest at the end of `t` (zero actions).
void dropTrailingRest(Trajectory& t) {
  while (!t.actions.empty() && t.actions.back().isZero(0.0)) {
    t.actions.pop_back();
    t.states.pop_back();
  }
}

}  // namespace

bool followsGeometricMotion(const RobotType& type) {
  if (type.footprint.shape != FootprintShape::Disk || !type.propagate || type.actionLower.size() != 2 ||
      type.actionUpper.size() != 2) {
    return false;
  }
  if (type.dynamics == Dynamics::SingleIntegrator) return type.stateDim == 2;
  return isUnicycle(type) && type.stateDim == 3 && type.yawIndex == 2 && type.actionUpper[0] > 0.0 &&
         type.actionUpper[1] > 0.0 && type.actionLower[1] < 0.0;
}

bool followsGeometricMotion(const Problem& problem) {
  return !problem.robots.empty() &&
         std::all_of(problem.robots.begin(), problem.robots.end(),
                     [](const Robot& r) { return followsGeometricMotion(*r.type); });
}

Lockstep inLockstep(const Problem& problem, const std::vector<Trajectory>& geometric,
                    const LockstepOptions& options) {
  Lockstep result;
  const double dt = options.dt;
  if (geometric.size() != problem.robots.size()) {
    result.error = fmt::format("{} trajectories for {} robots", geometric.size(), problem.robots.size());
    return result;
  }
  std::vector<Follower> robots(problem.robots.size());
  std::size_t steps = 0;
  for (std::size_t i = 0; i < robots.size(); ++i) {
    const Robot& r = problem.robots[i];
    if (!followsGeometricMotion(*r.type)) {
      result.error = fmt::format(
          "robot {}: type '{}' cannot follow a geometric plan (a disk first-order unicycle or "
          "single integrator can)",
          i, r.type->name);
      return result;
    }
    if (geometric[i].states.empty()) {
      result.error = fmt::format("robot {} has no states", i);
      return result;
    }
    robots[i].type = r.type.get();
    robots[i].out.states.push_back(r.start);
    steps = std::max(steps, geometric[i].states.size() - 1);
  }
  std::vector<Eigen::Vector2d> targets(robots.size());
  for (std::size_t k = 0; k < steps; ++k) {
    int pauseSteps = 0;
    for (std::size_t i = 0; i < robots.size(); ++i) {
      const auto& states = geometric[i].states;
      targets[i] = states[std::min(k + 1, states.size() - 1)].head<2>();
      if (std::string why = aim(robots[i], targets[i], dt, static_cast<int>(i)); !why.empty()) {
        result.error = fmt::format("{} (time step {})", why, k);
        return result;
      }
      pauseSteps = std::max(pauseSteps, robots[i].turnSteps(dt));
    }
    if (pauseSteps > 0) {
      pause(robots, pauseSteps, dt);
      ++result.turnPauses;
    }
    drive(robots, targets, dt);
  }
  if (options.goalYaw) {
    int pauseSteps = 0;
    for (std::size_t i = 0; i < robots.size(); ++i) {
      Follower& f = robots[i];
      if (!isUnicycle(*f.type)) continue;
      f.turn = wrapAngle(problem.robots[i].goal[f.type->yawIndex] - f.state()[f.type->yawIndex]);
      if (std::abs(f.turn) <= kNoTurn * 1e-2) f.turn = 0.0;  // on the heading but for rounding
      pauseSteps = std::max(pauseSteps, f.turnSteps(dt));
    }
    pause(robots, pauseSteps, dt);
  }
  for (Follower& f : robots) {
    dropTrailingRest(f.out);
    result.trajectories.push_back(std::move(f.out));
  }
  return result;
}

}  // namespace cipher::kino

#include "cipher/validate/validate.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "validator.hpp"

namespace cipher {

const char* toString(ViolationKind kind) {
  switch (kind) {
    case ViolationKind::NotSolved:
      return "not_solved";
    case ViolationKind::BadTimeStep:
      return "bad_time_step";
    case ViolationKind::WrongRobotCount:
      return "wrong_robot_count";
    case ViolationKind::EmptyTrajectory:
      return "empty_trajectory";
    case ViolationKind::WrongStateSize:
      return "wrong_state_size";
    case ViolationKind::NonFiniteState:
      return "non_finite_state";
    case ViolationKind::UnsupportedType:
      return "unsupported_type";
    case ViolationKind::StartMismatch:
      return "start_mismatch";
    case ViolationKind::GoalMissed:
      return "goal_missed";
    case ViolationKind::StepTooLong:
      return "step_too_long";
    case ViolationKind::OutOfWorkspace:
      return "out_of_workspace";
    case ViolationKind::ObstacleCollision:
      return "obstacle_collision";
    case ViolationKind::RobotCollision:
      return "robot_collision";
    case ViolationKind::WrongActionCount:
      return "wrong_action_count";
    case ViolationKind::ActionOutOfBounds:
      return "action_out_of_bounds";
    case ViolationKind::DynamicsMismatch:
      return "dynamics_mismatch";
    case ViolationKind::MissingActions:
      return "missing_actions";
    case ViolationKind::StateOutOfBounds:
      return "state_out_of_bounds";
    case ViolationKind::FinalVelocityNonZero:
      return "final_velocity_nonzero";
    case ViolationKind::GoalYawMissed:
      return "goal_yaw_missed";
    case ViolationKind::HitchAngleExceeded:
      return "hitch_angle_exceeded";
    case ViolationKind::CommitMismatch:
      return "commit_mismatch";
  }
  return "unknown";
}

namespace validate_detail {

namespace {

/// |a - b| for angles, modulo 2 pi (in [0, pi]).
double angleDistance(double a, double b) {
  return std::abs(std::remainder(a - b, kTwoPi));
}

bool allFinite(const Eigen::VectorXd& v) {
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v[i])) return false;
  }
  return true;
}

/// Whether state component `c` of `type` is an angle (compared modulo 2 pi): the yaw, and a
/// trailer's yaw.
bool isAngle(const RobotType& type, Eigen::Index c) {
  return c == type.yawIndex || (type.footprint.trailer && c == type.footprint.trailer->yawIndex);
}

/// Name of state component `index` of `type`, for messages.
std::string componentName(const RobotType& type, Eigen::Index index) {
  const auto i = static_cast<std::size_t>(index);
  if (i < type.stateNames.size()) return type.stateNames[i];
  return fmt::format("component {}", index);
}

}  // namespace

ValidationReport Validator::run() {
  checkPlanHeader();
  if (full() || plan_.result.size() != problem_.robots.size()) return std::move(report_);
  obstacleIndex_ = geometry::ObstacleIndex(problem_.workspace);
  obstacleBoxes_.reserve(problem_.workspace.obstacles.size());
  for (const Box& box : problem_.workspace.obstacles) {
    obstacleBoxes_.push_back(geometry::OrientedBox::fromAxisAligned(box));
  }

  std::vector<Track> tracks;
  for (std::size_t i = 0; i < problem_.robots.size() && !full(); ++i) {
    const int robot = static_cast<int>(i);
    const Robot& spec = problem_.robots[i];
    const Trajectory& trajectory = plan_.result[i];
    if (!checkStructure(robot, spec, trajectory)) continue;
    const RobotType& type = *spec.type;
    checkStart(robot, spec, trajectory);
    checkGoal(robot, spec, trajectory);
    checkGoalYaw(robot, spec, trajectory);
    checkStateBounds(robot, type, trajectory);
    checkRest(robot, type, trajectory);
    if (!dtOk_) continue;
    // Kinodynamic-only types, and any plan that carries actions of a type with dynamics: the
    // dynamics rules below bound every step instead (the single integrator's per-axis speed
    // limits allow diagonal steps longer than v_max dt).
    if (!type.kinodynamicOnly() && (trajectory.actions.empty() || !type.hasDynamics())) {
      checkSteps(robot, type, trajectory);
    }
    checkWorkspace(robot, trajectory);
    Track track = makeTrack(robot, type, trajectory);
    if (track.trailer) {
      checkHitchAngle(robot, type, trajectory);
      checkTrailerWorkspace(track);
    }
    if (track.box) {
      checkBoxObstacles(track);
    } else {
      checkObstacles(robot, track.radius, trajectory);
    }
    checkActions(robot, type, trajectory);
    tracks.push_back(std::move(track));
  }
  if (dtOk_) checkRobotPairs(tracks);
  return std::move(report_);
}

void Validator::add(ViolationKind kind, int robot, int other, double time, const Eigen::Vector2d& position,
                    std::string message) {
  if (full()) return;
  Violation v;
  v.kind = kind;
  v.robot = robot;
  v.otherRobot = other;
  v.time = time;
  v.position = position;
  v.message = std::move(message);
  report_.violations.push_back(std::move(v));
}

void Validator::checkPlanHeader() {
  if (plan_.status != PlanStatus::Solved) {
    std::string message = fmt::format("plan status is '{}', not 'solved'", toString(plan_.status));
    if (!plan_.reason.empty()) message += ": " + plan_.reason;
    add(ViolationKind::NotSolved, -1, -1, 0.0, Eigen::Vector2d::Zero(), std::move(message));
  }
  dtOk_ = std::isfinite(plan_.dt) && plan_.dt > 0.0;
  if (!dtOk_) {
    add(ViolationKind::BadTimeStep, -1, -1, 0.0, Eigen::Vector2d::Zero(),
        fmt::format("dt = {} s is not a finite positive number of seconds", plan_.dt));
  }
  if (plan_.result.size() != problem_.robots.size()) {
    add(ViolationKind::WrongRobotCount, -1, -1, 0.0, Eigen::Vector2d::Zero(),
        fmt::format("plan has {} trajectories but the instance has {} robots", plan_.result.size(),
                    problem_.robots.size()));
  }
}

/// Type, sizes and finiteness. Returns false if the robot's motion cannot be checked further.
bool Validator::checkStructure(int robot, const Robot& spec, const Trajectory& trajectory) {
  const RobotType* type = spec.type.get();
  if (type == nullptr) {
    add(ViolationKind::UnsupportedType, robot, -1, 0.0, Eigen::Vector2d::Zero(),
        fmt::format("robot {} has no robot type; the validator cannot check it", robot));
    return false;
  }
  // Geometric types are disks moving at v_max; every type with a propagator can be checked
  // against its dynamics. A box footprint needs a yaw.
  const bool footprintOk = type->footprint.shape == FootprintShape::Disk ||
                           (type->yawIndex >= 2 && type->yawIndex < type->stateDim);
  const bool trailerOk = !type->footprint.trailer || (type->footprint.trailer->yawIndex < type->stateDim &&
                                                      type->footprint.shape == FootprintShape::Box);
  if (!(type->geometricSupported || type->hasDynamics()) || !footprintOk || !trailerOk ||
      type->stateDim < 2) {
    add(ViolationKind::UnsupportedType, robot, -1, 0.0, Eigen::Vector2d::Zero(),
        fmt::format("robot {} has type '{}', which the validator cannot check yet (no dynamics)", robot,
                    type->name));
    return false;
  }
  if (trajectory.states.empty()) {
    add(ViolationKind::EmptyTrajectory, robot, -1, 0.0, Eigen::Vector2d::Zero(),
        fmt::format("robot {} has no states", robot));
    return false;
  }
  const auto& states = trajectory.states;
  for (std::size_t k = 0; k < states.size(); ++k) {
    if (states[k].size() != type->stateDim) {
      const Eigen::Vector2d where =
          states[k].size() >= 2 ? Eigen::Vector2d(states[k].head<2>()) : Eigen::Vector2d::Zero();
      add(ViolationKind::WrongStateSize, robot, -1, timeOf(k), where,
          fmt::format("robot {} state {} at {} has {} numbers; type '{}' needs {}", robot, k,
                      seconds(timeOf(k)), states[k].size(), type->name, type->stateDim));
      return false;
    }
  }
  for (std::size_t k = 0; k < states.size(); ++k) {
    if (!allFinite(states[k])) {
      add(ViolationKind::NonFiniteState, robot, -1, timeOf(k), Eigen::Vector2d::Zero(),
          fmt::format("robot {} state {} at {} contains NaN or inf", robot, k, seconds(timeOf(k))));
      return false;
    }
  }
  for (std::size_t k = 0; k < trajectory.actions.size(); ++k) {
    if (!allFinite(trajectory.actions[k])) {
      const Eigen::Vector2d where =
          k < states.size() ? Eigen::Vector2d(states[k].head<2>()) : Eigen::Vector2d::Zero();
      add(ViolationKind::NonFiniteState, robot, -1, timeOf(k), where,
          fmt::format("robot {} action {} at {}, position {} contains NaN or inf", robot, k,
                      seconds(timeOf(k)), point(where)));
      return false;
    }
  }
  return true;
}

void Validator::checkStart(int robot, const Robot& spec, const Trajectory& trajectory) {
  const RobotType& type = *spec.type;
  const Eigen::VectorXd& first = trajectory.states.front();
  const Eigen::Index n = std::min(first.size(), spec.start.size());
  for (Eigen::Index c = 0; c < n; ++c) {
    const double diff =
        isAngle(type, c) ? angleDistance(first[c], spec.start[c]) : std::abs(first[c] - spec.start[c]);
    if (!(diff <= options_.startTolerance)) {
      const Eigen::Vector2d where = first.head<2>();
      add(ViolationKind::StartMismatch, robot, -1, 0.0, where,
          fmt::format(
              "robot {} starts at {} at t=0.000 s, but its start is {}: {} is {:.6g} instead of {:.6g}",
              robot, point(where), spec.start.size() >= 2 ? point(spec.startPosition()) : std::string("?"),
              componentName(type, c), first[c], spec.start[c]));
      return;
    }
  }
}

void Validator::checkGoal(int robot, const Robot& spec, const Trajectory& trajectory) {
  if (spec.goal.size() < 2) return;
  const Eigen::Vector2d last = trajectory.states.back().head<2>();
  const double miss = (last - spec.goalPosition()).norm();
  if (!(miss <= options_.goalTolerance + options_.epsilon)) {
    const double t = timeOf(trajectory.states.size() - 1);
    add(ViolationKind::GoalMissed, robot, -1, t, last,
        fmt::format("robot {} ends at {}, position {}, {:.3f} m from its goal {} (tolerance {} m)", robot,
                    seconds(t), point(last), miss, point(spec.goalPosition()), options_.goalTolerance));
  }
}

/// Only with a yaw tolerance (ValidationOptions::yawTolerance >= 0) and a type with a yaw.
void Validator::checkGoalYaw(int robot, const Robot& spec, const Trajectory& trajectory) {
  const RobotType& type = *spec.type;
  const Eigen::Index yaw = type.yawIndex;
  if (options_.yawTolerance < 0.0 || yaw < 0 || spec.goal.size() <= yaw) return;
  const Eigen::VectorXd& last = trajectory.states.back();
  const double miss = angleDistance(last[yaw], spec.goal[yaw]);
  if (!(miss <= options_.yawTolerance + options_.epsilon)) {
    const double t = timeOf(trajectory.states.size() - 1);
    const Eigen::Vector2d where = last.head<2>();
    add(ViolationKind::GoalYawMissed, robot, -1, t, where,
        fmt::format("robot {} ends at {}, position {}, with yaw {:.4f} rad, {:.4f} rad from its goal yaw "
                    "{:.4f} rad (yaw tolerance {} rad)",
                    robot, seconds(t), point(where), last[yaw], miss, spec.goal[yaw], options_.yawTolerance));
  }
}

/// Every state component within [stateLower, stateUpper]; one violation per run of
/// consecutive states out of bounds, at its first state.
void Validator::checkStateBounds(int robot, const RobotType& type, const Trajectory& trajectory) {
  const std::size_t dim = std::min(type.stateLower.size(), type.stateUpper.size());
  bool bounded = false;
  for (std::size_t c = 0; c < dim; ++c) {
    bounded = bounded || std::isfinite(type.stateLower[c]) || std::isfinite(type.stateUpper[c]);
  }
  if (!bounded) return;
  const auto& states = trajectory.states;
  bool previousOut = false;
  for (std::size_t k = 0; k < states.size() && !full(); ++k) {
    const Eigen::VectorXd& state = states[k];
    bool out = false;
    for (std::size_t c = 0; c < dim && c < static_cast<std::size_t>(state.size()); ++c) {
      const double lo = type.stateLower[c];
      const double hi = type.stateUpper[c];
      const double value = state[static_cast<Eigen::Index>(c)];
      const double slack = options_.epsilon;
      if (value >= lo - slack * std::max(1.0, std::abs(lo)) &&
          value <= hi + slack * std::max(1.0, std::abs(hi)))
        continue;
      out = true;
      if (!previousOut) {
        const double t = timeOf(k);
        const Eigen::Vector2d where = state.head<2>();
        add(ViolationKind::StateOutOfBounds, robot, -1, t, where,
            fmt::format("robot {} state {} at {}, position {}: {} = {:.6g} is outside [{}, {}]", robot, k,
                        seconds(t), point(where), componentName(type, static_cast<Eigen::Index>(c)), value,
                        lo, hi));
      }
      break;
    }
    previousOut = out;
  }
}

/// After its last state a robot stays there for ever: a type with velocity states must have
/// come to rest (every velocity component within restTolerance of zero).
void Validator::checkRest(int robot, const RobotType& type, const Trajectory& trajectory) {
  if (type.velocityIndices.empty()) return;
  const Eigen::VectorXd& last = trajectory.states.back();
  std::string moving;
  for (int index : type.velocityIndices) {
    if (index < 0 || index >= last.size()) continue;
    if (std::abs(last[index]) <= options_.restTolerance) continue;
    if (!moving.empty()) moving += ", ";
    moving += fmt::format("{} = {:.6g}", componentName(type, index), last[index]);
  }
  if (moving.empty()) return;
  const double t = timeOf(trajectory.states.size() - 1);
  const Eigen::Vector2d where = last.head<2>();
  add(ViolationKind::FinalVelocityNonZero, robot, -1, t, where,
      fmt::format("robot {} ends at {}, position {}, still moving: {} (every velocity component of its last "
                  "state must be within {} of 0, it rests there for ever)",
                  robot, seconds(t), point(where), moving, options_.restTolerance));
}

void Validator::checkSteps(int robot, const RobotType& type, const Trajectory& trajectory) {
  const double maxStep = type.maxSpeed * plan_.dt;
  const double allowed = maxStep + options_.epsilon * std::max(1.0, maxStep);
  const auto& states = trajectory.states;
  for (std::size_t k = 0; k + 1 < states.size() && !full(); ++k) {
    const Eigen::Vector2d a = states[k].head<2>();
    const double length = (Eigen::Vector2d(states[k + 1].head<2>()) - a).norm();
    if (!(length <= allowed)) {
      add(ViolationKind::StepTooLong, robot, -1, timeOf(k), a,
          fmt::format("robot {} moves {:.4f} m in one step from {}, position {} (at most {:.4f} m = v_max "
                      "{} m/s x dt {} s)",
                      robot, length, seconds(timeOf(k)), point(a), maxStep, type.maxSpeed, plan_.dt));
    }
  }
}

/// A trailer jack-knifes when |yaw - trailer_yaw| exceeds the type's hitch angle limit. Both
/// yaws turn linearly over a step, so their difference does too and its extremes are at the
/// samples. One violation per run of consecutive samples beyond the limit.
void Validator::checkHitchAngle(int robot, const RobotType& type, const Trajectory& trajectory) {
  if (!type.footprint.trailer || !(type.hitchAngleMax > 0.0)) return;
  const int trailerIndex = type.footprint.trailer->yawIndex;
  bool previous = false;
  for (std::size_t k = 0; k < trajectory.states.size() && !full(); ++k) {
    const Eigen::VectorXd& state = trajectory.states[k];
    const double angle = angleDelta(state[trailerIndex], state[type.yawIndex]);
    const bool beyond = std::abs(angle) > type.hitchAngleMax + options_.epsilon;
    if (beyond && !previous) {
      add(ViolationKind::HitchAngleExceeded, robot, -1, timeOf(k), state.head<2>(),
          fmt::format("robot {} jack-knifes at {}, position {}: yaw - trailer_yaw = {:.4f} rad is beyond the "
                      "hitch angle limit {:.4f} rad of type '{}'",
                      robot, seconds(timeOf(k)), point(state.head<2>()), angle, type.hitchAngleMax,
                      type.name));
    }
    previous = beyond;
  }
}

/// Actions are required with requireActions and for kinodynamic-only types; given actions are
/// always checked against the bounds and the dynamics.
void Validator::checkActions(int robot, const RobotType& type, const Trajectory& trajectory) {
  if (!trajectory.actions.empty()) {
    checkDynamics(robot, type, trajectory);
    return;
  }
  const std::size_t steps = trajectory.states.size() - 1;
  if (steps == 0 || !(options_.requireActions || type.kinodynamicOnly())) return;
  add(ViolationKind::MissingActions, robot, -1, 0.0, trajectory.states.front().head<2>(),
      fmt::format("robot {} has no actions for its {} states; {} needs {} actions, one per step", robot,
                  trajectory.states.size(),
                  type.kinodynamicOnly() ? fmt::format("type '{}' is kinodynamic: its plan", type.name)
                                         : std::string("this request requires actions: the plan"),
                  steps));
}

void Validator::checkDynamics(int robot, const RobotType& type, const Trajectory& trajectory) {
  const auto& states = trajectory.states;
  const auto& actions = trajectory.actions;
  if (actions.size() + 1 != states.size()) {
    add(ViolationKind::WrongActionCount, robot, -1, 0.0, states.front().head<2>(),
        fmt::format("robot {} has {} actions for {} states (needs {})", robot, actions.size(), states.size(),
                    states.size() - 1));
    return;
  }
  const bool bounded = !type.actionLower.empty() && type.actionLower.size() == type.actionUpper.size();
  for (std::size_t k = 0; k < actions.size() && !full(); ++k) {
    const Eigen::VectorXd& action = actions[k];
    const Eigen::Vector2d where = states[k].head<2>();
    const double t = timeOf(k);
    bool sizeOk = true;
    if (bounded) {
      if (static_cast<std::size_t>(action.size()) != type.actionLower.size()) {
        sizeOk = false;
        add(ViolationKind::ActionOutOfBounds, robot, -1, t, where,
            fmt::format("robot {} action {} at {}, position {} has {} components; type '{}' needs {}", robot,
                        k, seconds(t), point(where), action.size(), type.name, type.actionLower.size()));
      } else {
        for (Eigen::Index c = 0; c < action.size(); ++c) {
          const auto ci = static_cast<std::size_t>(c);
          const double lo = type.actionLower[ci];
          const double hi = type.actionUpper[ci];
          if (action[c] < lo - options_.epsilon || action[c] > hi + options_.epsilon) {
            const std::string name =
                ci < type.actionNames.size() ? type.actionNames[ci] : fmt::format("component {}", c);
            // A car's speed below its lower bound: it reverses faster than it may (or at all).
            const std::string why =
                type.isCar() && c == 0 && action[c] < lo
                    ? fmt::format(" (reverses at {:.4g} m/s; it may reverse at most at {:.4g} m/s)",
                                  -action[c], -lo)
                    : std::string();
            add(ViolationKind::ActionOutOfBounds, robot, -1, t, where,
                fmt::format("robot {} action {} at {}, position {}: {} = {:.6g} is outside [{}, {}]{}", robot,
                            k, seconds(t), point(where), name, action[c], lo, hi, why));
            break;
          }
        }
      }
    }
    if (!sizeOk || !type.propagate) continue;
    const Eigen::VectorXd predicted = type.propagate(states[k], action, plan_.dt);
    const Eigen::VectorXd& next = states[k + 1];
    if (predicted.size() != next.size()) {
      add(ViolationKind::DynamicsMismatch, robot, -1, t, where,
          fmt::format(
              "robot {} action {} at {}, position {}: integrating it gives {} numbers, state {} has {}",
              robot, k, seconds(t), point(where), predicted.size(), k + 1, next.size()));
      continue;
    }
    for (Eigen::Index c = 0; c < next.size(); ++c) {
      const double diff =
          isAngle(type, c) ? angleDistance(predicted[c], next[c]) : std::abs(predicted[c] - next[c]);
      if (!(diff <= options_.dynamicsTolerance)) {
        add(ViolationKind::DynamicsMismatch, robot, -1, t, where,
            fmt::format(
                "robot {} action {} at {}, position {}: integrating it gives {} = {:.6g} but state {} has "
                "{:.6g} (tolerance {})",
                robot, k, seconds(t), point(where), componentName(type, c), predicted[c], k + 1, next[c],
                options_.dynamicsTolerance));
        break;
      }
    }
  }
}

Track Validator::makeTrack(int robot, const RobotType& type, const Trajectory& trajectory) {
  Track track;
  track.robot = robot;
  track.radius = type.footprint.boundingRadius();
  track.bodyRadius = type.footprint.bodyRadius();
  track.footprint = &type.footprint;
  track.trailer = type.footprint.trailer;
  // A trailer makes the footprint two bodies: swept with the sub-sample tests of boxes.
  track.box = type.footprint.shape == FootprintShape::Box || track.trailer.has_value();
  track.length = type.footprint.length;
  track.width = type.footprint.width;
  track.positions.reserve(trajectory.states.size());
  for (const Eigen::VectorXd& state : trajectory.states) track.positions.emplace_back(state.head<2>());
  if (track.box) {
    track.yaws.reserve(trajectory.states.size());
    for (const Eigen::VectorXd& state : trajectory.states) track.yaws.push_back(state[type.yawIndex]);
  }
  if (track.trailer) {
    track.trailerYaws.reserve(trajectory.states.size());
    for (const Eigen::VectorXd& state : trajectory.states)
      track.trailerYaws.push_back(state[track.trailer->yawIndex]);
  }
  for (std::size_t k = 0; k < track.intervals(); ++k) {
    const StepMotion m = stepOf(track, k);
    track.maxTravel = std::max(track.maxTravel, m.dc.norm() + rotationTravel(track, m));
  }
  return track;
}

}  // namespace validate_detail

ValidationReport validatePlan(const Problem& problem, const Plan& plan, const ValidationOptions& options) {
  return validate_detail::Validator(problem, plan, options).run();
}

}  // namespace cipher

#include "cipher/kinodynamic/steering.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <stdexcept>

#include "kino_util.hpp"

namespace cipher::kino {

namespace {

using detail::kPi;
using detail::symmetricBound;
using detail::wrapAngle;

// The speed of a car's shuffle on the spot: the slower of its forward and reverse limits.
double carShuffleSpeed(const RobotType& type) {
  return std::min(type.actionUpper[0], -type.actionLower[0]);
}

class Builder {
 public:
  Builder(const RobotType& type, const Eigen::VectorXd& start, double dt) : type_(type), dt_(dt) {
    track_.states.push_back(start);
    track_.restable.push_back(1);
    // Undoing a step by the opposite action returns exactly for the first-order unicycle (turning
    // on the spot or driving straight) and the single integrator; a car's steps do not undo (its
    // heading changes while it moves, and it reverses slower than it drives).
    track_.reversible =
        type.dynamics == Dynamics::UnicycleFirstOrder || type.dynamics == Dynamics::SingleIntegrator;
    track_.actionDim = static_cast<int>(type.actionLower.size());
  }

  const Eigen::VectorXd& state() const { return track_.states.back(); }

  void step(const Eigen::VectorXd& action, bool atRest) {
    Eigen::VectorXd next = type_.propagate(track_.states.back(), action, dt_);
    if (atRest) {
      // Analytically zero at the end of a primitive; rounding must not leave a residue that
      // would make the robot drift while it waits.
      for (int c : type_.velocityIndices) next[c] = 0.0;
    }
    track_.actions.push_back(action);
    track_.states.push_back(std::move(next));
    track_.restable.push_back(atRest || type_.velocityIndices.empty() ? 1 : 0);
  }

  // A rest-to-rest motion of one coordinate (distance or angle, signed) along `unit`, the action
  // direction for that coordinate's acceleration or velocity.
  void firstOrderMove(double amount, double bound, const Eigen::VectorXd& unit) {
    const int n = static_cast<int>(std::ceil(std::abs(amount) / (bound * dt_) - 1e-9));
    if (n <= 0) return;
    const Eigen::VectorXd action = unit * (amount / (n * dt_));
    for (int j = 0; j < n; ++j) step(action, j + 1 == n);
  }

  void secondOrderMove(double amount, double vmax, double amax, const Eigen::VectorXd& unit) {
    const RestToRestProfile p = restToRest(std::abs(amount), vmax, amax, dt_);
    if (p.steps() == 0) return;
    const double sign = amount < 0.0 ? -1.0 : 1.0;
    const Eigen::VectorXd accelerate = unit * (sign * p.acceleration);
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(unit.size());
    for (int j = 0; j < p.accelSteps; ++j) step(accelerate, false);
    for (int j = 0; j < p.cruiseSteps; ++j) step(zero, false);
    for (int j = 0; j < p.accelSteps; ++j) step(-accelerate, j + 1 == p.accelSteps);
  }

  // A rest-to-rest move by `amount` of the coordinate that action component `c` drives: for
  // unicycles 0 drives along the heading (negative: backwards), 1 turns in place. Second-order
  // types accelerate that coordinate's velocity, state component velocityIndices[c].
  void move(std::size_t c, double amount) {
    if (std::abs(amount) < 1e-12) return;
    Eigen::VectorXd unit = Eigen::VectorXd::Zero(track_.actionDim);
    unit[static_cast<Eigen::Index>(c)] = 1.0;
    if (type_.dynamics == Dynamics::UnicycleFirstOrder) {
      firstOrderMove(amount, symmetricBound(type_.actionLower, type_.actionUpper, c), unit);
    } else {
      const auto velocity = static_cast<std::size_t>(type_.velocityIndices.at(c));
      secondOrderMove(amount, symmetricBound(type_.stateLower, type_.stateUpper, velocity),
                      symmetricBound(type_.actionLower, type_.actionUpper, c), unit);
    }
  }
  void drive(double distance) {
    if (type_.isCar()) {
      carDrive(distance);
    } else {
      move(0, distance);
    }
  }
  void turn(double angle) {
    if (type_.isCar()) {
      carTurn(angle);
    } else {
      move(1, angle);
    }
  }

  // A car drives straight (steering 0) forwards at up to v_max or backwards at up to its reverse
  // speed, in equal steps that end exactly `distance` along its heading.
  void carDrive(double distance) {
    if (std::abs(distance) < 1e-12) return;
    const double bound = distance > 0.0 ? type_.actionUpper[0] : -type_.actionLower[0];
    const int n = static_cast<int>(std::ceil(std::abs(distance) / (bound * dt_) - 1e-9));
    Eigen::VectorXd action = Eigen::VectorXd::Zero(track_.actionDim);
    action[0] = distance / (n * dt_);
    for (int j = 0; j < n; ++j) step(action, true);
  }

  // A car turns on the spot by shuffling: pairs of one step forwards and one backwards at the
  // same speed (the slower of its two speed limits), steering opposite ways, so that both turn it
  // the same way while the position comes back to within about one step (speed x dt) of where it
  // started. Each step turns by the same angle, at most what full steering gives.
  void carTurn(double angle) {
    if (std::abs(angle) < 1e-12) return;
    const double speed = carShuffleSpeed(type_);
    const double perStep = speed * std::tan(type_.actionUpper[1]) / type_.wheelbase * dt_;
    const int pairs = static_cast<int>(std::ceil(std::abs(angle) / (2.0 * perStep) - 1e-9));
    const double delta = angle / (2.0 * pairs);
    const double steering = std::atan(std::abs(delta) * type_.wheelbase / (speed * dt_));
    const double sign = delta < 0.0 ? -1.0 : 1.0;
    Eigen::VectorXd forward = Eigen::VectorXd::Zero(track_.actionDim);
    forward[0] = speed;
    forward[1] = sign * steering;
    Eigen::VectorXd backward = Eigen::VectorXd::Zero(track_.actionDim);
    backward[0] = -speed;
    backward[1] = -sign * steering;
    // Alternating the order of the pairs (forwards first, then backwards first) cancels the
    // first-order drift of one pair by the next.
    for (int j = 0; j < pairs; ++j) {
      step(j % 2 == 0 ? forward : backward, true);
      step(j % 2 == 0 ? backward : forward, true);
    }
  }

  // Where `to` lies from the current state: its distance, and the turn that faces it (forward)
  // or puts it straight behind (backward), each in [-pi, pi].
  struct Approach {
    double length = 0.0;
    double forward = 0.0;
    double backward = 0.0;
  };
  Approach approach(const Eigen::Vector2d& to) const {
    const Eigen::Vector2d d = to - Eigen::Vector2d(state().head<2>());
    const double yaw = state()[type_.yawIndex];
    const double heading = std::atan2(d.y(), d.x());
    return {d.norm(), wrapAngle(heading - yaw), wrapAngle(heading + kPi - yaw)};
  }

  // A car's segment: shuffle round to face the target (or away from it, driving backwards, when
  // that is faster), shuffle again by the small heading error the first shuffle's drift made,
  // then drive straight by the target's distance along the heading. The drift shrinks with every
  // pass; what is left after the last (far below a millimetre) is the miss at the vertex.
  void carSegment(const Eigen::Vector2d& to) {
    const double forwardSpeed = type_.actionUpper[0];
    const double reverseSpeed = -type_.actionLower[0];
    const double turnRate = carShuffleSpeed(type_) * std::tan(type_.actionUpper[1]) / type_.wheelbase;
    bool reverse = false;
    for (int pass = 0; pass < 4; ++pass) {
      const Approach a = approach(to);
      if (a.length < 1e-12) return;
      if (pass == 0) {
        const double forwardTime = std::abs(a.forward) / turnRate + a.length / forwardSpeed;
        reverse = std::abs(a.backward) / turnRate + a.length / reverseSpeed < forwardTime;
      }
      const double needed = reverse ? a.backward : a.forward;
      if (std::abs(needed) * a.length < 1e-9) break;
      carTurn(needed);
    }
    const double yaw = state()[type_.yawIndex];
    carDrive((to - Eigen::Vector2d(state().head<2>())).dot(Eigen::Vector2d(std::cos(yaw), std::sin(yaw))));
  }

  // Single integrator: straight at the largest speed along the segment within the per-axis bounds.
  void singleIntegratorSegment(const Eigen::Vector2d& to) {
    const Eigen::Vector2d d = to - Eigen::Vector2d(state().head<2>());
    const double length = d.norm();
    if (length < 1e-12) return;
    double speed = std::numeric_limits<double>::infinity();
    for (int c = 0; c < 2; ++c) {
      if (std::abs(d[c]) > 1e-12 * length) {
        speed = std::min(speed,
                         symmetricBound(type_.actionLower, type_.actionUpper, static_cast<std::size_t>(c)) *
                             length / std::abs(d[c]));
      }
    }
    const int n = static_cast<int>(std::ceil(length / (speed * dt_) - 1e-9));
    const Eigen::VectorXd action = d / (n * dt_);
    for (int j = 0; j < n; ++j) step(action, true);
  }

  void unicycleSegment(const Eigen::Vector2d& to) {
    const Approach a = approach(to);
    if (a.length < 1e-12) return;
    if (std::abs(a.backward) < std::abs(a.forward)) {
      turn(a.backward);
      drive(-a.length);
    } else {
      turn(a.forward);
      drive(a.length);
    }
  }

  void integratorSegment(const Eigen::Vector2d& to) {
    const Eigen::Vector2d d = to - Eigen::Vector2d(state().head<2>());
    const double length = d.norm();
    if (length < 1e-12) return;
    const Eigen::Vector2d u = d / length;
    // Per-axis bounds on velocity and acceleration limit the speed along u.
    double vmax = std::numeric_limits<double>::infinity();
    double amax = std::numeric_limits<double>::infinity();
    for (int c = 0; c < 2; ++c) {
      if (std::abs(u[c]) < 1e-12) continue;
      vmax = std::min(vmax, symmetricBound(type_.stateLower, type_.stateUpper, 2 + c) / std::abs(u[c]));
      amax = std::min(amax, symmetricBound(type_.actionLower, type_.actionUpper, c) / std::abs(u[c]));
    }
    secondOrderMove(length, vmax, amax, Eigen::VectorXd(u));
  }

  PrimitiveTrack take() { return std::move(track_); }

 private:
  const RobotType& type_;
  double dt_;
  PrimitiveTrack track_;
};

}  // namespace

std::vector<Eigen::Vector2d> PrimitiveTrack::positions() const {
  std::vector<Eigen::Vector2d> out;
  out.reserve(states.size());
  for (const Eigen::VectorXd& s : states) out.emplace_back(s.head<2>());
  return out;
}

bool hasPrimitives(const RobotType& type) {
  if (!type.hasDynamics()) return false;
  switch (type.dynamics) {
    case Dynamics::UnicycleFirstOrder:
    case Dynamics::UnicycleSecondOrder:
    case Dynamics::DoubleIntegrator:
    case Dynamics::SingleIntegrator:
      return true;
    case Dynamics::Car:
      // Turning on the spot needs both directions.
      return carShuffleSpeed(type) > 0.0 && type.actionUpper[1] > 0.0 && type.wheelbase > 0.0;
    case Dynamics::CarWithTrailer:  // shuffling would jack-knife the trailer
    case Dynamics::None:
      return false;
  }
  return false;
}

RestToRestProfile restToRest(double distance, double vmax, double amax, double dt) {
  RestToRestProfile best;
  if (!(distance > 1e-12)) return best;
  if (!(vmax > 0.0) || !(amax > 0.0) || !(dt > 0.0)) {
    throw std::invalid_argument("restToRest: bounds and dt must be positive");
  }
  // Distance of the profile: a dt^2 k (k + m); top speed k a dt. For each k the fewest cruise
  // steps that keep both bounds; the fastest over k (k beyond vmax / (amax dt) + 1 only adds
  // steps, since the top speed can no longer grow).
  const double unit = distance / (dt * dt);
  const int kMax = static_cast<int>(std::ceil(vmax / (amax * dt))) + 2;
  const int kLimit = std::max(1, std::min(kMax, static_cast<int>(std::ceil(std::sqrt(unit / amax))) + 1));
  int bestSteps = std::numeric_limits<int>::max();
  for (int k = 1; k <= kLimit; ++k) {
    const double byAccel = std::ceil(unit / (amax * k) - 1e-9) - k;
    const double bySpeed = std::ceil(distance / (vmax * dt) - 1e-9) - k;
    const int m = static_cast<int>(std::max({0.0, byAccel, bySpeed}));
    const int steps = 2 * k + m;
    if (steps < bestSteps) {
      bestSteps = steps;
      best.accelSteps = k;
      best.cruiseSteps = m;
      best.acceleration = unit / (static_cast<double>(k) * (k + m));
    }
  }
  return best;
}

PrimitiveTrack followPolyline(const RobotType& type, const Eigen::VectorXd& start,
                              const std::vector<Eigen::Vector2d>& polyline, const SteeringOptions& options) {
  if (!hasPrimitives(type)) {
    throw std::invalid_argument(fmt::format("robot type '{}' has no motion primitives", type.name));
  }
  if (start.size() != type.stateDim) {
    throw std::invalid_argument(
        fmt::format("start has {} numbers; type '{}' needs {}", start.size(), type.name, type.stateDim));
  }
  if (!atRest(type, start)) {
    for (int c : type.velocityIndices) {
      if (std::abs(start[c]) > kRestTolerance) {
        throw std::invalid_argument(fmt::format("the start is not at rest ({} = {})",
                                                type.stateNames[static_cast<std::size_t>(c)], start[c]));
      }
    }
  }
  Builder b(type, start, options.dt);
  for (std::size_t i = 1; i < polyline.size(); ++i) {
    if (type.dynamics == Dynamics::DoubleIntegrator) {
      b.integratorSegment(polyline[i]);
    } else if (type.dynamics == Dynamics::SingleIntegrator) {
      b.singleIntegratorSegment(polyline[i]);
    } else if (type.isCar()) {
      b.carSegment(polyline[i]);
    } else {
      b.unicycleSegment(polyline[i]);
    }
  }
  if (options.goalYaw && type.yawIndex >= 0) {
    const double turn = wrapAngle(*options.goalYaw - b.state()[type.yawIndex]);
    if (std::abs(turn) > options.goalYawTolerance) b.turn(turn);
  }
  return b.take();
}

PrimitiveTrack brakeToRest(const RobotType& type, const Eigen::VectorXd& state, double dt) {
  if (!hasPrimitives(type)) {
    throw std::invalid_argument(fmt::format("robot type '{}' has no motion primitives", type.name));
  }
  if (state.size() != type.stateDim) {
    throw std::invalid_argument(
        fmt::format("state has {} numbers; type '{}' needs {}", state.size(), type.name, type.stateDim));
  }
  Builder b(type, state, dt);
  const int actionDim = static_cast<int>(type.actionLower.size());
  const double count = brakingStepCount(type, state, dt);
  if (!(count <= static_cast<double>(std::numeric_limits<int>::max()))) {
    throw std::invalid_argument(fmt::format(
        "braking to rest would take {:.4g} steps at type '{}''s action bounds", count, type.name));
  }
  const auto steps = static_cast<int>(count);
  if (steps == 0) return b.take();
  Eigen::VectorXd action = Eigen::VectorXd::Zero(actionDim);
  for (std::size_t i = 0; i < type.velocityIndices.size() && static_cast<int>(i) < actionDim; ++i) {
    action[static_cast<Eigen::Index>(i)] = -state[type.velocityIndices[i]] / (steps * dt);
  }
  for (int j = 0; j < steps; ++j) b.step(action, j + 1 == steps);
  PrimitiveTrack track = b.take();
  track.restable.front() = 0;  // moving: it cannot wait there
  return track;
}

double brakingStepCount(const RobotType& type, const Eigen::VectorXd& state, double dt) {
  double steps = 0.0;
  for (std::size_t i = 0; i < type.velocityIndices.size() && i < type.actionLower.size(); ++i) {
    const double speed = std::abs(state[type.velocityIndices[i]]);
    const double bound = symmetricBound(type.actionLower, type.actionUpper, i);
    if (speed <= kRestTolerance) continue;
    steps = std::max(steps, bound > 0.0 ? std::ceil(speed / (bound * dt) - 1e-9)
                                        : std::numeric_limits<double>::infinity());
  }
  return steps;
}

PrimitiveTrack continueAlong(const RobotType& type, const Eigen::VectorXd& state,
                             const std::vector<Eigen::Vector2d>& polyline, const SteeringOptions& options) {
  PrimitiveTrack track = brakeToRest(type, state, options.dt);
  PrimitiveTrack rest = followPolyline(type, track.states.back(), polyline, options);
  track.states.insert(track.states.end(), std::make_move_iterator(rest.states.begin() + 1),
                      std::make_move_iterator(rest.states.end()));
  track.actions.insert(track.actions.end(), std::make_move_iterator(rest.actions.begin()),
                       std::make_move_iterator(rest.actions.end()));
  track.restable.insert(track.restable.end(), rest.restable.begin() + 1, rest.restable.end());
  track.reversible = rest.reversible && track.actions.size() == rest.actions.size();
  return track;
}

Trajectory realize(const PrimitiveTrack& track, const std::vector<std::size_t>& schedule) {
  if (schedule.empty() || schedule.front() != 0) {
    throw std::invalid_argument("realize: the schedule must start at the track's first state");
  }
  Trajectory t;
  t.states.reserve(schedule.size());
  t.actions.reserve(schedule.size() - 1);
  t.states.push_back(track.states.at(schedule.front()));
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(track.actionDim);
  for (std::size_t k = 1; k < schedule.size(); ++k) {
    const std::size_t from = schedule[k - 1];
    const std::size_t to = schedule[k];
    if (to == from + 1) {
      t.actions.push_back(track.actions.at(from));
    } else if (to == from) {
      if (track.restable.at(from) == 0) {
        throw std::invalid_argument(fmt::format("realize: state {} is not a rest state", from));
      }
      t.actions.push_back(zero);
    } else if (track.reversible && from > 0 && to + 1 == from) {
      t.actions.push_back(-track.actions.at(to));
    } else {
      throw std::invalid_argument(fmt::format("realize: step {} goes from state {} to {}", k, from, to));
    }
    t.states.push_back(track.states.at(to));
  }
  return t;
}

}  // namespace cipher::kino

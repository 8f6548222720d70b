#include "cipher/validate/validate.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <utility>

#include "cipher/geometry/geometry.hpp"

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
  }
  return "unknown";
}

namespace {

constexpr double kTwoPi = 6.283185307179586476925286766559;

/// |a - b| for angles, modulo 2 pi (in [0, pi]).
double angleDistance(double a, double b) {
  return std::abs(std::remainder(a - b, kTwoPi));
}

std::string point(const Eigen::Vector2d& p) {
  return fmt::format("({:.2f}, {:.2f})", p.x(), p.y());
}

std::string seconds(double t) {
  return fmt::format("t={:.3f} s", t);
}

bool allFinite(const Eigen::VectorXd& v) {
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v[i])) return false;
  }
  return true;
}

/// Name of state component `index` of `type`, for messages.
std::string componentName(const RobotType& type, Eigen::Index index) {
  const auto i = static_cast<std::size_t>(index);
  if (i < type.stateNames.size()) return type.stateNames[i];
  return fmt::format("component {}", index);
}

/// Axis-aligned bounds of a set of points.
struct Bounds {
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector2d hi = Eigen::Vector2d::Constant(-std::numeric_limits<double>::infinity());

  void extend(const Eigen::Vector2d& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  void extend(const Bounds& other) {
    lo = lo.cwiseMin(other.lo);
    hi = hi.cwiseMax(other.hi);
  }
  /// Smallest distance between a point of this box and a point of `other`.
  double gap(const Bounds& other) const {
    const double dx = std::max({0.0, other.lo.x() - hi.x(), lo.x() - other.hi.x()});
    const double dy = std::max({0.0, other.lo.y() - hi.y(), lo.y() - other.hi.y()});
    return std::hypot(dx, dy);
  }
};

/// A checked robot's positions, in time order, plus bounds for cheap rejection.
struct Track {
  int robot = -1;
  double radius = 0.0;
  std::vector<Eigen::Vector2d> positions;
  std::vector<Bounds> chunks;  ///< bounds of the positions of each chunk of intervals
  Bounds all;

  /// Position at sample k, resting at the last state afterwards.
  const Eigen::Vector2d& at(std::size_t k) const { return positions[std::min(k, positions.size() - 1)]; }
  /// Number of straight intervals before the robot rests.
  std::size_t intervals() const { return positions.size() - 1; }
};

/// Intervals per chunk in the robot-robot sweep: pairs whose chunk bounds are farther apart than
/// the sum of radii skip the whole chunk.
constexpr std::size_t kChunk = 16;

class Validator {
 public:
  Validator(const Problem& problem, const Plan& plan, const ValidationOptions& options)
      : problem_(problem),
        plan_(plan),
        options_(options),
        limit_(std::max<std::size_t>(1, options.maxViolations)) {}

  ValidationReport run() {
    checkPlanHeader();
    if (full() || plan_.result.size() != problem_.robots.size()) return std::move(report_);

    std::vector<Track> tracks;
    for (std::size_t i = 0; i < problem_.robots.size() && !full(); ++i) {
      const int robot = static_cast<int>(i);
      const Robot& spec = problem_.robots[i];
      const Trajectory& trajectory = plan_.result[i];
      if (!checkStructure(robot, spec, trajectory)) continue;
      checkStart(robot, spec, trajectory);
      checkGoal(robot, spec, trajectory);
      if (!dtOk_) continue;
      checkSteps(robot, *spec.type, trajectory);
      checkWorkspace(robot, trajectory);
      checkObstacles(robot, spec.radius(), trajectory);
      if (!trajectory.actions.empty()) checkDynamics(robot, *spec.type, trajectory);
      tracks.push_back(makeTrack(robot, spec.radius(), trajectory));
    }
    if (dtOk_) checkRobotPairs(tracks);
    return std::move(report_);
  }

 private:
  bool full() const { return report_.violations.size() >= limit_; }

  double timeOf(std::size_t k) const { return dtOk_ ? static_cast<double>(k) * plan_.dt : 0.0; }

  void add(ViolationKind kind, int robot, int other, double time, const Eigen::Vector2d& position,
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

  void checkPlanHeader() {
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
  bool checkStructure(int robot, const Robot& spec, const Trajectory& trajectory) {
    const RobotType* type = spec.type;
    if (type == nullptr) {
      add(ViolationKind::UnsupportedType, robot, -1, 0.0, Eigen::Vector2d::Zero(),
          fmt::format("robot {} has no robot type; the validator cannot check it", robot));
      return false;
    }
    if (!type->geometricSupported || type->footprint.shape != FootprintShape::Disk || type->stateDim < 2) {
      add(ViolationKind::UnsupportedType, robot, -1, 0.0, Eigen::Vector2d::Zero(),
          fmt::format("robot {} has type '{}', which the validator cannot check yet", robot, type->name));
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

  void checkStart(int robot, const Robot& spec, const Trajectory& trajectory) {
    const RobotType& type = *spec.type;
    const Eigen::VectorXd& first = trajectory.states.front();
    const Eigen::Index n = std::min(first.size(), spec.start.size());
    for (Eigen::Index c = 0; c < n; ++c) {
      const double diff =
          c == type.yawIndex ? angleDistance(first[c], spec.start[c]) : std::abs(first[c] - spec.start[c]);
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

  void checkGoal(int robot, const Robot& spec, const Trajectory& trajectory) {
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

  void checkSteps(int robot, const RobotType& type, const Trajectory& trajectory) {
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

  bool insideWorkspace(const Eigen::Vector2d& p) const {
    const Workspace& ws = problem_.workspace;
    const double e = options_.epsilon;
    return p.x() >= ws.min.x() - e && p.x() <= ws.max.x() + e && p.y() >= ws.min.y() - e &&
           p.y() <= ws.max.y() + e;
  }

  /// A straight segment stays inside the (convex) workspace iff its endpoints do, so only states
  /// are tested; the reported time is the instant the centre crosses the boundary.
  void checkWorkspace(int robot, const Trajectory& trajectory) {
    const Workspace& ws = problem_.workspace;
    const double e = options_.epsilon;
    const auto& states = trajectory.states;
    bool previousInside = true;
    for (std::size_t k = 0; k < states.size() && !full(); ++k) {
      const Eigen::Vector2d b = states[k].head<2>();
      const bool inside = insideWorkspace(b);
      if (!inside && previousInside) {
        double s = 0.0;
        Eigen::Vector2d where = b;
        if (k > 0) {
          const Eigen::Vector2d a = states[k - 1].head<2>();
          s = 1.0;
          for (int axis = 0; axis < 2; ++axis) {
            const double lo = ws.min[axis] - e;
            const double hi = ws.max[axis] + e;
            if (b[axis] < lo) s = std::min(s, (lo - a[axis]) / (b[axis] - a[axis]));
            if (b[axis] > hi) s = std::min(s, (hi - a[axis]) / (b[axis] - a[axis]));
          }
          s = std::clamp(s, 0.0, 1.0);
          where = a + s * (b - a);
        }
        const double t = k > 0 ? (static_cast<double>(k - 1) + s) * plan_.dt : 0.0;
        add(ViolationKind::OutOfWorkspace, robot, -1, t, where,
            fmt::format("robot {} leaves the workspace [{}, {}] x [{}, {}] at {}, position {}", robot,
                        ws.min.x(), ws.max.x(), ws.min.y(), ws.max.y(), seconds(t), point(where)));
      }
      previousInside = inside;
    }
  }

  /// s in [0, 1] where a point moving from a to b is closest to the box (the distance is convex
  /// in s). Only a fallback for floating-point ties in the exact first-contact computation.
  static double closestOnSegment(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Box& box) {
    double lo = 0.0;
    double hi = 1.0;
    for (int iteration = 0; iteration < 100; ++iteration) {
      const double m1 = lo + (hi - lo) / 3.0;
      const double m2 = hi - (hi - lo) / 3.0;
      if (geometry::pointBoxDistance(a + m1 * (b - a), box) <=
          geometry::pointBoxDistance(a + m2 * (b - a), box)) {
        hi = m2;
      } else {
        lo = m1;
      }
    }
    return 0.5 * (lo + hi);
  }

  void reportObstacle(int robot, std::size_t obstacle, double t, const Eigen::Vector2d& where) {
    add(ViolationKind::ObstacleCollision, robot, -1, t, where,
        fmt::format("robot {} touches obstacle {} at {}, position {}", robot, obstacle, seconds(t),
                    point(where)));
  }

  /// One violation per contact episode with each obstacle, at its first instant.
  void checkObstacles(int robot, double radius, const Trajectory& trajectory) {
    const auto& obstacles = problem_.workspace.obstacles;
    if (obstacles.empty()) return;
    const double threshold = radius - options_.epsilon;
    const auto& states = trajectory.states;
    if (states.size() == 1) {
      const Eigen::Vector2d p = states[0].head<2>();
      for (std::size_t o = 0; o < obstacles.size(); ++o) {
        if (geometry::pointBoxDistance(p, obstacles[o]) < threshold) reportObstacle(robot, o, 0.0, p);
      }
      return;
    }
    std::vector<char> inContact(obstacles.size(), 0);  // contact at the end of the previous step
    for (std::size_t k = 0; k + 1 < states.size() && !full(); ++k) {
      const Eigen::Vector2d a = states[k].head<2>();
      const Eigen::Vector2d b = states[k + 1].head<2>();
      const Eigen::Vector2d sweptLo = a.cwiseMin(b).array() - radius;
      const Eigen::Vector2d sweptHi = a.cwiseMax(b).array() + radius;
      for (std::size_t o = 0; o < obstacles.size(); ++o) {
        const Box& box = obstacles[o];
        const Eigen::Vector2d lo = box.lower();
        const Eigen::Vector2d hi = box.upper();
        if (lo.x() > sweptHi.x() || hi.x() < sweptLo.x() || lo.y() > sweptHi.y() || hi.y() < sweptLo.y()) {
          inContact[o] = 0;
          continue;
        }
        if (!(geometry::segmentBoxDistance(a, b, box) < threshold)) {
          inContact[o] = 0;
          continue;
        }
        if (inContact[o] == 0) {
          const double s =
              geometry::firstContactSegmentBox(a, b, box, threshold).value_or(closestOnSegment(a, b, box));
          reportObstacle(robot, o, (static_cast<double>(k) + s) * plan_.dt, a + s * (b - a));
        }
        inContact[o] = geometry::pointBoxDistance(b, box) < threshold ? 1 : 0;
      }
    }
  }

  void checkDynamics(int robot, const RobotType& type, const Trajectory& trajectory) {
    const auto& states = trajectory.states;
    const auto& actions = trajectory.actions;
    if (actions.size() + 1 != states.size()) {
      add(ViolationKind::WrongActionCount, robot, -1, 0.0, states.front().head<2>(),
          fmt::format("robot {} has {} actions for {} states (needs {})", robot, actions.size(),
                      states.size(), states.size() - 1));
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
              fmt::format("robot {} action {} at {}, position {} has {} components; type '{}' needs {}",
                          robot, k, seconds(t), point(where), action.size(), type.name,
                          type.actionLower.size()));
        } else {
          for (Eigen::Index c = 0; c < action.size(); ++c) {
            const auto ci = static_cast<std::size_t>(c);
            const double lo = type.actionLower[ci];
            const double hi = type.actionUpper[ci];
            if (action[c] < lo - options_.epsilon || action[c] > hi + options_.epsilon) {
              add(ViolationKind::ActionOutOfBounds, robot, -1, t, where,
                  fmt::format(
                      "robot {} action {} at {}, position {}: component {} = {:.6g} is outside [{}, {}]",
                      robot, k, seconds(t), point(where), c, action[c], lo, hi));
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
            c == type.yawIndex ? angleDistance(predicted[c], next[c]) : std::abs(predicted[c] - next[c]);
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

  static Track makeTrack(int robot, double radius, const Trajectory& trajectory) {
    Track track;
    track.robot = robot;
    track.radius = radius;
    track.positions.reserve(trajectory.states.size());
    for (const Eigen::VectorXd& state : trajectory.states) track.positions.emplace_back(state.head<2>());
    return track;
  }

  /// Bounds per chunk of kChunk intervals over the common horizon, positions resting at the end.
  static void buildChunks(Track& track, std::size_t horizon) {
    const std::size_t chunkCount = (horizon + kChunk - 1) / kChunk;
    track.chunks.assign(chunkCount, Bounds{});
    for (std::size_t c = 0; c < chunkCount; ++c) {
      const std::size_t first = c * kChunk;
      const std::size_t last = std::min(first + kChunk, horizon);  // position index, inclusive
      const std::size_t moving = std::min(last, track.intervals());
      Bounds& bounds = track.chunks[c];
      if (first >= track.intervals()) {
        bounds.extend(track.positions.back());
      } else {
        for (std::size_t k = first; k <= moving; ++k) bounds.extend(track.positions[k]);
      }
      track.all.extend(bounds);
    }
    if (chunkCount == 0) track.all.extend(track.positions.back());
  }

  void reportRobots(const Track& a, const Track& b, double t, const Eigen::Vector2d& pa,
                    const Eigen::Vector2d& pb) {
    add(ViolationKind::RobotCollision, a.robot, b.robot, t, pa,
        fmt::format("robot {} touches robot {} at {}, position {}; robot {} at {}", a.robot, b.robot,
                    seconds(t), point(pa), b.robot, point(pb)));
  }

  /// Every pair, every interval, exact closest approach; one violation per contact episode.
  void checkRobotPairs(std::vector<Track>& tracks) {
    if (tracks.size() < 2 || full()) return;
    std::size_t horizon = 0;
    for (const Track& track : tracks) horizon = std::max(horizon, track.intervals());
    for (Track& track : tracks) buildChunks(track, horizon);

    for (std::size_t i = 0; i < tracks.size(); ++i) {
      for (std::size_t j = i + 1; j < tracks.size(); ++j) {
        if (full()) return;
        checkPair(tracks[i], tracks[j]);
      }
    }
  }

  void checkPair(const Track& a, const Track& b) {
    const double threshold = a.radius + b.radius - options_.epsilon;
    if (threshold <= 0.0 || a.all.gap(b.all) >= threshold) return;
    const std::size_t intervals = std::max(a.intervals(), b.intervals());
    if (intervals == 0) {
      if ((a.at(0) - b.at(0)).norm() < threshold) reportRobots(a, b, 0.0, a.at(0), b.at(0));
      return;
    }
    bool inContact = false;  // contact at the end of the previous interval
    for (std::size_t c = 0; c * kChunk < intervals; ++c) {
      if (a.chunks[c].gap(b.chunks[c]) >= threshold) {
        inContact = false;
        continue;
      }
      const std::size_t end = std::min((c + 1) * kChunk, intervals);
      for (std::size_t k = c * kChunk; k < end; ++k) {
        const Eigen::Vector2d& a0 = a.at(k);
        const Eigen::Vector2d& a1 = a.at(k + 1);
        const Eigen::Vector2d& b0 = b.at(k);
        const Eigen::Vector2d& b1 = b.at(k + 1);
        const geometry::ClosestApproach approach = geometry::closestApproach(a0, a1, b0, b1);
        if (!(approach.distance < threshold)) {
          inContact = false;
          continue;
        }
        if (!inContact) {
          const double s = geometry::firstContactMovingPoints(a0, a1, b0, b1, threshold).value_or(approach.s);
          reportRobots(a, b, (static_cast<double>(k) + s) * plan_.dt, a0 + s * (a1 - a0), b0 + s * (b1 - b0));
          if (full()) return;
        }
        inContact = (a1 - b1).norm() < threshold;
      }
    }
  }

  const Problem& problem_;
  const Plan& plan_;
  const ValidationOptions& options_;
  std::size_t limit_;
  bool dtOk_ = false;
  ValidationReport report_;
};

}  // namespace

ValidationReport validatePlan(const Problem& problem, const Plan& plan, const ValidationOptions& options) {
  return Validator(problem, plan, options).run();
}

}  // namespace cipher

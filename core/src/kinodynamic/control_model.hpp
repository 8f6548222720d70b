#pragma once

// Internal to core/src/kinodynamic: the robots of one control-planning problem as the OMPL
// control planners see them (control_planner.cpp): their place in the compound state space,
// the moving obstacles, and the exact tests and finishing manoeuvre on their states.

#include <ompl/base/State.h>
#include <ompl/base/StateSpace.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <vector>

#include "cipher/geometry/geometry.hpp"
#include "cipher/geometry/obstacle_index.hpp"
#include "cipher/kinodynamic/control_planner.hpp"
#include "cipher/kinodynamic/steering.hpp"
#include "kino_util.hpp"

namespace cipher::kino::detail {

namespace ob = ompl::base;

using Actions = std::vector<Eigen::VectorXd>;

// One robot in the compound state space: [position R^2][yaw SO2]?[other components R^k]? per
// robot, then one time component shared by all.
struct RobotModel {
  const Robot* robot = nullptr;
  const RobotType* type = nullptr;
  double radius = 0.0;
  unsigned posSub = 0;
  int yawSub = -1;
  int extraSub = -1;
  std::vector<int> extra;  ///< state components stored in the extra subspace, in order
  std::vector<double> extraLo, extraHi;
  std::vector<char> extraAngle;  ///< an angle (a trailer's yaw): kept wrapped into [-pi, pi]
  int trailerYaw = -1;           ///< state index of the trailer's yaw, -1 without a trailer
  Eigen::Index actionOffset = 0;
  Eigen::Index actionDim = 0;
};

// A moving obstacle: its positions with chunk bounds (motion's PositionTrack, the one the
// space-time searches use) and its radius.
struct OtherTrack {
  PositionTrack track;
  double radius = 0.0;

  const Eigen::Vector2d& at(std::size_t k) const {
    return track.positions[std::min(k, track.positions.size() - 1)];
  }
  const std::vector<Eigen::Vector2d>& positions() const { return track.positions; }
};

inline double boxDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) {
  const double dx = std::max({0.0, lo.x() - p.x(), p.x() - hi.x()});
  const double dy = std::max({0.0, lo.y() - p.y(), p.y() - hi.y()});
  return std::hypot(dx, dy);
}

/// Everything the OMPL callbacks share; immutable once built.
class Model {
 public:
  Model(const Workspace& ws, const std::vector<Robot>& robots, const std::vector<MovingDisk>& others,
        const ControlPlanningOptions& options)
      : ws_(ws), obstacles_(ws), options_(options) {
    unsigned sub = 0;
    Eigen::Index actionOffset = 0;
    for (const Robot& r : robots) {
      RobotModel m;
      m.robot = &r;
      m.type = r.type.get();
      m.radius = r.radius();
      m.posSub = sub++;
      if (r.type->yawIndex >= 0) m.yawSub = static_cast<int>(sub++);
      if (r.type->footprint.trailer) m.trailerYaw = r.type->footprint.trailer->yawIndex;
      for (int c = 2; c < r.type->stateDim; ++c) {
        if (c == r.type->yawIndex) continue;
        const bool angle = c == m.trailerYaw;
        m.extra.push_back(c);
        m.extraAngle.push_back(angle ? 1 : 0);
        m.extraLo.push_back(angle ? -kPi : r.type->stateLower[static_cast<std::size_t>(c)]);
        m.extraHi.push_back(angle ? kPi : r.type->stateUpper[static_cast<std::size_t>(c)]);
      }
      if (!m.extra.empty()) m.extraSub = static_cast<int>(sub++);
      m.actionOffset = actionOffset;
      m.actionDim = static_cast<Eigen::Index>(r.type->actionLower.size());
      actionOffset += m.actionDim;
      robots_.push_back(std::move(m));
    }
    timeSub_ = sub;
    actionDim_ = actionOffset;

    double othersEnd = 0.0;
    for (const MovingDisk& d : others) {
      if (d.trajectory == nullptr || d.trajectory->states.empty()) continue;
      OtherTrack t;
      t.radius = d.radius;
      t.track = PositionTrack(*d.trajectory);  // from step 0 (a given track may start later)
      othersEnd = std::max(othersEnd, static_cast<double>(t.positions().size() - 1) * options.dt);
      others_.push_back(std::move(t));
    }
    double travel = 0.0;
    for (const Robot& r : robots) {
      travel =
          std::max(travel, (r.goalPosition() - r.startPosition()).norm() / std::max(1e-6, r.type->maxSpeed));
    }
    horizon_ = options.horizon > 0.0 ? options.horizon : othersEnd + 3.0 * travel + 60.0;
  }

  const std::vector<RobotModel>& robots() const { return robots_; }
  std::size_t count() const { return robots_.size(); }
  const Workspace& workspace() const { return ws_; }
  const ControlPlanningOptions& options() const { return options_; }
  bool hasOthers() const { return !others_.empty(); }
  unsigned timeSub() const { return timeSub_; }
  Eigen::Index actionDim() const { return actionDim_; }
  double horizon() const { return horizon_; }
  double dt() const { return options_.dt; }
  std::size_t stepOf(double t) const {
    return static_cast<std::size_t>(std::max(0L, std::lround(t / options_.dt)));
  }

  // --- OMPL state <-> Eigen ---------------------------------------------------------------
  static const double* reals(const ob::State* s, unsigned sub) {
    return s->as<ob::CompoundState>()->as<ob::RealVectorStateSpace::StateType>(sub)->values;
  }
  static double* reals(ob::State* s, unsigned sub) {
    return s->as<ob::CompoundState>()->as<ob::RealVectorStateSpace::StateType>(sub)->values;
  }
  double time(const ob::State* s) const { return reals(s, timeSub_)[0]; }
  void setTime(ob::State* s, double t) const { reals(s, timeSub_)[0] = t; }

  void read(const ob::State* s, std::size_t i, Eigen::VectorXd& out) const {
    const RobotModel& m = robots_[i];
    out.resize(m.type->stateDim);
    const double* p = reals(s, m.posSub);
    out[0] = p[0];
    out[1] = p[1];
    if (m.yawSub >= 0) {
      out[m.type->yawIndex] = s->as<ob::CompoundState>()
                                  ->as<ob::SO2StateSpace::StateType>(static_cast<unsigned>(m.yawSub))
                                  ->value;
    }
    if (m.extraSub >= 0) {
      const double* e = reals(s, static_cast<unsigned>(m.extraSub));
      for (std::size_t j = 0; j < m.extra.size(); ++j) out[m.extra[j]] = e[j];
    }
  }
  std::vector<Eigen::VectorXd> readAll(const ob::State* s) const {
    std::vector<Eigen::VectorXd> q(robots_.size());
    for (std::size_t i = 0; i < robots_.size(); ++i) read(s, i, q[i]);
    return q;
  }
  void write(const Eigen::VectorXd& v, std::size_t i, ob::State* s) const {
    const RobotModel& m = robots_[i];
    double* p = reals(s, m.posSub);
    p[0] = v[0];
    p[1] = v[1];
    if (m.yawSub >= 0) {
      s->as<ob::CompoundState>()->as<ob::SO2StateSpace::StateType>(static_cast<unsigned>(m.yawSub))->value =
          wrapAngle(v[m.type->yawIndex]);
    }
    if (m.extraSub >= 0) {
      double* e = reals(s, static_cast<unsigned>(m.extraSub));
      for (std::size_t j = 0; j < m.extra.size(); ++j) {
        e[j] = m.extraAngle[j] != 0 ? wrapAngle(v[m.extra[j]]) : v[m.extra[j]];
      }
    }
  }

  // --- checks -----------------------------------------------------------------------------
  /// State bounds, and for a car with a trailer the hitch angle (no jack-knife).
  bool extrasInBounds(const RobotModel& m, const Eigen::VectorXd& s) const {
    for (std::size_t j = 0; j < m.extra.size(); ++j) {
      if (m.extraAngle[j] != 0) continue;
      const double x = s[m.extra[j]];
      if (!(x >= m.extraLo[j] - 1e-9 && x <= m.extraHi[j] + 1e-9)) return false;
    }
    if (m.trailerYaw >= 0) {
      const double angle = wrapAngle(s[m.type->yawIndex] - s[m.trailerYaw]);
      if (std::abs(angle) > m.type->hitchAngleMax - 1e-9) return false;
    }
    return true;
  }

  /// The robots at step k (not between steps): workspace, boxes, state bounds, moving obstacles
  /// and each other.
  bool stateValid(const std::vector<Eigen::VectorXd>& q, std::size_t k, double clearance) const {
    for (std::size_t i = 0; i < robots_.size(); ++i) {
      const RobotModel& m = robots_[i];
      const Eigen::Vector2d p = q[i].head<2>();
      if (!ws_.contains(p) || !extrasInBounds(m, q[i])) return false;
      const double r = m.radius + clearance;
      if (!obstacles_.diskClear(p, r)) return false;
      for (const OtherTrack& o : others_) {
        if ((p - o.at(k)).norm() < r + o.radius) return false;
      }
      for (std::size_t j = i + 1; j < robots_.size(); ++j) {
        if ((p - q[j].head<2>()).norm() < r + robots_[j].radius) return false;
      }
    }
    return true;
  }

  /// The step from k to k + 1, continuously: each robot moves in a straight line, as do the
  /// moving obstacles (FORMATS.md), so swept disks and closest approaches are exact.
  bool stepValid(const std::vector<Eigen::VectorXd>& from, const std::vector<Eigen::VectorXd>& to,
                 std::size_t k, double clearance) const {
    for (std::size_t i = 0; i < robots_.size(); ++i) {
      const RobotModel& m = robots_[i];
      const Eigen::Vector2d a = from[i].head<2>();
      const Eigen::Vector2d b = to[i].head<2>();
      // The workspace is convex: a segment with both ends inside stays inside.
      if (!ws_.contains(b) || !extrasInBounds(m, to[i])) return false;
      const double r = m.radius + clearance;
      if (!obstacles_.sweptDiskClear(a, b, r)) return false;
      const double move = (b - a).norm();
      for (const OtherTrack& o : others_) {
        const Eigen::Vector2d& q0 = o.at(k);
        const Eigen::Vector2d& q1 = o.at(k + 1);
        const double reach = r + o.radius;
        if ((a - q0).norm() >= reach + move + (q1 - q0).norm()) continue;
        if (geometry::closestApproach(a, b, q0, q1).distance < reach) return false;
      }
      for (std::size_t j = i + 1; j < robots_.size(); ++j) {
        if (geometry::closestApproach(a, b, from[j].head<2>(), to[j].head<2>()).distance <
            r + robots_[j].radius)
          return false;
      }
    }
    return true;
  }

  /// Resting at `q` from step k on, for ever: clear of every moving obstacle's remaining motion
  /// and of its rest, and of each other.
  bool restValid(const std::vector<Eigen::VectorXd>& q, std::size_t k, double clearance) const {
    for (std::size_t i = 0; i < robots_.size(); ++i) {
      const Eigen::Vector2d p = q[i].head<2>();
      const double r = robots_[i].radius + clearance;
      for (const OtherTrack& o : others_) {
        const double reach = r + o.radius;
        const std::vector<Eigen::Vector2d>& positions = o.positions();
        const std::size_t last = positions.size() - 1;
        if (k >= last) {
          if ((p - positions[last]).norm() < reach) return false;
          continue;
        }
        // A chunk's bounds hold the positions of its states; its last segment ends at most one
        // step (maxStep) beyond them.
        for (std::size_t c = k / PositionTrack::kChunk; c < o.track.chunkLo.size(); ++c) {
          if (boxDistance(p, o.track.chunkLo[c], o.track.chunkHi[c]) >= reach + o.track.maxStep) continue;
          const std::size_t begin = std::max(k, c * PositionTrack::kChunk);
          const std::size_t end = std::min(last, (c + 1) * PositionTrack::kChunk);
          for (std::size_t j = begin; j < end; ++j) {
            if (geometry::pointSegmentDistance(p, positions[j], positions[j + 1]) < reach) return false;
          }
        }
      }
      for (std::size_t j = i + 1; j < robots_.size(); ++j) {
        if ((p - q[j].head<2>()).norm() < r + robots_[j].radius) return false;
      }
    }
    return true;
  }

  bool atGoal(std::size_t i, const Eigen::VectorXd& s) const {
    const RobotModel& m = robots_[i];
    if ((s.head<2>() - m.robot->goalPosition()).norm() > options_.goalTolerance - 1e-9) return false;
    if (!atRest(*m.type, s)) return false;
    return yawOk(m, s, 1.0);
  }

  double goalDistance(const std::vector<Eigen::VectorXd>& q) const {
    double d = 0.0;
    for (std::size_t i = 0; i < robots_.size(); ++i) {
      d = std::max(d, (q[i].head<2>() - robots_[i].robot->goalPosition()).norm());
    }
    return d;
  }

  // --- steering ---------------------------------------------------------------------------
  Eigen::VectorXd holdAction(std::size_t i) const { return Eigen::VectorXd::Zero(robots_[i].actionDim); }

  /// A car without primitives (one with a trailer) drives forwards to its goal by pure pursuit:
  /// at each step it steers onto the circle through its position and the goal, tangent to its
  /// heading, its curvature capped so that a trailer's hitch angle settles at 80 % of its limit
  /// (sin(angle) = hitch / radius), the last step shortened to land on the goal. Nothing is
  /// checked for collisions here; a manoeuvre that jack-knifes or never arrives gives nothing.
  std::optional<Actions> pursue(std::size_t i, Eigen::VectorXd s) const {
    const RobotModel& m = robots_[i];
    const RobotType& t = *m.type;
    const double dt = options_.dt;
    const double speed = t.actionUpper[0];
    if (!(speed > 0.0) || !(t.wheelbase > 0.0)) return std::nullopt;
    double radius = t.wheelbase / std::tan(t.actionUpper[1]);
    if (t.footprint.trailer && t.hitchAngleMax > 0.0) {
      radius = std::max(radius, t.footprint.trailer->hitchLength / std::sin(0.8 * t.hitchAngleMax));
    }
    const Eigen::Vector2d goal = m.robot->goalPosition();
    const double reach = 0.9 * options_.goalTolerance;
    const double distance = (goal - s.head<2>()).norm();
    const auto limit =
        static_cast<std::size_t>(std::ceil((distance + 2.0 * kPi * radius) / (speed * dt))) + 20;
    Actions out;
    for (std::size_t step = 0; step < limit; ++step) {
      const Eigen::Vector2d d = goal - s.head<2>();
      const double length = d.norm();
      if (length <= reach) return out;
      const double alpha = wrapAngle(std::atan2(d.y(), d.x()) - s[t.yawIndex]);
      const double curvature = std::clamp(2.0 * std::sin(alpha) / length, -1.0 / radius, 1.0 / radius);
      Eigen::VectorXd u = Eigen::VectorXd::Zero(m.actionDim);
      u[0] = std::abs(alpha) < 0.5 * kPi ? std::min(speed, length / dt) : speed;
      u[1] = std::atan(curvature * t.wheelbase);
      s = t.propagate(s, u, dt);
      if (!extrasInBounds(m, s)) return std::nullopt;  // jack-knifed
      out.push_back(std::move(u));
    }
    return std::nullopt;
  }

  /// Actions that take robot i from `s` to rest at its goal: brake (types with velocity states),
  /// then, at rest, the type's primitives (kino::followPolyline): if the rest position is not
  /// already within the tolerance, turn towards the goal (in place), drive there and stop; turn
  /// to the goal yaw if one is required and not already within the tolerance. `brakeSteps` of
  /// them brake: after those the robot is at rest and may wait. Nothing is checked for
  /// collisions here.
  std::optional<Actions> steer(std::size_t i, Eigen::VectorXd s, std::size_t& brakeSteps) const {
    const RobotModel& m = robots_[i];
    const RobotType& t = *m.type;
    const double dt = options_.dt;
    brakeSteps = 0;
    if (!hasPrimitives(t)) {
      if (t.velocityIndices.empty() && atGoal(i, s)) return Actions{};
      if (t.isCar()) return pursue(i, std::move(s));
      return std::nullopt;
    }
    // The one braking rule of every planner (kino::brakeToRest): all velocities to zero at
    // once, with one constant deceleration.
    PrimitiveTrack stop = brakeToRest(t, s, dt);
    Actions out = std::move(stop.actions);
    s = stop.states.back();
    brakeSteps = out.size();
    if (!atRest(t, s)) return std::nullopt;
    const Eigen::Vector2d goal = m.robot->goalPosition();
    std::vector<Eigen::Vector2d> polyline{s.head<2>()};
    if ((goal - s.head<2>()).norm() > 0.9 * options_.goalTolerance) polyline.push_back(goal);
    SteeringOptions steering;
    steering.dt = dt;
    if (options_.yawTolerance && t.yawIndex >= 0) {
      steering.goalYaw = m.robot->goal[t.yawIndex];
      steering.goalYawTolerance = 0.9 * *options_.yawTolerance;
    }
    PrimitiveTrack track = followPolyline(t, s, polyline, steering);
    out.insert(out.end(), std::make_move_iterator(track.actions.begin()),
               std::make_move_iterator(track.actions.end()));
    return out;
  }

  /// The joint manoeuvre that brings every robot from `q` (at step k) to rest at its goal, if it
  /// is collision-free, ends within the tolerances, and resting there for ever is collision-free.
  /// Robots whose manoeuvre ends earlier hold still. When only the rest fails (a moving obstacle
  /// passes the goal later), the robots wait, once braked, until they can arrive after it.
  std::optional<std::vector<Actions>> finish(const std::vector<Eigen::VectorXd>& q, std::size_t k,
                                             double clearance) const {
    std::vector<Actions> actions(robots_.size());
    std::vector<std::size_t> brakeSteps(robots_.size(), 0);
    for (std::size_t i = 0; i < robots_.size(); ++i) {
      auto a = steer(i, q[i], brakeSteps[i]);
      if (!a) return std::nullopt;
      actions[i] = std::move(*a);
    }
    std::vector<Eigen::VectorXd> rest;
    if (simulate(q, k, actions, clearance, rest)) return actions;
    if (rest.empty() || others_.empty()) return std::nullopt;
    std::size_t length = 0;
    for (const Actions& a : actions) length = std::max(length, a.size());
    const auto arrival = lastPassage(rest, k + length, clearance);
    if (!arrival || *arrival <= k + length) return std::nullopt;
    const std::size_t delay = *arrival - (k + length);
    for (std::size_t i = 0; i < robots_.size(); ++i) {
      actions[i].insert(actions[i].begin() + static_cast<std::ptrdiff_t>(brakeSteps[i]), delay,
                        holdAction(i));
    }
    if (simulate(q, k, actions, clearance, rest)) return actions;
    return std::nullopt;
  }

 private:
  /// Runs the joint manoeuvre from `q` at step k; true if every step, the final states and the
  /// rest after them are fine. `rest` gets the final states when every step was collision-free
  /// and they are at the goals (empty otherwise).
  bool simulate(const std::vector<Eigen::VectorXd>& q, std::size_t k, const std::vector<Actions>& actions,
                double clearance, std::vector<Eigen::VectorXd>& rest) const {
    rest.clear();
    std::size_t length = 0;
    for (const Actions& a : actions) length = std::max(length, a.size());
    std::vector<Eigen::VectorXd> cur = q;
    std::vector<Eigen::VectorXd> next(q.size());
    for (std::size_t step = 0; step < length; ++step) {
      for (std::size_t i = 0; i < robots_.size(); ++i) {
        const Eigen::VectorXd u = step < actions[i].size() ? actions[i][step] : holdAction(i);
        next[i] = robots_[i].type->propagate(cur[i], u, options_.dt);
      }
      if (!stepValid(cur, next, k + step, clearance)) return false;
      std::swap(cur, next);
    }
    for (std::size_t i = 0; i < robots_.size(); ++i) {
      if (!atGoal(i, cur[i])) return false;
    }
    rest = cur;
    return restValid(cur, k + length, clearance);
  }

  /// The first step from which resting at `rest` is clear of every moving obstacle for ever
  /// (at least `from`), or nothing if one of them rests there itself or the robots touch.
  std::optional<std::size_t> lastPassage(const std::vector<Eigen::VectorXd>& rest, std::size_t from,
                                         double clearance) const {
    std::size_t first = from;
    for (std::size_t i = 0; i < robots_.size(); ++i) {
      const Eigen::Vector2d p = rest[i].head<2>();
      const double r = robots_[i].radius + clearance;
      for (const OtherTrack& o : others_) {
        const double reach = r + o.radius;
        const std::vector<Eigen::Vector2d>& positions = o.positions();
        const std::size_t last = positions.size() - 1;
        if ((p - positions[last]).norm() < reach) return std::nullopt;
        for (std::size_t j = last; j-- > from;) {
          if (geometry::pointSegmentDistance(p, positions[j], positions[j + 1]) < reach) {
            first = std::max(first, j + 1);
            break;
          }
        }
      }
      for (std::size_t j = i + 1; j < robots_.size(); ++j) {
        if ((p - rest[j].head<2>()).norm() < r + robots_[j].radius) return std::nullopt;
      }
    }
    return first;
  }

  bool yawOk(const RobotModel& m, const Eigen::VectorXd& s, double share) const {
    if (!options_.yawTolerance || m.type->yawIndex < 0) return true;
    const double e = wrapAngle(s[m.type->yawIndex] - m.robot->goal[m.type->yawIndex]);
    return std::abs(e) <= share * *options_.yawTolerance;
  }

  const Workspace& ws_;
  geometry::ObstacleIndex obstacles_;
  ControlPlanningOptions options_;
  std::vector<RobotModel> robots_;
  std::vector<OtherTrack> others_;
  unsigned timeSub_ = 0;
  Eigen::Index actionDim_ = 0;
  double horizon_ = 0.0;
};

using ModelPtr = std::shared_ptr<const Model>;

// --- OMPL pieces ------------------------------------------------------------------------------

/// Integrates the type's propagator for one step and checks the step continuously; an invalid
/// step gets a negative time, which the validity checker rejects (OMPL checks states, not steps).

}  // namespace cipher::kino::detail

#include "cipher/kinodynamic/control_planner.hpp"

#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ProjectionEvaluator.h>
#include <ompl/base/StateSampler.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>
#include <ompl/control/PathControl.h>
#include <ompl/control/SimpleDirectedControlSampler.h>
#include <ompl/control/SpaceInformation.h>
#include <ompl/control/StatePropagator.h>
#include <ompl/control/planners/kpiece/KPIECE1.h>
#include <ompl/control/planners/rrt/RRT.h>
#include <ompl/control/planners/sst/SST.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>

#include "cipher/geometry/geometry.hpp"
#include "cipher/geometry/obstacle_index.hpp"
#include "cipher/kinodynamic/steering.hpp"
#include "cipher/ompl/ompl_support.hpp"
#include "cipher/planning/seeds.hpp"
#include "kino_util.hpp"

namespace ob = ompl::base;
namespace oc = ompl::control;

namespace cipher::kino {

const char* toString(ControlPlannerKind kind) {
  switch (kind) {
    case ControlPlannerKind::Sst:
      return "sst";
    case ControlPlannerKind::Rrt:
      return "rrt";
    case ControlPlannerKind::Kpiece1:
      return "kpiece";
  }
  return "sst";
}

std::optional<ControlPlannerKind> parseControlPlanner(std::string_view name) {
  for (ControlPlannerKind k :
       {ControlPlannerKind::Sst, ControlPlannerKind::Rrt, ControlPlannerKind::Kpiece1}) {
    if (name == toString(k)) return k;
  }
  return std::nullopt;
}

std::vector<std::string> controlPlannerNames() {
  return {"sst", "rrt", "kpiece"};
}

namespace {

using detail::kPi;
using detail::wrapAngle;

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

double boxDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) {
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
class KinoPropagator : public oc::StatePropagator {
 public:
  KinoPropagator(oc::SpaceInformation* si, ModelPtr model)
      : oc::StatePropagator(si), model_(std::move(model)) {}

  void propagate(const ob::State* state, const oc::Control* control, double duration,
                 ob::State* result) const override {
    const double* u = control->as<oc::RealVectorControlSpace::ControlType>()->values;
    const double t = model_->time(state);
    std::vector<Eigen::VectorXd> from = model_->readAll(state);
    std::vector<Eigen::VectorXd> to(from.size());
    for (std::size_t i = 0; i < from.size(); ++i) {
      const RobotModel& m = model_->robots()[i];
      const Eigen::Map<const Eigen::VectorXd> action(u + m.actionOffset, m.actionDim);
      to[i] = m.type->propagate(from[i], action, duration);
    }
    ++steps_;
    // `result` may be `state`: everything is read before it is written.
    for (std::size_t i = 0; i < to.size(); ++i) model_->write(to[i], i, result);
    const bool ok = t >= 0.0 && model_->stepValid(from, to, model_->stepOf(t), model_->options().clearance);
    model_->setTime(result, ok ? t + duration : -1.0);
  }

  bool canPropagateBackward() const override { return false; }

  /// Steps propagated so far (a measure of the search's work).
  std::size_t steps() const { return steps_; }

 private:
  ModelPtr model_;
  mutable std::size_t steps_ = 0;
};

class KinoValidityChecker : public ob::StateValidityChecker {
 public:
  KinoValidityChecker(const ob::SpaceInformationPtr& si, ModelPtr model)
      : ob::StateValidityChecker(si), model_(std::move(model)) {}
  // The propagator has checked the step that led here; states are only ever reached by steps.
  bool isValid(const ob::State* state) const override {
    const double t = model_->time(state);
    return t >= 0.0 && t <= model_->horizon() + 1e-9;
  }

 private:
  ModelPtr model_;
};

/// Uniform states (positions optionally from the region sampler), with a time between the
/// earliest arrival at top speed and a bounded lateness.
class KinoStateSampler : public ob::StateSampler {
 public:
  KinoStateSampler(const ob::StateSpace* space, ModelPtr model, std::uint_fast32_t seed)
      : ob::StateSampler(space), model_(std::move(model)) {
    rng_.setLocalSeed(seed);
  }

  void sampleUniform(ob::State* state) override {
    const Workspace& ws = model_->workspace();
    const ControlPlanningOptions& o = model_->options();
    double earliest = 0.0;
    for (std::size_t i = 0; i < model_->count(); ++i) {
      const RobotModel& m = model_->robots()[i];
      Eigen::VectorXd s = Eigen::VectorXd::Zero(m.type->stateDim);
      if (i == 0 && o.positionSampler && rng_.uniform01() < o.biasShare) {
        s.head<2>() = o.positionSampler([this] { return rng_.uniform01(); });
      } else {
        s[0] = rng_.uniformReal(ws.min.x(), ws.max.x());
        s[1] = rng_.uniformReal(ws.min.y(), ws.max.y());
      }
      if (m.type->yawIndex >= 0) s[m.type->yawIndex] = rng_.uniformReal(-kPi, kPi);
      for (std::size_t j = 0; j < m.extra.size(); ++j)
        s[m.extra[j]] = rng_.uniformReal(m.extraLo[j], m.extraHi[j]);
      model_->write(s, i, state);
      earliest = std::max(earliest,
                          (s.head<2>() - m.robot->startPosition()).norm() / std::max(1e-6, m.type->maxSpeed));
    }
    model_->setTime(state, sampleTime(earliest));
  }

  void sampleUniformNear(ob::State* state, const ob::State* near, double distance) override {
    space_->copyState(state, near);
    for (std::size_t i = 0; i < model_->count(); ++i) {
      Eigen::VectorXd s;
      model_->read(near, i, s);
      s[0] += rng_.uniformReal(-distance, distance);
      s[1] += rng_.uniformReal(-distance, distance);
      model_->write(s, i, state);
    }
  }

  void sampleGaussian(ob::State* state, const ob::State* mean, double stdDev) override {
    sampleUniformNear(state, mean, stdDev);
  }

  double sampleTime(double earliest) {
    const double horizon = model_->horizon();
    if (earliest >= horizon) return horizon;
    return rng_.uniformReal(earliest, std::min(horizon, 2.0 * earliest + 30.0));
  }

 private:
  ModelPtr model_;
};

class SeededControlSampler : public oc::RealVectorControlUniformSampler {
 public:
  SeededControlSampler(const oc::ControlSpace* space, std::uint_fast32_t seed)
      : oc::RealVectorControlUniformSampler(space) {
    rng_.setLocalSeed(seed);
  }
};

/// Reached when every robot is near its goal and the finishing manoeuvre from there works.
class KinoGoal : public ob::GoalSampleableRegion {
 public:
  KinoGoal(const ob::SpaceInformationPtr& si, ModelPtr model, std::uint_fast32_t seed)
      : ob::GoalSampleableRegion(si), model_(std::move(model)) {
    setThreshold(model_->options().goalTolerance);
    rng_.setLocalSeed(seed);
  }

  double distanceGoal(const ob::State* st) const override {
    return model_->goalDistance(model_->readAll(st));
  }

  bool isSatisfied(const ob::State* st) const override { return isSatisfied(st, nullptr); }

  bool isSatisfied(const ob::State* st, double* distance) const override {
    const std::vector<Eigen::VectorXd> q = model_->readAll(st);
    const double d = model_->goalDistance(q);
    if (distance != nullptr) *distance = d;
    if (d > model_->options().connectRadius) return false;
    const double t = model_->time(st);
    if (t < 0.0) return false;
    return model_->finish(q, model_->stepOf(t), model_->options().clearance).has_value();
  }

  void sampleGoal(ob::State* st) const override {
    double earliest = 0.0;
    for (std::size_t i = 0; i < model_->count(); ++i) {
      const RobotModel& m = model_->robots()[i];
      Eigen::VectorXd s = Eigen::VectorXd::Zero(m.type->stateDim);
      s.head<2>() = m.robot->goalPosition();
      if (m.type->yawIndex >= 0) {
        s[m.type->yawIndex] =
            model_->options().yawTolerance ? m.robot->goal[m.type->yawIndex] : rng_.uniformReal(-kPi, kPi);
      }
      model_->write(s, i, st);
      earliest = std::max(earliest,
                          (s.head<2>() - m.robot->startPosition()).norm() / std::max(1e-6, m.type->maxSpeed));
    }
    const double horizon = model_->horizon();
    model_->setTime(st, earliest >= horizon
                            ? horizon
                            : rng_.uniformReal(earliest, std::min(horizon, 2.0 * earliest + 30.0)));
  }

  unsigned int maxSampleCount() const override { return std::numeric_limits<unsigned int>::max(); }

 private:
  ModelPtr model_;
  mutable ompl::RNG rng_;
};

/// Minimum arrival time; any finite cost satisfies it, so SST stops at its first exact solution.
class MinimumTimeObjective : public ob::OptimizationObjective {
 public:
  MinimumTimeObjective(const ob::SpaceInformationPtr& si, ModelPtr model)
      : ob::OptimizationObjective(si), model_(std::move(model)) {
    description_ = "minimum time";
    setCostThreshold(infiniteCost());
  }
  ob::Cost stateCost(const ob::State* /*s*/) const override { return identityCost(); }
  ob::Cost motionCost(const ob::State* s1, const ob::State* s2) const override {
    return ob::Cost(std::abs(model_->time(s2) - model_->time(s1)));
  }

 private:
  ModelPtr model_;
};

/// KPIECE1's projection: the positions of the first (at most two) robots.
class PositionProjection : public ob::ProjectionEvaluator {
 public:
  PositionProjection(const ob::StateSpace* space, ModelPtr model)
      : ob::ProjectionEvaluator(space), model_(std::move(model)) {}
  unsigned int getDimension() const override {
    return static_cast<unsigned int>(2 * std::min<std::size_t>(2, model_->count()));
  }
  void defaultCellSizes() override { cellSizes_.assign(getDimension(), model_->options().kpieceCellSize); }
  void project(const ob::State* state, Eigen::Ref<Eigen::VectorXd> projection) const override {
    for (std::size_t i = 0; i < std::min<std::size_t>(2, model_->count()); ++i) {
      const double* p = Model::reals(state, model_->robots()[i].posSub);
      projection[static_cast<Eigen::Index>(2 * i)] = p[0];
      projection[static_cast<Eigen::Index>(2 * i + 1)] = p[1];
    }
  }

 private:
  ModelPtr model_;
};

class SeededSST : public oc::SST {
 public:
  SeededSST(const oc::SpaceInformationPtr& si, std::uint_fast32_t seed) : oc::SST(si) {
    rng_.setLocalSeed(seed);
  }
  SeededSST(const SeededSST&) = delete;
  SeededSST& operator=(const SeededSST&) = delete;
  // OMPL 1.5.2's SST::freeMemory deletes its witnesses without freeing the state and control
  // each one allocated (LeakSanitizer reports them); free those first.
  ~SeededSST() override {
    if (!witnesses_) return;
    std::vector<Motion*> witnesses;
    witnesses_->list(witnesses);
    for (Motion* w : witnesses) {
      if (w->state_ != nullptr) si_->freeState(w->state_);
      if (w->control_ != nullptr) siC_->freeControl(w->control_);
      w->state_ = nullptr;
      w->control_ = nullptr;
    }
  }
};
class SeededRRT : public oc::RRT {
 public:
  SeededRRT(const oc::SpaceInformationPtr& si, std::uint_fast32_t seed) : oc::RRT(si) {
    rng_.setLocalSeed(seed);
  }
};
class SeededKPIECE1 : public oc::KPIECE1 {
 public:
  SeededKPIECE1(const oc::SpaceInformationPtr& si, std::uint_fast32_t seed) : oc::KPIECE1(si) {
    rng_.setLocalSeed(seed);
  }
};

std::shared_ptr<ob::CompoundStateSpace> makeSpace(const Model& model, double timeWeight) {
  auto space = std::make_shared<ob::CompoundStateSpace>();
  const Workspace& ws = model.workspace();
  for (const RobotModel& m : model.robots()) {
    auto pos = std::make_shared<ob::RealVectorStateSpace>(2);
    ob::RealVectorBounds b(2);
    b.setLow(0, ws.min.x());
    b.setHigh(0, ws.max.x());
    b.setLow(1, ws.min.y());
    b.setHigh(1, ws.max.y());
    pos->setBounds(b);
    space->addSubspace(pos, 1.0);
    if (m.yawSub >= 0) space->addSubspace(std::make_shared<ob::SO2StateSpace>(), 0.5);
    if (m.extraSub >= 0) {
      const auto k = static_cast<unsigned int>(m.extra.size());
      auto extra = std::make_shared<ob::RealVectorStateSpace>(k);
      ob::RealVectorBounds eb(k);
      for (unsigned int j = 0; j < k; ++j) {
        eb.setLow(j, m.extraLo[j]);
        eb.setHigh(j, m.extraHi[j]);
      }
      extra->setBounds(eb);
      space->addSubspace(extra, model.options().velocityWeight);
    }
  }
  auto time = std::make_shared<ob::RealVectorStateSpace>(1);
  ob::RealVectorBounds tb(1);
  tb.setLow(0, 0.0);
  tb.setHigh(0, model.horizon() + 1.0);
  time->setBounds(tb);
  space->addSubspace(time, timeWeight);
  return space;
}

std::string validateInputs(const std::vector<Robot>& robots, const ControlPlanningOptions& o) {
  if (robots.empty()) return "no robots to plan";
  if (!(o.dt > 0.0) || !std::isfinite(o.dt)) return fmt::format("dt must be positive, got {}", o.dt);
  if (o.minSteps < 1 || o.maxSteps < o.minSteps) {
    return fmt::format("control duration [{}, {}] steps is not a valid range", o.minSteps, o.maxSteps);
  }
  for (std::size_t i = 0; i < robots.size(); ++i) {
    const RobotType* t = robots[i].type.get();
    if (t == nullptr) return fmt::format("robot {} has no type", i);
    if (!canPlan(*t))
      return fmt::format("robot {}: type '{}' has no propagator or steering manoeuvre", i, t->name);
    for (int c = 2; c < t->stateDim; ++c) {
      if (c == t->yawIndex || (t->footprint.trailer && c == t->footprint.trailer->yawIndex)) continue;
      const auto k = static_cast<std::size_t>(c);
      if (!std::isfinite(t->stateLower[k]) || !std::isfinite(t->stateUpper[k])) {
        return fmt::format("robot {}: state component '{}' of type '{}' is unbounded", i, t->stateNames[k],
                           t->name);
      }
    }
    if (robots[i].start.size() != t->stateDim || robots[i].goal.size() != t->stateDim) {
      return fmt::format("robot {}: start or goal does not have {} components", i, t->stateDim);
    }
  }
  return {};
}

/// Appends `actions` to trajectory `t`, integrating them from its last state.
void extend(Trajectory& t, const RobotType& type, const Actions& actions, double dt) {
  for (const Eigen::VectorXd& u : actions) {
    t.states.push_back(type.propagate(t.states.back(), u, dt));
    t.actions.push_back(u);
  }
}

/// Re-checks assembled trajectories step by step (robots that have arrived hold still), with a
/// slightly smaller clearance to absorb the rounding between OMPL's states and these.
bool recheck(const Model& model, const std::vector<Trajectory>& trajectories) {
  const double clearance = 0.5 * model.options().clearance;
  std::size_t length = 0;
  for (const Trajectory& t : trajectories) length = std::max(length, t.states.size());
  const auto at = [&](std::size_t k) {
    std::vector<Eigen::VectorXd> q;
    for (const Trajectory& t : trajectories) q.push_back(t.states[std::min(k, t.states.size() - 1)]);
    return q;
  };
  for (std::size_t k = 0; k + 1 < length; ++k) {
    if (!model.stepValid(at(k), at(k + 1), k, clearance)) return false;
  }
  const std::vector<Eigen::VectorXd> rest = at(length - 1);
  for (std::size_t i = 0; i < rest.size(); ++i) {
    if (!model.atGoal(i, rest[i])) return false;
  }
  return model.restValid(rest, length - 1, clearance);
}

}  // namespace

bool canPlan(const RobotType& type) {
  // A first-order type without primitives (a car with a trailer) reaches its goal in the tree
  // itself: it stops at any state, so a tree state within the tolerance is a final state.
  return hasPrimitives(type) || (type.hasDynamics() && type.velocityIndices.empty() && type.stateDim >= 2 &&
                                 !type.actionLower.empty());
}

ControlPlanningResult planControl(const Workspace& workspace, const Robot& robot,
                                  const std::vector<MovingDisk>& others,
                                  const ControlPlanningOptions& options, const StopCondition& stop) {
  return planControlJoint(workspace, std::vector<Robot>{robot}, others, options, stop);
}

ControlPlanningResult planControlJoint(const Workspace& workspace, const std::vector<Robot>& robots,
                                       const std::vector<MovingDisk>& others,
                                       const ControlPlanningOptions& options, const StopCondition& stop) {
  omplx::installLogBridge();
  const auto started = std::chrono::steady_clock::now();
  ControlPlanningResult result;
  if (std::string why = validateInputs(robots, options); !why.empty()) {
    result.message = why;
    return result;
  }
  auto model = std::make_shared<const Model>(workspace, robots, others, options);
  const std::size_t n = robots.size();
  const double dt = options.dt;

  std::vector<Eigen::VectorXd> starts;
  for (const Robot& r : robots) starts.push_back(r.start);
  if (!model->stateValid(starts, 0, options.clearance)) {
    result.message = fmt::format("the start is within the clearance ({} m) of an obstacle or another robot",
                                 options.clearance);
    return result;
  }

  const auto assemble = [&](std::vector<Trajectory> trajectories, std::size_t steps) {
    std::vector<Eigen::VectorXd> last;
    for (const Trajectory& t : trajectories) last.push_back(t.states.back());
    const auto finish = model->finish(last, steps, options.clearance);
    if (!finish) {
      result.message = "the finishing manoeuvre failed on the re-integrated states (rounding)";
      return false;
    }
    for (std::size_t i = 0; i < n; ++i) {
      extend(trajectories[i], *robots[i].type, (*finish)[i], dt);
      // Braking leaves velocities of the order of 1e-17: the rest is exact.
      for (int v : robots[i].type->velocityIndices) {
        if (std::abs(trajectories[i].states.back()[v]) <= kRestTolerance)
          trajectories[i].states.back()[v] = 0.0;
      }
    }
    if (!recheck(*model, trajectories)) {
      spdlog::warn("kino: an assembled trajectory failed its own check; not returned");
      result.message = "internal: the assembled trajectory failed its own check";
      return false;
    }
    result.trajectories = std::move(trajectories);
    result.solved = true;
    return true;
  };

  std::vector<Trajectory> initial(n);
  for (std::size_t i = 0; i < n; ++i) initial[i].states.push_back(robots[i].start);

  // Already close enough to steer straight there and stop?
  if (model->goalDistance(starts) <= options.connectRadius && model->finish(starts, 0, options.clearance)) {
    assemble(initial, 0);
    result.seconds = secondsSince(started);
    return result;
  }

  const double timeWeight = model->hasOthers() ? options.timeWeight : 0.0;
  auto space = makeSpace(*model, timeWeight);
  auto samplerCounter = std::make_shared<std::uint64_t>(0);
  const std::uint64_t seed = options.seed;
  space->setStateSamplerAllocator(
      [model, seed, samplerCounter](const ob::StateSpace* s) -> ob::StateSamplerPtr {
        return std::make_shared<KinoStateSampler>(s, model, deriveSeed32(seed, {100 + (*samplerCounter)++}));
      });
  space->registerDefaultProjection(std::make_shared<PositionProjection>(space.get(), model));

  auto cspace =
      std::make_shared<oc::RealVectorControlSpace>(space, static_cast<unsigned int>(model->actionDim()));
  ob::RealVectorBounds cb(static_cast<unsigned int>(model->actionDim()));
  for (const RobotModel& m : model->robots()) {
    for (Eigen::Index j = 0; j < m.actionDim; ++j) {
      cb.setLow(static_cast<unsigned int>(m.actionOffset + j),
                m.type->actionLower[static_cast<std::size_t>(j)]);
      cb.setHigh(static_cast<unsigned int>(m.actionOffset + j),
                 m.type->actionUpper[static_cast<std::size_t>(j)]);
    }
  }
  cspace->setBounds(cb);
  auto controlCounter = std::make_shared<std::uint64_t>(0);
  cspace->setControlSamplerAllocator(
      [seed, controlCounter](const oc::ControlSpace* c) -> oc::ControlSamplerPtr {
        return std::make_shared<SeededControlSampler>(c, deriveSeed32(seed, {200 + (*controlCounter)++}));
      });

  auto si = std::make_shared<oc::SpaceInformation>(space, cspace);
  auto propagator = std::make_shared<KinoPropagator>(si.get(), model);
  si->setStatePropagator(propagator);
  si->setPropagationStepSize(dt);
  si->setMinMaxControlDuration(static_cast<unsigned int>(options.minSteps),
                               static_cast<unsigned int>(options.maxSteps));
  si->setStateValidityChecker(std::make_shared<KinoValidityChecker>(si, model));
  if (options.planner == ControlPlannerKind::Rrt && options.controlSamples > 1) {
    const auto k = static_cast<unsigned int>(options.controlSamples);
    si->setDirectedControlSamplerAllocator(
        [k](const oc::SpaceInformation* s) -> oc::DirectedControlSamplerPtr {
          return std::make_shared<oc::SimpleDirectedControlSampler>(s, k);
        });
  }
  si->setup();

  ob::ScopedState<> start(space);
  for (std::size_t i = 0; i < n; ++i) model->write(robots[i].start, i, start.get());
  model->setTime(start.get(), 0.0);

  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  pdef->addStartState(start);
  pdef->setGoal(std::make_shared<KinoGoal>(si, model, deriveSeed32(seed, {300})));
  pdef->setOptimizationObjective(std::make_shared<MinimumTimeObjective>(si, model));

  const std::uint_fast32_t plannerSeed = deriveSeed32(seed, {400});
  ob::PlannerPtr planner;
  switch (options.planner) {
    case ControlPlannerKind::Sst: {
      auto sst = std::make_shared<SeededSST>(si, plannerSeed);
      sst->setGoalBias(options.goalBias);
      sst->setSelectionRadius(options.sstSelectionRadius);
      sst->setPruningRadius(options.sstPruningRadius);
      planner = sst;
      break;
    }
    case ControlPlannerKind::Rrt: {
      auto rrt = std::make_shared<SeededRRT>(si, plannerSeed);
      rrt->setGoalBias(options.goalBias);
      planner = rrt;
      break;
    }
    case ControlPlannerKind::Kpiece1: {
      auto kpiece = std::make_shared<SeededKPIECE1>(si, plannerSeed);
      kpiece->setGoalBias(options.goalBias);
      planner = kpiece;
      break;
    }
  }
  planner->setProblemDefinition(pdef);
  planner->setup();
  const ob::PlannerStatus status = planner->solve(omplx::toOmpl(stop));
  result.propagations = propagator->steps();
  result.seconds = secondsSince(started);
  if (status != ob::PlannerStatus::EXACT_SOLUTION || !pdef->hasExactSolution()) {
    result.stopped = stop.shouldStop();
    result.message =
        fmt::format("{} found no exact solution in {:.2f} s ({} propagation steps; {})",
                    toString(options.planner), result.seconds, result.propagations, status.asString());
    return result;
  }

  // Re-integrate the controls with the type's propagator: the trajectory then obeys it exactly.
  const auto* path = pdef->getSolutionPath()->as<oc::PathControl>();
  std::vector<Trajectory> trajectories = initial;
  std::size_t steps = 0;
  for (std::size_t c = 0; c < path->getControlCount(); ++c) {
    const double* u = path->getControl(c)->as<oc::RealVectorControlSpace::ControlType>()->values;
    const long count = std::lround(path->getControlDuration(c) / dt);
    for (std::size_t i = 0; i < n; ++i) {
      const RobotModel& m = model->robots()[i];
      const Eigen::VectorXd action = Eigen::Map<const Eigen::VectorXd>(u + m.actionOffset, m.actionDim);
      extend(trajectories[i], *robots[i].type, Actions(static_cast<std::size_t>(count), action), dt);
    }
    steps += static_cast<std::size_t>(count);
  }
  assemble(std::move(trajectories), steps);
  result.seconds = secondsSince(started);
  spdlog::debug("kino {}: {} robot(s), {} in {:.3f} s, {} propagation steps, {} plan steps",
                toString(options.planner), n, result.solved ? "solved" : result.message, result.seconds,
                result.propagations, steps);
  return result;
}

}  // namespace cipher::kino

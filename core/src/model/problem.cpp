#include "cipher/model/problem.hpp"

#include <fmt/format.h>

#include <cmath>

#include "cipher/geometry/footprint.hpp"

namespace cipher {

bool Workspace::contains(const Eigen::Vector2d& p) const {
  return p.x() >= min.x() && p.x() <= max.x() && p.y() >= min.y() && p.y() <= max.y();
}

namespace {

void requireFinite(const Eigen::VectorXd& v, const std::string& field, int robot) {
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v[i])) {
      throw InputError(InputErrorCode::NonFiniteNumber, field, robot,
                       fmt::format("component {} is not a finite number", i));
    }
  }
}

// Index of the obstacle the footprint overlaps most, or -1. Touching is allowed (the
// validator's rule: a contact is an overlap deeper than 1e-9 m).
int touchedObstacle(const std::vector<geometry::Body>& footprint, const Workspace& ws) {
  const geometry::ObstacleClearance c = geometry::obstacleClearance(footprint, ws);
  return c.distance < -1e-9 ? c.obstacle : -1;
}

// A car's trailer at more than its hitch angle has jack-knifed: no valid plan can start or end
// there.
void requireHitchAngle(const Robot& r, const Eigen::VectorXd& state, const char* field, int idx) {
  const RobotType& t = *r.type;
  if (!t.footprint.trailer || t.hitchAngleMax <= 0.0) return;
  const double angle = std::remainder(state[t.yawIndex] - state[t.footprint.trailer->yawIndex], 2.0 * M_PI);
  if (std::abs(angle) > t.hitchAngleMax + 1e-12) {
    throw InputError(
        InputErrorCode::InvalidValue, field, idx,
        fmt::format("the trailer is jack-knifed: yaw - trailer_yaw = {:.4f} rad exceeds the hitch "
                    "angle limit {:.4f} rad of type '{}'",
                    angle, t.hitchAngleMax, t.name));
  }
}

// Every body's centre stays inside the workspace (docs/FORMATS.md); the main body's is checked
// before, with the same code.
void requireTrailerInside(const std::vector<geometry::Body>& bodies, const Workspace& ws, InputErrorCode code,
                          const char* field, int idx) {
  for (std::size_t b = 1; b < bodies.size(); ++b) {
    if (!ws.contains(bodies[b].centre)) {
      throw InputError(code, field, idx,
                       fmt::format("the trailer's centre ({:.3f}, {:.3f}) is outside the workspace",
                                   bodies[b].centre.x(), bodies[b].centre.y()));
    }
  }
}

}  // namespace

void checkProblem(const Problem& problem, const ProblemLimits& limits) {
  const Workspace& ws = problem.workspace;
  requireFinite(ws.min, "environment.min", -1);
  requireFinite(ws.max, "environment.max", -1);
  if (!(ws.min.x() < ws.max.x() && ws.min.y() < ws.max.y())) {
    throw InputError(InputErrorCode::InvalidWorkspace, "environment.max", -1,
                     fmt::format("workspace max ({}, {}) must exceed min ({}, {}) in both axes", ws.max.x(),
                                 ws.max.y(), ws.min.x(), ws.min.y()));
  }
  for (std::size_t i = 0; i < ws.obstacles.size(); ++i) {
    const Box& b = ws.obstacles[i];
    const std::string field = fmt::format("environment.obstacles[{}]", i);
    requireFinite(b.center, field + ".center", -1);
    requireFinite(b.size, field + ".size", -1);
    if (!(b.size.x() > 0.0 && b.size.y() > 0.0)) {
      throw InputError(InputErrorCode::InvalidObstacle, field + ".size", -1,
                       fmt::format("box size ({}, {}) must be positive", b.size.x(), b.size.y()));
    }
  }
  if (problem.robots.empty()) {
    throw InputError(InputErrorCode::NoRobots, "robots", -1, "the instance has no robots");
  }
  if (problem.robots.size() > limits.maxRobots) {
    throw InputError(
        InputErrorCode::TooManyRobots, "robots", -1,
        fmt::format("{} robots exceed the limit of {}", problem.robots.size(), limits.maxRobots));
  }

  // Every robot's footprint placed once at its start and at its goal (after the state checks).
  std::vector<std::vector<geometry::Body>> starts;
  std::vector<std::vector<geometry::Body>> goals;
  for (std::size_t i = 0; i < problem.robots.size(); ++i) {
    const Robot& r = problem.robots[i];
    const int idx = static_cast<int>(i);
    if (r.type == nullptr)
      throw InputError(InputErrorCode::UnknownRobotType, "type", idx, "robot has no type");
    for (const auto& [field, state] : {std::pair<const char*, const Eigen::VectorXd*>{"start", &r.start},
                                       std::pair<const char*, const Eigen::VectorXd*>{"goal", &r.goal}}) {
      if (state->size() != r.type->stateDim) {
        throw InputError(InputErrorCode::InvalidValue, field, idx,
                         fmt::format("expected {} numbers for type {}, got {}", r.type->stateDim,
                                     r.type->name, state->size()));
      }
      requireFinite(*state, field, idx);
    }
    if (!ws.contains(r.startPosition())) {
      throw InputError(InputErrorCode::StartOutsideWorkspace, "start", idx,
                       fmt::format("start ({}, {}) is outside the workspace", r.start[0], r.start[1]));
    }
    if (!ws.contains(r.goalPosition())) {
      throw InputError(InputErrorCode::GoalOutsideWorkspace, "goal", idx,
                       fmt::format("goal ({}, {}) is outside the workspace", r.goal[0], r.goal[1]));
    }
    requireHitchAngle(r, r.start, "start", idx);
    requireHitchAngle(r, r.goal, "goal", idx);
    starts.push_back(geometry::footprintAt(*r.type, r.start));
    goals.push_back(geometry::footprintAt(*r.type, r.goal));
    requireTrailerInside(starts.back(), ws, InputErrorCode::StartOutsideWorkspace, "start", idx);
    requireTrailerInside(goals.back(), ws, InputErrorCode::GoalOutsideWorkspace, "goal", idx);
    if (int o = touchedObstacle(starts.back(), ws); o >= 0) {
      throw InputError(InputErrorCode::StartInObstacle, "start", idx,
                       fmt::format("start ({}, {}) touches obstacle {}", r.start[0], r.start[1], o));
    }
    if (int o = touchedObstacle(goals.back(), ws); o >= 0) {
      throw InputError(InputErrorCode::GoalInObstacle, "goal", idx,
                       fmt::format("goal ({}, {}) touches obstacle {}", r.goal[0], r.goal[1], o));
    }
  }

  // Footprints at the starts (and at the goals) must not overlap: exact bodies, after a cheap
  // bounding-disk rejection (quadratic in the robots, but only pairs within reach are exact).
  for (std::size_t i = 0; i < problem.robots.size(); ++i) {
    for (std::size_t j = i + 1; j < problem.robots.size(); ++j) {
      const Robot& a = problem.robots[i];
      const Robot& b = problem.robots[j];
      const double reach = a.radius() + b.radius();
      if ((a.startPosition() - b.startPosition()).norm() < reach) {
        const double d = geometry::footprintDistance(starts[i], starts[j]);
        if (d < -1e-9) {
          throw InputError(
              InputErrorCode::StartsOverlap, "start", static_cast<int>(j),
              fmt::format("start overlaps the start of robot {} (footprints overlap by {:.3f} m)", i, -d));
        }
      }
      if ((a.goalPosition() - b.goalPosition()).norm() < reach) {
        const double d = geometry::footprintDistance(goals[i], goals[j]);
        if (d < -1e-9) {
          throw InputError(
              InputErrorCode::GoalsOverlap, "goal", static_cast<int>(j),
              fmt::format("goal overlaps the goal of robot {} (footprints overlap by {:.3f} m)", i, -d));
        }
      }
    }
  }
}

}  // namespace cipher

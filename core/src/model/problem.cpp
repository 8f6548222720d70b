#include "cipher/model/problem.hpp"

#include <fmt/format.h>

#include <cmath>

#include "cipher/geometry/geometry.hpp"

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

// Index of the first obstacle the footprint touches, or -1.
int touchedObstacle(const Eigen::Vector2d& p, double radius, const Workspace& ws) {
  for (std::size_t i = 0; i < ws.obstacles.size(); ++i) {
    if (geometry::pointBoxDistance(p, ws.obstacles[i]) < radius) return static_cast<int>(i);
  }
  return -1;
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
    const double radius = r.radius();
    if (!ws.contains(r.startPosition())) {
      throw InputError(InputErrorCode::StartOutsideWorkspace, "start", idx,
                       fmt::format("start ({}, {}) is outside the workspace", r.start[0], r.start[1]));
    }
    if (!ws.contains(r.goalPosition())) {
      throw InputError(InputErrorCode::GoalOutsideWorkspace, "goal", idx,
                       fmt::format("goal ({}, {}) is outside the workspace", r.goal[0], r.goal[1]));
    }
    if (int o = touchedObstacle(r.startPosition(), radius, ws); o >= 0) {
      throw InputError(InputErrorCode::StartInObstacle, "start", idx,
                       fmt::format("start ({}, {}) touches obstacle {}", r.start[0], r.start[1], o));
    }
    if (int o = touchedObstacle(r.goalPosition(), radius, ws); o >= 0) {
      throw InputError(InputErrorCode::GoalInObstacle, "goal", idx,
                       fmt::format("goal ({}, {}) touches obstacle {}", r.goal[0], r.goal[1], o));
    }
  }

  for (std::size_t i = 0; i < problem.robots.size(); ++i) {
    for (std::size_t j = i + 1; j < problem.robots.size(); ++j) {
      const Robot& a = problem.robots[i];
      const Robot& b = problem.robots[j];
      const double minDist = a.radius() + b.radius();
      if ((a.startPosition() - b.startPosition()).norm() < minDist) {
        throw InputError(InputErrorCode::StartsOverlap, "start", static_cast<int>(j),
                         fmt::format("start overlaps the start of robot {} (distance {:.3f} < {:.3f})", i,
                                     (a.startPosition() - b.startPosition()).norm(), minDist));
      }
      if ((a.goalPosition() - b.goalPosition()).norm() < minDist) {
        throw InputError(InputErrorCode::GoalsOverlap, "goal", static_cast<int>(j),
                         fmt::format("goal overlaps the goal of robot {} (distance {:.3f} < {:.3f})", i,
                                     (a.goalPosition() - b.goalPosition()).norm(), minDist));
      }
    }
  }
}

void requireGeometricSupport(const Problem& problem) {
  for (std::size_t i = 0; i < problem.robots.size(); ++i) {
    const RobotType* t = problem.robots[i].type;
    if (t != nullptr && !t->geometricSupported) {
      throw InputError(InputErrorCode::UnsupportedRobotType, "type", static_cast<int>(i),
                       fmt::format("unsupported robot type '{}' (known, not plannable yet)", t->name));
    }
  }
}

}  // namespace cipher

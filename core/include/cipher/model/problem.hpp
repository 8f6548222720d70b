#pragma once

#include <Eigen/Core>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "cipher/model/errors.hpp"
#include "cipher/model/robot_types.hpp"

namespace cipher {

/// Axis-aligned box obstacle.
struct Box {
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  Eigen::Vector2d size = Eigen::Vector2d::Zero();  ///< full width and height

  Eigen::Vector2d lower() const { return center - 0.5 * size; }
  Eigen::Vector2d upper() const { return center + 0.5 * size; }
};

struct Workspace {
  Eigen::Vector2d min = Eigen::Vector2d::Zero();
  Eigen::Vector2d max = Eigen::Vector2d::Zero();
  std::vector<Box> obstacles;

  bool contains(const Eigen::Vector2d& p) const;
};

struct Robot {
  RobotTypePtr type;      ///< a built-in type or one of the problem's robot_types rows
  Eigen::VectorXd start;  ///< full state in the type's order; position first
  Eigen::VectorXd goal;

  Eigen::Vector2d startPosition() const { return start.head<2>(); }
  Eigen::Vector2d goalPosition() const { return goal.head<2>(); }
  double radius() const { return type->footprint.boundingRadius(); }
};

/// A planning problem: the same information as an instance file.
struct Problem {
  Workspace workspace;
  std::vector<Robot> robots;
  /// The request's own robot types (`robot_types`), as given; robots of these types share the
  /// RobotType made from their row.
  std::vector<RobotTypeRow> robotTypes;
};

/// What checkProblem refuses beyond. Local planning has no robot limit; a server sets its own
/// (max_robots in config/server.yaml).
struct ProblemLimits {
  std::size_t maxRobots = std::numeric_limits<std::size_t>::max();
};

/// Semantic checks every planner relies on: finite numbers, a proper workspace and obstacles,
/// starts and goals inside the workspace and clear of obstacles, no two starts (or goals)
/// overlapping. Throws InputError naming the robot and field of the first problem found.
void checkProblem(const Problem& problem, const ProblemLimits& limits = {});

}  // namespace cipher

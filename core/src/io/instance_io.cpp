#include "cipher/io/instance_io.hpp"

#include <fmt/format.h>

#include "yaml_util.hpp"

namespace cipher {

namespace {

/// A state in the type's order; the type's omittable trailing components default to zero.
Eigen::VectorXd readState(const YAML::Node& node, const char* field, int robot, const RobotType& type) {
  const YAML::Node list = yamlutil::require(node, field, field, robot);
  const int full = type.stateDim;
  const int shortest = full - type.omittableTrailing;
  if (list.IsSequence() && static_cast<int>(list.size()) >= shortest &&
      static_cast<int>(list.size()) < full) {
    Eigen::VectorXd state = Eigen::VectorXd::Zero(full);
    state.head(static_cast<Eigen::Index>(list.size())) =
        yamlutil::toVector(list, field, robot, static_cast<int>(list.size()));
    return state;
  }
  if (list.IsSequence() && static_cast<int>(list.size()) != full) {
    throw InputError(InputErrorCode::InvalidValue, field, robot,
                     shortest == full ? fmt::format("expected {} numbers for type {}, got {}", full,
                                                    type.name, list.size())
                                      : fmt::format("expected {} to {} numbers for type {}, got {}", shortest,
                                                    full, type.name, list.size()));
  }
  return yamlutil::toVector(list, field, robot, full);
}

Problem parseRoot(const YAML::Node& root, const ProblemLimits& limits) {
  using namespace yamlutil;
  Problem problem;
  YAML::Node env = require(root, "environment", "environment", -1);
  problem.workspace.min = toVector(require(env, "min", "environment.min", -1), "environment.min", -1, 2);
  problem.workspace.max = toVector(require(env, "max", "environment.max", -1), "environment.max", -1, 2);
  YAML::Node obstacles = require(env, "obstacles", "environment.obstacles", -1);
  if (!obstacles.IsSequence()) {
    throw InputError(InputErrorCode::InvalidValue, "environment.obstacles", -1,
                     "expected a list (may be [])");
  }
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    const std::string field = fmt::format("environment.obstacles[{}]", i);
    const YAML::Node ob = obstacles[i];
    const std::string type = toString(require(ob, "type", field + ".type", -1), field + ".type", -1);
    if (type != "box") {
      throw InputError(InputErrorCode::InvalidObstacle, field + ".type", -1,
                       fmt::format("unknown obstacle type '{}' (only 'box')", type));
    }
    Box box;
    box.center = toVector(require(ob, "center", field + ".center", -1), field + ".center", -1, 2);
    box.size = toVector(require(ob, "size", field + ".size", -1), field + ".size", -1, 2);
    problem.workspace.obstacles.push_back(box);
  }

  YAML::Node robots = require(root, "robots", "robots", -1);
  if (!robots.IsSequence()) throw InputError(InputErrorCode::InvalidValue, "robots", -1, "expected a list");
  for (std::size_t i = 0; i < robots.size(); ++i) {
    const int idx = static_cast<int>(i);
    const YAML::Node node = robots[i];
    if (!node.IsMap()) throw InputError(InputErrorCode::InvalidValue, "robots", idx, "expected a mapping");
    Robot robot;
    const std::string typeName = toString(require(node, "type", "type", idx), "type", idx);
    robot.type = findRobotType(typeName);
    if (robot.type == nullptr) {
      throw InputError(InputErrorCode::UnknownRobotType, "type", idx,
                       fmt::format("unknown robot type '{}'", typeName));
    }
    robot.start = readState(node, "start", idx, *robot.type);
    robot.goal = readState(node, "goal", idx, *robot.type);
    problem.robots.push_back(std::move(robot));
  }
  checkProblem(problem, limits);
  return problem;
}

}  // namespace

Problem parseInstance(const std::string& yaml, const std::string& source, const ProblemLimits& limits) {
  return yamlutil::attributeTo(source, [&] { return parseRoot(yamlutil::loadString(yaml, source), limits); });
}

Problem loadInstance(const std::string& path, const ProblemLimits& limits) {
  return yamlutil::attributeTo(path, [&] { return parseRoot(yamlutil::loadFile(path), limits); });
}

std::string formatInstance(const Problem& problem) {
  const Workspace& ws = problem.workspace;
  std::string out = "environment:\n";
  out += fmt::format("  min: {}\n  max: {}\n", yamlutil::flowVector(ws.min), yamlutil::flowVector(ws.max));
  if (ws.obstacles.empty()) {
    out += "  obstacles: []\n";
  } else {
    out += "  obstacles:\n";
    for (const Box& b : ws.obstacles) {
      out += fmt::format("    - type: box\n      center: {}\n      size: {}\n",
                         yamlutil::flowVector(b.center), yamlutil::flowVector(b.size));
    }
  }
  out += "robots:\n";
  for (const Robot& r : problem.robots) {
    out += fmt::format("  - type: {}\n    start: {}\n    goal: {}\n", r.type->name,
                       yamlutil::flowVector(r.start), yamlutil::flowVector(r.goal));
  }
  return out;
}

}  // namespace cipher

#include "cipher/io/instance_io.hpp"

#include <fmt/format.h>

#include "yaml_util.hpp"

namespace cipher {

namespace {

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
    const int dim = robot.type->stateDim;
    robot.start = toVector(require(node, "start", "start", idx), "start", idx, dim);
    robot.goal = toVector(require(node, "goal", "goal", idx), "goal", idx, dim);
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

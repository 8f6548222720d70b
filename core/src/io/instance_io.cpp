#include "cipher/io/instance_io.hpp"

#include <fmt/format.h>

#include "yaml_util.hpp"

namespace cipher {

namespace {

// Refuses a key of mapping `node` that is not in `known` (a misspelt or unsupported field must not
// be ignored silently): InvalidValue naming `prefix` + the key and the robot.
void refuseUnknownKeys(const YAML::Node& node, std::initializer_list<const char*> known,
                       const std::string& prefix, int robot) {
  if (!node.IsMap()) return;
  for (const auto& entry : node) {
    const std::string key = entry.first.IsScalar() ? entry.first.Scalar() : std::string("<non-scalar key>");
    bool ok = false;
    for (const char* k : known) ok = ok || key == k;
    if (ok) continue;
    std::string expected;
    for (const char* k : known) expected += (expected.empty() ? "" : ", ") + std::string(k);
    throw InputError(InputErrorCode::InvalidValue, prefix + key, robot,
                     fmt::format("unknown key '{}' (expected: {})", key, expected));
  }
}

// The optional `robot_types` list (docs/FORMATS.md, "Custom robot types"): each row's keys as
// given; makeRobotTypes() checks names, `like`, keys and ranges.
std::vector<RobotTypeRow> readTypeRows(const YAML::Node& root) {
  using namespace yamlutil;
  std::vector<RobotTypeRow> rows;
  if (!root.IsMap() || !root["robot_types"]) return rows;
  const YAML::Node list = root["robot_types"];
  if (!list.IsSequence())
    throw InputError(InputErrorCode::InvalidValue, "robot_types", -1, "expected a list");
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string field = fmt::format("robot_types[{}]", i);
    const YAML::Node node = list[i];
    if (!node.IsMap()) throw InputError(InputErrorCode::InvalidValue, field, -1, "expected a mapping");
    RobotTypeRow row;
    row.name = toString(require(node, "name", field + ".name", -1), field + ".name", -1);
    row.like = toString(require(node, "like", field + ".like", -1), field + ".like", -1);
    for (const auto& entry : node) {
      const std::string key = entry.first.IsScalar() ? entry.first.Scalar() : std::string("<non-scalar key>");
      if (key == "name" || key == "like") continue;
      const std::string keyField = field + "." + key;
      std::vector<double> values;
      if (entry.second.IsSequence()) {
        const Eigen::VectorXd v = toVector(entry.second, keyField, -1, -1);
        values.assign(v.data(), v.data() + v.size());
      } else {
        values.push_back(toDouble(entry.second, keyField, -1));
      }
      row.values.emplace_back(key, std::move(values));
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

Problem parseRoot(const YAML::Node& root, const ProblemLimits& limits) {
  using namespace yamlutil;
  Problem problem;
  refuseUnknownKeys(root, {"environment", "robots", "robot_types"}, "", -1);
  problem.robotTypes = readTypeRows(root);
  const std::vector<RobotTypePtr> custom = makeRobotTypes(problem.robotTypes);
  YAML::Node env = require(root, "environment", "environment", -1);
  refuseUnknownKeys(env, {"min", "max", "obstacles"}, "environment.", -1);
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
    refuseUnknownKeys(ob, {"type", "center", "size"}, field + ".", -1);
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
    refuseUnknownKeys(node, {"type", "start", "goal"}, "", idx);
    Robot robot;
    const std::string typeName = toString(require(node, "type", "type", idx), "type", idx);
    robot.type = resolveRobotType(typeName, custom);
    if (robot.type == nullptr) {
      throw InputError(
          InputErrorCode::UnknownRobotType, "type", idx,
          fmt::format("unknown robot type '{}' (neither built-in nor in robot_types)", typeName));
    }
    robot.start = yamlutil::readState(node, "start", idx, *robot.type);
    robot.goal = yamlutil::readState(node, "goal", idx, *robot.type);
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
  std::string out;
  if (!problem.robotTypes.empty()) {
    out += "robot_types:\n";
    for (const RobotTypeRow& row : problem.robotTypes) {
      out += fmt::format("  - name: {}\n    like: {}\n", row.name, row.like);
      for (const auto& [key, values] : row.values) {
        const Eigen::VectorXd v =
            Eigen::Map<const Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size()));
        out += fmt::format("    {}: {}\n", key,
                           values.size() == 1 ? yamlutil::number(values[0]) : yamlutil::flowVector(v));
      }
    }
  }
  out += "environment:\n";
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

#include "cipher/io/replan_io.hpp"

#include <fmt/format.h>

#include <cmath>

#include "cipher/model/robot_types.hpp"
#include "yaml_util.hpp"

namespace cipher {

namespace {

/// The list `key` of entries {robot: i, <field>: state}.
std::map<int, Eigen::VectorXd> parseEntries(const YAML::Node& root, const char* key, const char* field,
                                            const Problem& instance) {
  using namespace yamlutil;
  std::map<int, Eigen::VectorXd> out;
  if (!root.IsMap())
    throw InputError(InputErrorCode::InvalidValue, key, -1, fmt::format("expected a mapping with '{}'", key));
  for (const auto& entry : root) {
    const std::string name = entry.first.IsScalar() ? entry.first.Scalar() : "<non-scalar key>";
    if (name != key)
      throw InputError(InputErrorCode::InvalidValue, name, -1,
                       fmt::format("unknown key (expected '{}')", key));
  }
  const YAML::Node list = require(root, key, key, -1);
  if (!list.IsSequence()) throw InputError(InputErrorCode::InvalidValue, key, -1, "expected a list");
  const std::size_t n = instance.robots.size();
  for (std::size_t k = 0; k < list.size(); ++k) {
    const YAML::Node item = list[k];
    const std::string at = fmt::format("{}[{}]", key, k);
    if (!item.IsMap()) throw InputError(InputErrorCode::InvalidValue, at, -1, "expected {robot: index, ...}");
    for (const auto& e : item) {
      const std::string name = e.first.IsScalar() ? e.first.Scalar() : "<non-scalar key>";
      if (name != "robot" && name != field) {
        throw InputError(InputErrorCode::InvalidValue, at + "." + name, -1,
                         fmt::format("unknown key (expected 'robot' and '{}')", field));
      }
    }
    const double index = toDouble(require(item, "robot", at + ".robot", -1), at + ".robot", -1);
    if (!(index >= 0.0) || index != std::floor(index) || index >= static_cast<double>(n)) {
      throw InputError(
          InputErrorCode::InvalidValue, at + ".robot", -1,
          fmt::format("no robot {}: the instance has {} robots (0 to {})", number(index), n, n - 1));
    }
    const int robot = static_cast<int>(index);
    if (out.count(robot) != 0) {
      throw InputError(InputErrorCode::InvalidValue, at + ".robot", robot, "given twice");
    }
    const std::string stateField = at + "." + field;
    try {
      out[robot] = readState(item, field, robot, *instance.robots[static_cast<std::size_t>(robot)].type);
    } catch (const InputError& e) {
      throw InputError(e.code(), stateField, robot, e.detail());
    }
    if (!out[robot].allFinite())
      throw InputError(InputErrorCode::NonFiniteNumber, stateField, robot, "is not finite");
  }
  return out;
}

FleetChange parseFleet(const YAML::Node& root, const Problem& instance) {
  using namespace yamlutil;
  FleetChange change;
  if (!root.IsMap())
    throw InputError(InputErrorCode::InvalidValue, "", -1, "expected a mapping with 'remove', 'add'");
  for (const auto& entry : root) {
    const std::string name = entry.first.IsScalar() ? entry.first.Scalar() : "<non-scalar key>";
    if (name != "remove" && name != "add")
      throw InputError(InputErrorCode::InvalidValue, name, -1, "unknown key (expected 'remove' and 'add')");
  }
  const std::size_t n = instance.robots.size();
  if (const YAML::Node remove = root["remove"]; remove && !remove.IsNull()) {
    if (!remove.IsSequence()) throw InputError(InputErrorCode::InvalidValue, "remove", -1, "expected a list");
    for (std::size_t k = 0; k < remove.size(); ++k) {
      const std::string at = fmt::format("remove[{}]", k);
      const double index = toDouble(remove[k], at, -1);
      if (!(index >= 0.0) || index != std::floor(index) || index >= static_cast<double>(n)) {
        throw InputError(
            InputErrorCode::InvalidValue, at, -1,
            fmt::format("no robot {}: the instance has {} robots (0 to {})", number(index), n, n - 1));
      }
      change.removed.push_back(static_cast<int>(index));
    }
  }
  if (const YAML::Node add = root["add"]; add && !add.IsNull()) {
    if (!add.IsSequence()) throw InputError(InputErrorCode::InvalidValue, "add", -1, "expected a list");
    const std::vector<RobotTypePtr> custom = makeRobotTypes(instance.robotTypes);
    for (std::size_t k = 0; k < add.size(); ++k) {
      const std::string at = fmt::format("add[{}]", k);
      const YAML::Node item = add[k];
      if (!item.IsMap())
        throw InputError(InputErrorCode::InvalidValue, at, -1, "expected {type, start, goal}");
      for (const auto& e : item) {
        const std::string name = e.first.IsScalar() ? e.first.Scalar() : "<non-scalar key>";
        if (name != "type" && name != "start" && name != "goal")
          throw InputError(InputErrorCode::InvalidValue, at + "." + name, -1,
                           "unknown key (expected 'type', 'start' and 'goal')");
      }
      Robot robot;
      const std::string typeName = toString(require(item, "type", at + ".type", -1), at + ".type", -1);
      robot.type = resolveRobotType(typeName, custom);
      if (robot.type == nullptr) {
        throw InputError(
            InputErrorCode::UnknownRobotType, at + ".type", -1,
            fmt::format("unknown robot type '{}' (neither built-in nor in robot_types)", typeName));
      }
      for (const char* field : {"start", "goal"}) {
        try {
          (std::string(field) == "start" ? robot.start : robot.goal) =
              readState(item, field, -1, *robot.type);
        } catch (const InputError& e) {
          throw InputError(e.code(), at + "." + field, -1, e.detail());
        }
      }
      change.added.push_back(std::move(robot));
    }
  }
  return change;
}

}  // namespace

FleetChange parseFleetChange(const std::string& yaml, const Problem& instance, const std::string& source) {
  return yamlutil::attributeTo(source,
                               [&] { return parseFleet(yamlutil::loadString(yaml, source), instance); });
}

FleetChange loadFleetChange(const std::string& path, const Problem& instance) {
  return yamlutil::attributeTo(path, [&] { return parseFleet(yamlutil::loadFile(path), instance); });
}

std::map<int, Eigen::VectorXd> parseGoalChanges(const std::string& yaml, const Problem& instance,
                                                const std::string& source) {
  return yamlutil::attributeTo(
      source, [&] { return parseEntries(yamlutil::loadString(yaml, source), "goals", "goal", instance); });
}

std::map<int, Eigen::VectorXd> loadGoalChanges(const std::string& path, const Problem& instance) {
  return yamlutil::attributeTo(
      path, [&] { return parseEntries(yamlutil::loadFile(path), "goals", "goal", instance); });
}

std::map<int, Eigen::VectorXd> parseReportedStates(const std::string& yaml, const Problem& instance,
                                                   const std::string& source) {
  return yamlutil::attributeTo(
      source, [&] { return parseEntries(yamlutil::loadString(yaml, source), "states", "state", instance); });
}

std::map<int, Eigen::VectorXd> loadReportedStates(const std::string& path, const Problem& instance) {
  return yamlutil::attributeTo(
      path, [&] { return parseEntries(yamlutil::loadFile(path), "states", "state", instance); });
}

}  // namespace cipher

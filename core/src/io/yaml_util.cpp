#include "yaml_util.hpp"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace cipher::yamlutil {

YAML::Node loadFile(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw InputError(InputErrorCode::FileNotFound, "", -1, "no such file", path);
  }
  std::ifstream in(path);
  if (!in) throw InputError(InputErrorCode::FileNotFound, "", -1, "cannot open file", path);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return loadString(buffer.str(), path);
}

YAML::Node loadString(const std::string& text, const std::string& source) {
  try {
    YAML::Node root = YAML::Load(text);
    if (!root.IsMap()) {
      throw InputError(InputErrorCode::MalformedYaml, "", -1, "the document is not a YAML mapping", source);
    }
    return root;
  } catch (const YAML::Exception& e) {
    throw InputError(
        InputErrorCode::MalformedYaml, "", -1,
        fmt::format("YAML syntax error at line {}, column {}: {}", e.mark.line + 1, e.mark.column + 1, e.msg),
        source);
  }
}

YAML::Node require(const YAML::Node& parent, const char* key, const std::string& field, int robot) {
  if (!parent.IsMap()) throw InputError(InputErrorCode::InvalidValue, field, robot, "expected a mapping");
  YAML::Node child = parent[key];
  if (!child.IsDefined() || child.IsNull()) {
    throw InputError(InputErrorCode::MissingField, field, robot, "required field is missing");
  }
  return child;
}

double toDouble(const YAML::Node& node, const std::string& field, int robot) {
  if (!node.IsScalar()) throw InputError(InputErrorCode::InvalidValue, field, robot, "expected a number");
  const std::string& text = node.Scalar();
  double value = 0.0;
  if (!YAML::convert<double>::decode(node, value)) {
    throw InputError(InputErrorCode::InvalidValue, field, robot, fmt::format("'{}' is not a number", text));
  }
  return value;
}

std::string toString(const YAML::Node& node, const std::string& field, int robot) {
  if (!node.IsScalar()) throw InputError(InputErrorCode::InvalidValue, field, robot, "expected a string");
  return node.Scalar();
}

Eigen::VectorXd toVector(const YAML::Node& node, const std::string& field, int robot, int expected) {
  if (!node.IsSequence())
    throw InputError(InputErrorCode::InvalidValue, field, robot, "expected a list of numbers");
  const auto n = static_cast<int>(node.size());
  if ((expected >= 0 && n != expected) || n == 0) {
    throw InputError(InputErrorCode::InvalidValue, field, robot,
                     fmt::format("expected {} numbers, got {}", expected >= 0 ? expected : 1, n));
  }
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) v[i] = toDouble(node[static_cast<std::size_t>(i)], field, robot);
  return v;
}

std::string number(double value) {
  if (std::isnan(value)) return ".nan";
  if (std::isinf(value)) return value > 0 ? ".inf" : "-.inf";
  return fmt::format("{}", value);
}

std::string flowVector(const Eigen::VectorXd& v) {
  std::string out = "[";
  for (Eigen::Index i = 0; i < v.size(); ++i) out += (i == 0 ? "" : ", ") + number(v[i]);
  return out + "]";
}

Eigen::VectorXd readState(const YAML::Node& node, const char* field, int robot, const RobotType& type) {
  const YAML::Node list = require(node, field, field, robot);
  const int full = type.stateDim;
  const int shortest = full - type.omittableTrailing;
  if (list.IsSequence() && static_cast<int>(list.size()) >= shortest &&
      static_cast<int>(list.size()) < full) {
    Eigen::VectorXd state = Eigen::VectorXd::Zero(full);
    state.head(static_cast<Eigen::Index>(list.size())) =
        toVector(list, field, robot, static_cast<int>(list.size()));
    return state;
  }
  if (list.IsSequence() && static_cast<int>(list.size()) != full) {
    throw InputError(InputErrorCode::InvalidValue, field, robot,
                     shortest == full ? fmt::format("expected {} numbers for type {}, got {}", full,
                                                    type.name, list.size())
                                      : fmt::format("expected {} to {} numbers for type {}, got {}", shortest,
                                                    full, type.name, list.size()));
  }
  return toVector(list, field, robot, full);
}

}  // namespace cipher::yamlutil

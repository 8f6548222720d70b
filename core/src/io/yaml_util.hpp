#pragma once

// Helpers shared by the instance and plan readers: typed access to YAML nodes that turns every
// problem into an InputError naming the field and robot.

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <string>

#include "cipher/model/errors.hpp"
#include "cipher/model/robot_types.hpp"

namespace cipher::yamlutil {

YAML::Node loadFile(const std::string& path);
YAML::Node loadString(const std::string& text, const std::string& source);

/// The child `key` of a map node; MissingField if absent.
YAML::Node require(const YAML::Node& parent, const char* key, const std::string& field, int robot);

double toDouble(const YAML::Node& node, const std::string& field, int robot);
std::string toString(const YAML::Node& node, const std::string& field, int robot);

/// A flow sequence of numbers, e.g. [1.0, 2.0]. `expected` < 0 accepts any length >= 1.
Eigen::VectorXd toVector(const YAML::Node& node, const std::string& field, int robot, int expected);

/// The state `field` of `node` in `type`'s order; the type's omittable trailing components (fewer
/// numbers given) default to zero. InvalidValue naming field and robot for another count.
Eigen::VectorXd readState(const YAML::Node& node, const char* field, int robot, const RobotType& type);

/// A number in shortest round-trip form; NaN and infinities in YAML's spelling (`.nan`, `.inf`,
/// `-.inf`), which toDouble reads back (fmt's `nan` / `inf` it does not).
std::string number(double value);

/// `[1.5, 2, 0.1]`: a flow list in shortest round-trip form, so values read back exactly.
std::string flowVector(const Eigen::VectorXd& v);

/// Runs `read` and attributes any InputError (and stray YAML exception) to `source`.
template <typename Read>
auto attributeTo(const std::string& source, Read&& read) -> decltype(read()) {
  try {
    return read();
  } catch (const InputError& e) {
    if (!e.file().empty()) throw;
    throw e.inFile(source);
  } catch (const YAML::Exception& e) {
    throw InputError(InputErrorCode::MalformedYaml, "", -1, e.what(), source);
  }
}

}  // namespace cipher::yamlutil

#pragma once

#include <stdexcept>
#include <string>

namespace cipher {

/// Why a request (an instance file, a DDS goal) cannot be planned. One code per failure the
/// user can fix; the server maps each to one wire error code in one place.
enum class InputErrorCode {
  FileNotFound,
  MalformedYaml,
  MissingField,
  InvalidValue,
  NonFiniteNumber,
  UnknownRobotType,
  UnsupportedRobotType,
  InvalidWorkspace,
  InvalidObstacle,
  NoRobots,
  TooManyRobots,
  StartOutsideWorkspace,
  GoalOutsideWorkspace,
  StartInObstacle,
  GoalInObstacle,
  StartsOverlap,
  GoalsOverlap,
  UnknownPlanner,
  InvalidOption,
  /// An admission limit (obstacles, workspace cells, time limit, string length, request size).
  LimitExceeded,
};

/// Stable lower-case name of a code, e.g. "start_in_obstacle".
const char* toString(InputErrorCode code);

/// A bad request. Carries the file (if any), the robot index (-1 when not about one robot) and
/// the field, so the message can say exactly what to fix.
class InputError : public std::runtime_error {
 public:
  InputError(InputErrorCode code, std::string field, int robot, const std::string& detail,
             std::string file = {});

  InputErrorCode code() const { return code_; }
  const std::string& field() const { return field_; }
  int robot() const { return robot_; }
  const std::string& detail() const { return detail_; }
  const std::string& file() const { return file_; }

  /// The same error, attributed to a file.
  InputError inFile(const std::string& file) const;

 private:
  InputErrorCode code_;
  std::string field_;
  int robot_;
  std::string detail_;
  std::string file_;
};

}  // namespace cipher

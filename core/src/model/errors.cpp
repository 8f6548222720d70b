#include "cipher/model/errors.hpp"

#include <fmt/format.h>

namespace cipher {

const char* toString(InputErrorCode code) {
  switch (code) {
    case InputErrorCode::FileNotFound:
      return "file_not_found";
    case InputErrorCode::MalformedYaml:
      return "malformed_yaml";
    case InputErrorCode::MissingField:
      return "missing_field";
    case InputErrorCode::InvalidValue:
      return "invalid_value";
    case InputErrorCode::NonFiniteNumber:
      return "non_finite_number";
    case InputErrorCode::UnknownRobotType:
      return "unknown_robot_type";
    case InputErrorCode::UnsupportedRobotType:
      return "unsupported_robot_type";
    case InputErrorCode::InvalidWorkspace:
      return "invalid_workspace";
    case InputErrorCode::InvalidObstacle:
      return "invalid_obstacle";
    case InputErrorCode::NoRobots:
      return "no_robots";
    case InputErrorCode::TooManyRobots:
      return "too_many_robots";
    case InputErrorCode::StartOutsideWorkspace:
      return "start_outside_workspace";
    case InputErrorCode::GoalOutsideWorkspace:
      return "goal_outside_workspace";
    case InputErrorCode::StartInObstacle:
      return "start_in_obstacle";
    case InputErrorCode::GoalInObstacle:
      return "goal_in_obstacle";
    case InputErrorCode::StartsOverlap:
      return "starts_overlap";
    case InputErrorCode::GoalsOverlap:
      return "goals_overlap";
    case InputErrorCode::UnknownPlanner:
      return "unknown_planner";
    case InputErrorCode::InvalidOption:
      return "invalid_option";
    case InputErrorCode::LimitExceeded:
      return "limit_exceeded";
  }
  return "unknown";
}

namespace {
std::string composeMessage(InputErrorCode code, const std::string& field, int robot,
                           const std::string& detail, const std::string& file) {
  std::string where;
  if (!file.empty()) where += file + ": ";
  if (robot >= 0) where += fmt::format("robot {}: ", robot);
  if (!field.empty()) where += fmt::format("field '{}': ", field);
  return fmt::format("{}{} ({})", where, detail, toString(code));
}
}  // namespace

InputError::InputError(InputErrorCode code, std::string field, int robot, const std::string& detail,
                       std::string file)
    : std::runtime_error(composeMessage(code, field, robot, detail, file)),
      code_(code),
      field_(std::move(field)),
      robot_(robot),
      detail_(detail),
      file_(std::move(file)) {}

InputError InputError::inFile(const std::string& file) const {
  return {code_, field_, robot_, detail_, file};
}

}  // namespace cipher

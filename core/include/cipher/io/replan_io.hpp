#pragma once

#include <Eigen/Core>
#include <map>
#include <string>

#include "cipher/model/problem.hpp"
#include "cipher/replanning/fleet_change.hpp"

namespace cipher {

/// New goals of `cipher replan --goals`: `goals: [{robot: 3, goal: [x, y, yaw]}, ...]`, robot = the
/// index in `instance`, the goal in the robot type's state order (as in instance files: a type's
/// omittable trailing components may be left out). Throws InputError naming the file, the entry's
/// robot and the field (`goals[k].robot`, `goals[k].goal`) for a robot that does not exist, a
/// robot given twice, a goal of the wrong size, an unknown key.
std::map<int, Eigen::VectorXd> parseGoalChanges(const std::string& yaml, const Problem& instance,
                                                const std::string& source = "<string>");
std::map<int, Eigen::VectorXd> loadGoalChanges(const std::string& path, const Problem& instance);

/// Reported states of `cipher replan --states`: `states: [{robot: 5, state: [...]}, ...]`, with the
/// same rules (fields `states[k].robot`, `states[k].state`).
std::map<int, Eigen::VectorXd> parseReportedStates(const std::string& yaml, const Problem& instance,
                                                   const std::string& source = "<string>");
std::map<int, Eigen::VectorXd> loadReportedStates(const std::string& path, const Problem& instance);

/// Robots leaving and joining of `cipher replan --fleet`: `remove: [2, 5]` (indices in `instance`)
/// and `add: [{type: T, start: [...], goal: [...]}, ...]` (as an instance's robots: a built-in type
/// or one of the instance's robot_types rows; start = where it is at t0, at rest), either may be
/// left out. Throws InputError naming the file and the field (`remove[k]`, `add[k].type`,
/// `add[k].start`, ...) for an index that is not a robot's, an unknown type, a state of the wrong
/// size, an unknown key.
FleetChange parseFleetChange(const std::string& yaml, const Problem& instance,
                             const std::string& source = "<string>");
FleetChange loadFleetChange(const std::string& path, const Problem& instance);

}  // namespace cipher

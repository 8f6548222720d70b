#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "cipher/model/plan.hpp"
#include "cipher/model/problem.hpp"

namespace cipher {

/// Every rule of FORMATS.md a plan can break.
enum class ViolationKind {
  NotSolved,          ///< the plan's status is not `solved`
  BadTimeStep,        ///< dt not finite or not positive
  WrongRobotCount,    ///< result has a different number of entries than the instance has robots
  EmptyTrajectory,    ///< a robot has no states
  WrongStateSize,     ///< a state has the wrong number of numbers for the robot's type
  NonFiniteState,     ///< NaN or inf in a state or action
  UnsupportedType,    ///< the validator cannot check this robot type
  StartMismatch,      ///< states[0] is not the start
  GoalMissed,         ///< the last state is farther than the tolerance from the goal
  StepTooLong,        ///< a step moves farther than v_max * dt
  OutOfWorkspace,     ///< the centre leaves [min, max]
  ObstacleCollision,  ///< the footprint touches an obstacle (between samples too)
  RobotCollision,     ///< two footprints touch (between samples too, and after arrival)
  WrongActionCount,   ///< kinodynamic plan with actions.size() != states.size() - 1
  ActionOutOfBounds,  ///< an action outside the type's bounds
  DynamicsMismatch,   ///< integrating actions[k] from states[k] does not give states[k+1]
};

const char* toString(ViolationKind kind);

struct Violation {
  ViolationKind kind;
  int robot = -1;       ///< -1 when not about one robot
  int otherRobot = -1;  ///< the second robot of a RobotCollision
  double time = 0.0;    ///< seconds from the plan's start
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  std::string message;  ///< one human-readable line naming robot(s), time and position
};

struct ValidationOptions {
  double goalTolerance = 0.1;    ///< position distance, FORMATS.md
  double startTolerance = 1e-6;  ///< states[0] vs start, per component
  double dynamicsTolerance = 1e-3;
  /// Tolerance on geometric tests (contact, step length), to absorb floating-point noise only.
  double epsilon = 1e-9;
  std::size_t maxViolations = 100;  ///< stop collecting after this many
};

struct ValidationReport {
  std::vector<Violation> violations;
  bool valid() const { return violations.empty(); }
};

/// Checks `plan` against `problem` with every FORMATS.md rule, continuously in time.
ValidationReport validatePlan(const Problem& problem, const Plan& plan,
                              const ValidationOptions& options = {});

}  // namespace cipher

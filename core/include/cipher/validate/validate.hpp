#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <string>
#include <vector>

#include "cipher/model/plan.hpp"
#include "cipher/model/problem.hpp"

namespace cipher {

/// Every rule of FORMATS.md (docs/FORMATS.md) a plan can break.
enum class ViolationKind {
  NotSolved,             ///< the plan's status is not `solved`
  BadTimeStep,           ///< dt not finite or not positive
  WrongRobotCount,       ///< result has a different number of entries than the instance has robots
  EmptyTrajectory,       ///< a robot has no states
  WrongStateSize,        ///< a state has the wrong number of numbers for the robot's type
  NonFiniteState,        ///< NaN or inf in a state or action
  UnsupportedType,       ///< the validator cannot check this robot type (no propagator, not geometric)
  StartMismatch,         ///< states[0] is not the start
  GoalMissed,            ///< the last state is farther than the tolerance from the goal
  StepTooLong,           ///< a step moves farther than v_max * dt (geometric types)
  OutOfWorkspace,        ///< the centre leaves [min, max]
  ObstacleCollision,     ///< the footprint touches an obstacle (between samples too)
  RobotCollision,        ///< two footprints touch (between samples too, and after arrival)
  WrongActionCount,      ///< actions given but actions.size() != states.size() - 1
  ActionOutOfBounds,     ///< an action outside the type's bounds (or of the wrong size)
  DynamicsMismatch,      ///< integrating actions[k] from states[k] does not give states[k+1]
  MissingActions,        ///< a plan that must carry actions has none
  StateOutOfBounds,      ///< a state component outside [stateLower, stateUpper] (e.g. a velocity)
  FinalVelocityNonZero,  ///< the last state of a type with velocity states is not at rest
  GoalYawMissed,         ///< the last yaw is farther than the yaw tolerance from the goal's
  HitchAngleExceeded,    ///< a trailer jack-knifes: |yaw - trailer_yaw| beyond the type's limit
  CommitMismatch,        ///< a replanned plan leaves the previous plan within its commit horizon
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
  double goalTolerance = 0.1;  ///< position distance, FORMATS.md
  /// Final yaw vs the goal's yaw (rad, modulo 2 pi), for types with a yaw; negative: the final yaw
  /// is free (the default).
  double yawTolerance = -1.0;
  double startTolerance = 1e-6;  ///< states[0] vs start, per component
  double dynamicsTolerance = 1e-3;
  /// The last state of a type with velocity states (velocityIndices) must have every velocity
  /// component within this of zero: the robot rests there for ever.
  double restTolerance = 1e-3;
  /// Every robot must carry actions (len(states) - 1 of them). Kinodynamic-only types always must.
  bool requireActions = false;
  /// Box footprints: each step is cut into sub-steps over which no point of either body moves more
  /// than this relative to the other (metres); contact is tested exactly at the sub-samples with
  /// a margin of half the actual sub-step motion (at most sweepResolution / 2). Any real contact is
  /// found; a plan may be rejected only if some clearance is below that margin.
  double sweepResolution = 2e-3;
  /// Tolerance on geometric tests (contact, step length, state bounds), to absorb floating-point
  /// noise only.
  double epsilon = 1e-9;
  std::size_t maxViolations = 100;  ///< stop collecting after this many
};

struct ValidationReport {
  std::vector<Violation> violations;
  bool valid() const { return violations.empty(); }
};

/// Checks `plan` against `problem` with every FORMATS.md rule, continuously in time. Accepts every
/// robot type that is geometric (a disk at v_max) or has a propagator; others are UnsupportedType.
ValidationReport validatePlan(const Problem& problem, const Plan& plan,
                              const ValidationOptions& options = {});

}  // namespace cipher

#pragma once

// The mapping between the wire types (cipher::msg, generated from idl/cipher_planning.idl) and
// the core types. Every error code, status and event maps in exactly one place: here.

#include <cipher/msg/cipher_planning.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include "cipher/model/errors.hpp"
#include "cipher/model/plan.hpp"
#include "cipher/model/problem.hpp"
#include "cipher/planning/progress.hpp"
#include "cipher/planning/run.hpp"
#include "cipher/replanning/fleet_change.hpp"
#include "cipher/replanning/replan.hpp"

namespace cipher::protocol {

using GoalIdBytes = std::array<std::uint8_t, 16>;

/// A fresh random (version 4) UUID.
GoalIdBytes newGoalId();
/// "xxxxxxxx-xxxx-xxxx-xxxx-xxxxxxxxxxxx".
std::string toString(const GoalIdBytes& id);
/// Parses the form above (dashes optional); nullopt when it is not 32 hex digits.
std::optional<GoalIdBytes> parseGoalId(const std::string& text);

/// Nanoseconds since the Unix epoch (wall clock), for stamps.
long long nowNs();

msg::ErrorCode toWire(InputErrorCode code);
/// The core code of a wire code, nullopt for service errors (QUEUE_FULL, ...).
std::optional<InputErrorCode> fromWire(msg::ErrorCode code);
/// Stable lower-case name, e.g. "start_in_obstacle", "queue_full".
const char* toString(msg::ErrorCode code);
/// "succeeded", "aborted", "canceled", "timed_out", "rejected", "unknown".
const char* toString(msg::GoalStatus status);
/// True for the codes that mean "the request itself is wrong" (exit code 2 in the CLI).
bool isInputError(msg::ErrorCode code);

msg::GoalStatus toWire(PlanStatus status);
PlanStatus planStatusFor(msg::GoalStatus status);

/// What fromWire takes of a problem's robot types (beyond it: InputError LimitExceeded naming the
/// field, before any row is built; robot -1, or the robot whose type name is too long).
struct ProblemWireLimits {
  std::size_t maxRobotTypes = msg::MAX_ROBOT_TYPES;             ///< rows of robot_types
  std::size_t maxRobotTypeValues = msg::MAX_ROBOT_TYPE_VALUES;  ///< values of one row
  /// Characters of a row's name, like and keys and of a robot's type name (the server passes its
  /// admission limit, AdmissionLimits::maxStringLength).
  std::size_t maxStringLength = 256;
};

/// Problem <-> wire, robot_types rows included (as given: toWire sends `problem.robotTypes`, so a
/// robot of a custom type needs its row there). fromWire builds the rows' types (makeRobotTypes:
/// a bad row throws InputError InvalidValue naming `robot_types[i].<key>`, robot -1) and resolves
/// each robot's type against them, then the built-in table (unknown: UnknownRobotType, field
/// `type`, robot named). It does not run checkProblem (the server does, with its limits).
msg::Problem toWire(const Problem& problem);
Problem fromWire(const msg::Problem& problem, const ProblemWireLimits& limits = {});

/// Goal request fields <-> PlanRequest (planner, time limit, seed, goal and yaw tolerances,
/// options). A negative yaw tolerance (free) travels as has_yaw_tolerance = false. requestOf takes
/// goal_tolerance 0 as "not given" (0.1) and throws InputError naming `goal_tolerance` or
/// `yaw_tolerance` for a negative, NaN or infinite value (idl/cipher_planning.idl).
void fillGoal(msg::Goal& goal, const PlanRequest& request);
PlanRequest requestOf(const msg::Goal& goal);

msg::ProgressEvent toWire(const ProgressEvent& event);
ProgressEvent fromWire(const msg::ProgressEvent& event);

/// The fields of a result that describe the plan as a whole: status, reason, planner, planning
/// time, dt, makespan and sum of costs (0 unless solved) and stats; not the trajectories.
void fillResultHeader(msg::Result& result, const Plan& plan);
/// Copies a plan into a result: fillResultHeader and every trajectory (robot types from `problem`).
/// Throws std::invalid_argument when a trajectory's states (or actions) differ in size.
void fillResult(msg::Result& result, const Problem& problem, const Plan& plan);

/// Numbers per state and per control of a trajectory on the wire (a trajectory without states
/// takes its type's state size). Throws std::invalid_argument when its states, or its actions,
/// differ in size.
struct TrajectoryShape {
  std::uint32_t stateDim = 0;
  std::uint32_t controlDim = 0;
};
TrajectoryShape shapeOf(std::size_t robot, const Trajectory& trajectory, const RobotType* type);

/// Checks a received trajectory: `stateNumbers` = `states` * `stateDim`, the state size of its
/// robot type when it is a built-in type (any size of at least 2, position first, when it is
/// not: a request's robot_types row or a newer peer's type; result_parts.hpp's
/// checkAgainstRequest checks those against the request), and controls in rows of `controlDim`,
/// one fewer than states.
/// Throws InputError naming the robot.
void checkTrajectory(int robot, const std::string& typeName, std::size_t stateDim, std::size_t states,
                     std::size_t stateNumbers, std::size_t controlDim, std::size_t controlNumbers);

/// A plan's status, planner, planning time, dt, reason and stats from a result (not trajectories).
void fillPlanHeader(Plan& plan, const msg::Result& result);
/// The plan a result describes: fillPlanHeader and every trajectory, checked by checkTrajectory.
Plan planOf(const msg::Result& result);

// ---- replanning (protocol 6, convert_replan.cpp) ----

/// The nil goal id (all zero): "no id".
bool isNil(const GoalIdBytes& id);

/// A replan request on the wire: `input`'s t0, commit, goals and states, and the previous plan by
/// id (`basedOn`, a plan the server keeps) or, without one, in full (`input.previous`, its
/// trajectories with the state sizes of `problem`'s robot types, and input.basedOn as its name).
void fillReplan(msg::ReplanRequest& out, const ReplanInput& input, const std::optional<GoalIdBytes>& basedOn,
                const Problem& problem, const FleetChange& change = {});

/// The replan request `wire` for a problem of `robots` robots, checked as far as the wire allows:
/// robot indices in range and not repeated, every number finite, and a previous plan sent in full
/// with one trajectory per robot of consistent sizes (its status Solved). Throws InputError naming
/// the field (`replan.t0`, `replan.commit_s`, `replan.goals[i].robot`, `replan.states[i].state`,
/// `replan.previous`, ...) and the robot. `previous` stays empty when the request names a plan by
/// id (basedOnOf); continuationOf checks the rest once the previous plan is known.
ReplanInput replanOf(const msg::ReplanRequest& wire, std::size_t robots);
/// The robots a replan removes and adds (`removed`, `added`), the added ones' types resolved as
/// `problem`'s robots are (built-in, or one of its robot_types rows). Throws InputError naming
/// `replan.added[i].<field>`; applyFleetChange checks the rest.
FleetChange fleetChangeOf(const msg::ReplanRequest& wire, const Problem& problem,
                          const ProblemWireLimits& limits = {});
/// The id of the kept plan a replan continues; nullopt when it sends the plan in full.
std::optional<GoalIdBytes> basedOnOf(const msg::ReplanRequest& wire);

/// A plan's execution dependencies and continuation <-> a result's (has_dependencies,
/// dependencies, couplings, replan). Part of fillResultHeader and fillPlanHeader.
void fillResultExtras(msg::Result& result, const Plan& plan);
void fillPlanExtras(Plan& plan, const msg::Result& result);

}  // namespace cipher::protocol

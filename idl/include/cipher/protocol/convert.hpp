#pragma once

// The mapping between the wire types (cipher::msg, generated from idl/cipher_planning.idl) and
// the core types. Every error code, status and event maps in exactly one place: here.

#include <cipher/msg/cipher_planning.h>

#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "cipher/model/errors.hpp"
#include "cipher/model/plan.hpp"
#include "cipher/model/problem.hpp"
#include "cipher/planning/progress.hpp"
#include "cipher/planning/run.hpp"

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

/// Problem <-> wire. fromWire throws InputError (unknown robot type, robot index named), and
/// does not run checkProblem (the server does, with its limits).
msg::Problem toWire(const Problem& problem);
Problem fromWire(const msg::Problem& problem);

/// Goal request fields <-> PlanRequest (planner, time limit, seed, tolerance, options).
void fillGoal(msg::Goal& goal, const PlanRequest& request);
PlanRequest requestOf(const msg::Goal& goal);

msg::ProgressEvent toWire(const ProgressEvent& event);
ProgressEvent fromWire(const msg::ProgressEvent& event);

/// Copies a plan into a result (status, timing, dt, trajectories, makespan, sum of costs, stats).
void fillResult(msg::Result& result, const Problem& problem, const Plan& plan);
/// The plan a result describes (trajectories rebuilt in each robot type's state order).
/// Throws InputError when a trajectory names an unknown robot type.
Plan planOf(const msg::Result& result);

}  // namespace cipher::protocol

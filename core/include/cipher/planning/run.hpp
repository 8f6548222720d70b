#pragma once

#include <cstdint>
#include <map>
#include <string>

#include "cipher/model/plan.hpp"
#include "cipher/model/problem.hpp"
#include "cipher/planning/progress.hpp"
#include "cipher/planning/stop_condition.hpp"

namespace cipher {

struct PlanRequest {
  std::string planner = "cipher";
  double timeLimitS = 60.0;
  std::uint64_t seed = 1;
  std::map<std::string, std::string> options;  ///< planner parameters by name
  double goalTolerance = 0.1;                  ///< final position within this of the goal (m)
  /// Final heading within this of the goal's (rad), or negative: free. Planners with a
  /// `goal_yaw` parameter (the kinodynamic ones) are told to turn to it.
  double yawTolerance = -1.0;
};

/// The single entry point every front end uses (CLI, server, benchmark): checks the problem,
/// creates the planner, runs it under the time limit and cancel token, times it, and validates
/// the result. A plan comes back Solved only if the validator passes; otherwise its status says
/// why not and `reason` names the first violation. Bad requests throw InputError before any
/// planning starts.
Plan runPlanner(const Problem& problem, const PlanRequest& request, ProgressObserver* observer = nullptr,
                CancelToken cancel = {});

class PlannerRegistry;
/// The planner that runs a request for `requested`: its kinodynamic counterpart ("kino-" + name,
/// if `registry` has it) when some robot's type can only be planned kinodynamically (it has
/// velocity states), or when `headingRequired` (the request has a yaw tolerance: geometric
/// planners leave the final heading free) and some robot has a yaw and motion primitives; else
/// `requested` itself. The plan's `planner` field names the one that ran.
std::string plannerFor(const Problem& problem, const std::string& requested, const PlannerRegistry& registry,
                       bool headingRequired = false);

/// The same with planners looked up in `registry` instead of the built-in one.
Plan runPlanner(const Problem& problem, const PlanRequest& request, const PlannerRegistry& registry,
                ProgressObserver* observer = nullptr, CancelToken cancel = {});

}  // namespace cipher

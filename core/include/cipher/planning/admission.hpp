#pragma once

// Request admission: the one place that decides whether a request may be planned, called by
// every entry point (runPlanner for the CLI and the benchmark, the server before it queues a
// goal), so a request gets the same answer locally and remotely.

#include <cstddef>
#include <memory>
#include <string>

#include "cipher/model/problem.hpp"
#include "cipher/planning/planner.hpp"
#include "cipher/planning/run.hpp"

namespace cipher {

class PlannerRegistry;

/// What a request may ask for. Beyond a limit: InputError LimitExceeded (TooManyRobots for
/// robots) naming the field.
struct AdmissionLimits {
  std::size_t maxRobots = 0;  ///< 0: no limit (local planning); the server sets max_robots
  std::size_t maxObstacles = 100000;
  /// Coarse decomposition cells the workspace may span, counted with cells of 5 diameters of the
  /// largest robot (the finest coarse grid any planner uses): a 10 km map of 0.4 m robots has
  /// 6 million and is refused instead of exhausting memory.
  std::size_t maxWorkspaceCells = 250000;
  std::size_t maxStringLength = 256;  ///< planner id, option names and values
  std::size_t maxOptions = 64;
};

/// The planner a request runs with, configured from its options.
struct Admission {
  std::string plannerName;  ///< after plannerFor (the kinodynamic counterpart when needed)
  std::unique_ptr<Planner> planner;
};

/// Checks a request before any planning: the problem (checkProblem with the robot limit), the
/// limits above, goal and yaw tolerances, the time limit (positive and finite), the planner id
/// (known, not empty), its options, and that it supports every robot's type. Returns the planner
/// configured with the options (goal_yaw / goal_tolerance set from the request where it has
/// them). Throws InputError naming the field and robot.
Admission admitRequest(const Problem& problem, const PlanRequest& request, const PlannerRegistry& registry,
                       const AdmissionLimits& limits = {});

/// The planner `name` of `registry` for a hand-over within an admitted request (PlanningContext::
/// createPlanner): configured with those of the request's options it declares, and the goal
/// heading and tolerance as admitRequest does; null when the registry has no such planner.
std::unique_ptr<Planner> fallbackPlanner(const std::string& name, const PlanRequest& request,
                                         const PlannerRegistry& registry);

/// Coarse cells of side 5 diameters of the largest robot over the workspace (as a double: it
/// may be huge).
double workspaceCells(const Problem& problem);

}  // namespace cipher

#pragma once

// Robots joining and leaving the fleet at a replan (docs/FORMATS.md "Robots joining and leaving").

#include <vector>

#include "cipher/model/problem.hpp"
#include "cipher/replanning/replan.hpp"

namespace cipher {

/// What changes in the fleet at t0: robots that are no longer in the workspace from t0 on (they
/// left it, or park where the fleet does not drive: an obstacle of the instance), and robots that
/// join at t0, at rest at their `start`, going to their `goal`.
struct FleetChange {
  std::vector<int> removed;  ///< indices in the instance, each once
  std::vector<Robot> added;  ///< type, start (where it is at t0, at rest), goal
  bool empty() const { return removed.empty() && added.empty(); }
};

/// A replan with the fleet changed, as replan() takes it: the instance without the removed robots
/// and with the added ones after the others (in the order given), and the replan input renumbered
/// to it: the previous plan without the removed robots' trajectories and with each added robot
/// resting at its start (so that it reports its start at t0 and holds it over the commit horizon,
/// checked against the others like any reported state), new goals and reported states of the kept
/// robots under their new indices.
struct ChangedFleet {
  Problem instance;           ///< the instance the new plan solves
  ReplanInput input;          ///< for replan(instance, input, ...)
  std::vector<int> newIndex;  ///< per robot of the old instance: its index in the new one, -1 if removed
  std::vector<int> added;     ///< the added robots' indices in the new instance
};

/// Throws InputError naming the field: `remove[k]` (a robot that does not exist, given twice, or
/// every robot removed with none added), `goals` / `states` entries of a removed robot, `add[k]`
/// (its start and goal checked as an instance's: in the workspace, not in an obstacle; its start
/// against the others at t0 by continuationOf).
ChangedFleet applyFleetChange(const Problem& instance, const ReplanInput& input, const FleetChange& change);

/// Per robot of a replanned plan whose `continuation` says which robots left and joined, its index
/// in the previous plan of `previousRobots` robots: the kept robots in their order, then -1 for
/// each added one (what deriveReplanDependencies takes). Throws std::invalid_argument when the
/// continuation names a robot the previous plan does not have.
std::vector<int> previousIndices(const Continuation& continuation, std::size_t previousRobots);

/// What a replan's plan is checked against, the request checked: the instance from t0 of the
/// fleet it plans (changed, starts at t0, goals new or kept), the replan input of that fleet (its
/// previous plan renumbered) and the robots exempt from the commit horizon (reported, not added).
struct CheckedReplan {
  Problem fromT0;
  ReplanInput input;
  std::vector<int> reported;
};

/// applyFleetChange (if `change` is not empty), then continuationOf: throws InputError naming the
/// field and robot as they do. What a server checks on admission and the CLI before it replans or
/// validates a replan.
CheckedReplan checkReplan(const Problem& instance, const ReplanInput& input, const FleetChange& change);

/// replan() of the changed fleet; the plan's continuation records the removed robots (old
/// indices) and the added ones (new indices).
Plan replanFleet(const Problem& instance, const ReplanInput& input, const FleetChange& change,
                 const PlanRequest& request, ProgressObserver* observer = nullptr, CancelToken cancel = {});
/// The same for a change already applied (`changed` from applyFleetChange, `removed` the change's).
Plan replanFleet(const ChangedFleet& changed, const std::vector<int>& removed, const PlanRequest& request,
                 ProgressObserver* observer = nullptr, CancelToken cancel = {});

}  // namespace cipher

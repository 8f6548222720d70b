#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>

#include "cipher/model/plan.hpp"
#include "cipher/model/problem.hpp"
#include "cipher/planning/parameters.hpp"
#include "cipher/planning/progress.hpp"
#include "cipher/planning/stop_condition.hpp"

namespace cipher {

class Planner;

/// Creates the planner registered under `name`, configured for the same request (those of the
/// request's options it declares, the goal tolerance and heading), or null when the registry
/// has no such planner. runPlanner sets it from the registry it plans with: a planner that hands
/// over to another (CIPHER's composite fallback) gets it there, never from a registry of its own.
using PlannerFactory = std::function<std::unique_ptr<Planner>(const std::string& name)>;

/// Everything a planner is handed for one run. Planners are created per request, so one
/// planner object is used by one thread; the Problem is read-only and may be shared.
struct PlanningContext {
  StopCondition stop;
  std::uint64_t seed = 1;
  ProgressObserver* observer = nullptr;  ///< may be null
  PlannerFactory createPlanner;          ///< may be empty (then no planner can hand over)

  void emit(const ProgressEvent& event) const {
    if (observer != nullptr) observer->onEvent(event);
  }
};

/// What a planner returns: a status, a reason when not solved, and the trajectories it found.
/// `plan.status` is the planner's claim; runPlanner() only lets Solved through if the validator
/// agrees.
struct PlannerOutput {
  PlanStatus status = PlanStatus::Failed;
  std::string reason;
  double dt = 0.1;
  std::vector<Trajectory> trajectories;
  std::map<std::string, double> stats;  ///< copied into Plan::stats
  /// In memory only: the refined decomposition the plan was made on (Plan::decomposition),
  /// empty when none.
  std::shared_ptr<const Decomposition> decomposition;
};

/// The status of a run that `reason` stopped: Cancelled, Timeout, or Failed when nothing stopped it.
inline PlanStatus statusFor(StopReason reason) {
  switch (reason) {
    case StopReason::Cancelled:
      return PlanStatus::Cancelled;
    case StopReason::Deadline:
      return PlanStatus::Timeout;
    case StopReason::None:
      break;
  }
  return PlanStatus::Failed;
}

/// Contract shared by every planner (baselines, CIPHER, kinodynamic variants): declared
/// parameters, then one solve() that polls `context.stop` and never throws for planning
/// failures.
class Planner {
 public:
  virtual ~Planner() = default;

  virtual std::string name() const = 0;
  ParameterSet& params() { return params_; }

  /// Whether this planner can plan for the given robot type; the entry point refuses others with
  /// UnsupportedRobotType before solve() is called.
  virtual bool supports(const RobotType& type) const { return type.geometricSupported; }

  /// Kinodynamic planners return trajectories with actions that obey each type's dynamics; the
  /// validator then requires the actions.
  virtual bool kinodynamic() const { return false; }

  virtual PlannerOutput solve(const Problem& problem, const PlanningContext& context) = 0;

 protected:
  ParameterSet params_;
};

}  // namespace cipher

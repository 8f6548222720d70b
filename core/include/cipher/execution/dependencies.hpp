#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <vector>

#include "cipher/model/plan.hpp"
#include "cipher/model/problem.hpp"
#include "cipher/validate/validate.hpp"

namespace cipher {

/// The execution dependencies of a solved `plan` of `problem`. Each robot's step k sweeps the
/// segment from its state k to state k + 1 (a wait: a point), with the footprint's bounding disk.
/// For two steps of different robots whose swept disks touch, the one the plan takes first
/// (lower step index) must be finished before the other starts; for two such steps at the same
/// index (robots following each other), an order that keeps the waiting robot clear of the
/// moving one (leader first), else a coupling; orders at one index that would wait in a circle
/// become couplings too. Only the steps where the order increases are listed (the others follow).
/// Proof sketch in the source. Throws std::invalid_argument if `plan` has another robot count.
ExecutionDependencies deriveDependencies(const Problem& problem, const Plan& plan);

/// deriveDependencies(problem, next), entry for entry, for a plan `next` that continues
/// `previous` from its step `firstStep` (a replan, docs/FORMATS.md "Replanned plans": t0 / dt),
/// reusing `previousDeps` = deriveDependencies of `previous` for a problem whose robots have the
/// bounding radii `previousRadii`. Robots whose positions in `next` are those of `previous` from
/// `firstStep` on (with the same radius) are kept: their pairs' dependencies are the previous
/// ones from t0 on, shifted; only pairs with another robot are derived (and the few kept pairs
/// whose same-index orders change, see the source). `previousIndex`: per robot of `next`, its
/// index in `previous` (-1: it joined); empty when the fleet is the same. Passing dependencies
/// of another plan gives wrong ones. Throws std::invalid_argument when the sizes do not fit.
ExecutionDependencies deriveReplanDependencies(const Problem& problem, const Plan& next, const Plan& previous,
                                               const ExecutionDependencies& previousDeps,
                                               const std::vector<double>& previousRadii,
                                               std::size_t firstStep,
                                               const std::vector<int>& previousIndex = {});

/// Each robot's bounding radius (what the dependencies are derived with).
std::vector<double> boundingRadii(const Problem& problem);

/// Random stops while executing a plan.
struct DelaySettings {
  double stopProbability = 0.02;  ///< per robot and time step, the chance to stop (if not stopped)
  int maxStopSteps = 50;          ///< a stop lasts 1 to this many time steps (uniform)
  std::uint64_t seed = 1;
};

struct Execution {
  std::vector<Trajectory> trajectories;  ///< what each robot did, one state per time step (no actions)
  std::size_t steps = 0;                 ///< time steps until every robot arrived
  std::size_t stopped = 0;               ///< robot-steps spent in random stops
  std::size_t waited = 0;                ///< robot-steps spent waiting for a dependency
  bool deadlock = false;                 ///< no robot could move while none was stopped (never expected)
};

/// The rule every executor of a plan follows (simulateExecution, cipher-bench lifelong): from each
/// robot's progress q (the state it is at), a robot that is not done and not stopped takes its
/// next planned step when its dependencies hold and its coupled partners take theirs too.
class ExecutionSchedule {
 public:
  ExecutionSchedule(const Plan& plan, const ExecutionDependencies& deps);
  std::size_t robots() const { return last_.size(); }
  /// The robot's last state index: it is done at it.
  std::size_t last(std::size_t robot) const { return last_[robot]; }
  /// One time step: `moving` says who steps (each moves from q to q + 1), robots `stopped` hold.
  /// Returns whether any robot moved.
  bool advance(std::vector<std::size_t>& q, const std::vector<char>& stopped,
               std::vector<char>& moving) const;

 private:
  struct Wait {
    int after = 0;
    std::size_t reached = 0;
  };
  std::vector<std::size_t> last_;
  std::vector<std::multimap<std::size_t, Wait>> waitsFor_;  // per robot, by step
  std::vector<std::multimap<std::size_t, int>> partners_;   // per robot, by step
};

/// Executes `plan` with random stops (`delays`): each time step, every robot that is not stopped
/// takes its next planned step if its dependencies hold and its coupled partners take theirs too,
/// else it holds its state. Deterministic for a seed.
Execution simulateExecution(const Plan& plan, const ExecutionDependencies& deps, const DelaySettings& delays);

/// `problem` with every robot type checked by its geometry only (no dynamics, any speed), for
/// validating executed trajectories (stops break the dynamics; the footprints are what matter).
Problem geometryOnly(const Problem& problem);

/// What the robots did in `run` (an execution of `plan`, a plan of `problem`), checked by the
/// validator against geometryOnly(problem): footprints, continuous in time.
ValidationReport validateExecution(const Problem& problem, const Plan& plan, const Execution& run);

}  // namespace cipher

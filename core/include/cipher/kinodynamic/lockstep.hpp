#pragma once

#include <optional>
#include <string>
#include <vector>

#include "cipher/model/plan.hpp"
#include "cipher/model/problem.hpp"

namespace cipher::kino {

/// Whether a robot of `type` can follow every geometric motion of its footprint with actions:
/// a disk first-order unicycle (it turns on the spot, and drives backwards where it may) or a
/// disk single integrator (any straight step within its speed limit).
bool followsGeometricMotion(const RobotType& type);

/// Whether every robot of `problem` does (followsGeometricMotion).
bool followsGeometricMotion(const Problem& problem);

struct LockstepOptions {
  double dt = 0.1;
  /// Turn each unicycle to its goal heading at the end (all together, as every other turn).
  bool goalYaw = false;
};

/// A collision-free geometric plan of `problem` (positions every dt, straight between samples,
/// as the validator reads it) realised with actions, the robots in lockstep: before a time step
/// in which some unicycle drives in a direction it does not face, every robot holds its position
/// while each such unicycle turns on the spot onto that direction (or its opposite, driving
/// backwards, when its speed bounds allow it and that turn is shorter), all of them in the same
/// number of steps (the longest turn's at the type's turn rate), each at its own constant rate; then
/// every robot takes its geometric step. The positions over time are the geometric plan's with
/// pauses inserted at the same times for everyone, so the pairwise clearance is the geometric
/// plan's; every state is the type's propagator applied to the one before and its action, and the
/// speeds are the geometric plan's, inside the type's bounds. Single integrators hold still during
/// the turns. Trailing rest steps are dropped. An explanation, not a plan, if a robot's type does
/// not followsGeometricMotion or a geometric step is faster than its type allows.
struct Lockstep {
  std::vector<Trajectory> trajectories;
  std::string error;   ///< empty on success
  int turnPauses = 0;  ///< time steps of the geometric plan preceded by turns
};
Lockstep inLockstep(const Problem& problem, const std::vector<Trajectory>& geometric,
                    const LockstepOptions& options);

}  // namespace cipher::kino

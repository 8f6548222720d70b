#pragma once

#include <functional>

#include "cipher/guided/guided_path.hpp"
#include "cipher/planning/planner.hpp"

namespace cipher {

struct PrioritizedSettings {
  double dt = 0.1;              ///< plan time step
  double clearance = 0.02;      ///< extra distance kept from obstacles and robots
  double rrtRange = 0.0;        ///< RRT-Connect step; 0 lets OMPL choose
  double robotTimeLimit = 5.0;  ///< seconds of RRT-Connect per robot and attempt
  double simplifyTime = 0.1;    ///< seconds of path simplification per robot
  int maxRestarts = 1000;       ///< priority reorderings before giving up
  int horizonFactor = 4;        ///< the space-time search looks this many path-lengths ahead

  /// Declares these settings as parameters of `params` (names: dt, clearance, rrt_range, ...).
  void declare(ParameterSet& params);

  /// RRT-Connect options from these settings, guided by `guide` (null: unguided).
  PathPlanningOptions pathOptions(const RegionGuide* guide) const;
  /// Longest path-sample spacing robot `r` covers in one time step (just under v_max * dt).
  double maxStep(const Robot& r) const { return r.type->maxSpeed * dt * (1.0 - 1e-9); }
};

/// The region guide for a robot's path, or null for unguided sampling.
using GuideProvider = std::function<const RegionGuide*(int robot)>;

/// Prioritized planning: robots in priority order, each given a geometric path by OMPL's
/// RRT-Connect (boxes, plus the goals of robots already planned and the starts of those still to
/// come; region-guided when `guides` gives a guide), then time-parameterized by a space-time
/// search along the path so that it avoids, at every instant, every earlier robot's trajectory
/// and its resting position after arrival. When a robot cannot be placed, it moves to the front
/// of the order and planning restarts, up to `settings.maxRestarts` times or the deadline.
/// `order` is the initial priority order (empty = index order).
///
/// `keep` (empty, or one pointer per robot) gives robots whose trajectories are already known and
/// collision-free among each other: the first attempt places them first, unchanged, and plans
/// only the others (in `order`) around them. If that attempt fails, the robot that could not be
/// placed goes to the front and every robot is planned afresh, as above. In that first attempt
/// each robot's space-time search expands at most `keptAttemptExpansions` states (kept robots
/// did not make room for the others, so a robot may be trapped; better to fail fast and start
/// afresh than to search the whole horizon).
PlannerOutput planPrioritized(const Problem& problem, const PlanningContext& context,
                              const PrioritizedSettings& settings, const GuideProvider& guides = {},
                              std::vector<int> order = {}, const std::vector<const Trajectory*>& keep = {},
                              std::size_t keptAttemptExpansions = 300000);

}  // namespace cipher

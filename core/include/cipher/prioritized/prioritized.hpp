#pragma once

#include <functional>

#include <optional>
#include <string>
#include <vector>

#include "cipher/guided/guided_path.hpp"
#include "cipher/motion/motion_model.hpp"
#include "cipher/motion/time_parameterization.hpp"
#include "cipher/planning/planner.hpp"

namespace cipher {

/// Prioritized planning's settings: the planner's own, and how every robot moves (MotionModel).
struct PrioritizedSettings {
  MotionSettings motion;        ///< dt, kinodynamic, goal heading and tolerance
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
  /// How robot `r` moves under these settings.
  MotionModel motionOf(const Robot& r) const { return MotionModel(r, motion); }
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

/// What placing one robot gave: its trajectory, or why it could not be placed.
struct RobotPlacement {
  std::optional<Trajectory> trajectory;  ///< nothing: the robot could not be placed
  std::string failure;                   ///< why not, e.g. "robot 3: ..." (the restart messages quote it)
  bool report = true;                    ///< emit a RobotPlanned event (false: e.g. a kept trajectory)
};

/// Places the robot at `position` of the priority order `order` in attempt `attempt` (0: the
/// first) around `placed`, the trajectories of the robots before it in the order.
using PlaceRobot = std::function<RobotPlacement(int attempt, const std::vector<int>& order,
                                                std::size_t position, const std::vector<MovingDisk>& placed)>;

/// The priority-restart loop of prioritized planning (planPrioritized, kino-decoupled-rrt). Each
/// attempt places the robots one by one in `order` with `place`, emitting a RobotPlanned event for
/// each (timed around `place`). When a robot cannot be placed it moves to the front of the order,
/// the others keep their sequence, a Message "<failure>; restarting with robot <r> first" is
/// emitted and the next attempt starts afresh, up to `maxRestarts` restarts. Returns Solved with
/// one trajectory per robot; Timeout or Cancelled ("stopped after N priority restarts; last
/// failure: ...") once the context's stop condition fires (a placement that fails after it fired
/// is no failure); otherwise Failed ("gave up after N priority restarts; last failure: ...").
/// stats["restarts"] is the number of restarts made; `name` prefixes the debug log. `order`
/// must list every robot (std::invalid_argument otherwise). The output's dt is left as it is.
PlannerOutput runPriorityRestarts(const Problem& problem, const PlanningContext& context,
                                  std::vector<int> order, int maxRestarts, const std::string& name,
                                  const PlaceRobot& place);

}  // namespace cipher

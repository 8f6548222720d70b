#pragma once

// Kinodynamic planning with OMPL's control-based planners (SST, RRT, KPIECE1): trajectories
// whose every action integrates, with the robot type's own propagator, to the next state.

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "cipher/model/plan.hpp"
#include "cipher/model/problem.hpp"
#include "cipher/motion/time_parameterization.hpp"
#include "cipher/planning/stop_condition.hpp"

namespace cipher::kino {

/// The OMPL control planner that grows the tree.
enum class ControlPlannerKind { Sst, Rrt, Kpiece1 };

/// "sst", "rrt", "kpiece".
const char* toString(ControlPlannerKind kind);
std::optional<ControlPlannerKind> parseControlPlanner(std::string_view name);
/// Every name parseControlPlanner() accepts.
std::vector<std::string> controlPlannerNames();

/// Draws a position (e.g. from a robot's region path) with the random numbers `uniform01` gives
/// (uniform in [0, 1)), so that the planner's stream stays the only source of randomness.
using PositionSampler = std::function<Eigen::Vector2d(const std::function<double()>& uniform01)>;

struct ControlPlanningOptions {
  double dt = 0.1;                     ///< propagation step: every control lasts a whole number of them
  double goalTolerance = 0.1;          ///< position distance of the final rest state to the goal
  std::optional<double> yawTolerance;  ///< also require the goal yaw (types with a yaw); none: any yaw
  double goalBias = 0.05;              ///< probability of sampling the goal
  int minSteps = 1;                    ///< control duration, in steps of dt
  int maxSteps = 20;
  ControlPlannerKind planner = ControlPlannerKind::Sst;
  double clearance = 0.02;  ///< extra distance kept from obstacles and other robots (m)
  /// Latest time a tree state may have (s); 0 = automatic (the moving obstacles' last motion plus
  /// a few times the straight-line travel time at top speed).
  double horizon = 0.0;
  /// A state within this distance (m) of the goal tries to steer there and stop (brake, turn,
  /// drive, brake); the tree's state counts as reaching the goal only if that manoeuvre and the
  /// rest after it, for ever, are collision-free.
  double connectRadius = 5.0;
  /// Weight of time (per second) in the state-space distance, so that waiting states differ from
  /// moving ones; unused (0) when there are no moving obstacles.
  double timeWeight = 0.05;
  double velocityWeight = 0.5;  ///< weight of the velocity components in the distance
  double sstSelectionRadius = 0.5;
  double sstPruningRadius = 0.2;
  double kpieceCellSize = 1.0;  ///< KPIECE1's projection cell (m)
  int controlSamples = 5;       ///< RRT: controls tried per extension, the best kept
  /// Region bias: with probability `biasShare` the state sampler takes its position from
  /// `positionSampler` (robot 0 only), otherwise uniformly from the workspace.
  PositionSampler positionSampler;
  double biasShare = 0.5;
  std::uint64_t seed = 1;  ///< same seed, same options and inputs: same trajectories
};

struct ControlPlanningResult {
  bool solved = false;
  /// One per robot when solved: states every dt from the start, actions (one fewer), ending at
  /// rest within the tolerance of the goal.
  std::vector<Trajectory> trajectories;
  std::string message;           ///< why not, when not solved
  bool stopped = false;          ///< the stop condition ended the search
  double seconds = 0.0;          ///< wall time of the search
  std::size_t propagations = 0;  ///< propagation steps the search took (its work)
};

/// Plans one robot with an OMPL control planner over (its state, time): workspace, boxes (its
/// bounding disk), the type's state bounds, and `others` as moving obstacles at every instant
/// (each resting at its last state for ever), controls within the type's action bounds, integrated
/// with `RobotType::propagate` in steps of exactly `options.dt`. Only exact solutions count; the
/// trajectory ends with a manoeuvre that brings the robot to rest within the tolerance of its goal.
/// Never throws for planning failures; returns promptly when `stop` fires.
ControlPlanningResult planControl(const Workspace& workspace, const Robot& robot,
                                  const std::vector<MovingDisk>& others,
                                  const ControlPlanningOptions& options, const StopCondition& stop);

/// The same for several robots at once in their composite state space (all moving at once, one
/// shared clock), every pair kept apart at every instant. Practical for a few robots only.
ControlPlanningResult planControlJoint(const Workspace& workspace, const std::vector<Robot>& robots,
                                       const std::vector<MovingDisk>& others,
                                       const ControlPlanningOptions& options, const StopCondition& stop);

/// Whether planControl can bring robots of this type to rest at a goal: its dynamics family
/// (RobotType::dynamics) has the steering primitives of kino::followPolyline (kino::hasPrimitives).
bool canPlan(const RobotType& type);

}  // namespace cipher::kino

#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <vector>

#include "cipher/model/plan.hpp"
#include "cipher/planning/stop_condition.hpp"

namespace cipher {

/// A robot that has already been given a trajectory, as a moving obstacle.
struct MovingDisk {
  const Trajectory* trajectory = nullptr;
  double radius = 0.0;
};

/// Splits each segment of `polyline` into equal pieces no longer than `maxStep`, keeping every
/// vertex, so that consecutive samples never cut a corner of the path.
std::vector<Eigen::Vector2d> discretizePolyline(const std::vector<Eigen::Vector2d>& polyline, double maxStep);

struct VelocityTuningOptions {
  double dt = 0.1;
  double clearance = 0.02;
  int horizonFactor = 4;
  /// Weight of the distance-to-go in the search's priority: 1 finds the earliest arrival, more
  /// trades arrival time for far fewer expansions.
  double heuristicWeight = 1.0;
  /// Give up after this many expanded states (0 = no limit). A count, not a time, so that a
  /// bounded search still gives the same answer on every machine.
  std::size_t maxExpansions = 0;
};

/// Space-time search along a fixed path (samples at most v_max * dt apart): at each time step the
/// robot advances one sample, waits, or backs up one, so that it never comes closer than the sum
/// of radii (plus clearance) to any `others` at any instant, including while they rest at their
/// goals, and can rest at the end of the path for ever. Returns the trajectory (it begins with
/// `startState` exactly; the yaw component, if any, follows the direction of travel), or nothing
/// if no schedule exists within the horizon or the stop condition fires.
std::optional<Trajectory> tuneVelocity(const std::vector<Eigen::Vector2d>& samples, double radius,
                                       const Eigen::VectorXd& startState, int yawIndex,
                                       const std::vector<MovingDisk>& others,
                                       const VelocityTuningOptions& options, const StopCondition& stop);

}  // namespace cipher

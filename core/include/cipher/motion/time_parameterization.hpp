#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <vector>

#include "cipher/model/plan.hpp"
#include "cipher/planning/stop_condition.hpp"

namespace cipher {

/// The positions of a trajectory step by step, with what the space-time search needs to know
/// about them, computed once. Planners that re-time many robots against the same others keep one
/// per robot instead of letting every search convert the trajectory again.
struct PositionTrack {
  std::vector<Eigen::Vector2d> positions;        ///< one per state; rests at the last for ever
  Eigen::Vector2d lo = Eigen::Vector2d::Zero();  ///< bounding box of the positions
  Eigen::Vector2d hi = Eigen::Vector2d::Zero();
  double maxStep = 0.0;       ///< longest move between consecutive states
  std::size_t restsFrom = 0;  ///< first state from which the position never changes
  /// Bounding boxes of the positions in consecutive chunks of kChunk states.
  static constexpr std::size_t kChunk = 32;
  std::vector<Eigen::Vector2d> chunkLo;
  std::vector<Eigen::Vector2d> chunkHi;

  PositionTrack() = default;
  /// The trajectory's positions from state `fromStep` on (the last one when it ends before):
  /// position k of the track is the trajectory's at step fromStep + k, as seen by a search that
  /// starts at that step.
  explicit PositionTrack(const Trajectory& trajectory, std::size_t fromStep = 0);
};

/// A robot that has already been given a trajectory, as a moving obstacle. `track`, when set,
/// must describe `trajectory` (or stand in for it) and saves the search from converting it.
struct MovingDisk {
  const Trajectory* trajectory = nullptr;
  double radius = 0.0;
  const PositionTrack* track = nullptr;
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
  /// Empty, or one step per sample: the robot may not advance onto sample i before step
  /// notBefore[i] (non-decreasing). Phase 3 of CIPHER uses it to follow the region schedule.
  std::vector<std::size_t> notBefore;
  /// Empty, or one flag per sample: the robot may wait only on samples whose flag is set (a
  /// robot with velocity states can wait only where it is at rest).
  std::vector<char> canWait;
  /// Whether the robot may back up one sample.
  bool allowBackUp = true;
};

/// Space-time search along a fixed path (samples at most v_max * dt apart): at each time step the
/// robot advances one sample, waits, or backs up one, so that it never comes closer than the sum
/// of radii (plus clearance) to any `others` at any instant, including while they rest at their
/// goals, and can rest at the end of the path for ever. Returns the trajectory (it begins with
/// `startState` exactly; the yaw component, if any, follows the direction of travel), or nothing
/// if no schedule exists within the horizon or the stop condition fires.
/// The schedule behind tuneVelocity: the sample the robot is on at each time step (starting at
/// 0 and ending on the last sample, from where it can rest for ever).
std::optional<std::vector<std::size_t>> tuneSchedule(const std::vector<Eigen::Vector2d>& samples,
                                                     double radius, const std::vector<MovingDisk>& others,
                                                     const VelocityTuningOptions& options,
                                                     const StopCondition& stop);

std::optional<Trajectory> tuneVelocity(const std::vector<Eigen::Vector2d>& samples, double radius,
                                       const Eigen::VectorXd& startState, int yawIndex,
                                       const std::vector<MovingDisk>& others,
                                       const VelocityTuningOptions& options, const StopCondition& stop);

}  // namespace cipher

#pragma once

// Continuous-time conflict detection between disk robots following time-stamped trajectories
// (CIPHER phase 4). Plan semantics as in docs/FORMATS.md: state k is the pose at time k * dt,
// motion between consecutive states is straight at constant speed, and a robot rests at its last
// state for ever after it.

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "cipher/model/plan.hpp"

namespace cipher {

/// First instant of one contact episode between two robots.
struct Conflict {
  int robotA = -1;  ///< index into the trajectory vector; robotA < robotB
  int robotB = -1;
  /// Interval of the first contact: it happens in [step * dt, (step + 1) * dt] (0 for robots that
  /// overlap at t = 0). May exceed a robot's last state index when that robot is resting.
  int step = 0;
  double time = 0.0;                                    ///< seconds
  Eigen::Vector2d position = Eigen::Vector2d::Zero();   ///< midpoint of the two centres at first contact
  Eigen::Vector2d positionA = Eigen::Vector2d::Zero();  ///< centre of robotA at first contact
  Eigen::Vector2d positionB = Eigen::Vector2d::Zero();  ///< centre of robotB at first contact
};

struct ConflictQuery {
  double dt = 0.0;      ///< seconds between states; required (finite, > 0)
  double margin = 0.0;  ///< extra separation required beyond r_a + r_b (may be negative, a tolerance)
  std::size_t maxConflicts = SIZE_MAX;  ///< keep only the earliest this many conflicts
  /// true: only the earliest contact of each pair; false: the first instant of every contact episode
  /// (a pair that separates and touches again is reported again).
  bool firstPerPair = true;
};

/// Every pair of robots whose disks come closer than r_a + r_b + margin at any instant (continuous
/// in time, exact per interval), including while one or both rest after their last state and for
/// single-state trajectories. A null pointer or an empty trajectory is an absent robot. Robot
/// indices are positions in `trajectories`; `radii` is parallel to it. Sorted by
/// (time, robotA, robotB). Uses a per-step uniform spatial hash as broad phase, ~O(n * T) for
/// spread-out robots.
/// Throws std::invalid_argument if radii.size() != trajectories.size(), a radius is negative or not
/// finite, dt or margin is not finite, dt <= 0, or a state has fewer than two (or non-finite) position
/// components.
std::vector<Conflict> findConflicts(const std::vector<const Trajectory*>& trajectories,
                                    const std::vector<double>& radii, const ConflictQuery& query);

/// Same as findConflicts restricted to the pairs that involve `robot` (empty if it is absent or out
/// of range). O(n * T) with cheap bounding-box rejection.
std::vector<Conflict> conflictsWith(int robot, const std::vector<const Trajectory*>& trajectories,
                                    const std::vector<double>& radii, const ConflictQuery& query);

/// The earliest conflict of findConflicts (ties broken by robot indices), if any.
std::optional<Conflict> firstConflict(const std::vector<const Trajectory*>& trajectories,
                                      const std::vector<double>& radii, const ConflictQuery& query);

/// Pointers to every element of `trajectories`, for the functions above.
std::vector<const Trajectory*> trajectoryPointers(const std::vector<Trajectory>& trajectories);

}  // namespace cipher

#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "cipher/model/problem.hpp"
#include "cipher/ompl/ompl_support.hpp"
#include "cipher/planning/stop_condition.hpp"

namespace cipher {

/// Where a robot's region path says it should go: the cells in visiting order. Samples are drawn
/// inside them with probability `bias` (cells later on the path no less often than earlier
/// ones), and anywhere in the workspace otherwise, so the planner is never confined.
struct RegionGuide {
  std::vector<Eigen::AlignedBox2d> cells;
  double bias = 0.7;
};

struct PathPlanningOptions {
  double clearance = 0.02;             ///< kept from obstacles and static disks
  double range = 0.0;                  ///< RRT-Connect step; 0 lets OMPL choose
  double simplifyTime = 0.1;           ///< seconds of OMPL path simplification
  const RegionGuide* guide = nullptr;  ///< bias sampling toward these cells; null = uniform
  /// RRT-Connect iterations at most (0 = until `stop`): a budget that gives the same answer on
  /// every machine and under any load, for attempts that are expected to fail often.
  std::size_t maxIterations = 0;
};

/// Whether a static disk at `center` of `radius` comes within `clearance` of `self`'s bounding
/// disk at its start or goal: such a disk would make every path impossible, so the planners
/// leave it out of the disks a path keeps off.
bool touchesEndpoints(const Robot& self, const Eigen::Vector2d& center, double radius, double clearance);

/// A collision-free polyline for one disk robot from `start` to `goal` among the workspace's boxes
/// and `staticDisks`, planned with OMPL's RRT-Connect (region-guided when `options.guide` is set)
/// and simplified with OMPL's PathSimplifier. Only exact solutions count. Empty when none is
/// found before `stop` fires.
std::optional<std::vector<Eigen::Vector2d>> planDiskPath(
    const Workspace& ws, double radius, const Eigen::Vector2d& start, const Eigen::Vector2d& goal,
    const std::vector<omplx::DiskSet::StaticDisk>& staticDisks, const PathPlanningOptions& options,
    std::uint64_t seed, const StopCondition& stop);

/// A polyline with few vertices along `positions` (e.g. a trajectory's positions, one per time
/// step) for a disk of `radius` among the workspace's boxes, kept `clearance` away: greedy string
/// pulling, from each kept vertex straight to the last of the following positions up to which
/// every straight segment from it is collision-free (exact disk checks, no randomness). The first
/// and last positions are kept exactly. Empty when `positions` has fewer than two entries or a
/// segment between two consecutive positions is itself not collision-free.
std::optional<std::vector<Eigen::Vector2d>> reducePolyline(const Workspace& ws, double radius,
                                                           double clearance,
                                                           const std::vector<Eigen::Vector2d>& positions);

}  // namespace cipher

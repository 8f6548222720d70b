#pragma once

// Glue between Cipher and OMPL: deterministic seeding, termination conditions, logging, and the
// exact disk validity / motion checks shared by the sampling-based planners.

#include <ompl/base/MotionValidator.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "cipher/geometry/obstacle_index.hpp"
#include "cipher/model/problem.hpp"
#include "cipher/planning/stop_condition.hpp"

namespace cipher::omplx {

/// Routes OMPL's console messages to spdlog (debug level and up), once per process.
void installLogBridge();

/// An OMPL termination condition that polls a Cipher StopCondition.
ompl::base::PlannerTerminationCondition toOmpl(const StopCondition& stop);
/// The same, also true after `maxIterations` evaluations (a planner evaluates it once per
/// iteration; 0 = no such bound): a budget that gives the same answer on every machine.
ompl::base::PlannerTerminationCondition toOmpl(const StopCondition& stop, std::size_t maxIterations);

/// A real vector space of `2 * k` dimensions: k planar positions, each within the workspace.
std::shared_ptr<ompl::base::RealVectorStateSpace> makePositionSpace(const Workspace& ws, int k);

/// Makes a sampler for `space` whose random stream starts from `seed`.
using SamplerFactory =
    std::function<ompl::base::StateSamplerPtr(const ompl::base::StateSpace* space, std::uint_fast32_t seed)>;

/// Makes every sampler of `space` draw from a stream fixed by `seed` (OMPL's default samplers
/// share a process-wide seed sequence, which is neither per-request nor thread-independent).
/// `factory` builds the samplers (default: uniform real-vector sampling).
void seedSamplers(ompl::base::StateSpace& space, std::uint64_t seed, SamplerFactory factory = {});

/// RRT-Connect whose own random choices follow `seed`.
class SeededRRTConnect : public ompl::geometric::RRTConnect {
 public:
  SeededRRTConnect(const ompl::base::SpaceInformationPtr& si, std::uint64_t seed);
};

/// PathSimplifier whose random choices follow `seed`.
class SeededPathSimplifier : public ompl::geometric::PathSimplifier {
 public:
  SeededPathSimplifier(const ompl::base::SpaceInformationPtr& si, std::uint64_t seed);
};

/// k disks moving together in a 2k-dimensional position space (k = 1 for one robot, k = n for
/// the composite space). A state is valid when every disk is inside the workspace, clear of every
/// box and every static disk by `clearance`, and every pair of moving disks is apart by the sum
/// of their radii plus `clearance`. Motions are straight lines in the composite space (each disk
/// moves linearly over the same parameter) and are checked exactly, not by sampling.
class DiskSet {
 public:
  struct StaticDisk {
    Eigen::Vector2d center;
    double radius;
  };

  DiskSet(const Workspace& ws, std::vector<double> radii, double clearance);

  /// The disks every robot keeps clear of; bucketed by centre in a uniform grid, so a check looks
  /// only at the disks near it (thousands of disks cost what a few do).
  void setStaticDisks(std::vector<StaticDisk> disks);
  const std::vector<StaticDisk>& staticDisks() const { return staticDisks_; }

  int count() const { return static_cast<int>(radii_.size()); }
  bool valid(const double* q) const;
  bool motionValid(const double* a, const double* b) const;

 private:
  const Workspace& ws_;
  geometry::ObstacleIndex obstacles_;
  std::vector<double> radii_;
  double clearance_;
  /// Calls f(disk) for every static disk whose centre lies within `reach` of the box [lo, hi]
  /// (and possibly a few more); f returns false to stop. Returns false if f did.
  template <typename F>
  bool forStaticDisksNear(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, double reach, F&& f) const;

  std::vector<StaticDisk> staticDisks_;
  double maxStaticRadius_ = 0.0;
  double gridCell_ = 1.0;
  Eigen::Vector2d gridOrigin_ = Eigen::Vector2d::Zero();
  int gridNx_ = 0;
  int gridNy_ = 0;
  std::vector<std::size_t> gridStart_;  ///< disks of cell c: gridDisks_[gridStart_[c] .. gridStart_[c + 1])
  std::vector<std::size_t> gridDisks_;
};

/// Installs `disks` as the validity checker and the (exact) motion validator of `si`.
void useDiskSet(const ompl::base::SpaceInformationPtr& si, std::shared_ptr<const DiskSet> disks);

/// The states of a geometric path as 2k-vectors.
std::vector<Eigen::VectorXd> pathStates(const ompl::geometric::PathGeometric& path, int dimension);

}  // namespace cipher::omplx

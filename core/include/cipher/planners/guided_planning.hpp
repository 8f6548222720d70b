#pragma once

// Phase 3 of CIPHER: every robot planned alone, guided by its region path.

#include <Eigen/Core>
#include <atomic>
#include <cstddef>
#include <optional>
#include <vector>

#include "cipher/guided/guided_path.hpp"
#include "cipher/kinodynamic/control_planner.hpp"
#include "cipher/model/problem.hpp"
#include "cipher/ompl/ompl_support.hpp"
#include "cipher/planning/planner.hpp"
#include "cipher/prioritized/prioritized.hpp"
#include "cipher/regions/region_plan.hpp"
#include "cipher/resolution/conflict_resolver.hpp"

namespace cipher {

/// Each robot alone, region-guided: a guided RRT-Connect path (first a short attempt that keeps
/// off the other robots' starts and goals), followed with the robot's motion (at will, or its
/// primitives) and timed along the region schedule; or, for kino-cipher with
/// guided_planner=control, an OMPL control planner whose sampler is biased toward the region
/// path (falling back to the primitives for a robot it fails). The results go to the resolver
/// (ConflictResolver::setPlan), which phases 4-5 work on.
class GuidedPlanning {
 public:
  /// `regionStep`: one MAPF step of the region schedule in times to cross a cell at top speed
  /// (0 = top speed throughout); `control`: the control planner to use, none for primitives.
  GuidedPlanning(const Problem& problem, const PlanningContext& context, const PrioritizedSettings& settings,
                 const RegionPlan& regions, double regionStep, bool avoidEndpoints,
                 std::optional<kino::ControlPlannerKind> control)
      : problem_(problem),
        context_(context),
        settings_(settings),
        regions_(regions),
        dec_(*regions.decomposition),
        regionStep_(regionStep),
        avoidEndpoints_(avoidEndpoints),
        control_(control) {}

  /// Every robot, on `threads` threads. Each robot's path and timing depend only on its own seed,
  /// so the plans are the same for any number of threads; the RobotPlanned events come in robot
  /// order once all are done (or up to the first robot that could not be planned). False when a
  /// robot could not be planned.
  bool planAll(ConflictResolver& resolver, int threads);
  /// The same for `robots` only (the others keep what the resolver holds for them, e.g. a
  /// replan's kept trajectories); the RobotPlanned events in the order of `robots`.
  bool plan(ConflictResolver& resolver, const std::vector<int>& robots, int threads);

  bool usesControl() const { return control_.has_value(); }
  /// Robots whose trajectory the control planner gave, and those it failed (then planned with
  /// primitives).
  int controlPlanned() const { return controlPlanned_.load(); }
  int controlFallbacks() const { return controlFallbacks_.load(); }

 private:
  PathPlanningOptions pathOptions(int robot) const;
  std::vector<omplx::DiskSet::StaticDisk> endpointDisks(int robot) const;
  bool planAlone(int robot, ConflictResolver& resolver);
  bool planAloneWithControls(int robot, ConflictResolver& resolver);
  bool planAloneWithPrimitives(int robot, ConflictResolver& resolver);
  std::vector<std::size_t> regionSchedule(int robot, const std::vector<Eigen::Vector2d>& samples) const;

  const Problem& problem_;
  const PlanningContext& context_;
  const PrioritizedSettings& settings_;
  const RegionPlan& regions_;
  const Decomposition& dec_;
  double regionStep_;
  bool avoidEndpoints_;  ///< paths keep off the other robots' starts and goals where they can
  std::optional<kino::ControlPlannerKind> control_;
  std::atomic<int> controlPlanned_{0};
  std::atomic<int> controlFallbacks_{0};
};

}  // namespace cipher

#pragma once

#include <optional>
#include <string>
#include <vector>

#include "cipher/prioritized/prioritized.hpp"
#include "cipher/regions/region_plan.hpp"
#include "cipher/resolution/conflict_resolver.hpp"

namespace cipher {

/// `cipher`: the CIPHER pipeline of ALGORITHM.md.
/// 1-2. decomposition and region MAPF (planRegions);
/// 3. every robot planned alone with region-guided RRT-Connect (first a short attempt that keeps
///    off the other robots' starts and goals, `avoid_endpoints`), then timed along its path at top
///    speed without advancing into the next cell of its region path before the MAPF step that
///    enters it (`region_step` MAPF step length in cell-crossing times; 0 = full speed throughout);
/// 4-5. conflict detection, wide re-timing of the robots in conflict (`retime_sweeps` rounds of
///    prioritized re-timing along their paths) and hierarchical repair touching only the robots
///    in conflict (ConflictResolver, core/resolution/), all within `resolution_share` of the time left
///    when phase 5 starts;
/// 5b. local composite: if at most `composite_group` robots remain in conflict, they are planned
///    jointly (composite RRT-Connect among the boxes) and the others re-timed around them; when at
///    most `early_composite_group` robots are in conflict after phase 4 and the robots cover
///    `crowd_density` of the free area (tight rooms), a short joint plan (50000 iterations) is
///    tried before phase 5;
/// 6. fallback: prioritized planning with the region guides, first keeping every robot in no
///    remaining conflict and planning only the others around them, then (restarts) all robots;
///    then coupled RRT; each with its share of the remaining time.
/// Anytime: an attempt that fails before the deadline is followed by another with a derived seed
/// (`max_attempts`), so `failed` before the deadline means proved: robots it cannot plan, or
/// runPlanner's reachability proof.
///
/// `kino-cipher` (Motion::Kinodynamic) is the same pipeline for robots with dynamics: cells of
/// about 10 robot diameters (at least 1.8), every path followed with the type's motion primitives
/// (kino::followPolyline: turn in place, drive with a bounded speed profile), waiting only where
/// the robot is at rest, so every trajectory carries actions that obey the dynamics; the
/// composite fallback is `kino-coupled-rrt`.
///
/// `guided_planner` chooses kino-cipher's phase 3: `primitives` (the default) is the guided
/// RRT-Connect path followed with motion primitives as above; `control` plans each robot alone
/// with an OMPL control planner (kino::planControl, `control_planner` = rrt | sst | kpiece) whose
/// state sampler draws positions in the robot's region path with probability `guide_bias`
/// (sampleGuided), within `robot_time_limit`, falling back to `primitives` for that robot when
/// it finds nothing. Control trajectories keep the planner's own pace: the region schedule
/// (`region_step`) applies to the primitives only. The robot's geometric path for phases 4-5 (re-timings
/// follow it with primitives) is the control trajectory's positions reduced by string pulling
/// (reducePolyline).
class CipherPlanner : public Planner {
 public:
  enum class Motion { Geometric, Kinodynamic };
  explicit CipherPlanner(Motion motion = Motion::Geometric);
  std::string name() const override { return motion_ == Motion::Kinodynamic ? "kino-cipher" : "cipher"; }
  bool supports(const RobotType& type) const override;
  bool kinodynamic() const override { return motion_ == Motion::Kinodynamic; }
  PlannerOutput solve(const Problem& problem, const PlanningContext& context) override;

 private:
  /// One attempt of the pipeline with the context's seed (problems solve() has checked: every
  /// robot supported, none without motion primitives).
  PlannerOutput solveOnce(const Problem& problem, const PlanningContext& context);
  /// Dense problems (robots covering crowd_density of the free area; geometric robots, or
  /// kinodynamic ones that follow geometric motion, kino::followsGeometricMotion) before phase 1: the
  /// robot-wide lattice, then (at most early_composite_group robots) a short joint plan, then (at
  /// most 8) the finer lattices and the joint search. True when one of them solved it (`out`
  /// holds the plan).
  bool solveAtRobotResolution(const Problem& problem, const PlanningContext& context,
                              PlannerOutput& out) const;
  /// Phases 4-5 on the trajectories of phase 3: find the conflicts, then (a crowd) the lattice,
  /// (a few robots in a dense space) a short joint plan, and the repairs. True when no conflict
  /// remains (`conflicts` holds those left). A crowd solved on the lattice sets `out` to Solved
  /// with that plan.
  bool resolveConflicts(const Problem& problem, const PlanningContext& context, ConflictResolver& resolver,
                        const ResolutionSettings& resolution, bool dense, std::vector<Conflict>& conflicts,
                        PlannerOutput& out) const;
  /// kino-cipher: a geometric plan of the dense stages realised with actions (kino::inLockstep)
  /// and validated; false, with a message, if that fails (the pipeline runs then). cipher: true.
  bool withActions(const Problem& problem, const PlanningContext& context,
                   std::vector<Trajectory>& trajectories, PlannerOutput& out) const;
  /// Composite RRT-Connect of `robots`' robots (iteration and time bounded; `salt` derives its seed).
  PlannerOutput compositePlan(const Problem& robots, const PlanningContext& context, int iterations,
                              std::size_t salt, const StopCondition& stop) const;
  /// After phase 5: the robots in `conflicts`, if few, planned jointly by composite RRT-Connect and
  /// the others re-timed around them; true when no conflict remains (`conflicts` updated).
  /// `iterations` bounds each composite RRT-Connect (0 = its share of the time only).
  bool localComposite(const Problem& problem, const PlanningContext& context, ConflictResolver& resolver,
                      std::vector<Conflict>& conflicts, int iterations) const;
  /// In a crowd: every robot planned on a lattice of cells one robot wide (lattice::plan) and the
  /// plan validated; nothing if that fails. Statistics go to `out`.
  /// `joint`: the lattice's second stage for at most 8 robots (the finer lattice, then the joint
  /// search) instead of prioritized planning on the robot-wide lattice.
  std::optional<std::vector<Trajectory>> planOnLattice(const Problem& problem, const PlanningContext& context,
                                                       PlannerOutput& out, bool joint = false) const;
  /// Phase 6 when phase 5 left conflicts or phase 3 could not plan a robot (`planned` null):
  /// guided prioritized planning (the robots in no remaining conflict kept, at first), then the
  /// composite planner. `out` carries the statistics so far.
  PlannerOutput fallback(const Problem& problem, const PlanningContext& context, const RegionPlan& regions,
                         const std::vector<Trajectory>* planned, const std::vector<Conflict>& conflicts,
                         PlannerOutput out) const;
  /// Kinodynamic problems with a robot (`robot`, the first) whose type has no motion primitives:
  /// phases 1-2, then phase 6 with the OMPL control planners.
  PlannerOutput solveWithControls(const Problem& problem, const PlanningContext& context, int robot) const;

  Motion motion_;
  RegionSettings regions_;
  PrioritizedSettings prioritized_;
  ResolutionSettings resolution_;  ///< phase 5 (its parameters are declared on its fields)
  double fallbackShare_ = 0.7;     ///< share of the remaining time for prioritized fallback
  double resolutionShare_ = 0.35;  ///< share of the time left at phase 5 for it (the rest: fallback)
  double regionStep_ = 1.0;        ///< MAPF step of the phase 3 region schedule, in cell crossings
  bool lattice_ = true;            ///< in a crowd, phase 5 first plans on a robot-wide lattice
  int latticeExpansions_ = 20000;  ///< search states for one robot on it (more for long ways)
  bool latticeJoint_ = true;       ///< at most 8 dense robots: finer lattice, then joint search
  bool avoidEndpoints_ = true;     ///< phase 3 paths keep off the other robots' starts and goals
  int threads_ = 1;                ///< threads for one plan (phase 3 in parallel)
  int maxAttempts_ = 1000000;      ///< attempts (each with its own seed) while the deadline allows
  int compositeGroup_ = 8;         ///< robots in conflict at most for the local composite plan
  double compositeShare_ = 0.25;   ///< share of the time left for it
  int earlyCompositeGroup_ = 4;    ///< robots in conflict at most for a short joint plan before phase 5
  std::string guidedPlanner_ = "primitives";  ///< kino-cipher phase 3: primitives | control
  std::string controlPlanner_ = "rrt";        ///< guided_planner=control: rrt | sst | kpiece
};

}  // namespace cipher

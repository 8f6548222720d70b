#pragma once

// CIPHER phases 4-5: conflict detection over every robot's trajectory and the hierarchical repair
// that touches only the robots in conflict (re-timing, re-routing, refinement of the conflict
// area with a local MAPF, expansion by rings of cells until the area covers the workspace).

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <vector>

#include "cipher/conflicts/conflicts.hpp"
#include "cipher/model/plan.hpp"
#include "cipher/planning/planner.hpp"
#include "cipher/prioritized/prioritized.hpp"
#include "cipher/regions/region_plan.hpp"

namespace cipher {

struct ResolutionSettings {
  int refineLevels = 3;              ///< refinement levels at most below a coarse cell
  int refineFactor = 2;              ///< children per side when a cell is refined
  int maxRings = 1000;               ///< rings of expansion at most (the workspace bounds it anyway)
  int retimeExpansions = 300000;     ///< search states per re-timing (a count: same answer on every machine)
  int localMapfExpansions = 100000;  ///< low-level expansions per local MAPF solve (a count as well)
  int maxRepairs = 200;              ///< conflicts taken up at most
  double escalationShare = 0.25;     ///< share of the time left in phase 5 for one conflict's escalation
  int retimeSweeps = 8;              ///< wide re-timing rounds (0 = none)
  double crowdDensity = 0.02;        ///< robot density from which wide re-timing goes first
  int crowdPairs = 64;               ///< conflicting pairs from which it goes first (if more than robots)
};

struct ResolutionStats {
  int repairs = 0;      ///< conflicts taken up
  int refinements = 0;  ///< cells refined
  int expansions = 0;   ///< rings added to a repair area
  int escalations = 0;  ///< conflicts that needed refinement or expansion
  int sweeps = 0;       ///< wide re-timing rounds run
  int swept = 0;        ///< robots re-timed (or re-routed and re-timed) by them
  int continued = 0;    ///< agents of accepted escalations re-planned from their area entry
  long keptSteps = 0;   ///< states of their old trajectories those agents kept (before the entry)
};

/// Holds every robot's geometric path and trajectory and repairs their conflicts.
///
/// Wide re-timing: the robots in conflict are re-timed along their paths one after
/// another, in the order of their earliest conflict, against the robots in no conflict and those
/// re-timed before them (prioritized planning that keeps the paths; a robot that finds no schedule
/// is re-routed around the goals of the robots settled before it and the starts of those after
/// it, and re-timed). Rounds repeat on the conflicts that remain, the robots that failed first,
/// up to `retimeSweeps` rounds or until a round re-times nobody. It takes the conflicts the
/// pairwise repairs leave, except in a crowd (more conflicting pairs than robots, and either the
/// robots' disks cover `crowdDensity` of the free area or more, see robotDensity, or there are at
/// least `crowdPairs` pairs: each pairwise repair re-times against everybody), where it
/// goes first and the pairwise repairs take what it leaves.
/// Pairwise repairs: each conflict (earliest first) is repaired, touching only its two robots:
/// 1. the later robot is re-timed along its path by a space-time search against every other
///    trajectory (then the other robot); if that fails it is re-routed around the robots resting
///    on its way and re-timed;
/// 2. escalation: for rings = 0, 1, ... the area of coarse cells around the conflict cell is
///    refined (leaves below `refineLevels`, split by `refineFactor`), a local MAPF is solved in it
///    for the two robots (entry and exit leaves and steps from their current trajectories, the
///    others' occupancy of the area as fixed background), their paths are re-planned through the
///    local MAPF cells and re-timed against everybody; the area grows until it covers the
///    workspace. Time mapping of the local MAPF: one step lasts tau = (side of the smallest
///    unblocked leaf in the area) / (largest top speed of the two robots), so one MAPF move
///    crosses one leaf; trajectory step k is the position at k * tau. An agent keeps its
///    trajectory up to its state at the area entry (a moving robot with velocity states first
///    brakes to rest on the segment it drives, so the splice needs no jump), continues from there through
///    the centres of its local MAPF cells (region-guided RRT-Connect between them) and along its
///    old path after the exit, and is re-timed from that step on; only if no such schedule
///    exists is the same path re-timed from the start.
/// A repair is accepted only if the repaired robots then conflict with nobody. A pair that cannot
/// be repaired is left (for the fallback) and the next conflict is taken up.
/// The share of the free area (workspace minus boxes, overlaps counted twice) the robots'
/// bounding disks cover.
double robotDensity(const Problem& problem);

/// A crowd: more conflicting pairs than robots, and the robots cover `settings.crowdDensity` of
/// the free area or there are at least `settings.crowdPairs` pairs.
bool isCrowd(const Problem& problem, std::size_t pairs, const ResolutionSettings& settings);

class ConflictResolver {
 public:
  /// `decomposition` is refined in place by escalations; `regions` gives the robots' guides.
  ConflictResolver(const Problem& problem, const PlanningContext& context,
                   const PrioritizedSettings& settings, const RegionPlan& regions,
                   Decomposition& decomposition, ResolutionSettings resolution);
  ~ConflictResolver();
  ConflictResolver(const ConflictResolver&) = delete;
  ConflictResolver& operator=(const ConflictResolver&) = delete;

  /// Robot `robot`'s geometric path and its trajectory along it (phase 3's result).
  void setPlan(int robot, std::vector<Eigen::Vector2d> path, Trajectory trajectory);
  /// A fixed robot's trajectory is never changed by resolve or retimeAround (no re-timing,
  /// re-routing or local MAPF of it; the robots it conflicts with are repaired around it as
  /// around a moving obstacle), e.g. a kept robot of a replan that is moving where the
  /// continuation starts. setPlan still sets it.
  void setFixed(int robot, bool fixed = true);
  const std::vector<Trajectory>& trajectories() const;
  const std::vector<std::vector<Eigen::Vector2d>>& paths() const;
  std::vector<Trajectory> takeTrajectories();

  /// Every conflict among the current trajectories (phase 4), earliest first.
  std::vector<Conflict> findAll() const;

  /// Phase 5 over `conflicts` (as findAll gives them), within `phaseStop` (its share of the time
  /// limit: what is left after it belongs to the fallback). Returns the conflicts that remain.
  std::vector<Conflict> resolve(std::vector<Conflict> conflicts, const StopCondition& phaseStop);

  /// Wide re-timing of the robots in `conflicts` except those in `kept`, whose trajectories stay
  /// as they are (e.g. a group just planned jointly); the conflicts that remain.
  std::vector<Conflict> retimeAround(const std::vector<int>& kept, std::vector<Conflict> conflicts,
                                     const StopCondition& stop);

  const ResolutionStats& stats() const;

 private:
  /// Pairwise repairs of `conflicts` (earliest first); the conflicts that remain.
  std::vector<Conflict> pairwise(std::vector<Conflict> conflicts, const StopCondition& phaseStop);
  /// Wide re-timing rounds over `conflicts`; the conflicts that remain.
  std::vector<Conflict> sweeps(std::vector<Conflict> conflicts, const StopCondition& phaseStop);

  struct State;
  std::unique_ptr<State> state_;
  ResolutionStats stats_;
};

}  // namespace cipher

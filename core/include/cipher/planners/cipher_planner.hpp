#pragma once

#include "cipher/baselines/coupled_rrt.hpp"
#include "cipher/baselines/prioritized.hpp"
#include "cipher/planners/region_guidance.hpp"

namespace cipher {

/// `cipher`: the CIPHER pipeline of ALGORITHM.md.
/// 1-2. decomposition and region MAPF (planRegions);
/// 3. every robot planned alone with region-guided RRT-Connect, at full speed;
/// 4. conflict detection between every pair of trajectories, continuous in time, with a broad
///    phase;
/// 5. repair touching only the robots in conflict: the later robot of the earliest conflict is
///    re-timed along its path by a space-time search against every other trajectory (then the
///    other one), and if that fails it is re-routed around the robots resting on its path and
///    re-timed; a repair is accepted only if the repaired robot then conflicts with nobody;
///    If that fails, the repair escalates (ALGORITHM.md phase 5): for rings = 0, 1, ... the area of
///    coarse cells around the conflict cell is refined (leaves below `refine_levels`, split by
///    `refine_factor`), a local MAPF is solved inside it for the conflicting robots (entry and exit
///    leaves and steps taken from their current trajectories, the other robots' occupancy of the
///    area as fixed background), their paths are re-planned through the local MAPF cells and
///    re-timed against everybody; accepted only if no repaired robot conflicts with anybody.
///    The area grows until it covers the workspace (or `max_rings`), within `resolution_share` of
///    the time left when phase 5 starts. Time mapping of the local MAPF: one step lasts
///    tau = (side of the smallest unblocked leaf in the area) / (largest top speed of the robots
///    repaired), so one MAPF move crosses one leaf; trajectory step k is the position at k * tau.
///    Re-planned paths follow the robot's old trajectory up to the area entry, then pass through
///    the centres of its local MAPF cells (region-guided RRT-Connect between them, so that path
///    simplification cannot straighten the detour away), then the old trajectory after the exit.
/// 6. fallback: prioritized planning with the region guides, then coupled RRT, each with its share
///    of the remaining time.
class CipherPlanner : public Planner {
 public:
  CipherPlanner();
  std::string name() const override { return "cipher"; }
  PlannerOutput solve(const Problem& problem, const PlanningContext& context) override;

 private:
  RegionSettings regions_;
  PrioritizedSettings prioritized_;
  int maxRepairs_ = 200;              ///< repair attempts before falling back
  double fallbackShare_ = 0.7;        ///< share of the remaining time for prioritized fallback
  int refineLevels_ = 3;              ///< refinement levels at most below a coarse cell
  int refineFactor_ = 2;              ///< children per side when a cell is refined
  int maxRings_ = 1000;               ///< rings of expansion at most (the workspace bounds it anyway)
  double resolutionShare_ = 0.5;      ///< share of the time left at phase 5 for refinement/expansion
  int retimeExpansions_ = 300000;     ///< search states per re-timing of a robot re-planned by escalation
  int localMapfExpansions_ = 100000;  ///< single-agent search expansions per local MAPF solve
  double regionStep_ = 1.0;           ///< MAPF step of the phase 3 region schedule, in cell crossings
};

}  // namespace cipher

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
/// 6. fallback: prioritized planning with the region guides, then coupled RRT, each with its share
///    of the remaining time.
/// Still to come in phase 5 (issue 3): cell refinement with local MAPF and area expansion by rings.
class CipherPlanner : public Planner {
 public:
  CipherPlanner();
  std::string name() const override { return "cipher"; }
  PlannerOutput solve(const Problem& problem, const PlanningContext& context) override;

 private:
  RegionSettings regions_;
  PrioritizedSettings prioritized_;
  int maxRepairs_ = 200;        ///< repair attempts before falling back
  double fallbackShare_ = 0.7;  ///< share of the remaining time for prioritized fallback
};

}  // namespace cipher

#pragma once

// The warm replan's CIPHER stage: phases 2-5 of the CIPHER pipeline run on a replan's
// continuation, around the robots whose previous trajectories are kept.

#include <vector>

#include "cipher/decomposition/decomposition.hpp"
#include "cipher/planning/planner.hpp"
#include "cipher/planning/run.hpp"
#include "cipher/replanning/replan.hpp"

namespace cipher {

/// Plans the continuation `c` (every robot from the end of the commit horizon) keeping what it
/// can of the previous plan: the robots `keep` marks (keepable ones) start with their kept tails
/// (ConflictResolver::setPlan, the tail's positions as path); only the others get region paths
/// (the region MAPF on the decomposition, the kept robots left out: they are not planned, and
/// their cells over time would over-constrain a MAPF of capacity 1) and are planned by
/// region-guided planning (phase 3); then phase 4 finds the conflicts and phase 5 repairs them,
/// touching only robots in conflict, so a kept robot that a planned one now meets may be re-timed
/// or re-routed. A kept robot whose tail starts moving (a velocity-state type with a nonzero
/// velocity component at the end of the commit horizon) is never changed (fixed).
///
/// Solved when no conflict remains and the continuation passes the validator against
/// `c.afterCommit` (so a replan that takes it never fails its final check for it); otherwise
/// Failed (or Timeout / Cancelled when `context.stop` fired) with the reason, and the caller goes
/// on with its next stage. stats: warm_cipher (1), warm_cipher_planned (robots planned by phase
/// 3), warm_cipher_conflicts (after phase 4), warm_cipher_unrepaired, warm_cipher_touched (kept
/// robots whose trajectory phase 5 changed), warm_cipher_fixed, repairs, refinements, expansions,
/// and the seconds from the start to the end of phases 1-2 (warm_cipher_regions_s), of phase 3
/// (warm_cipher_guided_s, its own) and to the end of phase 5 (warm_cipher_resolved_s).
/// `dt`: the previous plan's; `kinodynamic`: follow paths with the types' motion primitives
/// (trajectories with actions). `previous`: the previous plan's refined decomposition (may be
/// null): phases 1-2 start from a copy of it when it fits (planRegions), so the cells phase 5
/// refined for that plan need not be refined again; stats warm_cipher_reused_decomposition (1 or
/// 0) and warm_cipher_leaves_start (its leaf count, or the coarse grid's). A solved output carries
/// the decomposition after phase 5 (PlannerOutput::decomposition).
PlannerOutput resolveWarm(const ContinuationProblem& c, const std::vector<char>& keep,
                          const PlanRequest& request, bool kinodynamic, double dt, PlanningContext& context,
                          const Decomposition* previous = nullptr);

/// The robots of `c` kept by `keep` whose tail starts moving: resolveWarm never changes them.
std::vector<char> movingKeptRobots(const ContinuationProblem& c, const std::vector<char>& keep);

}  // namespace cipher

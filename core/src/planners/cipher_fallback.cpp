// Phase 6 of CIPHER: the fallback chain (prioritized planning with the region guides, then the
// composite planner from the request's registry), and the kinodynamic problems that go to the
// OMPL control planners at once.

#include <fmt/format.h>

#include <memory>
#include <string>

#include "cipher/planners/cipher_planner.hpp"

namespace cipher {

PlannerOutput CipherPlanner::fallback(const Problem& problem, const PlanningContext& context,
                                      const RegionPlan& regions, const std::vector<Trajectory>* planned,
                                      const std::vector<Conflict>& conflicts, PlannerOutput out) const {
  // Phase 6: prioritized planning with the region guides, then the composite planner. Robots
  // that are in no remaining conflict keep their trajectories (they are collision-free among
  // themselves) and go first; at first only the robots still in conflict are planned around them.
  const std::size_t n = problem.robots.size();
  const bool allPlanned = planned != nullptr;
  std::vector<const Trajectory*> keep;
  int replanned = static_cast<int>(n);
  if (allPlanned) {
    keep.assign(n, nullptr);
    std::vector<char> inConflict(n, 0);
    for (const Conflict& c : conflicts) {
      inConflict[static_cast<std::size_t>(c.robotA)] = 1;
      inConflict[static_cast<std::size_t>(c.robotB)] = 1;
    }
    replanned = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (inConflict[i] != 0) {
        ++replanned;
      } else {
        keep[i] = &(*planned)[i];
      }
    }
  }
  context.emit(events::FallbackEntered{
      "prioritized", allPlanned ? fmt::format("conflicts remain after repair; re-planning the {} robot(s) in "
                                              "them around the others first",
                                              replanned)
                                : "a robot could not be planned alone"});
  out.stats["fallback"] = 1;
  PlanningContext share = context;
  share.stop = context.stop.withBudget(fallbackShare_ * context.stop.secondsLeft());
  PlannerOutput prioritized = planPrioritized(
      problem, share, prioritized_,
      [&regions](int robot) { return &regions.guides[static_cast<std::size_t>(robot)]; }, {}, keep);
  if (prioritized.status == PlanStatus::Solved || context.stop.shouldStop()) {
    prioritized.stats.insert(out.stats.begin(), out.stats.end());
    return prioritized;
  }
  const char* const compositeName = motion_ == Motion::Kinodynamic ? "kino-coupled-rrt" : "coupled-rrt";
  context.emit(events::FallbackEntered{compositeName, prioritized.reason});
  out.stats["fallback"] = 2;
  std::unique_ptr<Planner> coupled = context.createPlanner ? context.createPlanner(compositeName) : nullptr;
  if (!coupled) {
    out.status = PlanStatus::Failed;
    out.reason =
        fmt::format("prioritized fallback failed ({}) and there is no {}", prioritized.reason, compositeName);
    return out;
  }
  PlannerOutput composite = coupled->solve(problem, context);
  composite.stats.insert(out.stats.begin(), out.stats.end());
  return composite;
}

PlannerOutput CipherPlanner::solveWithControls(const Problem& problem, const PlanningContext& context,
                                               int robot) const {
  // Phases 3-5 follow geometric paths with motion primitives and re-time them; a type without
  // primitives cannot be re-timed that way. Phases 1-2 still run (their events and statistics),
  // then phase 6 plans with the OMPL control planner, prioritized (kino-decoupled-rrt), and the
  // composite one if that fails.
  RegionPlan regions = planRegions(problem, regions_, context);
  const Robot& r = problem.robots[static_cast<std::size_t>(robot)];
  const std::string why = fmt::format(
      "robot {} (type '{}') has no motion primitives: planned with the OMPL "
      "control planner",
      robot, r.type->name);
  PlannerOutput result;
  for (const char* name : {"kino-decoupled-rrt", "kino-coupled-rrt"}) {
    std::unique_ptr<Planner> planner = context.createPlanner ? context.createPlanner(name) : nullptr;
    if (!planner) continue;
    context.emit(events::FallbackEntered{name, result.reason.empty() ? why : result.reason});
    // The request's goal tolerance and heading, and this planner's step and clearance.
    ParameterSet& params = planner->params();
    params.set("goal_tolerance", fmt::format("{:.17g}", prioritized_.motion.goalTolerance));
    params.set("goal_yaw", prioritized_.motion.goalYaw ? "true" : "false");
    params.set("dt", fmt::format("{:.17g}", prioritized_.motion.dt));
    params.set("clearance", fmt::format("{:.17g}", prioritized_.clearance));
    PlanningContext share = context;
    if (std::string(name) == "kino-decoupled-rrt") {
      share.stop = context.stop.withBudget(fallbackShare_ * context.stop.secondsLeft());
    }
    result = planner->solve(problem, share);
    result.stats["mapf_solved"] = regions.mapf.solved ? 1.0 : 0.0;
    result.stats["cells"] = regions.decomposition->leafCount();
    result.stats["fallback"] = std::string(name) == "kino-decoupled-rrt" ? 1 : 2;
    if (result.status == PlanStatus::Solved || context.stop.shouldStop()) return result;
  }
  return result;
}

}  // namespace cipher

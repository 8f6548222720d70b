#include "cipher/planners/pp_rg_rrt.hpp"

#include <chrono>

namespace cipher {

PpRgRrtPlanner::PpRgRrtPlanner(bool kinodynamic) {
  prioritized_.maxRestarts = 0;
  if (kinodynamic) {
    prioritized_.motion.kinodynamic = true;
    regions_ = RegionSettings::kinodynamicDefaults();
    params_.declare("goal_yaw", prioritized_.motion.goalYaw,
                    "turn to the goal's heading at the end (default: the final heading is free)");
  }
  regions_.declare(params_);
  prioritized_.declare(params_);
}

bool PpRgRrtPlanner::supports(const RobotType& type) const {
  return prioritized_.motion.kinodynamic ? kino::hasPrimitives(type) : type.geometricSupported;
}

PlannerOutput PpRgRrtPlanner::solve(const Problem& problem, const PlanningContext& context) {
  const RegionPlan regions = planRegions(problem, regions_, context);
  const auto started = std::chrono::steady_clock::now();
  context.emit(events::PhaseStarted{"guided-planning"});
  PlannerOutput out =
      planPrioritized(problem, context, prioritized_, [&regions](int robot) -> const RegionGuide* {
        return &regions.guides[static_cast<std::size_t>(robot)];
      });
  context.emit(
      events::PhaseFinished{"guided-planning", secondsSince(started), out.status == PlanStatus::Solved});
  out.stats["mapf_solved"] = regions.mapf.solved ? 1.0 : 0.0;
  out.stats["mapf_sum_of_costs"] = regions.mapf.sumOfCosts;
  out.stats["mapf_high_level_nodes"] = static_cast<double>(regions.mapf.stats.highLevelExpanded);
  out.stats["cells"] = regions.decomposition->leafCount();
  return out;
}

}  // namespace cipher

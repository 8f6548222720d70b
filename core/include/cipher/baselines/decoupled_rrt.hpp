#pragma once

#include "cipher/planning/planner.hpp"
#include "cipher/prioritized/prioritized.hpp"

namespace cipher {

/// `decoupled-rrt`: prioritized planning (planPrioritized) with unguided RRT-Connect paths.
class DecoupledRrtPlanner : public Planner {
 public:
  DecoupledRrtPlanner() { settings_.declare(params_); }
  std::string name() const override { return "decoupled-rrt"; }
  PlannerOutput solve(const Problem& problem, const PlanningContext& context) override {
    return planPrioritized(problem, context, settings_);
  }

 private:
  PrioritizedSettings settings_;
};

}  // namespace cipher

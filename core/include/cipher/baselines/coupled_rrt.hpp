#pragma once

#include "cipher/planning/planner.hpp"

namespace cipher {

/// One RRT-Connect in the composite configuration space of all robots (OMPL compound state
/// space), robots moving simultaneously. Every composite motion is checked exactly: each robot's
/// swept disk against the obstacles and every pair's closest approach. Probabilistically complete;
/// practical only for a few robots.
class CoupledRrtPlanner : public Planner {
 public:
  CoupledRrtPlanner();
  std::string name() const override { return "coupled-rrt"; }
  PlannerOutput solve(const Problem& problem, const PlanningContext& context) override;

  struct Settings {
    double dt = 0.1;
    double clearance = 0.02;
    double rrtRange = 0.0;      ///< 0 lets OMPL choose
    double simplifyTime = 1.0;  ///< seconds of path simplification at most
    int maxIterations = 0;      ///< RRT-Connect iterations at most; 0 = until the deadline
  };

 private:
  Settings settings_;
};

}  // namespace cipher

#pragma once

#include "cipher/planning/planner.hpp"

namespace cipher {

/// Prioritized planning: robots in priority order, each given a geometric path by OMPL's
/// RRT-Connect (static obstacles, plus the goals of robots already planned and the starts of those
/// still to come), simplified with OMPL's PathSimplifier, then time-parameterized by a space-time
/// search along the path so that it avoids, at every instant, every earlier robot's trajectory and
/// its resting position after arrival. When a robot cannot be placed, it moves to the front of the
/// order and planning restarts, until the deadline.
class DecoupledRrtPlanner : public Planner {
 public:
  DecoupledRrtPlanner();
  std::string name() const override { return "decoupled-rrt"; }
  PlannerOutput solve(const Problem& problem, const PlanningContext& context) override;

  struct Settings {
    double dt = 0.1;              ///< plan time step
    double clearance = 0.02;      ///< extra distance kept from obstacles and robots
    double rrtRange = 0.0;        ///< RRT-Connect step; 0 lets OMPL choose
    double robotTimeLimit = 5.0;  ///< seconds of RRT-Connect per robot and attempt
    double simplifyTime = 0.1;    ///< seconds of path simplification per robot
    int maxRestarts = 1000;       ///< priority reorderings before giving up
    int horizonFactor = 4;        ///< the space-time search looks this many path-lengths ahead
  };
  const Settings& settings() const { return settings_; }

 private:
  Settings settings_;
};

}  // namespace cipher

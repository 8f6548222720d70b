#pragma once

// Kinodynamic baselines on OMPL's control planners (cipher::kino::planControl): trajectories with
// actions that obey each robot type's dynamics.

#include <string>

#include "cipher/kinodynamic/control_planner.hpp"
#include "cipher/planning/planner.hpp"

namespace cipher {

/// Settings shared by the kinodynamic baselines, declared as their parameters.
struct KinoBaselineSettings {
  double dt = 0.1;
  double clearance = 0.02;
  std::string planner = "rrt";  ///< sst | rrt | kpiece
  double goalBias = 0.05;
  int minSteps = 1;
  int maxSteps = 20;
  double connectRadius = 5.0;
  double timeWeight = 0.05;
  double horizon = 0.0;
  bool goalYaw = false;        ///< end facing the goal's heading (within 1e-6 rad); false: heading free
  double goalTolerance = 0.1;  ///< distance from the goal the robots may stop at (m)
  double sstSelectionRadius = 0.5;
  double sstPruningRadius = 0.2;
  double kpieceCellSize = 1.0;
  int controlSamples = 5;

  void declare(ParameterSet& params);
  /// planControl options for `seed`.
  kino::ControlPlanningOptions options(std::uint64_t seed) const;
};

/// `kino-decoupled-rrt`: prioritized kinodynamic planning. Robots in priority order, each planned
/// with planControl against the trajectories of the robots before it as moving obstacles (and,
/// on a first try, the starts of the robots after it as resting ones). When a robot cannot be
/// placed it moves to the front and planning restarts, until the stop condition or max_restarts.
class KinoDecoupledRrtPlanner : public Planner {
 public:
  KinoDecoupledRrtPlanner();
  std::string name() const override { return "kino-decoupled-rrt"; }
  bool supports(const RobotType& type) const override { return kino::canPlan(type); }
  bool kinodynamic() const override { return true; }
  PlannerOutput solve(const Problem& problem, const PlanningContext& context) override;

 private:
  KinoBaselineSettings settings_;
  double robotTimeLimit_ = 10.0;
  int maxRestarts_ = 1000;
  bool avoidLaterStarts_ = true;
};

/// `kino-coupled-rrt`: one OMPL control planner in the composite state space of all robots
/// (planControlJoint): every robot moves at once, every pair is kept apart at every instant.
/// Probabilistically complete; practical for a few robots only.
class KinoCoupledRrtPlanner : public Planner {
 public:
  KinoCoupledRrtPlanner();
  std::string name() const override { return "kino-coupled-rrt"; }
  bool supports(const RobotType& type) const override { return kino::canPlan(type); }
  bool kinodynamic() const override { return true; }
  PlannerOutput solve(const Problem& problem, const PlanningContext& context) override;

 private:
  KinoBaselineSettings settings_;
};

}  // namespace cipher

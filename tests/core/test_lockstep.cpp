// kino::inLockstep: geometric plans of disks that turn on the spot realised with actions, and
// kino-cipher's dense stages, which use it.

#include "cipher/kinodynamic/lockstep.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "cipher/planning/run.hpp"
#include "cipher/validate/validate.hpp"
#include "core/test_helpers.hpp"

namespace cipher {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// A geometric trajectory through `points`, one sample per point (dt apart).
Trajectory through(const std::vector<Eigen::Vector2d>& points) {
  Trajectory t;
  for (const Eigen::Vector2d& p : points) t.states.emplace_back(Eigen::Vector3d(p.x(), p.y(), 0.0));
  return t;
}

/// Samples from `from` to `to` in steps of `step` metres (both ends included; `to - from` a
/// multiple of the step).
std::vector<Eigen::Vector2d> line(const Eigen::Vector2d& from, const Eigen::Vector2d& to, double step) {
  const int n = static_cast<int>(std::lround((to - from).norm() / step));
  std::vector<Eigen::Vector2d> points;
  for (int k = 0; k <= n; ++k) points.push_back(from + (to - from) * (static_cast<double>(k) / n));
  return points;
}

std::vector<Eigen::Vector2d> join(std::vector<Eigen::Vector2d> a, const std::vector<Eigen::Vector2d>& b) {
  a.insert(a.end(), b.begin() + 1, b.end());
  return a;
}

/// Robot 0 drives east 2 m, then north 2 m (a corner); robot 1 drives west along y = 4 all the
/// way, both at 0.4 m/s (0.04 m per 0.1 s step), from rest facing east.
struct Corner {
  Problem problem = test::openProblem(6.0);
  std::vector<Trajectory> geometric;
  Corner() {
    problem.robots = {test::diskRobot(1, 1, 3, 3), test::diskRobot(5, 5, 1, 5)};
    geometric = {through(join(line({1, 1}, {3, 1}, 0.04), line({3, 1}, {3, 3}, 0.04))),
                 through(line({5, 5}, {1, 5}, 0.04))};
  }
};

Plan planOf(const kino::Lockstep& lockstep) {
  Plan plan;
  plan.status = PlanStatus::Solved;
  plan.dt = 0.1;
  plan.result = lockstep.trajectories;
  return plan;
}

TEST(Lockstep, DisksThatTurnOnTheSpotFollowGeometricMotionOtherTypesDoNot) {
  EXPECT_TRUE(kino::followsGeometricMotion(*findRobotType("unicycle_first_order_0_sphere")));
  EXPECT_TRUE(kino::followsGeometricMotion(*findRobotType("single_integrator_0")));
  EXPECT_FALSE(kino::followsGeometricMotion(*findRobotType("unicycle_first_order_0")));  // a box
  EXPECT_FALSE(kino::followsGeometricMotion(*findRobotType("unicycle_second_order_0")));
  EXPECT_FALSE(kino::followsGeometricMotion(*findRobotType("double_integrator_0")));
  EXPECT_FALSE(kino::followsGeometricMotion(*findRobotType("car_first_order_0")));
  Problem mixed = test::openProblem(6.0);
  mixed.robots = {test::diskRobot(1, 1, 3, 3), test::restingRobot("double_integrator_0", 5, 5, 1, 5)};
  EXPECT_FALSE(kino::followsGeometricMotion(mixed));
  mixed.robots[1] = test::restingRobot("single_integrator_0", 5, 5, 1, 5);
  EXPECT_TRUE(kino::followsGeometricMotion(mixed));
}

// The corner is one pause: robot 0 turns a quarter turn (pi / 2 at 0.5 rad/s: 32 steps of 0.1 s)
// while robot 1 holds still; robot 1 faces east and drives west backwards, without turning.
TEST(Lockstep, ATurnIsAPauseForEveryoneAndTheActionsReproduceTheStates) {
  const Corner c;
  const kino::Lockstep lockstep = kino::inLockstep(c.problem, c.geometric, {});
  ASSERT_TRUE(lockstep.error.empty()) << lockstep.error;
  EXPECT_EQ(lockstep.turnPauses, 1);
  const Plan plan = planOf(lockstep);
  ValidationOptions options;
  options.requireActions = true;
  const ValidationReport report = validatePlan(c.problem, plan, options);
  EXPECT_TRUE(report.valid()) << report.violations.front().message;
  test::expectActionsReproduceStates(c.problem, plan);
  const std::size_t pause = 32;
  ASSERT_EQ(lockstep.trajectories[0].states.size(), c.geometric[0].states.size() + pause);
  ASSERT_EQ(lockstep.trajectories[1].states.size(), c.geometric[1].states.size() + pause);
  // Robot 1 is at its sample 50 for the whole pause (the pause comes before step 50), robot 0 at
  // its corner, turning; afterwards both are at the samples of the same step again.
  const auto at = [&](int robot, std::size_t k) -> Eigen::Vector2d {
    return lockstep.trajectories[static_cast<std::size_t>(robot)].states[k].head<2>();
  };
  for (std::size_t k = 0; k <= 50; ++k) {
    EXPECT_LT((at(0, k) - c.geometric[0].states[k].head<2>()).norm(), 1e-9) << k;
    EXPECT_LT((at(1, k) - c.geometric[1].states[k].head<2>()).norm(), 1e-9) << k;
  }
  for (std::size_t k = 50; k <= 50 + pause; ++k) {
    EXPECT_LT((at(0, k) - Eigen::Vector2d(3, 1)).norm(), 1e-9) << k;
    EXPECT_LT((at(1, k) - c.geometric[1].states[50].head<2>()).norm(), 1e-9) << k;
  }
  for (std::size_t k = 51; k < c.geometric[1].states.size(); ++k) {
    EXPECT_LT((at(0, k + pause) - c.geometric[0].states[k].head<2>()).norm(), 1e-9) << k;
    EXPECT_LT((at(1, k + pause) - c.geometric[1].states[k].head<2>()).norm(), 1e-9) << k;
  }
  EXPECT_NEAR(lockstep.trajectories[0].states.back()[2], kPi / 2, 1e-9);  // facing north
  EXPECT_NEAR(lockstep.trajectories[1].states.back()[2], 0.0, 1e-12);     // still facing east
  EXPECT_LT(lockstep.trajectories[1].actions.back()[0], 0.0);             // driving backwards
}

TEST(Lockstep, TheGoalHeadingIsAFinalTurnOfEveryone) {
  Corner c;
  c.problem.robots[0].goal[2] = kPi;
  c.problem.robots[1].goal[2] = -kPi / 2;
  kino::LockstepOptions options;
  options.goalYaw = true;
  const kino::Lockstep lockstep = kino::inLockstep(c.problem, c.geometric, options);
  ASSERT_TRUE(lockstep.error.empty()) << lockstep.error;
  EXPECT_NEAR(std::remainder(lockstep.trajectories[0].states.back()[2] - kPi, 2 * kPi), 0.0, 1e-9);
  EXPECT_NEAR(std::remainder(lockstep.trajectories[1].states.back()[2] + kPi / 2, 2 * kPi), 0.0, 1e-9);
  ValidationOptions validation;
  validation.yawTolerance = 1e-6;
  validation.requireActions = true;
  const ValidationReport report = validatePlan(c.problem, planOf(lockstep), validation);
  EXPECT_TRUE(report.valid()) << report.violations.front().message;
}

TEST(Lockstep, ATypeThatCannotFollowOrAStepTooFastIsNamed) {
  Corner c;
  c.problem.robots[1].type = findRobotType("unicycle_first_order_0");
  kino::Lockstep lockstep = kino::inLockstep(c.problem, c.geometric, {});
  EXPECT_TRUE(test::contains(lockstep.error, "robot 1: type 'unicycle_first_order_0'")) << lockstep.error;
  EXPECT_TRUE(lockstep.trajectories.empty());

  Corner fast;
  fast.geometric[0] = through(line({1, 1}, {3, 1}, 0.2));  // 2 m/s
  lockstep = kino::inLockstep(fast.problem, fast.geometric, {});
  EXPECT_TRUE(test::contains(lockstep.error, "robot 0 moves at 2 m/s")) << lockstep.error;
}

// The alcove swap (two disks, 7 % of the free area) is dense: kino-cipher plans it at robot
// resolution as cipher does and realises the plan with actions; no fallback.
TEST(Lockstep, KinoCipherSolvesTheAlcoveSwapInItsDenseStages) {
  const Problem problem = test::alcoveSwap();
  PlanRequest request;
  request.planner = "kino-cipher";
  request.timeLimitS = 30.0;
  request.seed = 5;
  const Plan plan = runPlanner(problem, request);
  ASSERT_EQ(plan.status, PlanStatus::Solved) << plan.reason;
  ValidationOptions options;
  options.requireActions = true;
  const ValidationReport report = validatePlan(problem, plan, options);
  EXPECT_TRUE(report.valid()) << report.violations.front().message;
  test::expectActionsReproduceStates(problem, plan);
  EXPECT_EQ(plan.stats.at("fallback"), 0.0);
  EXPECT_GE(plan.stats.at("lockstep_turns"), 1.0);
  EXPECT_EQ(plan.stats.count("cells"), 0u);  // phase 1 never ran
}

}  // namespace
}  // namespace cipher

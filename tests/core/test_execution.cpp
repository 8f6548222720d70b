// Execution dependencies (core/execution): derived from plans, and executions with random stops
// that honour them never collide and never deadlock.

#include "cipher/execution/dependencies.hpp"

#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "cipher/planning/run.hpp"
#include "cipher/validate/validate.hpp"
#include "core/test_helpers.hpp"

namespace cipher {
namespace {

Plan solved(const Problem& problem, const std::string& planner) {
  PlanRequest request;
  request.planner = planner;
  request.timeLimitS = 30.0;
  Plan plan = runPlanner(problem, request);
  EXPECT_EQ(plan.status, PlanStatus::Solved) << plan.reason;
  return plan;
}

/// `runs` executions of `plan` with random stops: every one arrives, none deadlocks, and the
/// validator (footprints, continuous in time) accepts what the robots did.
void expectSafeUnderDelays(const Problem& problem, const Plan& plan, int runs, double stopProbability) {
  const ExecutionDependencies deps = deriveDependencies(problem, plan);
  for (int seed = 1; seed <= runs; ++seed) {
    DelaySettings delays;
    delays.seed = static_cast<std::uint64_t>(seed);
    delays.stopProbability = stopProbability;
    const Execution run = simulateExecution(plan, deps, delays);
    ASSERT_FALSE(run.deadlock) << "seed " << seed;
    const ValidationReport report = validateExecution(problem, plan, run);
    ASSERT_TRUE(report.valid()) << "seed " << seed << ": " << report.violations.front().message;
    for (std::size_t i = 0; i < plan.result.size(); ++i) {
      ASSERT_EQ(run.trajectories[i].states.back(), plan.result[i].states.back()) << "seed " << seed;
    }
  }
}

// Two disks in a 1 m corridor, the second right behind the first (0.85 m apart, 0.8 m wide
// footprints), both at 0.5 m/s for 18 s.
std::pair<Problem, Plan> follower() {
  Problem problem = test::openProblem(12.0);
  problem.workspace.max = Eigen::Vector2d(12.0, 1.0);
  problem.robots = {test::diskRobot(1.45, 0.5, 10.45, 0.5), test::diskRobot(0.6, 0.5, 9.6, 0.5)};
  Plan plan;
  plan.status = PlanStatus::Solved;
  plan.dt = 0.1;
  plan.result.resize(2);
  for (int k = 0; k <= 180; ++k) {
    plan.result[0].states.emplace_back(Eigen::Vector3d(1.45 + 0.05 * k, 0.5, 0.0));
    plan.result[1].states.emplace_back(Eigen::Vector3d(0.6 + 0.05 * k, 0.5, 0.0));
  }
  return {problem, plan};
}

// Each step of the follower enters where the leader was a moment before, so the
// follower waits for the leader's steps (leader first), never the other way round.
TEST(Execution, AFollowerWaitsForItsLeader) {
  const auto [problem, plan] = follower();
  ASSERT_TRUE(validatePlan(problem, plan).valid());
  const ExecutionDependencies deps = deriveDependencies(problem, plan);
  ASSERT_FALSE(deps.dependencies.empty());
  EXPECT_TRUE(deps.couplings.empty());
  for (const Dependency& d : deps.dependencies) {
    EXPECT_EQ(d.robot, 1);
    EXPECT_EQ(d.after, 0);
    EXPECT_GT(d.reached, d.step);  // the leader is ahead
  }
  expectSafeUnderDelays(problem, plan, 200, 0.1);
}

// Robot 0 drives from x = 5 to 12 along y = 1 (steps 0-140); robot 1 waits 50 steps at x = 1,
// then drives to x = 7 along y = 1 + gap, 6.5 m behind: its steps from x = 5 on pass where robot
// 0 was, at `gap` from it (the footprints' reach is 0.8 m).
std::pair<Problem, Plan> passingBehind(double gap) {
  Problem problem = test::openProblem(14.0);
  problem.workspace.max = Eigen::Vector2d(14.0, 3.0);
  problem.robots = {test::diskRobot(5.0, 1.0, 12.0, 1.0), test::diskRobot(1.0, 1.0 + gap, 7.0, 1.0 + gap)};
  Plan plan;
  plan.status = PlanStatus::Solved;
  plan.dt = 0.1;
  plan.result.resize(2);
  for (int k = 0; k <= 140; ++k)
    plan.result[0].states.emplace_back(Eigen::Vector3d(5.0 + 0.05 * k, 1.0, 0.0));
  for (int k = 0; k <= 170; ++k) {
    const double x = k < 50 ? 1.0 : 1.0 + 0.05 * (k - 50);
    plan.result[1].states.emplace_back(Eigen::Vector3d(x, 1.0 + gap, 0.0));
  }
  return {problem, plan};
}

// Whether two steps touch is decided exactly at the reach too (most pairs are decided from their
// midpoints, never those within a micrometre of it): a robot passing behind another waits for it
// when it passes closer than the reach, by however little, and not when farther.
TEST(Execution, ARobotPassingBehindWaitsExactlyWhenCloserThanTheReach) {
  for (const double gap : {0.5, 0.8 - 1e-7, 0.8 + 1e-7, 1.2}) {
    const auto [problem, plan] = passingBehind(gap);
    ASSERT_TRUE(validatePlan(problem, plan).valid()) << gap;
    const ExecutionDependencies deps = deriveDependencies(problem, plan);
    EXPECT_TRUE(deps.couplings.empty()) << gap;
    EXPECT_EQ(deps.dependencies.empty(), gap > 0.8) << gap;
    for (const Dependency& d : deps.dependencies) {
      EXPECT_EQ(d.robot, 1) << gap;
      EXPECT_EQ(d.after, 0) << gap;
    }
    if (gap < 0.8) expectSafeUnderDelays(problem, plan, 50, 0.1);
  }
}

// Without the dependencies the same stops make the follower run into the leader.
TEST(Execution, WithoutDependenciesStopsMakeRobotsCollide) {
  const auto [problem, plan] = follower();
  int collided = 0;
  for (int seed = 1; seed <= 20; ++seed) {
    DelaySettings delays;
    delays.seed = static_cast<std::uint64_t>(seed);
    delays.stopProbability = 0.1;
    collided += validateExecution(problem, plan, simulateExecution(plan, {}, delays)).valid() ? 0 : 1;
  }
  EXPECT_GT(collided, 10);
}

// A tight room: the alcove swap (one robot steps aside and waits for the other), as cipher and
// as kino-cipher plan it (the latter in lockstep with turns on the spot).
TEST(Execution, TheAlcoveSwapStaysSafeUnderStops) {
  const Problem problem = test::alcoveSwap();
  for (const char* planner : {"cipher", "kino-cipher"}) {
    SCOPED_TRACE(planner);
    expectSafeUnderDelays(problem, solved(problem, planner), 100, 0.1);
  }
}

// Three disks that never move: robots 1 and 2 stand 0.5 nm more than a footprint apart, within the
// reach (two radii + 1e-9 m), robot 0 far off to the left and below so that in a grid of cells two
// radii wide the two would fall in cells two apart. They touch, so their steps are coupled.
TEST(Execution, RobotsThatNeverMoveJustWithinReachAreCoupled) {
  Problem problem = test::openProblem(20.0);
  const double x = 5.0 + 0.8 - 0.25e-9;
  problem.robots = {test::diskRobot(5.0, 5.0, 5.0, 5.0), test::diskRobot(x, 10.0, x, 10.0),
                    test::diskRobot(x + 0.8 + 0.5e-9, 10.0, x + 0.8 + 0.5e-9, 10.0)};
  Plan plan;
  plan.status = PlanStatus::Solved;
  plan.dt = 0.1;
  for (const Robot& r : problem.robots) plan.result.push_back({std::vector<Eigen::VectorXd>(4, r.start), {}});
  const ExecutionDependencies deps = deriveDependencies(problem, plan);
  EXPECT_EQ(deps.couplings, (std::vector<Coupling>{{1, 2, 0}, {1, 2, 1}, {1, 2, 2}}));
}

struct Family {
  const char* instance;
  const char* planner;
};

class ExecutionOnShared : public ::testing::TestWithParam<Family> {};

TEST_P(ExecutionOnShared, StopsNeverMakeRobotsCollideOrDeadlock) {
  const Problem problem = test::loadShared(GetParam().instance);
  const Plan plan = solved(problem, GetParam().planner);
  expectSafeUnderDelays(problem, plan, 25, 0.05);
}

INSTANTIATE_TEST_SUITE_P(Families, ExecutionOnShared,
                         ::testing::Values(Family{"rooms_70x70/seeds/16/1.yaml", "cipher"},
                                           Family{"high_clutter_70x70/seeds/32/1.yaml", "cipher"},
                                           Family{"boxes_70x70/seeds/16/1.yaml", "cipher"},
                                           Family{"open_70x70/seeds/32/2.yaml", "pp-rg-rrt"},
                                           Family{"rooms_70x70_second/seeds/16/1.yaml", "kino-cipher"},
                                           Family{"medium_clutter_70x70_double/seeds/16/1.yaml",
                                                  "kino-cipher"},
                                           Family{"open_70x70_car/seeds/2/1.yaml", "kino-cipher"}));

}  // namespace
}  // namespace cipher

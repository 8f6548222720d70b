// Crowds and tight rooms: CIPHER's wide re-timing, its threads, its anytime retries, and the
// iteration budget of guided RRT-Connect that keeps those deterministic.

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <string>
#include <vector>

#include "cipher/guided/guided_path.hpp"
#include "cipher/planning/run.hpp"
#include "cipher/resolution/conflict_resolver.hpp"
#include "cipher/validate/validate.hpp"
#include "core/test_helpers.hpp"

namespace cipher {
namespace {

constexpr double kPi = 3.14159265358979323846;

// 25 disks (r 0.4) on a 5 x 5 grid of 2 m pitch in an 11 x 11 m square (10 % of the area covered),
// each going to the grid point 7 places further on (mod 25): nearly every path crosses others,
// so phase 3 leaves far more conflicting pairs than robots.
Problem gridCrowd() {
  Problem problem = test::openProblem(11.0);
  const auto point = [](int k) { return Eigen::Vector2d(1.5 + 2.0 * (k % 5), 1.5 + 2.0 * (k / 5)); };
  for (int i = 0; i < 25; ++i) {
    const Eigen::Vector2d s = point(i);
    const Eigen::Vector2d g = point((i + 7) % 25);
    problem.robots.push_back(test::diskRobot(s.x(), s.y(), g.x(), g.y()));
  }
  return problem;
}

PlanRequest cipherRequest(double timeLimit, int threads = 1) {
  PlanRequest request;
  request.planner = "cipher";
  request.timeLimitS = timeLimit;
  request.seed = 5;
  request.options["threads"] = std::to_string(threads);
  return request;
}

TEST(Crowds, RobotDensityIsTheShareOfTheFreeAreaTheDisksCover) {
  Problem problem = test::openProblem(10.0);
  problem.robots = {test::diskRobot(2.0, 2.0, 8.0, 8.0)};
  const double disk = kPi * problem.robots[0].radius() * problem.robots[0].radius();
  EXPECT_NEAR(robotDensity(problem), disk / 100.0, 1e-12);
  Box box;  // half of it outside the workspace: only the inside counts
  box.center = Eigen::Vector2d(10.0, 5.0);
  box.size = Eigen::Vector2d(4.0, 5.0);
  problem.workspace.obstacles.push_back(box);
  EXPECT_NEAR(robotDensity(problem), disk / 90.0, 1e-12);
  EXPECT_GT(robotDensity(gridCrowd()), 0.10);
}

TEST(Crowds, WideRetimingGoesFirstInACrowdAndThePlanIsValid) {
  const Problem problem = gridCrowd();
  PlanRequest request = cipherRequest(60.0);
  request.options["lattice"] = "false";  // the lattice would take the crowd first
  const Plan plan = runPlanner(problem, request);
  ASSERT_EQ(plan.status, PlanStatus::Solved) << plan.reason;
  EXPECT_TRUE(validatePlan(problem, plan).valid());
  EXPECT_GT(plan.stats.at("conflicts"), 25.0);
  EXPECT_GE(plan.stats.at("sweeps"), 1.0);
  EXPECT_GE(plan.stats.at("swept"), 1.0);
  EXPECT_EQ(plan.stats.at("attempts"), 1.0);
}

TEST(Crowds, WithoutWideRetimingTheSameCrowdIsStillSolved) {
  const Problem problem = gridCrowd();
  PlanRequest request = cipherRequest(60.0);
  request.options["retime_sweeps"] = "0";
  request.options["lattice"] = "false";
  const Plan plan = runPlanner(problem, request);
  ASSERT_EQ(plan.status, PlanStatus::Solved) << plan.reason;
  EXPECT_EQ(plan.stats.at("sweeps"), 0.0);
}

TEST(Crowds, SameSeedAndThreadsGiveTheSamePlanAndThreadsDoNotChangeIt) {
  const Problem problem = gridCrowd();
  const Plan two = runPlanner(problem, cipherRequest(60.0, 2));
  test::expectSamePlans(two, runPlanner(problem, cipherRequest(60.0, 2)));
  // Phase 3 plans each robot from its own seed: the thread count changes only the speed.
  test::expectSamePlans(two, runPlanner(problem, cipherRequest(60.0, 1)));
}

TEST(Crowds, ThreadsIsAPlannerParameterWithBounds) {
  PlanRequest request = cipherRequest(5.0);
  request.options["threads"] = "0";
  const auto e = test::thrown([&] { runPlanner(gridCrowd(), request); });
  ASSERT_TRUE(e.has_value());
  EXPECT_TRUE(test::contains(e->what(), "threads")) << e->what();
}

// test::alcoveSwap: phase 5 cannot repair the swap pair by pair; the two robots planned jointly
// can.
TEST(Crowds, TheLocalCompositePlanLetsOneRobotStepAside) {
  const Problem problem = test::alcoveSwap();
  PlanRequest request = cipherRequest(30.0);
  request.options["lattice_joint"] = "false";  // the lattice's joint search would solve it first
  const Plan plan = runPlanner(problem, request);
  ASSERT_EQ(plan.status, PlanStatus::Solved) << plan.reason;
  EXPECT_TRUE(validatePlan(problem, plan).valid());
  EXPECT_EQ(plan.stats.at("local_composite"), 1.0);
  EXPECT_EQ(plan.stats.at("fallback"), 0.0);
}

// Without the joint plans (composite_group and early_composite_group 0) and with a short
// deadline, whatever cipher does, it does not give up before its deadline: the swap is not proved
// infeasible.
TEST(Crowds, AnytimeCipherNeverFailsBeforeItsDeadlineUnlessProved) {
  const Problem problem = test::alcoveSwap();
  PlanRequest request = cipherRequest(4.0);
  request.options["composite_group"] = "0";
  request.options["early_composite_group"] = "0";
  const auto started = std::chrono::steady_clock::now();
  const Plan plan = runPlanner(problem, request);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  EXPECT_NE(plan.status, PlanStatus::Failed) << plan.reason;
  if (plan.status == PlanStatus::Solved) {
    EXPECT_TRUE(validatePlan(problem, plan).valid());
  } else {
    EXPECT_EQ(plan.status, PlanStatus::Timeout) << plan.reason;
    EXPECT_GT(seconds, 3.5);
  }
  EXPECT_LT(seconds, 6.0);
}

TEST(GuidedPathBudget, AnIterationBudgetEndsAHopelessSearchAndLeavesAnEasyOneAlone) {
  // The goal inside a box open only through a gap narrower than the robot: hopeless.
  const Problem sealed = test::sealedGoalWorkspace(0.0);
  PathPlanningOptions options;
  options.maxIterations = 200;
  const auto started = std::chrono::steady_clock::now();
  const auto none = planDiskPath(sealed.workspace, 0.4, Eigen::Vector2d(2.0, 10.0),
                                 Eigen::Vector2d(15.0, 10.0), {}, options, 7, StopCondition::after(30.0));
  EXPECT_FALSE(none.has_value());
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count(), 5.0);
  // Around the walled box to a goal behind it: found within the budget, and the same path as
  // without a budget (the budget is a count, not a clock).
  options.maxIterations = 100000;
  const auto a = planDiskPath(sealed.workspace, 0.4, Eigen::Vector2d(2.0, 10.0), Eigen::Vector2d(19.5, 3.0),
                              {}, options, 7, StopCondition::after(30.0));
  options.maxIterations = 0;
  const auto b = planDiskPath(sealed.workspace, 0.4, Eigen::Vector2d(2.0, 10.0), Eigen::Vector2d(19.5, 3.0),
                              {}, options, 7, StopCondition::after(30.0));
  ASSERT_TRUE(a.has_value());
  ASSERT_TRUE(b.has_value());
  EXPECT_EQ(*a, *b);
}

}  // namespace
}  // namespace cipher

// Proofs that a robot's goal is out of reach for its footprint (cipher/planning/reachability.hpp):
// sound (never claimed for a goal some passage leads to) and fast, so runPlanner answers
// `failed` at once instead of searching until the deadline.

#include <gtest/gtest.h>

#include <chrono>

#include "cipher/planning/reachability.hpp"
#include "cipher/planning/run.hpp"
#include "test_helpers.hpp"

namespace cipher {
namespace {

// A 20 x 10 m workspace split at x in [9, 10] by a wall with a gap of `gap` m around y = 5, and one
// robot of `type` from the west half to the east half.
Problem throughGap(double gap, const RobotTypePtr& type) {
  Problem p;
  p.workspace.min = Eigen::Vector2d(0.0, 0.0);
  p.workspace.max = Eigen::Vector2d(20.0, 10.0);
  p.workspace.obstacles = {test::wall(9, 0, 10, 5 - 0.5 * gap), test::wall(9, 5 + 0.5 * gap, 10, 10)};
  Robot r;
  r.type = type;
  r.start = Eigen::VectorXd::Zero(type->stateDim);
  r.start.head<2>() = Eigen::Vector2d(3.0, 5.0);
  r.goal = r.start;
  r.goal.head<2>() = Eigen::Vector2d(17.0, 5.0);
  p.robots = {r};
  checkProblem(p);
  return p;
}

RobotTypePtr diskOf(double radius) {
  return makeRobotType({"disk", "unicycle_first_order_0_sphere", {{"radius", {radius}}}}, 0, {});
}

TEST(Reachability, AGapNarrowerThanTheProofsResolutionIsProvedShut) {
  // A 1 m disk through gaps of 1.2 m (0.6 of its diameter): proved; 2.1 m: it may pass.
  const auto shut = provenUnreachable(throughGap(1.2, diskOf(1.0)));
  ASSERT_TRUE(shut.has_value());
  EXPECT_EQ(shut->robot, 0);
  EXPECT_NE(shut->reason.find("robot 0 cannot reach its goal"), std::string::npos) << shut->reason;
  EXPECT_FALSE(provenUnreachable(throughGap(2.1, diskOf(1.0))).has_value());
  // Never claimed for a gap the robot fits through, however tight (exactly its diameter).
  for (double radius : {0.1, 0.4, 1.0}) {
    EXPECT_FALSE(provenUnreachable(throughGap(2.0 * radius, diskOf(radius))).has_value()) << radius;
  }
  // Without the wall's gap the halves are apart for every robot.
  for (double radius : {0.1, 0.4}) EXPECT_TRUE(provenUnreachable(throughGap(0.0, diskOf(radius)))) << radius;
}

TEST(Reachability, ABoxCountsByItsWidthNotItsLength) {
  // A 1.2 x 0.7 tugger passes a 0.8 m gap lengthwise; a 0.4 m gap shuts it out.
  const RobotTypePtr tugger =
      makeRobotType({"tugger", "unicycle_first_order_0", {{"size", {1.2, 0.7}}}}, 0, {});
  EXPECT_FALSE(provenUnreachable(throughGap(0.8, tugger)).has_value());
  EXPECT_TRUE(provenUnreachable(throughGap(0.4, tugger)).has_value());
  EXPECT_DOUBLE_EQ(inscribedRadius(*tugger), 0.35);
}

TEST(Reachability, RunPlannerFailsAtOnceWithTheReason) {
  const Problem problem = throughGap(1.2, diskOf(1.0));
  for (const char* planner : {"cipher", "decoupled-rrt", "kino-cipher"}) {
    PlanRequest request;
    request.planner = planner;
    request.timeLimitS = 60.0;
    const auto started = std::chrono::steady_clock::now();
    const Plan plan = runPlanner(problem, request);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    EXPECT_EQ(plan.status, PlanStatus::Failed) << planner;
    EXPECT_NE(plan.reason.find("no passage"), std::string::npos) << plan.reason;
    EXPECT_LT(seconds, 1.0) << planner;
  }
  // The 2.1 m gap plans (and validates).
  PlanRequest request;
  request.planner = "cipher";
  request.timeLimitS = 60.0;
  const Plan ok = runPlanner(throughGap(2.1, diskOf(1.0)), request);
  EXPECT_EQ(ok.status, PlanStatus::Solved) << ok.reason;
}

TEST(Reachability, TheSharedFamiliesAreNeverClaimedUnreachable) {
  for (const char* rel : {"rooms_70x70/seeds/32/1.yaml", "high_clutter_70x70/seeds/32/1.yaml",
                          "high_clutter/seeds/20/1.yaml", "rooms_70x70_second/seeds/16/1.yaml"}) {
    EXPECT_FALSE(provenUnreachable(test::loadShared(rel)).has_value()) << rel;
  }
}

}  // namespace
}  // namespace cipher

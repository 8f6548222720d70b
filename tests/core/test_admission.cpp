// Request admission (core/planning/admission): the one set of checks every entry point runs
// before planning, with the limits that keep a request within the machine's memory and clock.

#include <gtest/gtest.h>

#include "cipher/planning/admission.hpp"
#include "cipher/planning/registry.hpp"
#include "cipher/planning/run.hpp"
#include "test_helpers.hpp"

namespace cipher {
namespace {

using test::diskRobot;
using test::expectError;
using test::openProblem;
using test::thrown;

Problem twoRobots(double size) {
  Problem problem = openProblem(size);
  problem.robots = {diskRobot(2, 2, 8, 2), diskRobot(2, 5, 8, 5)};
  return problem;
}

PlanRequest quick(const std::string& planner = "decoupled-rrt") {
  PlanRequest request;
  request.planner = planner;
  request.timeLimitS = 5.0;
  return request;
}

TEST(Admission, AHugeWorkspaceIsRefusedByItsCellCount) {
  // 10 km of 0.4 m robots: 2500 x 2500 cells of 4 m, once 2.7 GB and std::bad_alloc.
  const Problem huge = twoRobots(10000.0);
  EXPECT_GT(workspaceCells(huge), 6e6);
  expectError(thrown([&] { admitRequest(huge, quick(), PlannerRegistry::builtin()); }),
              InputErrorCode::LimitExceeded, -1, "environment", "");
  EXPECT_NO_THROW(admitRequest(twoRobots(1000.0), quick(), PlannerRegistry::builtin()));
}

TEST(Admission, ObstacleOptionAndStringLimits) {
  Problem problem = twoRobots(20.0);
  problem.workspace.obstacles = {{Eigen::Vector2d(15, 15), Eigen::Vector2d(1, 1)},
                                 {Eigen::Vector2d(17, 15), Eigen::Vector2d(1, 1)}};
  AdmissionLimits limits;
  limits.maxObstacles = 1;
  expectError(thrown([&] { admitRequest(problem, quick(), PlannerRegistry::builtin(), limits); }),
              InputErrorCode::LimitExceeded, -1, "environment.obstacles", "");
  PlanRequest longOption = quick();
  longOption.options["max_restarts"] = std::string(300, '1');
  expectError(thrown([&] { admitRequest(problem, longOption, PlannerRegistry::builtin()); }),
              InputErrorCode::LimitExceeded, -1, "options.max_restarts", "");
  expectError(
      thrown([&] { admitRequest(problem, quick(std::string(300, 'x')), PlannerRegistry::builtin()); }),
      InputErrorCode::LimitExceeded, -1, "planner", "");
}

TEST(Admission, EmptyPlannerAndBadTimeLimitsAreRefused) {
  const Problem problem = twoRobots(20.0);
  expectError(thrown([&] { admitRequest(problem, quick(""), PlannerRegistry::builtin()); }),
              InputErrorCode::UnknownPlanner, -1, "planner", "");
  for (double limit : {0.0, -1.0, std::numeric_limits<double>::infinity(), std::nan("")}) {
    PlanRequest request = quick();
    request.timeLimitS = limit;
    expectError(thrown([&] { admitRequest(problem, request, PlannerRegistry::builtin()); }),
                InputErrorCode::InvalidValue, -1, "time_limit_s", "");
  }
}

TEST(Admission, LocalPlanningHasNoRobotLimitTheServerSetsOne) {
  Problem problem = openProblem(400.0);
  for (int i = 0; i < 300; ++i) {
    const double y = 2.0 + 1.2 * i;
    problem.robots.push_back(diskRobot(2, y, 8, y));
  }
  EXPECT_NO_THROW(admitRequest(problem, quick(), PlannerRegistry::builtin()));
  AdmissionLimits server;
  server.maxRobots = 256;
  expectError(thrown([&] { admitRequest(problem, quick(), PlannerRegistry::builtin(), server); }),
              InputErrorCode::TooManyRobots, -1, "robots", "");
}

TEST(Admission, AnEnormousTimeLimitDoesNotOverflowTheDeadline) {
  PlanRequest request = quick();
  request.timeLimitS = 1e10;  // once: the deadline overflowed and planning "timed out" at once
  const Plan plan = runPlanner(twoRobots(20.0), request);
  EXPECT_EQ(plan.status, PlanStatus::Solved) << plan.reason;
}

}  // namespace
}  // namespace cipher

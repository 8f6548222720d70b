// The kinodynamic CIPHER pipeline end to end: kino-cipher and kino-pp-rg-rrt return validated
// plans whose every action reproduces the next state, and kinodynamic requests pick them.

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <thread>
#include <utility>
#include <variant>

#include "cipher/planning/registry.hpp"
#include "cipher/planning/run.hpp"
#include "test_helpers.hpp"

namespace cipher {
namespace {

class KinoPlanners : public ::testing::TestWithParam<const char*> {};

TEST_P(KinoPlanners, FirstOrderUnicyclesOnASeventyMetreMapGetValidatedPlansWithActions) {
  const Problem problem = test::loadShared("medium_clutter_70x70/seeds/8/1.yaml");
  PlanRequest request;
  request.planner = GetParam();
  request.timeLimitS = 60.0;
  const Plan plan = runPlanner(problem, request);
  ASSERT_EQ(plan.status, PlanStatus::Solved) << plan.reason;
  EXPECT_EQ(plan.planner, GetParam());
  test::expectActionsReproduceStates(problem, plan);
}

TEST_P(KinoPlanners, SameSeedGivesTheSamePlan) {
  const Problem problem = test::loadShared("rooms_70x70/seeds/8/2.yaml");
  PlanRequest request;
  request.planner = GetParam();
  request.timeLimitS = 60.0;
  test::expectSamePlans(runPlanner(problem, request), runPlanner(problem, request));
}

TEST_P(KinoPlanners, SecondOrderUnicyclesAndDoubleIntegratorsGetValidatedPlans) {
  for (const char* file :
       {"rooms_70x70_second/seeds/8/1.yaml", "medium_clutter_70x70_double/seeds/8/1.yaml"}) {
    const Problem problem = test::loadShared(file);
    PlanRequest request;
    request.planner = GetParam();
    request.timeLimitS = 60.0;
    const Plan plan = runPlanner(problem, request);  // validated: box footprints, state bounds, rest
    ASSERT_EQ(plan.status, PlanStatus::Solved) << file << ": " << plan.reason;
    test::expectActionsReproduceStates(problem, plan);
    for (const Trajectory& t : plan.result) {
      for (int c : problem.robots.front().type->velocityIndices) EXPECT_EQ(t.states.back()[c], 0.0) << file;
    }
  }
}

TEST_P(KinoPlanners, AYawToleranceMakesRobotsEndFacingTheirGoalHeading) {
  Problem problem = test::loadShared("rooms_70x70/seeds/4/1.yaml");
  for (std::size_t i = 0; i < problem.robots.size(); ++i) problem.robots[i].goal[2] = -1.0 + 0.5 * i;
  PlanRequest request;
  request.planner = GetParam();
  request.timeLimitS = 60.0;
  request.yawTolerance = 0.01;
  const Plan plan = runPlanner(problem, request);  // the validator checks the final yaw too
  ASSERT_EQ(plan.status, PlanStatus::Solved) << plan.reason;
  for (std::size_t i = 0; i < plan.result.size(); ++i) {
    const double miss = std::remainder(plan.result[i].states.back()[2] - problem.robots[i].goal[2], 2 * M_PI);
    EXPECT_LT(std::abs(miss), 1e-6) << "robot " << i;
  }
  request.yawTolerance = std::nan("");
  EXPECT_THROW(runPlanner(problem, request), InputError);
}

// Second-order unicycles (velocity states) in the sealed-goal workspace: robot 0's goal can never
// be reached, so the planners run until the deadline or a cancel, through their fallbacks.
Problem sealedSecondOrderProblem() {
  // A 0.24 m door: narrower than the 0.25 m wide boxes, too wide to prove them shut out.
  Problem problem = test::sealedGoalWorkspace(0.24);
  problem.robots = {test::restingRobot("unicycle_second_order_0", 2.0, 2.0, 15.0, 10.0),
                    test::restingRobot("unicycle_second_order_0", 5.0, 2.0, 2.0, 18.0)};
  return problem;
}

double secondsSince(std::chrono::steady_clock::time_point started) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
}

TEST_P(KinoPlanners, AnUnreachableGoalTimesOutWithinTheDeadline) {
  const Problem problem = sealedSecondOrderProblem();
  PlanRequest request;
  request.planner = GetParam();
  request.timeLimitS = 0.5;
  const auto started = std::chrono::steady_clock::now();
  const Plan plan = runPlanner(problem, request);
  EXPECT_LT(secondsSince(started), 0.5 + 0.15);
  EXPECT_EQ(plan.status, PlanStatus::Timeout) << plan.reason;
  EXPECT_TRUE(plan.result.empty());
}

TEST_P(KinoPlanners, CancelStopsPlanningPromptly) {
  const Problem problem = sealedSecondOrderProblem();
  PlanRequest request;
  request.planner = GetParam();
  request.timeLimitS = 60.0;
  CancelToken cancel;
  std::thread canceller([cancel] {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    cancel.cancel();
  });
  const auto started = std::chrono::steady_clock::now();
  const Plan plan = runPlanner(problem, request, nullptr, cancel);
  const double elapsed = secondsSince(started);
  canceller.join();
  EXPECT_EQ(plan.status, PlanStatus::Cancelled) << plan.reason;
  EXPECT_LT(elapsed, 0.2 + 0.2);
}

struct EventLog : ProgressObserver {
  std::vector<std::string> phases;
  std::vector<int> planned;
  int validated = 0;
  void onEvent(const ProgressEvent& event) override {
    if (const auto* p = std::get_if<events::PhaseStarted>(&event)) phases.push_back(p->phase);
    if (const auto* r = std::get_if<events::RobotPlanned>(&event)) {
      if (r->success) planned.push_back(r->robot);
    }
    if (const auto* v = std::get_if<events::PlanValidated>(&event)) validated += v->valid ? 1 : -1000;
  }
};

TEST_P(KinoPlanners, ReportTheirPhasesEveryRobotAndTheValidation) {
  const Problem problem = test::loadShared("rooms_70x70_second/seeds/8/1.yaml");
  PlanRequest request;
  request.planner = GetParam();
  request.timeLimitS = 60.0;
  EventLog log;
  const Plan plan = runPlanner(problem, request, &log);
  ASSERT_EQ(plan.status, PlanStatus::Solved) << plan.reason;
  ASSERT_GE(log.phases.size(), 3u);
  EXPECT_EQ(log.phases[0], "decomposition");
  EXPECT_EQ(log.phases[1], "mapf");
  std::vector<int> robots = log.planned;
  std::sort(robots.begin(), robots.end());
  robots.erase(std::unique(robots.begin(), robots.end()), robots.end());
  EXPECT_EQ(robots.size(), problem.robots.size());
  EXPECT_EQ(log.validated, 1);
}

INSTANTIATE_TEST_SUITE_P(Pipeline, KinoPlanners, ::testing::Values("kino-cipher", "kino-pp-rg-rrt"));

TEST(KinoSelection, RequestsWithVelocityStateTypesGoToTheKinodynamicCounterpart) {
  const auto& registry = PlannerRegistry::builtin();
  const Problem second = test::loadShared("open_70x70_second/seeds/2/1.yaml");
  const Problem dint = test::loadShared("open_70x70_double/seeds/2/1.yaml");
  const Problem first = test::loadShared("open_70x70/seeds/2/1.yaml");
  EXPECT_EQ(plannerFor(second, "cipher", registry), "kino-cipher");
  EXPECT_EQ(plannerFor(dint, "pp-rg-rrt", registry), "kino-pp-rg-rrt");
  EXPECT_EQ(plannerFor(second, "kino-cipher", registry), "kino-cipher");
  // First-order unicycles are planned geometrically unless a kinodynamic planner is asked for.
  EXPECT_EQ(plannerFor(first, "cipher", registry), "cipher");
  EXPECT_EQ(plannerFor(first, "kino-cipher", registry), "kino-cipher");
  // ... or when the request has a yaw tolerance: geometric planners leave the heading free.
  EXPECT_EQ(plannerFor(first, "cipher", registry, true), "kino-cipher");
  EXPECT_EQ(plannerFor(first, "decoupled-rrt", registry, true), "kino-decoupled-rrt");
}

// Planners that stop near the goal (OMPL control planners) aim within the request's tolerance,
// so a tighter one than the default 0.1 m still gives a validated plan that holds it.
TEST(KinoGoalTolerance, ControlPlannersStopWithinTheRequestsGoalTolerance) {
  const Problem problem = test::loadShared("open_70x70/seeds/2/1.yaml");
  for (const bool control : {false, true}) {
    PlanRequest request;
    request.planner = control ? "kino-cipher" : "kino-decoupled-rrt";
    if (control) request.options["guided_planner"] = "control";
    request.timeLimitS = 60.0;
    request.goalTolerance = 0.02;
    SCOPED_TRACE(request.planner);
    const Plan plan = runPlanner(problem, request);
    ASSERT_EQ(plan.status, PlanStatus::Solved) << plan.reason;
    ASSERT_EQ(plan.result.size(), problem.robots.size());
    for (std::size_t i = 0; i < plan.result.size(); ++i) {
      const Eigen::Vector2d end = plan.result[i].states.back().head<2>();
      EXPECT_LE((end - problem.robots[i].goalPosition()).norm(), 0.02) << "robot " << i;
    }
  }
}

TEST(KinoSelection, GeometricPlannersRefuseVelocityStateTypesWhenAskedDirectly) {
  std::unique_ptr<Planner> cipher = PlannerRegistry::builtin().create("cipher");
  std::unique_ptr<Planner> kino = PlannerRegistry::builtin().create("kino-cipher");
  const RobotType& second = *findRobotType("unicycle_second_order_0");
  const RobotType& car = *findRobotType("car_first_order_0");
  const RobotType& trailer = *findRobotType("car_first_order_with_1_trailers_0");
  EXPECT_FALSE(cipher->supports(second));
  EXPECT_TRUE(kino->supports(second));
  EXPECT_TRUE(kino->kinodynamic());
  EXPECT_FALSE(cipher->supports(car));
  EXPECT_TRUE(kino->supports(car));
  // No motion primitives for trailers: kino-cipher plans them with its phase 6 control planners.
  EXPECT_TRUE(kino->supports(trailer));
  EXPECT_FALSE(PlannerRegistry::builtin().create("kino-pp-rg-rrt")->supports(trailer));
}

}  // namespace
}  // namespace cipher

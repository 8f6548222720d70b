// The baseline planners, run through the same entry point every front end uses.

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "cipher/planning/run.hpp"
#include "cipher/prioritized/prioritized.hpp"
#include "cipher/validate/validate.hpp"
#include "test_helpers.hpp"

namespace cipher {
namespace {

class CountingObserver : public ProgressObserver {
 public:
  void onEvent(const ProgressEvent& event) override {
    if (const auto* e = std::get_if<events::RobotPlanned>(&event); e != nullptr && e->success)
      ++robotsPlanned;
    if (const auto* e = std::get_if<events::PlanValidated>(&event)) validated = e->valid;
  }
  int robotsPlanned = 0;
  bool validated = false;
};

Plan plan(const Problem& problem, const std::string& planner, double timeLimit = 30.0, std::uint64_t seed = 1,
          ProgressObserver* observer = nullptr) {
  PlanRequest request;
  request.planner = planner;
  request.timeLimitS = timeLimit;
  request.seed = seed;
  return runPlanner(problem, request, observer);
}

void expectSolvedAndValid(const Problem& problem, const Plan& result) {
  ASSERT_EQ(result.status, PlanStatus::Solved) << result.reason;
  ASSERT_EQ(result.result.size(), problem.robots.size());
  const ValidationReport report = validatePlan(problem, result);
  EXPECT_TRUE(report.valid()) << (report.valid() ? "" : report.violations.front().message);
}

bool sameTrajectories(const Plan& a, const Plan& b) {
  if (a.result.size() != b.result.size()) return false;
  for (std::size_t i = 0; i < a.result.size(); ++i) {
    if (a.result[i].states.size() != b.result[i].states.size()) return false;
    for (std::size_t k = 0; k < a.result[i].states.size(); ++k) {
      if (a.result[i].states[k] != b.result[i].states[k]) return false;
    }
  }
  return true;
}

TEST(DecoupledRrt, SolvesTheEightRobotExampleWithAValidPlan) {
  // The 16-robot example is the README's demo and part of the benchmark; this smaller one keeps
  // the sanitizer build quick.
  const Problem problem = test::loadShared("examples/simple_8_robots.yaml");
  CountingObserver observer;
  const Plan result = plan(problem, "decoupled-rrt", 60.0, 1, &observer);
  expectSolvedAndValid(problem, result);
  EXPECT_GE(observer.robotsPlanned, 8);
  EXPECT_TRUE(observer.validated);
  EXPECT_EQ(result.planner, "decoupled-rrt");
  EXPECT_GT(result.planningTimeS, 0.0);
}

TEST(DecoupledRrt, SolvesEightRobotsInEveryFiftyMetreFamily) {
  for (const char* family : {"open", "rooms", "low_clutter", "medium_clutter", "high_clutter"}) {
    SCOPED_TRACE(family);
    const Problem problem = test::loadShared(std::string(family) + "/seeds/8/1.yaml");
    expectSolvedAndValid(problem, plan(problem, "decoupled-rrt"));
  }
}

TEST(DecoupledRrt, SameSeedGivesTheSamePlan) {
  const Problem problem = test::loadShared("high_clutter/seeds/8/2.yaml");
  const Plan a = plan(problem, "decoupled-rrt", 30.0, 42);
  const Plan b = plan(problem, "decoupled-rrt", 30.0, 42);
  ASSERT_EQ(a.status, PlanStatus::Solved);
  EXPECT_TRUE(sameTrajectories(a, b));
}

TEST(DecoupledRrt, ConcurrentRequestsGiveTheSamePlansAsSequentialOnes) {
  // The server runs planners on several worker threads at once; seeding must stay per request.
  const Problem a = test::loadShared("medium_clutter/seeds/8/4.yaml");
  const Problem b = test::loadShared("rooms/seeds/8/5.yaml");
  const Plan sequentialA = plan(a, "decoupled-rrt", 30.0, 5);
  const Plan sequentialB = plan(b, "decoupled-rrt", 30.0, 6);
  Plan concurrentA;
  Plan concurrentB;
  std::thread ta([&] { concurrentA = plan(a, "decoupled-rrt", 30.0, 5); });
  std::thread tb([&] { concurrentB = plan(b, "decoupled-rrt", 30.0, 6); });
  ta.join();
  tb.join();
  ASSERT_EQ(concurrentA.status, PlanStatus::Solved);
  ASSERT_EQ(concurrentB.status, PlanStatus::Solved);
  EXPECT_TRUE(sameTrajectories(sequentialA, concurrentA));
  EXPECT_TRUE(sameTrajectories(sequentialB, concurrentB));
}

TEST(DecoupledRrt, LowerPriorityRobotWaitsForACrossingRobot) {
  // Robot 0 crosses robot 1's straight path; robot 1 must yield at some instant, and the plan
  // must still be valid.
  Problem problem = test::openProblem(20.0);
  problem.robots = {test::diskRobot(2.0, 10.0, 18.0, 10.0), test::diskRobot(10.0, 2.0, 10.0, 18.0)};
  const Plan result = plan(problem, "decoupled-rrt");
  expectSolvedAndValid(problem, result);
}

TEST(Prioritized, KeptRobotsKeepTheirTrajectoriesAndTheOthersArePlannedAroundThem) {
  // Plan the eight-robot example once, then again (other seed) keeping robots 0-3, the first four
  // in priority, as they were: those come back unchanged, the others are planned anew around
  // them without a restart, and the whole plan is still valid.
  const Problem problem = test::loadShared("examples/simple_8_robots.yaml");
  // The first seed whose plan needs no priority restart (so robots 0-3 are the first four).
  PlanningContext context{StopCondition::after(30.0), 1, nullptr, {}};
  const PrioritizedSettings settings;
  PlannerOutput first;
  for (; context.seed <= 50; ++context.seed) {
    first = planPrioritized(problem, context, settings);
    if (first.status == PlanStatus::Solved && first.stats.at("restarts") == 0.0) break;
  }
  ASSERT_EQ(first.status, PlanStatus::Solved) << first.reason;
  ASSERT_EQ(first.stats.at("restarts"), 0.0);
  std::vector<const Trajectory*> keep(problem.robots.size(), nullptr);
  for (std::size_t i = 0; i < 4; ++i) keep[i] = &first.trajectories[i];
  ++context.seed;
  const PlannerOutput second = planPrioritized(problem, context, settings, {}, {}, keep);
  ASSERT_EQ(second.status, PlanStatus::Solved) << second.reason;
  EXPECT_EQ(second.stats.at("restarts"), 0.0);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(second.trajectories[i].states, first.trajectories[i].states) << "robot " << i;
  }
  bool replanned = false;
  for (std::size_t i = 4; i < keep.size(); ++i) {
    replanned = replanned || second.trajectories[i].states != first.trajectories[i].states;
  }
  EXPECT_TRUE(replanned);
  Plan plan;
  plan.status = PlanStatus::Solved;
  plan.dt = second.dt;
  plan.result = second.trajectories;
  const ValidationReport report = validatePlan(problem, plan);
  EXPECT_TRUE(report.valid()) << (report.valid() ? "" : report.violations.front().message);

  EXPECT_THROW(
      planPrioritized(problem, context, settings, {}, {}, std::vector<const Trajectory*>(2, nullptr)),
      std::invalid_argument);
}

// A goal sealed off by four walls: no planner can succeed, so only the deadline or a cancel ends it.
Problem sealedGoalProblem() {
  Problem problem = test::sealedGoalWorkspace();
  problem.robots = {test::diskRobot(2.0, 2.0, 15.0, 10.0), test::diskRobot(5.0, 2.0, 2.0, 18.0)};
  return problem;
}

TEST(DecoupledRrt, ReportsTimeoutWithinTheDeadline) {
  const Problem problem = sealedGoalProblem();
  const auto started = std::chrono::steady_clock::now();
  const Plan result = plan(problem, "decoupled-rrt", 0.5);
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  EXPECT_EQ(result.status, PlanStatus::Timeout) << result.reason;
  EXPECT_TRUE(result.result.empty());
  EXPECT_LT(elapsed, 0.5 + 0.1);
}

TEST(CoupledRrt, SolvesTwoAndFourRobotInstancesWithValidPlans) {
  for (const char* file :
       {"rooms/seeds/2/1.yaml", "high_clutter/seeds/4/1.yaml", "examples/simple_4_robots.yaml"}) {
    SCOPED_TRACE(file);
    const Problem problem = test::loadShared(file);
    expectSolvedAndValid(problem, plan(problem, "coupled-rrt"));
  }
}

TEST(CoupledRrt, SameSeedGivesTheSamePlan) {
  const Problem problem = test::loadShared("medium_clutter/seeds/4/3.yaml");
  const Plan a = plan(problem, "coupled-rrt", 30.0, 9);
  const Plan b = plan(problem, "coupled-rrt", 30.0, 9);
  ASSERT_EQ(a.status, PlanStatus::Solved) << a.reason;
  EXPECT_TRUE(sameTrajectories(a, b));
}

TEST(CoupledRrt, HeadOnSwapInACorridorIsSolved) {
  // Two robots swap ends of a corridor with a side bay: only simultaneous motion with one robot
  // stepping aside solves it, which the composite planner must find.
  Problem problem = test::openProblem(12.0);
  problem.workspace.obstacles = {{Eigen::Vector2d(6.0, 3.0), Eigen::Vector2d(12.0, 4.2)},
                                 {Eigen::Vector2d(3.0, 8.5), Eigen::Vector2d(6.0, 5.0)},
                                 {Eigen::Vector2d(9.5, 8.5), Eigen::Vector2d(5.0, 5.0)}};
  problem.robots = {test::diskRobot(1.0, 5.55, 11.0, 5.55), test::diskRobot(11.0, 5.55, 1.0, 5.55)};
  const Plan result = plan(problem, "coupled-rrt", 30.0);
  expectSolvedAndValid(problem, result);
}

TEST(CoupledRrt, CancelStopsPlanningPromptly) {
  const Problem problem = sealedGoalProblem();
  PlanRequest request;
  request.planner = "coupled-rrt";
  request.timeLimitS = 60.0;
  CancelToken cancel;
  std::thread canceller([cancel] {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    cancel.cancel();
  });
  const auto started = std::chrono::steady_clock::now();
  const Plan result = runPlanner(problem, request, nullptr, cancel);
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  canceller.join();
  EXPECT_EQ(result.status, PlanStatus::Cancelled) << result.reason;
  EXPECT_LT(elapsed, 0.2 + 0.2);
}

TEST(Planners, RejectUnsupportedRobotTypesBeforePlanning) {
  // A car with a trailer has no motion primitives (it cannot shuffle on the spot): the planners
  // built on them refuse it (kino-cipher and the control planners plan it).
  Problem problem = test::loadShared("open_70x70_car/seeds/2/1.yaml");
  problem.robots[0] =
      test::restingRobot("car_first_order_with_1_trailers_0", problem.robots[0].start[0],
                         problem.robots[0].start[1], problem.robots[0].goal[0], problem.robots[0].goal[1]);
  for (const char* planner : {"pp-rg-rrt", "kino-pp-rg-rrt"}) {
    try {
      plan(problem, planner);
      FAIL() << "expected UnsupportedRobotType";
    } catch (const InputError& e) {
      EXPECT_EQ(e.code(), InputErrorCode::UnsupportedRobotType);
      EXPECT_EQ(e.robot(), 0);
      EXPECT_EQ(e.field(), "type");
    }
  }
}

TEST(Planners, ACarWithATrailerIsPlannedByKinoCipherThroughItsControlPlanners) {
  Problem problem = test::loadShared("open_70x70_car/seeds/2/1.yaml");
  for (Robot& r : problem.robots) {
    r = test::restingRobot("car_first_order_with_1_trailers_0", r.start[0], r.start[1], r.goal[0], r.goal[1]);
  }
  for (const char* planner : {"cipher", "kino-decoupled-rrt"}) {
    SCOPED_TRACE(planner);
    const Plan result = plan(problem, planner);
    expectSolvedAndValid(problem, result);
  }
}

TEST(Planners, ThePapersCarFamilyIsPlannedByTheKinodynamicPlanners) {
  // open_70x70_car: refused until the car had a propagator and a steering manoeuvre.
  const Problem problem = test::loadShared("open_70x70_car/seeds/2/1.yaml");
  for (const char* planner : {"cipher", "kino-pp-rg-rrt", "kino-decoupled-rrt"}) {
    SCOPED_TRACE(planner);
    const Plan result = plan(problem, planner);
    expectSolvedAndValid(problem, result);
    EXPECT_EQ(result.planner.rfind("kino-", 0), 0u) << result.planner;
  }
}

}  // namespace
}  // namespace cipher

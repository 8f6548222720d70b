// Phases 1-2 (decomposition + region MAPF) and the PP-RG-RRT planner built on them.

#include <gtest/gtest.h>

#include <chrono>

#include "cipher/planning/run.hpp"
#include "cipher/regions/region_plan.hpp"
#include "cipher/validate/validate.hpp"
#include "test_helpers.hpp"

namespace cipher {
namespace {

class PhaseRecorder : public ProgressObserver {
 public:
  void onEvent(const ProgressEvent& event) override {
    if (const auto* e = std::get_if<events::PhaseFinished>(&event)) finished.push_back(e->phase);
    if (const auto* e = std::get_if<events::MapfSolved>(&event)) mapf.push_back(*e);
  }
  std::vector<std::string> finished;
  std::vector<events::MapfSolved> mapf;
};

PlanningContext contextFor(double seconds, ProgressObserver* observer = nullptr) {
  return PlanningContext{StopCondition::after(seconds), 1, observer, {}};
}

TEST(RegionGuidance, EveryRobotGetsARegionPathFromItsStartCellToItsGoalCell) {
  const Problem problem = test::loadShared("rooms/seeds/16/1.yaml");
  PhaseRecorder recorder;
  const RegionPlan plan = planRegions(problem, RegionSettings{}, contextFor(10.0, &recorder));
  ASSERT_TRUE(plan.mapf.solved) << plan.mapf.message;
  ASSERT_EQ(plan.mapf.paths.size(), problem.robots.size());
  for (std::size_t i = 0; i < problem.robots.size(); ++i) {
    EXPECT_EQ(plan.mapf.paths[i].front(), plan.startCells[i]);
    EXPECT_EQ(plan.mapf.paths[i].back(), plan.goalCells[i]);
    ASSERT_FALSE(plan.guides[i].cells.empty());
    EXPECT_TRUE(plan.guides[i].cells.front().contains(problem.robots[i].startPosition()));
    EXPECT_TRUE(plan.guides[i].cells.back().contains(problem.robots[i].goalPosition()));
  }
  EXPECT_EQ(recorder.finished, (std::vector<std::string>{"decomposition", "mapf"}));
  // Phase 2 reports its outcome once: the same numbers as the plan, and which solver found it.
  ASSERT_EQ(recorder.mapf.size(), 1u);
  EXPECT_TRUE(recorder.mapf[0].solved);
  EXPECT_EQ(recorder.mapf[0].sumOfCosts, plan.mapf.sumOfCosts);
  EXPECT_EQ(recorder.mapf[0].makespan, plan.mapf.makespan);
  EXPECT_GT(recorder.mapf[0].lowLevelExpansions, 0);
  EXPECT_TRUE(test::contains(recorder.mapf[0].message, "by ")) << recorder.mapf[0].message;
  EXPECT_TRUE(test::contains(describe(recorder.mapf[0]), "region MAPF solved by"))
      << describe(recorder.mapf[0]);
}

TEST(RegionGuidance, AnUnsolvedRegionMapfIsReportedWithItsReason) {
  // Every robot is walled off from its goal: no robot has a region path, and the event says so.
  Problem problem = test::openProblem(20.0);
  problem.workspace.obstacles = {{Eigen::Vector2d(10.0, 10.0), Eigen::Vector2d(3.0, 20.0)}};
  problem.robots = {test::diskRobot(2.0, 2.0, 18.0, 18.0)};
  PhaseRecorder recorder;
  const RegionPlan plan = planRegions(problem, RegionSettings{}, contextFor(10.0, &recorder));
  EXPECT_FALSE(plan.mapf.solved);
  ASSERT_EQ(recorder.mapf.size(), 1u);
  EXPECT_FALSE(recorder.mapf[0].solved);
  EXPECT_TRUE(test::contains(recorder.mapf[0].message, "no robot has a region path"))
      << recorder.mapf[0].message;
}

TEST(RegionGuidance, RobotsSharingAStartCellAreSolvable) {
  // Four robots start in one 4 m cell: with capacity 1 the region MAPF would be unsolvable at
  // t = 0, so the capacity of that cell is raised to fit them.
  Problem problem = test::openProblem(20.0);
  problem.robots = {test::diskRobot(0.6, 0.6, 18.0, 18.0), test::diskRobot(2.0, 0.6, 18.0, 2.0),
                    test::diskRobot(0.6, 2.0, 2.0, 18.0), test::diskRobot(2.0, 2.0, 10.0, 10.0)};
  const RegionPlan plan = planRegions(problem, RegionSettings{}, contextFor(10.0));
  ASSERT_TRUE(plan.mapf.solved) << plan.mapf.message;
  EXPECT_EQ(plan.startCells[0], plan.startCells[3]);
}

TEST(RegionGuidance, StartInAMostlyBlockedCellIsReachedByRefining) {
  // The start sits on a strip of a 4 m cell that an obstacle covers by 65%; one refinement
  // gives it a free 2 m cell.
  Problem problem = test::openProblem(20.0);
  problem.workspace.obstacles = {{Eigen::Vector2d(2.0, 1.3), Eigen::Vector2d(4.0, 2.6)}};
  problem.robots = {test::diskRobot(1.0, 3.4, 18.0, 18.0)};
  const RegionPlan plan = planRegions(problem, RegionSettings{}, contextFor(10.0));
  ASSERT_GE(plan.startCells[0], 0);
  EXPECT_FALSE(plan.decomposition->cell(plan.startCells[0]).blocked);
  EXPECT_TRUE(plan.mapf.solved) << plan.mapf.message;
}

TEST(RegionGuidance, ARobotTheRegionGraphCannotConnectSamplesUnguidedAndTheOthersKeepTheirPaths) {
  // A wall across the workspace (x in [8.5, 11.5], blocking the 4 m cells it covers by 75 %): robot 0
  // would cross it, robot 1 stays on the west.
  // The region MAPF is solved for robot 1 and robot 0 gets no region path instead of sinking it.
  Problem problem = test::openProblem(20.0);
  problem.workspace.obstacles = {{Eigen::Vector2d(10.0, 10.0), Eigen::Vector2d(3.0, 20.0)}};
  problem.robots = {test::diskRobot(2.0, 2.0, 18.0, 18.0), test::diskRobot(2.0, 18.0, 6.0, 2.0)};
  const RegionPlan plan = planRegions(problem, RegionSettings{}, contextFor(10.0));
  ASSERT_TRUE(plan.mapf.solved) << plan.mapf.message;
  ASSERT_EQ(plan.mapf.paths.size(), 2u);
  EXPECT_TRUE(plan.mapf.paths[0].empty());
  EXPECT_TRUE(plan.guides[0].cells.empty());
  EXPECT_FALSE(plan.mapf.paths[1].empty());
  EXPECT_FALSE(plan.guides[1].cells.empty());
}

TEST(PpRgRrt, SolvesSixteenRobotsInEveryFiftyMetreFamilyWithValidPlans) {
  for (const char* family : {"open", "rooms", "low_clutter", "medium_clutter", "high_clutter"}) {
    SCOPED_TRACE(family);
    const Problem problem = test::loadShared(std::string(family) + "/seeds/16/1.yaml");
    PlanRequest request;
    request.planner = "pp-rg-rrt";
    request.timeLimitS = 60.0;
    request.options = {{"max_restarts", "20"}};
    const Plan plan = runPlanner(problem, request);
    ASSERT_EQ(plan.status, PlanStatus::Solved) << plan.reason;
    EXPECT_TRUE(validatePlan(problem, plan).valid());
    EXPECT_EQ(plan.stats.at("mapf_solved"), 1.0);
  }
}

TEST(PpRgRrt, SameSeedGivesTheSamePlan) {
  const Problem problem = test::loadShared("medium_clutter/seeds/8/1.yaml");
  PlanRequest request;
  request.planner = "pp-rg-rrt";
  request.seed = 3;
  request.options = {{"max_restarts", "20"}};
  const Plan a = runPlanner(problem, request);
  const Plan b = runPlanner(problem, request);
  ASSERT_EQ(a.status, PlanStatus::Solved) << a.reason;
  ASSERT_EQ(a.result.size(), b.result.size());
  for (std::size_t i = 0; i < a.result.size(); ++i) EXPECT_EQ(a.result[i].states, b.result[i].states);
}

}  // namespace
}  // namespace cipher

namespace cipher {
namespace {

TEST(Cipher, SolvesSixteenRobotsOnSeventyMetreMapsWithValidPlans) {
  for (const char* family : {"open_70x70", "rooms_70x70", "high_clutter_70x70"}) {
    SCOPED_TRACE(family);
    const Problem problem = test::loadShared(std::string(family) + "/seeds/16/1.yaml");
    PlanRequest request;
    request.planner = "cipher";
    request.timeLimitS = 60.0;
    const Plan plan = runPlanner(problem, request);
    ASSERT_EQ(plan.status, PlanStatus::Solved) << plan.reason;
    EXPECT_TRUE(validatePlan(problem, plan).valid());
    EXPECT_EQ(plan.stats.at("mapf_solved"), 1.0);
    EXPECT_TRUE(plan.stats.count("conflicts") == 1);
  }
}

TEST(Cipher, SameSeedGivesTheSamePlan) {
  const Problem problem = test::loadShared("rooms/seeds/16/2.yaml");
  PlanRequest request;
  request.planner = "cipher";
  request.seed = 5;
  const Plan a = runPlanner(problem, request);
  const Plan b = runPlanner(problem, request);
  ASSERT_EQ(a.status, PlanStatus::Solved) << a.reason;
  ASSERT_EQ(a.result.size(), b.result.size());
  for (std::size_t i = 0; i < a.result.size(); ++i) EXPECT_EQ(a.result[i].states, b.result[i].states);
}

TEST(Cipher, ASealedOffGoalFailsAtOnceNamingTheRobot) {
  // Robot 1's goal is walled off: reachability proves it before any planning.
  Problem problem = test::sealedGoalWorkspace(0.0);
  problem.robots = {test::diskRobot(2.0, 2.0, 2.0, 18.0), test::diskRobot(5.0, 2.0, 15.0, 10.0)};
  PlanRequest request;
  request.planner = "cipher";
  request.timeLimitS = 30.0;
  const auto started = std::chrono::steady_clock::now();
  const Plan plan = runPlanner(problem, request);
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  EXPECT_EQ(plan.status, PlanStatus::Failed) << plan.reason;
  EXPECT_NE(plan.reason.find("robot 1 cannot reach its goal"), std::string::npos) << plan.reason;
  EXPECT_LT(elapsed, 1.0);
}

TEST(Cipher, FallsBackWhenARobotCannotBePlannedAloneAndStillHonoursTheDeadline) {
  // Robot 1's goal is behind a door narrower than the robot: guided planning fails, the fallbacks
  // cannot succeed either, and the deadline ends the run with a timeout rather than a wrong plan.
  Problem problem = test::sealedGoalWorkspace();
  problem.robots = {test::diskRobot(2.0, 2.0, 2.0, 18.0), test::diskRobot(5.0, 2.0, 15.0, 10.0)};
  PlanRequest request;
  request.planner = "cipher";
  request.timeLimitS = 1.0;
  const auto started = std::chrono::steady_clock::now();
  const Plan plan = runPlanner(problem, request);
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  EXPECT_EQ(plan.status, PlanStatus::Timeout) << plan.reason;
  EXPECT_TRUE(plan.result.empty());
  EXPECT_LT(elapsed, 1.0 + 0.1);
}

}  // namespace
}  // namespace cipher

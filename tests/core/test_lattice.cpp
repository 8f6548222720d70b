// MAPF at robot resolution (lattice::plan): plans are valid at every instant, robots step aside,
// budgets and stops are honoured, results are repeatable, unsupported robots are named.

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <variant>
#include <vector>

#include "cipher/mapf/lattice.hpp"
#include "cipher/planning/run.hpp"
#include "cipher/validate/validate.hpp"
#include "core/test_helpers.hpp"

namespace cipher {
namespace {

Plan asPlan(const lattice::Result& result, double dt) {
  Plan plan;
  plan.status = result.solved ? PlanStatus::Solved : PlanStatus::Failed;
  plan.dt = dt;
  plan.result = result.trajectories;
  return plan;
}

void expectValid(const Problem& problem, const lattice::Result& result, double dt = 0.1) {
  ASSERT_TRUE(result.solved) << result.reason;
  const ValidationReport report = validatePlan(problem, asPlan(result, dt));
  EXPECT_TRUE(report.valid()) << report.violations.front().message;
}

// 36 disks on a 6 x 6 grid of 1.7 m pitch in a 12 x 12 m square, each going to the point 13
// places further on: every path crosses many others.
Problem denseCrowd() {
  Problem problem = test::openProblem(12.0);
  const auto point = [](int k) { return Eigen::Vector2d(1.5 + 1.7 * (k % 6), 1.5 + 1.7 * (k / 6)); };
  for (int i = 0; i < 36; ++i) {
    const Eigen::Vector2d s = point(i);
    const Eigen::Vector2d g = point((i + 13) % 36);
    problem.robots.push_back(test::diskRobot(s.x(), s.y(), g.x(), g.y()));
  }
  return problem;
}

TEST(Lattice, ADenseCrowdGetsAPlanThatIsCollisionFreeAtEveryInstant) {
  const Problem problem = denseCrowd();
  const lattice::Result result = lattice::plan(problem, {}, StopCondition::after(30.0));
  expectValid(problem, result);
  EXPECT_NEAR(result.side, 2.0 * problem.robots[0].radius() + lattice::Settings{}.clearance, 1e-12);
  EXPECT_GT(result.cells, 100u);
  for (std::size_t i = 0; i < problem.robots.size(); ++i) {
    EXPECT_EQ(result.trajectories[i].states.front(), problem.robots[i].start) << "robot " << i;
    EXPECT_EQ(result.trajectories[i].states.back().head<2>(), problem.robots[i].goalPosition())
        << "robot " << i;
  }
}

TEST(Lattice, TheSameProblemGivesTheSamePlan) {
  const Problem problem = denseCrowd();
  const lattice::Result a = lattice::plan(problem, {}, StopCondition::after(30.0));
  const lattice::Result b = lattice::plan(problem, {}, StopCondition::after(30.0));
  ASSERT_TRUE(a.solved && b.solved);
  for (std::size_t i = 0; i < a.trajectories.size(); ++i) {
    EXPECT_EQ(a.trajectories[i].states, b.trajectories[i].states) << "robot " << i;
  }
}

TEST(Lattice, ObstaclesMixedRadiiAndSpeedsStayValid) {
  Problem problem = denseCrowd();
  problem.workspace.obstacles = {test::wall(5.6, 5.6, 6.4, 6.4)};
  // The robots whose start or goal the box covers are left out; two are made smaller.
  std::vector<Robot> kept;
  for (const Robot& r : problem.robots) {
    const auto inBox = [](const Eigen::Vector2d& p) { return (p - Eigen::Vector2d(6.0, 6.0)).norm() < 1.5; };
    if (!inBox(r.startPosition()) && !inBox(r.goalPosition())) kept.push_back(r);
  }
  problem.robots = kept;
  problem.robots.push_back(test::restingRobot("single_integrator_0", 11.5, 0.5, 0.5, 11.5));
  const lattice::Result result = lattice::plan(problem, {}, StopCondition::after(30.0));
  expectValid(problem, result);
}

TEST(Lattice, ARobotParkedInADoorwayStepsAsideAndComesBack) {
  // A wall at x = 5 with a door one robot wide; robot 0 rests in the door, robot 1 crosses.
  Problem problem = test::openProblem(10.0);
  problem.workspace.obstacles = {test::wall(4.6, 0.0, 5.4, 4.5), test::wall(4.6, 5.5, 5.4, 10.0)};
  problem.robots = {test::diskRobot(5.0, 5.0, 5.0, 5.0), test::diskRobot(1.0, 5.0, 9.0, 5.0)};
  const lattice::Result result = lattice::plan(problem, {}, StopCondition::after(30.0));
  expectValid(problem, result);
  EXPECT_GE(result.restarts, 1);
  // Robot 0 left its goal on the way and came back.
  double farthest = 0.0;
  for (const Eigen::VectorXd& s : result.trajectories[0].states) {
    farthest = std::max(farthest, (s.head<2>() - problem.robots[0].goalPosition()).norm());
  }
  EXPECT_GT(farthest, 0.5);
}

TEST(Lattice, AGoalOnAnotherRobotsStartIsReachedAfterThatRobotLeaves) {
  // A chain: each robot's goal is the next one's start.
  Problem problem = test::openProblem(10.0);
  problem.robots = {test::diskRobot(2.0, 5.0, 4.0, 5.0), test::diskRobot(4.0, 5.0, 6.0, 5.0),
                    test::diskRobot(6.0, 5.0, 8.0, 5.0)};
  const lattice::Result result = lattice::plan(problem, {}, StopCondition::after(30.0));
  expectValid(problem, result);
  EXPECT_EQ(result.restarts, 0);
}

TEST(Lattice, ARobotPlannedEarlierThatWouldPassAGoalLateIsPlannedAgainAroundIt) {
  // A wall at x = 6 with a near door (y 5.5-6.5) and a far one (y 10.4-11.4). Robot 0 (the
  // longer way, planned first) would go through the near door and past robot 1's goal just
  // behind it, later than robot 1 could be there: robot 0 is planned again, through the far door,
  // around robot 1 resting on its goal.
  Problem problem = test::openProblem(12.0);
  problem.workspace.obstacles = {test::wall(5.6, 0.0, 6.4, 5.5), test::wall(5.6, 6.5, 6.4, 10.4),
                                 test::wall(5.6, 11.4, 6.4, 12.0)};
  problem.robots = {test::diskRobot(3.0, 6.0, 9.0, 6.0), test::diskRobot(7.0, 7.8, 7.0, 6.0)};
  const lattice::Result result = lattice::plan(problem, {}, StopCondition::after(30.0));
  expectValid(problem, result);
  EXPECT_GE(result.repairs, 1);
  EXPECT_EQ(result.restarts, 0);
  double highest = 0.0;
  for (const Eigen::VectorXd& state : result.trajectories[0].states) highest = std::max(highest, state.y());
  EXPECT_GT(highest, 10.0);  // through the far door
  // Robot 1, planned first after robot 0 is taken out, does not wait for robot 0's old (taken
  // out) pass of its goal: it moves at every step until it arrives.
  const std::vector<Eigen::VectorXd>& states = result.trajectories[1].states;
  for (std::size_t k = 0; k + 1 < states.size(); ++k) {
    EXPECT_GT((states[k + 1].head<2>() - states[k].head<2>()).norm(), 1e-9) << "robot 1 waits at state " << k;
  }
}

TEST(Lattice, ANarrowPassageTheCentredLatticeMissesIsFoundByAShiftedOne) {
  // A passage through a wall at x 4-6 whose free band of centres (y 5.38-5.44) holds no row of
  // the centred lattice (rows at 0.08 + 0.82 k: 5.00 is in the wall) but one of the lattice moved
  // by half a cell (5.41).
  Problem problem = test::openProblem(10.0);
  problem.workspace.obstacles = {test::wall(4.0, 0.0, 6.0, 4.98), test::wall(4.0, 5.84, 6.0, 10.0)};
  problem.robots = {test::diskRobot(2.0, 5.41, 8.0, 5.41)};
  const lattice::Result result = lattice::plan(problem, {}, StopCondition::after(30.0));
  expectValid(problem, result);
}

TEST(Lattice, AGoalWalledOffFromTheLatticeIsRefusedNamingTheRobot) {
  Problem problem = test::sealedGoalWorkspace(0.0);
  problem.robots = {test::diskRobot(2.0, 2.0, 3.0, 3.0), test::diskRobot(2.0, 10.0, 15.0, 10.0)};
  const lattice::Result result = lattice::plan(problem, {}, StopCondition::after(30.0));
  EXPECT_FALSE(result.solved);
  EXPECT_TRUE(test::contains(result.reason, "robot 1")) << result.reason;
}

TEST(Lattice, RobotsThatAreNoDisksMovingAtWillAreRefusedByName) {
  Problem problem = test::openProblem(10.0);
  problem.robots = {test::diskRobot(2.0, 2.0, 8.0, 8.0),
                    test::restingRobot("unicycle_second_order_0", 8.0, 2.0, 2.0, 8.0)};
  const std::string why = lattice::unsupportedReason(problem);
  EXPECT_TRUE(test::contains(why, "robot 1")) << why;
  const lattice::Result result = lattice::plan(problem, {}, StopCondition::after(30.0));
  EXPECT_FALSE(result.solved);
  EXPECT_EQ(result.reason, why);
}

TEST(Lattice, AStoppedSearchReturnsAtOnceWithoutAPlan) {
  CancelToken cancel;
  cancel.cancel();
  const lattice::Result result = lattice::plan(denseCrowd(), {}, StopCondition::after(30.0, cancel));
  EXPECT_FALSE(result.solved);
  EXPECT_EQ(result.reason, "stopped");
}

TEST(Lattice, AnExhaustedExpansionBudgetIsAFailureNotAWrongPlan) {
  lattice::Settings settings;
  settings.maxExpansions = 3;
  settings.maxRestarts = 2;
  const lattice::Result result = lattice::plan(denseCrowd(), settings, StopCondition::after(30.0));
  EXPECT_FALSE(result.solved);
  EXPECT_TRUE(result.trajectories.empty());
  EXPECT_TRUE(test::contains(result.reason, "no path on the lattice")) << result.reason;
}

TEST(Lattice, CipherPlansACrowdOnTheLatticeAndSaysSo) {
  const Problem problem = denseCrowd();
  PlanRequest request;
  request.planner = "cipher";
  request.timeLimitS = 60.0;
  request.seed = 3;
  struct Messages : ProgressObserver {
    std::vector<std::string> texts;
    std::vector<std::string> phases;
    void onEvent(const ProgressEvent& e) override {
      if (const auto* m = std::get_if<events::Message>(&e)) texts.push_back(m->text);
      if (const auto* p = std::get_if<events::PhaseStarted>(&e)) phases.push_back(p->phase);
    }
  } messages;
  const Plan plan = runPlanner(problem, request, &messages);
  ASSERT_EQ(plan.status, PlanStatus::Solved) << plan.reason;
  EXPECT_TRUE(validatePlan(problem, plan).valid());
  EXPECT_EQ(plan.stats.at("lattice"), 1.0);
  EXPECT_EQ(plan.stats.at("fallback"), 0.0);
  bool said = false;
  for (const std::string& m : messages.texts) said = said || test::contains(m, "robot resolution");
  EXPECT_TRUE(said);
  // Dense (the disks cover more than 2 % of the free area): robot resolution comes first and
  // solves it, so phases 2-5 never start.
  EXPECT_EQ(messages.phases, std::vector<std::string>{"robot-resolution"});
}

TEST(Lattice, WhenRobotsPlannedOneByOneCannotSolveADenseProblemTheJointSearchDoes) {
  // A swap in a corridor with an alcove: prioritized planning on the lattice cannot time it
  // (whoever goes first arrives at the alcove before the other can step into it).
  const Problem problem = test::alcoveSwap();
  lattice::Settings oneByOne;
  oneByOne.finePrioritized = false;
  oneByOne.joint = false;
  ASSERT_FALSE(lattice::plan(problem, oneByOne, StopCondition::after(10.0)).solved);
  PlanRequest request;
  request.planner = "cipher";
  request.timeLimitS = 60.0;
  request.seed = 3;
  struct Phases : ProgressObserver {
    std::vector<std::string> started;
    void onEvent(const ProgressEvent& e) override {
      if (const auto* p = std::get_if<events::PhaseStarted>(&e)) started.push_back(p->phase);
    }
  } phases;
  const Plan plan = runPlanner(problem, request, &phases);
  ASSERT_EQ(plan.status, PlanStatus::Solved) << plan.reason;
  EXPECT_TRUE(validatePlan(problem, plan).valid());
  // The robot-wide lattice one robot after another fails, the early joint plan (composite RRT,
  // an iteration budget) too, and the joint search on the lattice solves it: phases 1-6 never
  // start.
  EXPECT_EQ(plan.stats.at("lattice"), 1.0);
  EXPECT_GT(plan.stats.at("lattice_joint_nodes"), 1.0);
  EXPECT_EQ(plan.stats.count("local_composite"), 0u);
  EXPECT_EQ(phases.started.front(), "robot-resolution");
  EXPECT_EQ(phases.started.back(), "robot-resolution-joint");
  EXPECT_EQ(std::count(phases.started.begin(), phases.started.end(), "decomposition"), 0);
}

TEST(Lattice, TheJointSearchLetsOneRobotWaitInTheAlcoveForTheOther) {
  const Problem problem = test::alcoveSwap();
  lattice::Settings jointOnly;
  jointOnly.prioritized = false;
  jointOnly.finePrioritized = false;
  const lattice::Result result = lattice::plan(problem, jointOnly, StopCondition::after(30.0));
  expectValid(problem, result);
  EXPECT_TRUE(result.joint);
  EXPECT_GT(result.jointNodes, 1);  // the first paths collide head on
  // One of them went into the alcove (above the corridor) while the other passed.
  double highest = 0.0;
  for (const Trajectory& t : result.trajectories) {
    for (const Eigen::VectorXd& s : t.states) highest = std::max(highest, s[1]);
  }
  EXPECT_GT(highest, 2.2);
  // Same problem, same plan.
  const lattice::Result again = lattice::plan(problem, jointOnly, StopCondition::after(30.0));
  ASSERT_TRUE(again.solved);
  EXPECT_EQ(again.trajectories[0].states, result.trajectories[0].states);
  EXPECT_EQ(again.jointNodes, result.jointNodes);
}

TEST(Lattice, TheJointSearchIsOnlyForAFewRobots) {
  const Problem problem = denseCrowd();  // 36 robots
  lattice::Settings jointOnly;
  jointOnly.prioritized = false;
  jointOnly.finePrioritized = false;
  const lattice::Result result = lattice::plan(problem, jointOnly, StopCondition::after(30.0));
  EXPECT_FALSE(result.solved);
  EXPECT_FALSE(result.reason.empty());
  EXPECT_TRUE(result.trajectories.empty());
}

}  // namespace
}  // namespace cipher

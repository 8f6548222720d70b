// Replanning a plan the fleet follows (core/replanning): the continuation problem and its
// errors, warm and cold replans, the continuity check, and the files of `cipher replan`.

#include "cipher/replanning/replan.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "cipher/io/plan_io.hpp"
#include "cipher/io/replan_io.hpp"
#include "core/replan_test_helpers.hpp"
#include "core/test_helpers.hpp"

namespace cipher {
namespace {

constexpr const char* kRooms16 = "rooms_70x70/seeds/16/1.yaml";

using test::expectContinues;
using test::Fleet;
using test::inputFor;

/// A solved plan of `relative` by `planner` (checked).
Fleet planned(const std::string& relative, const std::string& planner = "cipher") {
  return test::planned(relative, planner);
}

PlanRequest request() {
  return test::replanRequest();
}

/// A free spot for robot `robot` of `instance`'s goal: its own start (free at the end of a plan
/// where it has left it, unless another goal is there).
Eigen::VectorXd startOf(const Problem& instance, int robot) {
  return instance.robots[static_cast<std::size_t>(robot)].start;
}

TEST(Replan, NewGoalsForTwoRobotsKeepEveryOtherTrajectoryAndTheCommitHorizon) {
  const Fleet f = planned(kRooms16);
  ReplanInput input = inputFor(f, 5.0);
  input.goals[3] = startOf(f.instance, 3);
  input.goals[7] = startOf(f.instance, 7);
  const Plan next = replan(f.instance, input, request());
  expectContinues(f.instance, input, next);
  EXPECT_EQ(next.stats.at("replan_warm"), 1.0);
  ASSERT_TRUE(next.continuation.has_value());
  EXPECT_EQ(next.continuation->replannedRobots, (std::vector<int>{3, 7}));
  EXPECT_EQ(next.continuation->basedOn, "previous.yaml");
  EXPECT_DOUBLE_EQ(next.continuation->from, 5.0);
  // Every other robot: the previous plan from t0 on, state for state.
  for (std::size_t i = 0; i < f.instance.robots.size(); ++i) {
    if (i == 3 || i == 7) continue;
    const auto& old = f.plan.result[i].states;
    const auto& now = next.result[i].states;
    const std::size_t expected = old.size() > 50 ? old.size() - 50 : 1;
    ASSERT_EQ(now.size(), expected) << "robot " << i;
    for (std::size_t k = 0; k < now.size(); ++k)
      ASSERT_EQ(now[k], old[std::min(k + 50, old.size() - 1)]) << i;
  }
  // The replanned robots end at their new goals.
  EXPECT_LT((next.result[3].states.back().head<2>() - input.goals[3].head<2>()).norm(), 0.1);
}

TEST(Replan, NothingChangedIsThePreviousPlanFromT0) {
  const Fleet f = planned(kRooms16);
  const ReplanInput input = inputFor(f, 2.0);
  const Plan next = replan(f.instance, input, request());
  expectContinues(f.instance, input, next);
  EXPECT_TRUE(next.continuation->replannedRobots.empty());
  for (std::size_t i = 0; i < f.instance.robots.size(); ++i) {
    EXPECT_EQ(next.result[i].states.front(), f.plan.result[i].states[20]);
    EXPECT_EQ(next.result[i].states.back(), f.plan.result[i].states.back());
  }
}

TEST(Replan, EveryGoalChangedIsAColdPlanFromTheEndOfTheCommitHorizon) {
  const Fleet f = planned("open_70x70/seeds/8/1.yaml");
  ReplanInput input = inputFor(f, 3.0, 2.0);
  for (std::size_t i = 0; i < f.instance.robots.size(); ++i)
    input.goals[static_cast<int>(i)] = f.instance.robots[i].start;
  const Plan next = replan(f.instance, input, request());
  expectContinues(f.instance, input, next);
  EXPECT_EQ(next.stats.at("replan_warm"), 0.0);
  EXPECT_EQ(next.planner, "cipher");
  EXPECT_EQ(next.continuation->replannedRobots.size(), f.instance.robots.size());
  EXPECT_DOUBLE_EQ(next.continuation->commit, 2.0);
}

TEST(Replan, WithoutTheWarmAttemptEveryRobotIsPlannedColdFromTheEndOfTheCommitHorizon) {
  const Fleet f = planned(kRooms16);
  ReplanInput input = inputFor(f, 5.0);
  input.goals[3] = startOf(f.instance, 3);
  input.warm = false;
  const Plan next = replan(f.instance, input, request());
  expectContinues(f.instance, input, next);
  EXPECT_EQ(next.stats.at("replan_warm"), 0.0);
  EXPECT_EQ(next.planner, "cipher");
  EXPECT_LT((next.result[3].states.back().head<2>() - input.goals[3].head<2>()).norm(), 0.1);
  // Nothing changed, no warm attempt: still a cold plan of every robot, not the previous tails.
  ReplanInput same = inputFor(f, 2.0);
  same.warm = false;
  const Plan again = replan(f.instance, same, request());
  expectContinues(f.instance, same, again);
  EXPECT_EQ(again.stats.at("replan_warm"), 0.0);
}

TEST(Replan, AReportedRobotHoldsItsStateOverTheCommitHorizonThenIsReplanned) {
  const Fleet f = planned(kRooms16);
  ReplanInput input = inputFor(f, 5.0);
  // Robot 2 reports being 0.3 m off its planned position at t0 (the plan's own position at t0,
  // moved along x).
  Eigen::VectorXd off = f.plan.result[2].states[50];
  off[0] += 0.3;
  input.states[2] = off;
  const Plan next = replan(f.instance, input, request());
  expectContinues(f.instance, input, next);
  EXPECT_EQ(next.continuation->reportedRobots, (std::vector<int>{2}));
  EXPECT_EQ(next.continuation->replannedRobots, (std::vector<int>{2}));
  for (std::size_t k = 0; k <= 10; ++k) EXPECT_EQ(next.result[2].states[k], off) << k;
}

TEST(Replan, KinoCipherPlansOfUnicyclesAreReplannedWithActions) {
  const Fleet f = planned("rooms_70x70/seeds/8/1.yaml", "kino-cipher");
  ReplanInput input = inputFor(f, 4.0);
  input.goals[1] = startOf(f.instance, 1);
  const Plan next = replan(f.instance, input, request());
  expectContinues(f.instance, input, next);
  for (const Trajectory& t : next.result) EXPECT_EQ(t.actions.size() + 1, t.states.size());
}

TEST(Replan, BadInputIsNamedWithFieldAndRobot) {
  const Fleet f = planned("open_70x70/seeds/8/1.yaml");
  const auto fails = [&](const ReplanInput& input, const std::string& field, int robot,
                         const std::string& part) {
    const auto e = test::thrown([&] { (void)continuationOf(f.instance, input); });
    ASSERT_TRUE(e.has_value());
    EXPECT_EQ(e->field(), field) << e->what();
    EXPECT_EQ(e->robot(), robot) << e->what();
    EXPECT_TRUE(test::contains(e->what(), part)) << e->what();
  };
  fails(inputFor(f, -1.0), "t0", -1, "outside the previous plan");
  fails(inputFor(f, f.plan.makespan() + 1.0), "t0", -1, "outside the previous plan");
  fails(inputFor(f, 0.25), "t0", -1, "not on a step of the previous plan (dt = 0.1 s): 0.2 s or 0.3 s");
  fails(inputFor(f, 1.0, -1.0), "commit", -1, "commit horizon");
  ReplanInput input = inputFor(f, 1.0);
  input.goals[8] = f.instance.robots[0].goal;
  fails(input, "goals", 8, "no such robot: the instance has 8 robots (0 to 7)");
  input = inputFor(f, 1.0);
  input.goals[2] = Eigen::Vector2d(1.0, 1.0);
  fails(input, "goals", 2, "has 2 numbers; type 'unicycle_first_order_0_sphere' needs 3");
  input = inputFor(f, 1.0);
  input.goals[2] = Eigen::Vector3d(-5.0, 1.0, 0.0);
  fails(input, "goals", 2, "goal");
  input = inputFor(f, 1.0);
  input.states[4] = f.plan.result[5].states[10];  // on robot 5 at t0
  fails(input, "states", 4, "reported state");
  input = inputFor(f, 1.0);
  input.previous.status = PlanStatus::Timeout;
  fails(input, "previous", -1, "the previous plan is timeout, not solved");
}

TEST(Replan, AMovingFleetWithNothingChangedKeepsItsPlan) {
  const Fleet f = planned("rooms_70x70_second/seeds/8/1.yaml");
  const ReplanInput input = inputFor(f, 5.0);
  const ContinuationProblem c = continuationOf(f.instance, input);
  EXPECT_GT(std::count(c.moving.begin(), c.moving.end(), static_cast<char>(1)), 0);
  const Plan next = replan(f.instance, input, request());
  expectContinues(f.instance, input, next);
  EXPECT_TRUE(next.continuation->replannedRobots.empty());
  EXPECT_EQ(next.stats.at("replan_lead_steps"), 0.0);
  // At t0 = 0 with no commit every robot is at rest at its start: nothing changes either.
  const ReplanInput still = inputFor(f, 0.0, 0.0);
  expectContinues(f.instance, still, replan(f.instance, still, request()));
}

TEST(Replan, TheContinuityCheckNamesARobotThatLeavesTheCommitHorizon) {
  const Fleet f = planned(kRooms16);
  ReplanInput input = inputFor(f, 5.0, 1.0);
  Plan next = replan(f.instance, input, request());
  ASSERT_EQ(next.status, PlanStatus::Solved);
  EXPECT_TRUE(validateContinuation(f.plan, next, 5.0, 1.0).valid());
  Plan moved = next;
  moved.result[6].states[4][0] += 0.01;  // inside the horizon (steps 0-10)
  const ValidationReport report = validateContinuation(f.plan, moved, 5.0, 1.0);
  ASSERT_EQ(report.violations.size(), 1u);
  EXPECT_EQ(report.violations[0].kind, ViolationKind::CommitMismatch);
  EXPECT_EQ(report.violations[0].robot, 6);
  EXPECT_TRUE(test::contains(report.violations[0].message, "t = 5.4 s")) << report.violations[0].message;
  EXPECT_TRUE(validateContinuation(f.plan, moved, 5.0, 1.0, {6}).valid());  // a reported robot
  Plan later = next;
  if (later.result[6].states.size() > 12) {
    later.result[6].states[12][0] += 0.01;  // after the horizon: not this check's business
    EXPECT_TRUE(validateContinuation(f.plan, later, 5.0, 1.0).valid());
  }
}

TEST(Replan, ThePlanFileRecordsWhatItContinues) {
  Plan plan;
  plan.status = PlanStatus::Solved;
  plan.dt = 0.1;
  plan.result.resize(1);
  plan.result[0].states = {Eigen::Vector3d(1, 2, 0)};
  plan.continuation = Continuation{"old plan.yaml", 12.5, 1.0, {0, 3}, {3}, {}, {}};
  const std::string text = formatPlan(plan);
  EXPECT_TRUE(test::contains(text,
                             "based_on: \"old plan.yaml\"\nreplanned_from_s: 12.5\ncommit_s: 1\n"
                             "replanned_robots: [0, 3]\nreported_robots: [3]\n"))
      << text;
  const Plan back = parsePlan(text);
  ASSERT_TRUE(back.continuation.has_value());
  EXPECT_EQ(back.continuation->basedOn, "old plan.yaml");
  EXPECT_EQ(back.continuation->from, 12.5);
  EXPECT_EQ(back.continuation->replannedRobots, (std::vector<int>{0, 3}));
  EXPECT_EQ(back.continuation->reportedRobots, (std::vector<int>{3}));
  EXPECT_FALSE(parsePlan(formatPlan(Plan{})).continuation.has_value());
}

TEST(Replan, ThePlanFileCarriesTheExecutionDependencies) {
  Plan plan;
  plan.status = PlanStatus::Solved;
  plan.dt = 0.1;
  plan.result.resize(2);
  plan.result[0].states = {Eigen::Vector3d(1, 2, 0)};
  plan.result[1].states = {Eigen::Vector3d(3, 2, 0)};
  plan.execution = ExecutionDependencies{{{1, 4, 0, 7}, {1, 9, 0, 12}}, {{0, 1, 30}}};
  const std::string text = formatPlan(plan);
  EXPECT_TRUE(
      test::contains(text,
                     "dependencies:  # [robot, step, after, reached]\n  - [1, 4, 0, 7]\n  - [1, 9, 0, 12]\n"
                     "couplings:  # [a, b, step]\n  - [0, 1, 30]\n"))
      << text;
  const Plan back = parsePlan(text);
  ASSERT_TRUE(back.execution.has_value());
  EXPECT_EQ(back.execution->dependencies, plan.execution->dependencies);
  EXPECT_EQ(back.execution->couplings, plan.execution->couplings);
  const auto e = test::thrown(
      [&] { (void)parsePlan("status: solved\ndt: 0.1\ndependencies: [[1, -2, 0, 3]]\nresult: []\n"); });
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(e->field(), "dependencies[0]");
}

TEST(Replan, GoalAndStateFilesNameTheEntryAndRobot) {
  const Problem instance = test::loadShared("open_70x70/seeds/8/1.yaml");
  const auto goals = parseGoalChanges(
      "goals:\n  - {robot: 3, goal: [10, 10, 0]}\n  - {robot: 0, goal: [5, 6, 1]}\n", instance, "new.yaml");
  ASSERT_EQ(goals.size(), 2u);
  EXPECT_EQ(goals.at(3), Eigen::Vector3d(10, 10, 0));
  const auto states = parseReportedStates("states: [{robot: 5, state: [1, 2, 3]}]", instance, "now.yaml");
  EXPECT_EQ(states.at(5), Eigen::Vector3d(1, 2, 3));
  const auto fails = [&](const std::string& yaml, const std::string& field, int robot) {
    const auto e = test::thrown([&] { (void)parseGoalChanges(yaml, instance, "new.yaml"); });
    ASSERT_TRUE(e.has_value());
    EXPECT_EQ(e->field(), field) << e->what();
    EXPECT_EQ(e->robot(), robot) << e->what();
    EXPECT_EQ(e->file(), "new.yaml");
  };
  fails("goals: [{robot: 9, goal: [1, 1, 0]}]", "goals[0].robot", -1);
  fails("goals: [{robot: 1, goal: [1, 1, 0]}, {robot: 1, goal: [2, 2, 0]}]", "goals[1].robot", 1);
  fails("goals: [{robot: 1, goal: [1, 1]}]", "goals[0].goal", 1);
  fails("goals: [{robot: 1, goal: [1, 1, 0], speed: 2}]", "goals[0].speed", -1);
  fails("goal: []", "goal", -1);
}

}  // namespace
}  // namespace cipher

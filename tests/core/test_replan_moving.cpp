// Replanning robots with velocity states that are moving (core/replanning): a robot moving at
// the end of the commit horizon, or reporting a moving state, brakes to rest before it is
// replanned; the robots kept go on along their previous trajectories, moving or not.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "cipher/replanning/replan.hpp"
#include "core/replan_test_helpers.hpp"
#include "core/test_helpers.hpp"

namespace cipher {
namespace {

using test::expectContinues;
using test::Fleet;
using test::inputFor;

Fleet planned(const std::string& relative) {
  return test::planned(relative, "kino-cipher");
}

PlanRequest request() {
  return test::replanRequest("kino-cipher");
}

double speedOf(const Robot& r, const Eigen::VectorXd& s) {
  double v = 0.0;
  for (const int c : r.type->velocityIndices) v = std::max(v, std::abs(s[c]));
  return v;
}

/// The first step k >= `from` of the previous plan such that a robot (`robot`) is moving at
/// k + 10, the end of a 1 s commit horizon from k: a t0 whose replan of it needs a lead-in.
std::size_t movingStep(const Fleet& f, std::size_t from, int& robot) {
  const Trajectory& longest = *std::max_element(
      f.plan.result.begin(), f.plan.result.end(),
      [](const Trajectory& a, const Trajectory& b) { return a.states.size() < b.states.size(); });
  for (std::size_t k = from; k < longest.states.size(); ++k) {
    for (std::size_t i = 0; i < f.plan.result.size(); ++i) {
      const Trajectory& t = f.plan.result[i];
      if (k + 10 < t.states.size() && speedOf(f.instance.robots[i], t.states[k + 10]) > 0.05) {
        robot = static_cast<int>(i);
        return k;
      }
    }
  }
  ADD_FAILURE() << "no robot moves after step " << from;
  return from;
}

/// Robot `robot` of `next` slows down monotonically from step `from` until it rests.
void expectBrakes(const Fleet& f, const Plan& next, int robot, std::size_t from) {
  const Robot& r = f.instance.robots[static_cast<std::size_t>(robot)];
  const Trajectory& t = next.result[static_cast<std::size_t>(robot)];
  ASSERT_LT(from, t.states.size());
  EXPECT_GT(speedOf(r, t.states[from]), 0.0);
  double before = speedOf(r, t.states[from]);
  std::size_t k = from + 1;
  for (; k < t.states.size() && before > 0.0; ++k) {
    const double v = speedOf(r, t.states[k]);
    EXPECT_LE(v, before + 1e-12) << "step " << k;
    before = v;
  }
  EXPECT_EQ(before, 0.0) << "robot " << robot << " never comes to rest";
}

void replansAMovingRobot(const std::string& relative) {
  const Fleet f = planned(relative);
  int robot = -1;
  const std::size_t k0 = movingStep(f, 30, robot);
  ReplanInput input = inputFor(f, static_cast<double>(k0) * f.plan.dt);
  const ContinuationProblem c = continuationOf(f.instance, input);
  ASSERT_EQ(c.moving[static_cast<std::size_t>(robot)], 1);
  input.goals[robot] = f.instance.robots[static_cast<std::size_t>(robot)].start;
  const Plan next = replan(f.instance, input, request());
  expectContinues(f.instance, input, next);
  ASSERT_TRUE(next.continuation.has_value());
  const std::vector<int>& replanned = next.continuation->replannedRobots;
  EXPECT_NE(std::find(replanned.begin(), replanned.end(), robot), replanned.end());
  EXPECT_GT(next.stats.at("replan_lead_steps"), 0.0);
  EXPECT_EQ(next.stats.at("replan_warm"), 1.0);  // around the kept robots, moving ones included
  expectBrakes(f, next, robot, c.commitSteps);
  // The robots not replanned keep their previous trajectories whole, moving or not.
  for (std::size_t i = 0; i < f.instance.robots.size(); ++i) {
    if (std::find(replanned.begin(), replanned.end(), static_cast<int>(i)) != replanned.end()) continue;
    const Trajectory& old = f.plan.result[i];
    const Trajectory& now = next.result[i];
    ASSERT_EQ(now.states.size() + k0, std::max(old.states.size(), k0 + 1)) << "robot " << i;
    for (std::size_t k = 0; k < now.states.size(); ++k) EXPECT_EQ(now.states[k], old.states[k0 + k]);
  }
}

TEST(ReplanMoving, AUnicycleMovingAtTheEndOfTheCommitHorizonBrakesToRestThenIsReplanned) {
  replansAMovingRobot("rooms_70x70_second/seeds/8/1.yaml");
}

TEST(ReplanMoving, ADoubleIntegratorMovingAtTheEndOfTheCommitHorizonBrakesToRestThenIsReplanned) {
  replansAMovingRobot("open_70x70_double/seeds/8/1.yaml");
}

TEST(ReplanMoving, AReportedMovingStateBrakesFromWhereTheRobotIs) {
  const Fleet f = planned("open_70x70_second/seeds/8/1.yaml");
  int robot = -1;
  const std::size_t k0 = movingStep(f, 20, robot) + 10;
  ReplanInput input = inputFor(f, static_cast<double>(k0) * f.plan.dt);
  // Where the robot really is: 0.2 m to the side of its plan, at its planned velocity.
  Eigen::VectorXd now = f.plan.result[static_cast<std::size_t>(robot)].states[k0];
  now[1] += 0.2;
  input.states[robot] = now;
  const Plan next = replan(f.instance, input, request());
  expectContinues(f.instance, input, next);
  EXPECT_EQ(next.continuation->reportedRobots, (std::vector<int>{robot}));
  EXPECT_EQ(next.result[static_cast<std::size_t>(robot)].states[0], now);
  expectBrakes(f, next, robot, 0);
}

TEST(ReplanMoving, AColdReplanBrakesEveryMovingRobotFirst) {
  const Fleet f = planned("open_70x70_second/seeds/8/1.yaml");
  int robot = -1;
  const std::size_t k0 = movingStep(f, 30, robot);
  ReplanInput input = inputFor(f, static_cast<double>(k0) * f.plan.dt);
  input.warm = false;
  input.goals[robot] = f.instance.robots[static_cast<std::size_t>(robot)].start;
  const Plan next = replan(f.instance, input, request());
  expectContinues(f.instance, input, next);
  EXPECT_EQ(next.stats.at("replan_warm"), 0.0);
  const ContinuationProblem c = continuationOf(f.instance, input);
  const ContinuationProblem all = withLeadIn(c, std::vector<char>(f.instance.robots.size(), 1), f.plan.dt);
  EXPECT_EQ(next.stats.at("replan_lead_steps"), static_cast<double>(all.leadSteps));
  for (std::size_t i = 0; i < f.instance.robots.size(); ++i) {
    EXPECT_EQ(all.afterCommit.robots[i].start, next.result[i].states[c.commitSteps + all.leadSteps]);
    EXPECT_EQ(speedOf(f.instance.robots[i], all.afterCommit.robots[i].start), 0.0) << "robot " << i;
    if (c.moving[i] != 0) expectBrakes(f, next, static_cast<int>(i), c.commitSteps);
  }
}

TEST(ReplanMoving, TheLeadInKeepsTheOthersOnTheirTrajectories) {
  const Fleet f = planned("rooms_70x70_second/seeds/8/1.yaml");
  int robot = -1;
  const std::size_t k0 = movingStep(f, 30, robot);
  const ContinuationProblem c = continuationOf(f.instance, inputFor(f, static_cast<double>(k0) * f.plan.dt));
  std::vector<char> planned(f.instance.robots.size(), 0);
  planned[static_cast<std::size_t>(robot)] = 1;
  const ContinuationProblem a = withLeadIn(c, planned, f.plan.dt);
  ASSERT_GT(a.leadSteps, 0u);
  for (std::size_t i = 0; i < planned.size(); ++i) {
    const Trajectory& old = f.plan.result[i];
    ASSERT_EQ(a.prefixes[i].states.size(), c.commitSteps + a.leadSteps + 1);
    ASSERT_EQ(a.prefixes[i].actions.size(), c.commitSteps + a.leadSteps);
    EXPECT_EQ(a.afterCommit.robots[i].start, a.prefixes[i].states.back());
    if (planned[i] != 0) continue;
    for (std::size_t k = 0; k < a.prefixes[i].states.size(); ++k)
      EXPECT_EQ(a.prefixes[i].states[k], old.states[std::min(k0 + k, old.states.size() - 1)]);
    EXPECT_EQ(a.keptTails[i].states.front(), a.prefixes[i].states.back());
  }
  // Nobody planned is moving: no lead-in.
  std::vector<char> resting(planned.size(), 0);
  EXPECT_EQ(withLeadIn(c, resting, f.plan.dt).leadSteps, 0u);
  // A robot with a new goal has no tail to keep: it brakes whatever `planned` says.
  ReplanInput changed = inputFor(f, static_cast<double>(k0) * f.plan.dt);
  changed.goals[robot] = f.instance.robots[static_cast<std::size_t>(robot)].start;
  EXPECT_EQ(withLeadIn(continuationOf(f.instance, changed), resting, f.plan.dt).leadSteps, a.leadSteps);
}

/// A double integrator's run from `r`'s start along the unit vector `u`: 1 s accelerating at
/// 1 m/s^2, `cruise` steps at 1 m/s, 1 s braking; `r`'s goal becomes where it stops.
Trajectory run(Robot& r, const Eigen::Vector2d& u, int cruise, double dt) {
  Trajectory t;
  t.states.push_back(r.start);
  const auto drive = [&](double a, int steps) {
    for (int k = 0; k < steps; ++k) {
      t.actions.push_back(a * u);
      t.states.push_back(r.type->propagate(t.states.back(), t.actions.back(), dt));
    }
  };
  drive(1.0, 10);
  drive(0.0, cruise);
  drive(-1.0, 10);
  t.states.back()[2] = t.states.back()[3] = 0.0;  // exactly at rest (Euler leaves 1e-16)
  r.goal = t.states.back();
  return t;
}

TEST(ReplanMoving, AKeptRobotTheBrakingWouldHitIsReplannedTooInALargeMovingFleet) {
  // 120 robots cruising along x in lanes (moving at the end of the lead-in: more than the
  // validator's 100 violations, had the prefix check counted them), robot 120 along x in the top
  // lane, and robot 121 crossing that lane along y at 3.5-3.9 s, behind robot 120 (0.22 m or
  // more apart). Robot 120 gets a new goal at t0 = 2 s: braking from t0 + 1 s it would be hit by
  // robot 121, which is therefore replanned too.
  Fleet f;
  f.instance.workspace.max = Eigen::Vector2d(60.0, 130.0);
  const double dt = 0.1;
  f.plan.status = PlanStatus::Solved;
  f.plan.dt = dt;
  for (int i = 0; i < 120; ++i) {
    Robot r = test::restingRobot("double_integrator_0", 2.0, 2.0 + i, 2.0, 2.0 + i);
    f.plan.result.push_back(run(r, Eigen::Vector2d::UnitX(), 40, dt));
    f.instance.robots.push_back(r);
  }
  Robot ahead = test::restingRobot("double_integrator_0", 10.5, 125.0, 10.5, 125.0);
  f.plan.result.push_back(run(ahead, Eigen::Vector2d::UnitX(), 40, dt));
  f.instance.robots.push_back(ahead);
  Robot crossing = test::restingRobot("double_integrator_0", 13.4, 121.8, 13.4, 121.8);
  f.plan.result.push_back(run(crossing, Eigen::Vector2d::UnitY(), 53, dt));
  f.instance.robots.push_back(crossing);
  ValidationOptions all;
  all.requireActions = true;
  ASSERT_TRUE(validatePlan(f.instance, f.plan, all).valid())
      << validatePlan(f.instance, f.plan, all).violations[0].message;

  ReplanInput input = inputFor(f, 2.0);
  Eigen::VectorXd goal = ahead.goal;
  goal[0] += 3.0;
  input.goals[120] = goal;
  const Plan next = replan(f.instance, input, request());
  expectContinues(f.instance, input, next);
  EXPECT_EQ(next.stats.at("replan_warm"), 1.0);
  EXPECT_EQ(next.continuation->replannedRobots, (std::vector<int>{120, 121}));
  expectBrakes(f, next, 120, 10);
  expectBrakes(f, next, 121, 10);
}

TEST(ReplanMoving, AReportedVelocityOutsideTheTypesBoundsIsNamed) {
  const Fleet f = planned("open_70x70_second/seeds/8/1.yaml");
  ReplanInput input = inputFor(f, 2.0);
  Eigen::VectorXd now = f.plan.result[3].states[20];
  now[3] = 0.9;  // v; the type's bound is 0.5
  input.states[3] = now;
  const auto e = test::thrown([&] { (void)continuationOf(f.instance, input); });
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(e->field(), "states");
  EXPECT_EQ(e->robot(), 3);
  EXPECT_TRUE(test::contains(e->what(), "v = 0.9 is outside")) << e->what();
}

TEST(ReplanMoving, ABrakingThatWouldTakeForEverIsRefused) {
  // A type made to decelerate at 1e-9 m/s^2 (a custom row may): from 0.5 m/s it would brake for
  // 5e8 s. Such a robot moving at the end of the commit horizon with a new goal, or reporting
  // such a state, is refused instead of braking for ever.
  auto slow = std::make_shared<RobotType>(*findRobotType("double_integrator_0"));
  slow->name = "slow_brake";
  slow->actionLower = {-1e-9, -1e-9};
  slow->actionUpper = {1e-9, 1e-9};
  Fleet f;
  f.instance.workspace.max = Eigen::Vector2d(20.0, 20.0);
  Robot r = test::restingRobot("double_integrator_0", 2.0, 2.0, 2.0, 2.0);
  r.type = slow;
  f.plan.status = PlanStatus::Solved;
  f.plan.dt = 0.1;
  Trajectory t;
  for (int k = 0; k <= 30; ++k) {  // cruising along x at 0.5 m/s, as far as this test cares
    Eigen::VectorXd s = r.start;
    s[0] += 0.05 * k;
    s[2] = 0.5;
    t.states.push_back(s);
    if (k < 30) t.actions.push_back(Eigen::Vector2d::Zero());
  }
  r.goal = t.states.back();
  f.plan.result.push_back(t);
  f.instance.robots.push_back(r);
  const auto refused = [&](const ReplanInput& input, const std::string& field) {
    const auto e = test::thrown([&] { (void)continuationOf(f.instance, input); });
    ASSERT_TRUE(e.has_value());
    EXPECT_EQ(e->field(), field);
    EXPECT_EQ(e->robot(), 0);
    EXPECT_TRUE(
        test::contains(e->what(), "braking to rest at type 'slow_brake''s action bounds would take 5e+08 s"))
        << e->what();
  };
  ReplanInput withGoal = inputFor(f, 1.0);
  withGoal.goals[0] = r.start;
  refused(withGoal, "commit");
  ReplanInput reported = inputFor(f, 1.0, 0.0);
  reported.states[0] = t.states[10];
  refused(reported, "states");
  // Kept, it need not brake (it goes on); a cold replan of every robot cannot have it.
  ReplanInput kept = inputFor(f, 1.0);
  EXPECT_EQ(continuationOf(f.instance, kept).moving, std::vector<char>{1});
  kept.warm = false;
  const Plan cold = replan(f.instance, kept, request());
  EXPECT_EQ(cold.status, PlanStatus::Failed);
  EXPECT_TRUE(test::contains(cold.reason, "robot 0 cannot brake to rest within 1e+04 s")) << cold.reason;
}

}  // namespace
}  // namespace cipher

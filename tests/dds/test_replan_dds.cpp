// Replanning through the service (protocol 6), end to end on domains 190-196: a replan naming a
// plan the server keeps, robots leaving and joining, robots with velocity states in motion, one
// sending the plan in full, one sent while
// the plan it continues is still being made, plans that expired or never existed, another
// process with the plan's id, and bad replan input named by field and robot. Every new plan is validated from
// t0 and checked to keep the previous plan over the commit horizon.

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <thread>

#include "cipher/execution/dependencies.hpp"
#include "cipher/planning/registry.hpp"
#include "cipher/replanning/fleet_change.hpp"
#include "cipher/replanning/replan.hpp"
#include "dds_test_helpers.hpp"

namespace cipher::testing {
namespace {

using cipher::client::Client;
using cipher::client::Outcome;
using cipher::client::ReplanGoal;

cipher::Problem fleet8() {
  return cipher::loadInstance(instance("rooms_70x70/seeds/8/1.yaml"));
}

// New goals: robots 3 and 5 go back to their starts.
ReplanInput homeward(const cipher::Problem& problem, double t0) {
  ReplanInput input;
  input.t0 = t0;
  input.commit = 1.0;
  input.goals[3] = problem.robots[3].start;
  input.goals[5] = problem.robots[5].start;
  return input;
}

// A plan that continues `previous` as `input` asks: valid from t0 (new starts and goals), equal to
// the previous plan over the commit horizon, with the dependencies the server derived.
void expectContinues(const cipher::Problem& problem, const cipher::Plan& previous, ReplanInput input,
                     const GoalResult& result) {
  ASSERT_EQ(result.outcome, Outcome::Succeeded) << result.errorCode << ": " << result.message;
  const cipher::Plan& plan = result.plan;
  ASSERT_EQ(plan.status, cipher::PlanStatus::Solved);
  input.previous = previous;
  const ContinuationProblem continuation = continuationOf(problem, input);
  const auto valid = validatePlan(continuation.fromT0, plan);
  EXPECT_TRUE(valid.valid()) << (valid.valid() ? "" : valid.violations.front().message);
  const auto continues = validateContinuation(previous, plan, input.t0, input.commit);
  EXPECT_TRUE(continues.valid()) << (continues.valid() ? "" : continues.violations.front().message);
  ASSERT_TRUE(plan.continuation.has_value());
  EXPECT_DOUBLE_EQ(plan.continuation->from, input.t0);
  EXPECT_DOUBLE_EQ(plan.continuation->commit, input.commit);
  for (const auto& [robot, goal] : input.goals) {
    const auto& replanned = plan.continuation->replannedRobots;
    EXPECT_NE(std::find(replanned.begin(), replanned.end(), robot), replanned.end()) << "robot " << robot;
  }
  ASSERT_TRUE(plan.execution.has_value());
  const ExecutionDependencies derived = deriveDependencies(problem, plan);
  EXPECT_EQ(plan.execution->dependencies, derived.dependencies);
  EXPECT_EQ(plan.execution->couplings, derived.couplings);
}

cipher::client::GoalOptions on(const std::string& server) {
  cipher::client::GoalOptions options;
  options.serverId = server;
  return options;
}

GoalResult planned(Client& client, const cipher::Problem& problem, const std::string& server) {
  GoalResult result = await(client.sendGoal(problem, request(10.0, "cipher"), {}, on(server)));
  expectValidPlan(problem, result);
  return result;
}

// Waits `seconds`, then plans with the built-in cipher: a plan that is still being made when the
// replan that continues it arrives.
class SlowPlanner : public cipher::Planner {
 public:
  std::string name() const override { return "slow-cipher"; }
  cipher::PlannerOutput solve(const cipher::Problem& problem,
                              const cipher::PlanningContext& context) override {
    const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(1500);
    while (std::chrono::steady_clock::now() < until && !context.stop.shouldStop()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return cipher::PlannerRegistry::builtin().create("cipher")->solve(problem, context);
  }
};

TEST(ReplanDds, ByIdContinuesThePlanTheServerKeeps) {
  cipher::server::Server server(serverConfig(190, "keeper"));
  Client client(clientOptions(190));
  ASSERT_TRUE(client.waitForServers(Millis(10000)));
  const cipher::Problem problem = fleet8();
  const GoalResult first = planned(client, problem, "keeper");
  ReplanGoal goal;
  goal.basedOn = first.goalId;
  goal.input = homeward(problem, 3.0);
  const GoalResult next = await(client.sendReplan(problem, goal, request(10.0, "cipher"), {}, on("keeper")));
  expectContinues(problem, first.plan, goal.input, next);
  EXPECT_EQ(next.plan.continuation->basedOn, first.goalId);
  // The kept plan's dependencies were reused (the same as derived in full: expectContinues).
  EXPECT_EQ(next.plan.stats.at("dependencies_reused"), 1.0);
  // A replan of the replan: the server keeps every solved plan, replans included. Its problem is
  // the instance the replanned plan solves: robots 3 and 5 have their new goals.
  cipher::Problem moved = problem;
  for (const auto& [robot, target] : goal.input.goals)
    moved.robots[static_cast<std::size_t>(robot)].goal = target;
  ReplanGoal again;
  again.basedOn = next.goalId;
  again.input.t0 = 2.0;
  again.input.goals[0] = problem.robots[0].start;
  expectContinues(moved, next.plan, again.input,
                  await(client.sendReplan(moved, again, request(10.0, "cipher"), {}, on("keeper"))));
}

// Robots leaving and joining travel with the replan: the result is a plan of the changed fleet
// (domain 195), checked against it as a local replan would be.
TEST(ReplanDds, RobotsLeaveAndJoinThroughTheServer) {
  cipher::server::Server server(serverConfig(195, "fleet"));
  Client client(clientOptions(195));
  ASSERT_TRUE(client.waitForServers(Millis(10000)));
  const cipher::Problem problem = fleet8();
  const GoalResult first = planned(client, problem, "fleet");
  ReplanGoal goal;
  goal.basedOn = first.goalId;
  goal.input.t0 = 3.0;
  goal.change.removed = {1};
  cipher::Robot joining = problem.robots[1];
  joining.start = first.plan.result[1].states[30];  // where robot 1 is at t0: it hands over there
  goal.change.added.push_back(joining);
  const GoalResult next = await(client.sendReplan(problem, goal, request(10.0, "cipher"), {}, on("fleet")));
  ASSERT_EQ(next.outcome, Outcome::Succeeded) << next.message;
  ASSERT_EQ(next.plan.result.size(), problem.robots.size());
  ReplanInput input = goal.input;
  input.previous = first.plan;
  const ChangedFleet changed = applyFleetChange(problem, input, goal.change);
  const auto valid = validatePlan(continuationOf(changed.instance, changed.input).fromT0, next.plan);
  EXPECT_TRUE(valid.valid()) << (valid.valid() ? "" : valid.violations.front().message);
  const auto kept = validateContinuation(changed.input.previous, next.plan, 3.0, 1.0, changed.added);
  EXPECT_TRUE(kept.valid()) << (kept.valid() ? "" : kept.violations.front().message);
  ASSERT_TRUE(next.plan.continuation.has_value());
  EXPECT_EQ(next.plan.continuation->removedRobots, std::vector<int>{1});
  EXPECT_EQ(next.plan.continuation->addedRobots, std::vector<int>{7});
  ASSERT_TRUE(next.plan.execution.has_value());
  EXPECT_EQ(next.plan.execution->dependencies, deriveDependencies(changed.instance, next.plan).dependencies);
  EXPECT_EQ(next.plan.execution->couplings, deriveDependencies(changed.instance, next.plan).couplings);
  EXPECT_EQ(next.plan.stats.at("dependencies_reused"), 1.0);
  // A robot index that is not the problem's is named.
  goal.change.removed = {8};
  const GoalResult refused =
      await(client.sendReplan(problem, goal, request(10.0, "cipher"), {}, on("fleet")));
  EXPECT_EQ(refused.outcome, Outcome::Rejected);
  EXPECT_EQ(refused.errorField, "remove[0]");
}

// Second-order unicycles in motion (domain 196): a robot moving at t0 + h gets a new goal and
// another reports a moving state (its velocities included); the server brakes both to rest and
// replans them, the others keep their trajectories, and the result is checked as a local one.
TEST(ReplanDds, MovingRobotsWithVelocityStatesAreReplanned) {
  cipher::server::Server server(serverConfig(196, "moving"));
  Client client(clientOptions(196));
  ASSERT_TRUE(client.waitForServers(Millis(10000)));
  const cipher::Problem problem = cipher::loadInstance(instance("rooms_70x70_second/seeds/8/1.yaml"));
  const GoalResult first = await(client.sendGoal(problem, request(10.0, "kino-cipher"), {}, on("moving")));
  expectValidPlan(problem, first);
  const auto movingAt = [&](std::size_t robot, std::size_t k) {
    const auto& states = first.plan.result[robot].states;
    return k < states.size() && !cipher::atRest(*problem.robots[robot].type, states[k]);
  };
  ReplanGoal goal;
  goal.basedOn = first.goalId;
  goal.input.t0 = 5.0;
  int withGoal = -1;
  int reporting = -1;
  for (std::size_t i = 0; i < problem.robots.size(); ++i) {
    if (withGoal < 0 && movingAt(i, 60)) {
      withGoal = static_cast<int>(i);
    } else if (reporting < 0 && movingAt(i, 50)) {
      reporting = static_cast<int>(i);
    }
  }
  ASSERT_GE(withGoal, 0);
  ASSERT_GE(reporting, 0);
  goal.input.goals[withGoal] = problem.robots[static_cast<std::size_t>(withGoal)].start;
  Eigen::VectorXd now = first.plan.result[static_cast<std::size_t>(reporting)].states[50];
  now[0] += 0.1;  // 10 cm off its plan, at its planned velocities
  goal.input.states[reporting] = now;
  const GoalResult next =
      await(client.sendReplan(problem, goal, request(10.0, "kino-cipher"), {}, on("moving")));
  ASSERT_EQ(next.outcome, Outcome::Succeeded) << next.errorCode << ": " << next.message;
  ReplanInput input = goal.input;
  input.previous = first.plan;
  cipher::ValidationOptions options;
  options.requireActions = true;
  const auto valid = validatePlan(continuationOf(problem, input).fromT0, next.plan, options);
  EXPECT_TRUE(valid.valid()) << (valid.valid() ? "" : valid.violations.front().message);
  const auto kept = validateContinuation(first.plan, next.plan, 5.0, 1.0, {reporting});
  EXPECT_TRUE(kept.valid()) << (kept.valid() ? "" : kept.violations.front().message);
  ASSERT_TRUE(next.plan.continuation.has_value());
  EXPECT_EQ(next.plan.continuation->reportedRobots, std::vector<int>{reporting});
  const auto& replanned = next.plan.continuation->replannedRobots;
  for (const int robot : {withGoal, reporting})
    EXPECT_NE(std::find(replanned.begin(), replanned.end(), robot), replanned.end()) << "robot " << robot;
  EXPECT_EQ(next.plan.result[static_cast<std::size_t>(reporting)].states[0], now);
}

TEST(ReplanDds, ThePreviousPlanSentInFull) {
  cipher::server::Server server(serverConfig(191, "full"));
  Client client(clientOptions(191));
  ASSERT_TRUE(client.waitForServers(Millis(10000)));
  cipher::Problem problem = fleet8();
  problem.robots.resize(3);  // a plan small enough to travel inside one goal
  const GoalResult first = planned(client, problem, "full");
  ReplanGoal goal;
  goal.input.previous = first.plan;
  goal.input.basedOn = "fleet8-first.yaml";
  // Late on the plan: the client sends only the steps from t0 on (a replan reads no earlier ones).
  goal.input.t0 = std::floor(0.7 * first.plan.makespan() / first.plan.dt) * first.plan.dt;
  goal.input.goals[1] = problem.robots[1].start;
  const GoalResult next = await(client.sendReplan(problem, goal, request(10.0, "cipher")));
  expectContinues(problem, first.plan, goal.input, next);
  EXPECT_EQ(next.plan.continuation->basedOn, "fleet8-first.yaml");
  EXPECT_EQ(next.plan.stats.at("dependencies_reused"), 0.0);  // a plan sent has no dependencies
  // Eight robots' plan does not fit in one goal: refused by the client, naming the field.
  const cipher::Problem eight = fleet8();
  const GoalResult big = planned(client, eight, "full");
  ReplanGoal tooLarge;
  tooLarge.input = homeward(eight, 3.0);
  tooLarge.input.previous = big.plan;
  const GoalResult refused = await(client.sendReplan(eight, tooLarge, request(10.0, "cipher")));
  EXPECT_EQ(refused.outcome, Outcome::Rejected);
  EXPECT_EQ(refused.errorCode, "limit_exceeded");
  EXPECT_EQ(refused.errorField, "replan.previous");
}

TEST(ReplanDds, AReplanWhileThePreviousGoalIsStillPlanningWaitsForItsPlan) {
  cipher::PlannerRegistry registry = cipher::PlannerRegistry::builtin();
  registry.add("slow-cipher", "test", [] { return std::make_unique<SlowPlanner>(); });
  auto config = serverConfig(192, "busy");
  config.registry = &registry;
  cipher::server::Server server(config);
  Client client(clientOptions(192));
  ASSERT_TRUE(client.waitForServers(Millis(10000)));
  const cipher::Problem problem = fleet8();
  const auto base = client.sendGoal(problem, request(10.0, "slow-cipher"), {}, on("busy"));
  ReplanGoal goal;
  goal.basedOn = base.goalId();
  goal.input = homeward(problem, 3.0);
  const auto replan = client.sendReplan(problem, goal, request(10.0, "cipher"), {}, on("busy"));
  // Sent before the base plan exists: the replan waits for it on the server.
  EXPECT_NE(base.result().wait_for(std::chrono::milliseconds(200)), std::future_status::ready);
  const GoalResult first = await(base);
  expectValidPlan(problem, first);
  const GoalResult next = await(replan);
  expectContinues(problem, first.plan, goal.input, next);
  EXPECT_EQ(next.plan.continuation->basedOn, first.goalId);
  // The kept plan's dependencies were reused (the same as derived in full: expectContinues).
  EXPECT_EQ(next.plan.stats.at("dependencies_reused"), 1.0);

  // The base fails (a goal no planner reaches, given little time): the waiting replan is refused
  // when it ends, saying so.
  const cipher::Problem sealed = sealedProblem();
  cipher::PlanRequest brief = request(0.5, "slow-cipher");
  const auto doomed = client.sendGoal(sealed, brief, {}, on("busy"));
  ReplanGoal orphan;
  orphan.basedOn = doomed.goalId();
  orphan.input.t0 = 0.0;
  const GoalResult refused = await(client.sendReplan(sealed, orphan, request(5.0, "cipher"), {}, on("busy")));
  EXPECT_NE(await(doomed).outcome, Outcome::Succeeded);
  EXPECT_EQ(refused.outcome, Outcome::Rejected);
  EXPECT_EQ(refused.errorCode, "plan_not_solved");
  EXPECT_EQ(refused.errorField, "replan.based_on");
  EXPECT_TRUE(refused.badInput);
  EXPECT_NE(refused.message.find("no plan to continue"), std::string::npos) << refused.message;
}

TEST(ReplanDds, AnExpiredOrUnknownPlanIsAClearError) {
  auto config = serverConfig(193, "forgetful");
  config.planKeepS = 1.0;
  config.planKeepCount = 1;
  cipher::server::Server server(config);
  Client client(clientOptions(193));
  ASSERT_TRUE(client.waitForServers(Millis(10000)));
  const cipher::Problem problem = fleet8();
  const GoalResult first = planned(client, problem, "forgetful");
  const GoalResult second = planned(client, problem, "forgetful");  // pushes out the first
  ReplanGoal goal;
  goal.input = homeward(problem, 3.0);
  goal.basedOn = first.goalId;
  GoalResult refused = await(client.sendReplan(problem, goal, request(10.0, "cipher"), {}, on("forgetful")));
  EXPECT_EQ(refused.outcome, Outcome::Rejected);
  EXPECT_EQ(refused.errorCode, "plan_expired");
  EXPECT_EQ(refused.errorField, "replan.based_on");
  EXPECT_TRUE(refused.badInput);
  EXPECT_NE(refused.message.find("plan_keep_count"), std::string::npos) << refused.message;
  // The second expires after plan_keep_s.
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  goal.basedOn = second.goalId;
  refused = await(client.sendReplan(problem, goal, request(10.0, "cipher"), {}, on("forgetful")));
  EXPECT_EQ(refused.errorCode, "plan_expired");
  EXPECT_NE(refused.message.find("plan_keep_s"), std::string::npos) << refused.message;
  // An id the server never answered.
  goal.basedOn = "0f0e0d0c-0b0a-4908-8706-050403020100";
  refused = await(client.sendReplan(problem, goal, request(10.0, "cipher"), {}, on("forgetful")));
  EXPECT_EQ(refused.errorCode, "unknown_plan");
  EXPECT_NE(refused.message.find("never had a plan"), std::string::npos) << refused.message;
  // By id without naming the server: refused by the client.
  refused = await(client.sendReplan(problem, goal, request(10.0, "cipher")));
  EXPECT_EQ(refused.errorField, "server");
  goal.basedOn = "nope";
  refused = await(client.sendReplan(problem, goal, request(10.0, "cipher"), {}, on("forgetful")));
  EXPECT_EQ(refused.errorField, "based_on");
}

TEST(ReplanDds, BadReplanInputIsNamedAndAnotherProcessWithThePlanIdMayContinueIt) {
  cipher::server::Server server(serverConfig(194, "strict"));
  Client client(clientOptions(194));
  ASSERT_TRUE(client.waitForServers(Millis(10000)));
  const cipher::Problem problem = fleet8();
  const GoalResult first = planned(client, problem, "strict");
  const auto refusedFor = [&](ReplanInput input) {
    ReplanGoal goal;
    goal.basedOn = first.goalId;
    goal.input = std::move(input);
    return await(client.sendReplan(problem, goal, request(10.0, "cipher"), {}, on("strict")));
  };
  ReplanInput input = homeward(problem, 3.0);
  input.goals[12] = problem.robots[0].start;
  GoalResult refused = refusedFor(input);
  EXPECT_EQ(refused.outcome, Outcome::Rejected);
  EXPECT_EQ(refused.errorField, "replan.goals[2].robot");
  EXPECT_EQ(refused.errorRobot, 12);
  input = homeward(problem, 3.05);  // not on a step
  refused = refusedFor(input);
  EXPECT_EQ(refused.errorField, "t0");
  input = homeward(problem, 3.0);
  input.states[2] = problem.robots[4].start;  // robot 2 reported where robot 4 starts... on robot 4
  input.states[4] = problem.robots[4].start;
  refused = refusedFor(input);
  EXPECT_EQ(refused.outcome, Outcome::Rejected);
  EXPECT_EQ(refused.errorField, "states");
  EXPECT_TRUE(refused.badInput);

  // Without DDS-Security the plan's id is what entitles a replan: another process that has it
  // (a fleet manager restarted, the CLI with the plan file) continues the plan. With security,
  // only the same identity may (test_security.cpp).
  Client another(clientOptions(194));
  ASSERT_TRUE(another.waitForServers(Millis(10000)));
  ReplanGoal theirs;
  theirs.basedOn = first.goalId;
  theirs.input = homeward(problem, 3.0);
  expectContinues(problem, first.plan, theirs.input,
                  await(another.sendReplan(problem, theirs, request(10.0, "cipher"), {}, on("strict"))));
}

}  // namespace
}  // namespace cipher::testing

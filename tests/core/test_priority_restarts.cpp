// The priority-restart driver shared by the prioritized baselines (planPrioritized,
// kino-decoupled-rrt): attempts, reordering, events, statuses and stats, with a scripted
// placement callback instead of a planner.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "cipher/prioritized/prioritized.hpp"
#include "test_helpers.hpp"

namespace cipher {
namespace {

class Recorder : public ProgressObserver {
 public:
  void onEvent(const ProgressEvent& event) override {
    if (const auto* e = std::get_if<events::RobotPlanned>(&event)) {
      planned.push_back(std::to_string(e->robot) + (e->success ? "+" : "-"));
    } else if (const auto* m = std::get_if<events::Message>(&event)) {
      messages.push_back(m->text);
    }
  }
  std::vector<std::string> planned;  ///< "2+" placed, "2-" not
  std::vector<std::string> messages;
};

Problem threeRobots() {
  Problem p = test::openProblem(10.0);
  p.robots = {test::diskRobot(1.0, 1.0, 9.0, 1.0), test::diskRobot(1.0, 5.0, 9.0, 5.0),
              test::diskRobot(1.0, 9.0, 9.0, 9.0)};
  return p;
}

/// A trajectory that tells which robot and attempt it was made for.
Trajectory marker(int robot, int attempt) {
  Trajectory t;
  t.states = {Eigen::Vector3d(robot, attempt, 0.0), Eigen::Vector3d(robot + 1.0, attempt, 0.0)};
  t.actions = {Eigen::Vector2d::Zero()};
  return t;
}

struct Call {
  int attempt;
  std::vector<int> order;
  std::size_t position;
  std::size_t placed;
};

TEST(PriorityRestarts, TheRobotThatCannotBePlacedGoesFirstAndTheNextAttemptStartsAfresh) {
  const Problem problem = threeRobots();
  Recorder recorder;
  const PlanningContext context{StopCondition::after(30.0), 1, &recorder, {}};
  std::vector<Call> calls;
  const PlaceRobot place = [&](int attempt, const std::vector<int>& order, std::size_t position,
                               const std::vector<MovingDisk>& placed) -> RobotPlacement {
    calls.push_back({attempt, order, position, placed.size()});
    const int robot = order[position];
    // Everything placed so far is passed in, in the order's sequence, with its radius.
    for (std::size_t p = 0; p < placed.size(); ++p) {
      EXPECT_EQ(placed[p].trajectory->states.front()[0], order[p]);
      EXPECT_EQ(placed[p].trajectory->states.front()[1], attempt);
      EXPECT_EQ(placed[p].radius, problem.robots[static_cast<std::size_t>(order[p])].radius());
    }
    if (attempt == 0 && robot == 2) return {std::nullopt, "robot 2: blocked"};
    return {marker(robot, attempt), {}};
  };
  const PlannerOutput out = runPriorityRestarts(problem, context, {0, 1, 2}, 5, "test", place);

  ASSERT_EQ(out.status, PlanStatus::Solved) << out.reason;
  EXPECT_EQ(out.stats.at("restarts"), 1.0);
  ASSERT_EQ(out.trajectories.size(), 3u);
  for (int robot = 0; robot < 3; ++robot) {
    EXPECT_EQ(out.trajectories[static_cast<std::size_t>(robot)].states, marker(robot, 1).states);
  }
  ASSERT_EQ(calls.size(), 6u);
  EXPECT_EQ(calls[2].order, (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(calls[2].placed, 2u);
  for (std::size_t c = 3; c < 6; ++c) {
    EXPECT_EQ(calls[c].attempt, 1);
    EXPECT_EQ(calls[c].order, (std::vector<int>{2, 0, 1}));
    EXPECT_EQ(calls[c].position, c - 3);
    EXPECT_EQ(calls[c].placed, c - 3);
  }
  EXPECT_EQ(recorder.planned, (std::vector<std::string>{"0+", "1+", "2-", "2+", "0+", "1+"}));
  EXPECT_EQ(recorder.messages, (std::vector<std::string>{"robot 2: blocked; restarting with robot 2 first"}));
}

TEST(PriorityRestarts, MovesTheFailedRobotToTheFrontKeepingTheOthersInOrder) {
  Problem problem = threeRobots();
  problem.robots.push_back(test::diskRobot(5.0, 3.0, 5.0, 7.0));
  const PlanningContext context{StopCondition::after(30.0), 1, nullptr, {}};
  std::vector<std::vector<int>> orders;
  const PlaceRobot place = [&](int attempt, const std::vector<int>& order, std::size_t position,
                               const std::vector<MovingDisk>&) -> RobotPlacement {
    if (position == 0) orders.push_back(order);
    // Attempt 0 fails at robot 3 (position 3), attempt 1 at robot 1 (position 2).
    if ((attempt == 0 && order[position] == 3) || (attempt == 1 && order[position] == 1)) {
      return {std::nullopt, "no"};
    }
    return {marker(order[position], attempt), {}};
  };
  const PlannerOutput out = runPriorityRestarts(problem, context, {0, 1, 2, 3}, 5, "test", place);
  ASSERT_EQ(out.status, PlanStatus::Solved) << out.reason;
  EXPECT_EQ(out.stats.at("restarts"), 2.0);
  ASSERT_EQ(orders.size(), 3u);
  EXPECT_EQ(orders[0], (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(orders[1], (std::vector<int>{3, 0, 1, 2}));
  EXPECT_EQ(orders[2], (std::vector<int>{1, 3, 0, 2}));
}

TEST(PriorityRestarts, GivesUpAfterTheLastRestartWithTheLastFailure) {
  const Problem problem = threeRobots();
  Recorder recorder;
  const PlanningContext context{StopCondition::after(30.0), 1, &recorder, {}};
  int attempts = 0;
  const PlaceRobot place = [&](int attempt, const std::vector<int>& order, std::size_t position,
                               const std::vector<MovingDisk>&) -> RobotPlacement {
    if (position == 0) ++attempts;
    if (position == 1)
      return {std::nullopt,
              "robot " + std::to_string(order[position]) + ": attempt " + std::to_string(attempt)};
    return {marker(order[position], attempt), {}};
  };
  const PlannerOutput out = runPriorityRestarts(problem, context, {0, 1, 2}, 2, "test", place);
  EXPECT_EQ(out.status, PlanStatus::Failed);
  EXPECT_EQ(attempts, 3);
  EXPECT_EQ(out.stats.at("restarts"), 2.0);
  EXPECT_TRUE(out.trajectories.empty());
  // Orders: {0,1,2} fails at 1, {1,0,2} fails at 0, {0,1,2} fails at 1.
  EXPECT_EQ(out.reason, "gave up after 2 priority restarts; last failure: robot 1: attempt 2");
  EXPECT_EQ(recorder.messages.size(), 3u);
  EXPECT_EQ(recorder.messages[1], "robot 0: attempt 1; restarting with robot 0 first");
}

TEST(PriorityRestarts, UnreportedPlacementsEmitNoEvent) {
  const Problem problem = threeRobots();
  Recorder recorder;
  const PlanningContext context{StopCondition::after(30.0), 1, &recorder, {}};
  const PlaceRobot place = [&](int attempt, const std::vector<int>& order, std::size_t position,
                               const std::vector<MovingDisk>&) -> RobotPlacement {
    return {marker(order[position], attempt), {}, position != 1};
  };
  const PlannerOutput out = runPriorityRestarts(problem, context, {2, 1, 0}, 0, "test", place);
  ASSERT_EQ(out.status, PlanStatus::Solved);
  EXPECT_EQ(out.stats.at("restarts"), 0.0);
  EXPECT_EQ(recorder.planned, (std::vector<std::string>{"2+", "0+"}));
}

TEST(PriorityRestarts, AFailureAfterTheStopIsNoRestart) {
  const Problem problem = threeRobots();
  Recorder recorder;
  CancelToken cancel;
  const PlanningContext context{StopCondition::after(30.0, cancel), 1, &recorder, {}};
  int calls = 0;
  const PlaceRobot place = [&](int attempt, const std::vector<int>& order, std::size_t position,
                               const std::vector<MovingDisk>&) -> RobotPlacement {
    ++calls;
    if (attempt == 0 && position == 0) return {std::nullopt, "robot 0: blocked"};
    if (position == 1) {
      cancel.cancel();
      return {std::nullopt, "robot 1: interrupted"};
    }
    return {marker(order[position], attempt), {}};
  };
  const PlannerOutput out = runPriorityRestarts(problem, context, {0, 1, 2}, 5, "test", place);
  EXPECT_EQ(out.status, PlanStatus::Cancelled);
  EXPECT_EQ(calls, 3);
  EXPECT_EQ(out.stats.at("restarts"), 1.0);
  EXPECT_EQ(out.reason, "stopped after 1 priority restarts; last failure: robot 0: blocked");
  EXPECT_EQ(recorder.planned, (std::vector<std::string>{"0-", "0+"}));
  EXPECT_EQ(recorder.messages.size(), 1u);
}

TEST(PriorityRestarts, RefusesAnOrderThatDoesNotListEveryRobot) {
  const Problem problem = threeRobots();
  const PlanningContext context{StopCondition::after(30.0), 1, nullptr, {}};
  const PlaceRobot place = [](int, const std::vector<int>&, std::size_t,
                              const std::vector<MovingDisk>&) -> RobotPlacement { return {}; };
  EXPECT_THROW(runPriorityRestarts(problem, context, {0, 1}, 0, "test", place), std::invalid_argument);
}

}  // namespace
}  // namespace cipher

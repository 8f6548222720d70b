// A goal's `threads` over DDS: the server gives a planner that has the option the goal's own
// value or its configured default, never more than the cores the other running goals leave.
// The planner reports what it was given (the `threads` statistic of the result).

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <future>
#include <thread>

#include "cipher/client/client.hpp"
#include "cipher/io/instance_io.hpp"
#include "cipher/server/server.hpp"
#include "cipher/validate/validate.hpp"
#include "dds_test_helpers.hpp"

namespace {

using cipher::client::Client;
using cipher::client::GoalResult;
using cipher::client::Millis;
using cipher::client::Outcome;
using cipher::testing::await;
using cipher::testing::clientOptions;
using cipher::testing::instance;
using cipher::testing::request;
using cipher::testing::sealedProblem;
using cipher::testing::serverConfig;

unsigned cores() {
  return std::max(1u, std::thread::hardware_concurrency());
}

double threadsOf(const GoalResult& result) {
  const auto it = result.plan.stats.find("threads");
  return it == result.plan.stats.end() ? -1.0 : it->second;
}

GoalResult planWithCipher(Client& client, const cipher::Problem& problem, const char* threads) {
  cipher::PlanRequest r = request(30.0, "cipher");
  if (threads != nullptr) r.options["threads"] = threads;
  return await(client.sendGoal(problem, r));
}

TEST(DdsThreads, AGoalGetsItsOwnThreadsCappedByTheCoresAndTheDefaultOtherwise) {
  cipher::server::ServerConfig config = serverConfig(129, "threads", 1);
  cipher::server::Server server(config);
  Client client(clientOptions(129));
  ASSERT_TRUE(client.waitForServers(Millis(10000)));
  const cipher::Problem problem = cipher::loadInstance(instance("examples/simple_4_robots.yaml"));

  const GoalResult asked = planWithCipher(client, problem, "64");
  ASSERT_EQ(asked.outcome, Outcome::Succeeded) << asked.message;
  EXPECT_TRUE(cipher::validatePlan(problem, asked.plan).valid());
  EXPECT_EQ(threadsOf(asked), static_cast<double>(std::min(64u, cores())));

  const GoalResult one = planWithCipher(client, problem, "1");
  ASSERT_EQ(one.outcome, Outcome::Succeeded) << one.message;
  EXPECT_EQ(threadsOf(one), 1.0);

  // No `threads` in the goal: cores / workers (one worker here).
  const GoalResult byDefault = planWithCipher(client, problem, nullptr);
  ASSERT_EQ(byDefault.outcome, Outcome::Succeeded) << byDefault.message;
  EXPECT_EQ(threadsOf(byDefault), static_cast<double>(cores()));
}

TEST(DdsThreads, TheConfiguredDefaultApplies) {
  cipher::server::ServerConfig config = serverConfig(130, "threads-config", 1);
  config.planningThreads = 1;
  cipher::server::Server server(config);
  Client client(clientOptions(130));
  ASSERT_TRUE(client.waitForServers(Millis(10000)));
  const cipher::Problem problem = cipher::loadInstance(instance("examples/simple_4_robots.yaml"));
  const GoalResult result = planWithCipher(client, problem, nullptr);
  ASSERT_EQ(result.outcome, Outcome::Succeeded) << result.message;
  EXPECT_EQ(threadsOf(result), 1.0);
}

TEST(DdsThreads, AGoalStartedWhileAnotherRunsDoesNotOversubscribe) {
  cipher::server::Server server(serverConfig(131, "threads-busy", 2));
  Client client(clientOptions(131));
  ASSERT_TRUE(client.waitForServers(Millis(10000)));
  // A goal that runs until it is cancelled (decoupled-rrt on a problem with no plan).
  const auto busy = client.sendGoal(sealedProblem(), request(60.0));
  std::this_thread::sleep_for(Millis(500));
  ASSERT_NE(busy.result().wait_for(Millis(0)), std::future_status::ready);

  const cipher::Problem problem = cipher::loadInstance(instance("examples/simple_4_robots.yaml"));
  const GoalResult result = planWithCipher(client, problem, "64");
  ASSERT_EQ(result.outcome, Outcome::Succeeded) << result.message;
  // One core is the running goal's; a one-core machine still plans with one thread.
  const unsigned left = cores() > 1 ? cores() - 1 : 1;
  EXPECT_EQ(threadsOf(result), static_cast<double>(left));

  ASSERT_TRUE(busy.cancel());
  EXPECT_EQ(await(busy, Millis(5000)).outcome, Outcome::Canceled);
}

}  // namespace

#pragma once

// What the DDS test files share: problems, server and client settings on a test's own domain,
// waiting for a goal's result, and checking the plan it brought.

#include <gtest/gtest.h>

#include <chrono>
#include <cstring>
#include <future>
#include <string>

#include "cipher/client/client.hpp"
#include "cipher/io/instance_io.hpp"
#include "cipher/io/plan_io.hpp"
#include "cipher/server/server.hpp"
#include "cipher/validate/validate.hpp"

namespace cipher::testing {

using cipher::client::ClientOptions;
using cipher::client::GoalResult;
using cipher::client::Millis;

inline std::string instance(const std::string& relative) {
  return std::string(CIPHER_INSTANCES_DIR) + "/" + relative;
}

// A robot sealed in a closed room (tests/data/sealed_room.yaml): no planner can reach the goal,
// so planning runs until the deadline or a cancel.
inline cipher::Problem sealedProblem() {
  return cipher::loadInstance(CIPHER_TEST_DATA_DIR "/sealed_room.yaml");
}

inline cipher::server::ServerConfig serverConfig(int domain, const std::string& id, unsigned workers = 2) {
  cipher::server::ServerConfig config;
  config.domain = domain;
  config.serverId = id;
  config.workers = workers;
  config.profilesFile = CIPHER_PROFILES_FILE;
  config.participantProfile = "cipher_participant_udp";
  config.shutdownGraceS = 0.5;
  config.statusPeriodS = 0.5;
  return config;
}

inline ClientOptions clientOptions(int domain) {
  ClientOptions options;
  options.transport.domain = domain;
  options.transport.profilesFile = CIPHER_PROFILES_FILE;
  options.transport.participantProfile = "cipher_participant_udp";
  return options;
}

inline cipher::PlanRequest request(double timeLimit = 10.0, const std::string& planner = "decoupled-rrt") {
  cipher::PlanRequest r;
  r.planner = planner;
  r.timeLimitS = timeLimit;
  r.seed = 3;
  return r;
}

inline GoalResult await(const cipher::client::GoalHandle& handle, Millis timeout = Millis(30000)) {
  auto future = handle.result();
  if (future.wait_for(timeout) != std::future_status::ready) {
    ADD_FAILURE() << "goal " << handle.goalId() << " got no result within " << timeout.count() << " ms";
    return {};
  }
  return future.get();
}

// A succeeded goal whose plan is solved, has a trajectory per robot and passes the validator,
// with the result's makespan and sum of costs.
inline void expectValidPlan(const cipher::Problem& problem, const GoalResult& result) {
  ASSERT_EQ(result.outcome, cipher::client::Outcome::Succeeded) << result.message;
  ASSERT_EQ(result.plan.status, cipher::PlanStatus::Solved);
  ASSERT_EQ(result.plan.result.size(), problem.robots.size());
  const auto report = cipher::validatePlan(problem, result.plan);
  EXPECT_TRUE(report.valid()) << (report.valid() ? "" : report.violations.front().message);
  EXPECT_GT(result.makespanS, 0.0);
  EXPECT_NEAR(result.sumOfCosts, result.plan.sumOfCosts(), 1e-9);
}

// Bit for bit: every state and action (memcmp, so even -0.0 and NaN payloads count), and the
// plan file a client would write.
inline void expectSamePlan(const cipher::Plan& sent, const cipher::Plan& got) {
  ASSERT_EQ(got.result.size(), sent.result.size());
  for (std::size_t robot = 0; robot < sent.result.size(); ++robot) {
    const auto& a = sent.result[robot];
    const auto& b = got.result[robot];
    ASSERT_EQ(b.states.size(), a.states.size()) << "robot " << robot;
    ASSERT_EQ(b.actions.size(), a.actions.size()) << "robot " << robot;
    for (std::size_t k = 0; k < a.states.size(); ++k) {
      ASSERT_EQ(b.states[k].size(), a.states[k].size());
      ASSERT_EQ(std::memcmp(b.states[k].data(), a.states[k].data(), sizeof(double) * a.states[k].size()), 0)
          << "robot " << robot << " state " << k;
    }
    for (std::size_t k = 0; k < a.actions.size(); ++k) {
      ASSERT_EQ(b.actions[k].size(), a.actions[k].size());
      ASSERT_EQ(std::memcmp(b.actions[k].data(), a.actions[k].data(), sizeof(double) * a.actions[k].size()),
                0)
          << "robot " << robot << " action " << k;
    }
  }
  EXPECT_EQ(got.status, sent.status);
  EXPECT_EQ(got.planner, sent.planner);
  EXPECT_EQ(got.planningTimeS, sent.planningTimeS);
  EXPECT_EQ(got.dt, sent.dt);
  EXPECT_EQ(got.stats, sent.stats);
  EXPECT_EQ(cipher::formatPlan(got), cipher::formatPlan(sent));
}

}  // namespace cipher::testing

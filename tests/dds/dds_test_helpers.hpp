#pragma once

// What the DDS test files share: problems, server and client settings on a test's own domain,
// and waiting for a goal's result.

#include <gtest/gtest.h>

#include <chrono>
#include <future>
#include <string>

#include "cipher/client/client.hpp"
#include "cipher/io/instance_io.hpp"
#include "cipher/server/server.hpp"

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

}  // namespace cipher::testing

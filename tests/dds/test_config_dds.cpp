// The DDS server's configuration: the shipped config/server.yaml, the keys read from a file, and
// a server started from the shipped file (on its own DDS domain, so tests run in parallel).

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "cipher/client/client.hpp"
#include "cipher/io/instance_io.hpp"
#include "cipher/protocol/dds.hpp"
#include "cipher/server/config.hpp"
#include "cipher/server/server.hpp"
#include "dds_test_helpers.hpp"

namespace {

using cipher::client::Client;
using cipher::client::ClientOptions;
using cipher::client::Millis;
using cipher::testing::await;
using cipher::testing::expectValidPlan;
using cipher::testing::instance;
using cipher::testing::request;

TEST(DdsConfig, ShippedServerYamlGivesTheDocumentedDefaults) {
  const auto config = cipher::server::loadServerConfig(CIPHER_SERVER_YAML);
  EXPECT_EQ(config.domain, 0);
  EXPECT_EQ(config.workers, 0u);
  EXPECT_EQ(config.planningThreads, 0u);
  EXPECT_EQ(config.queueSize, 64u);
  EXPECT_EQ(config.maxRobots, 256u);
  EXPECT_EQ(config.limits.maxObstacles, 100000u);
  EXPECT_EQ(config.limits.maxWorkspaceCells, 250000u);
  EXPECT_EQ(config.uniqueIdWaitS, 1.0);
  EXPECT_EQ(config.defaultPlanner, "cipher");
  EXPECT_EQ(config.participantProfile, "cipher_participant_udp");
  EXPECT_EQ(config.resultCacheSize, 256u);
  EXPECT_EQ(config.resultCacheBytes, std::size_t{256} << 20);
  // Relative to the yaml file, and loadable by Fast DDS.
  EXPECT_EQ(config.profilesFile, CIPHER_PROFILES_FILE);
  EXPECT_TRUE(cipher::protocol::loadProfiles(config.profilesFile));
  EXPECT_THROW(cipher::server::loadServerConfig("/nonexistent/server.yaml"), cipher::InputError);
}

TEST(DdsConfig, ResultCacheBoundIsReadInMegabytes) {
  const std::string path = ::testing::TempDir() + "cipher-dds-cache-" + std::to_string(getpid()) + ".yaml";
  const auto load = [&](const std::string& text) {
    std::ofstream(path) << text;
    return cipher::server::loadServerConfig(path);
  };
  EXPECT_EQ(load("result_cache_mb: 0.5\n").resultCacheBytes, std::size_t{1} << 19);
  EXPECT_EQ(load("result_cache_mb: 0\n").resultCacheBytes, 0u);
  EXPECT_THROW(load("result_cache_mb: -1\n"), cipher::InputError);
  EXPECT_THROW(load("result_cache_mb: lots\n"), cipher::InputError);
  std::remove(path.c_str());
}

// Kept plans for replans (protocol 6): how long, how many, how much memory; the shipped file's
// values are the defaults.
TEST(DdsConfig, PlanKeepingIsReadAndBadValuesAreNamed) {
  const std::string path = ::testing::TempDir() + "cipher-dds-keep-" + std::to_string(getpid()) + ".yaml";
  const auto load = [&](const std::string& text) {
    std::ofstream(path) << text;
    return cipher::server::loadServerConfig(path);
  };
  const auto config = load("plan_keep_s: 30\nplan_keep_count: 8\nplan_keep_mb: 1\n");
  EXPECT_EQ(config.planKeepS, 30.0);
  EXPECT_EQ(config.planKeepCount, 8u);
  EXPECT_EQ(config.planKeepBytes, std::size_t{1} << 20);
  for (const char* bad : {"plan_keep_s: -1\n", "plan_keep_mb: -2\n", "plan_keep_s: soon\n"}) {
    try {
      load(bad);
      ADD_FAILURE() << bad << " was accepted";
    } catch (const cipher::InputError& e) {
      EXPECT_EQ(std::string(bad).substr(0, e.field().size()), e.field()) << bad;
    }
  }
  const auto shipped = cipher::server::loadServerConfig(CIPHER_SERVER_YAML);
  const cipher::server::ServerConfig defaults;
  EXPECT_EQ(shipped.planKeepS, defaults.planKeepS);
  EXPECT_EQ(shipped.planKeepCount, defaults.planKeepCount);
  EXPECT_EQ(shipped.planKeepBytes, defaults.planKeepBytes);
  std::remove(path.c_str());
}

TEST(DdsService, ServerFromShippedConfigServesOverSharedMemoryProfile) {
  auto config = cipher::server::loadServerConfig(CIPHER_SERVER_YAML);
  config.domain = 121;
  config.workers = 1;
  config.serverId = "shipped";
  cipher::server::Server server(config);
  ClientOptions options;
  options.transport.domain = 121;
  options.transport.profilesFile = config.profilesFile;  // default participant profile
  Client client(options);
  ASSERT_TRUE(client.waitForServers(Millis(10000)));
  const cipher::Problem problem = cipher::loadInstance(instance("examples/simple_8_robots.yaml"));
  expectValidPlan(problem, await(client.sendGoal(problem, request())));
}

}  // namespace

// End-to-end tests of the DDS planning service: servers and clients in this process (and one
// server as a child process), each test on its own DDS domain so tests run in parallel.

#include <gtest/gtest.h>

#include <fastcdr/Cdr.h>
#include <fastcdr/FastBuffer.h>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fstream>
#include <limits>
#include <map>
#include <mutex>
#include <optional>
#include <random>
#include <set>
#include <thread>

#include "cipher/client/client.hpp"
#include "cipher/io/instance_io.hpp"
#include "cipher/io/plan_io.hpp"
#include "cipher/model/robot_types.hpp"
#include "cipher/planning/registry.hpp"
#include "cipher/protocol/convert.hpp"
#include "cipher/protocol/endpoints.hpp"
#include "cipher/protocol/result_parts.hpp"
#include "cipher/server/server.hpp"
#include "cipher/validate/validate.hpp"
#include "dds_support.hpp"
#include "dds_test_helpers.hpp"

namespace {

using cipher::testing::await;
using cipher::testing::ChildServer;
using cipher::testing::clientOptions;
using cipher::testing::instance;
using cipher::testing::lanes;
using cipher::testing::request;
using cipher::testing::sealedProblem;
using cipher::testing::serverArgs;
using cipher::testing::serverConfig;
namespace dds = eprosima::fastdds::dds;
using cipher::client::Client;
using cipher::client::ClientOptions;
using cipher::client::GoalOptions;
using cipher::client::GoalResult;
using cipher::client::Millis;
using cipher::client::Outcome;
using eprosima::fastrtps::types::ReturnCode_t;
using Clock = std::chrono::steady_clock;

void expectValidPlan(const cipher::Problem& problem, const GoalResult& result) {
  ASSERT_EQ(result.outcome, Outcome::Succeeded) << result.message;
  ASSERT_EQ(result.plan.status, cipher::PlanStatus::Solved);
  ASSERT_EQ(result.plan.result.size(), problem.robots.size());
  const auto report = cipher::validatePlan(problem, result.plan);
  EXPECT_TRUE(report.valid()) << (report.valid() ? "" : report.violations.front().message);
  EXPECT_GT(result.makespanS, 0.0);
  EXPECT_NEAR(result.sumOfCosts, result.plan.sumOfCosts(), 1e-9);
}

TEST(DdsService, RoundTripGivesValidatedPlan) {
  cipher::server::Server server(serverConfig(110, "rt"));
  Client client(clientOptions(110));
  ASSERT_TRUE(client.waitForServers(Millis(10000)));
  const auto servers = client.servers();
  ASSERT_EQ(servers.size(), 1u);
  EXPECT_EQ(servers[0].id, "rt");
  EXPECT_EQ(servers[0].workers, 2u);

  const cipher::Problem problem = cipher::loadInstance(instance("examples/simple_4_robots.yaml"));
  const auto handle = client.sendGoal(problem, request());
  EXPECT_EQ(handle.serverId(), "rt");
  const GoalResult result = await(handle);
  expectValidPlan(problem, result);
  EXPECT_EQ(result.goalId, handle.goalId());
  EXPECT_EQ(result.serverId, "rt");
  EXPECT_EQ(client.foreignSamples(), 0u);

  // The same goal's result can be fetched again from the server.
  const auto again = client.fetchResult(handle.goalId(), "rt");
  ASSERT_TRUE(again.has_value());
  expectValidPlan(problem, *again);
}

TEST(DdsService, ProgressEventsArriveInOrderAndComplete) {
  cipher::server::Server server(serverConfig(111, "progress"));
  Client client(clientOptions(111));
  ASSERT_TRUE(client.waitForServers(Millis(10000)));
  const cipher::Problem problem = cipher::loadInstance(instance("rooms/seeds/4/1.yaml"));
  std::mutex mutex;
  std::vector<unsigned long long> sequences;
  std::vector<cipher::ProgressEvent> events;
  const auto handle = client.sendGoal(problem, request(20.0, "cipher"),
                                      [&](const cipher::ProgressEvent& e, unsigned long long seq, double) {
                                        std::lock_guard<std::mutex> lock(mutex);
                                        sequences.push_back(seq);
                                        events.push_back(e);
                                      });
  const GoalResult result = await(handle);
  expectValidPlan(problem, result);
  std::lock_guard<std::mutex> lock(mutex);
  ASSERT_GT(result.feedbackSent, 0u);
  EXPECT_EQ(result.feedbackReceived, result.feedbackSent);
  ASSERT_EQ(sequences.size(), result.feedbackSent);
  for (std::size_t i = 0; i < sequences.size(); ++i) EXPECT_EQ(sequences[i], i + 1);
  // The last event is the validator's verdict on the plan that was sent.
  ASSERT_TRUE(std::holds_alternative<cipher::events::PlanValidated>(events.back()));
  EXPECT_TRUE(std::get<cipher::events::PlanValidated>(events.back()).valid);
  EXPECT_TRUE(std::holds_alternative<cipher::events::PhaseStarted>(events.front()));
}

TEST(DdsService, CancelMidPlanGivesCanceledFast) {
  cipher::server::Server server(serverConfig(112, "cancel"));
  Client client(clientOptions(112));
  ASSERT_TRUE(client.waitForServers(Millis(10000)));
  const auto handle = client.sendGoal(sealedProblem(), request(60.0));
  std::this_thread::sleep_for(Millis(500));
  ASSERT_NE(handle.result().wait_for(Millis(0)), std::future_status::ready);
  const auto start = Clock::now();
  ASSERT_TRUE(handle.cancel());
  const GoalResult result = await(handle, Millis(5000));
  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
  EXPECT_EQ(result.outcome, Outcome::Canceled) << result.message;
  EXPECT_TRUE(result.plan.result.empty());
  EXPECT_LT(seconds, 0.2 + 0.3) << "cancel took " << seconds << " s";
  // Cancelling again: the goal already finished.
  EXPECT_EQ(client.cancel(handle.goalId(), "cancel"), cipher::client::CancelOutcome::AlreadyDone);
  EXPECT_EQ(client.cancel("00000000-0000-4000-8000-000000000000"),
            cipher::client::CancelOutcome::UnknownGoal);
}

TEST(DdsService, DeadlineGivesTimedOutWithoutPlan) {
  cipher::server::Server server(serverConfig(113, "deadline"));
  Client client(clientOptions(113));
  ASSERT_TRUE(client.waitForServers(Millis(10000)));
  const auto start = Clock::now();
  const GoalResult result = await(client.sendGoal(sealedProblem(), request(0.5)), Millis(10000));
  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
  EXPECT_EQ(result.outcome, Outcome::TimedOut) << result.message;
  EXPECT_EQ(result.plan.status, cipher::PlanStatus::Timeout);
  EXPECT_TRUE(result.plan.result.empty());
  EXPECT_LT(seconds, 3.0);
}

TEST(DdsService, BadInputIsRejectedWithFieldAndServerKeepsServing) {
  auto config = serverConfig(114, "strict");
  config.maxRobots = 4;
  cipher::server::Server server(config);
  Client client(clientOptions(114));
  ASSERT_TRUE(client.waitForServers(Millis(10000)));
  const cipher::Problem good = cipher::loadInstance(instance("examples/simple_4_robots.yaml"));

  struct Case {
    std::string name;
    std::function<void(cipher::Problem&, cipher::PlanRequest&)> change;
    cipher::InputErrorCode code;
    std::string field;
    int robot;
  };
  const std::vector<Case> cases = {
      {"start in obstacle",
       [](cipher::Problem& p, cipher::PlanRequest&) {
         p.robots[1].start[0] = 10;
         p.robots[1].start[1] = 10;
       },
       cipher::InputErrorCode::StartInObstacle, "start", 1},
      {"goal outside", [](cipher::Problem& p, cipher::PlanRequest&) { p.robots[2].goal[0] = 1e3; },
       cipher::InputErrorCode::GoalOutsideWorkspace, "goal", 2},
      {"overlapping starts",
       [](cipher::Problem& p, cipher::PlanRequest&) { p.robots[3].start = p.robots[0].start; },
       cipher::InputErrorCode::StartsOverlap, "start", 3},
      {"non-finite", [](cipher::Problem& p, cipher::PlanRequest&) { p.robots[0].goal[1] = std::nan(""); },
       cipher::InputErrorCode::NonFiniteNumber, "goal", 0},
      {"too many robots", [](cipher::Problem& p, cipher::PlanRequest&) { p.robots.push_back(p.robots[0]); },
       cipher::InputErrorCode::TooManyRobots, "robots", -1},
      {"no robots", [](cipher::Problem& p, cipher::PlanRequest&) { p.robots.clear(); },
       cipher::InputErrorCode::NoRobots, "robots", -1},
      {"unknown planner", [](cipher::Problem&, cipher::PlanRequest& r) { r.planner = "nope"; },
       cipher::InputErrorCode::UnknownPlanner, "", -1},
      {"bad option", [](cipher::Problem&, cipher::PlanRequest& r) { r.options["clearance"] = "-3"; },
       cipher::InputErrorCode::InvalidOption, "clearance", -1},
      {"negative time limit", [](cipher::Problem&, cipher::PlanRequest& r) { r.timeLimitS = -1; },
       cipher::InputErrorCode::InvalidValue, "time_limit_s", -1},
      {"unsupported type",
       [](cipher::Problem& p, cipher::PlanRequest& r) {
         // A car with a trailer: no motion primitives, which kino-pp-rg-rrt needs.
         r.planner = "kino-pp-rg-rrt";
         p.robots[0].type = cipher::findRobotType("car_first_order_with_1_trailers_0");
         p.robots[0].start = Eigen::Vector4d(p.robots[0].start[0], p.robots[0].start[1], 0.0, 0.0);
         p.robots[0].goal = Eigen::Vector4d(p.robots[0].goal[0], p.robots[0].goal[1], 0.0, 0.0);
       },
       cipher::InputErrorCode::UnsupportedRobotType, "type", 0},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    cipher::Problem problem = good;
    cipher::PlanRequest r = request();
    c.change(problem, r);
    const GoalResult result = await(client.sendGoal(problem, r), Millis(5000));
    EXPECT_EQ(result.outcome, Outcome::Rejected) << result.message;
    ASSERT_TRUE(result.inputError.has_value()) << result.errorCode;
    EXPECT_EQ(*result.inputError, c.code) << result.message;
    EXPECT_TRUE(result.badInput);
    if (!c.field.empty()) {
      EXPECT_EQ(result.errorField, c.field) << result.message;
    }
    EXPECT_EQ(result.errorRobot, c.robot) << result.message;
    EXPECT_NE(result.message.find(c.field), std::string::npos) << result.message;
  }
  // Still serving.
  expectValidPlan(good, await(client.sendGoal(good, request())));
}

TEST(DdsService, FullQueueRejectsWithQueueFull) {
  auto config = serverConfig(115, "small", 1);
  config.queueSize = 1;
  cipher::server::Server server(config);
  Client client(clientOptions(115));
  ASSERT_TRUE(client.waitForServers(Millis(10000)));
  const auto running = client.sendGoal(sealedProblem(), request(30.0));
  // Wait until the first goal occupies the worker, so the second one waits in the queue.
  const auto until = Clock::now() + Millis(5000);
  while (Clock::now() < until && server.counters().active == 0) std::this_thread::sleep_for(Millis(10));
  const auto queued = client.sendGoal(sealedProblem(), request(30.0));
  while (Clock::now() < until && server.counters().queued == 0) std::this_thread::sleep_for(Millis(10));
  const GoalResult third = await(client.sendGoal(sealedProblem(), request(30.0)), Millis(5000));
  EXPECT_EQ(third.outcome, Outcome::Rejected);
  EXPECT_EQ(third.errorCode, "queue_full");
  EXPECT_FALSE(third.badInput);
  EXPECT_TRUE(queued.cancel());
  EXPECT_TRUE(running.cancel());
  EXPECT_EQ(await(queued, Millis(5000)).outcome, Outcome::Canceled);
  EXPECT_EQ(await(running, Millis(5000)).outcome, Outcome::Canceled);
}

TEST(DdsService, TwoClientsEachReceiveOnlyTheirOwnResults) {
  cipher::server::Server server(serverConfig(116, "shared"));
  Client a(clientOptions(116));
  Client b(clientOptions(116));
  ASSERT_TRUE(a.waitForServers(Millis(10000)));
  ASSERT_TRUE(b.waitForServers(Millis(10000)));
  const cipher::Problem two = cipher::loadInstance(instance("examples/simple_2_robots.yaml"));
  const cipher::Problem four = cipher::loadInstance(instance("examples/simple_4_robots.yaml"));
  std::atomic<int> progressA{0};
  std::atomic<int> progressB{0};
  std::vector<cipher::client::GoalHandle> ha;
  std::vector<cipher::client::GoalHandle> hb;
  for (int i = 0; i < 3; ++i) {
    ha.push_back(a.sendGoal(two, request(), [&](const auto&, auto, double) { ++progressA; }));
    hb.push_back(b.sendGoal(four, request(), [&](const auto&, auto, double) { ++progressB; }));
  }
  for (const auto& h : ha) expectValidPlan(two, await(h));
  for (const auto& h : hb) expectValidPlan(four, await(h));
  EXPECT_GT(progressA.load(), 0);
  EXPECT_GT(progressB.load(), 0);
  // Nothing addressed to the other client was ever taken by either one (route filtering).
  EXPECT_EQ(a.foreignSamples(), 0u);
  EXPECT_EQ(b.foreignSamples(), 0u);
}

TEST(DdsService, TwoServersSplitABurstAndAnswerEachGoalOnce) {
  auto configA = serverConfig(117, "alpha", 1);
  auto configB = serverConfig(117, "beta", 1);
  configA.queueSize = configB.queueSize = 100;
  cipher::server::Server alpha(configA);
  cipher::server::Server beta(configB);
  Client c1(clientOptions(117));
  Client c2(clientOptions(117));
  ASSERT_TRUE(c1.waitForServers(Millis(10000), 2));
  ASSERT_TRUE(c2.waitForServers(Millis(10000), 2));
  const cipher::Problem two = cipher::loadInstance(instance("examples/simple_2_robots.yaml"));
  std::vector<cipher::client::GoalHandle> handles;
  for (int i = 0; i < 12; ++i) {
    handles.push_back(c1.sendGoal(two, request()));
    handles.push_back(c2.sendGoal(two, request()));
  }
  std::map<std::string, int> perServer;
  std::set<std::string> ids;
  for (const auto& h : handles) {
    const GoalResult r = await(h);
    expectValidPlan(two, r);
    ++perServer[r.serverId];
    EXPECT_TRUE(ids.insert(r.goalId).second);
  }
  EXPECT_EQ(ids.size(), handles.size());
  EXPECT_GT(perServer["alpha"], 0);
  EXPECT_GT(perServer["beta"], 0);
  // Exactly once: the servers executed as many goals as were sent, no more.
  EXPECT_EQ(alpha.counters().completed + beta.counters().completed, handles.size());
  EXPECT_EQ(static_cast<unsigned long long>(perServer["alpha"]), alpha.counters().completed);
}

TEST(DdsService, KilledServerMakesTheClientFailWithinItsTimeout) {
  ChildServer server(CIPHER_SERVER_EXE, serverArgs(118, "doomed", CIPHER_PROFILES_FILE,
                                                   "cipher_participant_udp", {"--workers", "1"}));
  ASSERT_TRUE(server.started());
  Client client(clientOptions(118));
  ASSERT_TRUE(client.waitForServers(Millis(15000))) << "the child server never appeared";
  const auto handle = client.sendGoal(sealedProblem(), request(60.0));
  std::this_thread::sleep_for(Millis(500));
  server.signal(SIGKILL);
  server.stop();
  const auto start = Clock::now();
  const GoalResult result = await(handle, Millis(15000));
  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
  EXPECT_EQ(result.outcome, Outcome::TransportError) << result.message;
  EXPECT_NE(result.message.find("doomed"), std::string::npos) << result.message;
  EXPECT_LT(seconds, 10.0);
}

// Multi-MB results across processes, several at once, with both transport profiles: the results
// of Fast DDS 2.9 once stalled here ("Buffer too small" with fragmented samples on the
// writer-side filtered result topic; writers no longer filter).
void largeResultsAcrossProcesses(int domain, const std::string& participantProfile) {
  ChildServer server(CIPHER_SERVER_EXE, serverArgs(domain, "large", CIPHER_PROFILES_FILE, participantProfile,
                                                   {"--workers", "2"}));
  ASSERT_TRUE(server.started());
  ClientOptions options = clientOptions(domain);
  options.transport.participantProfile = participantProfile;
  Client a(options);
  Client b(options);
  ASSERT_TRUE(a.waitForServers(Millis(15000)));
  ASSERT_TRUE(b.waitForServers(Millis(15000)));
  const cipher::Problem big = lanes(64, 100.0);  // about 2000 states per robot: several MB
  std::vector<cipher::client::GoalHandle> handles;
  for (int i = 0; i < 2; ++i) {
    cipher::PlanRequest r = request(60.0);
    r.seed = static_cast<std::uint64_t>(10 + i);
    handles.push_back(a.sendGoal(big, r));
    handles.push_back(b.sendGoal(big, r));
  }
  for (const auto& handle : handles) {
    const GoalResult result = await(handle, Millis(90000));
    expectValidPlan(big, result);
    std::size_t numbers = 0;
    for (const auto& trajectory : result.plan.result) {
      ASSERT_GT(trajectory.states.size(), 1900u);
      numbers += trajectory.states.size() * static_cast<std::size_t>(trajectory.states.front().size());
    }
    // More than 2 MB of state numbers alone (the wire form also carries a time stamp per state).
    EXPECT_GT(numbers * sizeof(double), 2'000'000u);
    EXPECT_EQ(result.serverId, "large");
  }
  EXPECT_EQ(a.foreignSamples(), 0u);
  EXPECT_EQ(b.foreignSamples(), 0u);
  EXPECT_EQ(server.stop(), 0);
}

TEST(DdsService, LargeResultsArriveAcrossProcessesOverSharedMemory) {
  largeResultsAcrossProcesses(122, "cipher_participant");
}

TEST(DdsService, LargeResultsArriveAcrossProcessesOverUdp) {
  largeResultsAcrossProcesses(123, "cipher_participant_udp");
}

// The flat wire form and the cutting into parts lose nothing: every state component (including
// the extra ones of a 4-D type), the time stamps and the controls of a kinodynamic plan.
TEST(ResultParts, SplitAndReassembleIsLossless) {
  cipher::Problem problem;
  problem.workspace.max = Eigen::Vector2d(10, 10);
  cipher::Robot r;
  r.type = cipher::findRobotType("double_integrator_0");
  ASSERT_NE(r.type, nullptr);
  r.start = Eigen::Vector4d(1, 1, 0, 0);
  r.goal = Eigen::Vector4d(9, 9, 0, 0);
  problem.robots = {r, r};
  cipher::Plan plan;
  plan.status = cipher::PlanStatus::Solved;
  plan.planner = "test";
  plan.dt = 0.1;
  for (int robot = 0; robot < 2; ++robot) {
    cipher::Trajectory t;
    for (int k = 0; k < 5000; ++k) {
      t.states.push_back(Eigen::Vector4d(1 + k * 1e-3, 1 + robot, 0.5 + k * 1e-7, -0.25 - k * 1e-9));
      if (k > 0) t.actions.push_back(Eigen::Vector2d(k * 1e-5, -k * 1e-6));
    }
    plan.result.push_back(t);
  }
  cipher::msg::Result result;
  result.client_id("me");
  result.server_id("srv");
  cipher::protocol::fillResult(result, problem, plan);
  const auto parts = cipher::protocol::splitResult(result);
  ASSERT_GT(parts.size(), 3u);  // about 400 KB
  cipher::protocol::ResultAssembler assembler;
  std::optional<cipher::msg::Result> whole;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    EXPECT_LE(parts[i].data().size(), cipher::msg::RESULT_PART_BYTES);
    whole = assembler.add(parts[i]);
    EXPECT_EQ(whole.has_value(), i + 1 == parts.size());
  }
  ASSERT_TRUE(whole.has_value());
  EXPECT_EQ(assembler.partial(), 0u);
  ASSERT_EQ(whole->trajectories().size(), 2u);
  EXPECT_EQ(whole->trajectories()[0].t()[4999], 4999 * 0.1);
  const cipher::Plan back = cipher::protocol::planOf(*whole);
  ASSERT_EQ(back.result.size(), 2u);
  for (std::size_t robot = 0; robot < 2; ++robot) {
    ASSERT_EQ(back.result[robot].states.size(), plan.result[robot].states.size());
    ASSERT_EQ(back.result[robot].actions.size(), plan.result[robot].actions.size());
    for (std::size_t k = 0; k < plan.result[robot].states.size(); ++k) {
      ASSERT_EQ(back.result[robot].states[k], plan.result[robot].states[k]);  // bit for bit
    }
    for (std::size_t k = 0; k < plan.result[robot].actions.size(); ++k) {
      ASSERT_EQ(back.result[robot].actions[k], plan.result[robot].actions[k]);
    }
  }
  // A part out of order is refused, not silently glued.
  EXPECT_THROW(assembler.add(parts[1]), std::runtime_error);
}

// The shutdown watchdog: a second SIGTERM while the graceful stop still waits for a running
// goal (grace period 2 s) ends the server at once with exit status 4.
TEST(DdsService, SecondSignalEndsTheShutdownAtOnce) {
  ChildServer server(CIPHER_SERVER_EXE, serverArgs(124, "impatient", CIPHER_PROFILES_FILE,
                                                   "cipher_participant_udp", {"--workers", "2"}));
  ASSERT_TRUE(server.started());
  Client client(clientOptions(124));
  ASSERT_TRUE(client.waitForServers(Millis(15000)));
  const auto handle = client.sendGoal(sealedProblem(), request(60.0));
  std::this_thread::sleep_for(Millis(500));
  server.signal(SIGTERM);
  std::this_thread::sleep_for(Millis(200));
  const auto start = Clock::now();
  EXPECT_EQ(server.stop(Millis(5000)), 4);
  EXPECT_LT(std::chrono::duration<double>(Clock::now() - start).count(), 1.5);
  // The client is not left hanging: its goal fails when the server's endpoints go away.
  const GoalResult result = await(handle, Millis(15000));
  EXPECT_EQ(result.outcome, Outcome::TransportError) << result.message;
}

TEST(DdsService, NoServerFailsWithinTheWaitTimeout) {
  Client client(clientOptions(119));
  GoalOptions options;
  options.serverTimeout = Millis(500);
  const auto start = Clock::now();
  const GoalResult result = await(client.sendGoal(sealedProblem(), request(), {}, options), Millis(5000));
  EXPECT_EQ(result.outcome, Outcome::TransportError);
  EXPECT_NE(result.message.find("no Cipher server"), std::string::npos) << result.message;
  // It says which discovery step is missing (here: every one).
  EXPECT_NE(result.message.find("0 participant(s) discovered, 0 status writer(s) matched"), std::string::npos)
      << result.message;
  EXPECT_LT(std::chrono::duration<double>(Clock::now() - start).count(), 2.0);
}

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

TEST(DdsService, ShutdownAnswersRunningGoals) {
  auto server = std::make_unique<cipher::server::Server>(serverConfig(120, "leaving", 1));
  Client client(clientOptions(120));
  ASSERT_TRUE(client.waitForServers(Millis(10000)));
  const auto running = client.sendGoal(sealedProblem(), request(60.0));
  const auto queued = client.sendGoal(sealedProblem(), request(60.0));
  std::this_thread::sleep_for(Millis(300));
  server->stop();
  EXPECT_EQ(await(running, Millis(5000)).outcome, Outcome::Canceled);
  EXPECT_EQ(await(queued, Millis(5000)).outcome, Outcome::Canceled);
  server.reset();
}

// ---- plans of any state size, with actions, through every stage ----

// A robot type with 5 numbers per state, as the coming kinodynamic types have (e.g. x, y, yaw,
// v, steering); not in the table, so the receiving side takes its size from the wire.
const cipher::RobotTypePtr& fiveNumberType() {
  static const cipher::RobotTypePtr type = [] {
    cipher::RobotType t;
    t.name = "test_five_number_type";
    t.stateDim = 5;
    t.stateNames = {"x", "y", "yaw", "v", "phi"};
    return std::make_shared<const cipher::RobotType>(t);
  }();
  return type;
}

// A plan whose robots have 3-, 4- and 5-number states, most with actions (2 numbers per row,
// len(states) - 1 rows), with values that round-trip only if every bit does.
cipher::Plan mixedPlan(std::vector<cipher::RobotTypePtr>& types, std::uint32_t seed, int robots, int states) {
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> value(-1e3, 1e3);
  const std::vector<cipher::RobotTypePtr> pool = {cipher::findRobotType("unicycle_first_order_0_sphere"),
                                                  cipher::findRobotType("double_integrator_0"),
                                                  fiveNumberType()};
  cipher::Plan plan;
  plan.status = cipher::PlanStatus::Solved;
  plan.planner = "hand-made";
  plan.planningTimeS = 0.125;
  plan.dt = 0.1;
  plan.stats = {{"conflicts", 3.0}, {"refinements", 1.0}};
  types.clear();
  for (int robot = 0; robot < robots; ++robot) {
    types.push_back(pool[static_cast<std::size_t>(robot) % pool.size()]);
    cipher::Trajectory t;
    const int count = robot == robots - 1 ? 0 : states + robot;  // the last one: no states at all
    for (int k = 0; k < count; ++k) {
      Eigen::VectorXd state(types.back()->stateDim);
      for (Eigen::Index c = 0; c < state.size(); ++c) state[c] = value(random);
      t.states.push_back(state);
      if (k > 0 && robot % 4 != 1) t.actions.push_back(Eigen::Vector2d(value(random), value(random)));
    }
    plan.result.push_back(t);
  }
  return plan;
}

// Bit for bit: every state and action (memcmp, so even -0.0 and NaN payloads count), and the
// plan file a client would write.
void expectSamePlan(const cipher::Plan& sent, const cipher::Plan& got) {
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

cipher::protocol::OutgoingResult outgoing(const cipher::Plan& plan,
                                          const std::vector<cipher::RobotTypePtr>& types) {
  cipher::protocol::OutgoingResult out;
  out.header.client_id("me");
  out.header.server_id("srv");
  out.header.goal_id().uuid(cipher::protocol::newGoalId());
  out.header.error_robot(-1);
  out.header.feedback_count(7);
  out.header.stamp_ns(1234567);
  cipher::protocol::fillResultHeader(out.header, plan);
  out.trajectories = plan.result;
  out.types = types;
  return out;
}

// Goal direction: every number of every start and goal crosses as it is, whatever the state size
// (3 and 4 here; the server plans only types its table knows, and names an unknown one).
TEST(ResultParts, ProblemStatesCrossWithEveryNumber) {
  cipher::Problem problem;
  problem.workspace.max = Eigen::Vector2d(10, 10);
  for (const char* name :
       {"unicycle_first_order_0_sphere", "double_integrator_0", "unicycle_second_order_0"}) {
    cipher::Robot robot;
    robot.type = cipher::findRobotType(name);
    robot.start = Eigen::VectorXd::LinSpaced(robot.type->stateDim, 0.1, 1.0 / 3.0);
    robot.goal = Eigen::VectorXd::LinSpaced(robot.type->stateDim, -0.7, 1e-9);
    problem.robots.push_back(robot);
  }
  const cipher::Problem back = cipher::protocol::fromWire(cipher::protocol::toWire(problem));
  ASSERT_EQ(back.robots.size(), problem.robots.size());
  for (std::size_t i = 0; i < problem.robots.size(); ++i) {
    EXPECT_EQ(back.robots[i].type, problem.robots[i].type);
    EXPECT_EQ(back.robots[i].start, problem.robots[i].start);
    EXPECT_EQ(back.robots[i].goal, problem.robots[i].goal);
  }
  cipher::msg::Problem unknown = cipher::protocol::toWire(problem);
  unknown.robots()[2].type(fiveNumberType()->name);
  try {
    cipher::protocol::fromWire(unknown);
    ADD_FAILURE() << "an unknown robot type was accepted";
  } catch (const cipher::InputError& e) {
    EXPECT_EQ(e.code(), cipher::InputErrorCode::UnknownRobotType);
    EXPECT_EQ(e.robot(), 2);
  }
}

// `out` cut into parts of `partBytes` and fed to a fresh receiver in order; the result it gives
// after the last part (and nothing before it).
std::optional<cipher::protocol::ReceivedResult> receiveAll(const cipher::protocol::OutgoingResult& out,
                                                           std::size_t partBytes) {
  cipher::protocol::ResultSplitter splitter;
  const std::size_t parts = splitter.encode(out, out.header.client_id(), partBytes);
  cipher::protocol::ResultReceiver receiver;
  std::optional<cipher::protocol::ReceivedResult> got;
  for (std::size_t i = 0; i < parts; ++i) {
    cipher::msg::ResultPart part;
    splitter.fill(i, part);
    got = receiver.add(part);
    EXPECT_EQ(got.has_value(), i + 1 == parts) << "part " << i + 1 << " of " << parts;
  }
  EXPECT_EQ(receiver.partial(), 0u);
  return got;
}

// The server's direct encoding is the generated serializer's, byte for byte (so old and new
// peers agree), and the client's streaming decoder gives back exactly the plan that was sent,
// however the bytes are cut into parts, also from the generated encoding.
TEST(ResultParts, DirectCodecMatchesTheGeneratedOneBitForBit) {
  for (std::uint32_t seed = 1; seed <= 40; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    std::vector<cipher::RobotTypePtr> types;
    cipher::Plan plan = mixedPlan(types, seed, 1 + static_cast<int>(seed % 7), static_cast<int>(seed % 9));
    plan.reason = std::string(seed % 5, 'm');  // with the client id: every alignment of what follows
    cipher::protocol::OutgoingResult out = outgoing(plan, types);
    out.header.client_id(std::string(seed % 11, 'c'));
    cipher::Problem problem;
    for (const auto& type : types) {
      cipher::Robot robot;
      robot.type = type;
      problem.robots.push_back(robot);
    }
    cipher::msg::Result generated = out.header;
    cipher::protocol::fillResult(generated, problem, plan);
    const std::vector<std::uint8_t> reference = cipher::protocol::encodeResult(generated);
    std::vector<std::uint8_t> direct;
    direct.resize(cipher::protocol::encodeResult(out, out.header.client_id(), direct));
    ASSERT_EQ(direct, reference);

    for (const std::size_t partBytes : {std::size_t{7}, std::size_t{64} + seed, std::size_t{60000}}) {
      const auto got = receiveAll(out, partBytes);
      ASSERT_TRUE(got.has_value());
      ASSERT_TRUE(got->error.empty()) << got->error;
      expectSamePlan(plan, got->plan);
      EXPECT_EQ(got->header.feedback_count(), 7u);
      EXPECT_EQ(got->header.stamp_ns(), 1234567);
      EXPECT_EQ(got->header.makespan_s(), generated.makespan_s());
      EXPECT_EQ(got->header.client_id(), out.header.client_id());
    }
    // A big-endian peer's encoding (the generated serializer, other byte order) decodes the same.
    {
      std::vector<char> big(4 + cipher::msg::Result::getCdrSerializedSize(generated));
      eprosima::fastcdr::FastBuffer buffer(big.data(), big.size());
      eprosima::fastcdr::Cdr cdr(buffer, eprosima::fastcdr::Cdr::BIG_ENDIANNESS,
                                 eprosima::fastcdr::Cdr::DDS_CDR);
      cdr.serialize_encapsulation();
      generated.serialize(cdr);
      const std::size_t length = cdr.getSerializedDataLength();
      const std::size_t partBytes = 50;
      const std::size_t parts = (length + partBytes - 1) / partBytes;
      cipher::protocol::ResultReceiver receiver;
      std::optional<cipher::protocol::ReceivedResult> got;
      for (std::size_t i = 0; i < parts; ++i) {
        cipher::msg::ResultPart part;
        part.client_id(generated.client_id());
        part.goal_id(generated.goal_id());
        part.server_id(generated.server_id());
        part.part(static_cast<std::uint32_t>(i));
        part.parts(static_cast<std::uint32_t>(parts));
        part.total_bytes(static_cast<std::uint32_t>(length));
        part.data().assign(big.begin() + static_cast<std::ptrdiff_t>(i * partBytes),
                           big.begin() + static_cast<std::ptrdiff_t>(std::min(length, (i + 1) * partBytes)));
        got = receiver.add(part);
      }
      ASSERT_TRUE(got.has_value());
      expectSamePlan(plan, got->plan);
      EXPECT_EQ(got->header.stamp_ns(), 1234567);
    }
    // The generated encoding, cut by splitResult, decodes to the same plan (and planOf agrees).
    cipher::protocol::ResultReceiver receiver;
    std::optional<cipher::protocol::ReceivedResult> got;
    for (const auto& part : cipher::protocol::splitResult(generated, 100)) got = receiver.add(part);
    ASSERT_TRUE(got.has_value());
    expectSamePlan(plan, got->plan);
    expectSamePlan(plan, cipher::protocol::planOf(generated));
  }
}

// A trajectory that does not check out (a known type with the wrong state size, or actions that
// are not len(states) - 1 rows) is refused with a message naming the robot; the parts that follow
// still decode, and a part out of order is refused.
TEST(ResultParts, ReceiverRefusesInconsistentTrajectories) {
  std::vector<cipher::RobotTypePtr> types;
  cipher::Plan plan = mixedPlan(types, 3, 3, 6);
  auto out = outgoing(plan, types);
  out.types[1] = cipher::findRobotType("unicycle_first_order_0_sphere");  // 3 numbers, but 4 sent
  auto got = receiveAll(out, 50);
  ASSERT_TRUE(got.has_value());
  EXPECT_NE(got->error.find("robot 1"), std::string::npos) << got->error;
  EXPECT_TRUE(got->plan.result.empty());
  EXPECT_EQ(got->header.feedback_count(), 7u);  // the fields after the trajectories were read

  plan.result[0].actions.pop_back();  // one row short
  out = outgoing(plan, types);
  got = receiveAll(out, 60000);
  ASSERT_TRUE(got.has_value());
  EXPECT_NE(got->error.find("robot 0"), std::string::npos) << got->error;

  cipher::protocol::ResultReceiver third;
  cipher::protocol::ResultSplitter splitter;
  splitter.encode(out, "me", 100);
  cipher::msg::ResultPart part;
  splitter.fill(1, part);
  EXPECT_THROW(third.add(part), std::runtime_error);  // part 2 without part 1
}

// The same plan (3-, 4- and 5-number states, actions) through DDS itself: the server's result
// writer and the client's routed result reader, as the service sets them up (domain 126).
TEST(DdsService, FiveNumberStatesAndActionsCrossDdsBitForBit) {
  cipher::protocol::TransportOptions transport;
  transport.domain = 126;
  transport.profilesFile = CIPHER_PROFILES_FILE;
  transport.participantProfile = "cipher_participant_udp";
  cipher::protocol::Endpoints server(transport, "test-server");
  cipher::protocol::Endpoints client(transport, "test-client");
  dds::DataWriter* writer = server.writer(cipher::protocol::topics::kResult, cipher::protocol::Role::Result);
  cipher::protocol::ReaderListener listener;
  dds::DataReader* reader = client.reader(client.routedTopic(cipher::protocol::topics::kResult, "me"),
                                          cipher::protocol::Role::Result, &listener);
  const auto until = Clock::now() + Millis(10000);
  dds::PublicationMatchedStatus matched;
  while (Clock::now() < until &&
         (writer->get_publication_matched_status(matched), matched.current_count) == 0) {
    std::this_thread::sleep_for(Millis(10));
  }
  ASSERT_EQ(matched.current_count, 1);

  std::vector<cipher::RobotTypePtr> types;
  const cipher::Plan plan = mixedPlan(types, 126, 6, 4000);  // about 1 MB: 20 parts
  const auto out = outgoing(plan, types);
  cipher::protocol::ResultSplitter splitter;
  const std::size_t parts = splitter.encode(out, "me");
  ASSERT_GT(parts, 10u);
  for (std::size_t i = 0; i < parts; ++i) {
    cipher::msg::ResultPart part;
    splitter.fill(i, part);
    ASSERT_TRUE(writer->write(&part));
  }
  cipher::protocol::ResultReceiver receiver;
  std::optional<cipher::protocol::ReceivedResult> got;
  cipher::msg::ResultPart part;
  dds::SampleInfo info;
  while (!got && Clock::now() < until) {
    if (reader->take_next_sample(&part, &info) != ReturnCode_t::RETCODE_OK) {
      std::this_thread::sleep_for(Millis(5));
      continue;
    }
    if (info.valid_data) got = receiver.add(part);
  }
  ASSERT_TRUE(got.has_value()) << "not every part arrived";
  ASSERT_TRUE(got->error.empty()) << got->error;
  expectSamePlan(plan, got->plan);
}

// A planner that returns one fixed kinodynamic plan: each robot drives its actions (within the
// unicycle's bounds) from its start, the states integrated exactly as the validator does.
class ReplayPlanner : public cipher::Planner {
 public:
  static cipher::Trajectory drive(const cipher::Robot& robot, double dt, int steps) {
    cipher::Trajectory t;
    t.states.push_back(robot.start);
    for (int k = 0; k < steps; ++k) {
      const Eigen::Vector2d action(0.5, 0.3 * std::sin(0.1 * k));
      t.actions.push_back(action);
      t.states.push_back(robot.type->propagate(t.states.back(), action, dt));
    }
    return t;
  }
  std::string name() const override { return "replay"; }
  cipher::PlannerOutput solve(const cipher::Problem& problem, const cipher::PlanningContext&) override {
    cipher::PlannerOutput out;
    out.status = cipher::PlanStatus::Solved;
    out.dt = 0.1;
    for (const auto& robot : problem.robots) out.trajectories.push_back(drive(robot, out.dt, kSteps));
    return out;
  }
  static constexpr int kSteps = 300;
};

// Actions through the whole service (domain 127): goal -> server (validated, with its dynamics)
// -> result -> the client's plan, bit for bit what the planner produced.
TEST(DdsService, KinodynamicPlanWithActionsRoundTripsBitForBit) {
  cipher::PlannerRegistry registry;
  registry.add("replay", "test", [] { return std::make_unique<ReplayPlanner>(); });
  auto config = serverConfig(127, "kino");
  config.registry = &registry;
  cipher::server::Server server(config);
  Client client(clientOptions(127));
  ASSERT_TRUE(client.waitForServers(Millis(10000)));

  cipher::Problem problem;
  problem.workspace.max = Eigen::Vector2d(40, 40);
  for (int i = 0; i < 3; ++i) {
    cipher::Robot robot;
    robot.type = cipher::findRobotType("unicycle_first_order_0_sphere");
    robot.start = Eigen::Vector3d(5, 5 + 10 * i, 0.1 * i);
    robot.goal = ReplayPlanner::drive(robot, 0.1, ReplayPlanner::kSteps).states.back();
    problem.robots.push_back(robot);
  }
  const GoalResult result = await(client.sendGoal(problem, request(10.0, "replay")));
  expectValidPlan(problem, result);
  cipher::Plan expected;
  for (const auto& robot : problem.robots)
    expected.result.push_back(ReplayPlanner::drive(robot, 0.1, ReplayPlanner::kSteps));
  for (std::size_t i = 0; i < problem.robots.size(); ++i) {
    ASSERT_EQ(result.plan.result[i].actions.size(), static_cast<std::size_t>(ReplayPlanner::kSteps));
  }
  expected.status = result.plan.status;
  expected.planner = result.plan.planner;
  expected.planningTimeS = result.plan.planningTimeS;
  expected.dt = result.plan.dt;
  expected.stats = result.plan.stats;
  expectSamePlan(expected, result.plan);
  // Re-fetched from the server's cache: the same again.
  const auto again = client.fetchResult(result.goalId, "kino");
  ASSERT_TRUE(again.has_value());
  expectSamePlan(expected, again->plan);
}

// The result cache holds at most result_cache_mb: with room for about two 8-robot plans, the
// oldest of four are gone (re-fetch: unknown goal) and the newest is served again (domain 128).
TEST(DdsService, ResultCacheIsBoundedByBytes) {
  auto config = serverConfig(128, "cache", 1);
  config.resultCacheBytes = std::size_t{1} << 20;
  cipher::server::Server server(config);
  Client client(clientOptions(128));
  ASSERT_TRUE(client.waitForServers(Millis(10000)));
  const cipher::Problem problem = lanes(8);  // about 1000 states per robot: ~0.4 MB in memory
  std::vector<GoalResult> results;
  for (int i = 0; i < 4; ++i) {
    cipher::PlanRequest r = request();
    r.seed = static_cast<std::uint64_t>(i + 1);
    results.push_back(await(client.sendGoal(problem, r)));
    expectValidPlan(problem, results.back());
    if (i == 0) {
      EXPECT_GT(server.counters().cachedBytes, config.resultCacheBytes / 4);  // the bound bites at 4
      EXPECT_LT(server.counters().cachedBytes, config.resultCacheBytes);
    }
  }
  const auto counters = server.counters();
  EXPECT_LE(counters.cachedBytes, config.resultCacheBytes);
  EXPECT_GE(counters.cachedResults, 1u);
  EXPECT_LT(counters.cachedResults, 4u);
  const auto oldest = client.fetchResult(results.front().goalId, "cache");
  ASSERT_TRUE(oldest.has_value());
  EXPECT_EQ(oldest->errorCode, "unknown_goal");
  EXPECT_TRUE(oldest->plan.result.empty());
  const auto newest = client.fetchResult(results.back().goalId, "cache");
  ASSERT_TRUE(newest.has_value());
  expectValidPlan(problem, *newest);
  expectSamePlan(results.back().plan, newest->plan);
}

// ---- goal and yaw tolerances ----

double yawGap(double a, double b) {
  return std::abs(std::remainder(a - b, 2.0 * M_PI));
}

// The codec alone: both tolerances map both ways (a free yaw as has_yaw_tolerance = false), 0 is
// "not given" for goal_tolerance, and requestOf refuses bad values naming the field.
TEST(GoalCodec, TolerancesMapBothWaysAndBadOnesAreRefused) {
  cipher::msg::Goal goal;
  cipher::protocol::fillGoal(goal, cipher::PlanRequest{});
  EXPECT_EQ(goal.goal_tolerance(), 0.1);
  EXPECT_FALSE(goal.has_yaw_tolerance());
  cipher::PlanRequest back = cipher::protocol::requestOf(goal);
  EXPECT_EQ(back.goalTolerance, 0.1);
  EXPECT_LT(back.yawTolerance, 0.0);

  cipher::PlanRequest tight;
  tight.goalTolerance = 0.02;
  tight.yawTolerance = 0.1;
  cipher::protocol::fillGoal(goal, tight);
  EXPECT_EQ(goal.goal_tolerance(), 0.02);
  EXPECT_TRUE(goal.has_yaw_tolerance());
  EXPECT_EQ(goal.yaw_tolerance(), 0.1);
  back = cipher::protocol::requestOf(goal);
  EXPECT_EQ(back.goalTolerance, 0.02);
  EXPECT_EQ(back.yawTolerance, 0.1);

  tight.yawTolerance = 0.0;  // exactly the goal heading: still a given tolerance
  cipher::protocol::fillGoal(goal, tight);
  EXPECT_TRUE(goal.has_yaw_tolerance());
  EXPECT_EQ(cipher::protocol::requestOf(goal).yawTolerance, 0.0);

  cipher::msg::Goal unset;  // what a peer that leaves both out sends
  back = cipher::protocol::requestOf(unset);
  EXPECT_EQ(back.goalTolerance, 0.1);
  EXPECT_LT(back.yawTolerance, 0.0);
  unset.yaw_tolerance(-5.0);  // ignored without the presence flag
  EXPECT_LT(cipher::protocol::requestOf(unset).yawTolerance, 0.0);

  const auto refusedField = [](const cipher::msg::Goal& g) -> std::string {
    try {
      cipher::protocol::requestOf(g);
    } catch (const cipher::InputError& e) {
      EXPECT_EQ(e.code(), cipher::InputErrorCode::InvalidValue) << e.what();
      EXPECT_EQ(e.robot(), -1) << e.what();
      EXPECT_NE(std::string(e.what()).find(e.field()), std::string::npos) << e.what();
      return e.field();
    }
    return "accepted";
  };
  for (double bad : {-1.0, -1e-9, std::nan(""), std::numeric_limits<double>::infinity()}) {
    SCOPED_TRACE(bad);
    cipher::msg::Goal g;
    g.goal_tolerance(bad);
    EXPECT_EQ(refusedField(g), "goal_tolerance");
    cipher::msg::Goal y;
    y.has_yaw_tolerance(true);
    y.yaw_tolerance(bad);
    EXPECT_EQ(refusedField(y), "yaw_tolerance");
  }
}

// A tight goal tolerance and a yaw tolerance through a real server (domain 147): kino-cipher turns
// to the goal headings, the plan comes back solved and holds both.
TEST(DdsService, TightGoalAndYawTolerancesComeBackSolvedAndHeld) {
  cipher::server::Server server(serverConfig(147, "tolerant"));
  Client client(clientOptions(147));
  ASSERT_TRUE(client.waitForServers(Millis(10000)));
  const cipher::Problem problem = cipher::loadInstance(instance("open_70x70/seeds/2/1.yaml"));
  cipher::PlanRequest r = request(60.0, "kino-cipher");
  r.goalTolerance = 0.02;
  r.yawTolerance = 0.1;
  const GoalResult result = await(client.sendGoal(problem, r), Millis(90000));
  ASSERT_EQ(result.outcome, Outcome::Succeeded) << result.message;
  EXPECT_EQ(result.plan.planner, "kino-cipher");
  ASSERT_EQ(result.plan.result.size(), problem.robots.size());
  for (std::size_t i = 0; i < problem.robots.size(); ++i) {
    const Eigen::VectorXd& last = result.plan.result[i].states.back();
    const cipher::Robot& robot = problem.robots[i];
    EXPECT_LE((last.head<2>() - robot.goalPosition()).norm(), 0.02) << "robot " << i;
    EXPECT_LE(yawGap(last[2], robot.goal[2]), 0.1) << "robot " << i;
  }
  cipher::ValidationOptions vopts;
  vopts.goalTolerance = 0.02;
  vopts.yawTolerance = 0.1;
  vopts.requireActions = true;
  const auto report = cipher::validatePlan(problem, result.plan, vopts);
  EXPECT_TRUE(report.valid()) << (report.valid() ? "" : report.violations.front().message);
}

// The server validates with the request's tolerances, not the defaults (domain 148): a planner
// whose robots stop 0.05 m and 0.2 rad off their goals passes with the defaults (0.1 m, heading
// free) and with loosened ones, and is refused with a tighter goal or a yaw tolerance.
TEST(DdsService, ServerValidatesWithTheRequestTolerances) {
  cipher::PlannerRegistry registry;
  registry.add("replay", "test", [] { return std::make_unique<ReplayPlanner>(); });
  auto config = serverConfig(148, "judge", 1);
  config.registry = &registry;
  cipher::server::Server server(config);
  Client client(clientOptions(148));
  ASSERT_TRUE(client.waitForServers(Millis(10000)));

  cipher::Problem problem;
  problem.workspace.max = Eigen::Vector2d(40, 40);
  for (int i = 0; i < 2; ++i) {
    cipher::Robot robot;
    robot.type = cipher::findRobotType("unicycle_first_order_0_sphere");
    robot.start = Eigen::Vector3d(5, 5 + 10 * i, 0.1 * i);
    robot.goal = ReplayPlanner::drive(robot, 0.1, ReplayPlanner::kSteps).states.back();
    robot.goal[0] += 0.05;
    robot.goal[2] += 0.2;
    problem.robots.push_back(robot);
  }
  const auto send = [&](double goalTolerance, double yawTolerance) {
    cipher::PlanRequest r = request(10.0, "replay");
    r.goalTolerance = goalTolerance;
    r.yawTolerance = yawTolerance;
    return await(client.sendGoal(problem, r));
  };
  EXPECT_EQ(send(0.1, -1.0).outcome, Outcome::Succeeded);

  const GoalResult tight = send(0.02, -1.0);
  EXPECT_EQ(tight.outcome, Outcome::Aborted);
  EXPECT_EQ(tight.plan.status, cipher::PlanStatus::Failed);
  EXPECT_TRUE(tight.plan.result.empty());
  EXPECT_NE(tight.message.find("tolerance 0.02 m"), std::string::npos) << tight.message;

  const GoalResult heading = send(0.1, 0.1);
  EXPECT_EQ(heading.outcome, Outcome::Aborted);
  EXPECT_NE(heading.message.find("yaw tolerance 0.1 rad"), std::string::npos) << heading.message;

  const GoalResult loose = send(0.06, 0.25);
  ASSERT_EQ(loose.outcome, Outcome::Succeeded) << loose.message;
  cipher::ValidationOptions vopts;
  vopts.goalTolerance = 0.06;
  vopts.yawTolerance = 0.25;
  EXPECT_TRUE(cipher::validatePlan(problem, loose.plan, vopts).valid());
  vopts.yawTolerance = 0.1;  // the plan really ends 0.2 rad off
  EXPECT_FALSE(cipher::validatePlan(problem, loose.plan, vopts).valid());
}

// Bad tolerances are rejected at admission with the protocol's error path, naming the field
// (domain 149), and the server keeps serving.
TEST(DdsService, BadTolerancesAreRejectedNamingTheField) {
  cipher::server::Server server(serverConfig(149, "picky"));
  Client client(clientOptions(149));
  ASSERT_TRUE(client.waitForServers(Millis(10000)));
  const cipher::Problem problem = lanes(2, 10.0);
  struct Case {
    double goalTolerance;
    double yawTolerance;
    std::string field;
  };
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<Case> cases = {
      {-1.0, -1.0, "goal_tolerance"}, {std::nan(""), -1.0, "goal_tolerance"},
      {inf, -1.0, "goal_tolerance"},  {0.1, std::nan(""), "yaw_tolerance"},
      {0.1, inf, "yaw_tolerance"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.field + " " + std::to_string(c.goalTolerance) + " " + std::to_string(c.yawTolerance));
    cipher::PlanRequest r = request();
    r.goalTolerance = c.goalTolerance;
    r.yawTolerance = c.yawTolerance;
    const GoalResult result = await(client.sendGoal(problem, r), Millis(5000));
    EXPECT_EQ(result.outcome, Outcome::Rejected) << result.message;
    ASSERT_TRUE(result.inputError.has_value()) << result.errorCode;
    EXPECT_EQ(*result.inputError, cipher::InputErrorCode::InvalidValue) << result.message;
    EXPECT_TRUE(result.badInput);
    EXPECT_EQ(result.errorField, c.field) << result.message;
    EXPECT_EQ(result.errorRobot, -1);
    EXPECT_NE(result.message.find(c.field), std::string::npos) << result.message;
  }
  // Still serving; a goal tolerance of 0 is "not given" on the wire (0.1).
  cipher::PlanRequest r = request();
  r.goalTolerance = 0.0;
  expectValidPlan(problem, await(client.sendGoal(problem, r)));
}

}  // namespace

// End-to-end tests of the DDS planning service: servers and clients in this process (and some
// servers as child processes), each test on its own DDS domain so tests run in parallel.

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <functional>
#include <future>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "cipher/client/client.hpp"
#include "cipher/execution/dependencies.hpp"
#include "cipher/io/instance_io.hpp"
#include "cipher/model/robot_types.hpp"
#include "cipher/planning/registry.hpp"
#include "cipher/server/server.hpp"
#include "cipher/validate/validate.hpp"
#include "dds_support.hpp"
#include "dds_test_helpers.hpp"

namespace {

using cipher::client::Client;
using cipher::client::ClientOptions;
using cipher::client::GoalOptions;
using cipher::client::GoalResult;
using cipher::client::Millis;
using cipher::client::Outcome;
using cipher::testing::await;
using cipher::testing::ChildServer;
using cipher::testing::clientOptions;
using cipher::testing::expectSamePlan;
using cipher::testing::expectValidPlan;
using cipher::testing::instance;
using cipher::testing::lanes;
using cipher::testing::request;
using cipher::testing::sealedProblem;
using cipher::testing::serverArgs;
using cipher::testing::serverConfig;
using Clock = std::chrono::steady_clock;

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
  // The server derives the execution dependencies; they arrive as derived here.
  ASSERT_TRUE(result.plan.execution.has_value());
  expected.execution = cipher::deriveDependencies(problem, expected);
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

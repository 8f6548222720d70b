// End-to-end tests of the DDS planning service: servers and clients in this process (and one
// server as a child process), each test on its own DDS domain so tests run in parallel.

#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <atomic>
#include <chrono>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <thread>

#include "cipher/client/client.hpp"
#include "cipher/io/instance_io.hpp"
#include "cipher/model/robot_types.hpp"
#include "cipher/protocol/convert.hpp"
#include "cipher/protocol/result_parts.hpp"
#include "cipher/server/server.hpp"
#include "cipher/validate/validate.hpp"

extern char** environ;

namespace {

using cipher::client::Client;
using cipher::client::ClientOptions;
using cipher::client::GoalOptions;
using cipher::client::GoalResult;
using cipher::client::Millis;
using cipher::client::Outcome;
using Clock = std::chrono::steady_clock;

std::string instance(const std::string& relative) {
  return std::string(CIPHER_INSTANCES_DIR) + "/" + relative;
}

// A robot sealed in a closed room: no planner can reach the goal, so planning runs until the
// deadline or a cancel.
cipher::Problem sealedProblem() {
  return cipher::parseInstance(R"(
environment:
  min: [0, 0]
  max: [20, 20]
  obstacles:
    - {type: box, center: [15, 12.5], size: [10, 1]}
    - {type: box, center: [15, 7.5], size: [10, 1]}
    - {type: box, center: [10.5, 10], size: [1, 6]}
    - {type: box, center: [19.5, 10], size: [1, 6]}
robots:
  - {type: unicycle_first_order_0_sphere, start: [2, 2, 0], goal: [15, 10, 0]}
)",
                               "sealed");
}

cipher::server::ServerConfig serverConfig(int domain, const std::string& id, unsigned workers = 2) {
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

ClientOptions clientOptions(int domain) {
  ClientOptions options;
  options.transport.domain = domain;
  options.transport.profilesFile = CIPHER_PROFILES_FILE;
  options.transport.participantProfile = "cipher_participant_udp";
  return options;
}

cipher::PlanRequest request(double timeLimit = 10.0, const std::string& planner = "decoupled-rrt") {
  cipher::PlanRequest r;
  r.planner = planner;
  r.timeLimitS = timeLimit;
  r.seed = 3;
  return r;
}

GoalResult await(const cipher::client::GoalHandle& handle, Millis timeout = Millis(30000)) {
  auto future = handle.result();
  if (future.wait_for(timeout) != std::future_status::ready) {
    ADD_FAILURE() << "goal " << handle.goalId() << " got no result within " << timeout.count() << " ms";
    return {};
  }
  return future.get();
}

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
       [](cipher::Problem& p, cipher::PlanRequest&) {
         p.robots[0].type = cipher::findRobotType("double_integrator_0");
         p.robots[0].start = Eigen::Vector4d(2, 2, 0, 0);
         p.robots[0].goal = Eigen::Vector4d(3, 3, 0, 0);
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
  // Nothing addressed to the other client ever reached either one (writer-side filtering).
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
  const std::string domain = "118";
  std::vector<std::string> args = {CIPHER_SERVER_EXE,
                                   "--domain",
                                   domain,
                                   "--workers",
                                   "1",
                                   "--id",
                                   "doomed",
                                   "--profiles",
                                   CIPHER_PROFILES_FILE,
                                   "--participant-profile",
                                   "cipher_participant_udp",
                                   "--log-level",
                                   "warn"};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  ASSERT_EQ(posix_spawn(&pid, CIPHER_SERVER_EXE, nullptr, nullptr, argv.data(), environ), 0);
  Client client(clientOptions(118));
  const bool found = client.waitForServers(Millis(15000));
  if (!found) {
    kill(pid, SIGKILL);
    waitpid(pid, nullptr, 0);
    FAIL() << "the child server never appeared";
  }
  const auto handle = client.sendGoal(sealedProblem(), request(60.0));
  std::this_thread::sleep_for(Millis(500));
  kill(pid, SIGKILL);
  waitpid(pid, nullptr, 0);
  const auto start = Clock::now();
  const GoalResult result = await(handle, Millis(15000));
  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
  EXPECT_EQ(result.outcome, Outcome::TransportError) << result.message;
  EXPECT_NE(result.message.find("doomed"), std::string::npos) << result.message;
  EXPECT_LT(seconds, 10.0);
}

// A cipher-server child process, stopped with SIGTERM (SIGKILL if it ignores that for 10 s).
class ChildServer {
 public:
  ChildServer(const std::string& domain, const std::string& id, const std::string& participantProfile) {
    std::vector<std::string> args = {CIPHER_SERVER_EXE,
                                     "--domain",
                                     domain,
                                     "--workers",
                                     "2",
                                     "--id",
                                     id,
                                     "--profiles",
                                     CIPHER_PROFILES_FILE,
                                     "--participant-profile",
                                     participantProfile,
                                     "--log-level",
                                     "warn"};
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    if (posix_spawn(&pid_, CIPHER_SERVER_EXE, nullptr, nullptr, argv.data(), environ) != 0) pid_ = 0;
  }
  ~ChildServer() { stop(); }
  ChildServer(const ChildServer&) = delete;
  ChildServer& operator=(const ChildServer&) = delete;
  bool started() const { return pid_ != 0; }
  void signal(int sig) const {
    if (pid_ != 0) kill(pid_, sig);
  }
  /// Exit status of the server after SIGTERM (-1 when it had to be killed).
  int stop(Millis timeout = Millis(10000)) {
    if (pid_ == 0) return status_;
    kill(pid_, SIGTERM);
    const auto giveUp = Clock::now() + timeout;
    int status = 0;
    while (waitpid(pid_, &status, WNOHANG) == 0) {
      if (Clock::now() > giveUp) {
        kill(pid_, SIGKILL);
        waitpid(pid_, &status, 0);
        pid_ = 0;
        return status_ = -1;
      }
      std::this_thread::sleep_for(Millis(20));
    }
    pid_ = 0;
    return status_ = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }

 private:
  pid_t pid_ = 0;
  int status_ = -1;
};

// `robots` robots on parallel 100 m lanes: each trajectory has about 2000 states, so the plan
// is several MB on the wire.
cipher::Problem longLanes(int robots) {
  cipher::Problem problem;
  problem.workspace.min = Eigen::Vector2d(0, 0);
  problem.workspace.max = Eigen::Vector2d(110, 3.0 + 1.6 * robots);
  const cipher::RobotType* type = cipher::findRobotType("unicycle_first_order_0_sphere");
  for (int i = 0; i < robots; ++i) {
    cipher::Robot r;
    r.type = type;
    r.start = Eigen::Vector3d(5, 2 + 1.6 * i, 0);
    r.goal = Eigen::Vector3d(105, 2 + 1.6 * i, 0);
    problem.robots.push_back(r);
  }
  return problem;
}

// Multi-MB results across processes, several at once, with both transport profiles: the results
// of Fast DDS 2.9 once stalled here ("Buffer too small" with fragmented samples on the
// writer-side filtered result topic).
void largeResultsAcrossProcesses(int domain, const std::string& participantProfile) {
  ChildServer server(std::to_string(domain), "large", participantProfile);
  ASSERT_TRUE(server.started());
  ClientOptions options = clientOptions(domain);
  options.transport.participantProfile = participantProfile;
  Client a(options);
  Client b(options);
  ASSERT_TRUE(a.waitForServers(Millis(15000)));
  ASSERT_TRUE(b.waitForServers(Millis(15000)));
  const cipher::Problem big = longLanes(64);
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
  ChildServer server("124", "impatient", "cipher_participant_udp");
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
  EXPECT_LT(std::chrono::duration<double>(Clock::now() - start).count(), 2.0);
}

TEST(DdsConfig, ShippedServerYamlGivesTheDocumentedDefaults) {
  const auto config = cipher::server::loadServerConfig(CIPHER_SERVER_YAML);
  EXPECT_EQ(config.domain, 0);
  EXPECT_EQ(config.workers, 0u);
  EXPECT_EQ(config.queueSize, 64u);
  EXPECT_EQ(config.maxRobots, 256u);
  EXPECT_EQ(config.defaultPlanner, "cipher");
  EXPECT_EQ(config.participantProfile, "cipher_participant");
  // Relative to the yaml file, and loadable by Fast DDS.
  EXPECT_EQ(config.profilesFile, CIPHER_PROFILES_FILE);
  EXPECT_TRUE(cipher::protocol::loadProfiles(config.profilesFile));
  EXPECT_THROW(cipher::server::loadServerConfig("/nonexistent/server.yaml"), cipher::InputError);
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

}  // namespace

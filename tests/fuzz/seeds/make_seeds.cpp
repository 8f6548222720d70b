// cipher_fuzz_seeds OUTDIR: writes the seed corpora of the wire harnesses (tests/fuzz/*.cpp),
// OUTDIR/<harness>/<name>, each sample serialized by the generated PubSubType exactly as a
// DataWriter does (4-byte encapsulation header + CDR). Run once; its output is committed under
// tests/fuzz/corpus (tests/fuzz/README.md).

#include <cipher/msg/cipher_planningPubSubTypes.h>
#include <fastdds/rtps/common/SerializedPayload.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "../result_parts_input.hpp"
#include "cipher/io/instance_io.hpp"
#include "cipher/model/plan.hpp"
#include "cipher/model/problem.hpp"
#include "cipher/planning/progress.hpp"
#include "cipher/planning/run.hpp"
#include "cipher/protocol/convert.hpp"
#include "cipher/protocol/result_parts.hpp"

namespace {

namespace fs = std::filesystem;
using namespace cipher;
using Bytes = std::vector<std::uint8_t>;

fs::path outDir;

template <typename PubSub>
Bytes serialized(typename PubSub::type sample) {
  PubSub pubsub;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(pubsub.getSerializedSizeProvider(&sample)());
  if (!pubsub.serialize(&sample, &payload)) throw std::runtime_error("serialize failed");
  return Bytes(payload.data, payload.data + payload.length);
}

void write(const std::string& harness, const std::string& name, const Bytes& bytes) {
  const fs::path dir = outDir / harness;
  fs::create_directories(dir);
  std::ofstream out(dir / name, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  if (!out) throw std::runtime_error("cannot write " + (dir / name).string());
}

msg::GoalId goalId(std::uint8_t first) {
  msg::GoalId id;
  for (std::size_t i = 0; i < id.uuid().size(); ++i) id.uuid()[i] = static_cast<std::uint8_t>(first + i);
  return id;
}

const char* const kTwoRobots =
    "environment:\n  min: [0, 0]\n  max: [10, 10]\n  obstacles:\n"
    "    - {type: box, center: [5, 5], size: [2, 2]}\n"
    "robots:\n"
    "  - {type: unicycle_first_order_0_sphere, start: [1, 1, 0], goal: [9, 9, 0]}\n"
    "  - {type: unicycle_first_order_0_sphere, start: [9, 1, 0], goal: [1, 9, 1.5]}\n";
const char* const kKinodynamic =
    "environment:\n  min: [0, 0]\n  max: [20, 20]\n  obstacles: []\n"
    "robots:\n"
    "  - {type: unicycle_second_order_0, start: [2, 2, 0, 0], goal: [18, 18, 0, 0]}\n"
    "  - {type: double_integrator_0, start: [2, 18, 0, 0], goal: [18, 2, 0, 0]}\n";

const char* const kCustomTypes =
    "environment:\n  min: [0, 0]\n  max: [20, 10]\n  obstacles: []\n"
    "robot_types:\n"
    "  - {name: amr_large, like: unicycle_first_order_0_sphere, radius: 0.5, v_max: 1.2}\n"
    "  - {name: tugger, like: unicycle_first_order_0, size: [1.2, 0.7]}\n"
    "robots:\n"
    "  - {type: amr_large, start: [2, 2, 0], goal: [18, 2, 0]}\n"
    "  - {type: tugger, start: [2, 7, 0], goal: [18, 7, 0]}\n";

msg::Goal goal(const char* instance, const PlanRequest& request) {
  msg::Goal g;
  g.server_id("cipher-server-1");
  g.client_id("client-7");
  g.goal_id(goalId(1));
  g.protocol_version(msg::PROTOCOL_VERSION);
  protocol::fillGoal(g, request);
  g.problem(protocol::toWire(parseInstance(instance)));
  return g;
}

void goals() {
  using PS = msg::GoalPubSubType;
  PlanRequest request;
  request.timeLimitS = 5;
  write("goal", "two_robots", serialized<PS>(goal(kTwoRobots, request)));
  request.planner = "decoupled-rrt";
  request.options = {{"max_restarts", "3"}, {"range", "0.5"}};
  request.yawTolerance = 0.2;
  write("goal", "options_yaw", serialized<PS>(goal(kTwoRobots, request)));
  request = PlanRequest{};
  request.planner = "kino-cipher";
  write("goal", "kinodynamic", serialized<PS>(goal(kKinodynamic, request)));
  // Rejected at admission: start inside the box, unknown planner, unknown robot type.
  msg::Goal bad = goal(kTwoRobots, PlanRequest{});
  bad.problem().robots()[0].start({5, 5, 0});
  write("goal", "start_in_obstacle", serialized<PS>(bad));
  bad = goal(kTwoRobots, PlanRequest{});
  bad.planner("no-such-planner");
  write("goal", "unknown_planner", serialized<PS>(bad));
  bad.planner("");
  bad.problem().robots()[1].type("hovercraft");
  write("goal", "unknown_robot_type", serialized<PS>(bad));
  // The request's own robot types (protocol 5): planned, then a row refused at admission.
  write("goal", "custom_types", serialized<PS>(goal(kCustomTypes, PlanRequest{})));
  bad = goal(kCustomTypes, PlanRequest{});
  bad.problem().robot_types()[0].values()[0].values({-1.0});
  write("goal", "custom_type_bad_row", serialized<PS>(bad));
  // Replans (protocol 6): by id, and with the previous plan sent in full (a straight plan).
  const Problem two = parseInstance(kTwoRobots);
  ReplanInput input;
  input.t0 = 0.2;
  input.commit = 0.3;
  input.goals[1] = two.robots[1].start;
  input.states[0] = two.robots[0].start;
  msg::Goal replan = goal(kTwoRobots, PlanRequest{});
  protocol::fillReplan(replan.replan(), input, goalId(2).uuid(), two);
  write("goal", "replan_by_id", serialized<PS>(replan));
  input.previous.status = PlanStatus::Solved;
  input.previous.dt = 0.1;
  for (const Robot& robot : two.robots) {
    Trajectory t;
    for (int k = 0; k <= 10; ++k) t.states.push_back(robot.start + (robot.goal - robot.start) * (k / 10.0));
    input.previous.result.push_back(t);
  }
  input.basedOn = "previous.yaml";
  protocol::fillReplan(replan.replan(), input, std::nullopt, two);
  write("goal", "replan_in_full", serialized<PS>(replan));
  // Robot 0 leaves, a robot joins where robot 1 started.
  FleetChange change;
  change.removed = {0};
  Robot joining = two.robots[0];
  joining.start = two.robots[1].start;
  change.added.push_back(joining);
  input.states.clear();
  input.goals.clear();
  protocol::fillReplan(replan.replan(), input, std::nullopt, two, change);
  write("goal", "replan_fleet_change", serialized<PS>(replan));
}

void goalResponses() {
  using PS = msg::GoalResponsePubSubType;
  msg::GoalResponse r;
  r.client_id("client-7");
  r.goal_id(goalId(1));
  r.server_id("cipher-server-1");
  r.accepted(true);
  r.queue_position(2);
  r.stamp_ns(1700000000000000000LL);
  write("goal_response", "accepted", serialized<PS>(r));
  r.accepted(false);
  r.error_code(msg::ERROR_START_IN_OBSTACLE);
  r.error_field("start");
  r.error_robot(0);
  r.message("robot 0: field 'start': start (5, 5) touches obstacle 0 (start_in_obstacle)");
  write("goal_response", "rejected", serialized<PS>(r));
}

void feedbacks() {
  using PS = msg::FeedbackPubSubType;
  namespace ev = events;
  const std::vector<std::pair<std::string, ProgressEvent>> all = {
      {"phase_started", ev::PhaseStarted{"region_mapf"}},
      {"phase_finished", ev::PhaseFinished{"region_mapf", 0.25, true}},
      {"robot_planned", ev::RobotPlanned{3, 0.01, 12.5, true}},
      {"mapf_solved", ev::MapfSolved{true, 40, 12, 7, 300, 0.02, ""}},
      {"conflicts_found", ev::ConflictsFound{2, {ev::ConflictSummary{0, 1, 1.5, {4.0, 4.5}}}}},
      {"cell_refined", ev::CellRefined{7, 1, {0.0, 0.0}, {5.0, 5.0}, 4}},
      {"area_expanded", ev::AreaExpanded{1, 9, {0, 1}}},
      {"fallback_entered", ev::FallbackEntered{"coupled-rrt", "unrepaired conflicts"}},
      {"plan_validated", ev::PlanValidated{false, 1, "robots 0 and 1 collide at t=1.5"}},
      {"message", ev::Message{"priority restart 2"}},
  };
  std::uint64_t sequence = 1;
  for (const auto& [name, event] : all) {
    msg::Feedback f;
    f.client_id("client-7");
    f.goal_id(goalId(1));
    f.server_id("cipher-server-1");
    f.sequence_number(sequence++);
    f.stamp_ns(1700000000000000000LL);
    f.elapsed_s(0.5);
    f.event(protocol::toWire(event));
    write("feedback", name, serialized<PS>(f));
  }
}

void serverStatus() {
  msg::ServerStatus s;
  s.server_id("cipher-server-1");
  s.version("0.1.0");
  s.protocol_version(msg::PROTOCOL_VERSION);
  s.hostname("planner-host");
  s.pid(4242);
  s.workers(2);
  s.queue_capacity(16);
  s.queue_length(1);
  s.active_goals(2);
  s.max_robots(128);
  s.goals_completed(99);
  s.accepting(true);
  s.default_planner("cipher");
  s.planners({"cipher", "pp-rg-rrt", "decoupled-rrt", "coupled-rrt", "kino-cipher"});
  s.stamp_ns(1700000000000000000LL);
  write("server_status", "status", serialized<msg::ServerStatusPubSubType>(s));
}

void cancelAndResultRequests() {
  msg::CancelRequest c;
  c.server_id("*");
  c.client_id("client-7");
  c.goal_id(goalId(1));
  write("cancel_request", "any_server", serialized<msg::CancelRequestPubSubType>(c));
  msg::CancelResponse cr;
  cr.client_id("client-7");
  cr.goal_id(goalId(1));
  cr.server_id("cipher-server-1");
  cr.code(msg::CANCEL_ACCEPTED);
  write("cancel_response", "accepted", serialized<msg::CancelResponsePubSubType>(cr));
  cr.code(msg::CANCEL_UNKNOWN_GOAL);
  cr.message("unknown goal 01020304-0506-0708-090a-0b0c0d0e0f10");
  write("cancel_response", "unknown_goal", serialized<msg::CancelResponsePubSubType>(cr));
  msg::ResultRequest rr;
  rr.server_id("cipher-server-1");
  rr.client_id("client-7");
  rr.goal_id(goalId(1));
  write("result_request", "request", serialized<msg::ResultRequestPubSubType>(rr));
}

Eigen::VectorXd row(std::initializer_list<double> values) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (double x : values) v[i++] = x;
  return v;
}

// result_parts: the input format of tests/fuzz/result_parts.cpp (result_parts_input.hpp).
void results() {
  const Problem geometric = parseInstance(kTwoRobots);
  Plan plan;
  plan.status = PlanStatus::Solved;
  plan.planner = "cipher";
  plan.planningTimeS = 0.05;
  plan.dt = 0.1;
  plan.result = {Trajectory{{row({1, 1, 0}), row({1.05, 1, 0}), row({1.1, 1.05, 0.2})}, {}},
                 Trajectory{{row({9, 1, 0}), row({8.95, 1, 0})}, {}}};
  plan.stats = {{"conflicts", 1}, {"refinements", 0}};
  msg::Result result;
  result.client_id("client-7");
  result.goal_id(goalId(1));
  result.server_id("cipher-server-1");
  result.feedback_count(12);
  protocol::fillResult(result, geometric, plan);

  const Problem kino = parseInstance(kKinodynamic);
  Plan kinoPlan = plan;
  kinoPlan.planner = "kino-cipher";
  kinoPlan.result = {Trajectory{{row({2, 2, 0, 0}), row({2, 2, 0, 0.05})}, {row({0.5, 0})}},
                     Trajectory{{row({2, 18, 0, 0}), row({2.001, 18, 0.02, 0})}, {row({0.2, 0})}}};
  msg::Result kinoResult = result;
  kinoResult.trajectories().clear();
  protocol::fillResult(kinoResult, kino, kinoPlan);

  msg::Result failed;
  failed.client_id("client-7");
  failed.goal_id(goalId(2));
  failed.server_id("cipher-server-1");
  Plan timeout;
  timeout.status = PlanStatus::Timeout;
  timeout.reason = "deadline reached";
  protocol::fillResult(failed, geometric, timeout);

  const auto whole = [](const msg::Result& r) {
    Bytes bytes = protocol::encodeResult(r);
    const std::uint8_t header[] = {fuzzing::kWholeResult, 7};  // cut every 57 bytes
    bytes.insert(bytes.begin(), std::begin(header), std::end(header));
    return bytes;
  };
  write("result_parts", "whole_solved", whole(result));
  write("result_parts", "whole_kinodynamic", whole(kinoResult));
  write("result_parts", "whole_timeout", whole(failed));

  // Parts as the server sends them, small enough that trajectories straddle part boundaries.
  const auto parts = [](const msg::Result& r, std::size_t partBytes) {
    Bytes bytes{fuzzing::kPartSamples};
    for (const msg::ResultPart& part : protocol::splitResult(r, partBytes)) {
      const Bytes sample = serialized<msg::ResultPartPubSubType>(part);
      bytes.insert(bytes.end(), sample.begin(), sample.end());
      bytes.insert(bytes.end(), std::begin(fuzzing::kSeparator), std::end(fuzzing::kSeparator));
    }
    return bytes;
  };
  write("result_parts", "parts_solved_64", parts(result, 64));
  write("result_parts", "parts_kinodynamic_100", parts(kinoResult, 100));
  write("result_parts", "parts_timeout_one", parts(failed, msg::RESULT_PART_BYTES));
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: cipher_fuzz_seeds OUTDIR\n");
    return 2;
  }
  outDir = argv[1];
  try {
    goals();
    goalResponses();
    feedbacks();
    serverStatus();
    cancelAndResultRequests();
    results();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "cipher_fuzz_seeds: %s\n", e.what());
    return 1;
  }
  return 0;
}

// A request's own robot types (Problem.robot_types, protocol 5) over DDS: the codec both ways,
// the server's admission of rows (bad rows, limits, unknown names), plans for robots of custom
// types end to end, and goals of another protocol version. Each test on its own DDS domain
// (185-189).

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "cipher/client/client.hpp"
#include "cipher/model/robot_types.hpp"
#include "cipher/protocol/convert.hpp"
#include "cipher/protocol/dds.hpp"
#include "cipher/protocol/endpoints.hpp"
#include "cipher/protocol/guarded.hpp"
#include "cipher/protocol/result_parts.hpp"
#include "cipher/server/server.hpp"
#include "cipher/validate/validate.hpp"
#include "dds_test_helpers.hpp"

namespace {

namespace dds = eprosima::fastdds::dds;
namespace protocol = cipher::protocol;
namespace msg = cipher::msg;
using cipher::InputError;
using cipher::InputErrorCode;
using cipher::RobotTypePtr;
using cipher::RobotTypeRow;
using cipher::client::Client;
using cipher::client::GoalResult;
using cipher::client::Millis;
using cipher::client::Outcome;
using cipher::testing::await;
using cipher::testing::clientOptions;
using cipher::testing::request;
using cipher::testing::serverConfig;
using eprosima::fastrtps::rtps::SerializedPayload_t;
using Clock = std::chrono::steady_clock;
using Bytes = std::vector<std::uint8_t>;

// The two rows of docs/FORMATS.md's example: a larger, faster disk AMR and a box tugger.
std::vector<RobotTypeRow> fleetRows() {
  return {{"amr_large", "unicycle_first_order_0_sphere", {{"radius", {0.5}}, {"v_max", {1.2}}}},
          {"tugger", "unicycle_first_order_0", {{"size", {1.2, 0.7}}}}};
}

// `robots` robots on parallel lanes `length` m long, types taken in turn from the rows' types.
cipher::Problem fleet(const std::vector<RobotTypeRow>& rows, int robots, double length) {
  cipher::Problem problem;
  problem.robotTypes = rows;
  const std::vector<RobotTypePtr> types = cipher::makeRobotTypes(rows);
  problem.workspace.min = Eigen::Vector2d(0, 0);
  problem.workspace.max = Eigen::Vector2d(length + 6.0, 2.0 + 2.0 * robots);
  for (int i = 0; i < robots; ++i) {
    cipher::Robot robot;
    robot.type = types[static_cast<std::size_t>(i) % types.size()];
    robot.start = Eigen::Vector3d(3, 2 + 2.0 * i, 0);
    robot.goal = Eigen::Vector3d(3 + length, 2 + 2.0 * i, 0);
    problem.robots.push_back(robot);
  }
  return problem;
}

// The CDR bytes (with encapsulation) of a sample, as its generated type writes them.
template <typename PubSub>
Bytes encode(typename PubSub::type sample) {
  PubSub type;
  SerializedPayload_t payload(type.getSerializedSizeProvider(&sample)());
  EXPECT_TRUE(type.serialize(&sample, &payload));
  return Bytes(payload.data, payload.data + payload.length);
}

msg::Goal wireGoal(const cipher::Problem& problem) {
  msg::Goal goal;
  goal.server_id("srv");
  goal.client_id("me");
  goal.goal_id().uuid(protocol::newGoalId());
  goal.protocol_version(msg::PROTOCOL_VERSION);
  protocol::fillGoal(goal, request(5.0, "cipher"));
  goal.problem(protocol::toWire(problem));
  return goal;
}

// fromWire's InputError for a wire problem (code, field, robot), or a failure when it is taken.
InputError refusal(const msg::Problem& wire, const protocol::ProblemWireLimits& limits = {}) {
  try {
    protocol::fromWire(wire, limits);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "the problem was taken";
  return InputError(InputErrorCode::InvalidValue, "", -1, "taken");
}

TEST(RobotTypesCodec, TwoRowsCrossTheGoalCodecAndBuildTheirTypes) {
  const cipher::Problem problem = fleet(fleetRows(), 2, 10.0);
  const Bytes bytes = encode<msg::GoalPubSubType>(wireGoal(problem));
  msg::Goal decoded;
  std::string why;
  ASSERT_TRUE(protocol::decodeSample<msg::GoalPubSubType>(bytes.data(), bytes.size(), decoded, &why,
                                                          msg::MAX_GOAL_BYTES))
      << why;
  ASSERT_EQ(decoded.problem().robot_types().size(), 2u);
  EXPECT_EQ(decoded.problem().robot_types()[1].name(), "tugger");
  EXPECT_EQ(decoded.problem().robot_types()[1].values()[0].key(), "size");

  const cipher::Problem back = protocol::fromWire(decoded.problem());
  // The rows as given, in order, every number bit for bit.
  ASSERT_EQ(back.robotTypes.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(back.robotTypes[i].name, problem.robotTypes[i].name);
    EXPECT_EQ(back.robotTypes[i].like, problem.robotTypes[i].like);
    EXPECT_EQ(back.robotTypes[i].values, problem.robotTypes[i].values);
  }
  // Each robot resolved to the type its row describes.
  ASSERT_EQ(back.robots.size(), 2u);
  const cipher::RobotType& amr = *back.robots[0].type;
  EXPECT_EQ(amr.name, "amr_large");
  EXPECT_EQ(amr.like, "unicycle_first_order_0_sphere");
  EXPECT_EQ(amr.footprint.shape, cipher::FootprintShape::Disk);
  EXPECT_DOUBLE_EQ(amr.footprint.radius, 0.5);
  EXPECT_DOUBLE_EQ(amr.maxSpeed, 1.2);
  EXPECT_EQ(amr.stateDim, 3);
  const cipher::RobotType& tugger = *back.robots[1].type;
  EXPECT_EQ(tugger.name, "tugger");
  EXPECT_EQ(tugger.footprint.shape, cipher::FootprintShape::Box);
  EXPECT_DOUBLE_EQ(tugger.footprint.length, 1.2);
  EXPECT_DOUBLE_EQ(tugger.footprint.width, 0.7);
  EXPECT_EQ(back.robots[1].start, problem.robots[1].start);
  // And to the wire again: the same bytes.
  msg::Goal again = decoded;
  again.problem(protocol::toWire(back));
  EXPECT_EQ(encode<msg::GoalPubSubType>(again), bytes);
}

TEST(RobotTypesCodec, BadRowsUnknownNamesAndLimitsAreRefusedNamingTheField) {
  const msg::Problem good = protocol::toWire(fleet(fleetRows(), 2, 10.0));

  msg::Problem wire = good;
  wire.robot_types()[0].values()[0].values({-1.0});  // radius
  InputError e = refusal(wire);
  EXPECT_EQ(e.code(), InputErrorCode::InvalidValue);
  EXPECT_EQ(e.field(), "robot_types[0].radius");
  EXPECT_EQ(e.robot(), -1);
  EXPECT_EQ(protocol::toWire(e.code()), msg::ERROR_INVALID_VALUE);

  wire = good;
  wire.robot_types()[1].like("hovercraft");
  e = refusal(wire);
  EXPECT_EQ(e.field(), "robot_types[1].like");

  wire = good;
  wire.robots()[1].type("ghost");
  e = refusal(wire);
  EXPECT_EQ(e.code(), InputErrorCode::UnknownRobotType);
  EXPECT_EQ(e.field(), "type");
  EXPECT_EQ(e.robot(), 1);
  EXPECT_NE(std::string(e.what()).find("ghost"), std::string::npos) << e.what();

  // Limits: rows, values of a row, string lengths; checked before any row is built.
  wire = good;
  while (wire.robot_types().size() <= msg::MAX_ROBOT_TYPES)
    wire.robot_types().push_back(good.robot_types()[0]);
  e = refusal(wire);
  EXPECT_EQ(e.code(), InputErrorCode::LimitExceeded);
  EXPECT_EQ(e.field(), "robot_types");
  EXPECT_EQ(protocol::toWire(e.code()), msg::ERROR_LIMIT_EXCEEDED);

  wire = good;
  while (wire.robot_types()[0].values().size() <= msg::MAX_ROBOT_TYPE_VALUES)
    wire.robot_types()[0].values().push_back(good.robot_types()[0].values()[0]);
  e = refusal(wire);
  EXPECT_EQ(e.code(), InputErrorCode::LimitExceeded);
  EXPECT_EQ(e.field(), "robot_types[0]");

  wire = good;
  wire.robot_types()[1].name(std::string(300, 'n'));
  e = refusal(wire);
  EXPECT_EQ(e.code(), InputErrorCode::LimitExceeded);
  EXPECT_EQ(e.field(), "robot_types[1].name");

  wire = good;
  wire.robot_types()[0].values()[1].key(std::string(40, 'k'));
  protocol::ProblemWireLimits tight;
  tight.maxStringLength = 32;
  e = refusal(wire, tight);
  EXPECT_EQ(e.code(), InputErrorCode::LimitExceeded);
  EXPECT_EQ(e.field(), "robot_types[0].values[1].key");

  wire = good;
  wire.robots()[0].type(std::string(300, 't'));
  e = refusal(wire);
  EXPECT_EQ(e.code(), InputErrorCode::LimitExceeded);
  EXPECT_EQ(e.field(), "type");
  EXPECT_EQ(e.robot(), 0);
}

// The trajectories of a received result are checked against the request's own types: their
// names and state sizes (the decoder alone takes a custom type's size from the wire).
TEST(RobotTypesCodec, ReceivedTrajectoriesAreCheckedAgainstTheRequestTypes) {
  const cipher::Problem problem = fleet(fleetRows(), 2, 10.0);
  protocol::OutgoingResult out;
  out.header.client_id("me");
  out.header.server_id("srv");
  out.header.status(msg::STATUS_SUCCEEDED);
  out.header.dt(0.1);
  for (const cipher::Robot& robot : problem.robots) {
    cipher::Trajectory t;
    t.states = {robot.start, robot.goal};
    out.trajectories.push_back(t);
    out.types.push_back(robot.type);
  }
  const auto receive = [](const protocol::OutgoingResult& result) {
    protocol::ResultSplitter splitter;
    const std::size_t parts = splitter.encode(result, "me");
    protocol::ResultReceiver receiver;
    std::optional<protocol::ReceivedResult> got;
    for (std::size_t i = 0; i < parts; ++i) {
      msg::ResultPart part;
      splitter.fill(i, part);
      got = receiver.add(part);
    }
    EXPECT_TRUE(got.has_value());
    return got.value_or(protocol::ReceivedResult{});
  };
  std::vector<RobotTypePtr> types;
  for (const cipher::Robot& robot : problem.robots) types.push_back(robot.type);

  protocol::ReceivedResult got = receive(out);
  ASSERT_TRUE(got.error.empty()) << got.error;
  EXPECT_EQ(got.robotTypes, (std::vector<std::string>{"amr_large", "tugger"}));
  EXPECT_EQ(protocol::checkAgainstRequest(got, types), "");

  // A 4-number state under a custom 3-number type: the decoder takes it (not a built-in type),
  // the check against the request does not.
  out.trajectories[1].states = {Eigen::Vector4d(3, 4, 0, 0), Eigen::Vector4d(13, 4, 0, 0)};
  got = receive(out);
  ASSERT_TRUE(got.error.empty()) << got.error;
  std::string why = protocol::checkAgainstRequest(got, types);
  EXPECT_NE(why.find("robot 1"), std::string::npos) << why;
  EXPECT_NE(why.find("tugger has 3"), std::string::npos) << why;

  // Another type's name: refused too.
  out.trajectories[1].states = {problem.robots[1].start, problem.robots[1].goal};
  out.types[1] = types[0];
  got = receive(out);
  why = protocol::checkAgainstRequest(got, types);
  EXPECT_NE(why.find("'amr_large'"), std::string::npos) << why;
}

// Another protocol version's goal (protocol 4: Problem ends before robot_types) does not decode
// as a protocol 5 Goal, but its leading fields are kept so that the server can answer
// PROTOCOL_MISMATCH instead of dropping it; a protocol 5 goal cut short stays malformed.
TEST(RobotTypesCodec, AnOlderGoalKeepsItsHeaderForTheMismatchReply) {
  cipher::Problem problem = fleet(fleetRows(), 2, 10.0);
  problem.robotTypes.clear();
  for (cipher::Robot& robot : problem.robots)
    robot.type = cipher::findRobotType("unicycle_first_order_0_sphere");
  msg::Goal goal = wireGoal(problem);
  goal.protocol_version(4);
  Bytes v4 = encode<msg::GoalPubSubType>(goal);
  // The protocol 4 encoding: without the (empty) robot_types' 4-byte length at the end.
  v4.resize(v4.size() - 4);
  msg::Goal decoded;
  ASSERT_TRUE(protocol::decodeSample<msg::GoalPubSubType>(v4.data(), v4.size(), decoded));
  EXPECT_EQ(decoded.protocol_version(), 4u);
  EXPECT_EQ(decoded.server_id(), "srv");
  EXPECT_EQ(decoded.client_id(), "me");
  EXPECT_EQ(decoded.goal_id().uuid(), goal.goal_id().uuid());
  EXPECT_TRUE(decoded.problem().robots().empty()) << "nothing beyond the header is kept";

  goal.protocol_version(msg::PROTOCOL_VERSION);
  Bytes cut = encode<msg::GoalPubSubType>(goal);
  cut.resize(cut.size() - 4);
  std::string why;
  EXPECT_FALSE(protocol::decodeSample<msg::GoalPubSubType>(cut.data(), cut.size(), decoded, &why));
  EXPECT_FALSE(why.empty());
}

bool waitMatched(dds::DataWriter* writer, Millis timeout) {
  const auto end = Clock::now() + timeout;
  dds::PublicationMatchedStatus status;
  while (Clock::now() < end) {
    writer->get_publication_matched_status(status);
    if (status.current_count > 0) return true;
    std::this_thread::sleep_for(Millis(20));
  }
  return false;
}

// A client of protocol 5 (the one before replanning) gets PROTOCOL_MISMATCH naming both versions
// (domain 187).
TEST(RobotTypesDds, AnotherProtocolVersionIsRejectedWithAClearMismatch) {
  cipher::server::Server server(serverConfig(187, "v5"));
  protocol::TransportOptions transport = clientOptions(187).transport;
  protocol::Endpoints old(transport, "old-client");
  dds::DataReader* responses = old.reader(old.routedTopic(protocol::topics::kGoalResponse, "old-client"),
                                          protocol::Role::Reply, nullptr);
  dds::DataWriter* goals = old.writer(protocol::topics::kGoal, protocol::Role::Request);
  ASSERT_TRUE(waitMatched(goals, Millis(10000)));
  msg::Goal goal = wireGoal(fleet(fleetRows(), 2, 10.0));
  goal.server_id("v5");
  goal.client_id("old-client");
  goal.protocol_version(5);
  ASSERT_TRUE(goals->write(&goal));
  msg::GoalResponse response;
  dds::SampleInfo info;
  bool got = false;
  const auto end = Clock::now() + Millis(15000);
  while (!got && Clock::now() < end) {
    const protocol::Taken taken = protocol::takeNext(responses, response, info, old.malformed());
    if (taken == protocol::Taken::None) std::this_thread::sleep_for(Millis(20));
    got = taken == protocol::Taken::Sample && info.valid_data;
  }
  ASSERT_TRUE(got) << "no goal response";
  EXPECT_FALSE(response.accepted());
  EXPECT_EQ(response.error_code(), msg::ERROR_PROTOCOL_MISMATCH);
  EXPECT_EQ(response.error_field(), "protocol_version");
  EXPECT_EQ(response.goal_id().uuid(), goal.goal_id().uuid());
  EXPECT_NE(response.message().find("protocol version 5 is not this server's 6"), std::string::npos)
      << response.message();
}

// Robots of a custom disk type planned by `cipher` through the service: the plan validates
// against the problem (with the row's radius and speed) and names the type (domain 185).
TEST(RobotTypesDds, CustomDiskTypePlansEndToEnd) {
  cipher::server::Server server(serverConfig(185, "custom"));
  Client client(clientOptions(185));
  ASSERT_TRUE(client.waitForServers(Millis(10000)));
  const std::vector<RobotTypeRow> rows = {fleetRows()[0]};
  const cipher::Problem problem = fleet(rows, 3, 12.0);

  const GoalResult result = await(client.sendGoal(problem, request(20.0, "cipher")), Millis(60000));
  ASSERT_EQ(result.outcome, Outcome::Succeeded) << result.message;
  ASSERT_EQ(result.plan.result.size(), problem.robots.size());
  const cipher::ValidationReport report = cipher::validatePlan(problem, result.plan);
  EXPECT_TRUE(report.valid()) << (report.valid() ? "" : report.violations.front().message);
  EXPECT_EQ(result.robotTypes, (std::vector<std::string>(3, "amr_large")));
  for (const cipher::Trajectory& t : result.plan.result) {
    ASSERT_FALSE(t.states.empty());
    EXPECT_EQ(t.states.front().size(), 3);
  }
  // The server planned with the row's v_max (1.2), not the built-in type's (0.5): some step is
  // longer than 0.5 * dt, and none longer than 1.2 * dt.
  double fastest = 0.0;
  for (const cipher::Trajectory& t : result.plan.result) {
    for (std::size_t k = 1; k < t.states.size(); ++k)
      fastest =
          std::max(fastest, (t.states[k].head<2>() - t.states[k - 1].head<2>()).norm() / result.plan.dt);
  }
  EXPECT_GT(fastest, 0.5 + 1e-6);
  EXPECT_LE(fastest, 1.2 + 1e-6);

  // Fetched again from the server's cache: the same types.
  const auto again = client.fetchResult(result.goalId, "custom");
  ASSERT_TRUE(again.has_value());
  EXPECT_EQ(again->robotTypes, result.robotTypes);
  EXPECT_TRUE(cipher::validatePlan(problem, again->plan).valid());
}

// A bad row, an undefined type name and too many rows, rejected by the server with the wire
// error code, field and robot; the server keeps serving (domain 186).
TEST(RobotTypesDds, BadRowsAndUnknownTypesAreRejectedNamingTheField) {
  cipher::server::Server server(serverConfig(186, "strict-types"));
  Client client(clientOptions(186));
  ASSERT_TRUE(client.waitForServers(Millis(10000)));
  const cipher::Problem good = fleet(fleetRows(), 2, 8.0);

  cipher::Problem bad = good;
  bad.robotTypes[0].values[0].second = {-0.5};  // radius
  GoalResult result = await(client.sendGoal(bad, request(5.0, "cipher")), Millis(10000));
  EXPECT_EQ(result.outcome, Outcome::Rejected);
  EXPECT_EQ(result.errorCode, "invalid_value");
  EXPECT_EQ(result.inputError, InputErrorCode::InvalidValue);
  EXPECT_TRUE(result.badInput);
  EXPECT_EQ(result.errorField, "robot_types[0].radius");
  EXPECT_EQ(result.errorRobot, -1);
  EXPECT_NE(result.message.find("robot_types[0].radius"), std::string::npos) << result.message;
  EXPECT_NE(result.message.find("amr_large"), std::string::npos) << result.message;

  // Robot 1 names a type that is neither built-in nor a row of the request.
  cipher::Problem undefined = good;
  auto ghost = std::make_shared<cipher::RobotType>(*good.robots[1].type);
  ghost->name = "ghost";
  undefined.robots[1].type = ghost;
  result = await(client.sendGoal(undefined, request(5.0, "cipher")), Millis(10000));
  EXPECT_EQ(result.outcome, Outcome::Rejected);
  EXPECT_EQ(result.errorCode, "unknown_robot_type");
  EXPECT_EQ(result.errorField, "type");
  EXPECT_EQ(result.errorRobot, 1);
  EXPECT_NE(result.message.find("ghost"), std::string::npos) << result.message;

  cipher::Problem many = good;
  for (std::size_t i = many.robotTypes.size(); i <= msg::MAX_ROBOT_TYPES; ++i) {
    RobotTypeRow row = fleetRows()[0];
    row.name = "amr_" + std::to_string(i);
    many.robotTypes.push_back(row);
  }
  result = await(client.sendGoal(many, request(5.0, "cipher")), Millis(10000));
  EXPECT_EQ(result.outcome, Outcome::Rejected);
  EXPECT_EQ(result.errorCode, "limit_exceeded");
  EXPECT_EQ(result.errorField, "robot_types");

  // Still serving, custom types included.
  result = await(client.sendGoal(good, request(20.0, "cipher")), Millis(60000));
  EXPECT_EQ(result.outcome, Outcome::Succeeded) << result.message;
  EXPECT_TRUE(cipher::validatePlan(good, result.plan).valid());
}

}  // namespace

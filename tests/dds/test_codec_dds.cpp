// The wire codecs of the DDS planning service: goals (tolerances), problems and results (the
// flat wire form, its parts, the direct encoding against the generated one), in this process;
// one test sends a result through DDS itself (its own domain id, so tests run in parallel).

#include <gtest/gtest.h>

#include <fastcdr/Cdr.h>
#include <fastcdr/FastBuffer.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <limits>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "cipher/model/robot_types.hpp"
#include "cipher/protocol/convert.hpp"
#include "cipher/protocol/endpoints.hpp"
#include "cipher/protocol/result_parts.hpp"
#include "dds_test_helpers.hpp"

namespace {

using cipher::testing::expectSamePlan;
namespace dds = eprosima::fastdds::dds;
using cipher::client::Millis;
using eprosima::fastrtps::types::ReturnCode_t;
using Clock = std::chrono::steady_clock;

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
    plan.reason = std::string(seed % 5, 'm');        // with the client id: every alignment of what follows
    if (seed % 3 == 0 && plan.result.size() >= 2) {  // protocol 6: execution dependencies
      cipher::ExecutionDependencies deps;
      for (std::uint32_t k = 0; k < seed % 5 + 1; ++k) deps.dependencies.push_back({1, k + 1, 0, k});
      if (seed % 2 == 0) deps.couplings.push_back({0, 1, seed % 4});
      plan.execution = deps;
    }
    if (seed % 4 == 0) {  // protocol 6: what a replan continues
      plan.continuation = cipher::Continuation{std::string(seed % 13, 'b'), 0.1 * seed, 1.0, {0}, {}, {}, {}};
      if (seed % 8 == 0) plan.continuation->reportedRobots = {0, 2};
    }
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

// A hostile (or broken) server's execution dependencies: each entry must name two robots the plan
// has, a step of its robot's own trajectory and a state the robot it waits for reaches (a wait for
// a step or state past a trajectory would never end). Others are refused naming the entry and the
// robot, also when the step exists in a longer trajectory; the client's check of a result against
// its request (checkAgainstRequest) refuses a result carrying one.
TEST(ResultParts, DependenciesNamingARobotOrStepThePlanLacksAreRefused) {
  using cipher::protocol::checkDependencies;
  // Three robots with 5, 3 and 4 states: steps 0-3, 0-1 and 0-2.
  cipher::Plan plan;
  plan.status = cipher::PlanStatus::Solved;
  plan.dt = 0.1;
  for (const int count : {5, 3, 4}) {
    cipher::Trajectory t;
    for (int k = 0; k < count; ++k) t.states.emplace_back(Eigen::Vector3d(k, 2.0 * count, 0.0));
    plan.result.push_back(t);
  }
  EXPECT_EQ(checkDependencies(plan), "");  // none
  plan.execution =
      cipher::ExecutionDependencies{{{0, 3, 1, 2}, {1, 1, 2, 3}, {2, 2, 0, 4}}, {{0, 2, 2}, {0, 1, 1}}};
  EXPECT_EQ(checkDependencies(plan), "");  // the last step and state of each robot are its own
  const auto refusal = [&](std::vector<cipher::Dependency> dependencies,
                           std::vector<cipher::Coupling> couplings) {
    cipher::Plan hostile = plan;
    hostile.execution = cipher::ExecutionDependencies{std::move(dependencies), std::move(couplings)};
    return checkDependencies(hostile);
  };
  const std::vector<std::pair<cipher::Dependency, std::string>> badDependencies = {
      {{3, 0, 1, 1}, "dependency [3, 0, 1, 1] names robots 3 and 1: the plan has robots 0 to 2"},
      {{0, 0, -1, 1}, "dependency [0, 0, -1, 1] names robots 0 and -1"},
      {{2, 0, 2, 1}, "dependency [2, 0, 2, 1] names robots 2 and 2"},
      {{0, 4, 1, 1}, "dependency [0, 4, 1, 1]: robot 0 has no step 4 (its trajectory has 5 states)"},
      {{1, 2, 0, 1}, "dependency [1, 2, 0, 1]: robot 1 has no step 2 (its trajectory has 3 states)"},
      {{0, 1, 1, 3},
       "dependency [0, 1, 1, 3]: robot 1 has no state 3 to reach (its trajectory has 3 states)"},
  };
  for (const auto& [bad, says] : badDependencies) {
    const std::string why = refusal({plan.execution->dependencies.front(), bad}, {});
    EXPECT_NE(why.find(says), std::string::npos) << why;
  }
  const std::vector<std::pair<cipher::Coupling, std::string>> badCouplings = {
      {{0, 3, 1}, "coupling [0, 3, 1] names robots 0 and 3: the plan has robots 0 to 2"},
      {{1, 1, 0}, "coupling [1, 1, 0] names robots 1 and 1"},
      {{0, 2, 3}, "coupling [0, 2, 3]: robot 2 has no step 3 (its trajectory has 4 states)"},
      {{0, 1, 2}, "coupling [0, 1, 2]: robot 1 has no step 2 (its trajectory has 3 states)"},
  };
  for (const auto& [bad, says] : badCouplings) {
    const std::string why = refusal({}, {bad});
    EXPECT_NE(why.find(says), std::string::npos) << why;
  }
  // Through the wire: the result decodes, and the client's check against its request refuses it.
  const auto type = cipher::findRobotType("unicycle_first_order_0_sphere");
  const std::vector<cipher::RobotTypePtr> types(3, type);
  cipher::Plan hostile = plan;
  hostile.execution->dependencies.push_back({2, 1, 1, 7});
  const auto got = receiveAll(outgoing(hostile, types), 60000);
  ASSERT_TRUE(got.has_value());
  ASSERT_TRUE(got->error.empty()) << got->error;
  ASSERT_TRUE(got->plan.execution.has_value());
  EXPECT_EQ(got->plan.execution->dependencies.size(), 4u);
  const std::string why = cipher::protocol::checkAgainstRequest(*got, types);
  EXPECT_NE(why.find("dependency [2, 1, 1, 7]: robot 1 has no state 7 to reach"), std::string::npos) << why;
  EXPECT_EQ(cipher::protocol::checkAgainstRequest(*receiveAll(outgoing(plan, types), 60000), types), "");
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

// ---- goal and yaw tolerances ----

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

}  // namespace

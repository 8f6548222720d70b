// The service against hostile or unlucky participants on the same domain: malformed samples,
// forged replies, foreign cancels, duplicate server ids, participants without readers, servers
// that disappear, oversized goals. Each test on its own DDS domain (160-179).

#include <gtest/gtest.h>
#include <signal.h>

#include <fastdds/rtps/participant/ParticipantDiscoveryInfo.h>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/topic/TopicDataType.hpp>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <fstream>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "cipher/client/client.hpp"
#include "cipher/protocol/convert.hpp"
#include "cipher/protocol/dds.hpp"
#include "cipher/protocol/endpoints.hpp"
#include "cipher/protocol/guarded.hpp"
#include "cipher/protocol/result_parts.hpp"
#include "cipher/server/server.hpp"
#include "dds_support.hpp"
#include "dds_test_helpers.hpp"

namespace {

namespace dds = eprosima::fastdds::dds;
namespace protocol = cipher::protocol;
namespace msg = cipher::msg;
using cipher::client::CancelOutcome;
using cipher::client::Client;
using cipher::client::GoalOptions;
using cipher::client::GoalResult;
using cipher::client::Millis;
using cipher::client::Outcome;
using cipher::testing::await;
using cipher::testing::clientOptions;
using cipher::testing::lanes;
using cipher::testing::request;
using cipher::testing::sealedProblem;
using cipher::testing::serverConfig;
using eprosima::fastrtps::rtps::SerializedPayload_t;
using Clock = std::chrono::steady_clock;
using Bytes = std::vector<std::uint8_t>;

// The CDR bytes (with encapsulation) of a sample, as its generated type writes them.
template <typename PubSub>
Bytes encode(typename PubSub::type sample) {
  PubSub type;
  SerializedPayload_t payload(type.getSerializedSizeProvider(&sample)());
  EXPECT_TRUE(type.serialize(&sample, &payload));
  return Bytes(payload.data, payload.data + payload.length);
}

// The one byte where two encodings differ (e.g. a bool set and not set); -1 when not exactly one.
long differingByte(const Bytes& a, const Bytes& b) {
  long at = -1;
  if (a.size() != b.size()) return -1;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i] == b[i]) continue;
    if (at >= 0) return -1;
    at = static_cast<long>(i);
  }
  return at;
}

// The encoding of `sample` with the byte of one bool (set through `setFlag`) made 2: the value
// that makes Fast CDR throw BadParamException, which the generated types do not catch.
template <typename PubSub, typename SetFlag>
Bytes withBadBool(typename PubSub::type sample, SetFlag setFlag) {
  setFlag(sample, false);
  const Bytes off = encode<PubSub>(sample);
  setFlag(sample, true);
  Bytes bad = encode<PubSub>(sample);
  const long at = differingByte(off, bad);
  EXPECT_GE(at, 0) << "the flag is not one byte of the encoding";
  if (at >= 0) bad[static_cast<std::size_t>(at)] = 2;
  return bad;
}

// A topic type that writes whatever bytes it is given: how a hostile participant sends samples
// no generated type would produce. Registered under a protocol type's name.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wnon-virtual-dtor"
class RawType final : public dds::TopicDataType {
 public:
  RawType(const std::string& name, bool keyed) {
    setName(name.c_str());
    m_typeSize = 70000;
    m_isGetKeyDefined = keyed;
  }
  bool serialize(void* data, SerializedPayload_t* payload) override {
    const auto& bytes = *static_cast<Bytes*>(data);
    if (bytes.size() > payload->max_size) return false;
    std::copy(bytes.begin(), bytes.end(), payload->data);
    payload->length = static_cast<std::uint32_t>(bytes.size());
    payload->encapsulation = CDR_LE;
    return true;
  }
  bool deserialize(SerializedPayload_t* payload, void* data) override {
    static_cast<Bytes*>(data)->assign(payload->data, payload->data + payload->length);
    return true;
  }
  std::function<uint32_t()> getSerializedSizeProvider(void* data) override {
    return [data] { return static_cast<std::uint32_t>(static_cast<Bytes*>(data)->size()); };
  }
  void* createData() override { return std::make_unique<Bytes>().release(); }
  void deleteData(void* data) override { std::unique_ptr<Bytes> owned(static_cast<Bytes*>(data)); }
  bool getKey(void* /*data*/, eprosima::fastrtps::rtps::InstanceHandle_t* handle, bool /*md5*/) override {
    for (std::size_t i = 0; i < 16; ++i) handle->value[i] = static_cast<std::uint8_t>(i + 1);
    return m_isGetKeyDefined;
  }
};
#pragma GCC diagnostic pop

// A hostile participant's transport: standard simple discovery (listening on the multicast
// group), so it finds clients as well as servers.
protocol::TransportOptions hostileTransport(int domain) {
  protocol::TransportOptions options = clientOptions(domain).transport;
  options.clientDiscovery = false;
  return options;
}

// A participant that writes raw bytes on protocol topics.
class RawWriter {
 public:
  explicit RawWriter(int domain) {
    protocol::TransportOptions options = hostileTransport(domain);
    participant_ = protocol::createParticipant(options, "hostile");
    publisher_ = participant_->create_publisher(dds::PUBLISHER_QOS_DEFAULT);
  }
  // Writes `bytes` on `topicName` (type `typeName`) once a reader matched (or 3 s passed); a
  // keyed (status) sample is written at once and kept on offer for readers that come later.
  void write(const char* topicName, const char* typeName, protocol::Role role, Bytes bytes,
             bool keyed = false) {
    dds::TypeSupport type(std::make_unique<RawType>(typeName, keyed).release());
    type.register_type(participant_.get());
    dds::Topic* topic = protocol::makeTopic(participant_.get(), topicName, typeName);
    dds::DataWriter* writer = publisher_->create_datawriter(topic, protocol::writerQos(publisher_, role));
    ASSERT_NE(writer, nullptr);
    const auto end = Clock::now() + std::chrono::seconds(3);
    dds::PublicationMatchedStatus status;
    while (!keyed && Clock::now() < end &&
           (writer->get_publication_matched_status(status), status.current_count == 0)) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    EXPECT_TRUE(keyed || status.current_count > 0) << "no reader of " << topicName << " matched";
    EXPECT_TRUE(writer->write(&bytes));
  }

 private:
  protocol::ParticipantPtr participant_;
  dds::Publisher* publisher_ = nullptr;
};

// A participant with the real protocol types that forges well-formed samples.
class Forger {
 public:
  explicit Forger(int domain) : endpoints_(hostileTransport(domain), "forger") {}
  template <typename Sample>
  void write(const char* topic, protocol::Role role, Sample sample, std::size_t readers = 1) {
    dds::DataWriter* writer = endpoints_.writer(topic, role);
    const auto end = Clock::now() + std::chrono::seconds(3);
    dds::PublicationMatchedStatus status;
    while (Clock::now() < end && (writer->get_publication_matched_status(status),
                                  status.current_count < static_cast<int>(readers))) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    EXPECT_TRUE(writer->write(&sample));
  }

 private:
  protocol::Endpoints endpoints_;
};

template <typename Predicate>
bool eventually(Predicate predicate, Millis timeout = Millis(5000)) {
  const auto end = Clock::now() + timeout;
  while (Clock::now() < end) {
    if (predicate()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return predicate();
}

msg::Goal wireGoal(const std::string& serverId, const std::string& clientId) {
  msg::Goal goal;
  goal.server_id(serverId);
  goal.client_id(clientId);
  goal.goal_id().uuid(protocol::newGoalId());
  goal.protocol_version(msg::PROTOCOL_VERSION);
  protocol::fillGoal(goal, request(5.0));
  goal.problem(protocol::toWire(lanes(1, 5.0)));
  return goal;
}

void setYawTolerance(msg::Goal& goal, bool on) {
  goal.has_yaw_tolerance(on);
}

// Servers "a" and "b" as child processes (so one can be stopped or killed).
struct ChildServerPair {
  explicit ChildServerPair(int domain, unsigned workers = 2)
      : a(CIPHER_SERVER_EXE, args(domain, "a", workers)), b(CIPHER_SERVER_EXE, args(domain, "b", workers)) {}
  static std::vector<std::string> args(int domain, const std::string& id, unsigned workers) {
    return cipher::testing::serverArgs(domain, id, CIPHER_PROFILES_FILE, "cipher_participant_udp",
                                       {"--workers", std::to_string(workers)});
  }
  bool started() const { return a.started() && b.started(); }
  cipher::testing::ChildServer a;
  cipher::testing::ChildServer b;
};

// Whether process `pid` is stopped (state T in /proc/PID/stat) within 2 s: a signal's stop is
// asynchronous.
bool stopped(pid_t pid) {
  return eventually(
      [&] {
        std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
        std::string line;
        std::getline(stat, line);
        const auto close = line.rfind(')');
        return close != std::string::npos && close + 2 < line.size() && line[close + 2] == 'T';
      },
      Millis(2000));
}

void expectPlans(Client& client) {
  ASSERT_TRUE(client.waitForServers(Millis(5000)));
  const GoalResult result = await(client.sendGoal(lanes(2, 5.0), request(5.0)));
  EXPECT_EQ(result.outcome, Outcome::Succeeded) << result.message;
}

TEST(Hardening, MalformedDecodeIsRefusedNotThrown) {
  // A bool byte of 2 makes Fast CDR throw BadParamException, which the generated type does not
  // catch; an enum beyond its last value decodes silently. Both are refused by the guarded type.
  msg::Goal goal = wireGoal("s", "c");
  const Bytes bad = withBadBool<msg::GoalPubSubType>(goal, setYawTolerance);
  goal.has_yaw_tolerance(false);
  const Bytes off = encode<msg::GoalPubSubType>(goal);
  msg::Goal out;
  std::string why;
  EXPECT_FALSE(protocol::decodeSample<msg::GoalPubSubType>(bad.data(), bad.size(), out, &why));
  EXPECT_FALSE(why.empty());
  EXPECT_TRUE(out.client_id().empty()) << "a refused sample is reset";
  EXPECT_TRUE(protocol::decodeSample<msg::GoalPubSubType>(off.data(), off.size(), out));

  msg::CancelResponse response;
  response.client_id("c");
  response.code(static_cast<msg::CancelCode>(77));
  const Bytes beyond = encode<msg::CancelResponsePubSubType>(response);
  msg::CancelResponse decoded;
  EXPECT_FALSE(
      protocol::decodeSample<msg::CancelResponsePubSubType>(beyond.data(), beyond.size(), decoded, &why));
  EXPECT_NE(why.find("code"), std::string::npos) << why;
  // Larger than the topic allows: refused before decoding.
  EXPECT_FALSE(protocol::decodeSample<msg::GoalPubSubType>(off.data(), off.size(), out, &why, 16));
}

TEST(Hardening, MalformedGoalIsDroppedAndTheServerKeepsServing) {
  cipher::server::Server server(serverConfig(160, "malformed-goal"));
  const Bytes bad = withBadBool<msg::GoalPubSubType>(wireGoal("malformed-goal", "victim"), setYawTolerance);
  RawWriter hostile(160);
  hostile.write(protocol::topics::kGoal, "cipher::msg::Goal", protocol::Role::Request, bad);
  EXPECT_TRUE(eventually([&] { return server.counters().malformed >= 1; }));
  Client client(clientOptions(160));
  expectPlans(client);
}

TEST(Hardening, MalformedStatusOnOfferDoesNotBlindClients) {
  cipher::server::Server server(serverConfig(161, "real"));
  msg::ServerStatus status;
  status.server_id("fake");
  status.workers(1000);
  const Bytes bad = withBadBool<msg::ServerStatusPubSubType>(
      status, [](msg::ServerStatus& s, bool on) { s.accepting(on); });
  RawWriter hostile(161);
  hostile.write(protocol::topics::kServerStatus, "cipher::msg::ServerStatus", protocol::Role::Status, bad,
                true);
  // A client that starts while the malformed sample is on offer still finds and uses the server.
  Client client(clientOptions(161));
  expectPlans(client);
  EXPECT_TRUE(eventually([&] { return client.malformedSamples() >= 1; }));
  for (const auto& s : client.servers()) EXPECT_EQ(s.id, "real");
}

TEST(Hardening, MalformedReplyDoesNotKillTheClient) {
  cipher::server::Server server(serverConfig(162, "reply"));
  Client client(clientOptions(162));
  ASSERT_TRUE(client.waitForServers(Millis(5000)));
  msg::GoalResponse response;
  response.client_id(client.id());
  response.server_id("reply");
  const Bytes bad = withBadBool<msg::GoalResponsePubSubType>(
      response, [](msg::GoalResponse& r, bool on) { r.accepted(on); });
  RawWriter hostile(162);
  hostile.write(protocol::topics::kGoalResponse, "cipher::msg::GoalResponse", protocol::Role::Reply, bad);
  EXPECT_TRUE(eventually([&] { return client.malformedSamples() >= 1; }));
  expectPlans(client);
}

TEST(Hardening, RepliesFromAnotherParticipantAreIgnored) {
  // One worker busy with a goal that runs to its deadline; ours waits in the queue while a
  // forger sends a SUCCEEDED result and an acceptance for it. The client keeps the real one.
  cipher::server::Server server(serverConfig(163, "busy", 1));
  Client client(clientOptions(163));
  ASSERT_TRUE(client.waitForServers(Millis(5000)));
  const auto blocker = client.sendGoal(sealedProblem(), request(1.5, "pp-rg-rrt"));
  const cipher::Problem problem = lanes(1, 5.0);
  const auto ours = client.sendGoal(problem, request(5.0));
  auto id = protocol::parseGoalId(ours.goalId());
  ASSERT_TRUE(id.has_value());

  protocol::OutgoingResult forged;
  forged.header.goal_id().uuid(*id);
  forged.header.server_id("busy");
  forged.header.status(msg::STATUS_SUCCEEDED);
  forged.header.planner("forged");
  forged.header.dt(0.1);
  protocol::ResultSplitter splitter;
  const std::size_t parts = splitter.encode(forged, client.id());
  Forger forger(163);
  for (std::size_t i = 0; i < parts; ++i) {
    msg::ResultPart part;
    splitter.fill(i, part);
    forger.write(protocol::topics::kResult, protocol::Role::Result, part);
  }
  EXPECT_TRUE(eventually([&] { return client.unexpectedSamples() >= 1; }));
  const GoalResult result = await(ours);
  ASSERT_EQ(result.outcome, Outcome::Succeeded) << result.message;
  EXPECT_NE(result.plan.planner, "forged");
  EXPECT_EQ(result.plan.result.size(), 1u);
  await(blocker);
}

TEST(Hardening, UnrequestedHugeResultPartsAreNotBuffered) {
  cipher::server::Server server(serverConfig(164, "parts"));
  Client client(clientOptions(164));
  ASSERT_TRUE(client.waitForServers(Millis(5000)));
  msg::ResultPart part;
  part.client_id(client.id());
  part.goal_id().uuid(protocol::newGoalId());
  part.server_id("parts");
  part.part(0);
  part.parts(70000);
  part.total_bytes(4000000000U);
  part.data(std::vector<std::uint8_t>(1000, 7));
  Forger forger(164);
  forger.write(protocol::topics::kResult, protocol::Role::Result, part);
  EXPECT_TRUE(eventually([&] { return client.unexpectedSamples() >= 1; }));
  expectPlans(client);

  // The receiver itself bounds what a first part may announce.
  cipher::protocol::ResultReceiver::Limits limits;
  limits.maxResultBytes = 1 << 20;
  cipher::protocol::ResultReceiver receiver(limits);
  EXPECT_THROW(receiver.add(part), std::runtime_error);
  EXPECT_EQ(receiver.partial(), 0u);
}

TEST(Hardening, WildcardClientIdsAreRefused) {
  EXPECT_THROW(
      {
        cipher::client::ClientOptions options = clientOptions(165);
        options.clientId = "*";
        Client client(options);
      },
      std::invalid_argument);
  cipher::server::Server server(serverConfig(165, "wild"));
  Client bystander(clientOptions(165));
  ASSERT_TRUE(bystander.waitForServers(Millis(5000)));
  Forger forger(165);
  forger.write(protocol::topics::kGoal, protocol::Role::Request, wireGoal("wild", "*"));
  EXPECT_TRUE(eventually([&] { return server.counters().rejected >= 1; }));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  EXPECT_EQ(server.counters().completed, 0u) << "a goal routed to every client was planned";
  EXPECT_EQ(bystander.foreignSamples(), 0u);
}

TEST(Hardening, OnlyTheOwnerMayCancelOrFetch) {
  cipher::server::Server server(serverConfig(166, "owner"));
  Client owner(clientOptions(166));
  Client other(clientOptions(166));
  ASSERT_TRUE(owner.waitForServers(Millis(5000)));
  ASSERT_TRUE(other.waitForServers(Millis(5000)));
  const auto handle = owner.sendGoal(sealedProblem(), request(20.0, "pp-rg-rrt"));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  EXPECT_EQ(other.cancel(handle.goalId(), "owner"), CancelOutcome::NotOwner);
  EXPECT_EQ(other.cancel(handle.goalId()), CancelOutcome::NotOwner) << "broadcast cancel";
  EXPECT_TRUE(handle.cancel());
  const GoalResult result = await(handle, Millis(5000));
  EXPECT_EQ(result.outcome, Outcome::Canceled) << result.message;
  const auto refetched = other.fetchResult(handle.goalId(), "owner");
  ASSERT_TRUE(refetched.has_value());
  EXPECT_EQ(refetched->errorCode, "not_owner");
  EXPECT_EQ(other.cancel(handle.goalId(), "owner"), CancelOutcome::NotOwner);
  const auto mine = owner.fetchResult(handle.goalId(), "owner");
  ASSERT_TRUE(mine.has_value());
  EXPECT_EQ(mine->outcome, Outcome::Canceled);
}

TEST(Hardening, ASecondServerWithATakenIdRefusesToStart) {
  cipher::server::Server first(serverConfig(167, "unique"));
  try {
    cipher::server::Server second(serverConfig(167, "unique"));
    FAIL() << "two servers run with the id 'unique'";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("taken"), std::string::npos) << e.what();
  }
  cipher::server::Server other(serverConfig(167, "unique-2"));
  Client client(clientOptions(167));
  ASSERT_TRUE(client.waitForServers(Millis(5000), 2));
}

TEST(Hardening, GoalsFromAParticipantWithoutReadersDoNotBlockOthers) {
  cipher::server::Server server(serverConfig(168, "hol"));
  Forger noReaders(168);
  for (int i = 0; i < 10; ++i) {
    noReaders.write(protocol::topics::kGoal, protocol::Role::Request,
                    wireGoal("hol", "deaf-" + std::to_string(i)));
  }
  Client client(clientOptions(168));
  ASSERT_TRUE(client.waitForServers(Millis(5000)));
  const auto started = Clock::now();
  const GoalResult result = await(client.sendGoal(lanes(1, 5.0), request(5.0)), Millis(30000));
  const double seconds = std::chrono::duration<double>(Clock::now() - started).count();
  EXPECT_EQ(result.outcome, Outcome::Succeeded) << result.message;
  // Each deaf goal used to hold the request thread for client_match_timeout_s (2 s): ~20 s.
  EXPECT_LT(seconds, 4.0);
}

TEST(Hardening, AGoalSentAgainIsAnsweredAgainAndPlannedOnce) {
  // A client whose GoalResponse was lost (sent before the server had matched its readers) sends
  // the goal once more: its owner gets the acceptance again, and the goal is planned once.
  cipher::server::ServerConfig config = serverConfig(177, "again");
  config.clientMatchTimeoutS = 0.2;  // to a sender without readers the response goes out, lost
  cipher::server::Server server(config);
  protocol::Endpoints sender(clientOptions(177).transport, "sender");
  dds::DataWriter* goals = sender.writer(protocol::topics::kGoal, protocol::Role::Request);
  ASSERT_TRUE(eventually([&] {
    dds::PublicationMatchedStatus status;
    goals->get_publication_matched_status(status);
    return status.current_count > 0;
  }));
  msg::Goal goal = wireGoal("again", "sender-1");
  ASSERT_TRUE(goals->write(&goal));
  ASSERT_TRUE(eventually([&] { return server.counters().completed == 1; }, Millis(10000)));

  dds::DataReader* responses = sender.reader(sender.routedTopic(protocol::topics::kGoalResponse, "sender-1"),
                                             protocol::Role::Reply, nullptr);
  ASSERT_TRUE(eventually([&] {
    dds::SubscriptionMatchedStatus status;
    responses->get_subscription_matched_status(status);
    return status.current_count > 0;
  }));
  std::this_thread::sleep_for(std::chrono::milliseconds(500));  // the server matches us too
  ASSERT_TRUE(goals->write(&goal));                             // the same goal id again
  protocol::MalformedSamples malformed;
  msg::GoalResponse response;
  dds::SampleInfo info;
  bool answered = false;
  ASSERT_TRUE(eventually(
      [&] {
        while (protocol::takeNext(responses, response, info, malformed) == protocol::Taken::Sample) {
          if (info.valid_data && response.goal_id().uuid() == goal.goal_id().uuid()) answered = true;
        }
        return answered;
      },
      Millis(5000)));
  EXPECT_TRUE(response.accepted()) << response.message();
  EXPECT_EQ(response.error_code(), msg::ERROR_NONE);
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  EXPECT_EQ(server.counters().completed, 1u) << "the repeated goal was planned again";
  EXPECT_EQ(server.counters().rejected, 0u);
  // Another participant with the same goal id is still refused (DUPLICATE_GOAL_ID).
  Forger other(177);
  other.write(protocol::topics::kGoal, protocol::Role::Request, goal);
  EXPECT_TRUE(eventually([&] { return server.counters().rejected == 1; }));
  EXPECT_EQ(server.counters().completed, 1u);
}

TEST(Hardening, OversizedGoalsAreRefusedWithATypedError) {
  cipher::server::Server server(serverConfig(169, "big"));
  Client client(clientOptions(169));
  ASSERT_TRUE(client.waitForServers(Millis(5000)));
  cipher::Problem problem = lanes(1, 5.0);
  problem.workspace.max = Eigen::Vector2d(4000, 4000);
  for (int i = 0; i < 3000; ++i) {
    cipher::Box box;
    box.center = Eigen::Vector2d(100 + (i % 60) * 60, 100 + (i / 60) * 60);
    box.size = Eigen::Vector2d(1, 1);
    problem.workspace.obstacles.push_back(box);
  }
  const GoalResult result = await(client.sendGoal(problem, request(5.0)), Millis(5000));
  EXPECT_EQ(result.outcome, Outcome::Rejected);
  EXPECT_EQ(result.errorCode, "limit_exceeded");
  EXPECT_EQ(result.errorField, "problem");
  EXPECT_TRUE(result.badInput);
}

TEST(Hardening, AHugeWorkspaceIsRefusedNotPlannedIntoBadAlloc) {
  cipher::server::Server server(serverConfig(170, "huge"));
  Client client(clientOptions(170));
  ASSERT_TRUE(client.waitForServers(Millis(5000)));
  cipher::Problem problem = lanes(2, 5.0);
  problem.workspace.max = Eigen::Vector2d(10000, 10000);
  const GoalResult result = await(client.sendGoal(problem, request(2.0)), Millis(10000));
  EXPECT_EQ(result.outcome, Outcome::Rejected) << result.message;
  EXPECT_EQ(result.errorCode, "limit_exceeded");
  EXPECT_EQ(result.errorField, "environment");
}

TEST(Hardening, AnEnormousTimeLimitDoesNotOverflow) {
  cipher::server::Server server(serverConfig(171, "forever"));
  Client client(clientOptions(171));
  ASSERT_TRUE(client.waitForServers(Millis(5000)));
  const GoalResult result = await(client.sendGoal(lanes(2, 5.0), request(1e10)), Millis(30000));
  EXPECT_EQ(result.outcome, Outcome::Succeeded) << result.message;
}

TEST(Hardening, AGoalMovesToAnotherServerWhenItsServerHangs) {
  // Server a is stopped (SIGSTOP) after it was discovered: it never answers. The goal goes to b.
  ChildServerPair servers(172);
  ASSERT_TRUE(servers.started());
  Client client(clientOptions(172));
  ASSERT_TRUE(client.waitForServers(Millis(8000), 2));
  servers.a.signal(SIGSTOP);
  ASSERT_TRUE(stopped(servers.a.pid())) << "server a did not stop";
  GoalOptions options;
  options.serverId = "a";
  options.responseTimeout = Millis(1500);
  std::vector<std::string> moves;
  std::mutex mutex;
  options.onResubmit = [&](const std::string& from, const std::string& to, const std::string&) {
    std::lock_guard<std::mutex> lock(mutex);
    moves.push_back(from + "->" + to);
  };
  const cipher::Problem problem = lanes(2, 5.0);
  const GoalResult result = await(client.sendGoal(problem, request(5.0), {}, options), Millis(20000));
  servers.a.signal(SIGCONT);
  ASSERT_EQ(result.outcome, Outcome::Succeeded) << result.message;
  EXPECT_EQ(result.serverId, "b");
  ASSERT_EQ(result.resubmittedFrom.size(), 1u);
  EXPECT_EQ(result.resubmittedFrom[0], "a");
  std::lock_guard<std::mutex> lock(mutex);
  ASSERT_EQ(moves.size(), 1u);
  EXPECT_EQ(moves[0], "a->b");
}

TEST(Hardening, AGoalMovesToAnotherServerWhenItsServerIsKilled) {
  ChildServerPair servers(173, 1);
  ASSERT_TRUE(servers.started());
  Client client(clientOptions(173));
  ASSERT_TRUE(client.waitForServers(Millis(8000), 2));
  GoalOptions onA;
  onA.serverId = "a";
  onA.resubmit = false;
  // a's only worker is busy until its deadline; our goal waits in a's queue when a is killed.
  const auto blocker = client.sendGoal(sealedProblem(), request(10.0, "pp-rg-rrt"), {}, onA);
  GoalOptions options;
  options.serverId = "a";
  const auto handle = client.sendGoal(lanes(2, 5.0), request(5.0), {}, options);
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  servers.a.signal(SIGKILL);
  const GoalResult result = await(handle, Millis(20000));
  ASSERT_EQ(result.outcome, Outcome::Succeeded) << result.message;
  EXPECT_EQ(result.serverId, "b");
  ASSERT_EQ(result.resubmittedFrom.size(), 1u);
  const GoalResult lost = await(blocker, Millis(20000));
  EXPECT_EQ(lost.outcome, Outcome::TransportError) << "resubmit = false: reported lost";
}

// Counts the remote participants a participant has discovered, by name.
class DiscoveredNames : public dds::DomainParticipantListener {
 public:
  void on_participant_discovery(dds::DomainParticipant* /*participant*/,
                                eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override {
    if (info.status != eprosima::fastrtps::rtps::ParticipantDiscoveryInfo::DISCOVERED_PARTICIPANT) return;
    std::lock_guard<std::mutex> lock(mutex_);
    names_.insert(info.info.m_participantName.to_string());
  }
  bool has(const std::string& name) const {
    std::lock_guard<std::mutex> lock(mutex_);
    return names_.count(name) != 0;
  }

 private:
  mutable std::mutex mutex_;
  std::set<std::string> names_;
};

TEST(Hardening, ClientsDiscoverServersButNotOneAnother) {
  // N clients starting together cost N discoveries, not N^2: a client announces itself to the
  // multicast group where servers listen but does not listen there itself.
  constexpr int kDomain = 174;
  protocol::TransportOptions serverSide = hostileTransport(kDomain);  // standard simple discovery
  protocol::TransportOptions clientSide = clientOptions(kDomain).transport;
  ASSERT_TRUE(clientSide.clientDiscovery) << "clients announce to servers only by default";
  DiscoveredNames atServer, atFirst, atSecond;
  const auto server = protocol::createParticipant(serverSide, "server-side", &atServer);
  const auto first = protocol::createParticipant(clientSide, "client-1", &atFirst);
  const auto second = protocol::createParticipant(clientSide, "client-2", &atSecond);
  EXPECT_TRUE(
      eventually([&] { return atFirst.has("server-side") && atSecond.has("server-side"); }, Millis(5000)));
  EXPECT_TRUE(eventually([&] { return atServer.has("client-1") && atServer.has("client-2"); }, Millis(5000)));
  // Several announcement periods (1 s) later the clients still do not know each other.
  std::this_thread::sleep_for(std::chrono::milliseconds(2500));
  EXPECT_FALSE(atFirst.has("client-2"));
  EXPECT_FALSE(atSecond.has("client-1"));
}

TEST(Hardening, ClientsAndServersDefaultToUdp) {
  // Shared memory is opt-in: a storm of shared-memory clients left Fast DDS 2.9 servers with a
  // dead shared-memory input (server/README.md, "Load").
  const cipher::client::ClientOptions client;
  EXPECT_TRUE(client.transport.udpOnly);
  EXPECT_EQ(client.transport.participantProfile, "cipher_participant_udp");
  const cipher::server::ServerConfig server;
  EXPECT_EQ(server.participantProfile, "cipher_participant_udp");
}

TEST(Hardening, ParticipantsFindAFreePortAmongMoreThanAHundredOnAHost) {
  // 100 clients and a server on one host: Fast DDS's default 100 port mutations left the last
  // client without a metatraffic port in range, and it never heard of any server.
  const auto participant = protocol::createParticipant(clientOptions(176).transport, "ports");
  EXPECT_GE(participant->get_qos().wire_protocol().builtin.mutation_tries, 1000U);
}

TEST(Hardening, WritersLeaveRouteFilteringToTheReaders) {
  // Fast DDS 2.9 evaluates writer-side filters on a map that discovery changes without the
  // writer's lock: a server writing feedback while 100 clients came and went crashed in
  // ReaderFilterCollection::update_filter_info. Every writer of every role, from the profiles
  // file (which cannot express this setting) as from the built-in defaults, filters nothing.
  const auto participant = protocol::createParticipant(clientOptions(175).transport, "qos");
  dds::Publisher* publisher = participant->create_publisher(dds::PUBLISHER_QOS_DEFAULT);
  ASSERT_NE(publisher, nullptr);
  for (protocol::Role role : {protocol::Role::Request, protocol::Role::Reply, protocol::Role::Feedback,
                              protocol::Role::Result, protocol::Role::Status}) {
    const dds::DataWriterQos qos = protocol::writerQos(publisher, role);
    EXPECT_EQ(qos.writer_resource_limits().reader_filters_allocation.maximum, 0U)
        << "role " << static_cast<int>(role);
  }
  participant->delete_publisher(publisher);
}

}  // namespace

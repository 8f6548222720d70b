// DDS-Security end to end (docs/SECURITY.md): identities made by
// scripts/security/make-identities.sh, secure servers and clients in this process, and
// participants that must be refused. Each test on its own DDS domain (200-219).

#include <gtest/gtest.h>
#include <stdlib.h>
#include <sys/wait.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <set>
#include <string>
#include <thread>

#include <cipher/msg/cipher_planning.h>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include "cipher/client/client.hpp"
#include "cipher/protocol/dds.hpp"
#include "cipher/protocol/endpoints.hpp"
#include "cipher/protocol/security.hpp"
#include "cipher/server/config.hpp"
#include "cipher/server/server.hpp"
#include "cipher/validate/validate.hpp"
#include "dds_support.hpp"
#include "dds_test_helpers.hpp"

// LeakSanitizer (ASan build): Debian's libfastrtps 2.9 PKI-DH plugin leaks the OpenSSL objects of
// a remote certificate it loaded in a handshake that then fails or is repeated
// (PKIDH::begin_handshake_reply; seen with a peer from another CA and with peers that leave).
// Cipher never calls OpenSSL itself, so leaks allocated inside libcrypto are the library's; every
// other leak is still reported. LSan calls this hook; other builds ignore it.
extern "C" const char* __lsan_default_suppressions();
extern "C" const char* __lsan_default_suppressions() {
  return "leak:libcrypto.so\n";
}

namespace {

namespace fs = std::filesystem;
namespace dds = eprosima::fastdds::dds;
namespace protocol = cipher::protocol;
namespace topics = cipher::protocol::topics;
using cipher::client::Client;
using cipher::client::ClientOptions;
using cipher::client::GoalResult;
using cipher::client::Millis;
using cipher::client::Outcome;
using cipher::protocol::Role;
using Clock = std::chrono::steady_clock;

int runScript(const std::string& args) {
  const std::string command = "bash " CIPHER_MAKE_IDENTITIES " " + args + " >/dev/null 2>&1";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// Two identity sets made once per test process: `trusted` (the server, server-2, client-a,
// client-b, ops) and
// `foreign` (its own CA: intruder).
class Security : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    std::string pattern = (fs::temp_directory_path() / "cipher-security-XXXXXX").string();
    ASSERT_NE(mkdtemp(pattern.data()), nullptr);
    root_ = pattern;
    ASSERT_EQ(runScript(trusted() + " client-a client-b ops server-2"), 0);
    ASSERT_EQ(runScript(foreign() + " intruder"), 0);
  }
  static void TearDownTestSuite() {
    std::error_code ec;
    fs::remove_all(root_, ec);
  }

  static std::string trusted() { return root_ + "/trusted"; }
  static std::string foreign() { return root_ + "/foreign"; }
  static std::string identity(const std::string& set, const std::string& name) { return set + "/" + name; }

  static cipher::server::ServerConfig serverConfig(int domain, const std::string& id,
                                                   const std::string& securityDir) {
    cipher::server::ServerConfig config;
    config.domain = domain;
    config.serverId = id;
    config.workers = 1;
    config.profilesFile = CIPHER_PROFILES_FILE;
    config.participantProfile = "cipher_participant_udp";
    config.shutdownGraceS = 0.5;
    config.statusPeriodS = 0.5;
    config.securityDir = securityDir;
    return config;
  }

  static protocol::TransportOptions transport(int domain, const std::string& securityDir) {
    protocol::TransportOptions options;
    options.domain = domain;
    options.profilesFile = CIPHER_PROFILES_FILE;
    options.participantProfile = "cipher_participant_udp";
    options.securityDir = securityDir;
    return options;
  }

  static ClientOptions clientOptions(int domain, const std::string& securityDir) {
    ClientOptions options;
    options.transport = transport(domain, securityDir);
    options.transport.clientDiscovery = true;
    return options;
  }

  static std::string root_;
};

std::string Security::root_;

cipher::PlanRequest request() {
  cipher::PlanRequest r;
  r.planner = "decoupled-rrt";
  r.timeLimitS = 10.0;
  r.seed = 3;
  return r;
}

GoalResult planThrough(Client& client, const cipher::Problem& problem) {
  auto future = client.sendGoal(problem, request()).result();
  if (future.wait_for(std::chrono::seconds(30)) != std::future_status::ready) {
    ADD_FAILURE() << "no result within 30 s";
    return {};
  }
  return future.get();
}

void expectSolved(const cipher::Problem& problem, const GoalResult& result) {
  ASSERT_EQ(result.outcome, Outcome::Succeeded) << result.message;
  ASSERT_EQ(result.plan.result.size(), problem.robots.size());
  const auto report = cipher::validatePlan(problem, result.plan);
  EXPECT_TRUE(report.valid()) << (report.valid() ? "" : report.violations.front().message);
}

bool eventually(const std::function<bool()>& condition, Millis timeout) {
  const auto giveUp = Clock::now() + timeout;
  while (Clock::now() < giveUp) {
    if (condition()) return true;
    std::this_thread::sleep_for(Millis(20));
  }
  return condition();
}

// Counts the ServerStatus samples and matched writers of a status reader.
struct StatusCounter : dds::DataReaderListener {
  std::atomic<int> samples{0};
  std::atomic<int> matched{0};
  void on_data_available(dds::DataReader* reader) override {
    cipher::msg::ServerStatus status;
    dds::SampleInfo info;
    while (reader->take_next_sample(&status, &info) == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      ++samples;
    }
  }
  void on_subscription_matched(dds::DataReader* /*reader*/,
                               const dds::SubscriptionMatchedStatus& status) override {
    matched = status.current_count;
  }
};

TEST_F(Security, ScriptRefusesAFolderThatIsNotEmpty) {
  EXPECT_EQ(runScript(trusted() + " someone"), 2);
  EXPECT_FALSE(fs::exists(trusted() + "/someone"));
  EXPECT_EQ(runScript(root_ + "/bad-name 'a b'"), 2);
  for (const char* name : {"server", "server-2", "client-a"}) {
    for (const char* file : {"cert.pem", "key.pem", "ca.pem", "governance.p7s", "permissions.p7s"}) {
      EXPECT_TRUE(fs::is_regular_file(identity(trusted(), name) + "/" + file)) << name << "/" << file;
    }
  }
}

TEST_F(Security, FilesAreCheckedAndMissingOnesNamed) {
  const auto files = protocol::securityFiles(identity(trusted(), "client-a"));
  EXPECT_EQ(fs::path(files.certificate).filename(), "cert.pem");
  EXPECT_TRUE(fs::path(files.privateKey).is_absolute());

  dds::DomainParticipantQos qos;
  protocol::applySecurity(qos, identity(trusted(), "client-a"));
  const auto* auth =
      eprosima::fastrtps::rtps::PropertyPolicyHelper::find_property(qos.properties(), "dds.sec.auth.plugin");
  ASSERT_NE(auth, nullptr);
  EXPECT_EQ(*auth, "builtin.PKI-DH");
  const auto* key = eprosima::fastrtps::rtps::PropertyPolicyHelper::find_property(
      qos.properties(), "dds.sec.auth.builtin.PKI-DH.private_key");
  ASSERT_NE(key, nullptr);
  EXPECT_EQ(*key, "file://" + files.privateKey);
  // Applying twice does not duplicate properties.
  protocol::applySecurity(qos, identity(trusted(), "client-a"));
  EXPECT_EQ(
      eprosima::fastrtps::rtps::PropertyPolicyHelper::length(qos.properties()),
      eprosima::fastrtps::rtps::PropertyPolicyHelper::length(dds::DomainParticipantQos().properties()) + 9);

  const std::string partial = root_ + "/partial";
  fs::create_directories(partial);
  for (const char* file : {"cert.pem", "ca.pem", "governance.p7s", "permissions.p7s"}) {
    fs::copy_file(identity(trusted(), "client-a") + "/" + file, partial + "/" + file);
  }
  try {
    protocol::securityFiles(partial);
    ADD_FAILURE() << "no exception for a folder without key.pem";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("key.pem"), std::string::npos) << e.what();
  }
  EXPECT_THROW(protocol::securityFiles(root_ + "/nonexistent"), std::runtime_error);
  EXPECT_THROW(protocol::createParticipant(transport(219, partial), "partial"), std::runtime_error);
}

TEST_F(Security, ServerConfigResolvesTheFolderLikeProfiles) {
  const std::string yaml = root_ + "/server.yaml";
  std::ofstream(yaml) << "security: trusted/server\n";
  EXPECT_EQ(cipher::server::loadServerConfig(yaml).securityDir, trusted() + "/server");
  std::ofstream(yaml) << "security: /abs/server\n";
  EXPECT_EQ(cipher::server::loadServerConfig(yaml).securityDir, "/abs/server");
  std::ofstream(yaml) << "domain: 3\n";
  EXPECT_EQ(cipher::server::loadServerConfig(yaml).securityDir, "");
}

TEST_F(Security, SecureClientPlansThroughSecureServer) {
  cipher::server::Server server(serverConfig(200, "secure", identity(trusted(), "server")));
  Client client(clientOptions(200, identity(trusted(), "client-a")));
  ASSERT_TRUE(client.waitForServers(Millis(15000)));
  ASSERT_EQ(client.servers().size(), 1u);
  EXPECT_EQ(client.servers()[0].id, "secure");
  // The client's readers are content-filtered topics (cipher/result/route/<id>, ...): access
  // control checks the underlying topic, so results arrive.
  const cipher::Problem problem = cipher::testing::lanes(2, 10.0);
  const GoalResult result = planThrough(client, problem);
  expectSolved(problem, result);
  EXPECT_EQ(result.serverId, "secure");
  EXPECT_EQ(client.foreignSamples(), 0u);
}

TEST_F(Security, GoalsBelongToIdentitiesAndAdminsMayActOnAny) {
  cipher::server::ServerConfig config = serverConfig(210, "owners", identity(trusted(), "server"));
  config.admins = {"ops"};
  cipher::server::Server server(config);
  Client alice(clientOptions(210, identity(trusted(), "client-a")));
  Client aliceAgain(clientOptions(210, identity(trusted(), "client-a")));  // another process, same identity
  Client bob(clientOptions(210, identity(trusted(), "client-b")));
  Client ops(clientOptions(210, identity(trusted(), "ops")));
  for (Client* c : {&alice, &aliceAgain, &bob, &ops}) ASSERT_TRUE(c->waitForServers(Millis(15000)));
  cipher::PlanRequest sealed;
  sealed.planner = "decoupled-rrt";
  sealed.timeLimitS = 30.0;
  const auto first = alice.sendGoal(cipher::testing::sealedProblem(), sealed);
  const auto second = alice.sendGoal(cipher::testing::sealedProblem(), sealed);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  EXPECT_EQ(bob.cancel(first.goalId(), "owners"), cipher::client::CancelOutcome::NotOwner);
  EXPECT_EQ(aliceAgain.cancel(first.goalId(), "owners"), cipher::client::CancelOutcome::Accepted);
  EXPECT_EQ(ops.cancel(second.goalId(), "owners"), cipher::client::CancelOutcome::Accepted);
  EXPECT_EQ(cipher::testing::await(first, Millis(5000)).outcome, cipher::client::Outcome::Canceled);
  EXPECT_EQ(cipher::testing::await(second, Millis(5000)).outcome, cipher::client::Outcome::Canceled);
  const auto refused = bob.fetchResult(first.goalId(), "owners");
  ASSERT_TRUE(refused.has_value());
  EXPECT_EQ(refused->errorCode, "not_owner");
  const auto again = aliceAgain.fetchResult(first.goalId(), "owners");
  ASSERT_TRUE(again.has_value());
  EXPECT_EQ(again->outcome, cipher::client::Outcome::Canceled);
}

// With DDS-Security a plan is continued only by its identity (another process of it) or an
// admin: a replan by id from another identity is refused (domain 212).
TEST_F(Security, OnlyThePlansIdentityMayReplanIt) {
  cipher::server::Server server(serverConfig(212, "keeper", identity(trusted(), "server")));
  Client alice(clientOptions(212, identity(trusted(), "client-a")));
  Client aliceAgain(clientOptions(212, identity(trusted(), "client-a")));
  Client bob(clientOptions(212, identity(trusted(), "client-b")));
  for (Client* c : {&alice, &aliceAgain, &bob}) ASSERT_TRUE(c->waitForServers(Millis(15000)));
  const cipher::Problem problem = cipher::testing::lanes(2, 10.0);
  const GoalResult first = planThrough(alice, problem);
  expectSolved(problem, first);
  cipher::client::ReplanGoal replan;
  replan.basedOn = first.goalId;
  replan.input.t0 = 1.0;
  replan.input.goals[0] = problem.robots[0].start;
  cipher::client::GoalOptions options;
  options.serverId = "keeper";
  cipher::PlanRequest replanRequest;
  replanRequest.timeLimitS = 10.0;
  const GoalResult refused =
      cipher::testing::await(bob.sendReplan(problem, replan, replanRequest, {}, options));
  EXPECT_EQ(refused.outcome, cipher::client::Outcome::Rejected);
  EXPECT_EQ(refused.errorCode, "not_owner");
  EXPECT_EQ(refused.errorField, "replan.based_on");
  const GoalResult continued =
      cipher::testing::await(aliceAgain.sendReplan(problem, replan, replanRequest, {}, options));
  EXPECT_EQ(continued.outcome, cipher::client::Outcome::Succeeded) << continued.message;
  ASSERT_TRUE(continued.plan.continuation.has_value());
  EXPECT_EQ(continued.plan.continuation->basedOn, first.goalId);
}

TEST_F(Security, SecondServerIdentityServesToo) {
  cipher::server::Server first(serverConfig(206, "first", identity(trusted(), "server")));
  cipher::server::Server second(serverConfig(206, "second", identity(trusted(), "server-2")));
  Client client(clientOptions(206, identity(trusted(), "client-a")));
  ASSERT_TRUE(client.waitForServers(Millis(15000), 2));
  const cipher::Problem problem = cipher::testing::lanes(2, 10.0);
  for (int i = 0; i < 4; ++i) expectSolved(problem, planThrough(client, problem));
  EXPECT_EQ(first.counters().completed + second.counters().completed, 4u);
}

TEST_F(Security, UnauthenticatedParticipantSeesNoServerAndNoData) {
  cipher::server::Server server(serverConfig(207, "guarded", identity(trusted(), "server")));
  // Positive control: a trusted client finds the server in this domain.
  Client trustedClient(clientOptions(207, identity(trusted(), "client-a")));
  ASSERT_TRUE(trustedClient.waitForServers(Millis(15000)));

  Client plain(clientOptions(207, ""));
  EXPECT_FALSE(plain.waitForServers(Millis(3000)));
  EXPECT_TRUE(plain.servers().empty());

  // Raw plain endpoints: the TRANSIENT_LOCAL status reader gets nothing, the goal writer matches
  // no reader.
  protocol::Endpoints endpoints(transport(207, ""), "plain-probe");
  StatusCounter listener;
  endpoints.reader(endpoints.topic(topics::kServerStatus), Role::Status, &listener);
  dds::DataWriter* goals = endpoints.writer(topics::kGoal, Role::Request);
  std::this_thread::sleep_for(Millis(2500));
  EXPECT_EQ(listener.samples.load(), 0);
  EXPECT_EQ(listener.matched.load(), 0);
  dds::PublicationMatchedStatus status;
  ASSERT_EQ(goals->get_publication_matched_status(status),
            eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK);
  EXPECT_EQ(status.total_count, 0);
  EXPECT_EQ(server.counters().completed + server.counters().rejected, 0u);
}

// Whether this participant may create a writer (reader) on a protocol topic. Each check uses
// the one topic object of its name (Fast DDS refuses a second create_topic of the same name),
// so a refusal can only come from access control.
class Probe {
 public:
  explicit Probe(const protocol::TransportOptions& options, const std::string& name)
      : endpoints_(options, name) {
    auto* participant = endpoints_.participant();
    publisher_ = participant->create_publisher(dds::PUBLISHER_QOS_DEFAULT);
    subscriber_ = participant->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT);
  }

  bool canWrite(const char* name, Role role) {
    dds::DataWriter* writer =
        publisher_->create_datawriter(topic(name), protocol::writerQos(publisher_, role));
    if (writer == nullptr) return false;
    EXPECT_EQ(publisher_->delete_datawriter(writer), eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK);
    return true;
  }
  /// On the topic itself, or (route non-empty) on its content-filtered topic for `route`.
  bool canRead(const char* name, Role role, const std::string& route = {}) {
    dds::TopicDescription* description = topic(name);
    if (!route.empty()) {
      const std::string filtered = std::string(name) + "/route/" + route;
      description = endpoints_.participant()->lookup_topicdescription(filtered);
      if (description == nullptr)
        description = protocol::makeRoutedTopic(endpoints_.participant(), topic(name), route);
    }
    dds::DataReader* reader =
        subscriber_->create_datareader(description, protocol::readerQos(subscriber_, role));
    if (reader == nullptr) return false;
    EXPECT_EQ(subscriber_->delete_datareader(reader), eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK);
    return true;
  }

  /// Whether a writer or a reader can be created on a topic `name` of the type of protocol topic
  /// `like` (false also when the topic itself cannot be created).
  bool canUseOtherTopic(const std::string& name, const char* like) {
    const std::string type = topic(like)->get_type_name();
    dds::Topic* other = endpoints_.participant()->create_topic(name, type, dds::TOPIC_QOS_DEFAULT);
    if (other == nullptr) return false;
    dds::DataWriter* writer = publisher_->create_datawriter(other, dds::DATAWRITER_QOS_DEFAULT);
    dds::DataReader* reader = subscriber_->create_datareader(other, dds::DATAREADER_QOS_DEFAULT);
    const bool any = writer != nullptr || reader != nullptr;
    if (writer != nullptr) publisher_->delete_datawriter(writer);
    if (reader != nullptr) subscriber_->delete_datareader(reader);
    endpoints_.participant()->delete_topic(other);
    return any;
  }

 private:
  dds::Topic* topic(const char* name) {
    if (auto* found = endpoints_.participant()->lookup_topicdescription(name))
      return static_cast<dds::Topic*>(found);
    return endpoints_.topic(name);
  }

  protocol::Endpoints endpoints_;
  dds::Publisher* publisher_ = nullptr;
  dds::Subscriber* subscriber_ = nullptr;
};

TEST_F(Security, ClientIdentityCannotWriteRepliesNorReadRequests) {
  Probe client(transport(208, identity(trusted(), "client-a")), "client-probe");
  // What a client may do: ask, and read replies (filtered to its route) and the status.
  EXPECT_TRUE(client.canWrite(topics::kGoal, Role::Request));
  EXPECT_TRUE(client.canWrite(topics::kCancelRequest, Role::Request));
  EXPECT_TRUE(client.canWrite(topics::kResultRequest, Role::Request));
  EXPECT_TRUE(client.canRead(topics::kResult, Role::Result, "probe"));
  EXPECT_TRUE(client.canRead(topics::kGoalResponse, Role::Reply, "probe"));
  EXPECT_TRUE(client.canRead(topics::kServerStatus, Role::Status));
  // What it may not: publish a reply or a server status, read requests (plain or filtered).
  EXPECT_FALSE(client.canWrite(topics::kResult, Role::Result));
  EXPECT_FALSE(client.canWrite(topics::kGoalResponse, Role::Reply));
  EXPECT_FALSE(client.canWrite(topics::kFeedback, Role::Feedback));
  EXPECT_FALSE(client.canWrite(topics::kServerStatus, Role::Status));
  EXPECT_FALSE(client.canRead(topics::kGoal, Role::Request));
  EXPECT_FALSE(client.canRead(topics::kGoal, Role::Request, "probe"));
  EXPECT_FALSE(client.canRead(topics::kCancelRequest, Role::Request));

  // Nothing outside cipher/* (no governance rule, no grant). Fast DDS 2.9 creates the topic
  // itself, but no writer or reader on it.
  EXPECT_FALSE(client.canUseOtherTopic("other/goal", topics::kGoal));

  // The server identity the other way round.
  Probe server(transport(208, identity(trusted(), "server")), "server-probe");
  EXPECT_TRUE(server.canWrite(topics::kServerStatus, Role::Status));
  EXPECT_TRUE(server.canWrite(topics::kResult, Role::Result));
  EXPECT_TRUE(server.canRead(topics::kGoal, Role::Request));
  EXPECT_FALSE(server.canWrite(topics::kGoal, Role::Request));
  EXPECT_FALSE(server.canRead(topics::kResult, Role::Result, "probe"));
  // A server reads the status topic at start (unique server ids).
  EXPECT_TRUE(server.canRead(topics::kServerStatus, Role::Status));
}

TEST_F(Security, CertificateFromAnotherCaIsRefused) {
  cipher::server::Server server(serverConfig(204, "guarded", identity(trusted(), "server")));
  Client trustedClient(clientOptions(204, identity(trusted(), "client-a")));
  ASSERT_TRUE(trustedClient.waitForServers(Millis(15000)));

  Client intruder(clientOptions(204, identity(foreign(), "intruder")));
  EXPECT_FALSE(intruder.waitForServers(Millis(3000)));
  EXPECT_TRUE(intruder.servers().empty());
  // A foreign server is not offered to a trusted client either, while a trusted one started at
  // the same time is.
  cipher::server::Server rogue(serverConfig(204, "rogue", identity(foreign(), "server")));
  cipher::server::Server second(serverConfig(204, "second", identity(trusted(), "server-2")));
  ASSERT_TRUE(trustedClient.waitForServers(Millis(15000), 2));
  std::this_thread::sleep_for(Millis(1500));
  std::set<std::string> ids;
  for (const auto& info : trustedClient.servers()) ids.insert(info.id);
  EXPECT_EQ(ids, (std::set<std::string>{"guarded", "second"}));
}

TEST_F(Security, PeerIdentitiesNameOnlyAuthenticatedPeers) {
  protocol::PeerIdentities peers;
  auto observer =
      protocol::createParticipant(transport(205, identity(trusted(), "client-a")), "observer", &peers);
  auto server2 = protocol::createParticipant(transport(205, identity(trusted(), "server-2")), "server-2");
  auto plain = protocol::createParticipant(transport(205, ""), "plain");
  auto intruder = protocol::createParticipant(transport(205, identity(foreign(), "intruder")), "intruder");
  const auto server2Prefix = server2->guid().guidPrefix;

  ASSERT_TRUE(eventually([&] { return peers.subjectOf(server2Prefix).has_value(); }, Millis(15000)));
  EXPECT_EQ(*peers.subjectOf(server2Prefix), "/O=Cipher/CN=server-2");
  EXPECT_EQ(peers.commonNameOf(server2Prefix), std::optional<std::string>("server-2"));
  std::this_thread::sleep_for(Millis(1500));
  EXPECT_FALSE(peers.subjectOf(plain->guid().guidPrefix).has_value());
  EXPECT_FALSE(peers.subjectOf(intruder->guid().guidPrefix).has_value());
  EXPECT_EQ(peers.size(), 1u);

  server2.reset();
  EXPECT_TRUE(eventually([&] { return !peers.subjectOf(server2Prefix).has_value(); }, Millis(10000)));
  observer.reset();  // before `peers`, its listener
}

TEST(SecurityNames, CommonNameOfOneLineSubjects) {
  EXPECT_EQ(protocol::commonName("/O=Cipher/CN=client-a"), "client-a");
  EXPECT_EQ(protocol::commonName("/CN=server/O=Cipher"), "server");
  EXPECT_EQ(protocol::commonName("/O=Cipher"), "");
}

}  // namespace

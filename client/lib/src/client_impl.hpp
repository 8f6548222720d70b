#pragma once

// Inside the client library: Client::Impl, the state behind a Client, and the codec glue its
// files share. client.cpp: construction and the public API; client_discovery.cpp: servers
// (status samples, matching, picking one); client_goals.cpp: replies to goals, results,
// timeouts and resubmission; client_codec.cpp: wire results and errors as GoalResult.

#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include <array>
#include <atomic>
#include <condition_variable>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "cipher/client/client.hpp"
#include "cipher/protocol/convert.hpp"
#include "cipher/protocol/endpoints.hpp"
#include "cipher/protocol/result_parts.hpp"

namespace cipher::client {

namespace dds = eprosima::fastdds::dds;
using Clock = std::chrono::steady_clock;
using eprosima::fastrtps::types::ReturnCode_t;
using protocol::GoalIdBytes;
using protocol::GuidPrefix_t;

namespace detail {

/// The error fields of `out` from a wire error code (its name, the core input error, whether the
/// request itself was bad) and the field, robot and message that came with it.
void setError(GoalResult& out, msg::ErrorCode code, const std::string& field, int robot,
              const std::string& message);

/// A received result as the client reports it. `types`: the robot types of the request (empty
/// for a result fetched without it); a result whose trajectories are not of those types and
/// their state sizes is not taken.
GoalResult fromResult(protocol::ReceivedResult&& received, const std::vector<RobotTypePtr>& types = {});

}  // namespace detail

struct Client::Impl {
  struct Server {
    ServerInfo info;
    GuidPrefix_t prefix;
    dds::InstanceHandle_t instance;
    bool alive = false;
  };

  struct Pending {
    GoalIdBytes id{};
    std::string idText;
    std::string serverId;
    GuidPrefix_t serverPrefix;
    msg::Goal wire;                   // kept for a resubmission to another server
    std::vector<RobotTypePtr> types;  // each robot's type, to check the result's trajectories
    std::set<std::string> tried;      // servers this goal was sent to
    std::vector<std::string> resubmittedFrom;
    bool resubmit = true;
    ResubmitCallback onResubmit;
    Millis responseTimeout{0};
    Millis deliveryGrace{0};  // GoalOptions::serverTimeout: more waiting while unacknowledged
    bool sentAgain = false;   // the goal went to its server a second time (no response at first)
    ProgressCallback progress;
    std::promise<GoalResult> promise;
    Clock::time_point sent;
    Clock::time_point deadline;
    double timeLimitS = 0.0;
    Millis resultMargin{0};
    bool accepted = false;
    unsigned long long nextSequence = 1;
    unsigned long long feedbackReceived = 0;
    std::optional<GoalIdBytes> basedOn;              // a replan of this goal's plan (by id)
    std::optional<protocol::ReceivedResult> parked;  // result waiting for its last feedback samples
    Clock::time_point parkedAt;
    bool done = false;
  };

  ClientOptions options;
  std::string id;

  // Listeners before the entities (destroyed after the participant).
  protocol::ReaderListener statusListener;
  protocol::ReaderListener responseListener;
  protocol::ReaderListener feedbackListener;
  protocol::ReaderListener resultListener;
  protocol::ReaderListener cancelResponseListener;
  protocol::WriterListener writerListener;
  // Outlives the participant: its readers' callbacks may still run while it is being deleted.
  protocol::MalformedSamples malformed;
  std::unique_ptr<protocol::Endpoints> endpoints;

  dds::DataWriter* goalWriter = nullptr;
  dds::DataWriter* cancelWriter = nullptr;
  dds::DataWriter* resultRequestWriter = nullptr;
  dds::DataReader* statusReader = nullptr;
  dds::DataReader* responseReader = nullptr;
  dds::DataReader* feedbackReader = nullptr;
  dds::DataReader* resultReader = nullptr;
  dds::DataReader* cancelResponseReader = nullptr;

  mutable std::mutex mutex;
  std::condition_variable changed;
  protocol::MatchedPeers matched;
  std::map<std::string, Server> servers;
  std::map<GoalIdBytes, std::shared_ptr<Pending>> pending;
  std::map<std::string, int> outstanding;  // my goals in flight per server
  std::map<GoalIdBytes, std::vector<msg::CancelResponse>> cancelReplies;
  std::map<GoalIdBytes, std::optional<protocol::ReceivedResult>> fetches;
  // Results arrive in parts, decoded as they come (ResultPart); only parts of my own goals (or
  // fetches) from the server they went to are buffered, within the receiver's limits.
  protocol::ResultReceiver receiver;
  msg::ResultPart part;  // the part being taken (its buffer stays warm)
  bool stopping = false;
  std::atomic<unsigned long long> foreign{0};
  std::atomic<unsigned long long> unexpected{0};
  std::map<GoalIdBytes, GuidPrefix_t> fetchFrom;  // the server each fetch asked
  std::thread housekeeper;

  explicit Impl(ClientOptions o);
  ~Impl();
  void createEntities();

  // ---- matching (client_discovery.cpp) ----

  bool has(const void* endpoint, const GuidPrefix_t& prefix) const { return matched.has(endpoint, prefix); }

  // The endpoints that must match a server's before goals go to it, with their names for errors.
  std::array<std::pair<const char*, const void*>, 7> serverFacingEndpoints() const;

  // Every endpoint pair with this server matched in both directions (called with the lock).
  bool ready(const Server& server) const;

  // Why no server is ready (for the "no Cipher server" error): the servers whose status arrived
  // and our endpoints not matched with them yet (called with the lock).
  std::string notReady() const;

  std::vector<ServerInfo> readyServers() const;

  // The least loaded accepting server, counting my own goals not yet reflected in its status
  // (`wanted` only, when given; never one of `exclude`).
  const Server* pick(const std::string& wanted, const std::set<std::string>& exclude = {}) const;

  // ---- incoming samples (DDS threads) ----

  // Why a status sample is not believed (empty: it is): ids that cannot route, numbers no
  // server has, an id that another live participant already holds.
  std::string implausible(const msg::ServerStatus& status, const GuidPrefix_t& sender) const;

  void onStatus(dds::DataReader* reader);

  // ---- goals (client_goals.cpp) ----

  void finish(const std::shared_ptr<Pending>& p, GoalResult result);

  // The goal's server is gone (or never answered): resubmit it to another server it was not sent
  // to yet (GoalOptions::resubmit), else fail it. Returns the notice for onResubmit, if any.
  // Called with the lock.
  std::function<void()> lost(const std::shared_ptr<Pending>& p, const std::string& why);

  void fail(const std::shared_ptr<Pending>& p, const std::string& message);

  // Takes every sample of `reader` into `sample` and hands those addressed to this client to
  // `handle` with the sender's participant (others are counted: the routing filter of a Cipher
  // server never lets one through; malformed samples are dropped and reported).
  template <typename Sample, typename Handle>
  void takeReplies(dds::DataReader* reader, Sample& sample, Handle handle) {
    dds::SampleInfo info;
    for (;;) {
      const protocol::Taken taken = protocol::takeNext(reader, sample, info, malformed);
      if (taken == protocol::Taken::None) break;
      if (taken == protocol::Taken::Malformed || !info.valid_data) continue;
      if (sample.client_id() != id) {
        ++foreign;
        continue;
      }
      handle(sample, protocol::prefixOf(info.publication_handle));
    }
  }

  // The pending goal a reply is about, when it comes from the server that goal went to; else
  // nullptr (and counted: a stale server, or a forged reply).
  std::shared_ptr<Pending> pendingFrom(const GoalIdBytes& goal, const GuidPrefix_t& sender);

  void onResponse(dds::DataReader* reader);
  void onFeedback(dds::DataReader* reader);
  void onResult(dds::DataReader* reader);

  // A whole result: to its pending goal (after its last feedback) and to a fetchResult waiting
  // for it. Called with the lock.
  void deliver(protocol::ReceivedResult&& result);

  void onCancelResponse(dds::DataReader* reader);

  // ---- requests that wait for a reply (cancel, fetchResult) ----

  enum class Asked { NoServer, NotWritten, Sent };

  // Waits (until `end`) for `found()`, the servers to ask, then writes `request` about goal
  // `goal` from this client and waits for `answered()`. Called with the lock, which the waits
  // release; the reply arrives through a reader callback that notifies `changed`.
  template <typename Request, typename Found, typename Answered>
  Asked ask(std::unique_lock<std::mutex>& lock, Clock::time_point end, dds::DataWriter* writer,
            Request& request, const GoalIdBytes& goal, Found found, Answered answered) {
    if (!changed.wait_until(lock, end, found)) return Asked::NoServer;
    request.client_id(id);
    request.goal_id().uuid(goal);
    if (!writer->write(&request)) return Asked::NotWritten;
    changed.wait_until(lock, end, answered);
    return Asked::Sent;
  }

  // ---- timeouts and lost servers (client_goals.cpp) ----

  void housekeepingLoop();

  // The server a pending goal is with now (it changes when the goal is resubmitted).
  std::string serverOf(const std::string& goalText) const;
};

}  // namespace cipher::client

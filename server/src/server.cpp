#include "cipher/server/server.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <sys/resource.h>
#include <unistd.h>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/topic/ContentFilteredTopic.hpp>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <map>
#include <mutex>
#include <set>
#include <thread>

#include "cipher/planning/admission.hpp"
#include "cipher/planning/registry.hpp"
#include "cipher/planning/run.hpp"
#include "cipher/protocol/convert.hpp"
#include "cipher/protocol/dds.hpp"
#include "cipher/protocol/endpoints.hpp"
#include "cipher/protocol/result_parts.hpp"
#include "cipher/protocol/security.hpp"

namespace cipher::server {

namespace dds = eprosima::fastdds::dds;
using protocol::GoalIdBytes;
using protocol::GuidPrefix_t;
using Clock = std::chrono::steady_clock;
using eprosima::fastrtps::types::ReturnCode_t;

namespace {

std::string defaultServerId() {
  static std::atomic<int> counter{0};
  char host[256] = {};
  if (gethostname(host, sizeof(host) - 1) != 0) host[0] = '\0';
  return fmt::format("{}-{}-{}", host[0] != '\0' ? host : "cipher", getpid(), counter++);
}

std::string hostName() {
  char host[256] = {};
  if (gethostname(host, sizeof(host) - 1) != 0) return "unknown";
  return host;
}

using protocol::kMaxIdLength;

struct Rejection {
  msg::ErrorCode code = msg::ERROR_NONE;
  std::string field;
  int robot = -1;
  std::string message;
};

Rejection rejectionOf(const InputError& e) {
  return {protocol::toWire(e.code()), e.field(), e.robot(), e.what()};
}

}  // namespace

struct Server::Impl {
  // Who a goal belongs to: the sending participant, and with DDS-Security its authenticated
  // certificate subject (so the same identity may act on it from another process).
  struct Owner {
    GuidPrefix_t participant;
    std::string subject;
  };

  struct Goal {
    GoalIdBytes id{};
    std::string idText;
    std::string clientId;
    GuidPrefix_t clientPrefix;
    Owner owner;
    Problem problem;
    PlanRequest request;
    CancelToken cancel;
    bool running = false;
    std::atomic<unsigned long long> feedbackSequence{0};
  };

  // Progress events of one goal, streamed as Feedback samples from the planning thread.
  class FeedbackStream : public ProgressObserver {
   public:
    FeedbackStream(Impl& impl, Goal& goal) : impl_(impl), goal_(goal), started_(Clock::now()) {}
    void onEvent(const ProgressEvent& event) override {
      msg::Feedback feedback;
      feedback.client_id(goal_.clientId);
      feedback.goal_id().uuid(goal_.id);
      feedback.server_id(impl_.id);
      feedback.sequence_number(++goal_.feedbackSequence);
      feedback.stamp_ns(protocol::nowNs());
      feedback.elapsed_s(secondsSince(started_));
      feedback.event(protocol::toWire(event));
      if (!impl_.feedbackWriter->write(&feedback)) {
        spdlog::warn("goal={} feedback {} not written", goal_.idText, feedback.sequence_number());
      }
      if (spdlog::should_log(spdlog::level::debug)) {  // describe() formats: only when it is logged
        spdlog::debug("goal={} progress seq={} {}", goal_.idText, feedback.sequence_number(),
                      describe(event));
      }
    }

   private:
    Impl& impl_;
    Goal& goal_;
    Clock::time_point started_;
  };

  ServerConfig config;
  std::string id;
  const PlannerRegistry& registry;
  Clock::time_point startedAt = Clock::now();

  // Listeners before the entities: the participant (and its readers) is destroyed first.
  protocol::PeerIdentities identities;  // authenticated subjects (DDS-Security only)
  protocol::ReaderListener requestListener;
  protocol::ReaderListener goalListener;
  protocol::WriterListener replyListener;
  std::unique_ptr<protocol::Endpoints> endpoints;

  // Owned by the participant (deleted with it).
  dds::DataReader* goalReader = nullptr;
  dds::DataReader* cancelReader = nullptr;
  dds::DataReader* resultRequestReader = nullptr;
  dds::DataWriter* goalResponseWriter = nullptr;
  dds::DataWriter* feedbackWriter = nullptr;
  dds::DataWriter* resultWriter = nullptr;
  dds::DataWriter* cancelResponseWriter = nullptr;
  dds::DataWriter* statusWriter = nullptr;

  // Which client participants each reply writer has matched (closes the discovery race), and the
  // replies waiting for that: sent by the replier thread as soon as the client's readers match
  // (or the match timeout passes), so no client's discovery ever holds up another's requests.
  struct Deferred {
    GuidPrefix_t client;
    std::vector<dds::DataWriter*> writers;
    Clock::time_point deadline;
    std::function<void(bool matched)> send;
  };
  std::mutex matchMutex;
  std::condition_variable matchChanged;
  protocol::MatchedPeers matchedReaders;
  std::deque<Deferred> deferred;
  bool replierStopped = false;
  std::thread replier;

  // Goals: queued (bounded) and running; finished results cached for a while.
  mutable std::mutex mutex;
  std::condition_variable workAvailable;
  std::condition_variable requestsAvailable;
  std::condition_variable statusDirty;
  std::deque<std::shared_ptr<Goal>> queue;
  std::map<GoalIdBytes, std::shared_ptr<Goal>> goals;
  // Shared, not copied: a result can be several MB (a copy costs milliseconds in page faults).
  // Oldest first out when there are more than result_cache_size or they hold more than
  // result_cache_mb.
  struct Finished {
    std::shared_ptr<const protocol::OutgoingResult> result;
    Owner owner;
  };
  std::map<GoalIdBytes, Finished> finished;
  std::deque<std::pair<GoalIdBytes, std::size_t>> finishedOrder;  // with each one's bytes
  std::size_t finishedBytes = 0;
  std::vector<GuidPrefix_t> lostClients;
  bool requestsPending = false;
  bool statusChanged = true;
  bool accepting = true;
  bool stopping = false;  // workers drain and exit
  bool stopDispatch = false;
  std::size_t active = 0;
  std::size_t awaitingResponse = 0;  // accepted, response not yet sent (not queued yet)
  unsigned long long completed = 0;
  unsigned long long rejected = 0;

  std::vector<std::thread> workers;
  std::thread dispatcher;
  std::thread statusThread;
  std::once_flag stopOnce;

  explicit Impl(ServerConfig c)
      : config(std::move(c)),
        registry(config.registry != nullptr ? *config.registry : PlannerRegistry::builtin()) {
    id = config.serverId.empty() ? defaultServerId() : config.serverId;
    if (config.workers == 0) config.workers = std::max(1u, std::thread::hardware_concurrency());
    createEntities();
    requireUniqueId();
    for (unsigned i = 0; i < config.workers; ++i) workers.emplace_back([this] { workerLoop(); });
    replier = std::thread([this] { replyLoop(); });
    dispatcher = std::thread([this] { dispatchLoop(); });
    statusThread = std::thread([this] { statusLoop(); });
    spdlog::info(
        "server={} started domain={} workers={} queue={} max_robots={} default_planner={} profiles={}", id,
        config.domain, config.workers, config.queueSize, config.maxRobots, config.defaultPlanner,
        config.profilesFile.empty() ? "built-in" : config.profilesFile);
  }

  ~Impl() { shutdown(); }

  void createEntities() {
    protocol::TransportOptions transport;
    transport.domain = config.domain;
    transport.profilesFile = config.profilesFile;
    transport.participantProfile = config.participantProfile;
    transport.udpOnly = config.participantProfile == "cipher_participant_udp";
    transport.securityDir = config.securityDir;
    endpoints = std::make_unique<protocol::Endpoints>(transport, "cipher-server/" + id,
                                                      config.securityDir.empty() ? nullptr : &identities);

    requestListener.onData = [this](dds::DataReader*) { notifyRequests(); };
    goalListener.onData = requestListener.onData;
    goalListener.onMatched = [this](dds::DataReader*, const dds::SubscriptionMatchedStatus& status) {
      if (status.current_count_change < 0) {
        std::lock_guard<std::mutex> lock(mutex);
        lostClients.push_back(protocol::prefixOf(status.last_publication_handle));
        requestsPending = true;
        requestsAvailable.notify_all();
      }
    };
    replyListener.onMatched = [this](dds::DataWriter* writer, const dds::PublicationMatchedStatus& status) {
      std::lock_guard<std::mutex> lock(matchMutex);
      matchedReaders.update(writer, status.last_subscription_handle, status.current_count_change);
      matchChanged.notify_all();
    };

    using protocol::Role;
    namespace topics = protocol::topics;
    protocol::Endpoints& e = *endpoints;
    // Writers first, so that by the time a client sees our readers our writers exist too.
    goalResponseWriter = e.writer(topics::kGoalResponse, Role::Reply, &replyListener);
    feedbackWriter = e.writer(topics::kFeedback, Role::Feedback, &replyListener);
    resultWriter = e.writer(topics::kResult, Role::Result, &replyListener);
    cancelResponseWriter = e.writer(topics::kCancelResponse, Role::Reply, &replyListener);
    statusWriter = e.writer(topics::kServerStatus, Role::Status);
    goalReader = e.reader(e.routedTopic(topics::kGoal, id), Role::Request, &goalListener);
    cancelReader = e.reader(e.routedTopic(topics::kCancelRequest, id, protocol::Broadcast::Accepted),
                            Role::Request, &requestListener);
    resultRequestReader =
        e.reader(e.routedTopic(topics::kResultRequest, id), Role::Request, &requestListener);
  }

  Owner ownerOf(const GuidPrefix_t& participant) const {
    Owner owner{participant, {}};
    if (auto subject = identities.subjectOf(participant)) owner.subject = *subject;
    return owner;
  }

  // The goal's own participant, the same authenticated identity, or an admin identity (CN in
  // `admins`, DDS-Security only) may cancel a goal or fetch its result.
  bool mayControl(const Owner& owner, const GuidPrefix_t& requester) const {
    if (owner.participant == requester) return true;
    const Owner asking = ownerOf(requester);
    if (asking.subject.empty()) return false;
    if (asking.subject == owner.subject) return true;
    return config.admins.count(protocol::commonName(asking.subject)) != 0;
  }

  void notifyRequests() {
    std::lock_guard<std::mutex> lock(mutex);
    requestsPending = true;
    requestsAvailable.notify_all();
  }

  void markStatusDirty() {
    // Called with `mutex` held.
    statusChanged = true;
    statusDirty.notify_all();
  }

  // A server id is unique in its domain: another live server's status with the same id (kept on
  // offer, TRANSIENT_LOCAL) within unique_id_wait_s makes this one refuse to start.
  void requireUniqueId() {
    if (config.uniqueIdWaitS <= 0.0) return;
    dds::DataReader* reader =
        endpoints->reader(endpoints->topic(protocol::topics::kServerStatus), protocol::Role::Status, nullptr);
    const GuidPrefix_t self = endpoints->participant()->guid().guidPrefix;
    const auto end = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                        std::chrono::duration<double>(config.uniqueIdWaitS));
    std::string holder;
    while (holder.empty() && Clock::now() < end) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      msg::ServerStatus status;
      dds::SampleInfo info;
      for (protocol::Taken taken;
           (taken = protocol::takeNext(reader, status, info, endpoints->malformed())) !=
           protocol::Taken::None;) {
        if (taken != protocol::Taken::Sample || !info.valid_data || status.server_id() != id) continue;
        if (protocol::prefixOf(info.publication_handle) == self) continue;
        holder = fmt::format("host {} pid {}", status.hostname(), status.pid());
      }
    }
    endpoints->subscriber()->delete_datareader(reader);
    if (!holder.empty()) {
      throw std::runtime_error(fmt::format(
          "server id '{}' is taken by a running server ({}) on DDS domain {}; choose another --id", id,
          holder, config.domain));
    }
  }

  // Sends a reply once the reply writers `writers` have matched the readers of the client
  // participant `client`, so it reaches it (RELIABLE only covers matched readers); after
  // client_match_timeout_s it is sent anyway. Never blocks the caller. Replies to one client keep
  // their order.
  void defer(const GuidPrefix_t& client, std::vector<dds::DataWriter*> writers,
             std::function<void(bool matched)> send) {
    static constexpr std::size_t kMaxDeferred = 10000;
    {
      std::lock_guard<std::mutex> lock(matchMutex);
      if (!replierStopped && deferred.size() < kMaxDeferred) {
        const auto wait = std::chrono::duration_cast<Clock::duration>(
            std::chrono::duration<double>(std::max(0.0, config.clientMatchTimeoutS)));
        deferred.push_back({client, std::move(writers), Clock::now() + wait, std::move(send)});
        matchChanged.notify_all();
        return;
      }
    }
    send(matchedAll(client, writers));  // shutting down, or too many waiting: now, as it is
  }

  bool matchedAll(const GuidPrefix_t& client, const std::vector<dds::DataWriter*>& writers) {
    std::lock_guard<std::mutex> lock(matchMutex);
    return std::all_of(writers.begin(), writers.end(),
                       [&](dds::DataWriter* w) { return matchedReaders.has(w, client); });
  }

  void replyLoop() {
    std::unique_lock<std::mutex> lock(matchMutex);
    for (;;) {
      matchChanged.wait_for(lock, std::chrono::milliseconds(20));
      const auto now = Clock::now();
      std::vector<std::pair<std::function<void(bool)>, bool>> due;
      std::set<GuidPrefix_t> held;  // clients with an earlier reply still waiting
      for (auto it = deferred.begin(); it != deferred.end();) {
        const bool matched = std::all_of(it->writers.begin(), it->writers.end(), [&](dds::DataWriter* w) {
          return matchedReaders.has(w, it->client);
        });
        if (held.count(it->client) == 0 && (matched || now >= it->deadline || replierStopped)) {
          due.emplace_back(std::move(it->send), matched);
          it = deferred.erase(it);
        } else {
          held.insert(it->client);
          ++it;
        }
      }
      const bool done = replierStopped && deferred.empty();
      lock.unlock();
      for (auto& [send, matched] : due) send(matched);
      lock.lock();
      if (done) return;
    }
  }

  void stopReplier() {
    {
      std::lock_guard<std::mutex> lock(matchMutex);
      replierStopped = true;
      matchChanged.notify_all();
    }
    if (replier.joinable()) replier.join();
  }

  // ---- requests (dispatcher thread) ----

  void dispatchLoop() {
    for (;;) {
      std::vector<GuidPrefix_t> lost;
      {
        std::unique_lock<std::mutex> lock(mutex);
        requestsAvailable.wait_for(lock, std::chrono::milliseconds(200),
                                   [&] { return requestsPending || stopDispatch; });
        if (stopDispatch) return;
        requestsPending = false;
        lost.swap(lostClients);
      }
      drainGoals();
      drainCancels();
      drainResultRequests();
      for (const GuidPrefix_t& prefix : lost) cancelGoalsOf(prefix);
    }
  }

  // Takes every sample of `reader` and hands the well-formed ones with their sender to `handle`;
  // malformed ones are dropped (and reported), never thrown.
  template <typename Sample, typename Handle>
  void drain(dds::DataReader* reader, Handle handle) {
    Sample sample;
    dds::SampleInfo info;
    for (protocol::Taken taken; (taken = protocol::takeNext(reader, sample, info, endpoints->malformed())) !=
                                protocol::Taken::None;) {
      if (taken != protocol::Taken::Sample || !info.valid_data) continue;
      const GuidPrefix_t sender = protocol::prefixOf(info.publication_handle);
      if (!routable(sample.client_id())) {
        // A reply to "*" (or to nobody) would reach every client: not answered at all.
        spdlog::warn("{} from participant {} ignored: client_id '{}' cannot be replied to",
                     reader->get_topicdescription()->get_name(), protocol::toString(sender),
                     sample.client_id().substr(0, kMaxIdLength));
        std::lock_guard<std::mutex> lock(mutex);
        ++rejected;
        continue;
      }
      try {
        handle(sample, sender);
      } catch (const std::exception& e) {
        spdlog::error("{} from participant {} not handled: {}", reader->get_topicdescription()->get_name(),
                      protocol::toString(sender), e.what());
      }
    }
  }

  static bool routable(const std::string& clientId) {
    return !clientId.empty() && clientId != protocol::kBroadcast && clientId.size() <= kMaxIdLength;
  }

  void drainGoals() {
    drain<msg::Goal>(goalReader,
                     [this](const msg::Goal& g, const GuidPrefix_t& from) { handleGoal(g, from); });
  }

  void drainCancels() {
    drain<msg::CancelRequest>(cancelReader, [this](const msg::CancelRequest& r, const GuidPrefix_t& from) {
      handleCancel(r, from);
    });
  }

  void drainResultRequests() {
    drain<msg::ResultRequest>(
        resultRequestReader,
        [this](const msg::ResultRequest& r, const GuidPrefix_t& from) { handleResultRequest(r, from); });
  }

  // Checks everything that can be checked before planning: the problem (with this server's
  // limits), goal and yaw tolerances, planner id, options and robot types. Throws InputError.
  std::shared_ptr<Goal> admit(const msg::Goal& wire, const GuidPrefix_t& prefix) {
    auto goal = std::make_shared<Goal>();
    goal->id = wire.goal_id().uuid();
    goal->idText = protocol::toString(goal->id);
    goal->clientId = wire.client_id();
    goal->clientPrefix = prefix;
    goal->owner = ownerOf(prefix);
    protocol::ProblemWireLimits wireLimits;  // robot_types rows: the protocol's bounds, our string limit
    wireLimits.maxStringLength = config.limits.maxStringLength;
    goal->problem = protocol::fromWire(wire.problem(), wireLimits);
    goal->request = protocol::requestOf(wire);  // throws for a bad goal or yaw tolerance
    // The protocol's defaults ("0 / empty = the server's"): planner and time limit only.
    if (goal->request.planner.empty()) goal->request.planner = config.defaultPlanner;
    if (goal->request.timeLimitS == 0.0) goal->request.timeLimitS = config.defaultTimeLimitS;
    if (wire.options().empty() && goal->request.planner == config.defaultPlanner) {
      goal->request.options = config.defaultOptions;
    }
    // The same admission as local planning, with this server's limits; then the time limit is
    // clamped to max_time_limit_s (documented in config/server.yaml).
    AdmissionLimits limits = config.limits;
    limits.maxRobots = config.maxRobots;
    Admission admission = admitRequest(goal->problem, goal->request, registry, limits);
    goal->request.planner = admission.plannerName;
    goal->request.timeLimitS = std::min(goal->request.timeLimitS, config.maxTimeLimitS);
    return goal;
  }

  void handleGoal(const msg::Goal& wire, const GuidPrefix_t& prefix) {
    const GoalIdBytes goalId = wire.goal_id().uuid();
    const std::string idText = protocol::toString(goalId);
    Rejection rejection;
    std::shared_ptr<Goal> goal;
    std::size_t position = 0;
    std::shared_ptr<const protocol::OutgoingResult> repeatedResult;  // a repeated, finished goal's
    bool repeated = false;
    {
      std::lock_guard<std::mutex> lock(mutex);
      if (auto known = goals.find(goalId); known != goals.end() && mayControl(known->second->owner, prefix)) {
        repeated = true;  // its owner sends it again: the response was lost
      } else if (auto done = finished.find(goalId);
                 done != finished.end() && mayControl(done->second.owner, prefix)) {
        repeated = true;
        repeatedResult = done->second.result;
      } else if (!accepting) {
        rejection = {msg::ERROR_SERVER_SHUTTING_DOWN, "", -1, "the server is shutting down"};
      } else if (wire.protocol_version() != msg::PROTOCOL_VERSION) {
        rejection = {
            msg::ERROR_PROTOCOL_MISMATCH, "protocol_version", -1,
            fmt::format("protocol version {} is not this server's {}: client and server must speak the same "
                        "protocol (idl/cipher_planning.idl)",
                        wire.protocol_version(), msg::PROTOCOL_VERSION)};
      } else if (goals.count(goalId) != 0 || finished.count(goalId) != 0) {
        rejection = {msg::ERROR_DUPLICATE_GOAL_ID, "goal_id", -1, "a goal with this id was already received"};
      } else if (queue.size() + awaitingResponse >= config.queueSize) {
        rejection = {msg::ERROR_QUEUE_FULL, "", -1,
                     fmt::format("the queue is full ({} goals waiting, {} running)",
                                 queue.size() + awaitingResponse, active)};
      }
      position = queue.size() + awaitingResponse;
    }
    if (repeated) {
      answerRepeatedGoal(wire, prefix, repeatedResult);
      return;
    }
    if (rejection.code == msg::ERROR_NONE) {
      try {
        goal = admit(wire, prefix);
      } catch (const InputError& e) {
        rejection = rejectionOf(e);
      }
    }
    msg::GoalResponse response;
    response.client_id(wire.client_id());
    response.goal_id(wire.goal_id());
    response.server_id(id);
    response.accepted(rejection.code == msg::ERROR_NONE);
    response.error_code(rejection.code);
    response.error_field(rejection.field);
    response.error_robot(rejection.robot);
    response.message(rejection.message);
    response.queue_position(static_cast<std::uint32_t>(position));
    response.stamp_ns(protocol::nowNs());
    const std::string clientId = wire.client_id();
    const auto unmatched = [this, idText, clientId](bool matched) {
      if (!matched) {
        spdlog::warn("goal={} client={} readers not matched after {} s; replying anyway", idText, clientId,
                     config.clientMatchTimeoutS);
      }
    };
    if (!response.accepted()) {
      spdlog::warn("goal={} client={} rejected code={} {}", idText, wire.client_id(),
                   protocol::toString(rejection.code), rejection.message);
      {
        std::lock_guard<std::mutex> lock(mutex);
        ++rejected;
      }
      defer(prefix, {goalResponseWriter}, [this, response, unmatched](bool matched) mutable {
        unmatched(matched);
        goalResponseWriter->write(&response);
      });
      return;
    }
    spdlog::info(
        "goal={} client={} accepted robots={} planner={} time_limit={}s seed={} goal_tolerance={}m "
        "yaw_tolerance={} queue_position={}",
        idText, goal->clientId, goal->problem.robots.size(), goal->request.planner, goal->request.timeLimitS,
        goal->request.seed, goal->request.goalTolerance,
        goal->request.yawTolerance < 0.0 ? std::string("free")
                                         : fmt::format("{}rad", goal->request.yawTolerance),
        position);
    {
      std::lock_guard<std::mutex> lock(mutex);
      goals[goal->id] = goal;
      ++awaitingResponse;
      markStatusDirty();
    }
    // The response goes out before the goal can reach a worker, so it precedes any feedback.
    defer(prefix, {goalResponseWriter, feedbackWriter, resultWriter},
          [this, goal, response, unmatched](bool matched) mutable {
            unmatched(matched);
            goalResponseWriter->write(&response);
            bool shuttingDown = false;
            {
              std::lock_guard<std::mutex> lock(mutex);
              --awaitingResponse;
              if (goal->cancel.cancelled()) return;  // cancelled meanwhile: already answered
              shuttingDown = !accepting;
              if (!shuttingDown) {
                queue.push_back(goal);
                workAvailable.notify_one();
              }
              markStatusDirty();
            }
            if (shuttingDown) cancelQueued(goal, "the server is shutting down");
          });
  }

  // A client that got no GoalResponse in time sends its goal once more (same id); the owner gets
  // the acceptance again, and the result when the goal has finished meanwhile. Idempotent: the
  // goal is not queued twice.
  void answerRepeatedGoal(const msg::Goal& wire, const GuidPrefix_t& prefix,
                          std::shared_ptr<const protocol::OutgoingResult> result) {
    const std::string idText = protocol::toString(wire.goal_id().uuid());
    msg::GoalResponse response;
    response.client_id(wire.client_id());
    response.goal_id(wire.goal_id());
    response.server_id(id);
    response.accepted(true);
    response.error_code(msg::ERROR_NONE);
    response.error_robot(-1);
    response.message("accepted (the goal was sent again)");
    response.stamp_ns(protocol::nowNs());
    spdlog::info("goal={} client={} sent again; acceptance repeated{}", idText, wire.client_id(),
                 result ? " with its result" : "");
    std::vector<dds::DataWriter*> writers{goalResponseWriter};
    if (result) writers.push_back(resultWriter);
    const std::string clientId = wire.client_id();
    defer(prefix, std::move(writers), [this, response, result, clientId, idText](bool /*matched*/) mutable {
      goalResponseWriter->write(&response);
      if (result) writeResult(*result, clientId, idText);
    });
  }

  std::shared_ptr<protocol::OutgoingResult> resultFor(const Goal& goal) const {
    auto result = std::make_shared<protocol::OutgoingResult>();
    msg::Result& header = result->header;
    header.client_id(goal.clientId);
    header.goal_id().uuid(goal.id);
    header.server_id(id);
    header.planner(goal.request.planner);
    header.error_robot(-1);
    return result;
  }

  void publishResult(const std::shared_ptr<Goal>& goal, std::shared_ptr<protocol::OutgoingResult> sent) {
    sent->header.feedback_count(goal->feedbackSequence.load());
    sent->header.stamp_ns(protocol::nowNs());
    const std::shared_ptr<const protocol::OutgoingResult> result = std::move(sent);
    const std::size_t bytes = result->memoryBytes();
    std::vector<std::shared_ptr<const protocol::OutgoingResult>> evicted;  // freed after sending
    {
      // Book-keeping first: once the result is out, the goal counts as completed everywhere.
      std::lock_guard<std::mutex> lock(mutex);
      goals.erase(goal->id);
      finished[goal->id] = {result, goal->owner};
      finishedOrder.emplace_back(goal->id, bytes);
      finishedBytes += bytes;
      while (!finishedOrder.empty() &&
             (finishedOrder.size() > config.resultCacheSize || finishedBytes > config.resultCacheBytes)) {
        const auto& [oldest, oldBytes] = finishedOrder.front();
        auto it = finished.find(oldest);
        evicted.push_back(std::move(it->second.result));
        finished.erase(it);
        finishedBytes -= oldBytes;
        finishedOrder.pop_front();
      }
      ++completed;
      markStatusDirty();
    }
    writeResult(*result, goal->clientId, goal->idText);
    if (!evicted.empty()) {
      spdlog::debug("goal={} result cache: {} oldest results dropped", goal->idText, evicted.size());
    }
  }

  void cancelQueued(const std::shared_ptr<Goal>& goal, const std::string& why) {
    auto result = resultFor(*goal);
    result->header.status(msg::STATUS_CANCELED);
    result->header.message(why);
    spdlog::info("goal={} canceled before planning: {}", goal->idText, why);
    publishResult(goal, std::move(result));
  }

  void handleCancel(const msg::CancelRequest& request, const GuidPrefix_t& prefix) {
    const GoalIdBytes goalId = request.goal_id().uuid();
    const std::string idText = protocol::toString(goalId);
    msg::CancelCode code = msg::CANCEL_UNKNOWN_GOAL;
    std::shared_ptr<Goal> dequeued;
    {
      std::lock_guard<std::mutex> lock(mutex);
      auto it = goals.find(goalId);
      auto done = finished.find(goalId);
      if (it != goals.end() && !mayControl(it->second->owner, prefix)) {
        code = msg::CANCEL_NOT_OWNER;
      } else if (it != goals.end()) {
        code = msg::CANCEL_ACCEPTED;
        it->second->cancel.cancel();
        if (!it->second->running) {
          dequeued = it->second;
          queue.erase(std::remove(queue.begin(), queue.end(), dequeued), queue.end());
        }
      } else if (done != finished.end()) {
        code = mayControl(done->second.owner, prefix) ? msg::CANCEL_ALREADY_DONE : msg::CANCEL_NOT_OWNER;
      }
    }
    const char* what = code == msg::CANCEL_ACCEPTED       ? "canceling"
                       : code == msg::CANCEL_ALREADY_DONE ? "the goal already finished"
                       : code == msg::CANCEL_NOT_OWNER
                           ? "the goal belongs to another participant; not canceled"
                           : "this server does not know the goal";
    if (code == msg::CANCEL_NOT_OWNER) {
      spdlog::warn("goal={} cancel refused for client={} (participant {}): not the goal's owner", idText,
                   request.client_id(), protocol::toString(prefix));
    } else {
      spdlog::info("goal={} cancel requested by client={}: {}", idText, request.client_id(), what);
    }
    msg::CancelResponse response;
    response.client_id(request.client_id());
    response.goal_id(request.goal_id());
    response.server_id(id);
    response.code(code);
    response.message(what);
    defer(prefix, {cancelResponseWriter}, [this, response, dequeued](bool /*matched*/) mutable {
      cancelResponseWriter->write(&response);
      if (dequeued) cancelQueued(dequeued, "canceled by request");
    });
  }

  void handleResultRequest(const msg::ResultRequest& request, const GuidPrefix_t& prefix) {
    const GoalIdBytes goalId = request.goal_id().uuid();
    std::shared_ptr<const protocol::OutgoingResult> result;
    bool owner = true;
    {
      std::lock_guard<std::mutex> lock(mutex);
      auto running = goals.find(goalId);
      if (running != goals.end() && mayControl(running->second->owner, prefix)) {
        return;  // still planning: the result follows when done
      }
      owner = running == goals.end();
      auto it = finished.find(goalId);
      if (it != finished.end()) {
        owner = mayControl(it->second.owner, prefix);
        if (owner) result = it->second.result;
      }
    }
    if (!owner) {
      auto refused = std::make_shared<protocol::OutgoingResult>();
      refused->header.goal_id(request.goal_id());
      refused->header.server_id(id);
      refused->header.status(msg::STATUS_UNKNOWN);
      refused->header.error_code(msg::ERROR_NOT_OWNER);
      refused->header.error_robot(-1);
      refused->header.message("the goal belongs to another participant; its result is not sent");
      spdlog::warn("goal={} result request refused for client={} (participant {}): not the goal's owner",
                   protocol::toString(goalId), request.client_id(), protocol::toString(prefix));
      result = std::move(refused);
    } else if (!result) {
      auto unknown = std::make_shared<protocol::OutgoingResult>();
      unknown->header.goal_id(request.goal_id());
      unknown->header.server_id(id);
      unknown->header.status(msg::STATUS_UNKNOWN);
      unknown->header.error_code(msg::ERROR_UNKNOWN_GOAL);
      unknown->header.error_robot(-1);
      unknown->header.message("this server has no result for the goal (never had it, or no longer)");
      result = std::move(unknown);
    }
    const std::string clientId = request.client_id();
    defer(prefix, {resultWriter}, [this, result, clientId, goalId](bool /*matched*/) {
      spdlog::info("goal={} result re-sent to client={} status={}", protocol::toString(goalId), clientId,
                   protocol::toString(result->header.status()));
      writeResult(*result, clientId, protocol::toString(goalId));
    });
  }

  // Sends a result as its parts (no sample is fragmented by Fast DDS). The result writer keeps
  // every unacknowledged part (KEEP_ALL), so a write blocks while its history is full; it is
  // retried until the client has had kResultWriteTimeout to take the parts.
  void writeResult(const protocol::OutgoingResult& result, const std::string& clientId,
                   const std::string& goalText) {
    static constexpr auto kResultWriteTimeout = std::chrono::seconds(10);
    // Per thread (workers and the dispatcher write results), buffers kept warm between results.
    thread_local protocol::ResultSplitter splitter;
    thread_local msg::ResultPart part;
    std::size_t parts = 0;
    try {
      parts = splitter.encode(result, clientId);
    } catch (const std::exception& e) {
      spdlog::error("goal={} result not encoded: {}", goalText, e.what());
      return;
    }
    const auto giveUp = Clock::now() + kResultWriteTimeout;
    for (std::size_t i = 0; i < parts; ++i) {
      splitter.fill(i, part);
      while (!resultWriter->write(&part)) {
        if (Clock::now() > giveUp) {
          spdlog::error("goal={} result part {}/{} not written within {} s", goalText, i + 1, parts,
                        kResultWriteTimeout.count());
          return;
        }
      }
    }
    spdlog::debug("goal={} result sent parts={} bytes={}", goalText, parts, splitter.bytes());
  }

  void cancelGoalsOf(const GuidPrefix_t& prefix) {
    std::vector<std::shared_ptr<Goal>> dequeued;
    {
      std::lock_guard<std::mutex> lock(mutex);
      for (auto& [goalId, goal] : goals) {
        if (goal->clientPrefix != prefix) continue;
        spdlog::warn("goal={} client={} disappeared; canceling", goal->idText, goal->clientId);
        goal->cancel.cancel();
        if (!goal->running) dequeued.push_back(goal);
      }
      for (const auto& goal : dequeued)
        queue.erase(std::remove(queue.begin(), queue.end(), goal), queue.end());
    }
    for (const auto& goal : dequeued) cancelQueued(goal, "the client disappeared");
  }

  // ---- planning (worker threads) ----

  void workerLoop() {
    if (config.workerNiceness > 0) {
      // Linux: a thread's nice value is its own (setpriority on its thread id).
      errno = 0;
      if (setpriority(PRIO_PROCESS, static_cast<id_t>(gettid()), config.workerNiceness) != 0) {
        spdlog::warn("server={} cannot lower the planning threads' priority: {}", id, std::strerror(errno));
      }
    }
    for (;;) {
      std::shared_ptr<Goal> goal;
      std::size_t activeGoals = 0;
      {
        std::unique_lock<std::mutex> lock(mutex);
        workAvailable.wait(lock, [&] { return stopping || !queue.empty(); });
        if (queue.empty()) return;  // stopping and drained
        goal = queue.front();
        queue.pop_front();
        goal->running = true;
        ++active;
        activeGoals = active;
        markStatusDirty();
      }
      plan(goal, threadsFor(*goal, activeGoals));
      std::lock_guard<std::mutex> lock(mutex);
      --active;
      markStatusDirty();
    }
  }

  // The `threads` option of a goal whose planner has one: the goal's own or the configured
  // default, capped by the cores not busy with the other `running - 1` running goals.
  std::map<std::string, std::string> threadsFor(const Goal& goal, std::size_t running) const {
    std::map<std::string, std::string> options = goal.request.options;
    const auto planner = registry.create(goal.request.planner);
    if (!planner || !planner->params().has("threads")) return options;
    const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
    const unsigned busy =
        static_cast<unsigned>(std::min<std::size_t>(running > 0 ? running - 1 : 0, cores - 1));
    const unsigned free = cores - busy;
    unsigned threads =
        config.planningThreads > 0 ? config.planningThreads : std::max(1u, cores / config.workers);
    if (const auto it = options.find("threads"); it != options.end()) {
      threads = static_cast<unsigned>(std::max(1L, std::strtol(it->second.c_str(), nullptr, 10)));
    }
    options["threads"] = std::to_string(std::min(threads, free));
    return options;
  }

  void plan(const std::shared_ptr<Goal>& goal, std::map<std::string, std::string> options) {
    goal->request.options = std::move(options);
    spdlog::info("goal={} planning started planner={} threads={}", goal->idText, goal->request.planner,
                 goal->request.options.count("threads") != 0 ? goal->request.options.at("threads") : "-");
    auto sent = resultFor(*goal);
    msg::Result& result = sent->header;
    FeedbackStream feedback(*this, *goal);
    try {
      Plan plan = runPlanner(goal->problem, goal->request, registry, &feedback, goal->cancel);
      protocol::fillResultHeader(result, plan);
      if (plan.status == PlanStatus::Failed) result.error_code(msg::ERROR_NO_PLAN_FOUND);
      if (plan.status == PlanStatus::Solved) {
        // Moved, not copied: encoded straight from here, and kept for re-delivery.
        for (std::size_t i = 0; i < plan.result.size(); ++i) {
          const RobotTypePtr type = i < goal->problem.robots.size() ? goal->problem.robots[i].type : nullptr;
          protocol::shapeOf(i, plan.result[i], type.get());  // throws for mixed state sizes
          sent->types.push_back(type);
        }
        sent->trajectories = std::move(plan.result);
      }
    } catch (const InputError& e) {
      const Rejection r = rejectionOf(e);
      result.status(msg::STATUS_REJECTED);
      result.error_code(r.code);
      result.error_field(r.field);
      result.error_robot(r.robot);
      result.message(r.message);
    } catch (const std::exception& e) {
      sent->trajectories.clear();
      result.status(msg::STATUS_ABORTED);
      result.error_code(msg::ERROR_INTERNAL);
      result.message(fmt::format("internal error: {}", e.what()));
    }
    spdlog::info(
        "goal={} finished status={} planning_time={:.3f}s makespan={:.1f}s sum_of_costs={:.2f} feedback={}{}",
        goal->idText, protocol::toString(result.status()), result.planning_time_s(), result.makespan_s(),
        result.sum_of_costs(), goal->feedbackSequence.load(),
        result.message().empty() ? "" : " reason=" + result.message());
    publishResult(goal, std::move(sent));
  }

  // ---- status ----

  msg::ServerStatus statusSample() const {
    msg::ServerStatus status;
    status.server_id(id);
    status.version(CIPHER_VERSION);
    status.protocol_version(msg::PROTOCOL_VERSION);
    status.hostname(hostName());
    status.pid(static_cast<int32_t>(getpid()));
    status.workers(config.workers);
    status.queue_capacity(static_cast<std::uint32_t>(config.queueSize));
    status.max_robots(static_cast<std::uint32_t>(config.maxRobots));
    status.default_planner(config.defaultPlanner);
    for (const auto& entry : registry.entries()) status.planners().push_back(entry.name);
    std::lock_guard<std::mutex> lock(mutex);
    status.queue_length(static_cast<std::uint32_t>(queue.size() + awaitingResponse));
    status.active_goals(static_cast<std::uint32_t>(active));
    status.goals_completed(completed);
    status.accepting(accepting);
    status.stamp_ns(protocol::nowNs());
    return status;
  }

  void statusLoop() {
    const auto period = std::chrono::duration<double>(std::max(0.05, config.statusPeriodS));
    auto last = Clock::now() - std::chrono::hours(1);
    for (;;) {
      {
        std::unique_lock<std::mutex> lock(mutex);
        statusDirty.wait_for(lock, period, [&] { return statusChanged || stopDispatch; });
        if (stopDispatch) return;
        statusChanged = false;
      }
      // At most one sample per 10 ms under load; the latest state always goes out.
      const auto since = Clock::now() - last;
      if (since < std::chrono::milliseconds(10))
        std::this_thread::sleep_for(std::chrono::milliseconds(10) - since);
      msg::ServerStatus status = statusSample();
      statusWriter->write(&status);
      last = Clock::now();
    }
  }

  // ---- shutdown ----

  void shutdown() {
    std::call_once(stopOnce, [this] {
      spdlog::info("server={} stopping", id);
      std::vector<std::shared_ptr<Goal>> queued;
      {
        std::lock_guard<std::mutex> lock(mutex);
        accepting = false;
        markStatusDirty();
      }
      stopReplier();  // every waiting reply sent now; later ones are sent at once
      {
        std::lock_guard<std::mutex> lock(mutex);
        queued.assign(queue.begin(), queue.end());
        queue.clear();
      }
      for (const auto& goal : queued) cancelQueued(goal, "the server is shutting down");
      // Running goals get the grace period, then their cancel flag.
      const auto graceEnd = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                               std::chrono::duration<double>(config.shutdownGraceS));
      {
        std::unique_lock<std::mutex> lock(mutex);
        while (active > 0 && Clock::now() < graceEnd) {
          statusDirty.wait_until(lock, std::min(graceEnd, Clock::now() + std::chrono::milliseconds(20)));
        }
        for (auto& [goalId, goal] : goals) {
          if (goal->running) {
            spdlog::warn("goal={} canceled: the server is shutting down", goal->idText);
            goal->cancel.cancel();
          }
        }
        stopping = true;
        workAvailable.notify_all();
      }
      for (auto& worker : workers) worker.join();
      {
        std::lock_guard<std::mutex> lock(mutex);
        stopDispatch = true;
        requestsAvailable.notify_all();
        statusDirty.notify_all();
      }
      dispatcher.join();
      statusThread.join();
      // Every reply delivered (or 2 s passed) before the entities go away.
      const eprosima::fastrtps::Duration_t ackTimeout(2, 0);
      resultWriter->wait_for_acknowledgments(ackTimeout);
      goalResponseWriter->wait_for_acknowledgments(ackTimeout);
      cancelResponseWriter->wait_for_acknowledgments(ackTimeout);
      msg::ServerStatus status = statusSample();
      statusWriter->dispose(&status, dds::HANDLE_NIL);
      statusWriter->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(0, 500000000));
      endpoints->reset();
      spdlog::info("server={} stopped completed={} rejected={}", id, completed, rejected);
    });
  }
};

Server::Server(ServerConfig config) : impl_(std::make_unique<Impl>(std::move(config))) {}
Server::~Server() = default;
void Server::stop() {
  impl_->shutdown();
}
const std::string& Server::id() const {
  return impl_->id;
}
const ServerConfig& Server::config() const {
  return impl_->config;
}
Server::Counters Server::counters() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  Counters c;
  c.queued = impl_->queue.size() + impl_->awaitingResponse;
  c.active = impl_->active;
  c.completed = impl_->completed;
  c.rejected = impl_->rejected;
  c.cachedResults = impl_->finished.size();
  c.cachedBytes = impl_->finishedBytes;
  c.malformed = impl_->endpoints ? impl_->endpoints->malformed().total() : 0;
  return c;
}

}  // namespace cipher::server

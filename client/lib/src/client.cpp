#include "cipher/client/client.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <unistd.h>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/topic/ContentFilteredTopic.hpp>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <condition_variable>
#include <map>
#include <mutex>
#include <random>
#include <set>
#include <thread>

#include "cipher/protocol/convert.hpp"
#include "cipher/protocol/endpoints.hpp"
#include "cipher/protocol/result_parts.hpp"

namespace cipher::client {

namespace dds = eprosima::fastdds::dds;
using Clock = std::chrono::steady_clock;
using eprosima::fastrtps::types::ReturnCode_t;
using protocol::GoalIdBytes;
using protocol::GuidPrefix_t;

const char* toString(Outcome outcome) {
  switch (outcome) {
    case Outcome::Succeeded:
      return "succeeded";
    case Outcome::Aborted:
      return "aborted";
    case Outcome::Canceled:
      return "canceled";
    case Outcome::TimedOut:
      return "timed_out";
    case Outcome::Rejected:
      return "rejected";
    case Outcome::TransportError:
      return "transport_error";
  }
  return "transport_error";
}

const char* toString(CancelOutcome outcome) {
  switch (outcome) {
    case CancelOutcome::Accepted:
      return "accepted";
    case CancelOutcome::AlreadyDone:
      return "already_done";
    case CancelOutcome::UnknownGoal:
      return "unknown_goal";
    case CancelOutcome::NotOwner:
      return "not_owner";
    case CancelOutcome::NoServer:
      return "no_server";
    case CancelOutcome::NoAnswer:
      return "no_answer";
  }
  return "no_answer";
}

namespace {

using protocol::kMaxIdLength;

// Bounds of what a server's status may claim (beyond them it is not believed).
constexpr unsigned kMaxWorkers = 4096;

// Seconds as a steady-clock duration, saturated (a time limit of 1e10 s must not overflow).
Clock::duration boundedSeconds(double seconds) {
  constexpr double kMaxSeconds = 1e7;  // 115 days
  const double bounded = std::isfinite(seconds) ? std::clamp(seconds, 0.0, kMaxSeconds) : kMaxSeconds;
  return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(bounded));
}

std::string defaultClientId() {
  char host[256] = {};
  if (gethostname(host, sizeof(host) - 1) != 0) host[0] = '\0';
  std::random_device device;
  return fmt::format("{}-{}-{:08x}", host[0] != '\0' ? host : "client", getpid(), device());
}

Outcome outcomeOf(msg::GoalStatus status) {
  switch (status) {
    case msg::STATUS_SUCCEEDED:
      return Outcome::Succeeded;
    case msg::STATUS_CANCELED:
      return Outcome::Canceled;
    case msg::STATUS_TIMED_OUT:
      return Outcome::TimedOut;
    case msg::STATUS_REJECTED:
      return Outcome::Rejected;
    case msg::STATUS_ABORTED:
      return Outcome::Aborted;
    case msg::STATUS_UNKNOWN:
      break;
  }
  return Outcome::TransportError;
}

void setError(GoalResult& out, msg::ErrorCode code, const std::string& field, int robot,
              const std::string& message) {
  out.errorCode = protocol::toString(code);
  out.inputError = protocol::fromWire(code);
  out.badInput = protocol::isInputError(code);
  out.errorField = field;
  out.errorRobot = robot;
  out.message = message;
}

// `types`: the robot types of the request (empty for a result fetched without it); a result
// whose trajectories are not of those types and their state sizes is not taken.
GoalResult fromResult(protocol::ReceivedResult&& received, const std::vector<RobotTypePtr>& types = {}) {
  const msg::Result& result = received.header;
  GoalResult out;
  out.goalId = protocol::toString(result.goal_id().uuid());
  out.serverId = result.server_id();
  out.outcome = outcomeOf(result.status());
  setError(out, result.error_code(), result.error_field(), result.error_robot(), result.message());
  std::string error = received.error;
  if (error.empty() && !types.empty()) error = protocol::checkAgainstRequest(received, types);
  if (error.empty()) {
    out.plan = std::move(received.plan);
    out.robotTypes = std::move(received.robotTypes);
  } else {
    out.outcome = Outcome::Aborted;
    out.message = error;
  }
  out.makespanS = result.makespan_s();
  out.sumOfCosts = result.sum_of_costs();
  out.feedbackSent = result.feedback_count();
  return out;
}

}  // namespace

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

  explicit Impl(ClientOptions o) : options(std::move(o)), receiver(options.resultLimits) {
    id = options.clientId.empty() ? defaultClientId() : options.clientId;
    if (id == protocol::kBroadcast || id.size() > kMaxIdLength) {
      throw std::invalid_argument(
          fmt::format("client id '{}' cannot route replies (not \"*\", at most {} characters)",
                      id.substr(0, kMaxIdLength), kMaxIdLength));
    }
    createEntities();
    housekeeper = std::thread([this] { housekeepingLoop(); });
  }

  ~Impl() {
    {
      std::lock_guard<std::mutex> lock(mutex);
      stopping = true;
      changed.notify_all();
    }
    housekeeper.join();
    endpoints.reset();
    // Whatever is still pending fails instead of leaving a future that never becomes ready.
    for (auto& [goalId, p] : pending) {
      if (p->done) continue;
      GoalResult r;
      r.goalId = p->idText;
      r.serverId = p->serverId;
      r.message = "the client was destroyed";
      p->promise.set_value(std::move(r));
    }
  }

  void createEntities() {
    endpoints = std::make_unique<protocol::Endpoints>(options.transport, "cipher-client/" + id);

    auto onReaderMatched = [this](dds::DataReader* reader, const dds::SubscriptionMatchedStatus& status) {
      std::lock_guard<std::mutex> lock(mutex);
      matched.update(reader, status.last_publication_handle, status.current_count_change);
      changed.notify_all();
    };
    writerListener.onMatched = [this](dds::DataWriter* writer, const dds::PublicationMatchedStatus& status) {
      std::lock_guard<std::mutex> lock(mutex);
      matched.update(writer, status.last_subscription_handle, status.current_count_change);
      changed.notify_all();
    };
    for (protocol::ReaderListener* l :
         {&statusListener, &responseListener, &feedbackListener, &resultListener, &cancelResponseListener}) {
      l->onMatched = onReaderMatched;
    }
    statusListener.onData = [this](dds::DataReader* r) { onStatus(r); };
    responseListener.onData = [this](dds::DataReader* r) { onResponse(r); };
    feedbackListener.onData = [this](dds::DataReader* r) { onFeedback(r); };
    resultListener.onData = [this](dds::DataReader* r) { onResult(r); };
    cancelResponseListener.onData = [this](dds::DataReader* r) { onCancelResponse(r); };

    using protocol::Role;
    namespace topics = protocol::topics;
    protocol::Endpoints& e = *endpoints;
    // Readers first: by the time a server matches our writers, our readers exist.
    responseReader = e.reader(e.routedTopic(topics::kGoalResponse, id), Role::Reply, &responseListener);
    feedbackReader = e.reader(e.routedTopic(topics::kFeedback, id), Role::Feedback, &feedbackListener);
    resultReader = e.reader(e.routedTopic(topics::kResult, id), Role::Result, &resultListener);
    cancelResponseReader =
        e.reader(e.routedTopic(topics::kCancelResponse, id), Role::Reply, &cancelResponseListener);
    statusReader = e.reader(e.topic(topics::kServerStatus), Role::Status, &statusListener);
    goalWriter = e.writer(topics::kGoal, Role::Request, &writerListener);
    cancelWriter = e.writer(topics::kCancelRequest, Role::Request, &writerListener);
    resultRequestWriter = e.writer(topics::kResultRequest, Role::Request, &writerListener);
  }

  // ---- matching ----

  bool has(const void* endpoint, const GuidPrefix_t& prefix) const { return matched.has(endpoint, prefix); }

  // The endpoints that must match a server's before goals go to it, with their names for errors.
  std::array<std::pair<const char*, const void*>, 7> serverFacingEndpoints() const {
    return {{{"goal writer", goalWriter},
             {"cancel writer", cancelWriter},
             {"result request writer", resultRequestWriter},
             {"response reader", responseReader},
             {"feedback reader", feedbackReader},
             {"result reader", resultReader},
             {"cancel response reader", cancelResponseReader}}};
  }

  // Every endpoint pair with this server matched in both directions (called with the lock).
  bool ready(const Server& server) const {
    if (!server.alive) return false;
    for (const auto& named : serverFacingEndpoints()) {
      if (!has(named.second, server.prefix)) return false;
    }
    return true;
  }

  // Why no server is ready (for the "no Cipher server" error): the servers whose status arrived
  // and our endpoints not matched with them yet (called with the lock).
  std::string notReady() const {
    std::vector<std::string> parts;
    for (const auto& [sid, server] : servers) {
      if (!server.alive) {
        parts.push_back(fmt::format("server {} has gone", sid));
        continue;
      }
      std::vector<std::string> missing;
      for (const auto& [name, endpoint] : serverFacingEndpoints()) {
        if (!has(endpoint, server.prefix)) missing.emplace_back(name);
      }
      if (!missing.empty()) {
        parts.push_back(fmt::format("server {} seen, not matched: {}", sid, fmt::join(missing, ", ")));
      } else if (!server.info.accepting) {
        parts.push_back(fmt::format("server {} is not accepting goals", sid));
      }
    }
    if (parts.empty()) {
      // Which discovery step is missing: the participant (PDP), or the status writer (EDP), or
      // the status sample itself.
      std::vector<dds::InstanceHandle_t> participants;
      if (endpoints) endpoints->participant()->get_discovered_participants(participants);
      dds::SubscriptionMatchedStatus matchedStatus;
      if (statusReader != nullptr) statusReader->get_subscription_matched_status(matchedStatus);
      return fmt::format(
          "no server status received; {} participant(s) discovered, {} status writer(s) matched",
          participants.size(), matchedStatus.current_count);
    }
    return fmt::format("{}", fmt::join(parts, "; "));
  }

  std::vector<ServerInfo> readyServers() const {
    std::vector<ServerInfo> out;
    for (const auto& [sid, server] : servers) {
      if (ready(server)) out.push_back(server.info);
    }
    std::sort(out.begin(), out.end(),
              [](const ServerInfo& a, const ServerInfo& b) { return a.load() < b.load(); });
    return out;
  }

  // The least loaded accepting server, counting my own goals not yet reflected in its status
  // (`wanted` only, when given; never one of `exclude`).
  const Server* pick(const std::string& wanted, const std::set<std::string>& exclude = {}) const {
    const Server* best = nullptr;
    double bestLoad = 0.0;
    for (const auto& [sid, server] : servers) {
      if (!wanted.empty() && sid != wanted) continue;
      if (exclude.count(sid) != 0) continue;
      if (!server.info.accepting || !ready(server)) continue;
      auto it = outstanding.find(sid);
      const double mine = it == outstanding.end() ? 0.0 : it->second;
      const double load = (server.info.queueLength + server.info.activeGoals + mine) /
                          std::max(1.0, static_cast<double>(server.info.workers));
      if (best == nullptr || load < bestLoad) {
        best = &server;
        bestLoad = load;
      }
    }
    return best;
  }

  // ---- incoming samples (DDS threads) ----

  // Why a status sample is not believed (empty: it is): ids that cannot route, numbers no
  // server has, an id that another live participant already holds.
  std::string implausible(const msg::ServerStatus& status, const GuidPrefix_t& sender) const {
    if (status.server_id().empty() || status.server_id() == protocol::kBroadcast ||
        status.server_id().size() > kMaxIdLength) {
      return fmt::format("server id '{}' cannot be addressed", status.server_id().substr(0, kMaxIdLength));
    }
    if (status.workers() == 0 || status.workers() > kMaxWorkers) {
      return fmt::format("server {} claims {} workers", status.server_id(), status.workers());
    }
    auto it = servers.find(status.server_id());
    if (it != servers.end() && it->second.prefix != sender && ready(it->second)) {
      return fmt::format("server id {} is already held by participant {}", status.server_id(),
                         protocol::toString(it->second.prefix));
    }
    return {};
  }

  void onStatus(dds::DataReader* reader) {
    msg::ServerStatus status;
    dds::SampleInfo info;
    std::lock_guard<std::mutex> lock(mutex);
    for (;;) {
      const protocol::Taken taken = protocol::takeNext(reader, status, info, malformed);
      if (taken == protocol::Taken::None) break;
      if (taken == protocol::Taken::Malformed) continue;
      if (!info.valid_data) {
        for (auto& [sid, server] : servers) {
          if (server.instance == info.instance_handle) server.alive = false;
        }
        continue;
      }
      const GuidPrefix_t sender = protocol::prefixOf(info.publication_handle);
      if (const std::string why = implausible(status, sender); !why.empty()) {
        ++unexpected;
        spdlog::warn("status ignored: {}", why);
        continue;
      }
      Server& server = servers[status.server_id()];
      server.prefix = sender;
      server.instance = info.instance_handle;
      server.alive = true;
      ServerInfo& s = server.info;
      s.id = status.server_id();
      s.version = status.version();
      s.hostname = status.hostname();
      s.pid = status.pid();
      s.workers = status.workers();
      s.queueCapacity = status.queue_capacity();
      s.queueLength = status.queue_length();
      s.activeGoals = status.active_goals();
      s.maxRobots = status.max_robots();
      s.goalsCompleted = status.goals_completed();
      s.accepting = status.accepting();
      s.defaultPlanner = status.default_planner();
      s.planners = status.planners();
    }
    changed.notify_all();
  }

  void finish(const std::shared_ptr<Pending>& p, GoalResult result) {
    // Called with the lock held.
    if (p->done) return;
    p->done = true;
    result.goalId = p->idText;
    if (result.serverId.empty()) result.serverId = p->serverId;
    result.feedbackReceived = p->feedbackReceived;
    result.resubmittedFrom = p->resubmittedFrom;
    result.roundTripS = std::chrono::duration<double>(Clock::now() - p->sent).count();
    pending.erase(p->id);
    if (--outstanding[p->serverId] <= 0) outstanding.erase(p->serverId);
    p->promise.set_value(std::move(result));
    changed.notify_all();
  }

  // The goal's server is gone (or never answered): resubmit it to another server it was not sent
  // to yet (GoalOptions::resubmit), else fail it. Returns the notice for onResubmit, if any.
  // Called with the lock.
  std::function<void()> lost(const std::shared_ptr<Pending>& p, const std::string& why) {
    const Server* next = p->resubmit ? pick({}, p->tried) : nullptr;
    if (next == nullptr) {
      fail(p, p->tried.size() > 1 ? fmt::format("{} (after resubmitting to {} servers)", why, p->tried.size())
                                  : why);
      return {};
    }
    const std::string from = p->serverId;
    receiver.drop(p->id);
    if (--outstanding[from] <= 0) outstanding.erase(from);
    p->serverId = next->info.id;
    p->serverPrefix = next->prefix;
    p->tried.insert(p->serverId);
    p->resubmittedFrom.push_back(from);
    p->accepted = false;
    p->sentAgain = false;
    p->nextSequence = 1;
    p->feedbackReceived = 0;
    p->parked.reset();
    p->deadline = Clock::now() + p->responseTimeout;
    ++outstanding[p->serverId];
    p->wire.server_id(p->serverId);
    spdlog::warn("goal={} {}; resubmitted to server {}", p->idText, why, p->serverId);
    if (!goalWriter->write(&p->wire)) {
      fail(p, fmt::format("{}; the goal could not be resubmitted to server {}", why, p->serverId));
      return {};
    }
    if (!p->onResubmit) return {};
    return [callback = p->onResubmit, from, to = p->serverId, why] { callback(from, to, why); };
  }

  void fail(const std::shared_ptr<Pending>& p, const std::string& message) {
    spdlog::warn("goal={} server={} transport error: {}", p->idText, p->serverId, message);
    receiver.drop(p->id);
    GoalResult r;
    r.outcome = Outcome::TransportError;
    r.errorCode = "transport_error";
    r.message = message;
    finish(p, std::move(r));
  }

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
  std::shared_ptr<Pending> pendingFrom(const GoalIdBytes& goal, const GuidPrefix_t& sender) {
    auto it = pending.find(goal);
    if (it == pending.end()) return nullptr;
    if (it->second->serverPrefix != sender) {
      ++unexpected;
      spdlog::debug("goal={} reply from participant {} ignored: the goal went to server {}",
                    it->second->idText, protocol::toString(sender), it->second->serverId);
      return nullptr;
    }
    return it->second;
  }

  void onResponse(dds::DataReader* reader) {
    msg::GoalResponse response;
    std::lock_guard<std::mutex> lock(mutex);
    takeReplies(reader, response, [&](const msg::GoalResponse& r, const GuidPrefix_t& sender) {
      const std::shared_ptr<Pending> p = pendingFrom(r.goal_id().uuid(), sender);
      if (!p) return;
      if (r.accepted()) {
        p->accepted = true;
        p->deadline = Clock::now() + boundedSeconds(p->timeLimitS) + p->resultMargin;
        spdlog::debug("goal={} accepted by server={} queue_position={}", p->idText, r.server_id(),
                      r.queue_position());
        return;
      }
      GoalResult rejected;
      rejected.outcome = Outcome::Rejected;
      rejected.serverId = r.server_id();
      setError(rejected, r.error_code(), r.error_field(), r.error_robot(), r.message());
      if (r.error_code() == msg::ERROR_PROTOCOL_MISMATCH) {
        // The server may be older than this client and not say what it expects.
        rejected.message += fmt::format(" (this client speaks protocol {})", msg::PROTOCOL_VERSION);
      }
      rejected.plan.status = PlanStatus::InvalidRequest;
      rejected.plan.reason = r.message();
      finish(p, std::move(rejected));
    });
  }

  void onFeedback(dds::DataReader* reader) {
    msg::Feedback feedback;
    takeReplies(reader, feedback, [&](const msg::Feedback& f, const GuidPrefix_t& sender) {
      ProgressCallback callback;
      {
        std::lock_guard<std::mutex> lock(mutex);
        const std::shared_ptr<Pending> from = pendingFrom(f.goal_id().uuid(), sender);
        if (!from) return;
        Pending& p = *from;
        if (f.sequence_number() != p.nextSequence) {
          spdlog::warn("goal={} progress sequence {} where {} was expected", p.idText, f.sequence_number(),
                       p.nextSequence);
        }
        p.nextSequence = f.sequence_number() + 1;
        ++p.feedbackReceived;
        callback = p.progress;
      }
      if (callback) callback(protocol::fromWire(f.event()), f.sequence_number(), f.elapsed_s());
      std::lock_guard<std::mutex> lock(mutex);
      auto it = pending.find(f.goal_id().uuid());
      if (it != pending.end() && it->second->parked &&
          it->second->feedbackReceived >= it->second->parked->header.feedback_count()) {
        const std::shared_ptr<Pending> p = it->second;
        finish(p, fromResult(std::move(*p->parked), p->types));
      }
    });
  }

  void onResult(dds::DataReader* reader) {
    std::lock_guard<std::mutex> lock(mutex);
    takeReplies(reader, part, [&](const msg::ResultPart& taken, const GuidPrefix_t& sender) {
      // Only parts that were asked for: of a pending goal from its server, or of a fetch from
      // the server asked. Anything else is not buffered at all.
      const GoalIdBytes goal = taken.goal_id().uuid();
      const auto fetch = fetchFrom.find(goal);
      const bool fetched = fetch != fetchFrom.end() && fetch->second == sender;
      if (!fetched && !pendingFrom(goal, sender)) {
        ++unexpected;
        return;
      }
      std::optional<protocol::ReceivedResult> whole;
      try {
        whole = receiver.add(taken);
      } catch (const std::exception& e) {
        spdlog::warn("{}", e.what());
        return;
      }
      if (whole) deliver(std::move(*whole));
    });
    changed.notify_all();
  }

  // A whole result: to its pending goal (after its last feedback) and to a fetchResult waiting
  // for it. Called with the lock.
  void deliver(protocol::ReceivedResult&& result) {
    const GoalIdBytes goalId = result.header.goal_id().uuid();
    auto it = pending.find(goalId);
    auto fetch = fetches.find(goalId);
    if (fetch != fetches.end()) {
      // Asked for again (fetchResult); a copy only when the goal is still pending as well.
      if (it == pending.end()) {
        fetch->second = std::move(result);
        return;
      }
      fetch->second = result;
    }
    if (it == pending.end()) return;
    const std::shared_ptr<Pending> p = it->second;
    if (p->feedbackReceived < result.header.feedback_count()) {
      // Feedback and result travel on different topics; give the last events a moment.
      p->parked = std::move(result);
      p->parkedAt = Clock::now();
    } else {
      finish(p, fromResult(std::move(result), p->types));
    }
  }

  void onCancelResponse(dds::DataReader* reader) {
    msg::CancelResponse response;
    std::lock_guard<std::mutex> lock(mutex);
    takeReplies(reader, response, [&](const msg::CancelResponse& r, const GuidPrefix_t& sender) {
      auto server = servers.find(r.server_id());
      if (server == servers.end() || server->second.prefix != sender) {
        ++unexpected;  // not from the server it names
        return;
      }
      auto it = cancelReplies.find(r.goal_id().uuid());
      if (it != cancelReplies.end()) it->second.push_back(r);
    });
    changed.notify_all();
  }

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

  // ---- timeouts and lost servers ----

  void housekeepingLoop() {
    std::unique_lock<std::mutex> lock(mutex);
    while (!stopping) {
      changed.wait_for(lock, Millis(20));
      // Goals some server's reader has not acknowledged yet (asked outside the lock: DDS takes its
      // own locks); only needed when a goal is past its response deadline.
      bool undelivered = false;
      const bool overdue = std::any_of(pending.begin(), pending.end(), [](const auto& entry) {
        return !entry.second->done && !entry.second->accepted && Clock::now() > entry.second->deadline;
      });
      if (overdue) {
        lock.unlock();
        undelivered = goalWriter->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(0, 0)) !=
                      ReturnCode_t::RETCODE_OK;
        lock.lock();
        if (stopping) break;
      }
      const auto now = Clock::now();
      std::vector<std::shared_ptr<Pending>> snapshot;
      for (auto& [goalId, p] : pending) snapshot.push_back(p);
      std::vector<std::function<void()>> notices;
      for (const auto& p : snapshot) {
        if (p->done) continue;
        if (p->parked && now - p->parkedAt > Millis(500)) {
          spdlog::warn("goal={} result arrived with {} of {} progress events", p->idText, p->feedbackReceived,
                       p->parked->header.feedback_count());
          finish(p, fromResult(std::move(*p->parked), p->types));
        } else if (!has(resultReader, p->serverPrefix) || !has(responseReader, p->serverPrefix)) {
          notices.push_back(lost(p, fmt::format("lost the connection to server {}", p->serverId)));
        } else if (now > p->deadline && !p->accepted && undelivered && now < p->deadline + p->deliveryGrace) {
          continue;  // the server may not have matched us yet: its reader has not acknowledged
        } else if (now > p->deadline && !p->accepted && !p->sentAgain) {
          // The server has the goal but its response may be lost (sent before the server had
          // matched our reply readers): send the goal once more; the server answers it again.
          p->sentAgain = true;
          p->deadline = now + p->responseTimeout;
          spdlog::info("goal={} no response from server {} within {} ms; sending the goal again", p->idText,
                       p->serverId, p->responseTimeout.count());
          if (!goalWriter->write(&p->wire)) {
            notices.push_back(
                lost(p, fmt::format("the goal could not be sent again to server {}", p->serverId)));
          }
        } else if (now > p->deadline && !p->accepted) {
          // A server that never answers (hung, or not a real server) is treated like a lost one.
          notices.push_back(lost(p, fmt::format("no response from server {}", p->serverId)));
        } else if (now > p->deadline) {
          fail(p, fmt::format("no result from server {} within the time limit + {} ms", p->serverId,
                              p->resultMargin.count()));
        }
      }
      lock.unlock();  // callbacks may call back into the client
      for (const auto& notice : notices) {
        if (notice) notice();
      }
      lock.lock();
    }
  }

  // The server a pending goal is with now (it changes when the goal is resubmitted).
  std::string serverOf(const std::string& goalText) const {
    const auto goal = protocol::parseGoalId(goalText);
    std::lock_guard<std::mutex> lock(mutex);
    if (!goal) return {};
    auto it = pending.find(*goal);
    return it == pending.end() ? std::string() : it->second->serverId;
  }
};

Client::Client(ClientOptions options) : impl_(std::make_unique<Impl>(std::move(options))) {}
Client::~Client() = default;

unsigned long long Client::foreignSamples() const {
  return impl_->foreign.load();
}

unsigned long long Client::unexpectedSamples() const {
  return impl_->unexpected.load();
}

unsigned long long Client::malformedSamples() const {
  return impl_->malformed.total();
}

const std::string& Client::id() const {
  return impl_->id;
}

std::vector<ServerInfo> Client::servers() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->readyServers();
}

bool Client::waitForServers(Millis timeout, std::size_t count) {
  std::unique_lock<std::mutex> lock(impl_->mutex);
  return impl_->changed.wait_for(lock, timeout, [&] {
    std::size_t n = 0;
    for (const auto& s : impl_->readyServers()) n += s.accepting ? 1 : 0;
    return n >= count;
  });
}

GoalHandle Client::sendGoal(const Problem& problem, const PlanRequest& request, ProgressCallback progress,
                            const GoalOptions& options) {
  auto p = std::make_shared<Impl::Pending>();
  p->id = protocol::newGoalId();
  p->idText = protocol::toString(p->id);
  p->progress = std::move(progress);
  p->timeLimitS = request.timeLimitS;
  p->resultMargin = options.resultMargin;
  GoalHandle handle;
  handle.goalId_ = p->idText;
  handle.client_ = this;
  handle.result_ = p->promise.get_future().share();

  p->resubmit = options.resubmit;
  p->onResubmit = options.onResubmit;
  p->responseTimeout = options.responseTimeout;
  p->deliveryGrace = options.serverTimeout;
  msg::Goal& goal = p->wire;
  goal.client_id(impl_->id);
  goal.goal_id().uuid(p->id);
  goal.protocol_version(msg::PROTOCOL_VERSION);
  protocol::fillGoal(goal, request);
  goal.problem(protocol::toWire(problem));
  for (const Robot& robot : problem.robots) p->types.push_back(robot.type);
  // A goal travels as one sample (idl/cipher_planning.idl, MAX_GOAL_BYTES): refused here, typed.
  const std::size_t bytes = 4 + msg::Goal::getCdrSerializedSize(goal);
  if (bytes > msg::MAX_GOAL_BYTES) {
    GoalResult r;
    r.outcome = Outcome::Rejected;
    r.goalId = p->idText;
    setError(
        r, msg::ERROR_LIMIT_EXCEEDED, "problem", -1,
        fmt::format("field 'problem': the goal encodes to {} bytes, over the limit of {} bytes of one "
                    "request ({} obstacles, {} robots)",
                    bytes, msg::MAX_GOAL_BYTES, problem.workspace.obstacles.size(), problem.robots.size()));
    r.plan.status = PlanStatus::InvalidRequest;
    r.plan.reason = r.message;
    p->promise.set_value(std::move(r));
    return handle;
  }

  std::unique_lock<std::mutex> lock(impl_->mutex);
  const Impl::Server* server = nullptr;
  impl_->changed.wait_for(lock, options.serverTimeout, [&] {
    server = impl_->pick(options.serverId);
    return server != nullptr || impl_->stopping;
  });
  p->sent = Clock::now();
  if (server == nullptr) {
    GoalResult r;
    r.goalId = p->idText;
    r.serverId = options.serverId;
    r.errorCode = "transport_error";
    r.message =
        options.serverId.empty()
            ? fmt::format("no Cipher server on DDS domain {} within {} ms ({})",
                          impl_->options.transport.domain, options.serverTimeout.count(), impl_->notReady())
            : fmt::format("server {} not found on DDS domain {} within {} ms ({})", options.serverId,
                          impl_->options.transport.domain, options.serverTimeout.count(), impl_->notReady());
    p->promise.set_value(std::move(r));
    return handle;
  }
  p->serverId = server->info.id;
  p->serverPrefix = server->prefix;
  p->tried.insert(p->serverId);
  handle.serverId_ = p->serverId;
  goal.server_id(p->serverId);
  p->deadline = p->sent + options.responseTimeout;
  impl_->pending[p->id] = p;
  ++impl_->outstanding[p->serverId];
  spdlog::debug("goal={} sending to server={} robots={}", p->idText, p->serverId, problem.robots.size());
  if (!impl_->goalWriter->write(&goal)) impl_->fail(p, "the goal could not be written");
  return handle;
}

bool GoalHandle::cancel(Millis timeout) const {
  if (client_ == nullptr || serverId_.empty()) return false;
  std::string server = client_->impl_->serverOf(goalId_);  // after a resubmission: the new one
  if (server.empty()) server = serverId_;
  return client_->cancel(goalId_, server, timeout) == CancelOutcome::Accepted;
}

CancelOutcome Client::cancel(const std::string& goalIdText, const std::string& serverId, Millis timeout) {
  const auto id = protocol::parseGoalId(goalIdText);
  if (!id) return CancelOutcome::UnknownGoal;
  std::unique_lock<std::mutex> lock(impl_->mutex);
  // Targets: the named server, or every server known so far (waiting briefly for discovery).
  std::vector<std::string> targets;
  const auto found = [&] {
    targets.clear();
    for (const auto& [sid, server] : impl_->servers) {
      if ((serverId.empty() || sid == serverId) && impl_->ready(server)) targets.push_back(sid);
    }
    return !targets.empty();
  };
  CancelOutcome outcome = CancelOutcome::NoAnswer;
  const auto answered = [&] {
    std::size_t unknown = 0;
    bool notOwner = false;
    for (const auto& r : impl_->cancelReplies[*id]) {
      if (r.code() == msg::CANCEL_ACCEPTED || r.code() == msg::CANCEL_ALREADY_DONE) {
        outcome = r.code() == msg::CANCEL_ACCEPTED ? CancelOutcome::Accepted : CancelOutcome::AlreadyDone;
        return true;
      }
      notOwner = notOwner || r.code() == msg::CANCEL_NOT_OWNER;
      ++unknown;
    }
    if (unknown < targets.size()) return false;
    outcome = notOwner ? CancelOutcome::NotOwner : CancelOutcome::UnknownGoal;
    return true;
  };
  impl_->cancelReplies[*id].clear();
  msg::CancelRequest request;
  request.server_id(serverId.empty() ? protocol::kBroadcast : serverId);
  const auto asked =
      impl_->ask(lock, Clock::now() + timeout, impl_->cancelWriter, request, *id, found, answered);
  impl_->cancelReplies.erase(*id);
  return asked == Impl::Asked::NoServer ? CancelOutcome::NoServer : outcome;
}

std::optional<GoalResult> Client::fetchResult(const std::string& goalIdText, const std::string& serverId,
                                              Millis timeout) {
  const auto id = protocol::parseGoalId(goalIdText);
  if (!id) return std::nullopt;
  std::unique_lock<std::mutex> lock(impl_->mutex);
  const auto found = [&] {
    auto it = impl_->servers.find(serverId);
    return it != impl_->servers.end() && impl_->ready(it->second);
  };
  auto& fetched = impl_->fetches[*id];
  fetched.reset();
  msg::ResultRequest request;
  request.server_id(serverId);
  const auto foundAndNoted = [&] {
    if (!found()) return false;
    impl_->fetchFrom[*id] = impl_->servers.at(serverId).prefix;  // parts accepted from it only
    return true;
  };
  impl_->ask(lock, Clock::now() + timeout, impl_->resultRequestWriter, request, *id, foundAndNoted,
             [&] { return fetched.has_value(); });
  std::optional<GoalResult> out;
  if (fetched) out = fromResult(std::move(*fetched));
  impl_->fetches.erase(*id);
  impl_->fetchFrom.erase(*id);
  impl_->receiver.drop(*id);
  return out;
}

}  // namespace cipher::client

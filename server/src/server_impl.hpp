#pragma once

// Inside the server library: Server::Impl, the state behind a Server. server.cpp: construction,
// the DDS entities, the unique id and the shutdown; server_requests.cpp: goals, cancels and
// result requests (the dispatcher thread) and the result cache; server_replies.cpp: replies
// held until the client's readers match (the replier thread) and results sent in parts;
// server_workers.cpp: planning (the worker pool) and its progress feedback;
// server_status.cpp: the ServerStatus sample and its publishing thread.

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "cipher/planning/progress.hpp"
#include "cipher/planning/registry.hpp"
#include "cipher/planning/run.hpp"
#include "cipher/protocol/convert.hpp"
#include "cipher/protocol/dds.hpp"
#include "cipher/protocol/endpoints.hpp"
#include "cipher/protocol/result_parts.hpp"
#include "cipher/protocol/security.hpp"
#include "cipher/server/server.hpp"

namespace cipher::server {

namespace dds = eprosima::fastdds::dds;
using protocol::GoalIdBytes;
using protocol::GuidPrefix_t;
using Clock = std::chrono::steady_clock;
using eprosima::fastrtps::types::ReturnCode_t;

namespace detail {

/// Why a goal is not planned (at admission) or was refused while planning: the wire error code
/// with the field, robot and message that go with it.
struct Rejection {
  msg::ErrorCode code = msg::ERROR_NONE;
  std::string field;
  int robot = -1;
  std::string message;
};

Rejection rejectionOf(const InputError& e);

/// A goal refused for a service reason (not its content alone): e.g. the plan a replan names is
/// not kept (server_plans.cpp).
struct ServiceError : std::runtime_error {
  explicit ServiceError(Rejection r) : std::runtime_error(r.message), rejection(std::move(r)) {}
  Rejection rejection;
};

}  // namespace detail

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
    bool withoutDependencies = false;
    /// A replan (protocol 6): its input; by id (`basedOn`), `replan->previous` is filled from the
    /// kept plan once that plan exists (`baseLoaded`).
    std::optional<ReplanInput> replan;
    FleetChange fleet;  // robots the replan removes and adds
    std::optional<GoalIdBytes> basedOn;
    bool baseLoaded = false;
    /// The kept plan's robots' bounding radii: with `replan->previous.execution` (its
    /// dependencies), what deriving the replan's dependencies reuses (empty: derived in full).
    std::vector<double> baseRadii;
    /// The solved plan's refined decomposition (Plan::decomposition, in memory only), set by the
    /// planning thread before the result is published: kept with the plan for replans by id.
    std::shared_ptr<const Decomposition> decomposition;
    std::atomic<unsigned long long> feedbackSequence{0};
  };

  // Progress events of one goal, streamed as Feedback samples from the planning thread.
  class FeedbackStream : public ProgressObserver {
   public:
    FeedbackStream(Impl& impl, Goal& goal) : impl_(impl), goal_(goal), started_(Clock::now()) {}
    void onEvent(const ProgressEvent& event) override;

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
  // Solved plans kept for replans by id (server_plans.cpp): until plan_keep_s after they were
  // sent, at most plan_keep_count of them holding at most plan_keep_mb; the oldest go first.
  // Ids no longer kept are remembered (the latest kExpiredRemembered) so a replan naming one
  // is told the plan expired, not that it never existed.
  struct KeptPlan {
    std::shared_ptr<const protocol::OutgoingResult> result;  // its trajectories are the plan
    std::shared_ptr<const Decomposition> decomposition;      // the plan's, may be null (not sent)
    Owner owner;
    Clock::time_point expires;
    std::size_t bytes = 0;
  };
  std::map<GoalIdBytes, KeptPlan> keptPlans;
  std::deque<GoalIdBytes> keptOrder;  // oldest first
  std::size_t keptBytes = 0;
  std::map<GoalIdBytes, std::string> expiredPlans;  // why each is no longer kept
  std::deque<GoalIdBytes> expiredOrder;
  // Replans accepted while the goal whose plan they continue was still queued or planning.
  std::multimap<GoalIdBytes, std::shared_ptr<Goal>> waitingForBase;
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

  // ---- lifetime (server.cpp) ----

  explicit Impl(ServerConfig c);
  ~Impl() { shutdown(); }
  void createEntities();

  Owner ownerOf(const GuidPrefix_t& participant) const;

  // The goal's own participant, the same authenticated identity, or an admin identity (CN in
  // `admins`, DDS-Security only) may cancel a goal or fetch its result.
  bool mayControl(const Owner& owner, const GuidPrefix_t& requester) const;

  void notifyRequests();

  // A server id is unique in its domain: another live server's status with the same id (kept on
  // offer, TRANSIENT_LOCAL) within unique_id_wait_s makes this one refuse to start.
  void requireUniqueId();

  void shutdown();

  // ---- replies (server_replies.cpp) ----

  // Sends a reply once the reply writers `writers` have matched the readers of the client
  // participant `client`, so it reaches it (RELIABLE only covers matched readers); after
  // client_match_timeout_s it is sent anyway. Never blocks the caller. Replies to one client keep
  // their order.
  void defer(const GuidPrefix_t& client, std::vector<dds::DataWriter*> writers,
             std::function<void(bool matched)> send);
  bool matchedAll(const GuidPrefix_t& client, const std::vector<dds::DataWriter*>& writers);
  void replyLoop();
  void stopReplier();

  // Sends a result as its parts (no sample is fragmented by Fast DDS). The result writer keeps
  // every unacknowledged part (KEEP_ALL), so a write blocks while its history is full; it is
  // retried until the client has had kResultWriteTimeout to take the parts.
  void writeResult(const protocol::OutgoingResult& result, const std::string& clientId,
                   const std::string& goalText);

  // ---- requests (dispatcher thread, server_requests.cpp) ----

  void dispatchLoop();

  // Takes every sample of `reader` and hands the well-formed ones with their sender to `handle`;
  // malformed ones are dropped (and reported), never thrown.
  template <typename Sample, typename Handle>
  void drain(dds::DataReader* reader, Handle handle);  // defined (and used) in server_requests.cpp

  static bool routable(const std::string& clientId);
  void drainGoals();
  void drainCancels();
  void drainResultRequests();

  // Checks everything that can be checked before planning: the problem (with this server's
  // limits), goal and yaw tolerances, planner id, options and robot types. Throws InputError.
  std::shared_ptr<Goal> admit(const msg::Goal& wire, const GuidPrefix_t& prefix);

  void handleGoal(const msg::Goal& wire, const GuidPrefix_t& prefix);
  // A replan by id at admission: its base plan must be kept (then its input is checked against
  // it now) or still being made. Throws ServiceError or InputError.
  void admitReplanBase(Goal& goal, const GuidPrefix_t& prefix);
  // What continuationOf (with the fleet change applied) refuses of a replan whose previous plan is
  // known. Throws InputError naming the field and robot.
  static void checkReplan(const Goal& goal);

  // A client that got no GoalResponse in time sends its goal once more (same id); the owner gets
  // the acceptance again, and the result when the goal has finished meanwhile. Idempotent: the
  // goal is not queued twice.
  void answerRepeatedGoal(const msg::Goal& wire, const GuidPrefix_t& prefix,
                          std::shared_ptr<const protocol::OutgoingResult> result);

  std::shared_ptr<protocol::OutgoingResult> resultFor(const Goal& goal) const;
  void publishResult(const std::shared_ptr<Goal>& goal, std::shared_ptr<protocol::OutgoingResult> sent);
  void cancelQueued(const std::shared_ptr<Goal>& goal, const std::string& why);
  void handleCancel(const msg::CancelRequest& request, const GuidPrefix_t& prefix);
  void handleResultRequest(const msg::ResultRequest& request, const GuidPrefix_t& prefix);
  void cancelGoalsOf(const GuidPrefix_t& prefix);

  // ---- kept plans and replans (server_plans.cpp) ----

  // Where the plan a replan continues is (with `mutex` held): Ready (loaded into the goal's
  // replan input), or Pending (its goal is still queued or planning). Throws ServiceError:
  // unknown, expired, not solved, or another participant's.
  enum class Base { Ready, Pending };
  // Who may continue a plan: anyone naming its id without DDS-Security, else as mayControl.
  bool mayContinue(const Owner& owner, const GuidPrefix_t& requester) const;
  Base resolveBaseLocked(Goal& goal, const GuidPrefix_t& requester);
  // Queues an accepted goal, or parks a replan until its base plan is done; false (and `failed`
  // set) when the base is gone.
  bool enqueueLocked(const std::shared_ptr<Goal>& goal, detail::Rejection& failed);
  void keepPlanLocked(const Goal& goal, const std::shared_ptr<const protocol::OutgoingResult>& result);
  void forgetPlanLocked(GoalIdBytes planId, std::string why);  // by value: callers pass keptOrder.front()
  void expirePlansLocked(Clock::time_point now);
  void removeWaitingLocked(const std::shared_ptr<Goal>& goal);
  // The replans waiting for `base`, queued now that it finished (or refused: it did not succeed).
  void releaseWaiters(const GoalIdBytes& base);
  void refuse(const std::shared_ptr<Goal>& goal, const detail::Rejection& why);

  // ---- planning (worker threads, server_workers.cpp) ----

  void workerLoop();

  // The `threads` option of a goal whose planner has one: the goal's own or the configured
  // default, capped by the cores not busy with the other `running - 1` running goals.
  std::map<std::string, std::string> threadsFor(const Goal& goal, std::size_t running) const;

  void plan(const std::shared_ptr<Goal>& goal, std::map<std::string, std::string> options);
  // A planner's plan into the result sent: dependencies derived (unless the goal says not),
  // header filled, trajectories moved with their robots' types; the plan's decomposition to the
  // goal (kept with the plan).
  void finishPlan(Goal& goal, Plan plan, protocol::OutgoingResult& sent) const;

  // ---- status (server_status.cpp) ----

  void markStatusDirty();  // called with `mutex` held
  msg::ServerStatus statusSample() const;
  void statusLoop();
};

}  // namespace cipher::server

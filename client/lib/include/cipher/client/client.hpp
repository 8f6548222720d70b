#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <future>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cipher/model/errors.hpp"
#include "cipher/model/plan.hpp"
#include "cipher/model/problem.hpp"
#include "cipher/planning/progress.hpp"
#include "cipher/planning/run.hpp"
#include "cipher/protocol/transport_options.hpp"
#include "cipher/replanning/fleet_change.hpp"
#include "cipher/replanning/replan.hpp"

namespace cipher::client {

using Millis = std::chrono::milliseconds;

struct ClientOptions {
  /// Clients announce themselves to servers only (TransportOptions::clientDiscovery).
  protocol::TransportOptions transport = protocol::TransportOptions::forClient();
  /// Routes every reply to this process; empty: "<hostname>-<pid>-<random>". Not "*".
  std::string clientId;
  /// Memory for results still arriving (parts of this client's own goals only).
  protocol::ResultLimits resultLimits;
};

/// One server as its ServerStatus describes it.
struct ServerInfo {
  std::string id;
  std::string version;
  std::string hostname;
  int pid = 0;
  unsigned workers = 0;
  unsigned queueCapacity = 0;
  unsigned queueLength = 0;
  unsigned activeGoals = 0;
  unsigned maxRobots = 0;
  unsigned long long goalsCompleted = 0;
  bool accepting = false;
  std::string defaultPlanner;
  std::vector<std::string> planners;
  /// (queued + running) per worker.
  double load() const { return workers == 0 ? 1e9 : double(queueLength + activeGoals) / double(workers); }
};

/// How a goal ended, as the client sees it. TransportError: no server, server lost, or no answer
/// within the timeouts (never a hang).
enum class Outcome { Succeeded, Aborted, Canceled, TimedOut, Rejected, TransportError };
const char* toString(Outcome outcome);

struct GoalResult {
  Outcome outcome = Outcome::TransportError;
  std::string goalId;
  std::string serverId;
  /// Wire error code name ("start_in_obstacle", "queue_full", ...), "none" when succeeded.
  std::string errorCode = "none";
  /// The core input error when the goal was rejected for its content.
  std::optional<InputErrorCode> inputError;
  bool badInput = false;  ///< rejected because of the request itself (CLI exit code 2)
  std::string errorField;
  int errorRobot = -1;
  std::string message;
  Plan plan;  ///< status, timing, dt and (when succeeded) the validated trajectories
  /// The robot type the server named for each trajectory of `plan` (built-in, or one of the
  /// problem's robot_types rows); the client checked them against the request's types.
  std::vector<std::string> robotTypes;
  double makespanS = 0.0;
  double sumOfCosts = 0.0;
  unsigned long long feedbackSent = 0;      ///< as the server reports
  unsigned long long feedbackReceived = 0;  ///< progress events delivered to the callback
  double roundTripS = 0.0;                  ///< goal written -> result received
  /// Servers this goal was resubmitted away from (lost, or never answered), in order.
  std::vector<std::string> resubmittedFrom;
};

/// Told (from the client's housekeeping thread) that a goal moved from server `from` to `to`.
using ResubmitCallback =
    std::function<void(const std::string& from, const std::string& to, const std::string& why)>;

/// Called from a DDS thread for each progress event, in order (sequence 1, 2, ...).
using ProgressCallback =
    std::function<void(const ProgressEvent& event, unsigned long long sequence, double elapsedS)>;

struct GoalOptions {
  std::string serverId;        ///< empty: the least loaded accepting server
  Millis serverTimeout{5000};  ///< to find a server and match its endpoints
  /// Goal written -> GoalResponse. While the client's goal writer has samples some server's
  /// reader has not acknowledged (a server busy discovering many new clients may not know ours
  /// yet: DDS matching is one-sided; the check is per writer, not per goal) the wait goes on, at
  /// most serverTimeout longer. Then the goal is sent to the same server once more (its
  /// response may have gone out before the server had matched our readers; the server answers
  /// a repeated goal of its owner again, without queueing it twice), and only when that gets no
  /// response within another responseTimeout does the server count as lost.
  Millis responseTimeout{10000};
  Millis resultMargin{10000};  ///< result expected by time limit + this after acceptance
  /// When the server disappears (or gives no GoalResponse within responseTimeout), send the goal
  /// to another accepting server, each server at most once; false: fail with TransportError.
  bool resubmit = true;
  ResubmitCallback onResubmit;
  /// true: the server leaves the plan's execution dependencies out (Plan::execution unset).
  bool withoutDependencies = false;
};

/// A replan (protocol 6, idl/README.md "Replanning"): continue the plan the fleet follows from
/// `input.t0` on it. The plan is named by the id of the goal that made it (`basedOn`: the server
/// that answered it keeps it, so GoalOptions::serverId must name that server, and the goal is
/// never resubmitted elsewhere) or sent in full (`basedOn` empty: `input.previous`, recorded in
/// the new plan as `input.basedOn`; the whole goal must stay within MAX_GOAL_BYTES). The new
/// plan's Plan::continuation says what it continues and which robots were replanned, removed and
/// added.
struct ReplanGoal {
  std::string basedOn;
  ReplanInput input;
  /// Robots leaving and joining at t0; the new plan is then one of the changed fleet
  /// (applyFleetChange(problem, input, change).instance: kept robots in order, then the added).
  FleetChange change;
};

class Client;

/// A goal in flight. The future always becomes ready (result, rejection or transport error).
class GoalHandle {
 public:
  const std::string& goalId() const { return goalId_; }
  const std::string& serverId() const { return serverId_; }
  std::shared_future<GoalResult> result() const { return result_; }
  /// Asks the server to cancel; true when it accepted (the result then says CANCELED).
  bool cancel(Millis timeout = Millis(2000)) const;

 private:
  friend class Client;
  std::string goalId_;
  std::string serverId_;
  std::shared_future<GoalResult> result_;
  Client* client_ = nullptr;
};

/// NotOwner: the goal belongs to another participant (only its sender may cancel it).
enum class CancelOutcome { Accepted, AlreadyDone, UnknownGoal, NotOwner, NoServer, NoAnswer };
const char* toString(CancelOutcome outcome);

/// The Cipher DDS client: discovers servers (ServerStatus), sends goals with a progress callback,
/// returns a future of the result, cancels. Replies are routed to this client only (content
/// filter on client_id, evaluated by the server's writers). Thread-safe.
class Client {
 public:
  /// Throws std::runtime_error when the DDS entities cannot be created.
  explicit Client(ClientOptions options = {});
  ~Client();
  Client(const Client&) = delete;
  Client& operator=(const Client&) = delete;

  const std::string& id() const;

  /// Servers currently alive, least loaded first.
  std::vector<ServerInfo> servers() const;
  /// Waits until at least `count` accepting servers are known (and matched). False on timeout.
  bool waitForServers(Millis timeout, std::size_t count = 1);

  GoalHandle sendGoal(const Problem& problem, const PlanRequest& request, ProgressCallback progress = {},
                      const GoalOptions& options = {});
  /// Sends a replan of `problem` (the instance the previous plan solves). A bad id, or a replan
  /// by id without a server named, is Rejected at once (badInput, field `based_on` / `server`).
  GoalHandle sendReplan(const Problem& problem, const ReplanGoal& replan, const PlanRequest& request,
                        ProgressCallback progress = {}, const GoalOptions& options = {});

  /// Cancels a goal by id: to `serverId`, or to every server when empty. Servers cancel only
  /// goals this client's participant sent (others: NotOwner).
  CancelOutcome cancel(const std::string& goalId, const std::string& serverId = {},
                       Millis timeout = Millis(2000));

  /// Asks `serverId` for the result of a finished goal again (kept for a while by the server);
  /// only this client's own goals (errorCode "not_owner" otherwise).
  std::optional<GoalResult> fetchResult(const std::string& goalId, const std::string& serverId,
                                        Millis timeout = Millis(2000));

  /// Reply samples that reached this process but were addressed to another client (0 when the
  /// routing filter works; for diagnostics and tests).
  unsigned long long foreignSamples() const;
  /// Replies addressed to this client that were dropped: not from the server the goal (or the
  /// fetch or cancel) went to, result parts nobody asked for, implausible server statuses.
  unsigned long long unexpectedSamples() const;
  /// Samples that did not decode (dropped, see protocol/guarded.hpp).
  unsigned long long malformedSamples() const;

  struct Impl;

 private:
  GoalHandle send(const Problem& problem, const PlanRequest& request, ProgressCallback progress,
                  const GoalOptions& options, const ReplanGoal* replan);
  friend class GoalHandle;  // asks which server a resubmitted goal is with now
  std::unique_ptr<Impl> impl_;
};

}  // namespace cipher::client

// Requests, taken by the dispatcher thread: goals (checked, queued or rejected, answered again
// when sent again), cancels and result requests; finished results and their cache.

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>

#include "cipher/planning/admission.hpp"
#include "server_impl.hpp"

namespace cipher::server {

namespace {

using protocol::kMaxIdLength;

}  // namespace

namespace detail {

Rejection rejectionOf(const InputError& e) {
  return {protocol::toWire(e.code()), e.field(), e.robot(), e.what()};
}

}  // namespace detail

void Server::Impl::dispatchLoop() {
  for (;;) {
    std::vector<GuidPrefix_t> lost;
    {
      std::unique_lock<std::mutex> lock(mutex);
      requestsAvailable.wait_for(lock, std::chrono::milliseconds(200),
                                 [&] { return requestsPending || stopDispatch; });
      if (stopDispatch) return;
      requestsPending = false;
      lost.swap(lostClients);
      expirePlansLocked(Clock::now());
    }
    drainGoals();
    drainCancels();
    drainResultRequests();
    for (const GuidPrefix_t& prefix : lost) cancelGoalsOf(prefix);
  }
}

template <typename Sample, typename Handle>
void Server::Impl::drain(dds::DataReader* reader, Handle handle) {
  Sample sample;
  dds::SampleInfo info;
  for (protocol::Taken taken;
       (taken = protocol::takeNext(reader, sample, info, endpoints->malformed())) != protocol::Taken::None;) {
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

bool Server::Impl::routable(const std::string& clientId) {
  return !clientId.empty() && clientId != protocol::kBroadcast && clientId.size() <= kMaxIdLength;
}

void Server::Impl::drainGoals() {
  drain<msg::Goal>(goalReader, [this](const msg::Goal& g, const GuidPrefix_t& from) { handleGoal(g, from); });
}

void Server::Impl::drainCancels() {
  drain<msg::CancelRequest>(
      cancelReader, [this](const msg::CancelRequest& r, const GuidPrefix_t& from) { handleCancel(r, from); });
}

void Server::Impl::drainResultRequests() {
  drain<msg::ResultRequest>(
      resultRequestReader,
      [this](const msg::ResultRequest& r, const GuidPrefix_t& from) { handleResultRequest(r, from); });
}

std::shared_ptr<Server::Impl::Goal> Server::Impl::admit(const msg::Goal& wire, const GuidPrefix_t& prefix) {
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
  goal->withoutDependencies = wire.without_dependencies();
  if (wire.replan().enabled()) {
    goal->replan = protocol::replanOf(wire.replan(), goal->problem.robots.size());
    goal->fleet = protocol::fleetChangeOf(wire.replan(), goal->problem, wireLimits);
    const std::size_t fleet = goal->problem.robots.size() + goal->fleet.added.size();
    if (fleet > config.maxRobots + goal->fleet.removed.size()) {
      throw InputError(InputErrorCode::LimitExceeded, "replan.added", -1,
                       fmt::format("the fleet would have {} robots, over this server's max_robots = {}",
                                   fleet - std::min(fleet, goal->fleet.removed.size()), config.maxRobots));
    }
    goal->basedOn = protocol::basedOnOf(wire.replan());
    goal->baseLoaded = !goal->basedOn;
    if (goal->baseLoaded) checkReplan(*goal);  // sent in full: check it now
  }
  return goal;
}

void Server::Impl::handleGoal(const msg::Goal& wire, const GuidPrefix_t& prefix) {
  const GoalIdBytes goalId = wire.goal_id().uuid();
  const std::string idText = protocol::toString(goalId);
  detail::Rejection rejection;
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
    } else if (queue.size() + awaitingResponse + waitingForBase.size() >= config.queueSize) {
      rejection = {msg::ERROR_QUEUE_FULL, "", -1,
                   fmt::format("the queue is full ({} goals waiting, {} running)",
                               queue.size() + awaitingResponse + waitingForBase.size(), active)};
    }
    position = queue.size() + awaitingResponse + waitingForBase.size();
  }
  if (repeated) {
    answerRepeatedGoal(wire, prefix, repeatedResult);
    return;
  }
  if (rejection.code == msg::ERROR_NONE) {
    try {
      goal = admit(wire, prefix);
      if (goal->basedOn) admitReplanBase(*goal, prefix);
    } catch (const InputError& e) {
      rejection = detail::rejectionOf(e);
    } catch (const detail::ServiceError& e) {
      rejection = e.rejection;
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
          bool gone = false;
          detail::Rejection failed;
          {
            std::lock_guard<std::mutex> lock(mutex);
            --awaitingResponse;
            if (goal->cancel.cancelled()) return;  // cancelled meanwhile: already answered
            shuttingDown = !accepting;
            if (!shuttingDown) gone = !enqueueLocked(goal, failed);
            markStatusDirty();
          }
          if (shuttingDown) cancelQueued(goal, "the server is shutting down");
          if (gone) refuse(goal, failed);
        });
}

void Server::Impl::answerRepeatedGoal(const msg::Goal& wire, const GuidPrefix_t& prefix,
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

std::shared_ptr<protocol::OutgoingResult> Server::Impl::resultFor(const Goal& goal) const {
  auto result = std::make_shared<protocol::OutgoingResult>();
  msg::Result& header = result->header;
  header.client_id(goal.clientId);
  header.goal_id().uuid(goal.id);
  header.server_id(id);
  header.planner(goal.request.planner);
  header.error_robot(-1);
  return result;
}

void Server::Impl::publishResult(const std::shared_ptr<Goal>& goal,
                                 std::shared_ptr<protocol::OutgoingResult> sent) {
  sent->header.feedback_count(goal->feedbackSequence.load());
  sent->header.stamp_ns(protocol::nowNs());
  const std::shared_ptr<const protocol::OutgoingResult> result = std::move(sent);
  const std::size_t bytes = result->memoryBytes();
  std::vector<std::shared_ptr<const protocol::OutgoingResult>> evicted;  // freed after sending
  {
    // Book-keeping first: once the result is out, the goal counts as completed everywhere.
    std::lock_guard<std::mutex> lock(mutex);
    goals.erase(goal->id);
    if (result->header.status() == msg::STATUS_SUCCEEDED && !result->trajectories.empty()) {
      keepPlanLocked(*goal, result);
    }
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
  releaseWaiters(goal->id);
  if (!evicted.empty()) {
    spdlog::debug("goal={} result cache: {} oldest results dropped", goal->idText, evicted.size());
  }
}

void Server::Impl::cancelQueued(const std::shared_ptr<Goal>& goal, const std::string& why) {
  auto result = resultFor(*goal);
  result->header.status(msg::STATUS_CANCELED);
  result->header.message(why);
  spdlog::info("goal={} canceled before planning: {}", goal->idText, why);
  publishResult(goal, std::move(result));
}

void Server::Impl::handleCancel(const msg::CancelRequest& request, const GuidPrefix_t& prefix) {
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
        removeWaitingLocked(dequeued);
      }
    } else if (done != finished.end()) {
      code = mayControl(done->second.owner, prefix) ? msg::CANCEL_ALREADY_DONE : msg::CANCEL_NOT_OWNER;
    }
  }
  const char* what = code == msg::CANCEL_ACCEPTED       ? "canceling"
                     : code == msg::CANCEL_ALREADY_DONE ? "the goal already finished"
                     : code == msg::CANCEL_NOT_OWNER ? "the goal belongs to another participant; not canceled"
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

void Server::Impl::handleResultRequest(const msg::ResultRequest& request, const GuidPrefix_t& prefix) {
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

void Server::Impl::cancelGoalsOf(const GuidPrefix_t& prefix) {
  std::vector<std::shared_ptr<Goal>> dequeued;
  {
    std::lock_guard<std::mutex> lock(mutex);
    for (auto& [goalId, goal] : goals) {
      if (goal->clientPrefix != prefix) continue;
      spdlog::warn("goal={} client={} disappeared; canceling", goal->idText, goal->clientId);
      goal->cancel.cancel();
      if (!goal->running) dequeued.push_back(goal);
    }
    for (const auto& goal : dequeued) {
      queue.erase(std::remove(queue.begin(), queue.end(), goal), queue.end());
      removeWaitingLocked(goal);
    }
  }
  for (const auto& goal : dequeued) cancelQueued(goal, "the client disappeared");
}

}  // namespace cipher::server

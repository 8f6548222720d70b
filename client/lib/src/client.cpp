// The Cipher DDS client: its DDS entities and housekeeping thread (Client::Impl's lifetime), and
// the public API (servers, goals, cancel, fetchResult). What happens to a goal after it was sent
// is in client_goals.cpp, the view of the servers in client_discovery.cpp.

#include "cipher/client/client.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <random>

#include "client_impl.hpp"

namespace cipher::client {

namespace {

using protocol::kMaxIdLength;

std::string defaultClientId() {
  char host[256] = {};
  if (gethostname(host, sizeof(host) - 1) != 0) host[0] = '\0';
  std::random_device device;
  return fmt::format("{}-{}-{:08x}", host[0] != '\0' ? host : "client", getpid(), device());
}

}  // namespace

Client::Impl::Impl(ClientOptions o) : options(std::move(o)), receiver(options.resultLimits) {
  id = options.clientId.empty() ? defaultClientId() : options.clientId;
  if (id == protocol::kBroadcast || id.size() > kMaxIdLength) {
    throw std::invalid_argument(
        fmt::format("client id '{}' cannot route replies (not \"*\", at most {} characters)",
                    id.substr(0, kMaxIdLength), kMaxIdLength));
  }
  createEntities();
  housekeeper = std::thread([this] { housekeepingLoop(); });
}

Client::Impl::~Impl() {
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

void Client::Impl::createEntities() {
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
  return send(problem, request, std::move(progress), options, nullptr);
}

GoalHandle Client::sendReplan(const Problem& problem, const ReplanGoal& replan, const PlanRequest& request,
                              ProgressCallback progress, const GoalOptions& options) {
  return send(problem, request, std::move(progress), options, &replan);
}

GoalHandle Client::send(const Problem& problem, const PlanRequest& request, ProgressCallback progress,
                        const GoalOptions& options, const ReplanGoal* replan) {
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
  goal.without_dependencies(options.withoutDependencies);
  for (const Robot& robot : problem.robots) p->types.push_back(robot.type);
  if (replan != nullptr && !replan->change.empty()) {
    // The result is a plan of the changed fleet: its robots' types, in its order.
    p->types.clear();
    std::vector<bool> removed(problem.robots.size(), false);
    for (int r : replan->change.removed) {
      if (r >= 0 && static_cast<std::size_t>(r) < removed.size()) removed[static_cast<std::size_t>(r)] = true;
    }
    for (std::size_t i = 0; i < problem.robots.size(); ++i) {
      if (!removed[i]) p->types.push_back(problem.robots[i].type);
    }
    for (const Robot& robot : replan->change.added) p->types.push_back(robot.type);
  }
  const auto refuse = [&](msg::ErrorCode code, const std::string& field, const std::string& message) {
    GoalResult r;
    r.outcome = Outcome::Rejected;
    r.goalId = p->idText;
    detail::setError(r, code, field, -1, message);
    r.plan.status = PlanStatus::InvalidRequest;
    r.plan.reason = r.message;
    p->promise.set_value(std::move(r));
    return handle;
  };
  if (replan != nullptr) {
    if (!replan->basedOn.empty()) {
      p->basedOn = protocol::parseGoalId(replan->basedOn);
      if (!p->basedOn || protocol::isNil(*p->basedOn)) {
        return refuse(msg::ERROR_INVALID_VALUE, "based_on",
                      fmt::format("'{}' is not a goal id (32 hex digits, not all zero)", replan->basedOn));
      }
      if (options.serverId.empty()) {
        return refuse(
            msg::ERROR_INVALID_VALUE, "server",
            "a replan by id goes to the server that keeps the plan: name it (GoalOptions::serverId)");
      }
      p->resubmit = false;  // another server does not have the plan
    }
    protocol::fillReplan(goal.replan(), replan->input, p->basedOn, problem, replan->change);
  }
  // A goal travels as one sample (idl/cipher_planning.idl, MAX_GOAL_BYTES): refused here, typed.
  const std::size_t bytes = 4 + msg::Goal::getCdrSerializedSize(goal);
  if (bytes > msg::MAX_GOAL_BYTES) {
    const bool previous = replan != nullptr && !goal.replan().previous().empty();
    return refuse(
        msg::ERROR_LIMIT_EXCEEDED, previous ? "replan.previous" : "problem",
        previous
            ? fmt::format("field 'replan.previous': the goal with the previous plan in full encodes to {} "
                          "bytes, over the limit of {} bytes of one request; name the plan by its goal id "
                          "on the server that made it instead",
                          bytes, msg::MAX_GOAL_BYTES)
            : fmt::format("field 'problem': the goal encodes to {} bytes, over the limit of {} bytes of one "
                          "request ({} obstacles, {} robots)",
                          bytes, msg::MAX_GOAL_BYTES, problem.workspace.obstacles.size(),
                          problem.robots.size()));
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
  if (fetched) out = detail::fromResult(std::move(*fetched));
  impl_->fetches.erase(*id);
  impl_->fetchFrom.erase(*id);
  impl_->receiver.drop(*id);
  return out;
}

}  // namespace cipher::client

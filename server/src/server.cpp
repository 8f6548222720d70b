// The planning service's lifetime: its DDS entities, threads and unique id, the graceful
// shutdown, and the public API. Requests are handled in server_requests.cpp, replies sent in
// server_replies.cpp, goals planned in server_workers.cpp, the status published in
// server_status.cpp.

#include "cipher/server/server.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <unistd.h>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <thread>

#include "server_impl.hpp"

namespace cipher::server {

namespace {

std::string defaultServerId() {
  static std::atomic<int> counter{0};
  char host[256] = {};
  if (gethostname(host, sizeof(host) - 1) != 0) host[0] = '\0';
  return fmt::format("{}-{}-{}", host[0] != '\0' ? host : "cipher", getpid(), counter++);
}

}  // namespace

Server::Impl::Impl(ServerConfig c)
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
  spdlog::info("server={} started domain={} workers={} queue={} max_robots={} default_planner={} profiles={}",
               id, config.domain, config.workers, config.queueSize, config.maxRobots, config.defaultPlanner,
               config.profilesFile.empty() ? "built-in" : config.profilesFile);
}

void Server::Impl::createEntities() {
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
  resultRequestReader = e.reader(e.routedTopic(topics::kResultRequest, id), Role::Request, &requestListener);
}

Server::Impl::Owner Server::Impl::ownerOf(const GuidPrefix_t& participant) const {
  Owner owner{participant, {}};
  if (auto subject = identities.subjectOf(participant)) owner.subject = *subject;
  return owner;
}

bool Server::Impl::mayControl(const Owner& owner, const GuidPrefix_t& requester) const {
  if (owner.participant == requester) return true;
  const Owner asking = ownerOf(requester);
  if (asking.subject.empty()) return false;
  if (asking.subject == owner.subject) return true;
  return config.admins.count(protocol::commonName(asking.subject)) != 0;
}

void Server::Impl::notifyRequests() {
  std::lock_guard<std::mutex> lock(mutex);
  requestsPending = true;
  requestsAvailable.notify_all();
}

void Server::Impl::requireUniqueId() {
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
    for (protocol::Taken taken; (taken = protocol::takeNext(reader, status, info, endpoints->malformed())) !=
                                protocol::Taken::None;) {
      if (taken != protocol::Taken::Sample || !info.valid_data || status.server_id() != id) continue;
      if (protocol::prefixOf(info.publication_handle) == self) continue;
      holder = fmt::format("host {} pid {}", status.hostname(), status.pid());
    }
  }
  endpoints->subscriber()->delete_datareader(reader);
  if (!holder.empty()) {
    throw std::runtime_error(
        fmt::format("server id '{}' is taken by a running server ({}) on DDS domain {}; choose another --id",
                    id, holder, config.domain));
  }
}

// ---- shutdown ----

void Server::Impl::shutdown() {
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

// The client's view of the servers: their status samples (believed only when plausible), which
// of them our endpoints have matched, and the least loaded one for a goal.

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>

#include "client_impl.hpp"

namespace cipher::client {

namespace {

using protocol::kMaxIdLength;

// Bounds of what a server's status may claim (beyond them it is not believed).
constexpr unsigned kMaxWorkers = 4096;

}  // namespace

std::array<std::pair<const char*, const void*>, 7> Client::Impl::serverFacingEndpoints() const {
  return {{{"goal writer", goalWriter},
           {"cancel writer", cancelWriter},
           {"result request writer", resultRequestWriter},
           {"response reader", responseReader},
           {"feedback reader", feedbackReader},
           {"result reader", resultReader},
           {"cancel response reader", cancelResponseReader}}};
}

bool Client::Impl::ready(const Server& server) const {
  if (!server.alive) return false;
  for (const auto& named : serverFacingEndpoints()) {
    if (!has(named.second, server.prefix)) return false;
  }
  return true;
}

std::string Client::Impl::notReady() const {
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
    return fmt::format("no server status received; {} participant(s) discovered, {} status writer(s) matched",
                       participants.size(), matchedStatus.current_count);
  }
  return fmt::format("{}", fmt::join(parts, "; "));
}

std::vector<ServerInfo> Client::Impl::readyServers() const {
  std::vector<ServerInfo> out;
  for (const auto& [sid, server] : servers) {
    if (ready(server)) out.push_back(server.info);
  }
  std::sort(out.begin(), out.end(),
            [](const ServerInfo& a, const ServerInfo& b) { return a.load() < b.load(); });
  return out;
}

const Client::Impl::Server* Client::Impl::pick(const std::string& wanted,
                                               const std::set<std::string>& exclude) const {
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

std::string Client::Impl::implausible(const msg::ServerStatus& status, const GuidPrefix_t& sender) const {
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

void Client::Impl::onStatus(dds::DataReader* reader) {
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

}  // namespace cipher::client

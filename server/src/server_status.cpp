// The server's ServerStatus (TRANSIENT_LOCAL): a sample of its load and what it plans, written
// by the status thread whenever something changed (at most every 10 ms) and at least every
// status_period_s.

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <thread>

#include "server_impl.hpp"

namespace cipher::server {

namespace {

std::string hostName() {
  char host[256] = {};
  if (gethostname(host, sizeof(host) - 1) != 0) return "unknown";
  return host;
}

}  // namespace

void Server::Impl::markStatusDirty() {
  // Called with `mutex` held.
  statusChanged = true;
  statusDirty.notify_all();
}

msg::ServerStatus Server::Impl::statusSample() const {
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

void Server::Impl::statusLoop() {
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

}  // namespace cipher::server

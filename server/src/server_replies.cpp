// Replies held until the client's readers have matched ours (the replier thread sends them in
// order per client), and results written as their parts.

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <set>

#include "server_impl.hpp"

namespace cipher::server {

void Server::Impl::defer(const GuidPrefix_t& client, std::vector<dds::DataWriter*> writers,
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

bool Server::Impl::matchedAll(const GuidPrefix_t& client, const std::vector<dds::DataWriter*>& writers) {
  std::lock_guard<std::mutex> lock(matchMutex);
  return std::all_of(writers.begin(), writers.end(),
                     [&](dds::DataWriter* w) { return matchedReaders.has(w, client); });
}

void Server::Impl::replyLoop() {
  std::unique_lock<std::mutex> lock(matchMutex);
  for (;;) {
    matchChanged.wait_for(lock, std::chrono::milliseconds(20));
    const auto now = Clock::now();
    std::vector<std::pair<std::function<void(bool)>, bool>> due;
    std::set<GuidPrefix_t> held;  // clients with an earlier reply still waiting
    for (auto it = deferred.begin(); it != deferred.end();) {
      const bool matched = std::all_of(it->writers.begin(), it->writers.end(),
                                       [&](dds::DataWriter* w) { return matchedReaders.has(w, it->client); });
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

void Server::Impl::stopReplier() {
  {
    std::lock_guard<std::mutex> lock(matchMutex);
    replierStopped = true;
    matchChanged.notify_all();
  }
  if (replier.joinable()) replier.join();
}

void Server::Impl::writeResult(const protocol::OutgoingResult& result, const std::string& clientId,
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

}  // namespace cipher::server

// The client's goals after they were sent: the servers' replies (acceptance or rejection,
// progress, result parts), a goal's result delivered once, and the housekeeping thread's
// timeouts, repeated sends and resubmissions to another server when a server is lost.

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>

#include "client_impl.hpp"

namespace cipher::client {

namespace {

// Seconds as a steady-clock duration, saturated (a time limit of 1e10 s must not overflow).
Clock::duration boundedSeconds(double seconds) {
  constexpr double kMaxSeconds = 1e7;  // 115 days
  const double bounded = std::isfinite(seconds) ? std::clamp(seconds, 0.0, kMaxSeconds) : kMaxSeconds;
  return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(bounded));
}

}  // namespace

// ---- a goal ends ----

void Client::Impl::finish(const std::shared_ptr<Pending>& p, GoalResult result) {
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

std::function<void()> Client::Impl::lost(const std::shared_ptr<Pending>& p, const std::string& why) {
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

void Client::Impl::fail(const std::shared_ptr<Pending>& p, const std::string& message) {
  spdlog::warn("goal={} server={} transport error: {}", p->idText, p->serverId, message);
  receiver.drop(p->id);
  GoalResult r;
  r.outcome = Outcome::TransportError;
  r.errorCode = "transport_error";
  r.message = message;
  finish(p, std::move(r));
}

std::shared_ptr<Client::Impl::Pending> Client::Impl::pendingFrom(const GoalIdBytes& goal,
                                                                 const GuidPrefix_t& sender) {
  auto it = pending.find(goal);
  if (it == pending.end()) return nullptr;
  if (it->second->serverPrefix != sender) {
    ++unexpected;
    spdlog::debug("goal={} reply from participant {} ignored: the goal went to server {}", it->second->idText,
                  protocol::toString(sender), it->second->serverId);
    return nullptr;
  }
  return it->second;
}

// ---- replies (DDS threads) ----

void Client::Impl::onResponse(dds::DataReader* reader) {
  msg::GoalResponse response;
  std::lock_guard<std::mutex> lock(mutex);
  takeReplies(reader, response, [&](const msg::GoalResponse& r, const GuidPrefix_t& sender) {
    const std::shared_ptr<Pending> p = pendingFrom(r.goal_id().uuid(), sender);
    if (!p) return;
    if (r.accepted()) {
      p->accepted = true;
      p->deadline = Clock::now() + boundedSeconds(p->timeLimitS) + p->resultMargin;
      if (p->basedOn) {
        // A replan of a plan still being made waits on the server for it.
        if (auto base = pending.find(*p->basedOn); base != pending.end() && base->second->accepted) {
          p->deadline = std::max(p->deadline, base->second->deadline + boundedSeconds(p->timeLimitS));
        }
      }
      spdlog::debug("goal={} accepted by server={} queue_position={}", p->idText, r.server_id(),
                    r.queue_position());
      return;
    }
    GoalResult rejected;
    rejected.outcome = Outcome::Rejected;
    rejected.serverId = r.server_id();
    detail::setError(rejected, r.error_code(), r.error_field(), r.error_robot(), r.message());
    if (r.error_code() == msg::ERROR_PROTOCOL_MISMATCH) {
      // The server may be older than this client and not say what it expects.
      rejected.message += fmt::format(" (this client speaks protocol {})", msg::PROTOCOL_VERSION);
    }
    rejected.plan.status = PlanStatus::InvalidRequest;
    rejected.plan.reason = r.message();
    finish(p, std::move(rejected));
  });
}

void Client::Impl::onFeedback(dds::DataReader* reader) {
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
      finish(p, detail::fromResult(std::move(*p->parked), p->types));
    }
  });
}

void Client::Impl::onResult(dds::DataReader* reader) {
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

void Client::Impl::deliver(protocol::ReceivedResult&& result) {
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
    finish(p, detail::fromResult(std::move(result), p->types));
  }
}

void Client::Impl::onCancelResponse(dds::DataReader* reader) {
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

// ---- timeouts and lost servers (the housekeeping thread) ----

void Client::Impl::housekeepingLoop() {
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
        finish(p, detail::fromResult(std::move(*p->parked), p->types));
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

std::string Client::Impl::serverOf(const std::string& goalText) const {
  const auto goal = protocol::parseGoalId(goalText);
  std::lock_guard<std::mutex> lock(mutex);
  if (!goal) return {};
  auto it = pending.find(*goal);
  return it == pending.end() ? std::string() : it->second->serverId;
}

}  // namespace cipher::client

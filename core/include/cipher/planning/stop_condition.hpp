#pragma once

#include <atomic>
#include <chrono>
#include <memory>

namespace cipher {

/// A cancel flag shared between whoever may cancel (a CLI signal handler, a DDS cancel request)
/// and the planner that polls it. Copies share the same flag.
class CancelToken {
 public:
  CancelToken() : flag_(std::make_shared<std::atomic<bool>>(false)) {}
  void cancel() const { flag_->store(true, std::memory_order_relaxed); }
  bool cancelled() const {
    return flag_->load(std::memory_order_relaxed) || (parent_ && parent_->load(std::memory_order_relaxed));
  }
  /// A token cancelled by this one or by its own cancel() (which leaves this one alone).
  CancelToken child() const {
    CancelToken c;
    c.parent_ = flag_;
    return c;
  }

 private:
  std::shared_ptr<std::atomic<bool>> flag_;
  std::shared_ptr<std::atomic<bool>> parent_;
};

/// Why a StopCondition fired.
enum class StopReason { None, Deadline, Cancelled };

/// The one object every planning loop polls: a wall-clock deadline plus a cancel flag, in the
/// spirit of OMPL's PlannerTerminationCondition. Cheap to copy and to poll.
class StopCondition {
 public:
  using Clock = std::chrono::steady_clock;

  StopCondition(Clock::time_point deadline, CancelToken cancel)
      : deadline_(deadline), cancel_(std::move(cancel)) {}

  /// A condition that fires `seconds` from now (or on cancel).
  static StopCondition after(double seconds, CancelToken cancel = {});

  bool shouldStop() const { return reason() != StopReason::None; }
  StopReason reason() const {
    if (cancel_.cancelled()) return StopReason::Cancelled;
    if (Clock::now() >= deadline_) return StopReason::Deadline;
    return StopReason::None;
  }

  Clock::time_point deadline() const { return deadline_; }
  const CancelToken& cancelToken() const { return cancel_; }
  double secondsLeft() const;

  /// A condition with an earlier deadline (a phase's share of the budget), same cancel flag.
  StopCondition withBudget(double seconds) const;

 private:
  Clock::time_point deadline_;
  CancelToken cancel_;
};

/// Wall-clock seconds since `start`, for timing phases and events.
inline double secondsSince(StopCondition::Clock::time_point start) {
  return std::chrono::duration<double>(StopCondition::Clock::now() - start).count();
}

}  // namespace cipher

#include "cipher/planning/stop_condition.hpp"

#include <algorithm>

namespace cipher {

namespace {
StopCondition::Clock::duration toDuration(double seconds) {
  // Clamp so that "no limit" (a huge number) cannot overflow the clock.
  const double clamped = std::clamp(seconds, 0.0, 1.0e7);
  return std::chrono::duration_cast<StopCondition::Clock::duration>(std::chrono::duration<double>(clamped));
}
}  // namespace

StopCondition StopCondition::after(double seconds, CancelToken cancel) {
  return {Clock::now() + toDuration(seconds), std::move(cancel)};
}

double StopCondition::secondsLeft() const {
  return std::max(0.0, std::chrono::duration<double>(deadline_ - Clock::now()).count());
}

StopCondition StopCondition::withBudget(double seconds) const {
  return {std::min(deadline_, Clock::now() + toDuration(seconds)), cancel_};
}

}  // namespace cipher

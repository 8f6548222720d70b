#pragma once

#include <Eigen/Core>
#include <string>
#include <variant>

namespace cipher {

/// Typed progress events. Planners emit them as they happen, from the planning thread; the CLI
/// prints them and the DDS service streams them.
namespace events {
struct PhaseStarted {
  std::string phase;
};
struct PhaseFinished {
  std::string phase;
  double seconds = 0.0;
  bool success = false;
};
struct RobotPlanned {
  int robot = -1;
  double seconds = 0.0;
  double pathLength = 0.0;
  bool success = false;
};
struct FallbackEntered {
  std::string planner;
  std::string reason;
};
struct PlanValidated {
  bool valid = false;
  int violations = 0;
  std::string firstViolation;
};
/// Free-form note for anything not covered above (e.g. a priority restart).
struct Message {
  std::string text;
};
}  // namespace events

using ProgressEvent = std::variant<events::PhaseStarted, events::PhaseFinished, events::RobotPlanned,
                                   events::FallbackEntered, events::PlanValidated, events::Message>;

/// One line of text describing an event, for logs and the CLI.
std::string describe(const ProgressEvent& event);

class ProgressObserver {
 public:
  virtual ~ProgressObserver() = default;
  virtual void onEvent(const ProgressEvent& event) = 0;
};

}  // namespace cipher

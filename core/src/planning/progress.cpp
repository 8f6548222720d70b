#include "cipher/planning/progress.hpp"

#include <fmt/format.h>

namespace cipher {

namespace {
struct Describer {
  std::string operator()(const events::PhaseStarted& e) const {
    return fmt::format("phase {} started", e.phase);
  }
  std::string operator()(const events::PhaseFinished& e) const {
    return fmt::format("phase {} {} in {:.3f} s", e.phase, e.success ? "finished" : "failed", e.seconds);
  }
  std::string operator()(const events::RobotPlanned& e) const {
    if (!e.success) return fmt::format("robot {} not planned ({:.3f} s)", e.robot, e.seconds);
    return fmt::format("robot {} planned: path {:.2f} m in {:.3f} s", e.robot, e.pathLength, e.seconds);
  }
  std::string operator()(const events::FallbackEntered& e) const {
    return fmt::format("fallback to {}: {}", e.planner, e.reason);
  }
  std::string operator()(const events::PlanValidated& e) const {
    if (e.valid) return "plan validated";
    return fmt::format("plan rejected by the validator: {} violation(s), first: {}", e.violations,
                       e.firstViolation);
  }
  std::string operator()(const events::Message& e) const { return e.text; }
};
}  // namespace

std::string describe(const ProgressEvent& event) {
  return std::visit(Describer{}, event);
}

}  // namespace cipher

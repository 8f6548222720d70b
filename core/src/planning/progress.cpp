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
  std::string operator()(const events::MapfSolved& e) const {
    if (!e.solved) return fmt::format("region MAPF not solved in {:.3f} s: {}", e.seconds, e.message);
    return fmt::format(
        "region MAPF solved {} in {:.3f} s: sum of costs {}, makespan {}, {} high-level nodes, {} "
        "low-level expansions",
        e.message, e.seconds, e.sumOfCosts, e.makespan, e.nodesExpanded, e.lowLevelExpansions);
  }
  std::string operator()(const events::ConflictsFound& e) const {
    std::string text = fmt::format("{} conflicting pair(s)", e.count);
    for (const auto& c : e.first) {
      text += fmt::format("; robots {} and {} at t={:.1f} s ({:.2f}, {:.2f})", c.robotA, c.robotB, c.time,
                          c.position.x(), c.position.y());
    }
    return text;
  }
  std::string operator()(const events::CellRefined& e) const {
    return fmt::format("cell {} [{:.2f}, {:.2f}] x [{:.2f}, {:.2f}] refined into {} cells (level {})", e.cell,
                       e.min.x(), e.max.x(), e.min.y(), e.max.y(), e.children, e.level);
  }
  std::string operator()(const events::AreaExpanded& e) const {
    std::string robots;
    for (int r : e.robots) robots += fmt::format("{}{}", robots.empty() ? "" : ", ", r);
    return fmt::format("repair area: ring {}, {} cells, robots {}", e.ring, e.cells, robots);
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

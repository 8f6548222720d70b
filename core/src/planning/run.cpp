#include "cipher/planning/run.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <optional>
#include <thread>

#include "cipher/kinodynamic/steering.hpp"
#include "cipher/planning/admission.hpp"
#include "cipher/planning/reachability.hpp"
#include "cipher/planning/registry.hpp"
#include "cipher/validate/validate.hpp"

namespace cipher {

std::string plannerFor(const Problem& problem, const std::string& requested, const PlannerRegistry& registry,
                       bool headingRequired) {
  const bool kinodynamicOnly = std::any_of(problem.robots.begin(), problem.robots.end(), [](const Robot& r) {
    return r.type != nullptr && r.type->kinodynamicOnly();
  });
  const bool turnsToHeading =
      headingRequired && std::any_of(problem.robots.begin(), problem.robots.end(), [](const Robot& r) {
        return r.type != nullptr && r.type->yawIndex >= 0 && kino::hasPrimitives(*r.type);
      });
  if (!(kinodynamicOnly || turnsToHeading) || requested.rfind("kino-", 0) == 0) return requested;
  const std::string counterpart = "kino-" + requested;
  return registry.contains(counterpart) ? counterpart : requested;
}

Plan runPlanner(const Problem& problem, const PlanRequest& request, ProgressObserver* observer,
                CancelToken cancel) {
  return runPlanner(problem, request, PlannerRegistry::builtin(), observer, std::move(cancel));
}

Plan runPlanner(const Problem& problem, const PlanRequest& request, const PlannerRegistry& registry,
                ProgressObserver* observer, CancelToken cancel) {
  const auto started = std::chrono::steady_clock::now();
  Admission admission = admitRequest(problem, request, registry);
  const std::string& plannerName = admission.plannerName;
  if (plannerName != request.planner) {
    spdlog::info(
        "kinodynamic request (robot types with dynamics only, or a goal heading to reach): planning "
        "with {} instead of {}",
        plannerName, request.planner);
  }
  Planner* planner = admission.planner.get();
  // A deadline beyond any plan (1e10 s would overflow the clock): saturated at 10^7 s.
  constexpr double kMaxSeconds = 1e7;
  // The planner stops on the caller's cancel, or when the reachability proof (run beside it, so
  // that an easy plan never waits for it) shows a goal no passage is wide enough for.
  const CancelToken planning = cancel.child();
  PlanningContext context{
      StopCondition(started + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                  std::chrono::duration<double>(std::min(request.timeLimitS, kMaxSeconds))),
                    planning),
      request.seed, observer,
      [&request, &registry](const std::string& name) { return fallbackPlanner(name, request, registry); }};

  std::atomic<bool> planned{false};
  std::optional<Unreachable> unreachable;
  std::thread prover([&] {
    // Most plans take less than this: they never pay for the proof (its grids take tens of ms).
    for (int ms = 0; ms < 50 && !planned.load(); ++ms)
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    if (planned.load()) return;
    try {
      unreachable = provenUnreachable(problem, [&] { return planned.load(); });
    } catch (const std::exception& e) {  // out of memory for a grid: no claim
      spdlog::warn("reachability proof abandoned: {}", e.what());
    }
    if (unreachable) planning.cancel();
  });
  PlannerOutput output;
  try {
    output = planner->solve(problem, context);
  } catch (const std::exception& e) {
    // Planners report failure through their status; an exception is a bug, but it must not take
    // the process (or a server worker) down.
    spdlog::error("planner {} threw: {}", plannerName, e.what());
    output = PlannerOutput{};
    output.status = PlanStatus::Failed;
    output.reason = fmt::format("internal error: {}", e.what());
  }
  const double solveSeconds = secondsSince(started);
  planned = true;
  prover.join();
  spdlog::debug("planner {} returned after {:.3f} s; the reachability proof ended {:.3f} s later ({})",
                plannerName, solveSeconds, secondsSince(started) - solveSeconds,
                unreachable ? "unreachable goal" : "no claim");
  if (unreachable && output.status != PlanStatus::Solved && !cancel.cancelled()) {
    // A goal no passage is wide enough for cannot be planned: say so, not "cancelled" or at the
    // deadline.
    spdlog::info("{}", unreachable->reason);
    Plan plan;
    plan.planner = plannerName;
    plan.status = PlanStatus::Failed;
    plan.reason = unreachable->reason;
    plan.planningTimeS = secondsSince(started);
    return plan;
  }

  Plan plan;
  plan.planner = plannerName;
  plan.dt = output.dt;
  plan.status = output.status;
  plan.reason = output.reason;
  plan.stats = std::move(output.stats);
  if (output.status == PlanStatus::Solved) {
    plan.result = std::move(output.trajectories);
    plan.decomposition = std::move(output.decomposition);
    ValidationOptions vopts;
    vopts.goalTolerance = request.goalTolerance;
    vopts.requireActions = planner->kinodynamic();
    vopts.yawTolerance = request.yawTolerance;
    const ValidationReport report = validatePlan(problem, plan, vopts);
    events::PlanValidated ev;
    ev.valid = report.valid();
    ev.violations = static_cast<int>(report.violations.size());
    if (!report.valid()) ev.firstViolation = report.violations.front().message;
    if (observer != nullptr) observer->onEvent(ev);
    if (!report.valid()) {
      spdlog::error("planner {} produced an invalid plan: {}", plannerName, ev.firstViolation);
      plan.status = PlanStatus::Failed;
      plan.reason =
          fmt::format("plan rejected by the validator ({} violations): {}", ev.violations, ev.firstViolation);
      plan.result.clear();
      plan.decomposition.reset();
    }
  } else if (plan.reason.empty()) {
    plan.reason = output.status == PlanStatus::Failed ? "no plan found" : toString(output.status);
  }
  if (plan.status == PlanStatus::Failed && context.stop.shouldStop() && output.status != PlanStatus::Solved) {
    plan.status = statusFor(context.stop.reason());
  }
  plan.planningTimeS = secondsSince(started);
  return plan;
}

}  // namespace cipher

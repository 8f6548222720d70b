#include "cipher/replanning/warm_resolution.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "cipher/geometry/geometry.hpp"
#include "cipher/motion/motion_model.hpp"
#include "cipher/planners/guided_planning.hpp"
#include "cipher/prioritized/prioritized.hpp"
#include "cipher/regions/region_plan.hpp"
#include "cipher/resolution/conflict_resolver.hpp"
#include "cipher/validate/validate.hpp"

namespace cipher {

namespace {

using Clock = std::chrono::steady_clock;

/// Share of the time left after phase 3 that phase 5 may use: what is left after it belongs to
/// the replan's next stages (releasing kept robots, a cold plan).
constexpr double kResolutionShare = 0.5;

/// A kept tail's positions as a geometric path: repeated positions dropped (a robot waiting or
/// turning on the spot) and the positions inside a straight run merged into its end points
/// (within a micrometre), so that re-timing it follows the same route; at least two vertices.
std::vector<Eigen::Vector2d> pathOf(const Trajectory& tail) {
  std::vector<Eigen::Vector2d> path;
  for (const Eigen::VectorXd& s : tail.states) geometry::appendPolylineVertex(path, s.head<2>());
  if (path.size() < 2) path.push_back(path.back());
  return path;
}

PrioritizedSettings settingsFor(const PlanRequest& request, bool kinodynamic, double dt) {
  PrioritizedSettings settings;
  settings.motion.dt = dt;
  settings.motion.kinodynamic = kinodynamic;
  settings.motion.goalTolerance = std::min(request.goalTolerance, settings.motion.goalTolerance);
  settings.motion.goalYaw = request.yawTolerance >= 0.0;
  return settings;
}

PlannerOutput failed(PlannerOutput out, const PlanningContext& context, std::string reason) {
  spdlog::debug("replan: the CIPHER stage failed: {}", reason);
  out.status = context.stop.shouldStop() ? statusFor(context.stop.reason()) : PlanStatus::Failed;
  out.reason = std::move(reason);
  out.trajectories.clear();
  return out;
}

}  // namespace

std::vector<char> movingKeptRobots(const ContinuationProblem& c, const std::vector<char>& keep) {
  std::vector<char> moving(keep.size(), 0);
  for (std::size_t i = 0; i < keep.size(); ++i) {
    const Trajectory& tail = c.keptTails[i];
    if (keep[i] != 0 && !tail.states.empty())
      moving[i] = atRest(*c.afterCommit.robots[i].type, tail.states.front()) ? 0 : 1;
  }
  return moving;
}

PlannerOutput resolveWarm(const ContinuationProblem& c, const std::vector<char>& keep,
                          const PlanRequest& request, bool kinodynamic, double dt, PlanningContext& context,
                          const Decomposition* previous) {
  const auto started = Clock::now();
  const Problem& problem = c.afterCommit;
  const std::size_t n = problem.robots.size();
  PlannerOutput out;
  out.dt = dt;
  out.stats["warm_cipher"] = 1.0;
  std::vector<int> planned;
  for (std::size_t i = 0; i < n; ++i) {
    if (keep[i] == 0 || c.keptTails[i].states.empty()) planned.push_back(static_cast<int>(i));
  }
  out.stats["warm_cipher_planned"] = static_cast<double>(planned.size());
  const PrioritizedSettings settings = settingsFor(request, kinodynamic, dt);
  for (const int robot : planned) {
    std::string why =
        settings.motionOf(problem.robots[static_cast<std::size_t>(robot)]).unsupportedReason(robot);
    if (!why.empty()) return failed(std::move(out), context, std::move(why));
  }
  context.emit(events::PhaseStarted{"replan-warm-cipher"});
  const auto finish = [&](PlannerOutput result) {
    context.emit(events::PhaseFinished{"replan-warm-cipher",
                                       std::chrono::duration<double>(Clock::now() - started).count(),
                                       result.status == PlanStatus::Solved});
    return result;
  };

  // Phases 1-2: the decomposition, region paths for the robots to plan only.
  const RegionSettings regionSettings =
      kinodynamic ? RegionSettings::kinodynamicDefaults() : RegionSettings{};
  RegionPlan regions = planRegions(problem, regionSettings, context, planned, previous);
  out.stats["warm_cipher_reused_decomposition"] = regions.reused ? 1.0 : 0.0;
  out.stats["warm_cipher_leaves_start"] =
      regions.reused ? previous->leafCount() : regions.decomposition->rows() * regions.decomposition->cols();
  out.stats["warm_cipher_regions_s"] = secondsSince(started);
  ResolutionSettings resolution;
  ConflictResolver resolver(problem, context, settings, regions, *regions.decomposition, resolution);
  const std::vector<char> fixed = movingKeptRobots(c, keep);
  for (std::size_t i = 0; i < n; ++i) {
    if (keep[i] == 0 || c.keptTails[i].states.empty()) continue;
    resolver.setPlan(static_cast<int>(i), pathOf(c.keptTails[i]), c.keptTails[i]);
    if (fixed[i] != 0) resolver.setFixed(static_cast<int>(i));
  }
  out.stats["warm_cipher_fixed"] = static_cast<double>(std::count(fixed.begin(), fixed.end(), 1));

  // Phase 3: the robots to plan, each alone along its region path.
  GuidedPlanning guided(problem, context, settings, regions, 1.0, true, std::nullopt);
  const bool guidedPlanned = guided.plan(resolver, planned, 1);
  out.stats["warm_cipher_guided_s"] = secondsSince(started) - out.stats["warm_cipher_regions_s"];
  if (!guidedPlanned) {
    return finish(failed(std::move(out), context, "region-guided planning of a replanned robot failed"));
  }

  // Phases 4-5: the conflicts, repaired touching only the robots in them.
  std::vector<Conflict> conflicts = resolver.findAll();
  out.stats["warm_cipher_conflicts"] = static_cast<double>(conflicts.size());
  if (!conflicts.empty() && !context.stop.shouldStop()) {
    conflicts = resolver.resolve(std::move(conflicts),
                                 context.stop.withBudget(kResolutionShare * context.stop.secondsLeft()));
  }
  out.stats["warm_cipher_resolved_s"] = secondsSince(started);
  const ResolutionStats& stats = resolver.stats();
  out.stats["warm_cipher_unrepaired"] = static_cast<double>(conflicts.size());
  out.stats["repairs"] = stats.repairs;
  out.stats["refinements"] = stats.refinements;
  out.stats["expansions"] = stats.expansions;
  if (!conflicts.empty()) {
    return finish(
        failed(std::move(out), context,
               fmt::format("{} conflict(s) left after phase 5 (first: robots {} and {} at t = {:.1f} s)",
                           conflicts.size(), conflicts.front().robotA, conflicts.front().robotB,
                           conflicts.front().time)));
  }
  if (context.stop.shouldStop()) return finish(failed(std::move(out), context, "stopped during phase 5"));
  int touched = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (keep[i] != 0 && resolver.trajectories()[i].states != c.keptTails[i].states) ++touched;
  }
  out.stats["warm_cipher_touched"] = touched;

  // The validator's word before the replan takes it: a continuation it would reject fails this
  // stage, not the whole replan.
  Plan check;
  check.status = PlanStatus::Solved;
  check.dt = dt;
  check.result = resolver.takeTrajectories();
  ValidationOptions options;
  options.goalTolerance = request.goalTolerance;
  options.yawTolerance = request.yawTolerance;
  options.requireActions = kinodynamic;
  const ValidationReport report = validatePlan(problem, check, options);
  if (!report.valid()) {
    spdlog::warn("replan: the CIPHER stage's continuation rejected by the validator: {}",
                 report.violations.front().message);
    return finish(failed(std::move(out), context,
                         fmt::format("rejected by the validator: {}", report.violations.front().message)));
  }
  spdlog::debug(
      "replan: CIPHER stage planned {} robot(s), {} conflict(s) repaired, {} kept robot(s) changed; "
      "decomposition reused {}, {} leaves at the start, {} at the end; regions "
      "{:.4f} s, guided planning {:.4f} s, up to the end of phase 5 {:.4f} s, validated {:.4f} s",
      planned.size(), out.stats["warm_cipher_conflicts"], touched, regions.reused ? "yes" : "no",
      out.stats["warm_cipher_leaves_start"], regions.decomposition->leafCount(),
      out.stats["warm_cipher_regions_s"], out.stats["warm_cipher_guided_s"],
      out.stats["warm_cipher_resolved_s"], secondsSince(started));
  out.status = PlanStatus::Solved;
  out.trajectories = std::move(check.result);
  // The resolver is done with it (and the object does not move).
  out.decomposition = std::move(regions.decomposition);
  return finish(std::move(out));
}

}  // namespace cipher

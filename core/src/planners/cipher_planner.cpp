#include "cipher/planners/cipher_planner.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <iterator>
#include <optional>
#include <thread>

#include "cipher/baselines/coupled_rrt.hpp"
#include "cipher/conflicts/conflicts.hpp"
#include "cipher/guided/guided_path.hpp"
#include "cipher/guided/region_sampler.hpp"
#include "cipher/kinodynamic/control_planner.hpp"
#include "cipher/kinodynamic/lockstep.hpp"
#include "cipher/mapf/lattice.hpp"
#include "cipher/motion/time_parameterization.hpp"
#include "cipher/planners/guided_planning.hpp"
#include "cipher/planning/seeds.hpp"
#include "cipher/resolution/conflict_resolver.hpp"
#include "cipher/validate/validate.hpp"

namespace cipher {

CipherPlanner::CipherPlanner(Motion motion) : motion_(motion) {
  if (motion == Motion::Kinodynamic) {
    prioritized_.motion.kinodynamic = true;
    regions_ = RegionSettings::kinodynamicDefaults();
    params_.declare("goal_tolerance", prioritized_.motion.goalTolerance, 1e-6, 1e6,
                    "guided_planner=control: distance from the goal the robot may stop at (m); a "
                    "request's goal tolerance sets it");
    params_.declare("goal_yaw", prioritized_.motion.goalYaw,
                    "turn to the goal's heading at the end (default: the final heading is free)");
    params_.declare("guided_planner", guidedPlanner_, {"primitives", "control"},
                    "phase 3 planner: guided RRT-Connect followed with motion primitives, or an OMPL "
                    "control planner sampling the region path (falls back to primitives per robot)");
    params_.declare("control_planner", controlPlanner_, kino::controlPlannerNames(),
                    "OMPL control planner of guided_planner=control");
  }
  regions_.declare(params_);
  prioritized_.declare(params_);
  params_.declare("max_repairs", resolution_.maxRepairs, 0, 1000000, "conflict repairs before the fallback");
  params_.declare("fallback_share", fallbackShare_, 0.0, 1.0,
                  "share of the remaining time for prioritized planning before coupled RRT");
  params_.declare("refine_levels", resolution_.refineLevels, 0, 10,
                  "refinement levels at most below a coarse cell");
  params_.declare("refine_factor", resolution_.refineFactor, 2, 8,
                  "children per side when a cell is refined");
  params_.declare("max_rings", resolution_.maxRings, 0, 100000, "rings of area expansion at most");
  params_.declare("resolution_share", resolutionShare_, 0.0, 1.0,
                  "share of the time left at phase 5 for conflict resolution (the rest is the fallback's)");
  params_.declare("escalation_share", resolution_.escalationShare, 0.0, 1.0,
                  "share of the time left in phase 5 that one conflict's refinement and expansion may use");
  params_.declare("region_step", regionStep_, 0.0, 100.0,
                  "phase 3 follows the region schedule: one MAPF step lasts this many times the time to "
                  "cross a cell at top speed (0 = plan at full speed, ignoring the schedule)");
  params_.declare("threads", threads_, 1, 64,
                  "threads for one plan (phase 3 plans robots in parallel); the same seed and threads "
                  "give the same plan");
  params_.declare("max_attempts", maxAttempts_, 1, 1000000,
                  "attempts at most (each with its own seed) while the deadline allows; a failed attempt is "
                  "followed by another");
  params_.declare("composite_group", compositeGroup_, 0, 64,
                  "after phase 5, the robots still in conflict are planned jointly (composite RRT-Connect) "
                  "when there are at most this many (geometric robots; 0 = never)");
  params_.declare("composite_share", compositeShare_, 0.0, 1.0, "share of the time left for that joint plan");
  params_.declare("early_composite_group", earlyCompositeGroup_, 0, 64,
                  "before the pairwise repairs, robots in conflict up to this many get a short joint plan "
                  "(50000 composite RRT-Connect iterations) where robots cover crowd_density; 0 = never");
  params_.declare("retime_sweeps", resolution_.retimeSweeps, 0, 1000,
                  "phase 5 wide re-timing rounds (prioritized re-timing of the robots in conflict, keeping "
                  "their paths)");
  params_.declare(
      "crowd_density", resolution_.crowdDensity, 0.0, 1.0,
      "phase 5 re-times widely before the pairwise repairs when conflicting pairs outnumber robots "
      "and the robots cover this share of the free area or more");
  params_.declare("crowd_pairs", resolution_.crowdPairs, 1, 100000000,
                  "... or when conflicting pairs outnumber robots and are at least this many");
  params_.declare("lattice", lattice_,
                  "geometric disks covering crowd_density of the free area (before phase 2), or a crowd "
                  "(after phase 4): refine all the way to cells one robot wide over the whole workspace and "
                  "solve the MAPF there (prioritized space-time A*); its solution is the plan");
  params_.declare("lattice_joint", latticeJoint_,
                  "dense problems of at most 8 robots that robots planned one by one on the lattice and "
                  "the early joint plan do not solve: a lattice of half the cell side, then a joint "
                  "conflict-based search on the lattices");
  params_.declare("lattice_expansions", latticeExpansions_, 1000, 1000000000,
                  "search states at most for one robot on the lattice (or 1000 per hop of its shortest way "
                  "if that is more)");
  params_.declare("avoid_endpoints", avoidEndpoints_,
                  "phase 3 paths keep off the other robots' starts and goals where they can (a short "
                  "attempt first, then without)");
  params_.declare(
      "local_mapf_expansions", resolution_.localMapfExpansions, 1000, 1000000000,
      "single-agent search expansions at most for each local MAPF solve of refinement or expansion");
  params_.declare(
      "retime_expansions", resolution_.retimeExpansions, 1000, 1000000000,
      "search states at most for each re-timing of a robot re-planned by refinement or expansion");
}

bool CipherPlanner::supports(const RobotType& type) const {
  // Kinodynamic types without motion primitives (a car with a trailer) go to the OMPL control
  // planners of phase 6 directly.
  return motion_ == Motion::Kinodynamic ? kino::hasPrimitives(type) || kino::canPlan(type)
                                        : type.geometricSupported;
}

namespace {

using Clock = std::chrono::steady_clock;

/// Composite RRT-Connect iterations of the joint plan tried before the pairwise repairs.
constexpr int kEarlyCompositeIterations = 50000;
/// The lattice's joint search takes problems of at most this many robots (lattice::Settings).
constexpr std::size_t kJointLatticeRobots = 8;

/// The robots in `conflicts`, sorted, each once.
std::vector<int> robotsIn(const std::vector<Conflict>& conflicts) {
  std::vector<int> robots;
  for (const Conflict& c : conflicts) {
    robots.push_back(c.robotA);
    robots.push_back(c.robotB);
  }
  std::sort(robots.begin(), robots.end());
  robots.erase(std::unique(robots.begin(), robots.end()), robots.end());
  return robots;
}

}  // namespace

PlannerOutput CipherPlanner::solve(const Problem& problem, const PlanningContext& context) {
  // Anytime: an attempt that fails before the deadline (every phase, the fallbacks included, gave
  // up) is followed by another with a seed derived from the request's, until one succeeds or
  // the time is up. Only a proof ends a run early: the problem's own (unsupported robots, below)
  // or runPlanner's reachability proof, which stops the planner.
  // Kinodynamic problems with a robot whose type has no motion primitives go to the control
  // planners (solveWithControls, the first such robot named); the others through solveOnce.
  int withoutPrimitives = -1;
  for (std::size_t i = 0;
       i < problem.robots.size() && motion_ == Motion::Kinodynamic && withoutPrimitives < 0; ++i) {
    if (!kino::hasPrimitives(*problem.robots[i].type)) withoutPrimitives = static_cast<int>(i);
  }
  if (std::string why =
          withoutPrimitives >= 0 ? std::string() : unsupportedReason(problem, prioritized_.motion);
      !why.empty()) {
    PlannerOutput out;
    out.dt = prioritized_.motion.dt;
    out.status = PlanStatus::Failed;
    out.reason = std::move(why);
    return out;
  }
  PlanningContext attempt = context;
  PlannerOutput out;
  for (int k = 0;; ++k) {
    if (k > 0) attempt.seed = deriveSeed(context.seed, {seeds::kRetry, static_cast<std::uint64_t>(k)});
    out = withoutPrimitives >= 0 ? solveWithControls(problem, attempt, withoutPrimitives)
                                 : solveOnce(problem, attempt);
    out.stats["attempts"] = k + 1;
    out.stats["threads"] = threads_;  // what this goal was given (a server caps it to its idle cores)
    if (out.status != PlanStatus::Failed || context.stop.shouldStop() || context.stop.secondsLeft() < 1e-3 ||
        k + 1 >= maxAttempts_) {
      return out;
    }
    context.emit(
        events::Message{fmt::format("attempt {} failed ({}); trying again with another seed, {:.1f} s left",
                                    k + 1, out.reason, context.stop.secondsLeft())});
  }
}

PlannerOutput CipherPlanner::solveOnce(const Problem& problem, const PlanningContext& context) {
  PlannerOutput out;
  out.dt = prioritized_.motion.dt;
  // Robots covering crowd_density of the free area or more (crowds, tight rooms): coarse cells
  // of five robot diameters hold few of them, so the refinement goes straight to its end point,
  // cells one robot wide over the whole workspace, and solves the MAPF there. The pipeline
  // runs if that fails.
  // Kinodynamic robots that can follow any geometric motion (disks turning on the spot) take the
  // same stages; their plan is then realised with actions, the robots in lockstep.
  const bool geometricStages = motion_ == Motion::Geometric || kino::followsGeometricMotion(problem);
  const bool dense = lattice_ && geometricStages && robotDensity(problem) >= resolution_.crowdDensity;
  if (dense && solveAtRobotResolution(problem, context, out)) return out;
  RegionPlan regions = planRegions(problem, regions_, context);
  out.stats["mapf_solved"] = regions.mapf.solved ? 1.0 : 0.0;
  out.stats["cells"] = regions.decomposition->leafCount();
  out.stats["fallback"] = 0;

  const ResolutionSettings& resolution = resolution_;
  ConflictResolver resolver(problem, context, prioritized_, regions, *regions.decomposition, resolution);
  std::optional<kino::ControlPlannerKind> control;
  if (motion_ == Motion::Kinodynamic && guidedPlanner_ == "control") {
    control = kino::parseControlPlanner(controlPlanner_).value_or(kino::ControlPlannerKind::Rrt);
  }
  GuidedPlanning guided(problem, context, prioritized_, regions, regionStep_, avoidEndpoints_, control);
  out.stats["refinements"] = 0;
  out.stats["expansions"] = 0;

  const auto started = Clock::now();
  context.emit(events::PhaseStarted{"guided-planning"});
  const bool allPlanned = guided.planAll(resolver, threads_);
  context.emit(events::PhaseFinished{"guided-planning", secondsSince(started), allPlanned});
  if (guided.usesControl()) {
    out.stats["control_planned"] = guided.controlPlanned();
    out.stats["control_fallbacks"] = guided.controlFallbacks();
  }
  if (context.stop.shouldStop()) {
    out.status = statusFor(context.stop.reason());
    out.reason = "stopped during guided planning";
    return out;
  }

  bool resolved = false;
  std::vector<Conflict> conflicts;
  if (allPlanned) {
    resolved = resolveConflicts(problem, context, resolver, resolution, dense, conflicts, out);
    if (out.status == PlanStatus::Solved) return out;  // a crowd planned on the lattice instead
  }
  if (!resolved && allPlanned && !context.stop.shouldStop()) {
    resolved = localComposite(problem, context, resolver, conflicts, 0);
    out.stats["local_composite"] = resolved ? 1.0 : 0.0;
  }
  if (resolved) {
    out.status = PlanStatus::Solved;
    out.trajectories = resolver.takeTrajectories();
    // The object stays where it is: the resolver's reference to it remains valid.
    out.decomposition = std::move(regions.decomposition);
    return out;
  }
  if (context.stop.shouldStop()) {
    out.status = statusFor(context.stop.reason());
    out.reason = "stopped during conflict resolution";
    return out;
  }

  return fallback(problem, context, regions, allPlanned ? &resolver.trajectories() : nullptr, conflicts,
                  std::move(out));
}

bool CipherPlanner::solveAtRobotResolution(const Problem& problem, const PlanningContext& context,
                                           PlannerOutput& out) const {
  const std::size_t n = problem.robots.size();
  const auto solvedWith = [&](std::vector<Trajectory> trajectories) {
    if (!withActions(problem, context, trajectories, out)) return false;
    out.stats["fallback"] = 0;
    out.status = PlanStatus::Solved;
    out.trajectories = std::move(trajectories);
    return true;
  };
  const auto started = Clock::now();
  context.emit(events::PhaseStarted{"robot-resolution"});
  std::optional<std::vector<Trajectory>> planned = planOnLattice(problem, context, out);
  context.emit(events::PhaseFinished{"robot-resolution", secondsSince(started), planned.has_value()});
  if (planned && solvedWith(std::move(*planned))) return true;
  // A few robots in a tight room that the lattice cannot time (someone must wait for a robot
  // planned after it): a short joint plan of them all (an iteration budget) first.
  if (n >= 2 && n <= static_cast<std::size_t>(earlyCompositeGroup_)) {
    const auto joint = Clock::now();
    context.emit(events::PhaseStarted{"local-composite"});
    PlannerOutput all = compositePlan(problem, context, kEarlyCompositeIterations, 0,
                                      context.stop.withBudget(compositeShare_ * context.stop.secondsLeft()));
    const bool solved = all.status == PlanStatus::Solved;
    context.emit(events::PhaseFinished{"local-composite", secondsSince(joint), solved});
    if (solved && solvedWith(std::move(all.trajectories))) {
      out.stats["local_composite"] = 1.0;
      return true;
    }
  }
  // Then at most 8 robots on a finer lattice, and jointly on every lattice: any of them may
  // wait or step aside for any other (a swap through a door that no order of robots planned
  // one by one gets through).
  if (latticeJoint_ && n >= 2 && n <= kJointLatticeRobots && !context.stop.shouldStop()) {
    const auto joint = Clock::now();
    context.emit(events::PhaseStarted{"robot-resolution-joint"});
    std::optional<std::vector<Trajectory>> together = planOnLattice(problem, context, out, true);
    context.emit(events::PhaseFinished{"robot-resolution-joint", secondsSince(joint), together.has_value()});
    if (together && solvedWith(std::move(*together))) return true;
  }
  return false;
}

bool CipherPlanner::resolveConflicts(const Problem& problem, const PlanningContext& context,
                                     ConflictResolver& resolver, const ResolutionSettings& resolution,
                                     bool dense, std::vector<Conflict>& conflicts, PlannerOutput& out) const {
  const auto started = Clock::now();
  context.emit(events::PhaseStarted{"conflict-resolution"});
  conflicts = resolver.findAll();
  out.stats["conflicts"] = static_cast<double>(conflicts.size());
  events::ConflictsFound found;
  found.count = static_cast<int>(conflicts.size());
  for (std::size_t k = 0; k < conflicts.size() && k < 3; ++k) {
    found.first.push_back(
        {conflicts[k].robotA, conflicts[k].robotB, conflicts[k].time, conflicts[k].position});
  }
  context.emit(found);
  // In a crowd of robots that are not dense (many conflicting pairs on a large map), phase 5
  // starts at robot resolution too.
  if (lattice_ && !dense && motion_ == Motion::Geometric && !conflicts.empty() &&
      isCrowd(problem, conflicts.size(), resolution)) {
    if (std::optional<std::vector<Trajectory>> planned = planOnLattice(problem, context, out)) {
      context.emit(events::PhaseFinished{"conflict-resolution", secondsSince(started), true});
      out.status = PlanStatus::Solved;
      out.trajectories = std::move(*planned);
      return true;
    }
  }
  // A few robots in conflict in a dense space (robots covering crowd_density of the free area:
  // tight rooms): first a short joint plan of just them (an iteration budget), which settles a
  // tight coordination at once where pairwise repairs would escalate at length. On sparse maps
  // the pairwise repairs keep their shorter paths.
  if (!conflicts.empty() && robotsIn(conflicts).size() <= static_cast<std::size_t>(earlyCompositeGroup_) &&
      robotDensity(problem) >= resolution_.crowdDensity &&
      localComposite(problem, context, resolver, conflicts, kEarlyCompositeIterations)) {
    out.stats["local_composite"] = 1.0;
  }
  conflicts = resolver.resolve(std::move(conflicts),
                               context.stop.withBudget(resolutionShare_ * context.stop.secondsLeft()));
  out.stats["unrepaired"] = static_cast<double>(conflicts.size());
  out.stats["repairs"] = resolver.stats().repairs;
  out.stats["refinements"] = resolver.stats().refinements;
  out.stats["expansions"] = resolver.stats().expansions;
  out.stats["escalations"] = resolver.stats().escalations;
  out.stats["sweeps"] = resolver.stats().sweeps;
  out.stats["swept"] = resolver.stats().swept;
  out.stats["continued"] = resolver.stats().continued;
  out.stats["kept_steps"] = static_cast<double>(resolver.stats().keptSteps);
  const bool resolved = conflicts.empty();
  context.emit(events::PhaseFinished{"conflict-resolution", secondsSince(started), resolved});
  return resolved;
}

std::optional<std::vector<Trajectory>> CipherPlanner::planOnLattice(const Problem& problem,
                                                                    const PlanningContext& context,
                                                                    PlannerOutput& out, bool joint) const {
  lattice::Settings settings;
  settings.prioritized = !joint;
  settings.finePrioritized = joint;
  settings.joint = joint;
  settings.dt = prioritized_.motion.dt;
  settings.maxExpansions = static_cast<std::size_t>(latticeExpansions_);
  const auto started = Clock::now();
  lattice::Result result = lattice::plan(
      problem, settings, context.stop.withBudget(resolutionShare_ * context.stop.secondsLeft()));
  out.stats["lattice_restarts"] = result.restarts;
  out.stats["lattice_repairs"] = result.repairs;
  out.stats["lattice_expansions"] = static_cast<double>(result.expansions);
  if (!result.solved) {
    context.emit(events::Message{fmt::format("refinement to robot resolution ({:.3f} m cells, {} usable): {}",
                                             result.side, result.cells, result.reason)});
    return std::nullopt;
  }
  // The lattice's own guarantee is checked like any plan before it is taken.
  Plan plan;
  plan.status = PlanStatus::Solved;
  plan.dt = settings.dt;
  plan.result = std::move(result.trajectories);
  const ValidationReport report = validatePlan(problem, plan);
  if (!report.valid()) {
    spdlog::warn("lattice plan rejected by the validator: {}", report.violations.front().message);
    return std::nullopt;
  }
  out.stats["lattice"] = 1.0;
  out.stats["lattice_joint_nodes"] = result.jointNodes;
  const std::string how = result.joint
                              ? fmt::format("jointly, {} constraint-tree node(s)", result.jointNodes)
                              : fmt::format("{} repair(s), {} restart(s)", result.repairs, result.restarts);
  context.emit(events::Message{fmt::format(
      "refinement to robot resolution over the whole workspace: {} usable {:.3f} m cells, MAPF "
      "solved for {} robots in {:.3f} s ({}, {} states expanded)",
      result.cells, result.side, problem.robots.size(), secondsSince(started), how, result.expansions)});
  return std::move(plan.result);
}

bool CipherPlanner::withActions(const Problem& problem, const PlanningContext& context,
                                std::vector<Trajectory>& trajectories, PlannerOutput& out) const {
  if (motion_ == Motion::Geometric) return true;
  kino::LockstepOptions options;
  options.dt = prioritized_.motion.dt;
  options.goalYaw = prioritized_.motion.goalYaw;
  kino::Lockstep lockstep = kino::inLockstep(problem, trajectories, options);
  std::string why = std::move(lockstep.error);
  if (why.empty()) {
    Plan plan;
    plan.status = PlanStatus::Solved;
    plan.dt = options.dt;
    plan.result = std::move(lockstep.trajectories);
    const ValidationReport report = validatePlan(problem, plan);
    if (report.valid()) {
      out.stats["lockstep_turns"] = lockstep.turnPauses;
      trajectories = std::move(plan.result);
      return true;
    }
    why = report.violations.front().message;
    spdlog::warn("geometric plan realised with actions rejected by the validator: {}", why);
  }
  context.emit(events::Message{fmt::format("geometric plan not realised with actions: {}", why)});
  return false;
}

PlannerOutput CipherPlanner::compositePlan(const Problem& robots, const PlanningContext& context,
                                           int iterations, std::size_t salt,
                                           const StopCondition& stop) const {
  CoupledRrtPlanner composite;
  composite.params().set("dt", fmt::format("{:.17g}", prioritized_.motion.dt));
  composite.params().set("clearance", fmt::format("{:.17g}", prioritized_.clearance));
  composite.params().set("simplify_time", "0.1");
  composite.params().set("max_iterations", std::to_string(iterations));
  PlanningContext share = context;
  share.seed = deriveSeed(context.seed, {seeds::kLocalComposite, static_cast<std::uint64_t>(salt)});
  share.stop = stop;
  return composite.solve(robots, share);
}

bool CipherPlanner::localComposite(const Problem& problem, const PlanningContext& context,
                                   ConflictResolver& resolver, std::vector<Conflict>& conflicts,
                                   int iterations) const {
  // The robots still in conflict, planned jointly by RRT-Connect in their composite space (the
  // others ignored), then the others re-timed around them; robots that still conflict with the
  // group join it and the group is planned again, while it has at most `composite_group` robots.
  // Geometric robots only: the composite planner moves them in straight composite segments.
  if (motion_ != Motion::Geometric || compositeGroup_ < 2) return false;
  std::vector<int> group = robotsIn(conflicts);
  const auto join = [&group](const std::vector<Conflict>& remaining) {
    const std::vector<int> more = robotsIn(remaining);
    std::vector<int> joined;
    std::set_union(group.begin(), group.end(), more.begin(), more.end(), std::back_inserter(joined));
    group = std::move(joined);
  };
  if (group.size() < 2 || group.size() > static_cast<std::size_t>(compositeGroup_)) return false;
  const auto started = Clock::now();
  context.emit(events::PhaseStarted{"local-composite"});
  const StopCondition phase = context.stop.withBudget(compositeShare_ * context.stop.secondsLeft());
  const std::vector<Trajectory> before = resolver.trajectories();
  const std::vector<std::vector<Eigen::Vector2d>> beforePaths = resolver.paths();
  bool solved = false;
  for (std::size_t size = 0; group.size() > size &&
                             group.size() <= static_cast<std::size_t>(compositeGroup_) && !solved &&
                             !phase.shouldStop();) {
    size = group.size();
    Problem sub = problem;
    sub.robots.clear();
    for (const int robot : group) sub.robots.push_back(problem.robots[static_cast<std::size_t>(robot)]);
    PlannerOutput joint = compositePlan(sub, context, iterations, size, phase);
    if (joint.status != PlanStatus::Solved) {
      context.emit(events::Message{
          fmt::format("local composite of robots {}: {}", fmt::join(group, ", "), joint.reason)});
      break;
    }
    for (std::size_t k = 0; k < group.size(); ++k) {
      std::vector<Eigen::Vector2d> path;
      for (const Eigen::VectorXd& q : joint.trajectories[k].states) {
        if (path.empty() || (path.back() - q.head<2>()).norm() > 1e-12) path.emplace_back(q.head<2>());
      }
      if (path.size() < 2) path.push_back(path.back());
      resolver.setPlan(group[k], std::move(path), std::move(joint.trajectories[k]));
    }
    conflicts = resolver.findAll();
    if (!conflicts.empty()) conflicts = resolver.retimeAround(group, std::move(conflicts), phase);
    solved = conflicts.empty();
    context.emit(events::Message{fmt::format("local composite of robots {}: {}", fmt::join(group, ", "),
                                             solved ? "solved" : "conflicts with the others remain")});
    join(conflicts);
  }
  if (!solved) {
    // Phase 6 starts from phase 5's trajectories and conflicts.
    for (std::size_t i = 0; i < before.size(); ++i) {
      if (resolver.trajectories()[i].states != before[i].states) {
        resolver.setPlan(static_cast<int>(i), beforePaths[i], before[i]);
      }
    }
    conflicts = resolver.findAll();
  }
  context.emit(events::PhaseFinished{"local-composite", secondsSince(started), solved});
  return solved;
}

}  // namespace cipher

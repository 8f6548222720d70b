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
#include "cipher/mapf/lattice.hpp"
#include "cipher/motion/time_parameterization.hpp"
#include "cipher/planning/registry.hpp"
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
  params_.declare("max_repairs", maxRepairs_, 0, 1000000, "conflict repairs before the fallback");
  params_.declare("fallback_share", fallbackShare_, 0.0, 1.0,
                  "share of the remaining time for prioritized planning before coupled RRT");
  params_.declare("refine_levels", refineLevels_, 0, 10, "refinement levels at most below a coarse cell");
  params_.declare("refine_factor", refineFactor_, 2, 8, "children per side when a cell is refined");
  params_.declare("max_rings", maxRings_, 0, 100000, "rings of area expansion at most");
  params_.declare("resolution_share", resolutionShare_, 0.0, 1.0,
                  "share of the time left at phase 5 for conflict resolution (the rest is the fallback's)");
  params_.declare("escalation_share", escalationShare_, 0.0, 1.0,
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
  params_.declare("retime_sweeps", retimeSweeps_, 0, 1000,
                  "phase 5 wide re-timing rounds (prioritized re-timing of the robots in conflict, keeping "
                  "their paths)");
  params_.declare(
      "crowd_density", crowdDensity_, 0.0, 1.0,
      "phase 5 re-times widely before the pairwise repairs when conflicting pairs outnumber robots "
      "and the robots cover this share of the free area or more");
  params_.declare("crowd_pairs", crowdPairs_, 1, 100000000,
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
      "local_mapf_expansions", localMapfExpansions_, 1000, 1000000000,
      "single-agent search expansions at most for each local MAPF solve of refinement or expansion");
  params_.declare(
      "retime_expansions", retimeExpansions_, 1000, 1000000000,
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

/// RRT-Connect iterations of phase 3's attempt to keep off the other robots' starts and goals.
constexpr std::size_t kEndpointIterations = 1000;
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

// Phase 3: every robot alone, region-guided: RRT-Connect followed with primitives and timed along
// the region schedule, or (guided_planner=control) an OMPL control planner.
struct GuidedPlanning {
  const Problem& problem;
  const PlanningContext& context;
  const PrioritizedSettings& settings;
  const RegionPlan& regions;
  const Decomposition& dec;
  double regionStep;
  bool avoidEndpoints;  ///< paths keep off the other robots' starts and goals where they can

  /// guided_planner=control: the OMPL control planner to use; none: motion primitives only.
  std::optional<kino::ControlPlannerKind> control;
  std::atomic<int> controlPlanned{0};    ///< robots whose phase 3 trajectory the control planner gave
  std::atomic<int> controlFallbacks{0};  ///< robots the control planner failed, planned with primitives

  PathPlanningOptions pathOptions(int robot) const {
    return settings.pathOptions(&regions.guides[static_cast<std::size_t>(robot)]);
  }

  // The other robots' starts and goals as static disks, except those touching the robot's own
  // start or goal: a path that keeps off them leaves conflicts that waiting can resolve.
  std::vector<omplx::DiskSet::StaticDisk> endpointDisks(int robot) const {
    const Robot& self = problem.robots[static_cast<std::size_t>(robot)];
    std::vector<omplx::DiskSet::StaticDisk> disks;
    for (std::size_t j = 0; j < problem.robots.size(); ++j) {
      if (static_cast<int>(j) == robot) continue;
      const Robot& other = problem.robots[j];
      for (const Eigen::Vector2d& c : {other.startPosition(), other.goalPosition()}) {
        if (!touchesEndpoints(self, c, other.radius(), settings.clearance))
          disks.push_back({c, other.radius()});
      }
    }
    return disks;
  }

  // Phase 3 for every robot, on `threads` threads. Each robot's path and timing depend only on
  // its own seed, so the plans are the same for any number of threads; the RobotPlanned events
  // come in robot order once all are done (or at the first robot that could not be planned).
  bool planAll(ConflictResolver& resolver, int threads) {
    const std::size_t n = problem.robots.size();
    std::vector<char> planned(n, 0);  // 0: not attempted (after a failure), 1: planned, 2: failed
    std::vector<double> seconds(n, 0.0);
    std::atomic<std::size_t> next{0};
    std::atomic<bool> failed{false};
    const auto work = [&]() {
      for (std::size_t i = next++; i < n && !failed; i = next++) {
        const auto robotStarted = Clock::now();
        planned[i] = planAlone(static_cast<int>(i), resolver) ? 1 : 2;
        seconds[i] = secondsSince(robotStarted);
        if (planned[i] == 2) failed = true;
      }
    };
    const std::size_t extra = std::min(n, static_cast<std::size_t>(std::max(threads, 1))) - (n > 0 ? 1 : 0);
    std::vector<std::thread> pool;
    pool.reserve(extra);
    for (std::size_t t = 0; t < extra; ++t) pool.emplace_back(work);
    work();
    for (std::thread& t : pool) t.join();
    for (std::size_t i = 0; i < n; ++i) {
      if (planned[i] == 0) continue;
      const bool ok = planned[i] == 1;
      context.emit(events::RobotPlanned{static_cast<int>(i), seconds[i],
                                        ok ? resolver.trajectories()[i].pathLength() : 0.0, ok});
      if (!ok) return false;
    }
    return !failed;
  }

  // Phase 3: the robot alone, with the control planner if asked (falling back to primitives).
  bool planAlone(int robot, ConflictResolver& resolver) {
    const Robot& r = problem.robots[static_cast<std::size_t>(robot)];
    if (control && kino::canPlan(*r.type)) {
      if (planAloneWithControls(robot, resolver)) {
        ++controlPlanned;
        return true;
      }
      if (context.stop.shouldStop()) return false;
      ++controlFallbacks;
    }
    return planAloneWithPrimitives(robot, resolver);
  }

  // The robot alone with planControl, its state sampler biased toward the region path; the
  // geometric path kept for phases 4-5 is the trajectory's positions reduced by string pulling.
  bool planAloneWithControls(int robot, ConflictResolver& resolver) {
    const Robot& r = problem.robots[static_cast<std::size_t>(robot)];
    kino::ControlPlanningOptions options;
    options.dt = settings.motion.dt;
    options.clearance = settings.clearance;
    options.planner = *control;
    // The request's goal tolerance (runPlanner sets goal_tolerance). The closing manoeuvre
    // turns exactly onto the goal heading; the yaw tolerance only absorbs rounding (as
    // kino-decoupled-rrt).
    options.goalTolerance = settings.motion.goalTolerance;
    if (settings.motion.goalYaw && r.type->yawIndex >= 0) options.yawTolerance = 1e-6;
    options.seed = deriveSeed(context.seed, {seeds::kGuided, static_cast<std::uint64_t>(robot)});
    guideControlPlanner(options, regions.guides[static_cast<std::size_t>(robot)]);
    kino::ControlPlanningResult result = kino::planControl(problem.workspace, r, {}, options,
                                                           context.stop.withBudget(settings.robotTimeLimit));
    if (!result.solved) {
      if (!context.stop.shouldStop()) {
        spdlog::info(
            "kino-cipher: control planner {} found no trajectory for robot {} in {:.2f} s ({}); "
            "falling back to motion primitives",
            kino::toString(*control), robot, result.seconds, result.message);
      }
      return false;
    }
    Trajectory trajectory = std::move(result.trajectories.front());
    // The resolver re-times a robot by following its path with primitives, which come to rest at
    // every vertex: the path is the trajectory's positions (one per dt) pulled taut, from each
    // kept vertex straight to the last position it sees collision-free with the robot's bounding
    // disk and the settings' clearance, ending exactly on the goal. Rest states are not kept:
    // a re-timing waits where it needs to anyway. If a chord between two consecutive states
    // is not clear (the motion itself is, but the straight chord of a turn may graze a box),
    // the path is planned as the primitives would plan it.
    std::vector<Eigen::Vector2d> positions;
    positions.reserve(trajectory.states.size() + 1);
    for (const Eigen::VectorXd& s : trajectory.states) positions.emplace_back(s.head<2>());
    if ((positions.back() - r.goalPosition()).norm() > 1e-12) positions.push_back(r.goalPosition());
    auto path = reducePolyline(problem.workspace, r.radius(), settings.clearance, positions);
    if (!path) {
      spdlog::debug(
          "kino-cipher: robot {}: its control trajectory's polyline is not clear; planning its path "
          "with guided RRT-Connect",
          robot);
      path = planDiskPath(problem.workspace, r.radius(), r.startPosition(), r.goalPosition(), {},
                          pathOptions(robot),
                          deriveSeed(context.seed, {seeds::kGuided, static_cast<std::uint64_t>(robot)}),
                          context.stop.withBudget(settings.robotTimeLimit));
      if (!path) return false;
    }
    spdlog::debug("kino-cipher: robot {} planned by {} in {:.3f} s: {} states, path of {} vertices", robot,
                  kino::toString(*control), result.seconds, trajectory.states.size(), path->size());
    resolver.setPlan(robot, std::move(*path), std::move(trajectory));
    return true;
  }

  // The robot alone, along its guided path at top speed where the region schedule allows.
  bool planAloneWithPrimitives(int robot, ConflictResolver& resolver) {
    const Robot& r = problem.robots[static_cast<std::size_t>(robot)];
    const std::uint64_t seed = deriveSeed(context.seed, {seeds::kGuided, static_cast<std::uint64_t>(robot)});
    std::optional<std::vector<Eigen::Vector2d>> path;
    if (avoidEndpoints) {
      // A short attempt (a count of iterations, so that the plan does not depend on the load):
      // when the others' endpoints block every passage it fails, and the path ignores them.
      PathPlanningOptions options = pathOptions(robot);
      options.maxIterations = kEndpointIterations;
      path =
          planDiskPath(problem.workspace, r.radius(), r.startPosition(), r.goalPosition(),
                       endpointDisks(robot), options, seed, context.stop.withBudget(settings.robotTimeLimit));
    }
    if (!path) {
      path = planDiskPath(problem.workspace, r.radius(), r.startPosition(), r.goalPosition(), {},
                          pathOptions(robot), seed, context.stop.withBudget(settings.robotTimeLimit));
    }
    if (!path) return false;
    const PathFollowing following = settings.motionOf(r).follow(*path);
    VelocityTuningOptions timing;
    timing.notBefore = regionSchedule(robot, following.samples);
    auto t = settings.motionOf(r).timeAlong(following, {}, timing, context.stop);
    if (!t) return false;
    resolver.setPlan(robot, std::move(*path), std::move(*t));
    return true;
  }

  // The region schedule along a path: the robot does not advance into the k-th cell of its
  // region path before the MAPF step at which the schedule enters that cell, one MAPF step being
  // `regionStep` times the time to cross a cell at top speed. Samples are matched to
  // the region path in order (a sample outside it keeps the cell before); empty when off or
  // when the robot has no region path.
  std::vector<std::size_t> regionSchedule(int robot, const std::vector<Eigen::Vector2d>& samples) const {
    if (!(regionStep > 0.0) || !regions.mapf.solved) return {};
    const auto& route = regions.mapf.paths[static_cast<std::size_t>(robot)];
    if (route.empty()) return {};
    const Robot& r = problem.robots[static_cast<std::size_t>(robot)];
    const double stepSeconds = regionStep * dec.cellSize() / r.type->maxSpeed;
    std::vector<std::pair<int, std::size_t>> entries;  // (cell, first dt step allowed in it)
    for (std::size_t k = 0; k < route.size(); ++k) {
      if (entries.empty() || entries.back().first != route[k]) {
        entries.emplace_back(
            route[k], static_cast<std::size_t>(std::ceil(k * stepSeconds / settings.motion.dt - 1e-9)));
      }
    }
    std::vector<std::size_t> notBefore(samples.size(), 0);
    std::size_t at = 0;
    for (std::size_t i = 0; i < samples.size(); ++i) {
      const int cell = dec.cellAt(samples[i]);
      for (std::size_t look = at + 1; look < entries.size() && look <= at + 2; ++look) {
        if (entries[look].first == cell) {
          at = look;
          break;
        }
      }
      notBefore[i] = entries[at].second;
    }
    return notBefore;
  }
};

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
  const std::size_t n = problem.robots.size();
  PlannerOutput out;
  out.dt = prioritized_.motion.dt;
  // Robots covering crowd_density of the free area or more (crowds, tight rooms): coarse cells
  // of five robot diameters hold few of them, so the refinement goes straight to its end point,
  // cells one robot wide over the whole workspace, and solves the MAPF there. The pipeline
  // runs if that fails.
  const bool dense = lattice_ && motion_ == Motion::Geometric && robotDensity(problem) >= crowdDensity_;
  if (dense) {
    const auto started = Clock::now();
    context.emit(events::PhaseStarted{"robot-resolution"});
    std::optional<std::vector<Trajectory>> planned = planOnLattice(problem, context, out);
    context.emit(events::PhaseFinished{"robot-resolution", secondsSince(started), planned.has_value()});
    if (planned) {
      out.stats["fallback"] = 0;
      out.status = PlanStatus::Solved;
      out.trajectories = std::move(*planned);
      return out;
    }
    // A few robots in a tight room that the lattice cannot time (someone must wait for a robot
    // planned after it): a short joint plan of them all (an iteration budget) first.
    if (n >= 2 && n <= static_cast<std::size_t>(earlyCompositeGroup_)) {
      const auto joint = Clock::now();
      context.emit(events::PhaseStarted{"local-composite"});
      PlannerOutput all =
          compositePlan(problem, context, kEarlyCompositeIterations, 0,
                        context.stop.withBudget(compositeShare_ * context.stop.secondsLeft()));
      const bool solved = all.status == PlanStatus::Solved;
      context.emit(events::PhaseFinished{"local-composite", secondsSince(joint), solved});
      if (solved) {
        out.stats["fallback"] = 0;
        out.stats["local_composite"] = 1.0;
        out.status = PlanStatus::Solved;
        out.trajectories = std::move(all.trajectories);
        return out;
      }
    }
    // Then at most 8 robots on a finer lattice, and jointly on every lattice: any of them may
    // wait or step aside for any other (a swap through a door that no order of robots planned
    // one by one gets through).
    if (latticeJoint_ && n >= 2 && n <= kJointLatticeRobots && !context.stop.shouldStop()) {
      const auto joint = Clock::now();
      context.emit(events::PhaseStarted{"robot-resolution-joint"});
      std::optional<std::vector<Trajectory>> together = planOnLattice(problem, context, out, true);
      context.emit(
          events::PhaseFinished{"robot-resolution-joint", secondsSince(joint), together.has_value()});
      if (together) {
        out.stats["fallback"] = 0;
        out.status = PlanStatus::Solved;
        out.trajectories = std::move(*together);
        return out;
      }
    }
  }
  RegionPlan regions = planRegions(problem, regions_, context);
  out.stats["mapf_solved"] = regions.mapf.solved ? 1.0 : 0.0;
  out.stats["cells"] = regions.decomposition->leafCount();
  out.stats["fallback"] = 0;

  ResolutionSettings resolution;
  resolution.refineLevels = refineLevels_;
  resolution.refineFactor = refineFactor_;
  resolution.maxRings = maxRings_;
  resolution.retimeExpansions = retimeExpansions_;
  resolution.localMapfExpansions = localMapfExpansions_;
  resolution.maxRepairs = maxRepairs_;
  resolution.escalationShare = escalationShare_;
  resolution.retimeSweeps = retimeSweeps_;
  resolution.crowdDensity = crowdDensity_;
  resolution.crowdPairs = crowdPairs_;
  ConflictResolver resolver(problem, context, prioritized_, regions, *regions.decomposition, resolution);
  std::optional<kino::ControlPlannerKind> control;
  if (motion_ == Motion::Kinodynamic && guidedPlanner_ == "control") {
    control = kino::parseControlPlanner(controlPlanner_).value_or(kino::ControlPlannerKind::Rrt);
  }
  GuidedPlanning guided{problem,     context,         prioritized_, regions, *regions.decomposition,
                        regionStep_, avoidEndpoints_, control};
  out.stats["refinements"] = 0;
  out.stats["expansions"] = 0;

  auto started = Clock::now();
  context.emit(events::PhaseStarted{"guided-planning"});
  const bool allPlanned = guided.planAll(resolver, threads_);
  context.emit(events::PhaseFinished{"guided-planning", secondsSince(started), allPlanned});
  if (guided.control) {
    out.stats["control_planned"] = guided.controlPlanned.load();
    out.stats["control_fallbacks"] = guided.controlFallbacks.load();
  }
  if (context.stop.shouldStop()) {
    out.status = statusFor(context.stop.reason());
    out.reason = "stopped during guided planning";
    return out;
  }

  bool resolved = false;
  std::vector<Conflict> conflicts;
  if (allPlanned) {
    started = Clock::now();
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
        return out;
      }
    }
    // A few robots in conflict in a dense space (robots covering crowd_density of the free area:
    // tight rooms): first a short joint plan of just them (an iteration budget), which settles a
    // tight coordination at once where pairwise repairs would escalate at length. On sparse maps
    // the pairwise repairs keep their shorter paths.
    if (!conflicts.empty() && robotsIn(conflicts).size() <= static_cast<std::size_t>(earlyCompositeGroup_) &&
        robotDensity(problem) >= crowdDensity_ &&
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
    resolved = conflicts.empty();
    context.emit(events::PhaseFinished{"conflict-resolution", secondsSince(started), resolved});
  }
  if (!resolved && allPlanned && !context.stop.shouldStop()) {
    resolved = localComposite(problem, context, resolver, conflicts, 0);
    out.stats["local_composite"] = resolved ? 1.0 : 0.0;
  }
  if (resolved) {
    out.status = PlanStatus::Solved;
    out.trajectories = resolver.takeTrajectories();
    return out;
  }
  if (context.stop.shouldStop()) {
    out.status = statusFor(context.stop.reason());
    out.reason = "stopped during conflict resolution";
    return out;
  }

  // Phase 6: prioritized planning with the region guides, then the composite planner. Robots
  // that are in no remaining conflict keep their trajectories (they are collision-free among
  // themselves) and go first; at first only the robots still in conflict are planned around them.
  std::vector<const Trajectory*> keep;
  int replanned = static_cast<int>(n);
  if (allPlanned) {
    keep.assign(n, nullptr);
    std::vector<char> inConflict(n, 0);
    for (const Conflict& c : conflicts) {
      inConflict[static_cast<std::size_t>(c.robotA)] = 1;
      inConflict[static_cast<std::size_t>(c.robotB)] = 1;
    }
    replanned = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (inConflict[i] != 0) {
        ++replanned;
      } else {
        keep[i] = &resolver.trajectories()[i];
      }
    }
  }
  context.emit(events::FallbackEntered{
      "prioritized", allPlanned ? fmt::format("conflicts remain after repair; re-planning the {} robot(s) in "
                                              "them around the others first",
                                              replanned)
                                : "a robot could not be planned alone"});
  out.stats["fallback"] = 1;
  PlanningContext share = context;
  share.stop = context.stop.withBudget(fallbackShare_ * context.stop.secondsLeft());
  PlannerOutput prioritized = planPrioritized(
      problem, share, prioritized_,
      [&regions](int robot) { return &regions.guides[static_cast<std::size_t>(robot)]; }, {}, keep);
  if (prioritized.status == PlanStatus::Solved || context.stop.shouldStop()) {
    prioritized.stats.insert(out.stats.begin(), out.stats.end());
    return prioritized;
  }
  const char* const compositeName = motion_ == Motion::Kinodynamic ? "kino-coupled-rrt" : "coupled-rrt";
  context.emit(events::FallbackEntered{compositeName, prioritized.reason});
  out.stats["fallback"] = 2;
  if (!PlannerRegistry::builtin().contains(compositeName)) {
    out.status = PlanStatus::Failed;
    out.reason =
        fmt::format("prioritized fallback failed ({}) and there is no {}", prioritized.reason, compositeName);
    return out;
  }
  std::unique_ptr<Planner> coupled = PlannerRegistry::builtin().create(compositeName);
  PlannerOutput composite = coupled->solve(problem, context);
  composite.stats.insert(out.stats.begin(), out.stats.end());
  return composite;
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

PlannerOutput CipherPlanner::solveWithControls(const Problem& problem, const PlanningContext& context,
                                               int robot) const {
  // Phases 3-5 follow geometric paths with motion primitives and re-time them; a type without
  // primitives cannot be re-timed that way. Phases 1-2 still run (their events and statistics),
  // then phase 6 plans with the OMPL control planner, prioritized (kino-decoupled-rrt), and the
  // composite one if that fails.
  RegionPlan regions = planRegions(problem, regions_, context);
  const Robot& r = problem.robots[static_cast<std::size_t>(robot)];
  const std::string why = fmt::format(
      "robot {} (type '{}') has no motion primitives: planned with the OMPL "
      "control planner",
      robot, r.type->name);
  PlannerOutput result;
  for (const char* name : {"kino-decoupled-rrt", "kino-coupled-rrt"}) {
    if (!PlannerRegistry::builtin().contains(name)) continue;
    context.emit(events::FallbackEntered{name, result.reason.empty() ? why : result.reason});
    std::unique_ptr<Planner> planner = PlannerRegistry::builtin().create(name);
    // The request's goal tolerance and heading, and this planner's step and clearance.
    ParameterSet& params = planner->params();
    params.set("goal_tolerance", fmt::format("{:.17g}", prioritized_.motion.goalTolerance));
    params.set("goal_yaw", prioritized_.motion.goalYaw ? "true" : "false");
    params.set("dt", fmt::format("{:.17g}", prioritized_.motion.dt));
    params.set("clearance", fmt::format("{:.17g}", prioritized_.clearance));
    PlanningContext share = context;
    if (std::string(name) == "kino-decoupled-rrt") {
      share.stop = context.stop.withBudget(fallbackShare_ * context.stop.secondsLeft());
    }
    result = planner->solve(problem, share);
    result.stats["mapf_solved"] = regions.mapf.solved ? 1.0 : 0.0;
    result.stats["cells"] = regions.decomposition->leafCount();
    result.stats["fallback"] = std::string(name) == "kino-decoupled-rrt" ? 1 : 2;
    if (result.status == PlanStatus::Solved || context.stop.shouldStop()) return result;
  }
  return result;
}

}  // namespace cipher

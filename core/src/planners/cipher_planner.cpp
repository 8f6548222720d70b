#include "cipher/planners/cipher_planner.hpp"

#include <fmt/format.h>

#include <chrono>

#include "cipher/baselines/time_parameterization.hpp"
#include "cipher/conflicts/conflicts.hpp"

namespace cipher {

CipherPlanner::CipherPlanner() {
  regions_.declare(params_);
  prioritized_.declare(params_);
  params_.declare("max_repairs", maxRepairs_, 0, 1000000, "conflict repairs before the fallback");
  params_.declare("fallback_share", fallbackShare_, 0.0, 1.0,
                  "share of the remaining time for prioritized planning before coupled RRT");
}

namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

std::uint64_t robotSeed(std::uint64_t seed, int round, int robot) {
  return seed * 6364136223846793005ULL + static_cast<std::uint64_t>(round) * 1442695040888963407ULL +
         static_cast<std::uint64_t>(robot);
}

struct Pipeline {
  const Problem& problem;
  const PlanningContext& context;
  const PrioritizedSettings& settings;
  const RegionPlan& regions;
  std::vector<std::vector<Eigen::Vector2d>> paths;
  std::vector<Trajectory> trajectories;
  std::vector<double> radii;

  double maxStep(int robot) const {
    return problem.robots[static_cast<std::size_t>(robot)].type->maxSpeed * settings.dt * (1.0 - 1e-9);
  }

  PathPlanningOptions pathOptions(int robot) const {
    PathPlanningOptions o;
    o.clearance = settings.clearance;
    o.range = settings.rrtRange;
    o.simplifyTime = settings.simplifyTime;
    o.guide = &regions.guides[static_cast<std::size_t>(robot)];
    return o;
  }

  // Phase 3: the robot alone, along its guided path at full speed.
  bool planAlone(int robot) {
    const Robot& r = problem.robots[static_cast<std::size_t>(robot)];
    auto path = planDiskPath(problem.workspace, r.radius(), r.startPosition(), r.goalPosition(), {},
                             pathOptions(robot), robotSeed(context.seed, 0, robot),
                             context.stop.withBudget(settings.robotTimeLimit));
    if (!path) return false;
    paths[static_cast<std::size_t>(robot)] = *path;
    auto t = tuneVelocity(discretizePolyline(*path, maxStep(robot)), r.radius(), r.start, r.type->yawIndex,
                          {}, {}, context.stop);
    if (!t) return false;
    trajectories[static_cast<std::size_t>(robot)] = std::move(*t);
    return true;
  }

  std::vector<MovingDisk> othersThan(int robot) const {
    std::vector<MovingDisk> others;
    for (std::size_t j = 0; j < trajectories.size(); ++j) {
      if (static_cast<int>(j) != robot) others.push_back({&trajectories[j], radii[j]});
    }
    return others;
  }

  ConflictQuery query() const {
    ConflictQuery q;
    q.dt = settings.dt;
    return q;
  }

  bool conflictFree(int robot) const {
    return conflictsWith(robot, trajectoryPointers(trajectories), radii, query()).empty();
  }

  // Phase 5 repair of one robot: re-time along its path against everyone else; failing that,
  // re-route around the robots that rest on its way and re-time.
  bool repair(int robot, int round) {
    const Robot& r = problem.robots[static_cast<std::size_t>(robot)];
    VelocityTuningOptions tuning;
    tuning.dt = settings.dt;
    tuning.clearance = settings.clearance;
    // A repair should fail fast so that the next strategy gets its turn: one path length of
    // waiting at most, and a greedy search.
    tuning.horizonFactor = 1;
    tuning.heuristicWeight = 2.0;
    const auto others = othersThan(robot);
    Trajectory previous = trajectories[static_cast<std::size_t>(robot)];
    auto retimed = tuneVelocity(discretizePolyline(paths[static_cast<std::size_t>(robot)], maxStep(robot)),
                                r.radius(), r.start, r.type->yawIndex, others, tuning, context.stop);
    if (retimed) {
      trajectories[static_cast<std::size_t>(robot)] = std::move(*retimed);
      if (conflictFree(robot)) return true;
      trajectories[static_cast<std::size_t>(robot)] = previous;
    }
    if (context.stop.shouldStop()) return false;
    std::vector<omplx::DiskSet::StaticDisk> resting;
    for (std::size_t j = 0; j < problem.robots.size(); ++j) {
      if (static_cast<int>(j) == robot) continue;
      const Eigen::Vector2d g = problem.robots[j].goalPosition();
      const double keep = r.radius() + settings.clearance + radii[j];
      if ((g - r.startPosition()).norm() < keep || (g - r.goalPosition()).norm() < keep) continue;
      resting.push_back({g, radii[j]});
    }
    auto path = planDiskPath(problem.workspace, r.radius(), r.startPosition(), r.goalPosition(), resting,
                             pathOptions(robot), robotSeed(context.seed, round, robot),
                             context.stop.withBudget(settings.robotTimeLimit));
    if (!path) return false;
    auto rerouted = tuneVelocity(discretizePolyline(*path, maxStep(robot)), r.radius(), r.start,
                                 r.type->yawIndex, others, tuning, context.stop);
    if (!rerouted) return false;
    trajectories[static_cast<std::size_t>(robot)] = std::move(*rerouted);
    if (conflictFree(robot)) {
      paths[static_cast<std::size_t>(robot)] = std::move(*path);
      return true;
    }
    trajectories[static_cast<std::size_t>(robot)] = std::move(previous);
    return false;
  }
};

PlanStatus stoppedStatus(const StopCondition& stop) {
  return stop.reason() == StopReason::Cancelled ? PlanStatus::Cancelled : PlanStatus::Timeout;
}

}  // namespace

PlannerOutput CipherPlanner::solve(const Problem& problem, const PlanningContext& context) {
  const std::size_t n = problem.robots.size();
  PlannerOutput out;
  out.dt = prioritized_.dt;
  const RegionPlan regions = planRegions(problem, regions_, context);
  out.stats["mapf_solved"] = regions.mapf.solved ? 1.0 : 0.0;
  out.stats["cells"] = regions.decomposition->leafCount();
  out.stats["fallback"] = 0;

  Pipeline pipe{problem, context, prioritized_, regions, {}, {}, {}};
  pipe.paths.resize(n);
  pipe.trajectories.resize(n);
  for (const Robot& r : problem.robots) pipe.radii.push_back(r.radius());

  auto started = Clock::now();
  context.emit(events::PhaseStarted{"guided-planning"});
  bool allPlanned = true;
  for (std::size_t i = 0; i < n && allPlanned; ++i) {
    const auto robotStarted = Clock::now();
    allPlanned = pipe.planAlone(static_cast<int>(i));
    context.emit(events::RobotPlanned{static_cast<int>(i), since(robotStarted),
                                      pipe.trajectories[i].pathLength(), allPlanned});
  }
  context.emit(events::PhaseFinished{"guided-planning", since(started), allPlanned});
  if (context.stop.shouldStop()) {
    out.status = stoppedStatus(context.stop);
    out.reason = "stopped during guided planning";
    return out;
  }

  bool resolved = false;
  if (allPlanned) {
    started = Clock::now();
    context.emit(events::PhaseStarted{"conflict-resolution"});
    auto conflicts = findConflicts(trajectoryPointers(pipe.trajectories), pipe.radii, pipe.query());
    out.stats["conflicts"] = static_cast<double>(conflicts.size());
    events::ConflictsFound found;
    found.count = static_cast<int>(conflicts.size());
    for (std::size_t k = 0; k < conflicts.size() && k < 3; ++k) {
      found.first.push_back(
          {conflicts[k].robotA, conflicts[k].robotB, conflicts[k].time, conflicts[k].position});
    }
    context.emit(found);
    int repairs = 0;
    int round = 1;
    while (!conflicts.empty() && repairs < maxRepairs_ && !context.stop.shouldStop()) {
      const Conflict& c = conflicts.front();
      ++repairs;
      const bool fixed =
          pipe.repair(c.robotB, round) || (!context.stop.shouldStop() && pipe.repair(c.robotA, round));
      ++round;
      if (!fixed) {
        context.emit(events::Message{fmt::format("conflict of robots {} and {} at t={:.1f} s not repaired",
                                                 c.robotA, c.robotB, c.time)});
        break;
      }
      conflicts = findConflicts(trajectoryPointers(pipe.trajectories), pipe.radii, pipe.query());
    }
    out.stats["repairs"] = repairs;
    resolved = conflicts.empty();
    context.emit(events::PhaseFinished{"conflict-resolution", since(started), resolved});
  }
  if (resolved) {
    out.status = PlanStatus::Solved;
    out.trajectories = std::move(pipe.trajectories);
    return out;
  }
  if (context.stop.shouldStop()) {
    out.status = stoppedStatus(context.stop);
    out.reason = "stopped during conflict resolution";
    return out;
  }

  // Phase 6: prioritized planning with the region guides, then the composite planner.
  context.emit(events::FallbackEntered{
      "prioritized", allPlanned ? "conflicts remain after repair" : "a robot could not be planned alone"});
  out.stats["fallback"] = 1;
  PlanningContext share = context;
  share.stop = context.stop.withBudget(fallbackShare_ * context.stop.secondsLeft());
  PlannerOutput prioritized = planPrioritized(problem, share, prioritized_, [&regions](int robot) {
    return &regions.guides[static_cast<std::size_t>(robot)];
  });
  if (prioritized.status == PlanStatus::Solved || context.stop.shouldStop()) {
    prioritized.stats.insert(out.stats.begin(), out.stats.end());
    return prioritized;
  }
  context.emit(events::FallbackEntered{"coupled-rrt", prioritized.reason});
  out.stats["fallback"] = 2;
  CoupledRrtPlanner coupled;
  PlannerOutput composite = coupled.solve(problem, context);
  composite.stats.insert(out.stats.begin(), out.stats.end());
  return composite;
}

}  // namespace cipher

#include "cipher/baselines/kino_baselines.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <numeric>

#include "cipher/guided/guided_path.hpp"
#include "cipher/planning/seeds.hpp"
#include "cipher/prioritized/prioritized.hpp"

namespace cipher {

void KinoBaselineSettings::declare(ParameterSet& params) {
  params.declare("dt", dt, 0.01, 1.0, "plan time step (s): every control lasts a whole number of steps");
  params.declare("clearance", clearance, 0.0, 1.0, "extra distance kept from obstacles and robots (m)");
  params.declare("planner", planner, kino::controlPlannerNames(), "OMPL control planner");
  params.declare("goal_bias", goalBias, 0.0, 1.0, "probability of sampling the goal");
  params.declare("min_steps", minSteps, 1, 100000, "shortest control duration (steps of dt)");
  params.declare("max_steps", maxSteps, 1, 100000, "longest control duration (steps of dt)");
  params.declare("connect_radius", connectRadius, 0.0, 1e6,
                 "distance to the goal (m) from which a tree state tries to steer there and stop");
  params.declare("time_weight", timeWeight, 0.0, 1e6, "weight of time (per s) in the state distance");
  params.declare("horizon", horizon, 0.0, 1e7, "latest time of a tree state (s); 0 = automatic");
  params.declare("goal_tolerance", goalTolerance, 1e-6, 1e6,
                 "distance from the goal the robots may stop at (m); a request's goal tolerance sets it");
  params.declare("goal_yaw", goalYaw,
                 "turn to the goal's heading at the end (default: the final heading is free)");
  params.declare("sst_selection_radius", sstSelectionRadius, 0.0, 1e6, "SST selection radius");
  params.declare("sst_pruning_radius", sstPruningRadius, 0.0, 1e6, "SST pruning (witness) radius");
  params.declare("kpiece_cell_size", kpieceCellSize, 1e-3, 1e6, "KPIECE1 projection cell size (m)");
  params.declare("control_samples", controlSamples, 1, 1000, "RRT: controls tried per extension");
}

kino::ControlPlanningOptions KinoBaselineSettings::options(std::uint64_t seed) const {
  kino::ControlPlanningOptions o;
  o.dt = dt;
  o.clearance = clearance;
  o.planner = kino::parseControlPlanner(planner).value_or(kino::ControlPlannerKind::Sst);
  o.goalBias = goalBias;
  o.minSteps = minSteps;
  o.maxSteps = std::max(minSteps, maxSteps);
  o.connectRadius = connectRadius;
  o.timeWeight = timeWeight;
  o.horizon = horizon;
  o.goalTolerance = goalTolerance;
  // The manoeuvre turns exactly onto the goal heading; the tolerance only absorbs rounding.
  if (goalYaw) o.yawTolerance = 1e-6;
  o.sstSelectionRadius = sstSelectionRadius;
  o.sstPruningRadius = sstPruningRadius;
  o.kpieceCellSize = kpieceCellSize;
  o.controlSamples = controlSamples;
  o.seed = seed;
  return o;
}

namespace {}  // namespace

KinoDecoupledRrtPlanner::KinoDecoupledRrtPlanner() {
  settings_.declare(params_);
  params_.declare("robot_time_limit", robotTimeLimit_, 0.01, 1e6,
                  "control-planner seconds per robot and attempt");
  params_.declare("max_restarts", maxRestarts_, 0, 1000000, "priority reorderings before giving up");
  params_.declare("avoid_later_starts", avoidLaterStarts_,
                  "first try each robot clear of the starts of the robots after it (then without)");
}

PlannerOutput KinoDecoupledRrtPlanner::solve(const Problem& problem, const PlanningContext& context) {
  const std::size_t n = problem.robots.size();
  const StopCondition& stop = context.stop;
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  double propagations = 0.0;

  const auto place = [&](int attempt, const std::vector<int>& priority, std::size_t pos,
                         const std::vector<MovingDisk>& placed) -> RobotPlacement {
    const int robot = priority[pos];
    const Robot& r = problem.robots[static_cast<std::size_t>(robot)];
    const auto robotStarted = std::chrono::steady_clock::now();
    const kino::ControlPlanningOptions options = settings_.options(deriveSeed(
        context.seed,
        {seeds::kKinoPrioritized, static_cast<std::uint64_t>(attempt), static_cast<std::uint64_t>(robot)}));

    kino::ControlPlanningResult result;
    // The robots after this one wait at their starts until they are planned; keeping clear of
    // them is a heuristic (it may block a passage), so it gets half the budget and a retry.
    // Starts that would block this robot's own start or goal are left out (as the geometric
    // baseline's path constraints do): with them the first try could never succeed.
    std::vector<Trajectory> waiting;
    waiting.reserve(n);
    std::vector<MovingDisk> obstacles = placed;
    if (avoidLaterStarts_) {
      for (std::size_t later = pos + 1; later < n; ++later) {
        const Robot& w = problem.robots[static_cast<std::size_t>(priority[later])];
        if (touchesEndpoints(r, w.startPosition(), w.radius(), settings_.clearance)) continue;
        waiting.push_back(Trajectory{{w.start}, {}});
        obstacles.push_back({&waiting.back(), w.radius()});
      }
    }
    if (!waiting.empty()) {
      result =
          kino::planControl(problem.workspace, r, obstacles, options, stop.withBudget(0.5 * robotTimeLimit_));
      propagations += static_cast<double>(result.propagations);
      if (!result.solved && !stop.shouldStop()) {
        spdlog::debug("kino-decoupled-rrt: robot {} not placed clear of later starts ({}); trying without",
                      robot, result.message);
      }
    }
    if (!result.solved && !stop.shouldStop()) {
      const double budget = waiting.empty() ? robotTimeLimit_ : 0.5 * robotTimeLimit_;
      result = kino::planControl(problem.workspace, r, placed, options, stop.withBudget(budget));
      propagations += static_cast<double>(result.propagations);
    }
    if (!result.solved) return {std::nullopt, fmt::format("robot {}: {}", robot, result.message)};
    spdlog::debug("kino-decoupled-rrt: robot {} placed {} in {:.3f} s ({} states, {} propagation steps)",
                  robot, pos, secondsSince(robotStarted), result.trajectories.front().states.size(),
                  result.propagations);
    return {std::move(result.trajectories.front()), {}};
  };
  PlannerOutput out =
      runPriorityRestarts(problem, context, std::move(order), maxRestarts_, "kino-decoupled-rrt", place);
  out.dt = settings_.dt;
  out.stats["propagations"] = propagations;
  return out;
}

KinoCoupledRrtPlanner::KinoCoupledRrtPlanner() {
  settings_.declare(params_);
}

PlannerOutput KinoCoupledRrtPlanner::solve(const Problem& problem, const PlanningContext& context) {
  PlannerOutput out;
  out.dt = settings_.dt;
  context.emit(events::PhaseStarted{"kino-coupled-rrt"});
  const kino::ControlPlanningResult result = kino::planControlJoint(
      problem.workspace, problem.robots, {}, settings_.options(context.seed), context.stop);
  context.emit(events::PhaseFinished{"kino-coupled-rrt", result.seconds, result.solved});
  out.stats["propagations"] = static_cast<double>(result.propagations);
  if (!result.solved) {
    out.status = statusFor(context.stop.reason());
    out.reason = fmt::format("{} in the composite space of {} robots: {}", settings_.planner,
                             problem.robots.size(), result.message);
    return out;
  }
  out.status = PlanStatus::Solved;
  out.trajectories = result.trajectories;
  return out;
}

}  // namespace cipher

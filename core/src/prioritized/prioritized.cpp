#include "cipher/prioritized/prioritized.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <numeric>
#include <stdexcept>

#include "cipher/guided/guided_path.hpp"
#include "cipher/motion/time_parameterization.hpp"
#include "cipher/planning/seeds.hpp"

namespace cipher {

void PrioritizedSettings::declare(ParameterSet& params) {
  params.declare("dt", motion.dt, 0.01, 1.0, "plan time step (s)");
  params.declare("clearance", clearance, 0.0, 1.0, "extra distance kept from obstacles and robots (m)");
  params.declare("rrt_range", rrtRange, 0.0, 1e6, "RRT-Connect step length (m); 0 = OMPL default");
  params.declare("robot_time_limit", robotTimeLimit, 0.01, 1e6, "RRT-Connect seconds per robot");
  params.declare("simplify_time", simplifyTime, 0.0, 1e6, "path simplification seconds per robot");
  params.declare("max_restarts", maxRestarts, 0, 1000000, "priority reorderings before giving up");
  params.declare("horizon_factor", horizonFactor, 1, 1000,
                 "space-time search horizon, in path lengths beyond the last arrival");
}

PathPlanningOptions PrioritizedSettings::pathOptions(const RegionGuide* guide) const {
  PathPlanningOptions o;
  o.clearance = clearance;
  o.range = rrtRange;
  o.simplifyTime = simplifyTime;
  o.guide = guide;
  return o;
}

namespace {

using StaticDisk = omplx::DiskSet::StaticDisk;

// Disks the path of robot `robot` keeps away from: goals of robots already planned (they rest
// there for ever) and starts of robots still to come (they may wait there), minus any that would
// make the robot's own start or goal unreachable.
std::vector<StaticDisk> pathConstraints(const Problem& problem, const std::vector<int>& order,
                                        std::size_t position, double clearance) {
  const Robot& self = problem.robots[static_cast<std::size_t>(order[position])];
  std::vector<StaticDisk> disks;
  for (std::size_t p = 0; p < order.size(); ++p) {
    if (p == position) continue;
    const Robot& other = problem.robots[static_cast<std::size_t>(order[p])];
    const Eigen::Vector2d c = p < position ? other.goalPosition() : other.startPosition();
    if (!touchesEndpoints(self, c, other.radius(), clearance)) disks.push_back({c, other.radius()});
  }
  return disks;
}

}  // namespace

PlannerOutput planPrioritized(const Problem& problem, const PlanningContext& context,
                              const PrioritizedSettings& settings, const GuideProvider& guides,
                              std::vector<int> order, const std::vector<const Trajectory*>& keep,
                              std::size_t keptAttemptExpansions) {
  const std::size_t n = problem.robots.size();
  PlannerOutput out;
  out.dt = settings.motion.dt;
  const StopCondition& stop = context.stop;
  if (!keep.empty() && keep.size() != n)
    throw std::invalid_argument("planPrioritized: keep needs one entry per robot");
  // A kept robot is planned only by a restart: without restarts it may be anything its
  // trajectory is (e.g. moving at its start).
  for (std::size_t i = 0; i < n; ++i) {
    if (!keep.empty() && keep[i] != nullptr && settings.maxRestarts == 0) continue;
    std::string why = MotionModel(problem.robots[i], settings.motion).unsupportedReason(static_cast<int>(i));
    if (!why.empty()) {
      out.status = PlanStatus::Failed;
      out.reason = std::move(why);
      return out;
    }
  }

  if (order.size() != n) {
    order.resize(n);
    std::iota(order.begin(), order.end(), 0);
  }
  const auto kept = [&keep](int robot) {
    return keep.empty() ? nullptr : keep[static_cast<std::size_t>(robot)];
  };
  std::size_t keptCount = 0;
  if (!keep.empty()) {
    // The kept robots come first, in their order; the first attempt does not re-plan them.
    keptCount = static_cast<std::size_t>(
        std::stable_partition(order.begin(), order.end(), [&](int robot) { return kept(robot) != nullptr; }) -
        order.begin());
  }
  VelocityTuningOptions tuning;
  tuning.dt = settings.motion.dt;
  tuning.clearance = settings.clearance;
  tuning.horizonFactor = settings.horizonFactor;

  const auto place = [&](int attempt, const std::vector<int>& priority, std::size_t pos,
                         const std::vector<MovingDisk>& placed) -> RobotPlacement {
    const int robot = priority[pos];
    const Robot& r = problem.robots[static_cast<std::size_t>(robot)];
    if (attempt == 0 && pos < keptCount) return {*kept(robot), {}, false};
    const std::uint64_t seed = deriveSeed(
        context.seed,
        {seeds::kPrioritized, static_cast<std::uint64_t>(attempt), static_cast<std::uint64_t>(robot)});
    const StopCondition robotStop = stop.withBudget(settings.robotTimeLimit);

    const PathPlanningOptions robotPathOptions = settings.pathOptions(guides ? guides(robot) : nullptr);
    auto path = planDiskPath(problem.workspace, r.radius(), r.startPosition(), r.goalPosition(),
                             pathConstraints(problem, priority, pos, settings.clearance), robotPathOptions,
                             seed, robotStop);
    if (!path) {
      // The constraints are a heuristic; the space-time search enforces the real ones.
      path = planDiskPath(problem.workspace, r.radius(), r.startPosition(), r.goalPosition(), {},
                          robotPathOptions, seed, robotStop);
    }
    if (!path) return {std::nullopt, fmt::format("robot {}: RRT-Connect found no path", robot)};
    VelocityTuningOptions robotTuning = tuning;
    if (attempt == 0 && keptCount > 0) robotTuning.maxExpansions = keptAttemptExpansions;
    std::optional<Trajectory> trajectory = settings.motionOf(r).alongPath(*path, placed, robotTuning, stop);
    if (!trajectory)
      return {std::nullopt, fmt::format("robot {}: no collision-free schedule along its path", robot)};
    return {std::move(trajectory), {}};
  };
  out = runPriorityRestarts(problem, context, std::move(order), settings.maxRestarts, "decoupled-rrt", place);
  out.dt = settings.motion.dt;
  return out;
}

PlannerOutput runPriorityRestarts(const Problem& problem, const PlanningContext& context,
                                  std::vector<int> order, int maxRestarts, const std::string& name,
                                  const PlaceRobot& place) {
  const std::size_t n = problem.robots.size();
  if (order.size() != n) {
    throw std::invalid_argument(
        fmt::format("runPriorityRestarts: the order has {} robots, the problem {}", order.size(), n));
  }
  PlannerOutput out;
  const StopCondition& stop = context.stop;
  std::string lastFailure = "no attempt finished";
  for (int attempt = 0; attempt <= maxRestarts; ++attempt) {
    std::vector<Trajectory> trajectories(n);
    std::vector<MovingDisk> placed;
    placed.reserve(n);  // the disks point into `trajectories`, which never reallocates
    int failedAt = -1;
    for (std::size_t pos = 0; pos < n; ++pos) {
      if (stop.shouldStop()) break;
      const int robot = order[pos];
      const auto robotStarted = std::chrono::steady_clock::now();
      RobotPlacement placement = place(attempt, order, pos, placed);
      const double seconds = secondsSince(robotStarted);
      if (!placement.trajectory) {
        if (stop.shouldStop()) break;
        failedAt = static_cast<int>(pos);
        lastFailure = std::move(placement.failure);
        if (placement.report) context.emit(events::RobotPlanned{robot, seconds, 0.0, false});
        break;
      }
      Trajectory& trajectory = trajectories[static_cast<std::size_t>(robot)];
      trajectory = std::move(*placement.trajectory);
      placed.push_back({&trajectory, problem.robots[static_cast<std::size_t>(robot)].radius()});
      if (placement.report) context.emit(events::RobotPlanned{robot, seconds, trajectory.pathLength(), true});
    }
    out.stats["restarts"] = attempt;
    if (stop.shouldStop()) {
      out.status = statusFor(stop.reason());
      out.reason = fmt::format("stopped after {} priority restarts; last failure: {}", attempt, lastFailure);
      return out;
    }
    if (failedAt < 0) {
      out.status = PlanStatus::Solved;
      out.trajectories = std::move(trajectories);
      return out;
    }
    // Give the robot that could not be placed the highest priority and start over.
    const int failedRobot = order[static_cast<std::size_t>(failedAt)];
    order.erase(order.begin() + failedAt);
    order.insert(order.begin(), failedRobot);
    context.emit(
        events::Message{fmt::format("{}; restarting with robot {} first", lastFailure, failedRobot)});
    spdlog::debug("{}: {}; restart {}", name, lastFailure, attempt + 1);
  }
  out.status = PlanStatus::Failed;
  out.reason = fmt::format("gave up after {} priority restarts; last failure: {}", maxRestarts, lastFailure);
  return out;
}

}  // namespace cipher

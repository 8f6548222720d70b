#include "cipher/planners/guided_planning.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <thread>

#include "cipher/guided/region_sampler.hpp"
#include "cipher/motion/time_parameterization.hpp"
#include "cipher/planning/seeds.hpp"

namespace cipher {

namespace {
using Clock = std::chrono::steady_clock;
/// RRT-Connect iterations of the attempt to keep off the other robots' starts and goals.
constexpr std::size_t kEndpointIterations = 1000;
}  // namespace

PathPlanningOptions GuidedPlanning::pathOptions(int robot) const {
  return settings_.pathOptions(&regions_.guides[static_cast<std::size_t>(robot)]);
}

// The other robots' starts and goals as static disks, except those touching the robot's own
// start or goal: a path that keeps off them leaves conflicts that waiting can resolve.
std::vector<omplx::DiskSet::StaticDisk> GuidedPlanning::endpointDisks(int robot) const {
  const Robot& self = problem_.robots[static_cast<std::size_t>(robot)];
  std::vector<omplx::DiskSet::StaticDisk> disks;
  for (std::size_t j = 0; j < problem_.robots.size(); ++j) {
    if (static_cast<int>(j) == robot) continue;
    const Robot& other = problem_.robots[j];
    for (const Eigen::Vector2d& c : {other.startPosition(), other.goalPosition()}) {
      if (!touchesEndpoints(self, c, other.radius(), settings_.clearance))
        disks.push_back({c, other.radius()});
    }
  }
  return disks;
}

bool GuidedPlanning::planAll(ConflictResolver& resolver, int threads) {
  std::vector<int> robots(problem_.robots.size());
  for (std::size_t i = 0; i < robots.size(); ++i) robots[i] = static_cast<int>(i);
  return plan(resolver, robots, threads);
}

bool GuidedPlanning::plan(ConflictResolver& resolver, const std::vector<int>& robots, int threads) {
  const std::size_t n = robots.size();
  std::vector<char> planned(n, 0);  // 0: not attempted (after a failure), 1: planned, 2: failed
  std::vector<double> seconds(n, 0.0);
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  const auto work = [&]() {
    for (std::size_t i = next++; i < n && !failed; i = next++) {
      const auto robotStarted = Clock::now();
      planned[i] = planAlone(robots[i], resolver) ? 1 : 2;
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
    const auto robot = static_cast<std::size_t>(robots[i]);
    context_.emit(events::RobotPlanned{robots[i], seconds[i],
                                       ok ? resolver.trajectories()[robot].pathLength() : 0.0, ok});
    if (!ok) return false;
  }
  return !failed;
}

// Phase 3: the robot alone, with the control planner if asked (falling back to primitives).
bool GuidedPlanning::planAlone(int robot, ConflictResolver& resolver) {
  const Robot& r = problem_.robots[static_cast<std::size_t>(robot)];
  if (control_ && kino::canPlan(*r.type)) {
    if (planAloneWithControls(robot, resolver)) {
      ++controlPlanned_;
      return true;
    }
    if (context_.stop.shouldStop()) return false;
    ++controlFallbacks_;
  }
  return planAloneWithPrimitives(robot, resolver);
}

// The robot alone with planControl, its state sampler biased toward the region path; the
// geometric path kept for phases 4-5 is the trajectory's positions reduced by string pulling.
bool GuidedPlanning::planAloneWithControls(int robot, ConflictResolver& resolver) {
  const Robot& r = problem_.robots[static_cast<std::size_t>(robot)];
  kino::ControlPlanningOptions options;
  options.dt = settings_.motion.dt;
  options.clearance = settings_.clearance;
  options.planner = *control_;
  // The request's goal tolerance (runPlanner sets goal_tolerance). The closing manoeuvre
  // turns exactly onto the goal heading; the yaw tolerance only absorbs rounding (as
  // kino-decoupled-rrt).
  options.goalTolerance = settings_.motion.goalTolerance;
  if (settings_.motion.goalYaw && r.type->yawIndex >= 0) options.yawTolerance = 1e-6;
  options.seed = deriveSeed(context_.seed, {seeds::kGuided, static_cast<std::uint64_t>(robot)});
  guideControlPlanner(options, regions_.guides[static_cast<std::size_t>(robot)]);
  kino::ControlPlanningResult result = kino::planControl(problem_.workspace, r, {}, options,
                                                         context_.stop.withBudget(settings_.robotTimeLimit));
  if (!result.solved) {
    if (!context_.stop.shouldStop()) {
      spdlog::info(
          "kino-cipher: control planner {} found no trajectory for robot {} in {:.2f} s ({}); "
          "falling back to motion primitives",
          kino::toString(*control_), robot, result.seconds, result.message);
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
  auto path = reducePolyline(problem_.workspace, r.radius(), settings_.clearance, positions);
  if (!path) {
    spdlog::debug(
        "kino-cipher: robot {}: its control trajectory's polyline is not clear; planning its path "
        "with guided RRT-Connect",
        robot);
    path = planDiskPath(problem_.workspace, r.radius(), r.startPosition(), r.goalPosition(), {},
                        pathOptions(robot),
                        deriveSeed(context_.seed, {seeds::kGuided, static_cast<std::uint64_t>(robot)}),
                        context_.stop.withBudget(settings_.robotTimeLimit));
    if (!path) return false;
  }
  spdlog::debug("kino-cipher: robot {} planned by {} in {:.3f} s: {} states, path of {} vertices", robot,
                kino::toString(*control_), result.seconds, trajectory.states.size(), path->size());
  resolver.setPlan(robot, std::move(*path), std::move(trajectory));
  return true;
}

// The robot alone, along its guided path at top speed where the region schedule allows.
bool GuidedPlanning::planAloneWithPrimitives(int robot, ConflictResolver& resolver) {
  const Robot& r = problem_.robots[static_cast<std::size_t>(robot)];
  const std::uint64_t seed = deriveSeed(context_.seed, {seeds::kGuided, static_cast<std::uint64_t>(robot)});
  std::optional<std::vector<Eigen::Vector2d>> path;
  if (avoidEndpoints_) {
    // A short attempt (a count of iterations, so that the plan does not depend on the load):
    // when the others' endpoints block every passage it fails, and the path ignores them.
    PathPlanningOptions options = pathOptions(robot);
    options.maxIterations = kEndpointIterations;
    path =
        planDiskPath(problem_.workspace, r.radius(), r.startPosition(), r.goalPosition(),
                     endpointDisks(robot), options, seed, context_.stop.withBudget(settings_.robotTimeLimit));
  }
  if (!path) {
    path = planDiskPath(problem_.workspace, r.radius(), r.startPosition(), r.goalPosition(), {},
                        pathOptions(robot), seed, context_.stop.withBudget(settings_.robotTimeLimit));
  }
  if (!path) return false;
  const PathFollowing following = settings_.motionOf(r).follow(*path);
  VelocityTuningOptions timing;
  timing.notBefore = regionSchedule(robot, following.samples);
  auto t = settings_.motionOf(r).timeAlong(following, {}, timing, context_.stop);
  if (!t) return false;
  resolver.setPlan(robot, std::move(*path), std::move(*t));
  return true;
}

// The region schedule along a path: the robot does not advance into the k-th cell of its
// region path before the MAPF step at which the schedule enters that cell, one MAPF step being
// `regionStep` times the time to cross a cell at top speed. Samples are matched to
// the region path in order (a sample outside it keeps the cell before); empty when off or
// when the robot has no region path.
std::vector<std::size_t> GuidedPlanning::regionSchedule(int robot,
                                                        const std::vector<Eigen::Vector2d>& samples) const {
  if (!(regionStep_ > 0.0) || !regions_.mapf.solved) return {};
  const auto& route = regions_.mapf.paths[static_cast<std::size_t>(robot)];
  if (route.empty()) return {};
  const Robot& r = problem_.robots[static_cast<std::size_t>(robot)];
  const double stepSeconds = regionStep_ * dec_.cellSize() / r.type->maxSpeed;
  std::vector<std::pair<int, std::size_t>> entries;  // (cell, first dt step allowed in it)
  for (std::size_t k = 0; k < route.size(); ++k) {
    if (entries.empty() || entries.back().first != route[k]) {
      entries.emplace_back(route[k],
                           static_cast<std::size_t>(std::ceil(k * stepSeconds / settings_.motion.dt - 1e-9)));
    }
  }
  std::vector<std::size_t> notBefore(samples.size(), 0);
  std::size_t at = 0;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const int cell = dec_.cellAt(samples[i]);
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

}  // namespace cipher

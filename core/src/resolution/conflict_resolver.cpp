#include "cipher/resolution/conflict_resolver.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

#include "cipher/geometry/geometry.hpp"
#include "cipher/guided/guided_path.hpp"
#include "cipher/kinodynamic/steering.hpp"
#include "cipher/motion/time_parameterization.hpp"
#include "cipher/planning/seeds.hpp"
#include "resolver_state.hpp"

namespace cipher {

namespace {
constexpr double kPi = 3.14159265358979323846;

/// RRT-Connect iterations of a wide re-timing's re-route (a count: the same on every machine).
constexpr std::size_t kRerouteIterations = 1000;
/// RRT-Connect iterations of a pairwise repair's re-route around the robots resting on the way.
constexpr std::size_t kRepairRerouteIterations = 5000;

}  // namespace

using detail::u64;

double robotDensity(const Problem& problem) {
  const Workspace& ws = problem.workspace;
  const Eigen::Vector2d extent = ws.max - ws.min;
  const double area = extent.x() * extent.y();
  double blocked = 0.0;
  for (const Box& box : ws.obstacles) {
    const Eigen::Vector2d lo = (box.center - 0.5 * box.size).cwiseMax(ws.min);
    const Eigen::Vector2d hi = (box.center + 0.5 * box.size).cwiseMin(ws.max);
    blocked += std::max(0.0, hi.x() - lo.x()) * std::max(0.0, hi.y() - lo.y());
  }
  double robots = 0.0;
  for (const Robot& r : problem.robots) robots += kPi * r.radius() * r.radius();
  return robots / std::max(area - blocked, 0.01 * area);
}

bool isCrowd(const Problem& problem, std::size_t pairs, const ResolutionSettings& settings) {
  return pairs > problem.robots.size() && (pairs >= static_cast<std::size_t>(settings.crowdPairs) ||
                                           robotDensity(problem) >= settings.crowdDensity);
}

ConflictResolver::State::State(const Problem& problemIn, const PlanningContext& contextIn,
                               const PrioritizedSettings& settingsIn, const RegionPlan& regionsIn,
                               Decomposition& decomposition, ResolutionSettings resolution)
    : problem(problemIn),
      context(contextIn),
      settings(settingsIn),
      regions(regionsIn),
      dec(decomposition),
      escalation(resolution),
      phaseStop(contextIn.stop) {}

PathPlanningOptions ConflictResolver::State::pathOptions(int robot) const {
  return settings.pathOptions(&regions.guides[static_cast<std::size_t>(robot)]);
}

// Every change of a trajectory goes through here, so that its position track stays current.
void ConflictResolver::State::setTrajectory(int robot, Trajectory t) {
  trajectories[static_cast<std::size_t>(robot)] = std::move(t);
  tracks[static_cast<std::size_t>(robot)] = PositionTrack(trajectories[static_cast<std::size_t>(robot)]);
}

std::vector<MovingDisk> ConflictResolver::State::othersThan(int robot) const {
  std::vector<MovingDisk> others;
  for (std::size_t j = 0; j < trajectories.size(); ++j) {
    if (static_cast<int>(j) != robot) others.push_back(movingDisk(j));
  }
  return others;
}

ConflictQuery ConflictResolver::State::query() const {
  ConflictQuery q;
  q.dt = settings.motion.dt;
  return q;
}

// The conflicts after robots a and b (only they) changed: the other pairs' conflicts stay as
// they were, theirs are found again. The same list, in the same order, as findConflicts.
std::vector<Conflict> ConflictResolver::State::updatedConflicts(std::vector<Conflict> conflicts, int a,
                                                                int b) const {
  const auto involved = [a, b](const Conflict& c) {
    return c.robotA == a || c.robotB == a || c.robotA == b || c.robotB == b;
  };
  conflicts.erase(std::remove_if(conflicts.begin(), conflicts.end(), involved), conflicts.end());
  const auto pointers = trajectoryPointers(trajectories);
  for (const Conflict& c : conflictsWith(a, pointers, radii, query())) conflicts.push_back(c);
  for (const Conflict& c : conflictsWith(b, pointers, radii, query())) {
    if (c.robotA != a && c.robotB != a) conflicts.push_back(c);
  }
  std::sort(conflicts.begin(), conflicts.end(), [](const Conflict& x, const Conflict& y) {
    if (x.time != y.time) return x.time < y.time;
    if (x.robotA != y.robotA) return x.robotA < y.robotA;
    return x.robotB < y.robotB;
  });
  return conflicts;
}

bool ConflictResolver::State::conflictFree(int robot) const {
  return conflictsWith(robot, trajectoryPointers(trajectories), radii, query()).empty();
}

// Goals of the other robots as static disks, except those touching the robot's start or goal.
std::vector<omplx::DiskSet::StaticDisk> ConflictResolver::State::restingDisks(int robot) const {
  const Robot& r = problem.robots[static_cast<std::size_t>(robot)];
  std::vector<omplx::DiskSet::StaticDisk> resting;
  for (std::size_t j = 0; j < problem.robots.size(); ++j) {
    if (static_cast<int>(j) == robot) continue;
    const Eigen::Vector2d g = problem.robots[j].goalPosition();
    if (!touchesEndpoints(r, g, radii[j], settings.clearance)) resting.push_back({g, radii[j]});
  }
  return resting;
}

// Phase 5, wide re-timing: the robots in `conflicts` are re-timed along their paths one after
// another (in the order of their earliest conflict) against the robots in no conflict and those
// re-timed before them, as prioritized planning would, but keeping every path. A robot that
// finds no schedule keeps its trajectory (the pairwise repairs take it up). Returns how many
// robots were re-timed.
int ConflictResolver::State::sweep(const std::vector<Conflict>& conflicts, std::vector<int>& failed,
                                   int sweepRound) {
  const std::size_t n = trajectories.size();
  std::vector<char> pending(n, 0);
  std::vector<int> order;
  // The robots that found no schedule in the sweep before go first this time.
  for (const int robot : failed) {
    const bool involved = std::any_of(conflicts.begin(), conflicts.end(), [robot](const Conflict& c) {
      return c.robotA == robot || c.robotB == robot;
    });
    if (!involved || pending[static_cast<std::size_t>(robot)] != 0 ||
        kept[static_cast<std::size_t>(robot)] != 0 || fixedRobots[static_cast<std::size_t>(robot)] != 0)
      continue;
    pending[static_cast<std::size_t>(robot)] = 1;
    order.push_back(robot);
  }
  failed.clear();
  for (const Conflict& c : conflicts) {
    for (const int robot : {c.robotA, c.robotB}) {
      if (pending[static_cast<std::size_t>(robot)] != 0 || kept[static_cast<std::size_t>(robot)] != 0 ||
          fixedRobots[static_cast<std::size_t>(robot)] != 0)
        continue;
      pending[static_cast<std::size_t>(robot)] = 1;
      order.push_back(robot);
    }
  }
  std::vector<MovingDisk> settled;
  settled.reserve(n);
  for (std::size_t j = 0; j < n; ++j) {
    if (pending[j] == 0) settled.push_back(movingDisk(j));
  }
  VelocityTuningOptions tuning;
  tuning.dt = settings.motion.dt;
  tuning.clearance = settings.clearance;
  tuning.horizonFactor = settings.horizonFactor;
  int retimed = 0;
  for (const int robot : order) {
    if (phaseStop.shouldStop()) break;
    const Robot& r = problem.robots[static_cast<std::size_t>(robot)];
    auto t =
        settings.motionOf(r).alongPath(paths[static_cast<std::size_t>(robot)], settled, tuning, phaseStop);
    if (!t && !phaseStop.shouldStop()) {
      // Re-routed around the goals of the robots settled so far (they rest there at the end) and
      // the starts of those still to come (they may wait there), then re-timed.
      std::vector<omplx::DiskSet::StaticDisk> disks;
      for (std::size_t j = 0; j < n; ++j) {
        if (static_cast<int>(j) == robot) continue;
        const Robot& other = problem.robots[j];
        const Eigen::Vector2d c = pending[j] == 0 ? other.goalPosition() : other.startPosition();
        if (!touchesEndpoints(r, c, other.radius(), settings.clearance)) disks.push_back({c, other.radius()});
      }
      PathPlanningOptions options = pathOptions(robot);
      options.maxIterations = kRerouteIterations;
      auto path =
          planDiskPath(problem.workspace, r.radius(), r.startPosition(), r.goalPosition(), disks, options,
                       deriveSeed(context.seed, {seeds::kResolution, 0, u64(sweepRound), u64(robot)}),
                       phaseStop.withBudget(settings.robotTimeLimit));
      if (path) {
        t = settings.motionOf(r).alongPath(*path, settled, tuning, phaseStop);
        if (t) paths[static_cast<std::size_t>(robot)] = std::move(*path);
      }
    }
    if (!t) {
      failed.push_back(robot);
      continue;
    }
    setTrajectory(robot, std::move(*t));
    settled.push_back(movingDisk(static_cast<std::size_t>(robot)));
    pending[static_cast<std::size_t>(robot)] = 0;
    ++retimed;
  }
  return retimed;
}

// Phase 5 repair of one robot: re-time along its path against everyone else; failing that,
// re-route around the robots that rest on its way and re-time.
bool ConflictResolver::State::repair(int robot, int round) {
  if (fixedRobots[static_cast<std::size_t>(robot)] != 0) return false;
  const Robot& r = problem.robots[static_cast<std::size_t>(robot)];
  VelocityTuningOptions tuning;
  tuning.dt = settings.motion.dt;
  tuning.clearance = settings.clearance;
  // A repair should fail fast so that the next strategy gets its turn: one path length of
  // waiting at most, and a greedy search.
  tuning.horizonFactor = 1;
  tuning.heuristicWeight = 2.0;
  const auto others = othersThan(robot);
  Trajectory previous = trajectories[static_cast<std::size_t>(robot)];
  auto retimed =
      settings.motionOf(r).alongPath(paths[static_cast<std::size_t>(robot)], others, tuning, phaseStop);
  if (retimed) {
    setTrajectory(robot, std::move(*retimed));
    if (conflictFree(robot)) return true;
    setTrajectory(robot, previous);
  }
  if (phaseStop.shouldStop()) return false;
  const auto resting = restingDisks(robot);
  // Robots resting on the only way make this fail often: a budget of iterations, not seconds.
  PathPlanningOptions options = pathOptions(robot);
  options.maxIterations = kRepairRerouteIterations;
  auto path = planDiskPath(problem.workspace, r.radius(), r.startPosition(), r.goalPosition(), resting,
                           options, deriveSeed(context.seed, {seeds::kResolution, u64(round), 0, u64(robot)}),
                           phaseStop.withBudget(settings.robotTimeLimit));
  if (!path) return false;
  auto rerouted = settings.motionOf(r).alongPath(*path, others, tuning, phaseStop);
  if (!rerouted) return false;
  setTrajectory(robot, std::move(*rerouted));
  if (conflictFree(robot)) {
    paths[static_cast<std::size_t>(robot)] = std::move(*path);
    return true;
  }
  setTrajectory(robot, std::move(previous));
  return false;
}

ConflictResolver::ConflictResolver(const Problem& problem, const PlanningContext& context,
                                   const PrioritizedSettings& settings, const RegionPlan& regions,
                                   Decomposition& decomposition, ResolutionSettings resolution)
    : state_(std::make_unique<State>(problem, context, settings, regions, decomposition, resolution)) {
  const std::size_t n = problem.robots.size();
  state_->paths.resize(n);
  state_->trajectories.resize(n);
  state_->tracks.resize(n);
  state_->kept.assign(n, 0);
  state_->fixedRobots.assign(n, 0);
  for (const Robot& r : problem.robots) state_->radii.push_back(r.radius());
}

ConflictResolver::~ConflictResolver() = default;

void ConflictResolver::setPlan(int robot, std::vector<Eigen::Vector2d> path, Trajectory trajectory) {
  state_->paths[static_cast<std::size_t>(robot)] = std::move(path);
  state_->setTrajectory(robot, std::move(trajectory));
}

void ConflictResolver::setFixed(int robot, bool fixed) {
  state_->fixedRobots[static_cast<std::size_t>(robot)] = fixed ? 1 : 0;
}

const std::vector<Trajectory>& ConflictResolver::trajectories() const {
  return state_->trajectories;
}

const std::vector<std::vector<Eigen::Vector2d>>& ConflictResolver::paths() const {
  return state_->paths;
}

std::vector<Trajectory> ConflictResolver::takeTrajectories() {
  return std::move(state_->trajectories);
}

std::vector<Conflict> ConflictResolver::findAll() const {
  return findConflicts(trajectoryPointers(state_->trajectories), state_->radii, state_->query());
}

std::vector<Conflict> ConflictResolver::resolve(std::vector<Conflict> conflicts,
                                                const StopCondition& phaseStop) {
  state_->phaseStop = phaseStop;
  // In a crowd (more conflicting pairs than robots, and the robots covering `crowdDensity` of the
  // free area or at least `crowdPairs` pairs) pairwise repairs are slow and often fail: wide
  // re-timing goes first and the pairwise repairs take what it leaves. Elsewhere the pairwise
  // repairs go first and wide re-timing takes what they leave.
  const bool crowded = isCrowd(state_->problem, conflicts.size(), state_->escalation);
  if (crowded) conflicts = sweeps(std::move(conflicts), phaseStop);
  conflicts = pairwise(std::move(conflicts), phaseStop);
  if (!crowded && !conflicts.empty() && !phaseStop.shouldStop())
    conflicts = sweeps(std::move(conflicts), phaseStop);
  stats_.refinements = state_->refinements;
  stats_.expansions = state_->expansions;
  stats_.escalations = state_->escalated;
  stats_.continued = state_->continued;
  stats_.keptSteps = state_->keptSteps;
  return conflicts;
}

std::vector<Conflict> ConflictResolver::pairwise(std::vector<Conflict> conflicts,
                                                 const StopCondition& phaseStop) {
  const PlanningContext& context = state_->context;
  // Conflicts in time order; a pair that neither re-timing nor escalation can repair is left
  // for the fallback and the next one is tried, so that the fallback has as few robots to
  // re-plan as possible.
  std::vector<std::pair<int, int>> givenUp;
  const auto open = [&givenUp](const Conflict& c) {
    return std::find(givenUp.begin(), givenUp.end(), std::make_pair(c.robotA, c.robotB)) == givenUp.end();
  };
  for (auto next = std::find_if(conflicts.begin(), conflicts.end(), open);
       next != conflicts.end() && stats_.repairs < state_->escalation.maxRepairs && !phaseStop.shouldStop();
       next = std::find_if(conflicts.begin(), conflicts.end(), open)) {
    const Conflict c = *next;
    ++stats_.repairs;
    const int round = stats_.repairs;
    const bool fixed = state_->repair(c.robotB, round) ||
                       (!phaseStop.shouldStop() && state_->repair(c.robotA, round)) ||
                       (!phaseStop.shouldStop() && state_->escalate(c, round));
    if (!fixed) {
      context.emit(events::Message{fmt::format("conflict of robots {} and {} at t={:.1f} s not repaired",
                                               c.robotA, c.robotB, c.time)});
      givenUp.emplace_back(c.robotA, c.robotB);
      continue;
    }
    conflicts = state_->updatedConflicts(std::move(conflicts), c.robotA, c.robotB);
  }
  return conflicts;
}

std::vector<Conflict> ConflictResolver::sweeps(std::vector<Conflict> conflicts,
                                               const StopCondition& phaseStop) {
  std::vector<int> failed;
  for (int round = 0;
       round < state_->escalation.retimeSweeps && !conflicts.empty() && !phaseStop.shouldStop(); ++round) {
    const int retimed = state_->sweep(conflicts, failed, round);
    ++stats_.sweeps;
    stats_.swept += retimed;
    const std::size_t before = conflicts.size();
    conflicts = findAll();
    state_->context.emit(events::Message{
        fmt::format("wide re-timing round {}: {} robot(s) re-timed, {} without a schedule; {} conflicting "
                    "pair(s) before, {} after",
                    round + 1, retimed, failed.size(), before, conflicts.size())});
    if (retimed == 0) break;
  }
  return conflicts;
}

std::vector<Conflict> ConflictResolver::retimeAround(const std::vector<int>& kept,
                                                     std::vector<Conflict> conflicts,
                                                     const StopCondition& stop) {
  state_->phaseStop = stop;
  for (const int robot : kept) state_->kept[static_cast<std::size_t>(robot)] = 1;
  conflicts = sweeps(std::move(conflicts), stop);
  std::fill(state_->kept.begin(), state_->kept.end(), 0);
  return conflicts;
}

const ResolutionStats& ConflictResolver::stats() const {
  return stats_;
}

}  // namespace cipher

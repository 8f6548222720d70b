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

namespace cipher {

namespace {
constexpr double kPi = 3.14159265358979323846;

/// RRT-Connect iterations of a wide re-timing's re-route (a count: the same on every machine).
constexpr std::size_t kRerouteIterations = 1000;
/// RRT-Connect iterations of a pairwise repair's re-route around the robots resting on the way.
constexpr std::size_t kRepairRerouteIterations = 5000;

std::uint64_t u64(int v) {
  return static_cast<std::uint64_t>(v);
}
}  // namespace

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

struct ConflictResolver::State {
  const Problem& problem;
  const PlanningContext& context;
  const PrioritizedSettings& settings;
  const RegionPlan& regions;
  Decomposition& dec;
  ResolutionSettings escalation;
  StopCondition phaseStop;  ///< the whole of phase 5 (its share of the time limit)
  std::vector<std::vector<Eigen::Vector2d>> paths;
  std::vector<Trajectory> trajectories;
  std::vector<PositionTrack> tracks;  ///< parallel to trajectories, kept current by setTrajectory
  std::vector<double> radii;
  std::vector<char> kept;  ///< robots wide re-timing keeps as they are (retimeAround)
  int refinements = 0;
  int expansions = 0;
  int escalated = 0;
  int continued = 0;
  long keptSteps = 0;

  PathPlanningOptions pathOptions(int robot) const {
    return settings.pathOptions(&regions.guides[static_cast<std::size_t>(robot)]);
  }

  // Every change of a trajectory goes through here, so that its position track stays current.
  void setTrajectory(int robot, Trajectory t) {
    trajectories[static_cast<std::size_t>(robot)] = std::move(t);
    tracks[static_cast<std::size_t>(robot)] = PositionTrack(trajectories[static_cast<std::size_t>(robot)]);
  }

  MovingDisk movingDisk(std::size_t j) const { return {&trajectories[j], radii[j], &tracks[j]}; }

  std::vector<MovingDisk> othersThan(int robot) const {
    std::vector<MovingDisk> others;
    for (std::size_t j = 0; j < trajectories.size(); ++j) {
      if (static_cast<int>(j) != robot) others.push_back(movingDisk(j));
    }
    return others;
  }

  ConflictQuery query() const {
    ConflictQuery q;
    q.dt = settings.motion.dt;
    return q;
  }

  // The conflicts after robots a and b (only they) changed: the other pairs' conflicts stay as
  // they were, theirs are found again. The same list, in the same order, as findConflicts.
  std::vector<Conflict> updatedConflicts(std::vector<Conflict> conflicts, int a, int b) const {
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

  bool conflictFree(int robot) const {
    return conflictsWith(robot, trajectoryPointers(trajectories), radii, query()).empty();
  }

  // Goals of the other robots as static disks, except those touching the robot's start or goal.
  std::vector<omplx::DiskSet::StaticDisk> restingDisks(int robot) const {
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
  int sweep(const std::vector<Conflict>& conflicts, std::vector<int>& failed, int sweepRound) {
    const std::size_t n = trajectories.size();
    std::vector<char> pending(n, 0);
    std::vector<int> order;
    // The robots that found no schedule in the sweep before go first this time.
    for (const int robot : failed) {
      const bool involved = std::any_of(conflicts.begin(), conflicts.end(), [robot](const Conflict& c) {
        return c.robotA == robot || c.robotB == robot;
      });
      if (!involved || pending[static_cast<std::size_t>(robot)] != 0 ||
          kept[static_cast<std::size_t>(robot)] != 0)
        continue;
      pending[static_cast<std::size_t>(robot)] = 1;
      order.push_back(robot);
    }
    failed.clear();
    for (const Conflict& c : conflicts) {
      for (const int robot : {c.robotA, c.robotB}) {
        if (pending[static_cast<std::size_t>(robot)] != 0 || kept[static_cast<std::size_t>(robot)] != 0)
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
          if (!touchesEndpoints(r, c, other.radius(), settings.clearance))
            disks.push_back({c, other.radius()});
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
  bool repair(int robot, int round) {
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
    auto path =
        planDiskPath(problem.workspace, r.radius(), r.startPosition(), r.goalPosition(), resting, options,
                     deriveSeed(context.seed, {seeds::kResolution, u64(round), 0, u64(robot)}),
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

  // --- Phase 5 escalation: refinement, local MAPF, expansion by rings -----------------------
  //
  // Time mapping: one local MAPF step lasts tau = (side of the smallest unblocked leaf of the
  // area) / (largest top speed of the robots being repaired), the time a robot needs to cross
  // one of the finest cells, so that one MAPF move is one leaf. A trajectory's MAPF step k is its
  // position at k * tau (resting at its end for ever); the leaf of step k is the leaf under it.

  double endTime(int robot) const {
    const auto& states = trajectories[static_cast<std::size_t>(robot)].states;
    return states.empty() ? 0.0 : static_cast<double>(states.size() - 1) * settings.motion.dt;
  }

  Eigen::Vector2d positionAt(int robot, double t) const {
    return trajectories[static_cast<std::size_t>(robot)].positionAt(t, settings.motion.dt);
  }

  // Refines the area's leaves below the level limit, emitting one CellRefined per refined cell.
  void refineArea(int conflictCell, int rings) {
    for (const int leaf : dec.area(conflictCell, rings)) {
      if (phaseStop.shouldStop()) return;
      const Cell& cell = dec.cell(leaf);
      if (!cell.isLeaf() || cell.level >= escalation.refineLevels) continue;
      const Eigen::AlignedBox2d bounds = cell.bounds;
      const int level = cell.level;
      const auto children = dec.refine(leaf, escalation.refineFactor);
      if (children.empty()) continue;
      ++refinements;
      context.emit(
          events::CellRefined{leaf, level, bounds.min(), bounds.max(), static_cast<int>(children.size())});
    }
  }

  struct Window {
    int robot = -1;
    int entry = 0;            ///< first MAPF step of the in-area stretch holding the conflict
    int exit = 0;             ///< last one
    bool rests = false;       ///< the stretch reaches the end of the trajectory
    std::vector<int> leaves;  ///< leaf of every step 0..last
  };

  std::vector<int> stepLeaves(int robot, double tau) const {
    const int last = static_cast<int>(std::ceil(endTime(robot) / tau));
    std::vector<int> leaves;
    leaves.reserve(static_cast<std::size_t>(last) + 1);
    for (int k = 0; k <= last; ++k) leaves.push_back(dec.cellAt(positionAt(robot, k * tau)));
    return leaves;
  }

  // Waypoint path through the MAPF cells: from `from` through the centres of the middle cells to
  // `to`, each piece planned by region-guided RRT-Connect; centres that cannot be reached are
  // skipped. Empty when a piece cannot be planned.
  std::optional<std::vector<Eigen::Vector2d>> pathThrough(int robot, const Eigen::Vector2d& from,
                                                          const Eigen::Vector2d& to,
                                                          const std::vector<int>& cells, int round) {
    const Robot& r = problem.robots[static_cast<std::size_t>(robot)];
    std::vector<Eigen::Vector2d> waypoints{from};
    for (std::size_t k = 1; k + 1 < cells.size(); ++k) waypoints.push_back(dec.center(cells[k]));
    waypoints.push_back(to);
    RegionGuide guide;
    guide.bias = regions.guides.empty() ? 0.7 : regions.guides.front().bias;
    for (const int c : cells) guide.cells.push_back(dec.cell(c).bounds);
    PathPlanningOptions options = pathOptions(robot);
    options.guide = &guide;
    options.simplifyTime = std::min(settings.simplifyTime, 0.02);
    const auto resting = restingDisks(robot);
    std::vector<Eigen::Vector2d> out{from};
    std::size_t at = 0;
    int piece = 0;
    while (at + 1 < waypoints.size()) {
      bool advanced = false;
      for (std::size_t next = at + 1; next < waypoints.size() && !advanced; ++next) {
        if (phaseStop.shouldStop()) return std::nullopt;
        auto segment = planDiskPath(
            problem.workspace, r.radius(), out.back(), waypoints[next], resting, options,
            deriveSeed(context.seed, {seeds::kResolution, u64(round), u64(piece) + 1, u64(robot)}),
            phaseStop.withBudget(std::min(0.25, settings.robotTimeLimit)));
        ++piece;
        if (!segment) {
          if (next + 1 == waypoints.size()) return std::nullopt;
          continue;
        }
        for (std::size_t k = 1; k < segment->size(); ++k) out.push_back((*segment)[k]);
        at = next;
        advanced = true;
      }
      if (!advanced) return std::nullopt;
    }
    return out;
  }

  // A re-planned agent: the step up to which its old trajectory is kept, the path it follows
  // from where it is at rest after that step, and the whole path from its start (what later
  // repairs re-time).
  struct Continuation {
    std::size_t fromStep = 0;
    std::vector<Eigen::Vector2d> path;      ///< from the rest position after fromStep to the goal
    std::vector<Eigen::Vector2d> fullPath;  ///< from the start to the goal
  };

  // Appends p to a polyline, dropping repeated points and points inside a straight run (the
  // states of a trajectory along one segment of its path): for a robot with velocity states
  // every vertex is a stop.
  static void appendVertex(std::vector<Eigen::Vector2d>& polyline, const Eigen::Vector2d& p) {
    if (!polyline.empty() && (polyline.back() - p).norm() <= 1e-9) return;
    if (polyline.size() >= 2) {
      const Eigen::Vector2d a = polyline[polyline.size() - 2];
      const Eigen::Vector2d ab = polyline.back() - a;
      const Eigen::Vector2d ap = p - a;
      // The last vertex lies on the segment from the one before to p, within a micrometre.
      const double cross = ap.x() * ab.y() - ap.y() * ab.x();
      if (ab.dot(p - polyline.back()) > 0.0 && std::abs(cross) <= 1e-6 * ap.norm()) {
        polyline.back() = p;
        return;
      }
    }
    polyline.push_back(p);
  }

  // Whether robot r's braking from `state` keeps its bounding disk clear of the boxes and inside
  // the workspace (checked along the chords between steps, with 1 mm for the arcs they cut).
  bool brakingClear(const Robot& r, const Eigen::VectorXd& state) const {
    if (!settings.motion.kinodynamic || atRest(*r.type, state)) return true;
    const kino::PrimitiveTrack brake = settings.motionOf(r).brake(state);
    const double reach = r.radius() + 1e-3;
    const Workspace& ws = problem.workspace;
    for (std::size_t k = 0; k < brake.states.size(); ++k) {
      const Eigen::Vector2d p = brake.states[k].head<2>();
      if ((p.array() - reach < ws.min.array()).any() || (p.array() + reach > ws.max.array()).any())
        return false;
      if (k > 0 && !geometry::sweptDiskClearOfObstacles(brake.states[k - 1].head<2>(), p, reach, ws))
        return false;
    }
    return true;
  }

  // The agent's path through its local MAPF cells (`cells`, entry to exit), continuing from its
  // state at the area entry (a moving robot with velocity states first brakes to rest, on the
  // segment it drives) and joining its old trajectory after the exit.
  std::optional<Continuation> continuation(const Window& w, double tau, const std::vector<int>& cells,
                                           int round) {
    const Robot& r = problem.robots[static_cast<std::size_t>(w.robot)];
    const auto& states = trajectories[static_cast<std::size_t>(w.robot)].states;
    const double exitTime = w.exit * tau;
    Continuation c;
    c.fromStep = std::min(static_cast<std::size_t>(std::floor(w.entry * tau / settings.motion.dt + 1e-9)),
                          states.size() - 1);
    // A robot on a primitive brakes along the segment it drives (clear: the old trajectory drove
    // it); one on a curved trajectory (guided_planner=control) may brake off it, so its braking
    // is checked, and if it is not clear the robot continues from its last rest before instead.
    if (!brakingClear(r, states[c.fromStep])) {
      while (c.fromStep > 0 && !atRest(*r.type, states[c.fromStep])) --c.fromStep;
    }
    for (std::size_t k = 0; k <= c.fromStep; ++k) appendVertex(c.fullPath, states[k].head<2>());
    if (settings.motion.kinodynamic) {  // the braking, step by step (on a primitive: along its segment)
      for (const Eigen::VectorXd& s : settings.motionOf(r).brake(states[c.fromStep]).states) {
        appendVertex(c.fullPath, s.head<2>());
      }
    }
    const Eigen::Vector2d exitPoint = w.rests ? r.goalPosition() : positionAt(w.robot, exitTime);
    auto middle =
        pathThrough(w.robot, settings.motionOf(r).restPosition(states[c.fromStep]), exitPoint, cells, round);
    if (!middle) return std::nullopt;
    for (const auto& p : *middle) appendVertex(c.path, p);
    if (!w.rests) {
      for (std::size_t k = 0; k < states.size(); ++k) {
        if (static_cast<double>(k) * settings.motion.dt > exitTime) appendVertex(c.path, states[k].head<2>());
      }
    }
    appendVertex(c.path, r.goalPosition());
    for (const auto& p : c.path) appendVertex(c.fullPath, p);
    return c;
  }

  // `old` kept up to `plan.fromStep`, then `plan.path` from that state, timed from that step
  // against the `settled` robots; the spliced trajectory, or nothing.
  std::optional<Trajectory> timeContinuation(int robot, const Trajectory& old, const Continuation& plan,
                                             const std::vector<int>& settled,
                                             const VelocityTuningOptions& tuning) const {
    const Robot& r = problem.robots[static_cast<std::size_t>(robot)];
    std::vector<PositionTrack> shifted;
    shifted.reserve(settled.size());
    std::vector<MovingDisk> others;
    for (const int j : settled) {
      shifted.emplace_back(trajectories[static_cast<std::size_t>(j)], plan.fromStep);
      others.push_back(
          {&trajectories[static_cast<std::size_t>(j)], radii[static_cast<std::size_t>(j)], &shifted.back()});
    }
    const auto from = static_cast<std::ptrdiff_t>(plan.fromStep);
    auto tail =
        settings.motionOf(r).alongPath(old.states[plan.fromStep], plan.path, others, tuning, phaseStop);
    if (!tail) return std::nullopt;
    Trajectory spliced;
    spliced.states.assign(old.states.begin(), old.states.begin() + from + 1);
    spliced.states.insert(spliced.states.end(), tail->states.begin() + 1, tail->states.end());
    if (!old.actions.empty()) {
      spliced.actions.assign(old.actions.begin(), old.actions.begin() + from);
      spliced.actions.insert(spliced.actions.end(), tail->actions.begin(), tail->actions.end());
    }
    return spliced;
  }

  // `path` (from the start) timed from the start against the `settled` robots.
  std::optional<Trajectory> timeWhole(int robot, const std::vector<Eigen::Vector2d>& path,
                                      const std::vector<int>& settled,
                                      const VelocityTuningOptions& tuning) const {
    const Robot& r = problem.robots[static_cast<std::size_t>(robot)];
    std::vector<MovingDisk> others;
    for (const int j : settled) others.push_back(movingDisk(static_cast<std::size_t>(j)));
    return settings.motionOf(r).alongPath(path, others, tuning, phaseStop);
  }

  // One attempt in the area of `rings` rings around the conflict. True when accepted.
  bool resolveInArea(const Conflict& c, int conflictCell, int rings, int round) {
    const std::vector<int> area = dec.area(conflictCell, rings);
    std::vector<char> inArea(static_cast<std::size_t>(dec.cellCount()), 0);
    std::vector<int> capacity(static_cast<std::size_t>(dec.cellCount()), 0);
    std::vector<int> allowed;
    double finest = dec.cellSize();
    for (const int leaf : area) {
      inArea[static_cast<std::size_t>(leaf)] = 1;
      if (dec.cell(leaf).blocked) continue;
      allowed.push_back(leaf);
      capacity[static_cast<std::size_t>(leaf)] = 1;
      finest = std::min(finest, dec.cell(leaf).side);
    }
    if (allowed.empty()) return false;
    const auto within = [&inArea](int leaf) {
      return leaf >= 0 && inArea[static_cast<std::size_t>(leaf)] != 0;
    };
    double vmax = 0.0;
    for (const int robot : {c.robotA, c.robotB}) {
      vmax = std::max(vmax, problem.robots[static_cast<std::size_t>(robot)].type->maxSpeed);
    }
    if (!(vmax > 0.0)) return false;
    const double tau = finest / vmax;
    const int conflictStep = static_cast<int>(std::floor(c.time / tau));

    // The robots in conflict whose centre is inside the area at the conflict become agents.
    std::vector<Window> windows;
    for (const int robot : {c.robotA, c.robotB}) {
      Window w;
      w.robot = robot;
      w.leaves = stepLeaves(robot, tau);
      const int last = static_cast<int>(w.leaves.size()) - 1;
      const int k = std::min(conflictStep, last);
      if (!within(w.leaves[static_cast<std::size_t>(k)])) continue;
      w.entry = k;
      while (w.entry > 0 && within(w.leaves[static_cast<std::size_t>(w.entry - 1)])) --w.entry;
      w.exit = k;
      while (w.exit < last && within(w.leaves[static_cast<std::size_t>(w.exit + 1)])) ++w.exit;
      w.rests = w.exit == last;
      windows.push_back(std::move(w));
    }
    if (windows.empty()) return false;

    mapf::Problem local;
    for (const Window& w : windows) {
      mapf::Agent agent;
      agent.start = w.leaves[static_cast<std::size_t>(w.entry)];
      agent.goal = w.leaves[static_cast<std::size_t>(w.exit)];
      agent.startTime = w.entry;
      agent.allowedVertices = allowed;
      if (dec.cell(agent.start).blocked || dec.cell(agent.goal).blocked) return false;
      local.agents.push_back(std::move(agent));
    }
    // Everybody else's occupancy of the area, one fixed path per stretch inside it.
    for (std::size_t j = 0; j < trajectories.size(); ++j) {
      const int robot = static_cast<int>(j);
      if (std::any_of(windows.begin(), windows.end(),
                      [robot](const Window& w) { return w.robot == robot; })) {
        continue;
      }
      if (phaseStop.shouldStop()) return false;
      const std::vector<int> leaves = stepLeaves(robot, tau);
      // A stretch is cut where the robot leaves the area, crosses a blocked leaf or jumps to a
      // leaf that is not adjacent (a diagonal corner): background paths must move along edges.
      const auto usable = [&](int leaf) { return within(leaf) && !dec.cell(leaf).blocked; };
      const auto follows = [&](int from, int to) {
        const auto& next = dec.neighbours(from);
        return from == to || std::binary_search(next.begin(), next.end(), to);
      };
      for (std::size_t k = 0; k < leaves.size();) {
        if (!usable(leaves[k])) {
          ++k;
          continue;
        }
        mapf::FixedPath fixed;
        fixed.startTime = static_cast<int>(k);
        fixed.vertices.push_back(leaves[k++]);
        while (k < leaves.size() && usable(leaves[k]) && follows(fixed.vertices.back(), leaves[k])) {
          fixed.vertices.push_back(leaves[k++]);
        }
        fixed.restsAtEnd = k == leaves.size();
        local.background.push_back(std::move(fixed));
      }
    }
    CapacityGraph graph(dec, capacity);
    mapf::Options options;
    options.seed = deriveSeed(context.seed, {seeds::kLocalMapf, u64(round), u64(rings)});
    options.maxExpansions = escalation.localMapfExpansions;
    const auto solution =
        mapf::solve(graph, local, options, phaseStop.withBudget(0.25 * phaseStop.secondsLeft()));
    if (!solution.solved) return false;

    // Re-plan each agent from its state at the area entry: its trajectory is kept up to there,
    // then it follows a path through its local MAPF cells and its old trajectory after the exit,
    // timed from that step against everybody already settled. Failing that, the same path is
    // timed from the start (the search may then also shift the stretch before the area).
    std::vector<Trajectory> previous;
    std::vector<Continuation> plans;
    for (std::size_t a = 0; a < windows.size(); ++a) {
      const Window& w = windows[a];
      previous.push_back(trajectories[static_cast<std::size_t>(w.robot)]);
      std::vector<int> cells;
      for (const int v : solution.paths[a]) {
        if (cells.empty() || cells.back() != v) cells.push_back(v);
      }
      auto plan = continuation(w, tau, cells, round);
      if (!plan) return false;
      plans.push_back(std::move(*plan));
    }
    VelocityTuningOptions tuning;
    tuning.dt = settings.motion.dt;
    tuning.clearance = settings.clearance;
    tuning.horizonFactor = 2;
    tuning.heuristicWeight = 2.0;
    tuning.maxExpansions = static_cast<std::size_t>(escalation.retimeExpansions);
    const auto restore = [&]() {
      for (std::size_t a = 0; a < windows.size(); ++a) {
        setTrajectory(windows[a].robot, previous[a]);
      }
    };
    // Re-time the agents one after another, each against everybody settled so far (robots not
    // being repaired and the agents already re-timed); both orders are tried, first from the
    // area entry, then from the start. Each re-timing gets a bounded number of search states: a
    // schedule that exists is found fast, a failing search would only burn time.
    std::vector<std::size_t> order(windows.size());
    for (std::size_t a = 0; a < order.size(); ++a) order[a] = a;
    const int orders = windows.size() > 1 ? 2 : 1;
    for (const bool fromEntry : {true, false}) {
      for (int attempt = 0; attempt < orders; ++attempt) {
        if (attempt > 0) std::reverse(order.begin(), order.end());
        bool timedAll = true;
        for (std::size_t o = 0; o < order.size() && timedAll; ++o) {
          const std::size_t a = order[o];
          const int robot = windows[a].robot;
          std::vector<int> settled;
          for (std::size_t j = 0; j < trajectories.size(); ++j) {
            bool pending = false;
            for (std::size_t later = o; later < order.size(); ++later) {
              pending = pending || windows[order[later]].robot == static_cast<int>(j);
            }
            if (!pending) settled.push_back(static_cast<int>(j));
          }
          auto timed = fromEntry ? timeContinuation(robot, previous[a], plans[a], settled, tuning)
                                 : timeWhole(robot, plans[a].fullPath, settled, tuning);
          if (timed) {
            setTrajectory(robot, std::move(*timed));
          } else {
            spdlog::debug("escalation: robot {} found no schedule {} (from step {})", robot,
                          fromEntry ? "from its area entry" : "from its start",
                          fromEntry ? plans[a].fromStep : 0);
            timedAll = false;
          }
        }
        const bool accepted =
            timedAll && std::all_of(windows.begin(), windows.end(),
                                    [this](const Window& w) { return conflictFree(w.robot); });
        if (accepted) {
          if (fromEntry) {
            continued += static_cast<int>(windows.size());
            for (const Continuation& plan : plans) keptSteps += static_cast<long>(plan.fromStep);
          }
          for (std::size_t a = 0; a < windows.size(); ++a) {
            paths[static_cast<std::size_t>(windows[a].robot)] = std::move(plans[a].fullPath);
          }
          return true;
        }
        restore();
        if (phaseStop.shouldStop()) return false;
      }
    }
    return false;
  }

  // Refinement, then expansion ring by ring, until the area covers the workspace.
  bool escalate(const Conflict& c, int round) {
    const int conflictCell = dec.cellAt(c.position);
    if (conflictCell < 0) return false;
    ++escalated;
    // One conflict's escalation gets its share of what is left of phase 5, so that a pair that
    // cannot be repaired leaves time for the others and for the fallback.
    const StopCondition phase = phaseStop;
    phaseStop = phase.withBudget(escalation.escalationShare * phase.secondsLeft());
    const bool repaired = escalateWithin(c, conflictCell, round);
    phaseStop = phase;
    return repaired;
  }

  bool escalateWithin(const Conflict& c, int conflictCell, int round) {
    for (int rings = 0; rings <= escalation.maxRings; ++rings) {
      if (phaseStop.shouldStop()) return false;
      if (rings > 0) ++expansions;
      refineArea(conflictCell, rings);
      context.emit(events::AreaExpanded{
          rings, static_cast<int>(dec.area(conflictCell, rings).size()), {c.robotA, c.robotB}});
      if (resolveInArea(c, conflictCell, rings, round * 131 + rings)) return true;
      if (dec.coversWorkspace(conflictCell, rings)) break;
    }
    return false;
  }
};

ConflictResolver::ConflictResolver(const Problem& problem, const PlanningContext& context,
                                   const PrioritizedSettings& settings, const RegionPlan& regions,
                                   Decomposition& decomposition, ResolutionSettings resolution)
    : state_(std::make_unique<State>(State{problem,
                                           context,
                                           settings,
                                           regions,
                                           decomposition,
                                           resolution,
                                           context.stop,
                                           {},
                                           {},
                                           {},
                                           {},
                                           {},
                                           0,
                                           0,
                                           0,
                                           0,
                                           0})) {
  const std::size_t n = problem.robots.size();
  state_->paths.resize(n);
  state_->trajectories.resize(n);
  state_->tracks.resize(n);
  state_->kept.assign(n, 0);
  for (const Robot& r : problem.robots) state_->radii.push_back(r.radius());
}

ConflictResolver::~ConflictResolver() = default;

void ConflictResolver::setPlan(int robot, std::vector<Eigen::Vector2d> path, Trajectory trajectory) {
  state_->paths[static_cast<std::size_t>(robot)] = std::move(path);
  state_->setTrajectory(robot, std::move(trajectory));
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

#include "cipher/planners/cipher_planner.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>

#include "cipher/baselines/time_parameterization.hpp"
#include "cipher/conflicts/conflicts.hpp"

namespace cipher {

CipherPlanner::CipherPlanner() {
  regions_.declare(params_);
  prioritized_.declare(params_);
  params_.declare("max_repairs", maxRepairs_, 0, 1000000, "conflict repairs before the fallback");
  params_.declare("fallback_share", fallbackShare_, 0.0, 1.0,
                  "share of the remaining time for prioritized planning before coupled RRT");
  params_.declare("refine_levels", refineLevels_, 0, 10, "refinement levels at most below a coarse cell");
  params_.declare("refine_factor", refineFactor_, 2, 8, "children per side when a cell is refined");
  params_.declare("max_rings", maxRings_, 0, 100000, "rings of area expansion at most");
  params_.declare("resolution_share", resolutionShare_, 0.0, 1.0,
                  "share of the time left at phase 5 for refinement and expansion");
  params_.declare("region_step", regionStep_, 0.0, 100.0,
                  "phase 3 follows the region schedule: one MAPF step lasts this many times the time to "
                  "cross a cell at top speed (0 = plan at full speed, ignoring the schedule)");
  params_.declare(
      "local_mapf_expansions", localMapfExpansions_, 1000, 1000000000,
      "single-agent search expansions at most for each local MAPF solve of refinement or expansion");
  params_.declare(
      "retime_expansions", retimeExpansions_, 1000, 1000000000,
      "search states at most for each re-timing of a robot re-planned by refinement or expansion");
}

namespace {

using Clock = std::chrono::steady_clock;

std::uint64_t robotSeed(std::uint64_t seed, int round, int robot) {
  return seed * 6364136223846793005ULL + static_cast<std::uint64_t>(round) * 1442695040888963407ULL +
         static_cast<std::uint64_t>(robot);
}

struct EscalationSettings {
  int refineLevels = 3;
  int refineFactor = 2;
  int maxRings = 1000;
  int retimeExpansions = 300000;     ///< search states per re-timing (a count: same answer on every machine)
  int localMapfExpansions = 100000;  ///< low-level expansions per local MAPF solve (a count as well)
  double regionStep = 1.0;           ///< phase 3 region schedule: MAPF step in cell-crossing times (0 = off)
};

struct Pipeline {
  const Problem& problem;
  const PlanningContext& context;
  const PrioritizedSettings& settings;
  const RegionPlan& regions;
  Decomposition& dec;
  EscalationSettings escalation;
  StopCondition escalationStop;
  std::vector<std::vector<Eigen::Vector2d>> paths;
  std::vector<Trajectory> trajectories;
  std::vector<PositionTrack> tracks;  ///< parallel to trajectories, kept current by setTrajectory
  std::vector<double> radii;
  int refinements = 0;
  int expansions = 0;
  int escalated = 0;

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
    const auto samples = discretizePolyline(*path, maxStep(robot));
    VelocityTuningOptions timing;
    timing.dt = settings.dt;
    timing.notBefore = regionSchedule(robot, samples);
    auto t = tuneVelocity(samples, r.radius(), r.start, r.type->yawIndex, {}, timing, context.stop);
    if (!t) return false;
    setTrajectory(robot, std::move(*t));
    return true;
  }

  // The region schedule along a path: the robot does not advance into the k-th cell of its
  // region path before the MAPF step at which the schedule enters that cell, one MAPF step being
  // `escalation.regionStep` times the time to cross a cell at top speed. Samples are matched to
  // the region path in order (a sample outside it keeps the cell before); empty when off or
  // when the robot has no region path.
  std::vector<std::size_t> regionSchedule(int robot, const std::vector<Eigen::Vector2d>& samples) const {
    if (!(escalation.regionStep > 0.0) || !regions.mapf.solved) return {};
    const auto& route = regions.mapf.paths[static_cast<std::size_t>(robot)];
    if (route.empty()) return {};
    const Robot& r = problem.robots[static_cast<std::size_t>(robot)];
    const double stepSeconds = escalation.regionStep * dec.cellSize() / r.type->maxSpeed;
    std::vector<std::pair<int, std::size_t>> entries;  // (cell, first dt step allowed in it)
    for (std::size_t k = 0; k < route.size(); ++k) {
      if (entries.empty() || entries.back().first != route[k]) {
        entries.emplace_back(route[k],
                             static_cast<std::size_t>(std::ceil(k * stepSeconds / settings.dt - 1e-9)));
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
    q.dt = settings.dt;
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
      const double keep = r.radius() + settings.clearance + radii[j];
      if ((g - r.startPosition()).norm() < keep || (g - r.goalPosition()).norm() < keep) continue;
      resting.push_back({g, radii[j]});
    }
    return resting;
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
      setTrajectory(robot, std::move(*retimed));
      if (conflictFree(robot)) return true;
      setTrajectory(robot, previous);
    }
    if (context.stop.shouldStop()) return false;
    const auto resting = restingDisks(robot);
    auto path = planDiskPath(problem.workspace, r.radius(), r.startPosition(), r.goalPosition(), resting,
                             pathOptions(robot), robotSeed(context.seed, round, robot),
                             context.stop.withBudget(settings.robotTimeLimit));
    if (!path) return false;
    auto rerouted = tuneVelocity(discretizePolyline(*path, maxStep(robot)), r.radius(), r.start,
                                 r.type->yawIndex, others, tuning, context.stop);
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
    return states.empty() ? 0.0 : static_cast<double>(states.size() - 1) * settings.dt;
  }

  Eigen::Vector2d positionAt(int robot, double t) const {
    return trajectories[static_cast<std::size_t>(robot)].positionAt(t, settings.dt);
  }

  // Refines the area's leaves below the level limit, emitting one CellRefined per refined cell.
  void refineArea(int conflictCell, int rings) {
    for (const int leaf : dec.area(conflictCell, rings)) {
      if (context.stop.shouldStop()) return;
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
        if (escalationStop.shouldStop()) return std::nullopt;
        auto segment = planDiskPath(problem.workspace, r.radius(), out.back(), waypoints[next], resting,
                                    options, robotSeed(context.seed, round * 1024 + piece, robot),
                                    escalationStop.withBudget(std::min(0.25, settings.robotTimeLimit)));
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
      if (escalationStop.shouldStop()) return false;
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
    options.seed = robotSeed(context.seed, round, rings);
    options.maxExpansions = escalation.localMapfExpansions;
    const auto solution =
        mapf::solve(graph, local, options, escalationStop.withBudget(0.25 * escalationStop.secondsLeft()));
    if (!solution.solved) return false;

    // Re-plan each agent: its trajectory up to the entry, a path through its local MAPF cells,
    // its trajectory after the exit; then re-time against everybody already settled.
    std::vector<Trajectory> previous;
    std::vector<std::vector<Eigen::Vector2d>> newPaths;
    for (std::size_t a = 0; a < windows.size(); ++a) {
      const Window& w = windows[a];
      previous.push_back(trajectories[static_cast<std::size_t>(w.robot)]);
      std::vector<int> cells;
      for (const int v : solution.paths[a]) {
        if (cells.empty() || cells.back() != v) cells.push_back(v);
      }
      const double entryTime = w.entry * tau;
      const double exitTime = w.exit * tau;
      const auto& states = previous.back().states;
      std::vector<Eigen::Vector2d> polyline;
      const auto append = [&polyline](const Eigen::Vector2d& p) {
        if (polyline.empty() || (polyline.back() - p).norm() > 1e-9) polyline.push_back(p);
      };
      for (std::size_t k = 0; k < states.size() && static_cast<double>(k) * settings.dt < entryTime; ++k) {
        append(states[k].head<2>());
      }
      append(positionAt(w.robot, entryTime));
      const Eigen::Vector2d exitPoint = w.rests
                                            ? problem.robots[static_cast<std::size_t>(w.robot)].goalPosition()
                                            : positionAt(w.robot, exitTime);
      auto middle = pathThrough(w.robot, polyline.back(), exitPoint, cells, round);
      if (!middle) return false;
      for (const auto& p : *middle) append(p);
      if (!w.rests) {
        for (std::size_t k = 0; k < states.size(); ++k) {
          if (static_cast<double>(k) * settings.dt > exitTime) append(states[k].head<2>());
        }
      }
      append(problem.robots[static_cast<std::size_t>(w.robot)].goalPosition());
      newPaths.push_back(std::move(polyline));
    }
    VelocityTuningOptions tuning;
    tuning.dt = settings.dt;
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
    // being repaired and the agents already re-timed); both orders are tried. Each re-timing gets
    // a bounded number of search states: a schedule that exists is found fast, a failing search
    // would only burn time.
    std::vector<std::size_t> order(windows.size());
    for (std::size_t a = 0; a < order.size(); ++a) order[a] = a;
    const int orders = windows.size() > 1 ? 2 : 1;
    for (int attempt = 0; attempt < orders; ++attempt) {
      if (attempt > 0) std::reverse(order.begin(), order.end());
      bool timedAll = true;
      for (std::size_t o = 0; o < order.size() && timedAll; ++o) {
        const std::size_t a = order[o];
        const int robot = windows[a].robot;
        const Robot& r = problem.robots[static_cast<std::size_t>(robot)];
        std::vector<MovingDisk> others;
        for (std::size_t j = 0; j < trajectories.size(); ++j) {
          bool pending = false;
          for (std::size_t later = o; later < order.size(); ++later) {
            pending = pending || windows[order[later]].robot == static_cast<int>(j);
          }
          if (!pending) others.push_back(movingDisk(j));
        }
        auto timed = tuneVelocity(discretizePolyline(newPaths[a], maxStep(robot)), r.radius(), r.start,
                                  r.type->yawIndex, others, tuning, escalationStop);
        if (timed) {
          setTrajectory(robot, std::move(*timed));
        } else {
          timedAll = false;
        }
      }
      const bool accepted = timedAll && std::all_of(windows.begin(), windows.end(), [this](const Window& w) {
                              return conflictFree(w.robot);
                            });
      if (accepted) {
        for (std::size_t a = 0; a < windows.size(); ++a) {
          paths[static_cast<std::size_t>(windows[a].robot)] = std::move(newPaths[a]);
        }
        return true;
      }
      restore();
      if (escalationStop.shouldStop()) return false;
    }
    return false;
  }

  // Refinement, then expansion ring by ring, until the area covers the workspace.
  bool escalate(const Conflict& c, int round) {
    const int conflictCell = dec.cellAt(c.position);
    if (conflictCell < 0) return false;
    ++escalated;
    for (int rings = 0; rings <= escalation.maxRings; ++rings) {
      if (escalationStop.shouldStop()) return false;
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

}  // namespace

PlannerOutput CipherPlanner::solve(const Problem& problem, const PlanningContext& context) {
  const std::size_t n = problem.robots.size();
  PlannerOutput out;
  out.dt = prioritized_.dt;
  RegionPlan regions = planRegions(problem, regions_, context);
  out.stats["mapf_solved"] = regions.mapf.solved ? 1.0 : 0.0;
  out.stats["cells"] = regions.decomposition->leafCount();
  out.stats["fallback"] = 0;

  Pipeline pipe{
      problem, context, prioritized_, regions, *regions.decomposition, {}, context.stop, {}, {}, {}, {}, 0,
      0,       0};
  pipe.escalation.refineLevels = refineLevels_;
  pipe.escalation.refineFactor = refineFactor_;
  pipe.escalation.maxRings = maxRings_;
  pipe.escalation.retimeExpansions = retimeExpansions_;
  pipe.escalation.localMapfExpansions = localMapfExpansions_;
  pipe.escalation.regionStep = regionStep_;
  out.stats["refinements"] = 0;
  out.stats["expansions"] = 0;
  pipe.paths.resize(n);
  pipe.trajectories.resize(n);
  pipe.tracks.resize(n);
  for (const Robot& r : problem.robots) pipe.radii.push_back(r.radius());

  auto started = Clock::now();
  context.emit(events::PhaseStarted{"guided-planning"});
  bool allPlanned = true;
  for (std::size_t i = 0; i < n && allPlanned; ++i) {
    const auto robotStarted = Clock::now();
    allPlanned = pipe.planAlone(static_cast<int>(i));
    context.emit(events::RobotPlanned{static_cast<int>(i), secondsSince(robotStarted),
                                      pipe.trajectories[i].pathLength(), allPlanned});
  }
  context.emit(events::PhaseFinished{"guided-planning", secondsSince(started), allPlanned});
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
    conflicts = findConflicts(trajectoryPointers(pipe.trajectories), pipe.radii, pipe.query());
    out.stats["conflicts"] = static_cast<double>(conflicts.size());
    events::ConflictsFound found;
    found.count = static_cast<int>(conflicts.size());
    for (std::size_t k = 0; k < conflicts.size() && k < 3; ++k) {
      found.first.push_back(
          {conflicts[k].robotA, conflicts[k].robotB, conflicts[k].time, conflicts[k].position});
    }
    context.emit(found);
    pipe.escalationStop = context.stop.withBudget(resolutionShare_ * context.stop.secondsLeft());
    int repairs = 0;
    int round = 1;
    // Conflicts in time order; a pair that neither re-timing nor escalation can repair is left
    // for the fallback and the next one is tried, so that the fallback has as few robots to
    // re-plan as possible.
    std::vector<std::pair<int, int>> givenUp;
    const auto open = [&givenUp](const Conflict& c) {
      return std::find(givenUp.begin(), givenUp.end(), std::make_pair(c.robotA, c.robotB)) == givenUp.end();
    };
    for (auto next = std::find_if(conflicts.begin(), conflicts.end(), open);
         next != conflicts.end() && repairs < maxRepairs_ && !context.stop.shouldStop();
         next = std::find_if(conflicts.begin(), conflicts.end(), open)) {
      const Conflict c = *next;
      ++repairs;
      const bool fixed = pipe.repair(c.robotB, round) ||
                         (!context.stop.shouldStop() && pipe.repair(c.robotA, round)) ||
                         (!context.stop.shouldStop() && pipe.escalate(c, round));
      ++round;
      if (!fixed) {
        context.emit(events::Message{
            fmt::format("conflict of robots {} and {} at t={:.1f} s not repaired; left for the fallback",
                        c.robotA, c.robotB, c.time)});
        givenUp.emplace_back(c.robotA, c.robotB);
        continue;
      }
      conflicts = pipe.updatedConflicts(std::move(conflicts), c.robotA, c.robotB);
    }
    out.stats["unrepaired"] = static_cast<double>(conflicts.size());
    out.stats["repairs"] = repairs;
    out.stats["refinements"] = pipe.refinements;
    out.stats["expansions"] = pipe.expansions;
    out.stats["escalations"] = pipe.escalated;
    resolved = conflicts.empty();
    context.emit(events::PhaseFinished{"conflict-resolution", secondsSince(started), resolved});
  }
  if (resolved) {
    out.status = PlanStatus::Solved;
    out.trajectories = std::move(pipe.trajectories);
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
        keep[i] = &pipe.trajectories[i];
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
  context.emit(events::FallbackEntered{"coupled-rrt", prioritized.reason});
  out.stats["fallback"] = 2;
  CoupledRrtPlanner coupled;
  PlannerOutput composite = coupled.solve(problem, context);
  composite.stats.insert(out.stats.begin(), out.stats.end());
  return composite;
}

}  // namespace cipher

// Phase 5 of CIPHER, escalation: a conflict the pairwise repairs leave is repaired in an area
// around it, first the conflict cell refined, then ring by ring of neighbouring cells (diagonals
// too), each time with a local MAPF of the two robots among everybody else's occupancy.

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

#include "cipher/geometry/geometry.hpp"
#include "cipher/guided/guided_path.hpp"
#include "cipher/kinodynamic/steering.hpp"
#include "cipher/planning/seeds.hpp"
#include "resolver_state.hpp"

namespace cipher {

using detail::u64;

// --- Phase 5 escalation: refinement, local MAPF, expansion by rings -----------------------
//
// Time mapping: one local MAPF step lasts tau = (side of the smallest unblocked leaf of the
// area) / (largest top speed of the robots being repaired), the time a robot needs to cross
// one of the finest cells, so that one MAPF move is one leaf. A trajectory's MAPF step k is its
// position at k * tau (resting at its end for ever); the leaf of step k is the leaf under it.
double ConflictResolver::State::endTime(int robot) const {
  const auto& states = trajectories[static_cast<std::size_t>(robot)].states;
  return states.empty() ? 0.0 : static_cast<double>(states.size() - 1) * settings.motion.dt;
}

Eigen::Vector2d ConflictResolver::State::positionAt(int robot, double t) const {
  return trajectories[static_cast<std::size_t>(robot)].positionAt(t, settings.motion.dt);
}

// Refines the area's leaves below the level limit, emitting one CellRefined per refined cell.
void ConflictResolver::State::refineArea(int conflictCell, int rings) {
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

std::vector<int> ConflictResolver::State::stepLeaves(int robot, double tau) const {
  const int last = static_cast<int>(std::ceil(endTime(robot) / tau));
  std::vector<int> leaves;
  leaves.reserve(static_cast<std::size_t>(last) + 1);
  for (int k = 0; k <= last; ++k) leaves.push_back(dec.cellAt(positionAt(robot, k * tau)));
  return leaves;
}

// Waypoint path through the MAPF cells: from `from` through the centres of the middle cells to
// `to`, each piece planned by region-guided RRT-Connect; centres that cannot be reached are
// skipped. Empty when a piece cannot be planned.
std::optional<std::vector<Eigen::Vector2d>> ConflictResolver::State::pathThrough(
    int robot, const Eigen::Vector2d& from, const Eigen::Vector2d& to, const std::vector<int>& cells,
    int round) {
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
      auto segment =
          planDiskPath(problem.workspace, r.radius(), out.back(), waypoints[next], resting, options,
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

// Whether robot r's braking from `state` keeps its bounding disk clear of the boxes and inside
// the workspace (checked along the chords between steps, with 1 mm for the arcs they cut).
bool ConflictResolver::State::brakingClear(const Robot& r, const Eigen::VectorXd& state) const {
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
std::optional<ConflictResolver::State::Continuation> ConflictResolver::State::continuation(
    const Window& w, double tau, const std::vector<int>& cells, int round) {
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
  for (std::size_t k = 0; k <= c.fromStep; ++k)
    geometry::appendPolylineVertex(c.fullPath, states[k].head<2>());
  if (settings.motion.kinodynamic) {  // the braking, step by step (on a primitive: along its segment)
    for (const Eigen::VectorXd& s : settings.motionOf(r).brake(states[c.fromStep]).states) {
      geometry::appendPolylineVertex(c.fullPath, s.head<2>());
    }
  }
  const Eigen::Vector2d exitPoint = w.rests ? r.goalPosition() : positionAt(w.robot, exitTime);
  auto middle =
      pathThrough(w.robot, settings.motionOf(r).restPosition(states[c.fromStep]), exitPoint, cells, round);
  if (!middle) return std::nullopt;
  for (const auto& p : *middle) geometry::appendPolylineVertex(c.path, p);
  if (!w.rests) {
    for (std::size_t k = 0; k < states.size(); ++k) {
      if (static_cast<double>(k) * settings.motion.dt > exitTime)
        geometry::appendPolylineVertex(c.path, states[k].head<2>());
    }
  }
  geometry::appendPolylineVertex(c.path, r.goalPosition());
  for (const auto& p : c.path) geometry::appendPolylineVertex(c.fullPath, p);
  return c;
}

// `old` kept up to `plan.fromStep`, then `plan.path` from that state, timed from that step
// against the `settled` robots; the spliced trajectory, or nothing.
std::optional<Trajectory> ConflictResolver::State::timeContinuation(
    int robot, const Trajectory& old, const Continuation& plan, const std::vector<int>& settled,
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
  auto tail = settings.motionOf(r).alongPath(old.states[plan.fromStep], plan.path, others, tuning, phaseStop);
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
std::optional<Trajectory> ConflictResolver::State::timeWhole(int robot,
                                                             const std::vector<Eigen::Vector2d>& path,
                                                             const std::vector<int>& settled,
                                                             const VelocityTuningOptions& tuning) const {
  const Robot& r = problem.robots[static_cast<std::size_t>(robot)];
  std::vector<MovingDisk> others;
  for (const int j : settled) others.push_back(movingDisk(static_cast<std::size_t>(j)));
  return settings.motionOf(r).alongPath(path, others, tuning, phaseStop);
}

// The area of `rings` rings around the conflict cell; nothing if it has no free leaf or the
// robots of `c` cannot move.
std::optional<ConflictResolver::State::LocalArea> ConflictResolver::State::localArea(const Conflict& c,
                                                                                     int conflictCell,
                                                                                     int rings) const {
  LocalArea area;
  area.inArea.assign(static_cast<std::size_t>(dec.cellCount()), 0);
  area.capacity.assign(static_cast<std::size_t>(dec.cellCount()), 0);
  double finest = dec.cellSize();
  for (const int leaf : dec.area(conflictCell, rings)) {
    area.inArea[static_cast<std::size_t>(leaf)] = 1;
    if (dec.cell(leaf).blocked) continue;
    area.allowed.push_back(leaf);
    area.capacity[static_cast<std::size_t>(leaf)] = 1;
    finest = std::min(finest, dec.cell(leaf).side);
  }
  if (area.allowed.empty()) return std::nullopt;
  double vmax = 0.0;
  for (const int robot : {c.robotA, c.robotB}) {
    vmax = std::max(vmax, problem.robots[static_cast<std::size_t>(robot)].type->maxSpeed);
  }
  if (!(vmax > 0.0)) return std::nullopt;
  area.tau = finest / vmax;
  return area;
}

// The robots of `c` (not fixed) whose centre is inside the area at the conflict, with the stretch of
// their trajectory inside it: they become the local MAPF's agents.
std::vector<ConflictResolver::State::Window> ConflictResolver::State::agentWindows(
    const Conflict& c, const LocalArea& area) const {
  const int conflictStep = static_cast<int>(std::floor(c.time / area.tau));
  std::vector<Window> windows;
  for (const int robot : {c.robotA, c.robotB}) {
    if (fixedRobots[static_cast<std::size_t>(robot)] != 0) continue;  // background of the local MAPF
    Window w;
    w.robot = robot;
    w.leaves = stepLeaves(robot, area.tau);
    const int last = static_cast<int>(w.leaves.size()) - 1;
    const int k = std::min(conflictStep, last);
    if (!area.within(w.leaves[static_cast<std::size_t>(k)])) continue;
    w.entry = k;
    while (w.entry > 0 && area.within(w.leaves[static_cast<std::size_t>(w.entry - 1)])) --w.entry;
    w.exit = k;
    while (w.exit < last && area.within(w.leaves[static_cast<std::size_t>(w.exit + 1)])) ++w.exit;
    w.rests = w.exit == last;
    windows.push_back(std::move(w));
  }
  return windows;
}

// The local MAPF problem: the agents of `windows` between their entry and exit leaves, and
// everybody else's occupancy of the area as fixed paths, one per stretch inside it. Nothing
// when an agent enters or leaves through a blocked leaf, or the phase is stopped.
std::optional<mapf::Problem> ConflictResolver::State::localProblem(const std::vector<Window>& windows,
                                                                   const LocalArea& area) const {
  mapf::Problem local;
  for (const Window& w : windows) {
    mapf::Agent agent;
    agent.start = w.leaves[static_cast<std::size_t>(w.entry)];
    agent.goal = w.leaves[static_cast<std::size_t>(w.exit)];
    agent.startTime = w.entry;
    agent.allowedVertices = area.allowed;
    if (dec.cell(agent.start).blocked || dec.cell(agent.goal).blocked) return std::nullopt;
    local.agents.push_back(std::move(agent));
  }
  for (std::size_t j = 0; j < trajectories.size(); ++j) {
    const int robot = static_cast<int>(j);
    if (std::any_of(windows.begin(), windows.end(), [robot](const Window& w) { return w.robot == robot; })) {
      continue;
    }
    if (phaseStop.shouldStop()) return std::nullopt;
    const std::vector<int> leaves = stepLeaves(robot, area.tau);
    // A stretch is cut where the robot leaves the area, crosses a blocked leaf or jumps to a
    // leaf that is not adjacent (a diagonal corner): background paths must move along edges.
    const auto usable = [&](int leaf) { return area.within(leaf) && !dec.cell(leaf).blocked; };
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
  return local;
}

// Re-times the agents one after another, each against everybody settled so far (robots not
// being repaired and the agents already re-timed); both orders are tried, first from the
// area entry, then from the start. Each re-timing gets a bounded number of search states: a
// schedule that exists is found fast, a failing search would only burn time. True when every
// agent got a schedule and conflicts with nobody; otherwise their `previous` trajectories are
// restored.
bool ConflictResolver::State::retimeAgents(const std::vector<Window>& windows,
                                           const std::vector<Trajectory>& previous,
                                           std::vector<Continuation>& plans) {
  VelocityTuningOptions tuning;
  tuning.dt = settings.motion.dt;
  tuning.clearance = settings.clearance;
  tuning.horizonFactor = 2;
  tuning.heuristicWeight = 2.0;
  tuning.maxExpansions = static_cast<std::size_t>(escalation.retimeExpansions);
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
      const bool accepted = timedAll && std::all_of(windows.begin(), windows.end(), [this](const Window& w) {
                              return conflictFree(w.robot);
                            });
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
      for (std::size_t a = 0; a < windows.size(); ++a) setTrajectory(windows[a].robot, previous[a]);
      if (phaseStop.shouldStop()) return false;
    }
  }
  return false;
}

// One attempt in the area of `rings` rings around the conflict: the local MAPF of the robots
// in conflict among everybody else's occupancy, then each agent re-planned from its state at
// the area entry (its trajectory kept up to there, a path through its local MAPF cells and
// its old trajectory after the exit) and re-timed. True when accepted.
bool ConflictResolver::State::resolveInArea(const Conflict& c, int conflictCell, int rings, int round) {
  const std::optional<LocalArea> area = localArea(c, conflictCell, rings);
  if (!area) return false;
  const std::vector<Window> windows = agentWindows(c, *area);
  if (windows.empty()) return false;
  const std::optional<mapf::Problem> local = localProblem(windows, *area);
  if (!local) return false;
  CapacityGraph graph(dec, area->capacity);
  mapf::Options options;
  options.seed = deriveSeed(context.seed, {seeds::kLocalMapf, u64(round), u64(rings)});
  options.maxExpansions = escalation.localMapfExpansions;
  const auto solution =
      mapf::solve(graph, *local, options, phaseStop.withBudget(0.25 * phaseStop.secondsLeft()));
  if (!solution.solved) return false;
  std::vector<Trajectory> previous;
  std::vector<Continuation> plans;
  for (std::size_t a = 0; a < windows.size(); ++a) {
    const Window& w = windows[a];
    previous.push_back(trajectories[static_cast<std::size_t>(w.robot)]);
    std::vector<int> cells;
    for (const int v : solution.paths[a]) {
      if (cells.empty() || cells.back() != v) cells.push_back(v);
    }
    auto plan = continuation(w, area->tau, cells, round);
    if (!plan) return false;
    plans.push_back(std::move(*plan));
  }
  return retimeAgents(windows, previous, plans);
}

// Refinement, then expansion ring by ring, until the area covers the workspace.
bool ConflictResolver::State::escalate(const Conflict& c, int round) {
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

bool ConflictResolver::State::escalateWithin(const Conflict& c, int conflictCell, int round) {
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

}  // namespace cipher

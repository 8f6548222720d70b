#include "cipher/regions/region_plan.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>

namespace cipher {

RegionSettings RegionSettings::kinodynamicDefaults() {
  RegionSettings s;
  s.regionSize = 10.0;
  s.minCellFactor = 1.8;
  // A cell of 10 diameters has four times the area of a geometric one (5 diameters): one robot
  // per cell makes dense maps unsolvable at the region level (high_clutter_70x70 with 32 robots:
  // ECBS and its prioritized fallback fail after 20 s); two per cell solve them in milliseconds.
  s.cellCapacity = 2;
  return s;
}

void RegionSettings::declare(ParameterSet& params) {
  params.declare("region_size", regionSize, 1.3, 1000.0, "decomposition cell side, in robot diameters");
  params.declare("blocked_threshold", blockedThreshold, 0.0, 1.0, "obstacle fraction that blocks a cell");
  params.declare("min_cell_factor", minCellFactor, 1.0, 1000.0, "smallest cell side, in robot diameters");
  params.declare("cell_capacity", cellCapacity, 1, 1000, "robots per cell per MAPF step");
  params.declare("mapf_share", mapfShare, 0.01, 1.0, "share of the time limit for MAPF");
  params.declare("mapf_ecbs_nodes", ecbsNodes, 0, 100000000,
                 "ECBS constraint-tree nodes before prioritized MAPF takes over, for up to 32 agents "
                 "(nodes x 32 / agents beyond; 0 = only the time share)");
  params.declare("mapf_suboptimality", mapfSuboptimality, 1.0, 10.0, "ECBS suboptimality bound");
  params.declare("guide_bias", guideBias, 0.0, 1.0, "probability of sampling inside the region path");
}

namespace {

// The leaf holding p, refined while it is blocked and may still be split: a start or goal is
// always in free space, so a fine enough cell around it is free too.
int freeCellAt(Decomposition& dec, const Eigen::Vector2d& p) {
  int cell = dec.cellAt(p);
  while (cell >= 0 && dec.cell(cell).blocked) {
    if (dec.refine(cell).empty()) break;
    cell = dec.cellAt(p);
  }
  return cell;
}

// Capacity per cell: the configured value, raised so that robots sharing a start (or goal) cell
// fit; 0 for blocked cells that hold no start or goal.
std::vector<int> cellCapacities(const Decomposition& dec, const RegionPlan& plan, int configured) {
  std::vector<int> capacity(static_cast<std::size_t>(dec.cellCount()), 0);
  std::vector<int> starts(capacity.size(), 0);
  std::vector<int> goals(capacity.size(), 0);
  for (std::size_t i = 0; i < plan.startCells.size(); ++i) {
    if (plan.startCells[i] >= 0) ++starts[static_cast<std::size_t>(plan.startCells[i])];
    if (plan.goalCells[i] >= 0) ++goals[static_cast<std::size_t>(plan.goalCells[i])];
  }
  for (int leaf : dec.leaves()) {
    const auto v = static_cast<std::size_t>(leaf);
    if (dec.cell(leaf).blocked && starts[v] == 0 && goals[v] == 0) continue;
    capacity[v] = std::max({configured, starts[v], goals[v]});
  }
  return capacity;
}

// The connected component of every vertex of positive capacity (-1 for the others).
std::vector<int> components(const CapacityGraph& graph) {
  std::vector<int> component(static_cast<std::size_t>(graph.vertexCount()), -1);
  for (int seed = 0, label = 0; seed < graph.vertexCount(); ++seed) {
    if (graph.capacity(seed) <= 0 || component[static_cast<std::size_t>(seed)] >= 0) continue;
    std::vector<int> stack{seed};
    component[static_cast<std::size_t>(seed)] = label;
    while (!stack.empty()) {
      const int v = stack.back();
      stack.pop_back();
      for (const int w : graph.neighbours(v)) {
        if (graph.capacity(w) <= 0 || component[static_cast<std::size_t>(w)] >= 0) continue;
        component[static_cast<std::size_t>(w)] = label;
        stack.push_back(w);
      }
    }
    ++label;
  }
  return component;
}

bool near(double a, double b) {
  return std::abs(a - b) <= 1e-12;
}

bool near(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return near(a.x(), b.x()) && near(a.y(), b.y());
}

}  // namespace

bool reusableFor(const Decomposition& dec, const Workspace& ws, double cellSize, double blockedThreshold,
                 double minCellSize) {
  const Workspace& own = dec.workspace();
  if (!near(dec.cellSize(), cellSize) || !near(dec.blockedThreshold(), blockedThreshold) ||
      !near(dec.minCellSize(), minCellSize) || !near(own.min, ws.min) || !near(own.max, ws.max) ||
      own.obstacles.size() != ws.obstacles.size()) {
    return false;
  }
  for (std::size_t k = 0; k < ws.obstacles.size(); ++k) {
    if (!near(own.obstacles[k].center, ws.obstacles[k].center) ||
        !near(own.obstacles[k].size, ws.obstacles[k].size))
      return false;
  }
  return true;
}

RegionPlan planRegions(const Problem& problem, const RegionSettings& settings,
                       const PlanningContext& context) {
  std::vector<int> routed(problem.robots.size());
  for (std::size_t i = 0; i < routed.size(); ++i) routed[i] = static_cast<int>(i);
  return planRegions(problem, settings, context, routed);
}

RegionPlan planRegions(const Problem& problem, const RegionSettings& settings, const PlanningContext& context,
                       const std::vector<int>& routed, const Decomposition* reuse) {
  RegionPlan plan;
  const std::size_t n = problem.robots.size();
  double diameter = 0.0;
  for (const Robot& r : problem.robots) diameter = std::max(diameter, 2.0 * r.radius());

  auto started = std::chrono::steady_clock::now();
  context.emit(events::PhaseStarted{"decomposition"});
  const double cellSize = settings.regionSize * diameter;
  const double minCellSize = settings.minCellFactor * diameter;
  plan.reused = reuse != nullptr &&
                reusableFor(*reuse, problem.workspace, cellSize, settings.blockedThreshold, minCellSize);
  plan.decomposition = plan.reused ? std::make_unique<Decomposition>(*reuse)
                                   : std::make_unique<Decomposition>(problem.workspace, cellSize,
                                                                     settings.blockedThreshold, minCellSize);
  Decomposition& dec = *plan.decomposition;
  for (const Robot& r : problem.robots) {
    plan.startCells.push_back(freeCellAt(dec, r.startPosition()));
    plan.goalCells.push_back(freeCellAt(dec, r.goalPosition()));
  }
  // Refining a goal cell may have split a start cell found earlier (and vice versa).
  for (std::size_t i = 0; i < n; ++i) {
    plan.startCells[i] = dec.cellAt(problem.robots[i].startPosition());
    plan.goalCells[i] = dec.cellAt(problem.robots[i].goalPosition());
  }
  context.emit(events::PhaseFinished{"decomposition", secondsSince(started), true});

  CapacityGraph graph(dec, cellCapacities(dec, plan, settings.cellCapacity));

  started = std::chrono::steady_clock::now();
  context.emit(events::PhaseStarted{"mapf"});
  // Robots whose goal cell the region graph does not connect to their start cell (a passage the
  // coarse cells block) get no region path and sample unguided; the others still get theirs.
  const std::vector<int> component = components(graph);
  mapf::Problem mp;
  std::vector<std::size_t> agentRobot;  // the robot of each MAPF agent
  for (const int robot : routed) {
    const auto i = static_cast<std::size_t>(robot);
    const int s = plan.startCells[i];
    const int g = plan.goalCells[i];
    if (s < 0 || g < 0 || component[static_cast<std::size_t>(s)] < 0 ||
        component[static_cast<std::size_t>(s)] != component[static_cast<std::size_t>(g)]) {
      continue;
    }
    mapf::Agent agent;
    agent.start = s;
    agent.goal = g;
    mp.agents.push_back(agent);
    agentRobot.push_back(i);
  }
  if (agentRobot.size() < routed.size()) {
    context.emit(events::Message{
        fmt::format("{} robot(s) without a region path between their start and goal cells sample unguided",
                    routed.size() - agentRobot.size())});
  }
  if (!mp.agents.empty()) {
    mapf::Options options;
    options.suboptimality = settings.mapfSuboptimality;
    // Each constraint-tree node scans every agent's path: the budget is for 32 agents and shrinks
    // in proportion beyond (a large fleet hands over to prioritized MAPF sooner).
    constexpr long long kBudgetAgents = 32;
    const auto agents = static_cast<long long>(mp.agents.size());
    options.ecbsMaxNodes = settings.ecbsNodes <= 0 || agents <= kBudgetAgents
                               ? settings.ecbsNodes
                               : std::max(1LL, settings.ecbsNodes * kBudgetAgents / agents);
    options.seed = context.seed;
    plan.mapf = mapf::solve(graph, mp, options,
                            context.stop.withBudget(settings.mapfShare * context.stop.secondsLeft()));
    if (plan.mapf.solved) {  // paths per robot again (empty for the robots left out)
      std::vector<mapf::Path> paths(n);
      for (std::size_t a = 0; a < agentRobot.size(); ++a)
        paths[agentRobot[a]] = std::move(plan.mapf.paths[a]);
      plan.mapf.paths = std::move(paths);
    }
  } else {
    plan.mapf.message = "no robot has a region path between its start and goal cells";
  }
  context.emit(events::PhaseFinished{"mapf", secondsSince(started), plan.mapf.solved});
  events::MapfSolved solved{plan.mapf.solved,
                            plan.mapf.sumOfCosts,
                            plan.mapf.makespan,
                            plan.mapf.stats.highLevelExpanded,
                            plan.mapf.stats.lowLevelExpansions,
                            plan.mapf.stats.seconds,
                            plan.mapf.message};
  if (plan.mapf.solved) {
    solved.message =
        fmt::format("by {}, {} reordering(s)",
                    plan.mapf.stats.solvedBy ? mapf::toString(*plan.mapf.stats.solvedBy) : "none",
                    plan.mapf.stats.restarts);
  } else {
    solved.message += "; robots sample unguided";
  }
  context.emit(solved);

  plan.guides.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    plan.guides[i].bias = settings.guideBias;
    if (!plan.mapf.solved || plan.mapf.paths[i].empty()) continue;
    int previous = -1;
    for (int cell : plan.mapf.paths[i]) {
      if (cell == previous) continue;  // waits add nothing to the spatial guide
      plan.guides[i].cells.push_back(dec.cell(cell).bounds);
      previous = cell;
    }
  }
  return plan;
}

}  // namespace cipher

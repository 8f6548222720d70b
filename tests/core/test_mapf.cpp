// Multi-agent path finding on region graphs: optimal costs on hand-made grids, capacity, shared
// starts, background paths, allowed-vertex masks, occupied goals, deadlines and scale.

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <random>
#include <vector>

#include "cipher/mapf/mapf.hpp"

namespace cipher::mapf {
namespace {

/// A 4-connected grid with blocked cells and per-cell capacity.
class Grid {
 public:
  Grid(int width, int height, int capacity = 1)
      : width_(width),
        height_(height),
        blocked_(static_cast<std::size_t>(width * height), false),
        capacity_(static_cast<std::size_t>(width * height), capacity) {
    rebuild();
  }

  Grid& block(int x, int y) {
    blocked_[slot(id(x, y))] = true;
    rebuild();
    return *this;
  }
  Grid& setCapacity(int x, int y, int capacity) {
    capacity_[slot(id(x, y))] = capacity;
    return *this;
  }
  int id(int x, int y) const { return y * width_ + x; }
  bool blocked(int v) const { return blocked_[slot(v)]; }
  int width() const { return width_; }

  int vertexCount() const { return width_ * height_; }
  const std::vector<int>& neighbours(int v) const { return neighbours_[slot(v)]; }
  int capacity(int v) const { return blocked_[slot(v)] ? 0 : capacity_[slot(v)]; }

 private:
  static std::size_t slot(int v) { return static_cast<std::size_t>(v); }
  void rebuild() {
    neighbours_.assign(static_cast<std::size_t>(vertexCount()), {});
    for (int y = 0; y < height_; ++y) {
      for (int x = 0; x < width_; ++x) {
        if (blocked(id(x, y))) continue;
        const int dx[] = {1, -1, 0, 0};
        const int dy[] = {0, 0, 1, -1};
        for (int k = 0; k < 4; ++k) {
          const int nx = x + dx[k];
          const int ny = y + dy[k];
          if (nx < 0 || ny < 0 || nx >= width_ || ny >= height_ || blocked(id(nx, ny))) continue;
          neighbours_[slot(id(x, y))].push_back(id(nx, ny));
        }
      }
    }
  }

  int width_;
  int height_;
  std::vector<bool> blocked_;
  std::vector<int> capacity_;
  std::vector<std::vector<int>> neighbours_;
};

/// Row 0 is a corridor of five cells; cell (2, 1) is a side pocket below its middle.
Grid corridorWithPocket() {
  Grid grid(5, 2);
  for (const int x : {0, 1, 3, 4}) grid.block(x, 1);
  return grid;
}

Agent agent(int start, int goal, int startTime = 0) {
  Agent a;
  a.start = start;
  a.goal = goal;
  a.startTime = startTime;
  return a;
}

Options options(Solver solver, double w = 1.5) {
  Options o;
  o.solver = solver;
  o.suboptimality = w;
  return o;
}

Result run(const Grid& grid, const Problem& problem, const Options& o, double seconds = 2.0) {
  return solve(grid, problem, o, StopCondition::after(seconds));
}

const Solver kAllSolvers[] = {Solver::Auto, Solver::Ecbs, Solver::Prioritized};

struct Instance {
  Grid grid;
  Problem problem;
};

/// `agents` agents with distinct random starts and distinct random goals inside the largest
/// connected part of a size x size grid with `blockedCells` random blocked cells.
Instance randomInstance(int size, int agents, int blockedCells, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  Grid grid(size, size);
  std::vector<int> cells(static_cast<std::size_t>(size * size));
  for (std::size_t i = 0; i < cells.size(); ++i) cells[i] = static_cast<int>(i);
  std::shuffle(cells.begin(), cells.end(), rng);
  for (int i = 0; i < blockedCells; ++i) {
    const int v = cells[static_cast<std::size_t>(i)];
    grid.block(v % size, v / size);
  }
  std::vector<int> component(cells.size(), -1);
  std::vector<int> sizes;
  for (std::size_t s = 0; s < cells.size(); ++s) {
    if (grid.blocked(static_cast<int>(s)) || component[s] >= 0) continue;
    const int label = static_cast<int>(sizes.size());
    std::vector<int> stack{static_cast<int>(s)};
    component[s] = label;
    int count = 0;
    while (!stack.empty()) {
      const int v = stack.back();
      stack.pop_back();
      ++count;
      for (const int w : grid.neighbours(v)) {
        if (component[static_cast<std::size_t>(w)] < 0) {
          component[static_cast<std::size_t>(w)] = label;
          stack.push_back(w);
        }
      }
    }
    sizes.push_back(count);
  }
  const int largest = static_cast<int>(std::max_element(sizes.begin(), sizes.end()) - sizes.begin());
  std::vector<int> free;
  for (std::size_t v = 0; v < cells.size(); ++v) {
    if (component[v] == largest) free.push_back(static_cast<int>(v));
  }
  std::vector<int> starts = free;
  std::vector<int> goals = free;
  std::shuffle(starts.begin(), starts.end(), rng);
  std::shuffle(goals.begin(), goals.end(), rng);
  Problem problem;
  for (int i = 0; i < agents; ++i) {
    problem.agents.push_back(agent(starts[static_cast<std::size_t>(i)], goals[static_cast<std::size_t>(i)]));
  }
  return {grid, problem};
}

double secondsSince(std::chrono::steady_clock::time_point began) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
}

TEST(MapfSingleAgent, ShortestPathAroundAWall) {
  Grid grid(5, 5);
  for (int y = 0; y < 4; ++y) grid.block(2, y);
  Problem problem;
  problem.agents.push_back(agent(grid.id(0, 0), grid.id(4, 0)));
  for (const Solver solver : kAllSolvers) {
    const Result result = run(grid, problem, options(solver));
    ASSERT_TRUE(result.solved) << toString(solver) << ": " << result.message;
    EXPECT_EQ(result.sumOfCosts, 12) << toString(solver);
    EXPECT_EQ(result.makespan, 12) << toString(solver);
    EXPECT_TRUE(checkSolution(grid, problem, result.paths));
  }
  const PathResult alone = findPath(grid, problem.agents[0], PathRequest{}, StopCondition::after(1.0));
  ASSERT_TRUE(alone.found);
  EXPECT_EQ(alone.cost, 12);
  EXPECT_EQ(alone.lowerBound, 12);
}

TEST(MapfSingleAgent, AgentAlreadyAtItsGoalStaysPut) {
  Grid grid(3, 3);
  Problem problem;
  problem.agents.push_back(agent(grid.id(1, 1), grid.id(1, 1)));
  const Result result = run(grid, problem, options(Solver::Auto));
  ASSERT_TRUE(result.solved) << result.message;
  EXPECT_EQ(result.paths[0], Path{grid.id(1, 1)});
  EXPECT_EQ(result.sumOfCosts, 0);
}

TEST(MapfCorridor, SwapWithSidePocketIsOptimalWithCbs) {
  const Grid grid = corridorWithPocket();
  Problem problem;
  problem.agents.push_back(agent(grid.id(0, 0), grid.id(4, 0)));
  problem.agents.push_back(agent(grid.id(4, 0), grid.id(0, 0)));
  // One agent dips into the pocket (4 + 2 steps) while the other waits one step (4 + 1).
  const Result cbs = run(grid, problem, options(Solver::Ecbs, 1.0));
  ASSERT_TRUE(cbs.solved) << cbs.message;
  EXPECT_EQ(cbs.sumOfCosts, 11);
  EXPECT_EQ(cbs.makespan, 6);
  EXPECT_TRUE(checkSolution(grid, problem, cbs.paths));
  EXPECT_EQ(cbs.stats.solvedBy, Solver::Ecbs);
  EXPECT_GT(cbs.stats.highLevelExpanded, 1);

  for (const Solver solver : {Solver::Auto, Solver::Ecbs}) {
    const Result result = run(grid, problem, options(solver));
    ASSERT_TRUE(result.solved) << toString(solver) << ": " << result.message;
    EXPECT_TRUE(checkSolution(grid, problem, result.paths));
    EXPECT_GE(result.sumOfCosts, 11);
    EXPECT_LE(result.sumOfCosts, 16);  // within w = 1.5 of the optimum
  }
  // Whoever goes first blocks the other: prioritized planning alone cannot do it.
  Options pp = options(Solver::Prioritized);
  pp.maxRestarts = 20;
  const Result prioritized = run(grid, problem, pp);
  EXPECT_FALSE(prioritized.solved);
  EXPECT_EQ(prioritized.reason, FailureReason::RestartsExhausted);
  EXPECT_TRUE(prioritized.paths.empty());
}

TEST(MapfBudget, EcbsNodeBudgetHandsOverToPrioritizedPlanningInAuto) {
  const Grid grid = corridorWithPocket();
  Problem problem;
  problem.agents.push_back(agent(grid.id(0, 0), grid.id(4, 0)));
  problem.agents.push_back(agent(grid.id(4, 0), grid.id(0, 0)));
  // Auto with one ECBS node: ECBS stops at the root (it has a conflict), prioritized planning
  // gets the problem and cannot solve it (whoever goes first blocks the other), and the message
  // says both.
  Options capped = options(Solver::Auto);
  capped.ecbsMaxNodes = 1;
  capped.maxRestarts = 20;
  const Result result = run(grid, problem, capped);
  EXPECT_FALSE(result.solved);
  EXPECT_EQ(result.stats.highLevelExpanded, 1);
  EXPECT_NE(result.message.find("ECBS gave up after 1 constraint-tree node"), std::string::npos)
      << result.message;
  // The budget applies to Auto only: ECBS on its own still solves it.
  Options ecbs = options(Solver::Ecbs);
  ecbs.ecbsMaxNodes = 1;
  EXPECT_TRUE(run(grid, problem, ecbs).solved);
}

TEST(MapfCapacity, CellWithCapacityTwoLetsAgentsPass) {
  Grid grid(3, 1);
  grid.setCapacity(1, 0, 2);
  Problem problem;
  problem.agents.push_back(agent(grid.id(0, 0), grid.id(2, 0)));
  problem.agents.push_back(agent(grid.id(2, 0), grid.id(0, 0)));
  for (const Solver solver : kAllSolvers) {
    const Result result = run(grid, problem, options(solver, 1.0));
    ASSERT_TRUE(result.solved) << toString(solver) << ": " << result.message;
    EXPECT_EQ(result.sumOfCosts, 4) << toString(solver);
    EXPECT_EQ(result.paths[0][1], grid.id(1, 0));
    EXPECT_EQ(result.paths[1][1], grid.id(1, 0));
    EXPECT_TRUE(checkSolution(grid, problem, result.paths));
  }
}

TEST(MapfCapacity, SharedStartIsSolvableWithCapacityTwo) {
  Grid grid(3, 3);
  grid.setCapacity(1, 1, 2);
  Problem problem;
  problem.agents.push_back(agent(grid.id(1, 1), grid.id(0, 0)));
  problem.agents.push_back(agent(grid.id(1, 1), grid.id(2, 2)));
  for (const Solver solver : kAllSolvers) {
    const Result result = run(grid, problem, options(solver, 1.0));
    ASSERT_TRUE(result.solved) << toString(solver) << ": " << result.message;
    EXPECT_EQ(result.sumOfCosts, 4) << toString(solver);
    EXPECT_TRUE(checkSolution(grid, problem, result.paths));
  }
}

TEST(MapfCapacity, SharedStartWithCapacityOneFailsCleanlyAtTimeZero) {
  const Grid grid(3, 3);
  Problem problem;
  problem.agents.push_back(agent(grid.id(1, 1), grid.id(0, 0)));
  problem.agents.push_back(agent(grid.id(1, 1), grid.id(2, 2)));
  for (const Solver solver : kAllSolvers) {
    const auto began = std::chrono::steady_clock::now();
    const Result result = run(grid, problem, options(solver), 10.0);
    EXPECT_LT(secondsSince(began), 0.5);
    EXPECT_FALSE(result.solved);
    EXPECT_EQ(result.reason, FailureReason::StartConflict) << toString(solver);
    EXPECT_NE(result.message.find("t=0"), std::string::npos) << result.message;
    EXPECT_TRUE(result.paths.empty());
  }
}

TEST(MapfCapacity, SharedGoalBeyondCapacityIsAGoalConflict) {
  Grid grid(3, 3);
  Problem problem;
  problem.agents.push_back(agent(grid.id(0, 0), grid.id(1, 1)));
  problem.agents.push_back(agent(grid.id(2, 2), grid.id(1, 1)));
  EXPECT_EQ(run(grid, problem, options(Solver::Auto)).reason, FailureReason::GoalConflict);
  grid.setCapacity(1, 1, 2);
  const Result result = run(grid, problem, options(Solver::Auto));
  ASSERT_TRUE(result.solved) << result.message;
  EXPECT_EQ(result.sumOfCosts, 4);
  EXPECT_TRUE(checkSolution(grid, problem, result.paths));
}

TEST(MapfBackground, FixedPathsAreRespected) {
  const Grid grid = corridorWithPocket();
  const int pocket = grid.id(2, 1);
  const int middle = grid.id(2, 0);
  Problem problem;
  problem.agents.push_back(agent(grid.id(0, 0), grid.id(4, 0)));
  // Another robot steps out of the pocket into the corridor for t = 2, 3, then rests in it.
  problem.background.push_back(FixedPath{0, {pocket, pocket, middle, middle, pocket}, true});
  for (const Solver solver : kAllSolvers) {
    const Result result = run(grid, problem, options(solver, 1.0));
    ASSERT_TRUE(result.solved) << toString(solver) << ": " << result.message;
    EXPECT_EQ(result.sumOfCosts, 6) << toString(solver);  // waits two steps
    EXPECT_TRUE(checkSolution(grid, problem, result.paths));
  }
  const Path straight{grid.id(0, 0), grid.id(1, 0), middle, grid.id(3, 0), grid.id(4, 0)};
  EXPECT_FALSE(checkSolution(grid, problem, {straight}));

  // A background robot that rests on the agent's goal makes it unreachable for good.
  Problem blocked;
  blocked.agents.push_back(agent(grid.id(0, 0), grid.id(4, 0)));
  blocked.background.push_back(FixedPath{0, {grid.id(3, 0), grid.id(4, 0)}, true});
  EXPECT_EQ(run(grid, blocked, options(Solver::Auto)).reason, FailureReason::GoalConflict);
}

TEST(MapfMask, AgentStaysInsideItsAllowedVertices) {
  const Grid grid(3, 3);
  Agent a = agent(grid.id(0, 0), grid.id(2, 0));
  for (int v = 0; v < grid.vertexCount(); ++v) {
    if (v != grid.id(1, 0)) a.allowedVertices.push_back(v);
  }
  Problem problem;
  problem.agents.push_back(a);
  for (const Solver solver : kAllSolvers) {
    const Result result = run(grid, problem, options(solver));
    ASSERT_TRUE(result.solved) << toString(solver) << ": " << result.message;
    EXPECT_EQ(result.sumOfCosts, 4) << toString(solver);  // around the excluded cell
    for (const int v : result.paths[0]) EXPECT_NE(v, grid.id(1, 0));
    EXPECT_TRUE(checkSolution(grid, problem, result.paths));
  }
  EXPECT_FALSE(checkSolution(grid, problem, {Path{grid.id(0, 0), grid.id(1, 0), grid.id(2, 0)}}));

  // The allowed sub-graph does not connect start and goal.
  Problem cut;
  cut.agents.push_back(agent(grid.id(0, 0), grid.id(2, 0)));
  cut.agents[0].allowedVertices = {grid.id(0, 0), grid.id(0, 1), grid.id(2, 0)};
  EXPECT_EQ(run(grid, cut, options(Solver::Auto)).reason, FailureReason::Unreachable);
  cut.agents[0].allowedVertices = {grid.id(0, 0), grid.id(1, 0)};
  EXPECT_EQ(run(grid, cut, options(Solver::Auto)).reason, FailureReason::InvalidInput);
}

TEST(MapfGoal, GoalOnAnotherAgentsPathForcesALaterArrival) {
  const Grid grid = corridorWithPocket();
  Problem problem;
  problem.agents.push_back(agent(grid.id(0, 0), grid.id(4, 0)));
  problem.agents.push_back(agent(grid.id(2, 1), grid.id(2, 0)));  // pocket -> corridor middle
  // The second agent would block the corridor for ever: it waits until the first has passed.
  const Result cbs = run(grid, problem, options(Solver::Ecbs, 1.0));
  ASSERT_TRUE(cbs.solved) << cbs.message;
  EXPECT_EQ(cbs.sumOfCosts, 7);
  EXPECT_EQ(cbs.paths[0].size(), 5U);
  EXPECT_EQ(cbs.paths[1].size(), 4U);  // arrives at t = 3, after the first passed at t = 2
  for (const Solver solver : kAllSolvers) {
    const Result result = run(grid, problem, options(solver));
    ASSERT_TRUE(result.solved) << toString(solver) << ": " << result.message;
    EXPECT_GE(result.paths[1].size(), 4U);
    EXPECT_TRUE(checkSolution(grid, problem, result.paths));
  }
  // Vanishing at the goal (the published method's bug) is rejected by the checker.
  const Path through{grid.id(0, 0), grid.id(1, 0), grid.id(2, 0), grid.id(3, 0), grid.id(4, 0)};
  EXPECT_FALSE(checkSolution(grid, problem, {through, Path{grid.id(2, 1), grid.id(2, 0)}}));
}

TEST(MapfPrioritized, ReordersWhenAnEarlierAgentBlocks) {
  const Grid grid = corridorWithPocket();
  Problem problem;
  problem.agents.push_back(agent(grid.id(2, 1), grid.id(2, 0)));  // planned first, it blocks
  problem.agents.push_back(agent(grid.id(0, 0), grid.id(4, 0)));
  const Result result = run(grid, problem, options(Solver::Prioritized));
  ASSERT_TRUE(result.solved) << result.message;
  EXPECT_EQ(result.stats.solvedBy, Solver::Prioritized);
  EXPECT_GE(result.stats.restarts, 1);
  EXPECT_EQ(result.sumOfCosts, 7);
  EXPECT_TRUE(checkSolution(grid, problem, result.paths));
}

TEST(MapfPrioritized, CapsAFailingSearchAndReorders) {
  // A wall with one door; the agent planned first rests in the door for ever, so the second
  // cannot reach its goal behind it. Uncapped, its search would try every vertex left of the
  // wall at every step up to the horizon (millions of states) before the order is changed.
  Grid grid(60, 50);
  for (int y = 0; y < 50; ++y) {
    if (y != 25) grid.block(50, y);
  }
  Problem problem;
  problem.agents.push_back(agent(grid.id(40, 25), grid.id(50, 25)));
  problem.agents.push_back(agent(grid.id(0, 0), grid.id(55, 25)));
  Options o = options(Solver::Prioritized);
  const Result result = run(grid, problem, o);
  ASSERT_TRUE(result.solved) << result.message;
  EXPECT_GE(result.stats.restarts, 1);
  const long long cap = std::max(o.prioritizedSearchCap, 64LL * grid.vertexCount());
  EXPECT_LE(result.stats.lowLevelExpansions, cap + 20000);
  EXPECT_TRUE(checkSolution(grid, problem, result.paths));
}

TEST(MapfStartTime, LateAgentIsAbsentUntilItsStartTime) {
  const Grid grid(3, 3);
  Problem problem;
  problem.agents.push_back(agent(grid.id(0, 1), grid.id(2, 1)));
  problem.agents.push_back(agent(grid.id(2, 1), grid.id(2, 2), 2));  // appears at t = 2
  const Result result = run(grid, problem, options(Solver::Ecbs, 1.0));
  ASSERT_TRUE(result.solved) << result.message;
  EXPECT_EQ(result.sumOfCosts, 4);  // the first waits one step so it is not there at t = 2
  EXPECT_EQ(result.makespan, 3);
  EXPECT_EQ(result.paths[1], (Path{grid.id(2, 1), grid.id(2, 2)}));
  EXPECT_TRUE(checkSolution(grid, problem, result.paths));
  const Path direct{grid.id(0, 1), grid.id(1, 1), grid.id(2, 1)};
  EXPECT_FALSE(checkSolution(grid, problem, {direct, result.paths[1]}));
}

TEST(MapfChecker, RejectsBrokenSolutions) {
  const Grid grid(3, 1);
  Problem problem;
  problem.agents.push_back(agent(0, 2));
  problem.agents.push_back(agent(2, 0));
  EXPECT_FALSE(checkSolution(grid, problem, {Path{0, 1, 2}}));                    // one path missing
  EXPECT_FALSE(checkSolution(grid, problem, {Path{0, 1, 2}, Path{2, 1, 0}}));     // vertex 1 at t = 1
  EXPECT_FALSE(checkSolution(grid, problem, {Path{0, 1, 2}, Path{2, 2, 1, 0}}));  // swap 1 <-> 2
  EXPECT_FALSE(checkSolution(grid, problem, {Path{0, 2}, Path{2, 1, 0}}));        // jump
  EXPECT_FALSE(checkSolution(grid, problem, {Path{1, 2}, Path{2, 1, 0}}));        // wrong start
  EXPECT_FALSE(checkSolution(grid, problem, {Path{0, 1}, Path{2, 1, 0}}));        // wrong goal
  EXPECT_FALSE(checkSolution(grid, problem, {Path{}, Path{2, 1, 0}}));            // empty
  const SolutionCheck check = checkSolution(grid, problem, {Path{0, 1, 2}, Path{2, 2, 1, 0}});
  EXPECT_NE(check.error.find("swaps"), std::string::npos) << check.error;
}

TEST(MapfInput, BadVerticesAreInvalidInput) {
  const Grid grid(3, 3);
  Problem problem;
  problem.agents.push_back(agent(0, 42));
  const Result result = run(grid, problem, options(Solver::Auto));
  EXPECT_FALSE(result.solved);
  EXPECT_EQ(result.reason, FailureReason::InvalidInput);
  Problem jumpy;
  jumpy.agents.push_back(agent(0, 2));
  jumpy.background.push_back(FixedPath{0, {8, 0}, true});
  EXPECT_EQ(run(grid, jumpy, options(Solver::Auto)).reason, FailureReason::InvalidInput);
}

TEST(MapfFindPath, ConstraintsAndReservationsAreHard) {
  const Grid grid(5, 1);
  const Agent a = agent(0, 4);
  Constraints constraints;
  constraints.forbidVertex(2, 2);
  constraints.forbidVertex(4, 6);  // may not rest at the goal before t = 7
  PathRequest request;
  request.constraints = &constraints;
  PathResult result = findPath(grid, a, request, StopCondition::after(1.0));
  ASSERT_TRUE(result.found);
  EXPECT_EQ(result.cost, 7);
  EXPECT_NE(result.path[2], 2);

  ReservationTable reserved;
  reserved.reserve(0, {3, 3, 3, 3, 4});  // leaves vertex 3 at t = 4 for the goal
  request.constraints = nullptr;
  request.reserved = &reserved;
  result = findPath(grid, a, request, StopCondition::after(1.0));
  EXPECT_FALSE(result.found);  // it rests on the goal for ever
  reserved = ReservationTable{};
  reserved.reserve(0, {3, 3, 3, 3, 4, 4}, false);  // gone after t = 5
  result = findPath(grid, a, request, StopCondition::after(1.0));
  ASSERT_TRUE(result.found);
  EXPECT_EQ(result.cost, 6);
}

TEST(MapfReservationTable, CountsOccupancyMovesAndRestsPerStep) {
  ReservationTable table;
  EXPECT_TRUE(table.empty());
  EXPECT_EQ(table.occupancy(3, 0), 0);
  table.reserve(0, {1, 2, 2, 3});      // rests at 3 from t = 3
  table.reserve(1, {2, 3, 4}, false);  // passes 3 at t = 2 and leaves at 4 after t = 3
  table.reserve(2, {2, 2});            // rests at 2 from t = 3
  EXPECT_EQ(table.latestTime(), 3);
  EXPECT_EQ(table.occupancy(1, 0), 1);
  EXPECT_EQ(table.occupancy(1, 1), 0);
  EXPECT_EQ(table.occupancy(2, 1), 2);  // robot 0 arrives while robot 1 starts there
  EXPECT_EQ(table.occupancy(2, 2), 2);  // robot 0 waits, robot 2 starts
  EXPECT_EQ(table.occupancy(2, 3), 1);  // robot 2 rests
  EXPECT_EQ(table.occupancy(2, 100), 1);
  EXPECT_EQ(table.occupancy(3, 2), 1);
  EXPECT_EQ(table.occupancy(3, 3), 1);
  EXPECT_EQ(table.occupancy(3, 50), 1);
  EXPECT_EQ(table.occupancy(4, 3), 1);
  EXPECT_EQ(table.occupancy(4, 4), 0);
  EXPECT_TRUE(table.moveTaken(1, 2, 0));
  EXPECT_FALSE(table.moveTaken(2, 1, 0));
  EXPECT_FALSE(table.moveTaken(1, 2, 1));
  EXPECT_TRUE(table.moveTaken(2, 3, 1));
  EXPECT_TRUE(table.moveTaken(2, 3, 2));
  EXPECT_TRUE(table.moveTaken(3, 4, 2));
  EXPECT_FALSE(table.moveTaken(2, 2, 1));  // waits are no moves
  EXPECT_EQ(table.restingCount(3), 1);
  EXPECT_EQ(table.restingCount(4), 0);
  EXPECT_EQ(table.lastTimeAtLeast(2, 2), 2);
  EXPECT_EQ(table.lastTimeAtLeast(4, 1), 3);
  EXPECT_EQ(table.lastTimeAtLeast(7, 1), -1);
  EXPECT_EQ(table.futureOverloads(2, 0, 2), 2);  // t = 1 and 2
  EXPECT_EQ(table.futureOverloads(2, 1, 2), 1);
  EXPECT_EQ(table.futureOverloads(3, 0, 1), 2);  // resting for ever: every transient step + 1
}

TEST(MapfDeadline, HardInstanceStopsAtTheDeadline) {
  // Three agents on each side of a corridor with no room to pass: unsolvable, and nothing short
  // of searching reveals it.
  const Grid grid(12, 1);
  Problem problem;
  for (int i = 0; i < 3; ++i) {
    problem.agents.push_back(agent(i, 11 - i));
    problem.agents.push_back(agent(11 - i, i));
  }
  for (const Solver solver : kAllSolvers) {
    Options o = options(solver);
    o.maxRestarts = 1000000000;
    const auto began = std::chrono::steady_clock::now();
    const Result result = solve(grid, problem, o, StopCondition::after(0.05));
    const double elapsed = secondsSince(began);
    EXPECT_FALSE(result.solved) << toString(solver);
    EXPECT_EQ(result.reason, FailureReason::Timeout) << toString(solver) << ": " << result.message;
    EXPECT_LT(elapsed, 0.05 + 0.1) << toString(solver);  // at most 100 ms late, even on a loaded machine
    EXPECT_GE(elapsed, 0.045) << toString(solver);
  }
  CancelToken cancel;
  cancel.cancel();
  const Result cancelled = solve(grid, problem, options(Solver::Auto), StopCondition::after(10.0, cancel));
  EXPECT_EQ(cancelled.reason, FailureReason::Cancelled);
}

TEST(MapfBudget, ExpansionBudgetEndsAHopelessSearchWithItsOwnReason) {
  // The unsolvable corridor again: with a budget of low-level expansions every solver gives up
  // after that many, whatever the clock says, and says why.
  const Grid grid(12, 1);
  Problem problem;
  for (int i = 0; i < 3; ++i) {
    problem.agents.push_back(agent(i, 11 - i));
    problem.agents.push_back(agent(11 - i, i));
  }
  for (const Solver solver : kAllSolvers) {
    Options o = options(solver);
    o.maxRestarts = 1000000000;
    o.maxExpansions = 5000;
    const Result result = solve(grid, problem, o, StopCondition::after(60.0));
    EXPECT_FALSE(result.solved) << toString(solver);
    EXPECT_EQ(result.reason, FailureReason::BudgetExhausted) << toString(solver) << ": " << result.message;
    EXPECT_LE(result.stats.lowLevelExpansions, 5000) << toString(solver);
    EXPECT_GE(result.stats.lowLevelExpansions, 4000) << toString(solver);
  }
}

TEST(MapfBudget, AGenerousBudgetChangesNoAnswer) {
  const Instance instance = randomInstance(10, 12, 10, 5);
  for (const Solver solver : {Solver::Prioritized, Solver::Ecbs}) {
    const Result unlimited = run(instance.grid, instance.problem, options(solver), 5.0);
    ASSERT_TRUE(unlimited.solved) << toString(solver) << ": " << unlimited.message;
    Options o = options(solver);
    o.maxExpansions = unlimited.stats.lowLevelExpansions + 1;
    const Result budgeted = run(instance.grid, instance.problem, o, 5.0);
    ASSERT_TRUE(budgeted.solved) << toString(solver) << ": " << budgeted.message;
    EXPECT_EQ(budgeted.paths, unlimited.paths) << toString(solver);
  }
}

TEST(MapfScale, ThirtyTwoAgentsOnA14x14Grid) {
  const Instance instance = randomInstance(14, 32, 20, 7);
  for (const Solver solver : {Solver::Ecbs, Solver::Auto}) {
    const Result result = run(instance.grid, instance.problem, options(solver), 5.0);
    ASSERT_TRUE(result.solved) << toString(solver) << ": " << result.message;
    EXPECT_TRUE(result.stats.solvedBy.has_value());
    const SolutionCheck check = checkSolution(instance.grid, instance.problem, result.paths);
    EXPECT_TRUE(check) << check.error;
    RecordProperty(std::string(toString(solver)) + "_seconds", std::to_string(result.stats.seconds));
    RecordProperty(std::string(toString(solver)) + "_sum_of_costs", result.sumOfCosts);
  }
}

TEST(MapfDeterminism, SameSeedSameAnswer) {
  const Instance instance = randomInstance(10, 16, 10, 3);
  for (const Solver solver : {Solver::Prioritized, Solver::Ecbs}) {
    Options o = options(solver);
    o.seed = 11;
    const Result first = run(instance.grid, instance.problem, o, 5.0);
    const Result second = run(instance.grid, instance.problem, o, 5.0);
    ASSERT_TRUE(first.solved) << first.message;
    EXPECT_EQ(first.paths, second.paths);
    EXPECT_EQ(first.stats.restarts, second.stats.restarts);
    EXPECT_EQ(first.stats.lowLevelExpansions, second.stats.lowLevelExpansions);
  }
}

}  // namespace
}  // namespace cipher::mapf

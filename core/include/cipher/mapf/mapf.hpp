#pragma once

// Multi-agent path finding on a region graph (phase 2 of CIPHER).
//
// The searches are templates over a Graph concept and never know what a vertex stands for:
//
//   int vertexCount() const;
//   const std::vector<int>& neighbours(int v) const;   // successors of v (no need to list v)
//   int capacity(int v) const;                         // agents allowed in v at one step; 0 = blocked
//
// A graph's own heuristic, if it has one, is not needed: each agent's admissible heuristic is
// the BFS hop distance to its goal inside its allowed vertices, which dominates every admissible
// hop-count estimate.
//
// Time is discrete. Each step an agent moves to a neighbour or waits. An agent appears at its
// start at its start time, and once its path ends it stays at its goal for ever, still using
// capacity there. Background paths are other agents' fixed schedules: they use capacity and
// forbid swaps but are never changed. Two agents may not swap along an edge in one step, and a
// vertex never holds more agents (background included) than its capacity.

#include "cipher/mapf/detail/solvers.hpp"
#include "cipher/mapf/detail/space_time_search.hpp"
#include "cipher/mapf/mapf_types.hpp"

namespace cipher::mapf {

/// Checks every rule for `paths` as a solution of `problem`: one non-empty path per agent from its
/// start to its goal, consecutive vertices equal or adjacent, allowed vertices only, no vertex over
/// capacity at any step (background and resting agents included), no swaps along an edge.
template <class Graph>
SolutionCheck checkSolution(const Graph& graph, const Problem& problem, const std::vector<Path>& paths) {
  static_assert(detail::IsGraph<Graph>::value, "Graph needs vertexCount(), neighbours(v) and capacity(v)");
  const auto fail = [](std::string error) { return SolutionCheck{false, std::move(error)}; };
  const int n = graph.vertexCount();
  const std::size_t count = problem.agents.size();
  if (paths.size() != count) {
    return fail(std::to_string(paths.size()) + " paths for " + std::to_string(count) + " agents");
  }
  int first = std::numeric_limits<int>::max();
  int last = std::numeric_limits<int>::min();
  for (std::size_t i = 0; i < count; ++i) {
    const Agent& agent = problem.agents[i];
    const Path& path = paths[i];
    const std::string who = "agent " + std::to_string(i);
    if (path.empty()) return fail(who + ": empty path");
    if (path.front() != agent.start) return fail(who + ": path does not begin at its start");
    if (path.back() != agent.goal) return fail(who + ": path does not end at its goal");
    const std::vector<char> mask = detail::maskOf(agent, n);
    for (std::size_t k = 0; k < path.size(); ++k) {
      const int v = path[k];
      if (v < 0 || v >= n) return fail(who + ": step " + std::to_string(k) + " is not a vertex");
      if (!mask.empty() && mask[static_cast<std::size_t>(v)] == 0) {
        return fail(who + ": step " + std::to_string(k) + " leaves its allowed vertices");
      }
      if (k > 0 && !detail::adjacent(graph, path[k - 1], v)) {
        return fail(who + ": step " + std::to_string(k) + " jumps from vertex " +
                    std::to_string(path[k - 1]) + " to non-neighbour " + std::to_string(v));
      }
    }
    first = std::min(first, agent.startTime);
    last = std::max(last, agent.startTime + static_cast<int>(path.size()) - 1);
  }
  for (const FixedPath& path : problem.background) {
    for (const int v : path.vertices) {
      if (v < 0 || v >= n) return fail("a background path has a vertex out of range");
    }
    if (!path.vertices.empty())
      last = std::max(last, path.startTime + static_cast<int>(path.vertices.size()) - 1);
  }
  if (count == 0) return {};
  // Who is where: agents are 0..count-1, background path j is count + j.
  const std::size_t total = count + problem.background.size();
  const auto where = [&](std::size_t who, int t) {
    if (who < count) return detail::positionAt(problem.agents[who].startTime, paths[who], t);
    const FixedPath& path = problem.background[who - count];
    return detail::positionAt(path.startTime, path.vertices, t, path.restsAtEnd);
  };
  std::vector<std::pair<int, std::size_t>> now;
  std::vector<int> at(total);
  std::vector<int> atNext(total);
  for (int t = first; t <= last; ++t) {
    now.clear();
    for (std::size_t who = 0; who < total; ++who) {
      at[who] = where(who, t);
      atNext[who] = where(who, t + 1);
      if (at[who] >= 0) now.emplace_back(at[who], who);
    }
    std::sort(now.begin(), now.end());
    for (std::size_t a = 0; a < now.size();) {
      std::size_t b = a;
      bool agentThere = false;
      for (; b < now.size() && now[b].first == now[a].first; ++b) {
        if (now[b].second < count) agentThere = true;
      }
      const int v = now[a].first;
      if (agentThere && static_cast<int>(b - a) > graph.capacity(v)) {
        return fail(std::to_string(b - a) + " agents in vertex " + std::to_string(v) + " at t=" +
                    std::to_string(t) + " but its capacity is " + std::to_string(graph.capacity(v)));
      }
      a = b;
    }
    for (std::size_t i = 0; i < count; ++i) {
      const int u = at[i];
      const int v = atNext[i];
      if (u < 0 || v < 0 || u == v) continue;
      auto it = std::lower_bound(now.begin(), now.end(), std::make_pair(v, std::size_t{0}));
      for (; it != now.end() && it->first == v; ++it) {
        const std::size_t j = it->second;
        if (j != i && atNext[j] == u) {
          return fail(
              "agent " + std::to_string(i) + " swaps with " +
              (j < count ? "agent " + std::to_string(j) : "background path " + std::to_string(j - count)) +
              " between vertices " + std::to_string(u) + " and " + std::to_string(v) +
              " at t=" + std::to_string(t));
        }
      }
    }
  }
  return {};
}

/// Space-time focal search (A* with suboptimality 1) for one agent alone, respecting the request.
template <class Graph>
PathResult findPath(const Graph& graph, const Agent& agent, const PathRequest& request,
                    const StopCondition& stop) {
  static_assert(detail::IsGraph<Graph>::value, "Graph needs vertexCount(), neighbours(v) and capacity(v)");
  const int n = graph.vertexCount();
  if (agent.goal < 0 || agent.goal >= n) return {};
  const std::vector<char> mask = detail::maskOf(agent, n);
  const std::vector<int> dist = detail::hopsToGoal(detail::reverseAdjacency(graph), agent.goal, mask);
  return detail::searchPath(graph, agent, mask, dist, request, stop);
}

/// Solves `problem` on `graph` with the solver in `options`, never running past `stop`.
/// A result is solved only if checkSolution accepts its paths.
template <class Graph>
Result solve(const Graph& graph, const Problem& problem, const Options& options, const StopCondition& stop) {
  static_assert(detail::IsGraph<Graph>::value, "Graph needs vertexCount(), neighbours(v) and capacity(v)");
  const auto began = StopCondition::Clock::now();
  Result result;
  detail::Context<Graph> ctx(graph, problem, options, result.stats);
  detail::Attempt attempt = detail::precheck(ctx, stop);
  std::optional<Solver> by;
  if (attempt.reason == FailureReason::None) {
    if (problem.agents.empty()) {
      attempt.solved = true;
      by = options.solver;
    } else if (options.solver == Solver::Prioritized) {
      attempt = detail::solvePrioritized(ctx, stop);
      by = Solver::Prioritized;
    } else if (options.solver == Solver::Ecbs) {
      attempt = detail::solveEcbs(ctx, stop);
      by = Solver::Ecbs;
    } else {
      const double share = std::clamp(options.ecbsShare, 0.0, 1.0);
      attempt = detail::solveEcbs(ctx, stop.withBudget(stop.secondsLeft() * share));
      by = Solver::Ecbs;
      if (!attempt.solved && !attempt.proven && !stop.shouldStop()) {
        const std::string ecbsMessage = attempt.message;
        attempt = detail::solvePrioritized(ctx, stop);
        by = Solver::Prioritized;
        if (!attempt.solved) attempt.message = ecbsMessage + "; " + attempt.message;
      }
    }
  }
  if (attempt.solved) {
    const SolutionCheck check = checkSolution(graph, problem, attempt.paths);
    if (check) {
      result.solved = true;
      result.paths = std::move(attempt.paths);
      result.stats.solvedBy = by;
      for (std::size_t i = 0; i < result.paths.size(); ++i) {
        const int cost = static_cast<int>(result.paths[i].size()) - 1;
        result.sumOfCosts += cost;
        result.makespan = std::max(result.makespan, problem.agents[i].startTime + cost);
      }
    } else {
      result.reason = FailureReason::InvalidSolution;
      result.message = "solver produced an invalid solution: " + check.error;
    }
  } else {
    result.reason = attempt.reason;
    result.message = attempt.message;
  }
  result.stats.seconds = std::chrono::duration<double>(StopCondition::Clock::now() - began).count();
  return result;
}

}  // namespace cipher::mapf

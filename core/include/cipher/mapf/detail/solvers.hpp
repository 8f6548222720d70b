#pragma once

// Internal to core/mapf (included by mapf.hpp): the multi-agent solvers (prechecks, prioritized
// planning, ECBS) and what they share.

#include "cipher/mapf/detail/space_time_search.hpp"
#include "cipher/mapf/mapf_types.hpp"

namespace cipher::mapf::detail {

/// High-level open and focal lists of ECBS: open by lower bound; focal = open nodes whose cost is
/// within w times the smallest lower bound, ordered by conflicts, then cost.
class HighLevelQueue {
 public:
  explicit HighLevelQueue(double suboptimality) : w_(std::max(1.0, suboptimality)) {}
  void push(int id, int lowerBound, int cost, int conflicts);
  /// The best focal node, -1 if empty.
  int pop();
  bool empty() const { return byLowerBound_.empty(); }

 private:
  struct Item {
    int lowerBound = 0;
    int cost = 0;
    int conflicts = 0;
    bool inFocal = false;
  };
  void rebalance();
  void erase(int id);

  double w_;
  std::vector<Item> items_;
  std::set<std::pair<int, int>> byLowerBound_;
  std::set<std::pair<int, int>> outside_;  // (cost, id) of open nodes not in focal
  std::set<std::pair<int, int>> inside_;   // (cost, id) of focal nodes
  std::set<std::tuple<int, int, int>> focal_;
};

inline int positionAt(int startTime, const Path& path, int time, bool restsAtEnd = true) {
  if (path.empty() || time < startTime) return -1;
  const std::size_t k = static_cast<std::size_t>(time - startTime);
  if (k < path.size()) return path[k];
  return restsAtEnd ? path.back() : -1;
}

struct Conflict {
  bool isEdge = false;
  int time = -1;
  int vertex = -1;          // vertex conflict: the vertex; edge conflict: where agents[0] is at `time`
  int vertex2 = -1;         // edge conflict: where agents[0] is at `time + 1`
  std::vector<int> agents;  // vertex: agents to branch on; edge: the two swapping agents
};

struct ConflictScan {
  int count = 0;
  std::optional<Conflict> first;
};

/// Counts the conflicts among the agents' paths (background capacity included) and returns the
/// earliest. Only vertex conflicts that exceed what the background leaves free are counted.
template <class Graph>
ConflictScan scanConflicts(const Graph& graph, const Problem& problem,
                           const std::vector<std::shared_ptr<const Path>>& paths,
                           const ReservationTable& background) {
  ConflictScan scan;
  const std::size_t count = paths.size();
  int first = std::numeric_limits<int>::max();
  int last = background.latestTime();
  for (std::size_t i = 0; i < count; ++i) {
    const int s = problem.agents[i].startTime;
    first = std::min(first, s);
    last = std::max(last, s + static_cast<int>(paths[i]->size()) - 1);
  }
  if (count == 0) return scan;
  first = std::min(first, last);
  std::vector<std::pair<int, int>> now;   // (vertex, agent) at t
  std::vector<std::pair<int, int>> next;  // (vertex, agent) at t + 1
  std::vector<int> at(count, -1);
  std::vector<int> atNext(count, -1);
  const auto fill = [&](int t, std::vector<std::pair<int, int>>& occupants, std::vector<int>& where) {
    occupants.clear();
    for (std::size_t i = 0; i < count; ++i) {
      where[i] = positionAt(problem.agents[i].startTime, *paths[i], t);
      if (where[i] >= 0) occupants.emplace_back(where[i], static_cast<int>(i));
    }
    std::sort(occupants.begin(), occupants.end());
  };
  fill(first, now, at);
  for (int t = first; t <= last; ++t) {
    // Vertex conflicts at t.
    for (std::size_t a = 0; a < now.size();) {
      std::size_t b = a;
      while (b < now.size() && now[b].first == now[a].first) ++b;
      const int v = now[a].first;
      const int k = static_cast<int>(b - a);
      const int room = std::max(0, graph.capacity(v) - background.occupancy(v, t));
      if (k > room) {
        scan.count += k - room;
        if (!scan.first) {
          Conflict c;
          c.time = t;
          c.vertex = v;
          // Prefer agents not pinned there by their own start: constraining those is futile.
          std::vector<int> movable;
          std::vector<int> pinned;
          for (std::size_t m = a; m < b; ++m) {
            const Agent& agent = problem.agents[static_cast<std::size_t>(now[m].second)];
            (agent.startTime == t && agent.start == v ? pinned : movable).push_back(now[m].second);
          }
          movable.insert(movable.end(), pinned.begin(), pinned.end());
          movable.resize(static_cast<std::size_t>(std::min(k, room + 1)));
          c.agents = std::move(movable);
          scan.first = std::move(c);
        }
      }
      a = b;
    }
    if (t == last) break;
    fill(t + 1, next, atNext);
    // Edge conflicts between t and t + 1: i moves u -> v while j moves v -> u.
    for (std::size_t i = 0; i < count; ++i) {
      const int u = at[i];
      const int v = atNext[i];
      if (u < 0 || v < 0 || u == v) continue;
      auto it = std::lower_bound(now.begin(), now.end(), std::make_pair(v, -1));
      for (; it != now.end() && it->first == v; ++it) {
        const std::size_t j = static_cast<std::size_t>(it->second);
        if (j <= i || atNext[j] != u) continue;
        ++scan.count;
        if (!scan.first || scan.first->time > t) {
          Conflict c;
          c.isEdge = true;
          c.time = t;
          c.vertex = u;
          c.vertex2 = v;
          c.agents = {static_cast<int>(i), static_cast<int>(j)};
          scan.first = std::move(c);
        }
      }
    }
    now.swap(next);
    at.swap(atNext);
  }
  return scan;
}

/// What one solver run produced.
struct Attempt {
  bool solved = false;
  bool proven = false;  // the failure holds for every solver (not only this one)
  FailureReason reason = FailureReason::None;
  std::string message;
  std::vector<Path> paths;
};

inline FailureReason stopReason(const StopCondition& stop) {
  return stop.reason() == StopReason::Cancelled ? FailureReason::Cancelled : FailureReason::Timeout;
}

/// Per-solve data shared by the solvers: masks, heuristics and the background reservations.
template <class Graph>
struct Context {
  const Graph& graph;
  const Problem& problem;
  const Options& options;
  Statistics& stats;
  ReservationTable background;
  std::vector<std::vector<char>> masks;

  Context(const Graph& g, const Problem& p, const Options& o, Statistics& s)
      : graph(g), problem(p), options(o), stats(s), reverse_(reverseAdjacency(g)) {
    for (const FixedPath& path : problem.background) background.reserve(path);
    for (const Agent& agent : problem.agents) masks.push_back(maskOf(agent, graph.vertexCount()));
    dists_.resize(problem.agents.size());
  }

  /// Why a search reported `stopped`: the stop condition, or else the expansion budget.
  FailureReason stoppedReason(const StopCondition& stop) const {
    if (!stop.shouldStop() && options.maxExpansions > 0 &&
        stats.lowLevelExpansions >= options.maxExpansions) {
      return FailureReason::BudgetExhausted;
    }
    return stopReason(stop);
  }

  /// Hop distances to agent i's goal inside its mask; computed on first use, shared by the
  /// unmasked agents with the same goal.
  const std::vector<int>& distances(std::size_t i) {
    if (!dists_[i]) {
      const int goal = problem.agents[i].goal;
      if (masks[i].empty()) {
        auto& cached = byGoal_[goal];
        if (!cached) cached = std::make_shared<const std::vector<int>>(hopsToGoal(reverse_, goal, {}));
        dists_[i] = cached;
      } else {
        dists_[i] = std::make_shared<const std::vector<int>>(hopsToGoal(reverse_, goal, masks[i]));
      }
    }
    return *dists_[i];
  }

  /// `cap` > 0: at most that many expansions for this search; running out of them is a failure
  /// marked `capped`, not a stop.
  PathResult plan(std::size_t agent, const Constraints* constraints, const ReservationTable* reserved,
                  const ReservationTable* avoid, double w, const StopCondition& stop, long long cap = 0) {
    PathRequest request;
    request.constraints = constraints;
    request.reserved = reserved;
    request.avoid = avoid;
    request.suboptimality = w;
    request.horizon = options.horizon;
    if (options.maxExpansions > 0) {
      request.maxExpansions = options.maxExpansions - stats.lowLevelExpansions;
      if (request.maxExpansions <= 0) {
        PathResult spent;
        spent.stopped = true;
        return spent;
      }
    }
    const bool capBinds = cap > 0 && (request.maxExpansions <= 0 || cap < request.maxExpansions);
    if (capBinds) request.maxExpansions = cap;
    PathResult result =
        searchPath(graph, problem.agents[agent], masks[agent], distances(agent), request, stop);
    ++stats.lowLevelSearches;
    stats.lowLevelExpansions += result.expansions;
    if (capBinds && result.stopped && !result.found && result.expansions >= cap && !stop.shouldStop()) {
      result.stopped = false;
      result.capped = true;
    }
    return result;
  }

 private:
  std::vector<std::vector<int>> reverse_;
  std::vector<std::shared_ptr<const std::vector<int>>> dists_;
  std::unordered_map<int, std::shared_ptr<const std::vector<int>>> byGoal_;  // unmasked agents
};

/// Problems that no solver can solve, found without searching. Empty when none is found.
template <class Graph>
Attempt precheck(Context<Graph>& ctx, const StopCondition& stop) {
  Attempt a;
  const Graph& graph = ctx.graph;
  const Problem& problem = ctx.problem;
  const int n = graph.vertexCount();
  const auto fail = [&a](FailureReason reason, std::string message) {
    a.reason = reason;
    a.proven = true;
    a.message = std::move(message);
    return a;
  };
  const auto inRange = [n](int v) { return v >= 0 && v < n; };
  for (std::size_t i = 0; i < problem.agents.size(); ++i) {
    const Agent& agent = problem.agents[i];
    const std::string who = "agent " + std::to_string(i);
    if (!inRange(agent.start) || !inRange(agent.goal))
      return fail(FailureReason::InvalidInput, who + ": start or goal is not a vertex");
    if (agent.startTime < 0) return fail(FailureReason::InvalidInput, who + ": negative start time");
    for (const int v : agent.allowedVertices) {
      if (!inRange(v))
        return fail(FailureReason::InvalidInput,
                    who + ": allowed vertex " + std::to_string(v) + " is not a vertex");
    }
    const auto& mask = ctx.masks[i];
    if (!mask.empty() && (mask[static_cast<std::size_t>(agent.start)] == 0 ||
                          mask[static_cast<std::size_t>(agent.goal)] == 0)) {
      return fail(FailureReason::InvalidInput, who + ": start or goal is outside its allowed vertices");
    }
  }
  for (std::size_t j = 0; j < problem.background.size(); ++j) {
    const FixedPath& path = problem.background[j];
    const std::string who = "background path " + std::to_string(j);
    if (path.vertices.empty()) return fail(FailureReason::InvalidInput, who + " is empty");
    if (path.startTime < 0) return fail(FailureReason::InvalidInput, who + ": negative start time");
    for (std::size_t k = 0; k < path.vertices.size(); ++k) {
      if (!inRange(path.vertices[k]))
        return fail(FailureReason::InvalidInput, who + ": step " + std::to_string(k) + " is not a vertex");
      if (k > 0 && !adjacent(graph, path.vertices[k - 1], path.vertices[k])) {
        return fail(FailureReason::InvalidInput,
                    who + ": step " + std::to_string(k) + " is not a move along an edge");
      }
    }
  }
  // Agents that appear in one vertex at one step, or rest at one goal, beyond its capacity.
  std::unordered_map<std::uint64_t, int> starts;
  std::unordered_map<int, int> goals;
  for (const Agent& agent : problem.agents) {
    ++starts[vertexTimeKey(agent.start, agent.startTime)];
    ++goals[agent.goal];
  }
  for (std::size_t i = 0; i < problem.agents.size(); ++i) {
    const Agent& agent = problem.agents[i];
    const int cap = graph.capacity(agent.start);
    const int together = starts[vertexTimeKey(agent.start, agent.startTime)];
    const int others = ctx.background.occupancy(agent.start, agent.startTime);
    if (together + others > cap) {
      return fail(FailureReason::StartConflict,
                  std::to_string(together) + " agent(s) start in vertex " + std::to_string(agent.start) +
                      " at t=" + std::to_string(agent.startTime) +
                      (others > 0 ? " with " + std::to_string(others) + " background agent(s)" : "") +
                      " but its capacity is " + std::to_string(cap) + " (agent " + std::to_string(i) + ")");
    }
    const int goalCap = graph.capacity(agent.goal);
    const int resting = goals[agent.goal] + ctx.background.restingCount(agent.goal);
    if (resting > goalCap) {
      return fail(FailureReason::GoalConflict,
                  std::to_string(resting) + " agent(s) would rest in goal vertex " +
                      std::to_string(agent.goal) + " but its capacity is " + std::to_string(goalCap) +
                      " (agent " + std::to_string(i) + ")");
    }
    if (stop.shouldStop()) {
      a.reason = stopReason(stop);
      a.message = "stopped while checking the agents";
      return a;
    }
    if (ctx.distances(i)[static_cast<std::size_t>(agent.start)] < 0) {
      return fail(FailureReason::Unreachable,
                  "agent " + std::to_string(i) + " cannot reach its goal vertex " +
                      std::to_string(agent.goal) + " from vertex " + std::to_string(agent.start));
    }
  }
  return a;
}

template <class Graph>
Attempt solvePrioritized(Context<Graph>& ctx, const StopCondition& stop) {
  Attempt out;
  const std::size_t count = ctx.problem.agents.size();
  std::vector<std::size_t> order(count);
  for (std::size_t i = 0; i < count; ++i) order[i] = i;
  std::mt19937_64 rng(ctx.options.seed);
  const long long cap =
      ctx.options.prioritizedSearchCap > 0
          ? std::max(ctx.options.prioritizedSearchCap, 64LL * static_cast<long long>(ctx.graph.vertexCount()))
          : 0;
  for (int attempt = 0;; ++attempt) {
    if (stop.shouldStop()) {
      out.reason = stopReason(stop);
      out.message = "prioritized planning stopped after " + std::to_string(attempt) + " order(s)";
      return out;
    }
    ReservationTable reserved = ctx.background;
    std::vector<Path> paths(count);
    std::optional<std::size_t> failedAt;
    bool capped = false;
    for (std::size_t k = 0; k < count; ++k) {
      const std::size_t agent = order[k];
      PathResult result = ctx.plan(agent, nullptr, &reserved, nullptr, 1.0, stop, cap);
      if (result.stopped) {
        out.reason = ctx.stoppedReason(stop);
        out.message = "prioritized planning stopped after " + std::to_string(attempt) + " order(s)";
        return out;
      }
      if (!result.found) {
        failedAt = k;
        capped = result.capped;
        break;
      }
      reserved.reserve(ctx.problem.agents[agent].startTime, result.path);
      paths[agent] = std::move(result.path);
    }
    if (!failedAt) {
      out.solved = true;
      out.paths = std::move(paths);
      return out;
    }
    const std::size_t failed = order[*failedAt];
    if (*failedAt == 0 && !capped) {
      // It failed with only the background around: no order can help.
      out.reason = FailureReason::NoSolution;
      out.proven = true;
      out.message = "agent " + std::to_string(failed) + " has no path around the background paths";
      return out;
    }
    if (attempt >= ctx.options.maxRestarts) {
      out.reason = FailureReason::RestartsExhausted;
      out.message = "prioritized planning failed in " + std::to_string(attempt + 1) + " order(s)";
      return out;
    }
    ++ctx.stats.restarts;
    if (attempt % 2 == 0) {
      // The agent that failed goes first next time.
      order.erase(order.begin() + static_cast<std::ptrdiff_t>(*failedAt));
      order.insert(order.begin(), failed);
    } else {
      // Fisher-Yates with our own draws, so the order is the same with every standard library.
      for (std::size_t i = count - 1; i > 0; --i)
        std::swap(order[i], order[static_cast<std::size_t>(rng() % (i + 1))]);
    }
  }
}

/// A node of ECBS's constraint tree: one constraint on one agent (none at the root) and the
/// paths under all constraints from the root down to it.
struct EcbsNode {
  int parent = -1;
  int agent = -1;  // the agent constrained by this node (-1 at the root)
  bool edge = false;
  int from = -1;  // vertex constraint: the vertex; edge constraint: the move's tail
  int to = -1;    // edge constraint: the move's head
  int time = -1;
  std::vector<std::shared_ptr<const Path>> paths;
  std::vector<int> lowerBounds;
  int cost = 0;
  int lowerBound = 0;
  std::optional<Conflict> conflict;
};

/// The constraints on `child`'s agent: its own and those of every ancestor (from `parent` up)
/// on the same agent.
inline Constraints constraintsOf(const std::vector<EcbsNode>& tree, int parent, const EcbsNode& child) {
  Constraints constraints;
  const auto add = [&constraints](const EcbsNode& node) {
    if (node.edge) {
      constraints.forbidMove(node.from, node.to, node.time);
    } else {
      constraints.forbidVertex(node.from, node.time);
    }
  };
  add(child);
  for (int up = parent; up >= 0; up = tree[static_cast<std::size_t>(up)].parent) {
    const EcbsNode& ancestor = tree[static_cast<std::size_t>(up)];
    if (ancestor.agent == child.agent) add(ancestor);
  }
  return constraints;
}

template <class Graph>
Attempt solveEcbs(Context<Graph>& ctx, const StopCondition& stop) {
  Attempt out;
  const double w = std::max(1.0, ctx.options.suboptimality);
  const std::size_t count = ctx.problem.agents.size();
  using Node = EcbsNode;
  std::vector<Node> tree;
  HighLevelQueue queue(w);
  const auto stopped = [&](const char* where) {
    out.reason = ctx.stoppedReason(stop);
    out.message = std::string("ECBS stopped ") + where + " after " +
                  std::to_string(ctx.stats.highLevelExpanded) + " constraint-tree node(s)";
    return out;
  };

  {
    Node root;
    ReservationTable planned;  // earlier agents, to steer later ones away from them
    for (std::size_t i = 0; i < count; ++i) {
      PathResult result = ctx.plan(i, nullptr, &ctx.background, &planned, w, stop);
      if (result.stopped) return stopped("at the root");
      if (!result.found) {
        out.reason = FailureReason::NoSolution;
        out.proven = true;
        out.message = "agent " + std::to_string(i) + " has no path even alone";
        return out;
      }
      planned.reserve(ctx.problem.agents[i].startTime, result.path);
      root.cost += result.cost;
      root.lowerBound += result.lowerBound;
      root.lowerBounds.push_back(result.lowerBound);
      root.paths.push_back(std::make_shared<const Path>(std::move(result.path)));
    }
    const ConflictScan scan = scanConflicts(ctx.graph, ctx.problem, root.paths, ctx.background);
    root.conflict = scan.first;
    queue.push(0, root.lowerBound, root.cost, scan.count);
    tree.push_back(std::move(root));
    ++ctx.stats.highLevelGenerated;
  }

  while (!queue.empty()) {
    if (stop.shouldStop()) return stopped("searching");
    if (ctx.options.solver == Solver::Auto && ctx.options.ecbsMaxNodes > 0 &&
        ctx.stats.highLevelExpanded >= ctx.options.ecbsMaxNodes) {
      out.reason = FailureReason::BudgetExhausted;
      out.message =
          "ECBS gave up after " + std::to_string(ctx.stats.highLevelExpanded) + " constraint-tree node(s)";
      return out;
    }
    const int id = queue.pop();
    ++ctx.stats.highLevelExpanded;
    if (!tree[static_cast<std::size_t>(id)].conflict) {
      out.solved = true;
      for (const auto& path : tree[static_cast<std::size_t>(id)].paths) out.paths.push_back(*path);
      return out;
    }
    const Conflict conflict = *tree[static_cast<std::size_t>(id)].conflict;
    for (std::size_t branch = 0; branch < conflict.agents.size(); ++branch) {
      if (stop.shouldStop()) return stopped("searching");
      Node child;
      child.parent = id;
      child.agent = conflict.agents[branch];
      child.time = conflict.time;
      if (conflict.isEdge) {
        child.edge = true;
        child.from = branch == 0 ? conflict.vertex : conflict.vertex2;
        child.to = branch == 0 ? conflict.vertex2 : conflict.vertex;
      } else {
        child.from = conflict.vertex;
      }
      const std::size_t agent = static_cast<std::size_t>(child.agent);
      const Constraints constraints = constraintsOf(tree, id, child);
      const Node& parent = tree[static_cast<std::size_t>(id)];
      ReservationTable others;
      for (std::size_t j = 0; j < count; ++j) {
        if (j != agent) others.reserve(ctx.problem.agents[j].startTime, *parent.paths[j]);
      }
      PathResult result = ctx.plan(agent, &constraints, &ctx.background, &others, w, stop);
      if (result.stopped) return stopped("searching");
      if (!result.found) continue;
      child.paths = parent.paths;
      child.lowerBounds = parent.lowerBounds;
      child.cost = parent.cost - (static_cast<int>(parent.paths[agent]->size()) - 1) + result.cost;
      child.lowerBound = parent.lowerBound - parent.lowerBounds[agent] + result.lowerBound;
      child.lowerBounds[agent] = result.lowerBound;
      child.paths[agent] = std::make_shared<const Path>(std::move(result.path));
      const ConflictScan scan = scanConflicts(ctx.graph, ctx.problem, child.paths, ctx.background);
      child.conflict = scan.first;
      const int childId = static_cast<int>(tree.size());
      queue.push(childId, child.lowerBound, child.cost, scan.count);
      tree.push_back(std::move(child));
      ++ctx.stats.highLevelGenerated;
    }
    // Children hold their own copies; an expanded node keeps only its constraint.
    Node& done = tree[static_cast<std::size_t>(id)];
    done.paths = {};
    done.lowerBounds = {};
  }
  out.reason = FailureReason::NoSolution;
  out.proven = true;
  out.message = "ECBS exhausted the constraint tree: no solution";
  return out;
}

}  // namespace cipher::mapf::detail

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

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <queue>
#include <random>
#include <set>
#include <string>
#include <tuple>
#include <type_traits>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

#include "cipher/planning/stop_condition.hpp"

namespace cipher::mapf {

/// Vertices of one agent, index = time step since the agent's start time.
using Path = std::vector<int>;

struct Agent {
  int start = 0;
  int goal = 0;
  int startTime = 0;  ///< the agent is absent before this step
  /// The vertices this agent may use (a sub-graph for local re-solving). Empty = the whole graph.
  std::vector<int> allowedVertices;
};

/// A fixed schedule of an agent outside the problem: vertices[k] is its vertex at startTime + k.
struct FixedPath {
  int startTime = 0;
  std::vector<int> vertices;
  bool restsAtEnd = true;  ///< stays at its last vertex for ever; false = leaves after it
};

struct Problem {
  std::vector<Agent> agents;
  std::vector<FixedPath> background;
};

enum class Solver {
  Auto,         ///< ECBS within part of the budget, then prioritized planning
  Ecbs,         ///< bounded-suboptimal CBS with focal search; suboptimality 1 is optimal CBS
  Prioritized,  ///< agents one after another, with reordering restarts
};

enum class FailureReason {
  None,
  InvalidInput,       ///< a vertex out of range, a start or goal outside the allowed vertices, ...
  StartConflict,      ///< more agents start in a vertex at one step than its capacity
  GoalConflict,       ///< more agents would rest at a goal vertex than its capacity
  Unreachable,        ///< a goal cannot be reached from its start at all
  NoSolution,         ///< the search space (within the horizon) holds no solution
  RestartsExhausted,  ///< prioritized planning failed in every order it tried
  Timeout,
  Cancelled,
  BudgetExhausted,  ///< Options::maxExpansions low-level expansions were spent
  InvalidSolution,  ///< internal error: a solver produced paths the checker rejects
};

const char* toString(Solver solver);
const char* toString(FailureReason reason);

struct Options {
  Solver solver = Solver::Auto;
  double suboptimality = 1.5;  ///< ECBS bound w >= 1 on sum of costs
  double ecbsShare = 0.5;      ///< Auto: share of the remaining time given to ECBS
  int maxRestarts = 1000;      ///< prioritized planning: reorderings after the first order fails
  /// Latest time step a path may use. 0 = automatic: each single-agent search gets a horizon
  /// long enough to be complete (last time anything around it changes + vertex count).
  int horizon = 0;
  std::uint64_t seed = 0;  ///< seeds the restart reorderings (std::mt19937_64)
  /// Low-level expansions (summed over every single-agent search of the solve) before it gives
  /// up with BudgetExhausted; 0 = no limit. A count, not a time: the same answer on every machine.
  long long maxExpansions = 0;
  /// Auto: ECBS constraint-tree nodes expanded before prioritized planning takes over; 0 = no
  /// limit (only the time share). A count: the same hand-over on every machine.
  long long ecbsMaxNodes = 0;
  /// Prioritized planning: expansions one agent's search may use before the order counts as
  /// failed (and is changed): this many or 64 per vertex, whichever is more; 0 = no cap (each
  /// search complete). A failing search is otherwise exhaustive up to its horizon (last change +
  /// vertex count): on a 3400-cell graph with 1000 agents one such search took 9.3 million
  /// states, three quarters of the whole solve, where no successful search needed 22000.
  long long prioritizedSearchCap = 100000;
};

struct Statistics {
  long long highLevelExpanded = 0;   ///< ECBS constraint-tree nodes expanded
  long long highLevelGenerated = 0;  ///< ECBS constraint-tree nodes generated
  long long lowLevelSearches = 0;
  long long lowLevelExpansions = 0;
  int restarts = 0;  ///< prioritized planning reorderings
  double seconds = 0.0;
  std::optional<Solver> solvedBy;  ///< the solver whose answer was returned
};

struct Result {
  bool solved = false;
  FailureReason reason = FailureReason::None;
  std::string message;      ///< why not solved (empty when solved)
  std::vector<Path> paths;  ///< one per agent, from its start time; empty when not solved
  int sumOfCosts = 0;       ///< sum of (path length - 1): steps until each agent's final arrival
  int makespan = 0;         ///< latest absolute step at which an agent arrives for good
  Statistics stats;
};

/// Outcome of checkSolution: valid, or the first rule broken.
struct SolutionCheck {
  bool valid = true;
  std::string error;
  explicit operator bool() const { return valid; }
};

namespace detail {

/// Whether G models the Graph concept above.
template <class G, class = void>
struct IsGraph : std::false_type {};
template <class G>
struct IsGraph<G, std::void_t<decltype(std::declval<const G&>().vertexCount()),
                              decltype(std::declval<const G&>().neighbours(0)),
                              decltype(std::declval<const G&>().capacity(0))>>
    : std::bool_constant<
          std::is_convertible_v<decltype(std::declval<const G&>().vertexCount()), int> &&
          std::is_convertible_v<decltype(std::declval<const G&>().neighbours(0)), const std::vector<int>&> &&
          std::is_convertible_v<decltype(std::declval<const G&>().capacity(0)), int>> {};

inline std::uint64_t vertexTimeKey(int vertex, int time) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(time)) << 32) |
         static_cast<std::uint64_t>(static_cast<std::uint32_t>(vertex));
}

struct MoveKey {
  int from;
  int to;
  int time;
  bool operator==(const MoveKey& other) const {
    return from == other.from && to == other.to && time == other.time;
  }
};

struct MoveKeyHash {
  std::size_t operator()(const MoveKey& key) const noexcept {
    std::uint64_t h = static_cast<std::uint32_t>(key.from);
    h = h * 0x9E3779B97F4A7C15ULL + static_cast<std::uint32_t>(key.to);
    h = h * 0x9E3779B97F4A7C15ULL + static_cast<std::uint32_t>(key.time);
    h ^= h >> 31;
    return static_cast<std::size_t>(h);
  }
};

}  // namespace detail

/// Hard constraints on one agent (what CBS branches add): not at a vertex at a step, not along a
/// move from `from` at `time` to `to` at `time + 1`.
class Constraints {
 public:
  void forbidVertex(int vertex, int time);
  void forbidMove(int from, int to, int time);
  bool vertexForbidden(int vertex, int time) const;
  bool moveForbidden(int from, int to, int time) const;
  /// Latest step at which `vertex` is forbidden, -1 if never.
  int lastForbiddenTime(int vertex) const;
  /// Latest step any constraint affects, -1 if none.
  int latestTime() const { return latest_; }
  bool empty() const { return vertices_.empty() && moves_.empty(); }

 private:
  std::unordered_set<std::uint64_t> vertices_;
  std::unordered_set<detail::MoveKey, detail::MoveKeyHash> moves_;
  std::unordered_map<int, int> lastAt_;
  int latest_ = -1;
};

/// Occupancy counts per (vertex, step) of paths that are already fixed, and the moves they make.
/// An agent that rests at its last vertex counts there for every later step.
class ReservationTable {
 public:
  void reserve(int startTime, const Path& vertices, bool restsAtEnd = true);
  void reserve(const FixedPath& path) { reserve(path.startTime, path.vertices, path.restsAtEnd); }

  /// How many reserved agents are in `vertex` at `time`.
  int occupancy(int vertex, int time) const;
  /// Whether a reserved agent moves from `from` at `time` to `to` at `time + 1`.
  bool moveTaken(int from, int to, int time) const;
  /// Agents that rest at `vertex` for ever (from some step on).
  int restingCount(int vertex) const;
  /// Latest step at which occupancy(vertex, t) >= count; -1 if none. Callers first check
  /// restingCount(vertex) < count (otherwise it holds for ever).
  int lastTimeAtLeast(int vertex, int count) const;
  /// Number of steps t > after with occupancy(vertex, t) >= count, plus one if that holds for ever.
  int futureOverloads(int vertex, int after, int count) const;
  /// Latest step at which the table changes (-1 when empty): after it everything is static.
  int latestTime() const { return latest_; }
  bool empty() const { return latest_ < 0; }

 private:
  int restingAt(int vertex, int time) const;
  int transientAt(std::size_t slot, int time) const;

  // Per vertex, sorted by step: the searches look a vertex up at one step at a time, so a short
  // sorted list per vertex answers without hashing.
  struct Visits {
    std::vector<int> restFrom;                   ///< steps from which agents rest here
    std::vector<std::pair<int, int>> transient;  ///< (step, count), resting excluded
    std::vector<std::pair<int, int>> movesOut;   ///< (step, head) of every move leaving here
  };
  std::vector<Visits> visits_;
  int latest_ = -1;
};

/// What a single-agent space-time search must respect and prefer.
struct PathRequest {
  const Constraints* constraints = nullptr;    ///< hard, per agent
  const ReservationTable* reserved = nullptr;  ///< hard: capacity and moves used by others
  const ReservationTable* avoid = nullptr;     ///< soft: conflicts counted by the focal heuristic
  double suboptimality = 1.0;                  ///< focal bound w: cost <= w * optimal
  int horizon = 0;                             ///< latest step; 0 = automatic (complete)
  long long maxExpansions = 0;                 ///< stop (as if stopped) after this many; 0 = no limit
};

struct PathResult {
  bool found = false;
  bool stopped = false;  ///< the stop condition fired, or the expansion budget ran out
  bool capped = false;   ///< not found within the per-search cap (no proof that none exists)
  Path path;
  int cost = 0;        ///< path.size() - 1
  int lowerBound = 0;  ///< proven lower bound on the optimal cost (min f of the open list)
  int conflicts = 0;   ///< soft conflicts along the path (against `avoid`)
  long long expansions = 0;
};

namespace detail {

/// BFS hop distance from every vertex to `goal` over the reversed graph, inside `mask` (empty =
/// all); -1 where the goal cannot be reached.
std::vector<int> hopsToGoal(const std::vector<std::vector<int>>& reverse, int goal,
                            const std::vector<char>& mask);

template <class Graph>
std::vector<std::vector<int>> reverseAdjacency(const Graph& graph) {
  const int n = graph.vertexCount();
  std::vector<std::vector<int>> reverse(static_cast<std::size_t>(std::max(n, 0)));
  for (int v = 0; v < n; ++v) {
    for (const int w : graph.neighbours(v)) {
      if (w >= 0 && w < n && w != v) reverse[static_cast<std::size_t>(w)].push_back(v);
    }
  }
  return reverse;
}

inline std::vector<char> maskOf(const Agent& agent, int vertexCount) {
  std::vector<char> mask;
  if (agent.allowedVertices.empty()) return mask;
  mask.assign(static_cast<std::size_t>(vertexCount), 0);
  for (const int v : agent.allowedVertices) {
    if (v >= 0 && v < vertexCount) mask[static_cast<std::size_t>(v)] = 1;
  }
  return mask;
}

template <class Graph>
bool adjacent(const Graph& graph, int from, int to) {
  if (from == to) return true;
  const auto& next = graph.neighbours(from);
  return std::find(next.begin(), next.end(), to) != next.end();
}

/// Space-time focal search (A* when suboptimality is 1) for one agent. States are (vertex, step);
/// a separate "resting" state at the goal is terminal once the agent may stay there for ever.
/// Open nodes are bucketed by f (the heuristic is consistent, so the minimum f never decreases);
/// the focal list is a heap ordered by soft conflicts, then f, then depth.
template <class Graph>
PathResult searchPath(const Graph& graph, const Agent& agent, const std::vector<char>& mask,
                      const std::vector<int>& dist, const PathRequest& request, const StopCondition& stop) {
  PathResult out;
  const int n = graph.vertexCount();
  const Constraints* cons =
      (request.constraints != nullptr && !request.constraints->empty()) ? request.constraints : nullptr;
  const ReservationTable* hard =
      (request.reserved != nullptr && !request.reserved->empty()) ? request.reserved : nullptr;
  const ReservationTable* soft =
      (request.avoid != nullptr && !request.avoid->empty()) ? request.avoid : nullptr;
  const int start = agent.start;
  const int goal = agent.goal;
  const int t0 = agent.startTime;
  if (start < 0 || start >= n || goal < 0 || goal >= n || t0 < 0) return out;
  if (dist.size() != static_cast<std::size_t>(n)) return out;

  const auto at = [](const std::vector<int>& values, int v) { return values[static_cast<std::size_t>(v)]; };
  const auto allowed = [&mask](int v) { return mask.empty() || mask[static_cast<std::size_t>(v)] != 0; };
  const auto isFree = [&](int v, int t) {
    if (cons != nullptr && cons->vertexForbidden(v, t)) return false;
    const int used = hard != nullptr ? hard->occupancy(v, t) : 0;
    return used < graph.capacity(v);
  };
  if (!allowed(start) || !allowed(goal) || at(dist, start) < 0 || !isFree(start, t0)) return out;

  // The earliest step from which the agent may stay at its goal for ever.
  const int goalCapacity = graph.capacity(goal);
  int blockedUntil = -1;
  if (cons != nullptr) blockedUntil = std::max(blockedUntil, cons->lastForbiddenTime(goal));
  if (hard != nullptr) {
    if (hard->restingCount(goal) >= goalCapacity) return out;
    blockedUntil = std::max(blockedUntil, hard->lastTimeAtLeast(goal, goalCapacity));
  }
  if (goalCapacity < 1) return out;
  const int restFrom = std::max(t0, blockedUntil + 1);

  // After `changesUntil` nothing around the agent changes, so a shortest path from wherever it is
  // then needs fewer than n more steps: this horizon keeps the search complete.
  int changesUntil = restFrom;
  if (cons != nullptr) changesUntil = std::max(changesUntil, cons->latestTime());
  if (hard != nullptr) changesUntil = std::max(changesUntil, hard->latestTime());
  int horizon = changesUntil + n + 1;
  if (request.horizon > 0) horizon = std::min(horizon, request.horizon);
  if (restFrom > horizon) return out;

  const int roomAtGoal = goalCapacity - (hard != nullptr ? hard->restingCount(goal) : 0);
  const auto softVertex = [&](int v, int t) {
    if (soft == nullptr) return 0;
    const int room = graph.capacity(v) - (hard != nullptr ? hard->occupancy(v, t) : 0);
    return soft->occupancy(v, t) >= room ? 1 : 0;
  };
  const auto softTail = [&](int t) {
    return soft != nullptr ? soft->futureOverloads(goal, t, roomAtGoal) : 0;
  };

  struct Node {
    int vertex;
    int time;
    int parent;
    int conflicts;
    int f;
    bool terminal;
    bool closed;
    bool queued;  // in the focal heap (its f is within the focal bound)
  };
  struct Entry {
    int conflicts;
    int f;
    int time;
    int terminal;
    int id;
  };
  struct EntryWorse {
    bool operator()(const Entry& a, const Entry& b) const {
      return std::make_tuple(a.conflicts, a.f, -a.time, -a.terminal, a.id) >
             std::make_tuple(b.conflicts, b.f, -b.time, -b.terminal, b.id);
    }
  };

  std::vector<Node> nodes;
  nodes.reserve(1024);
  std::unordered_map<std::uint64_t, int> index;
  index.reserve(2048);
  std::priority_queue<Entry, std::vector<Entry>, EntryWorse> focal;
  std::vector<std::vector<int>> pending;  // by f - fBase: open nodes not yet in the focal heap
  std::vector<int> live;                  // by f - fBase: open nodes
  long long liveTotal = 0;
  int movedUpTo = -1;  // buckets up to this index are in the focal heap
  const int fBase = std::max(at(dist, start), restFrom - t0);
  const double w = std::max(1.0, request.suboptimality);

  const auto entryOf = [](const Node& node, int id) {
    return Entry{node.conflicts, node.f, node.time, node.terminal ? 1 : 0, id};
  };
  const auto addNode = [&](int v, int t, bool terminal, int conflicts, int f, int parent) {
    const std::uint64_t key = (static_cast<std::uint64_t>(vertexTimeKey(v, t)) << 1) | (terminal ? 1U : 0U);
    const auto found = index.find(key);
    if (found != index.end()) {
      Node& old = nodes[static_cast<std::size_t>(found->second)];
      if (old.closed || conflicts >= old.conflicts) return;
      old.conflicts = conflicts;
      old.parent = parent;
      if (old.queued) focal.push(entryOf(old, found->second));
      return;
    }
    const int id = static_cast<int>(nodes.size());
    nodes.push_back(Node{v, t, parent, conflicts, f, terminal, false, false});
    index.emplace(key, id);
    const std::size_t bucket = static_cast<std::size_t>(f - fBase);
    if (bucket >= live.size()) {
      live.resize(bucket + 1, 0);
      pending.resize(bucket + 1);
    }
    ++live[bucket];
    ++liveTotal;
    if (static_cast<int>(bucket) <= movedUpTo) {
      nodes.back().queued = true;
      focal.push(entryOf(nodes.back(), id));
    } else {
      pending[bucket].push_back(id);
    }
  };

  const int startConflicts = softVertex(start, t0);
  addNode(start, t0, false, startConflicts, fBase, -1);
  if (start == goal && t0 >= restFrom) addNode(goal, t0, true, startConflicts + softTail(t0), 0, -1);

  std::size_t fminIndex = 0;
  while (liveTotal > 0) {
    if (stop.shouldStop()) {
      out.stopped = true;
      return out;
    }
    while (live[fminIndex] == 0) ++fminIndex;
    const int fmin = fBase + static_cast<int>(fminIndex);
    const int bound = static_cast<int>(std::floor(w * fmin + 1e-9)) - fBase;
    for (int b = movedUpTo + 1; b <= bound && b < static_cast<int>(pending.size()); ++b) {
      for (const int id : pending[static_cast<std::size_t>(b)]) {
        Node& node = nodes[static_cast<std::size_t>(id)];
        node.queued = true;
        focal.push(entryOf(node, id));
      }
      pending[static_cast<std::size_t>(b)].clear();
      pending[static_cast<std::size_t>(b)].shrink_to_fit();
    }
    movedUpTo = std::max(movedUpTo, bound);

    int current = -1;
    while (!focal.empty()) {
      const Entry top = focal.top();
      focal.pop();
      const Node& candidate = nodes[static_cast<std::size_t>(top.id)];
      if (candidate.closed || candidate.conflicts != top.conflicts) continue;  // stale entry
      current = top.id;
      break;
    }
    if (current < 0) break;  // cannot happen: the minimum-f nodes are always queued
    Node& popped = nodes[static_cast<std::size_t>(current)];
    popped.closed = true;
    --live[static_cast<std::size_t>(popped.f - fBase)];
    --liveTotal;
    const Node node = popped;  // copy: `nodes` may grow below

    if (node.terminal) {
      for (int id = current; id >= 0; id = nodes[static_cast<std::size_t>(id)].parent) {
        out.path.push_back(nodes[static_cast<std::size_t>(id)].vertex);
      }
      std::reverse(out.path.begin(), out.path.end());
      // Trailing waits at the goal are part of resting there: same occupancy, lower cost.
      while (out.path.size() >= 2 && out.path[out.path.size() - 2] == goal) out.path.pop_back();
      out.found = true;
      out.cost = static_cast<int>(out.path.size()) - 1;
      out.lowerBound = std::min(fmin, out.cost);
      out.conflicts = node.conflicts;
      return out;
    }

    ++out.expansions;
    if (request.maxExpansions > 0 && out.expansions >= request.maxExpansions) {
      out.stopped = true;
      return out;
    }
    const int t1 = node.time + 1;
    if (t1 > horizon) continue;
    const auto consider = [&](int v) {
      if (v < 0 || v >= n || !allowed(v) || at(dist, v) < 0) return;
      if (!isFree(v, t1)) return;
      int conflicts = node.conflicts + softVertex(v, t1);
      if (v != node.vertex) {
        if (cons != nullptr && cons->moveForbidden(node.vertex, v, node.time)) return;
        if (hard != nullptr && hard->moveTaken(v, node.vertex, node.time)) return;
        if (soft != nullptr && soft->moveTaken(v, node.vertex, node.time)) ++conflicts;
      }
      const int g = t1 - t0;
      addNode(v, t1, false, conflicts, g + std::max(at(dist, v), restFrom - t1), current);
      if (v == goal && t1 >= restFrom) addNode(goal, t1, true, conflicts + softTail(t1), g, current);
    };
    consider(node.vertex);
    for (const int v : graph.neighbours(node.vertex)) {
      if (v != node.vertex) consider(v);
    }
  }
  return out;
}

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

template <class Graph>
Attempt solveEcbs(Context<Graph>& ctx, const StopCondition& stop) {
  Attempt out;
  const double w = std::max(1.0, ctx.options.suboptimality);
  const std::size_t count = ctx.problem.agents.size();
  struct Node {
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
      Constraints constraints;
      const auto add = [&constraints](const Node& node) {
        if (node.edge) {
          constraints.forbidMove(node.from, node.to, node.time);
        } else {
          constraints.forbidVertex(node.from, node.time);
        }
      };
      add(child);
      for (int up = id; up >= 0; up = tree[static_cast<std::size_t>(up)].parent) {
        const Node& ancestor = tree[static_cast<std::size_t>(up)];
        if (ancestor.agent == child.agent) add(ancestor);
      }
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

}  // namespace detail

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

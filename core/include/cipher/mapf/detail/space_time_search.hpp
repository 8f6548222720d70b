#pragma once

// Internal to core/mapf (included by mapf.hpp): the single-agent space-time focal search.

#include "cipher/mapf/mapf_types.hpp"

namespace cipher::mapf {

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

/// The open and focal lists of searchPath: nodes by (vertex, step, terminal), open nodes
/// bucketed by f (the heuristic is consistent, so the minimum f never decreases), the focal list a
/// heap of the open nodes within `w` times the minimum f, ordered by soft conflicts, then f, then
/// depth. A node reached again with fewer conflicts is updated in place (and queued again).
class FocalLists {
 public:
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

  FocalLists(int fBase, double w) : fBase_(fBase), w_(w) {
    nodes_.reserve(1024);
    index_.reserve(2048);
  }

  bool empty() const { return liveTotal_ == 0; }
  const Node& node(int id) const { return nodes_[static_cast<std::size_t>(id)]; }

  void add(int v, int t, bool terminal, int conflicts, int f, int parent) {
    const std::uint64_t key = (static_cast<std::uint64_t>(vertexTimeKey(v, t)) << 1) | (terminal ? 1U : 0U);
    const auto found = index_.find(key);
    if (found != index_.end()) {
      Node& old = nodes_[static_cast<std::size_t>(found->second)];
      if (old.closed || conflicts >= old.conflicts) return;
      old.conflicts = conflicts;
      old.parent = parent;
      if (old.queued) focal_.push(entryOf(old, found->second));
      return;
    }
    const int id = static_cast<int>(nodes_.size());
    nodes_.push_back(Node{v, t, parent, conflicts, f, terminal, false, false});
    index_.emplace(key, id);
    const std::size_t bucket = static_cast<std::size_t>(f - fBase_);
    if (bucket >= live_.size()) {
      live_.resize(bucket + 1, 0);
      pending_.resize(bucket + 1);
    }
    ++live_[bucket];
    ++liveTotal_;
    if (static_cast<int>(bucket) <= movedUpTo_) {
      nodes_.back().queued = true;
      focal_.push(entryOf(nodes_.back(), id));
    } else {
      pending_[bucket].push_back(id);
    }
  }

  /// Closes and returns the best focal node (-1 if none, which cannot happen while not empty:
  /// the minimum-f nodes are always queued); `fmin` is the smallest f of the open nodes then.
  int pop(int& fmin) {
    while (live_[fminIndex_] == 0) ++fminIndex_;
    fmin = fBase_ + static_cast<int>(fminIndex_);
    const int bound = static_cast<int>(std::floor(w_ * fmin + 1e-9)) - fBase_;
    for (int b = movedUpTo_ + 1; b <= bound && b < static_cast<int>(pending_.size()); ++b) {
      for (const int id : pending_[static_cast<std::size_t>(b)]) {
        Node& node = nodes_[static_cast<std::size_t>(id)];
        node.queued = true;
        focal_.push(entryOf(node, id));
      }
      pending_[static_cast<std::size_t>(b)].clear();
      pending_[static_cast<std::size_t>(b)].shrink_to_fit();
    }
    movedUpTo_ = std::max(movedUpTo_, bound);
    int current = -1;
    while (!focal_.empty()) {
      const Entry top = focal_.top();
      focal_.pop();
      const Node& candidate = nodes_[static_cast<std::size_t>(top.id)];
      if (candidate.closed || candidate.conflicts != top.conflicts) continue;  // stale entry
      current = top.id;
      break;
    }
    if (current < 0) return current;
    Node& popped = nodes_[static_cast<std::size_t>(current)];
    popped.closed = true;
    --live_[static_cast<std::size_t>(popped.f - fBase_)];
    --liveTotal_;
    return current;
  }

  /// The vertices from the root to node `id`.
  Path pathTo(int id) const {
    Path path;
    for (; id >= 0; id = nodes_[static_cast<std::size_t>(id)].parent) {
      path.push_back(nodes_[static_cast<std::size_t>(id)].vertex);
    }
    std::reverse(path.begin(), path.end());
    return path;
  }

 private:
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
  static Entry entryOf(const Node& node, int id) {
    return Entry{node.conflicts, node.f, node.time, node.terminal ? 1 : 0, id};
  }

  std::vector<Node> nodes_;
  std::unordered_map<std::uint64_t, int> index_;
  std::priority_queue<Entry, std::vector<Entry>, EntryWorse> focal_;
  std::vector<std::vector<int>> pending_;  // by f - fBase: open nodes not yet in the focal heap
  std::vector<int> live_;                  // by f - fBase: open nodes
  long long liveTotal_ = 0;
  int movedUpTo_ = -1;  // buckets up to this index are in the focal heap
  std::size_t fminIndex_ = 0;
  int fBase_;
  double w_;
};

/// When an agent may rest at its goal for ever (`restFrom`, the earliest step) and how far in
/// time its search looks (`horizon`); nothing when it can never rest there within the horizon.
struct GoalTiming {
  int restFrom = 0;
  int horizon = 0;
};

template <class Graph>
std::optional<GoalTiming> goalTiming(const Graph& graph, const Agent& agent, const Constraints* cons,
                                     const ReservationTable* hard, int requestHorizon) {
  const int goal = agent.goal;
  const int goalCapacity = graph.capacity(goal);
  int blockedUntil = -1;
  if (cons != nullptr) blockedUntil = std::max(blockedUntil, cons->lastForbiddenTime(goal));
  if (hard != nullptr) {
    if (hard->restingCount(goal) >= goalCapacity) return std::nullopt;
    blockedUntil = std::max(blockedUntil, hard->lastTimeAtLeast(goal, goalCapacity));
  }
  if (goalCapacity < 1) return std::nullopt;
  GoalTiming timing;
  timing.restFrom = std::max(agent.startTime, blockedUntil + 1);
  // After `changesUntil` nothing around the agent changes, so a shortest path from wherever it is
  // then needs fewer than n more steps: this horizon keeps the search complete.
  int changesUntil = timing.restFrom;
  if (cons != nullptr) changesUntil = std::max(changesUntil, cons->latestTime());
  if (hard != nullptr) changesUntil = std::max(changesUntil, hard->latestTime());
  timing.horizon = changesUntil + graph.vertexCount() + 1;
  if (requestHorizon > 0) timing.horizon = std::min(timing.horizon, requestHorizon);
  if (timing.restFrom > timing.horizon) return std::nullopt;
  return timing;
}

/// Space-time focal search (A* when suboptimality is 1) for one agent. States are (vertex, step);
/// a separate "resting" state at the goal is terminal once the agent may stay there for ever.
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
  const std::optional<GoalTiming> timing = goalTiming(graph, agent, cons, hard, request.horizon);
  if (!timing) return out;
  const int restFrom = timing->restFrom;
  const int horizon = timing->horizon;

  const int roomAtGoal = graph.capacity(goal) - (hard != nullptr ? hard->restingCount(goal) : 0);
  const auto softVertex = [&](int v, int t) {
    if (soft == nullptr) return 0;
    const int room = graph.capacity(v) - (hard != nullptr ? hard->occupancy(v, t) : 0);
    return soft->occupancy(v, t) >= room ? 1 : 0;
  };
  const auto softTail = [&](int t) {
    return soft != nullptr ? soft->futureOverloads(goal, t, roomAtGoal) : 0;
  };

  const int fBase = std::max(at(dist, start), restFrom - t0);
  FocalLists lists(fBase, std::max(1.0, request.suboptimality));
  const int startConflicts = softVertex(start, t0);
  lists.add(start, t0, false, startConflicts, fBase, -1);
  if (start == goal && t0 >= restFrom) lists.add(goal, t0, true, startConflicts + softTail(t0), 0, -1);

  while (!lists.empty()) {
    if (stop.shouldStop()) {
      out.stopped = true;
      return out;
    }
    int fmin = 0;
    const int current = lists.pop(fmin);
    if (current < 0) break;
    const FocalLists::Node node = lists.node(current);  // copy: the lists may grow below

    if (node.terminal) {
      out.path = lists.pathTo(current);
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
      lists.add(v, t1, false, conflicts, g + std::max(at(dist, v), restFrom - t1), current);
      if (v == goal && t1 >= restFrom) lists.add(goal, t1, true, conflicts + softTail(t1), g, current);
    };
    consider(node.vertex);
    for (const int v : graph.neighbours(node.vertex)) {
      if (v != node.vertex) consider(v);
    }
  }
  return out;
}

}  // namespace detail
}  // namespace cipher::mapf

#include "cipher/mapf/mapf.hpp"

#include <deque>
#include <iterator>

namespace cipher::mapf {

const char* toString(Solver solver) {
  switch (solver) {
    case Solver::Auto:
      return "auto";
    case Solver::Ecbs:
      return "ecbs";
    case Solver::Prioritized:
      return "prioritized";
  }
  return "unknown";
}

const char* toString(FailureReason reason) {
  switch (reason) {
    case FailureReason::None:
      return "none";
    case FailureReason::InvalidInput:
      return "invalid input";
    case FailureReason::StartConflict:
      return "start conflict";
    case FailureReason::GoalConflict:
      return "goal conflict";
    case FailureReason::Unreachable:
      return "unreachable goal";
    case FailureReason::NoSolution:
      return "no solution";
    case FailureReason::RestartsExhausted:
      return "restarts exhausted";
    case FailureReason::Timeout:
      return "timeout";
    case FailureReason::Cancelled:
      return "cancelled";
    case FailureReason::BudgetExhausted:
      return "expansion budget exhausted";
    case FailureReason::InvalidSolution:
      return "invalid solution";
  }
  return "unknown";
}

// ---------------------------------------------------------------------------------------------
// Constraints

void Constraints::forbidVertex(int vertex, int time) {
  vertices_.insert(detail::vertexTimeKey(vertex, time));
  auto [it, inserted] = lastAt_.emplace(vertex, time);
  if (!inserted) it->second = std::max(it->second, time);
  latest_ = std::max(latest_, time);
}

void Constraints::forbidMove(int from, int to, int time) {
  moves_.insert(detail::MoveKey{from, to, time});
  latest_ = std::max(latest_, time + 1);
}

bool Constraints::vertexForbidden(int vertex, int time) const {
  return !vertices_.empty() && vertices_.count(detail::vertexTimeKey(vertex, time)) > 0;
}

bool Constraints::moveForbidden(int from, int to, int time) const {
  return !moves_.empty() && moves_.count(detail::MoveKey{from, to, time}) > 0;
}

int Constraints::lastForbiddenTime(int vertex) const {
  const auto it = lastAt_.find(vertex);
  return it == lastAt_.end() ? -1 : it->second;
}

// ---------------------------------------------------------------------------------------------
// ReservationTable

void ReservationTable::reserve(int startTime, const Path& vertices, bool restsAtEnd) {
  if (vertices.empty()) return;
  const std::size_t count = vertices.size();
  const std::size_t transientCount = restsAtEnd ? count - 1 : count;
  for (std::size_t k = 0; k < count; ++k) {
    const int v = vertices[k];
    if (v < 0) continue;
    const int t = startTime + static_cast<int>(k);
    const std::size_t slot = static_cast<std::size_t>(v);
    if (slot >= restFrom_.size()) {
      restFrom_.resize(slot + 1);
      transientTimes_.resize(slot + 1);
    }
    if (k < transientCount) {
      ++transient_[detail::vertexTimeKey(v, t)];
      auto& times = transientTimes_[slot];
      const auto at = std::lower_bound(times.begin(), times.end(), t);
      if (at == times.end() || *at != t) times.insert(at, t);
    } else {
      restFrom_[slot].push_back(t);
    }
    if (k + 1 < count && vertices[k + 1] != v) ++moves_[detail::MoveKey{v, vertices[k + 1], t}];
    latest_ = std::max(latest_, t);
  }
}

int ReservationTable::restingAt(int vertex, int time) const {
  const std::size_t slot = static_cast<std::size_t>(vertex);
  if (vertex < 0 || slot >= restFrom_.size()) return 0;
  int resting = 0;
  for (const int from : restFrom_[slot]) resting += from <= time ? 1 : 0;
  return resting;
}

int ReservationTable::occupancy(int vertex, int time) const {
  if (latest_ < 0) return 0;
  int count = restingAt(vertex, time);
  if (!transient_.empty()) {
    const auto it = transient_.find(detail::vertexTimeKey(vertex, time));
    if (it != transient_.end()) count += it->second;
  }
  return count;
}

bool ReservationTable::moveTaken(int from, int to, int time) const {
  return !moves_.empty() && moves_.count(detail::MoveKey{from, to, time}) > 0;
}

int ReservationTable::restingCount(int vertex) const {
  const std::size_t slot = static_cast<std::size_t>(vertex);
  if (vertex < 0 || slot >= restFrom_.size()) return 0;
  return static_cast<int>(restFrom_[slot].size());
}

int ReservationTable::lastTimeAtLeast(int vertex, int count) const {
  const std::size_t slot = static_cast<std::size_t>(vertex);
  if (vertex < 0 || slot >= transientTimes_.size()) return -1;
  if (count <= 0) return std::numeric_limits<int>::max();
  // Between transient steps the occupancy is the resting count, below `count` by precondition.
  const auto& times = transientTimes_[slot];
  for (auto it = times.rbegin(); it != times.rend(); ++it) {
    if (occupancy(vertex, *it) >= count) return *it;
  }
  return -1;
}

int ReservationTable::futureOverloads(int vertex, int after, int count) const {
  const std::size_t slot = static_cast<std::size_t>(vertex);
  if (vertex < 0 || slot >= transientTimes_.size()) return 0;
  if (restingCount(vertex) >= count) return 1 + static_cast<int>(transientTimes_[slot].size());
  const auto& times = transientTimes_[slot];
  int overloads = 0;
  for (auto it = std::upper_bound(times.begin(), times.end(), after); it != times.end(); ++it) {
    overloads += occupancy(vertex, *it) >= count ? 1 : 0;
  }
  return overloads;
}

namespace detail {

std::vector<int> hopsToGoal(const std::vector<std::vector<int>>& reverse, int goal,
                            const std::vector<char>& mask) {
  const std::size_t n = reverse.size();
  std::vector<int> dist(n, -1);
  const auto allowed = [&mask](std::size_t v) { return mask.empty() || mask[v] != 0; };
  if (goal < 0 || static_cast<std::size_t>(goal) >= n || !allowed(static_cast<std::size_t>(goal)))
    return dist;
  std::deque<int> frontier;
  dist[static_cast<std::size_t>(goal)] = 0;
  frontier.push_back(goal);
  while (!frontier.empty()) {
    const int v = frontier.front();
    frontier.pop_front();
    const int next = dist[static_cast<std::size_t>(v)] + 1;
    for (const int u : reverse[static_cast<std::size_t>(v)]) {
      const std::size_t slot = static_cast<std::size_t>(u);
      if (dist[slot] >= 0 || !allowed(slot)) continue;
      dist[slot] = next;
      frontier.push_back(u);
    }
  }
  return dist;
}

// ---------------------------------------------------------------------------------------------
// HighLevelQueue

void HighLevelQueue::push(int id, int lowerBound, int cost, int conflicts) {
  const std::size_t slot = static_cast<std::size_t>(id);
  if (slot >= items_.size()) items_.resize(slot + 1);
  items_[slot] = Item{lowerBound, cost, conflicts, false};
  byLowerBound_.emplace(lowerBound, id);
  outside_.emplace(cost, id);
  rebalance();
}

void HighLevelQueue::rebalance() {
  if (byLowerBound_.empty()) return;
  const double threshold = w_ * byLowerBound_.begin()->first + 1e-9;
  while (!outside_.empty() && outside_.begin()->first <= threshold) {
    const int id = outside_.begin()->second;
    outside_.erase(outside_.begin());
    Item& item = items_[static_cast<std::size_t>(id)];
    item.inFocal = true;
    inside_.emplace(item.cost, id);
    focal_.emplace(item.conflicts, item.cost, id);
  }
  // The bound can shrink when a node with a smaller lower bound arrives.
  while (!inside_.empty() && std::prev(inside_.end())->first > threshold) {
    const int id = std::prev(inside_.end())->second;
    inside_.erase(std::prev(inside_.end()));
    Item& item = items_[static_cast<std::size_t>(id)];
    item.inFocal = false;
    focal_.erase(std::make_tuple(item.conflicts, item.cost, id));
    outside_.emplace(item.cost, id);
  }
}

void HighLevelQueue::erase(int id) {
  const Item& item = items_[static_cast<std::size_t>(id)];
  byLowerBound_.erase(std::make_pair(item.lowerBound, id));
  if (item.inFocal) {
    inside_.erase(std::make_pair(item.cost, id));
    focal_.erase(std::make_tuple(item.conflicts, item.cost, id));
  } else {
    outside_.erase(std::make_pair(item.cost, id));
  }
}

int HighLevelQueue::pop() {
  if (byLowerBound_.empty()) return -1;
  const int id = focal_.empty() ? byLowerBound_.begin()->second : std::get<2>(*focal_.begin());
  erase(id);
  rebalance();
  return id;
}

}  // namespace detail

}  // namespace cipher::mapf

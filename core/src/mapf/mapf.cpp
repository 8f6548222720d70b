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
    if (slot >= visits_.size()) visits_.resize(slot + 1);
    Visits& here = visits_[slot];
    if (k < transientCount) {
      auto& list = here.transient;
      const auto at = std::lower_bound(list.begin(), list.end(), std::make_pair(t, 0));
      if (at != list.end() && at->first == t) {
        ++at->second;
      } else {
        list.insert(at, {t, 1});
      }
    } else {
      here.restFrom.push_back(t);
    }
    if (k + 1 < count && vertices[k + 1] != v) {
      const std::pair<int, int> move{t, vertices[k + 1]};
      auto& list = here.movesOut;
      list.insert(std::upper_bound(list.begin(), list.end(), move), move);
    }
    latest_ = std::max(latest_, t);
  }
}

int ReservationTable::restingAt(int vertex, int time) const {
  const std::size_t slot = static_cast<std::size_t>(vertex);
  if (vertex < 0 || slot >= visits_.size()) return 0;
  int resting = 0;
  for (const int from : visits_[slot].restFrom) resting += from <= time ? 1 : 0;
  return resting;
}

int ReservationTable::transientAt(std::size_t slot, int time) const {
  const auto& list = visits_[slot].transient;
  const auto at = std::lower_bound(list.begin(), list.end(), std::make_pair(time, 0));
  return at != list.end() && at->first == time ? at->second : 0;
}

int ReservationTable::occupancy(int vertex, int time) const {
  const std::size_t slot = static_cast<std::size_t>(vertex);
  if (latest_ < 0 || vertex < 0 || slot >= visits_.size()) return 0;
  return restingAt(vertex, time) + transientAt(slot, time);
}

bool ReservationTable::moveTaken(int from, int to, int time) const {
  const std::size_t slot = static_cast<std::size_t>(from);
  if (from < 0 || slot >= visits_.size()) return false;
  const auto& list = visits_[slot].movesOut;
  return std::binary_search(list.begin(), list.end(), std::make_pair(time, to));
}

int ReservationTable::restingCount(int vertex) const {
  const std::size_t slot = static_cast<std::size_t>(vertex);
  if (vertex < 0 || slot >= visits_.size()) return 0;
  return static_cast<int>(visits_[slot].restFrom.size());
}

int ReservationTable::lastTimeAtLeast(int vertex, int count) const {
  const std::size_t slot = static_cast<std::size_t>(vertex);
  if (vertex < 0 || slot >= visits_.size()) return -1;
  if (count <= 0) return std::numeric_limits<int>::max();
  // Between transient steps the occupancy is the resting count, below `count` by precondition.
  const auto& list = visits_[slot].transient;
  for (auto it = list.rbegin(); it != list.rend(); ++it) {
    if (restingAt(vertex, it->first) + it->second >= count) return it->first;
  }
  return -1;
}

int ReservationTable::futureOverloads(int vertex, int after, int count) const {
  const std::size_t slot = static_cast<std::size_t>(vertex);
  if (vertex < 0 || slot >= visits_.size()) return 0;
  const auto& list = visits_[slot].transient;
  if (restingCount(vertex) >= count) return 1 + static_cast<int>(list.size());
  int overloads = 0;
  for (auto it =
           std::upper_bound(list.begin(), list.end(), std::make_pair(after, std::numeric_limits<int>::max()));
       it != list.end(); ++it) {
    overloads += restingAt(vertex, it->first) + it->second >= count ? 1 : 0;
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

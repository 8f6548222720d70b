#pragma once

// The types of core/mapf: problems, options, results, constraints and reservations (mapf.hpp
// has the solvers and says what the model is).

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

}  // namespace cipher::mapf

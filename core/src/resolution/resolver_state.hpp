#pragma once

// Internal to core/src/resolution: the state of phase 5 that the pairwise repairs and wide
// re-timing (conflict_resolver.cpp) and the escalation by refinement, local MAPF and rings
// (escalation.cpp) share.

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "cipher/conflicts/conflicts.hpp"
#include "cipher/decomposition/decomposition.hpp"
#include "cipher/mapf/mapf.hpp"
#include "cipher/motion/time_parameterization.hpp"
#include "cipher/ompl/ompl_support.hpp"
#include "cipher/resolution/conflict_resolver.hpp"

namespace cipher {

namespace detail {
inline std::uint64_t u64(int v) {
  return static_cast<std::uint64_t>(v);
}
}  // namespace detail

struct ConflictResolver::State {
  const Problem& problem;
  const PlanningContext& context;
  const PrioritizedSettings& settings;
  const RegionPlan& regions;
  Decomposition& dec;
  ResolutionSettings escalation;
  StopCondition phaseStop;  ///< the whole of phase 5 (its share of the time limit)
  std::vector<std::vector<Eigen::Vector2d>> paths;
  std::vector<Trajectory> trajectories;
  std::vector<PositionTrack> tracks;  ///< parallel to trajectories, kept current by setTrajectory
  std::vector<double> radii;
  std::vector<char> kept;         ///< robots wide re-timing keeps as they are (retimeAround)
  std::vector<char> fixedRobots;  ///< robots phase 5 never changes (setFixed)
  int refinements = 0;
  int expansions = 0;
  int escalated = 0;
  int continued = 0;
  long keptSteps = 0;

  State(const Problem& problem, const PlanningContext& context, const PrioritizedSettings& settings,
        const RegionPlan& regions, Decomposition& dec, ResolutionSettings escalation);

  PathPlanningOptions pathOptions(int robot) const;

  // Every change of a trajectory goes through here, so that its position track stays current.
  void setTrajectory(int robot, Trajectory t);

  MovingDisk movingDisk(std::size_t j) const { return {&trajectories[j], radii[j], &tracks[j]}; }

  std::vector<MovingDisk> othersThan(int robot) const;

  ConflictQuery query() const;

  // The conflicts after robots a and b (only they) changed: the other pairs' conflicts stay as
  // they were, theirs are found again. The same list, in the same order, as findConflicts.
  std::vector<Conflict> updatedConflicts(std::vector<Conflict> conflicts, int a, int b) const;

  bool conflictFree(int robot) const;

  // Goals of the other robots as static disks, except those touching the robot's start or goal.
  std::vector<omplx::DiskSet::StaticDisk> restingDisks(int robot) const;

  // Phase 5, wide re-timing: the robots in `conflicts` are re-timed along their paths one after
  // another (in the order of their earliest conflict) against the robots in no conflict and those
  // re-timed before them, as prioritized planning would, but keeping every path. A robot that
  // finds no schedule keeps its trajectory (the pairwise repairs take it up). Returns how many
  // robots were re-timed.
  int sweep(const std::vector<Conflict>& conflicts, std::vector<int>& failed, int sweepRound);

  // Phase 5 repair of one robot: re-time along its path against everyone else; failing that,
  // re-route around the robots that rest on its way and re-time.
  bool repair(int robot, int round);

  // --- Phase 5 escalation: refinement, local MAPF, expansion by rings -----------------------
  //
  // Time mapping: one local MAPF step lasts tau = (side of the smallest unblocked leaf of the
  // area) / (largest top speed of the robots being repaired), the time a robot needs to cross
  // one of the finest cells, so that one MAPF move is one leaf. A trajectory's MAPF step k is its
  // position at k * tau (resting at its end for ever); the leaf of step k is the leaf under it.

  double endTime(int robot) const;

  Eigen::Vector2d positionAt(int robot, double t) const;

  // Refines the area's leaves below the level limit, emitting one CellRefined per refined cell.
  void refineArea(int conflictCell, int rings);

  struct Window {
    int robot = -1;
    int entry = 0;            ///< first MAPF step of the in-area stretch holding the conflict
    int exit = 0;             ///< last one
    bool rests = false;       ///< the stretch reaches the end of the trajectory
    std::vector<int> leaves;  ///< leaf of every step 0..last
  };

  std::vector<int> stepLeaves(int robot, double tau) const;

  // Waypoint path through the MAPF cells: from `from` through the centres of the middle cells to
  // `to`, each piece planned by region-guided RRT-Connect; centres that cannot be reached are
  // skipped. Empty when a piece cannot be planned.
  std::optional<std::vector<Eigen::Vector2d>> pathThrough(int robot, const Eigen::Vector2d& from,
                                                          const Eigen::Vector2d& to,
                                                          const std::vector<int>& cells, int round);

  // A re-planned agent: the step up to which its old trajectory is kept, the path it follows
  // from where it is at rest after that step, and the whole path from its start (what later
  // repairs re-time).
  struct Continuation {
    std::size_t fromStep = 0;
    std::vector<Eigen::Vector2d> path;      ///< from the rest position after fromStep to the goal
    std::vector<Eigen::Vector2d> fullPath;  ///< from the start to the goal
  };

  // Whether robot r's braking from `state` keeps its bounding disk clear of the boxes and inside
  // the workspace (checked along the chords between steps, with 1 mm for the arcs they cut).
  bool brakingClear(const Robot& r, const Eigen::VectorXd& state) const;

  // The agent's path through its local MAPF cells (`cells`, entry to exit), continuing from its
  // state at the area entry (a moving robot with velocity states first brakes to rest, on the
  // segment it drives) and joining its old trajectory after the exit.
  std::optional<Continuation> continuation(const Window& w, double tau, const std::vector<int>& cells,
                                           int round);

  // `old` kept up to `plan.fromStep`, then `plan.path` from that state, timed from that step
  // against the `settled` robots; the spliced trajectory, or nothing.
  std::optional<Trajectory> timeContinuation(int robot, const Trajectory& old, const Continuation& plan,
                                             const std::vector<int>& settled,
                                             const VelocityTuningOptions& tuning) const;

  // `path` (from the start) timed from the start against the `settled` robots.
  std::optional<Trajectory> timeWhole(int robot, const std::vector<Eigen::Vector2d>& path,
                                      const std::vector<int>& settled,
                                      const VelocityTuningOptions& tuning) const;

  // The leaves of an escalation's area, as the local MAPF sees them.
  struct LocalArea {
    std::vector<char> inArea;   ///< per leaf
    std::vector<int> capacity;  ///< per leaf: 1 for the unblocked leaves of the area, else 0
    std::vector<int> allowed;   ///< the unblocked leaves of the area
    double tau = 0.0;           ///< one MAPF step: the smallest leaf crossed at top speed
    bool within(int leaf) const { return leaf >= 0 && inArea[static_cast<std::size_t>(leaf)] != 0; }
  };

  // The area of `rings` rings around the conflict cell; nothing if it has no free leaf or the
  // robots of `c` cannot move.
  std::optional<LocalArea> localArea(const Conflict& c, int conflictCell, int rings) const;

  // The robots of `c` (not fixed) whose centre is inside the area at the conflict, with the stretch of
  // their trajectory inside it: they become the local MAPF's agents.
  std::vector<Window> agentWindows(const Conflict& c, const LocalArea& area) const;

  // The local MAPF problem: the agents of `windows` between their entry and exit leaves, and
  // everybody else's occupancy of the area as fixed paths, one per stretch inside it. Nothing
  // when an agent enters or leaves through a blocked leaf, or the phase is stopped.
  std::optional<mapf::Problem> localProblem(const std::vector<Window>& windows, const LocalArea& area) const;

  // Re-times the agents one after another, each against everybody settled so far (robots not
  // being repaired and the agents already re-timed); both orders are tried, first from the
  // area entry, then from the start. Each re-timing gets a bounded number of search states: a
  // schedule that exists is found fast, a failing search would only burn time. True when every
  // agent got a schedule and conflicts with nobody; otherwise their `previous` trajectories are
  // restored.
  bool retimeAgents(const std::vector<Window>& windows, const std::vector<Trajectory>& previous,
                    std::vector<Continuation>& plans);

  // One attempt in the area of `rings` rings around the conflict: the local MAPF of the robots
  // in conflict among everybody else's occupancy, then each agent re-planned from its state at
  // the area entry (its trajectory kept up to there, a path through its local MAPF cells and
  // its old trajectory after the exit) and re-timed. True when accepted.
  bool resolveInArea(const Conflict& c, int conflictCell, int rings, int round);

  // Refinement, then expansion ring by ring, until the area covers the workspace.
  bool escalate(const Conflict& c, int round);

  bool escalateWithin(const Conflict& c, int conflictCell, int round);
};

}  // namespace cipher

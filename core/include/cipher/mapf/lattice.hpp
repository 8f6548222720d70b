#pragma once

// Multi-agent path finding at robot resolution: the end point of CIPHER's refinement (phase 5),
// where the cells are one robot wide and the MAPF solution is itself the plan.
//
// The workspace is covered by a square lattice of cell centres `side` = 2 r_max + clearance
// apart (r_max: the largest robot radius); a centre is usable when the largest robot fits there,
// and two neighbouring centres (4-connected) are joined when it can move between them. Each
// robot's start is joined to the usable centres within `side` of it, and so is its goal; a start
// within `side` of its goal is joined to it directly. A lattice that misses a start, a goal or
// the way between them is moved by half a cell (in x, y, both) and tried again.
//
// Time is discrete: in each step of tau = ceil(side / (v_min dt)) * dt every robot moves along
// one edge, at constant speed and all robots together, or waits. Two robots conflict when their
// straight moves in the same step come closer than the sum of their radii plus the clearance
// (exactly: the closest approach of two linear motions), so a plan without conflicts is
// collision-free at every instant; a robot that has arrived rests on its goal for ever and
// counts there. Robots are planned one after another (prioritized planning), longest way first,
// with a space-time A* (earliest arrival; BFS hop distances as the heuristic; entering a centre
// next to the goal of a robot planned later costs 4 steps) against the moves of the robots before
// them, their resting disks and the starts of the robots after them. A robot whose goal lies on
// another's start goes after it. Robots planned before that pass a robot's goal after it could
// be there are planned again after it; a robot that finds no path has the planned robots on its
// shortest way planned again after it (at most 8 robots either way, undone if any of them then
// fails). If that fails too, the robots on its way (their starts) and then it go first and all
// are planned again (a bounded number of restarts). At most 8 robots that this does not solve
// (a swap through a door, an alcove the lattice misses) try a lattice of half the cell side at
// each placement, and then a joint conflict-based search on each of the eight lattices: the
// earliest conflict (exact closest approach, as above) splits the constraint tree into "this
// robot may not make this move at this step" for either robot, or "may not rest on its goal
// yet" for one that was resting; each robot's search prefers, among moves of equal cost, those
// meeting fewer of the others' current paths. Every budget is a count, so the result does not
// depend on the machine.

#include <cstddef>
#include <string>
#include <vector>

#include "cipher/model/plan.hpp"
#include "cipher/model/problem.hpp"
#include "cipher/planning/stop_condition.hpp"

namespace cipher::lattice {

struct Settings {
  double dt = 0.1;          ///< plan time step; a lattice step is a whole number of them
  double clearance = 0.02;  ///< distance kept between robots beyond the sum of their radii (m)
  /// Space-time states one robot's search may expand before it gives up: this many, or
  /// `expansionsPerHop` per lattice hop of its shortest way if that is more.
  std::size_t maxExpansions = 20000;
  std::size_t expansionsPerHop = 1000;
  int maxRestarts = -1;  ///< restarts with a failed robot first; -1 = as many as robots
  /// What is tried, in this order, until a plan is found: robots planned one after another
  /// (above) on the lattice; for at most 8 robots, the same on every placement of a lattice of
  /// half the cell side (narrow places are represented; neighbouring centres cannot both be
  /// taken); then, for at most 8 robots, a joint conflict-based search on each of the eight
  /// lattices, in which any robot may wait or step aside for any other.
  bool prioritized = true;
  bool finePrioritized = true;
  bool joint = true;
  std::size_t maxCells = 4000000;  ///< larger lattices are refused
};

struct Result {
  bool solved = false;
  std::string reason;  ///< why not, naming the robot where one is to blame
  std::vector<Trajectory> trajectories;
  double side = 0.0;      ///< distance between neighbouring cell centres (m)
  std::size_t cells = 0;  ///< usable cell centres
  int restarts = 0;
  int repairs = 0;  ///< failed robots planned by taking out the robots in their way
  /// A start or goal is not joined to the lattice, or a goal not reachable on it (at each of the
  /// four placements tried).
  bool offLattice = false;
  std::size_t expansions = 0;  ///< over every search
  bool joint = false;          ///< solved by the joint search (prioritized planning failed)
  int jointNodes = 0;          ///< constraint-tree nodes the joint search expanded
};

/// Empty if the lattice can move every robot (geometric disks), else why not, naming the robot.
std::string unsupportedReason(const Problem& problem);

/// Plans every robot on the lattice. The trajectories start at the robots' starts and end on
/// their goals; they are sampled every `settings.dt`.
Result plan(const Problem& problem, const Settings& settings, const StopCondition& stop);

}  // namespace cipher::lattice

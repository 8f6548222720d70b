#pragma once

// A proof that a robot cannot reach its goal whatever the other robots do: no passage of the
// workspace is wide enough for its footprint. runPlanner runs it beside the planner (from 50 ms
// on, so that quick plans never wait for it) and, when it succeeds, stops the planner and answers
// `failed` with the reason instead of searching until the deadline.

#include <functional>
#include <optional>
#include <string>

#include "cipher/model/problem.hpp"

namespace cipher {

/// Radius of the largest disk centred on the robot's position that lies inside its footprint at
/// every yaw (the disk's radius, half a box's width; a trailer adds nothing).
double inscribedRadius(const RobotType& type);

/// The first robot whose goal is provably unreachable from its start for its footprint alone
/// (other robots ignored), and why; nothing when every goal may be reachable. Sound, never a
/// false claim: a grid of cells of side h over the workspace marks a cell open when some point of
/// it may be at least the robot's inscribed radius from every obstacle (its centre farther than
/// radius - h / sqrt(2)); every continuous path of centres with that clearance crosses a chain of
/// open cells that share an edge or a corner, so start and goal cells in different 8-connected
/// components of open cells prove that no such path, and so no plan, exists.
struct Unreachable {
  int robot = -1;
  std::string reason;
};
/// `stop`, when given, is polled while the grids are built; it returning true abandons the proof
/// (nothing is claimed).
std::optional<Unreachable> provenUnreachable(const Problem& problem, const std::function<bool()>& stop = {});

}  // namespace cipher

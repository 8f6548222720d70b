#pragma once

// A proof that a robot cannot reach its goal whatever the other robots do: no passage of the
// workspace is wide enough for its footprint. Lets a planner answer `failed` at once, with the
// reason, instead of searching until its deadline.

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
std::optional<Unreachable> provenUnreachable(const Problem& problem);

}  // namespace cipher

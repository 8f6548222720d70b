#pragma once

// `cipher export --format rmf`: a solved plan as Open-RMF traffic itineraries, one participant per
// robot (docs/RMF.md maps every field against rmf_traffic_msgs).

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "cipher/model/plan.hpp"
#include "cipher/model/problem.hpp"

namespace cipher {

/// One point of an RMF trajectory: between two waypoints the motion is the cubic Hermite spline
/// of their positions and velocities, component by component.
struct RmfWaypoint {
  std::int64_t time = 0;                               ///< ns (start_ns + plan time)
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< x (m), y (m), yaw (rad, unwrapped)
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  ///< vx, vy (m/s), yaw rate (rad/s)
};

/// The dependent checkpoint of this route waits until participant `onParticipant` has reached
/// checkpoint `onCheckpoint` of route `onRoute` of its plan `onPlan`. Checkpoints are waypoint
/// indices.
struct RmfDependency {
  std::uint64_t dependentCheckpoint = 0;
  std::uint64_t onParticipant = 0;
  std::uint64_t onPlan = 0;
  std::uint64_t onRoute = 0;
  std::uint64_t onCheckpoint = 0;
};

struct RmfRoute {
  std::string map;
  std::vector<RmfWaypoint> waypoints;      ///< strictly increasing times
  std::vector<std::uint64_t> checkpoints;  ///< waypoint indices, increasing
  std::vector<RmfDependency> dependencies;
};

constexpr std::size_t kNotAWaypoint = static_cast<std::size_t>(-1);

/// One robot: its participant description (a circle footprint) and its itinerary.
struct RmfParticipant {
  std::uint64_t id = 0;  ///< the robot's index in the instance
  std::string name;      ///< robot_<index>
  std::string owner;
  std::uint8_t responsiveness = 1;  ///< RX_UNRESPONSIVE: it follows the plan, it does not negotiate
  double radius = 0.0;              ///< footprint and vicinity circle (m): the bounding circle
  std::vector<RmfRoute> itinerary;  ///< one route
  /// Not part of the RMF messages: the waypoint index of every plan state (what the checkpoints
  /// of dependencies refer to), kNotAWaypoint for states inside a straight run.
  std::vector<std::size_t> stateWaypoint;
};

struct RmfExport {
  std::int64_t startNs = 0;
  std::uint64_t planId = 0;
  double dt = 0.0;  ///< the plan's dt (s)
  /// Corners whose ramp is shorter than cornerFraction * dt because another robot passes close.
  std::size_t shortenedRamps = 0;
  std::vector<RmfParticipant> participants;
};

struct RmfExportOptions {
  std::int64_t startNs = 0;  ///< the plan's time 0 (ns), >= 0
  std::string map = "L1";
  std::uint64_t planId = 0;
  std::string owner = "cipher";
  /// A robot stops at every corner of its plan (a change of velocity): it leaves its constant
  /// velocity at most this fraction of dt before the corner and regains it as long after, in
  /// (0, 0.5); less where another robot passes close (docs/RMF.md, "Corners").
  double cornerFraction = 0.1;
};

/// The itineraries of a solved `plan` of `problem` (one route per robot, every robot's trajectory
/// extended to the plan's makespan at rest) with its execution dependencies `deps`, or, without
/// them, those deriveDependencies finds. Throws InputError naming the field for an unsolved plan
/// (`status`), another robot count (`result`), a state of the wrong size or not finite
/// (`result[i].states[k]`), a negative start (`start_ns`), a dependency on a step or state the
/// plan does not have (`dependencies[k]`), and any coupling (`couplings[0]`): RMF's dependencies
/// cannot make two robots take a step together.
RmfExport exportRmf(const Problem& problem, const Plan& plan,
                    const std::optional<ExecutionDependencies>& deps, const RmfExportOptions& options = {});

/// The YAML file `cipher export --format rmf` writes (docs/RMF.md).
std::string formatRmf(const RmfExport& exported);

/// Pose and velocity of a route's Hermite curve at `t` seconds after the first waypoint (held
/// at the ends).
struct RmfSample {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
};
RmfSample sampleRoute(const RmfRoute& route, double t);

/// The exported curves as a plan of `problem` sampled every `step` seconds (states in each type's
/// order: position and yaw from the curve, velocity states from its derivative, other components
/// such as a trailer's yaw interpolated from `plan`), for checking them with the validator.
Plan sampledPlan(const Problem& problem, const Plan& plan, const RmfExport& exported, double step);

}  // namespace cipher

#pragma once

// A robot's footprint placed at a state: the rigid bodies it is made of (a disk or a box, and a
// trailer box for cars with a trailer), and exact signed distances between them and obstacles.
// Admission (start and goal poses) and the validator's sub-sample tests use these.

#include <Eigen/Core>
#include <vector>

#include "cipher/geometry/geometry.hpp"
#include "cipher/model/problem.hpp"

namespace cipher::geometry {

/// One rigid part of a footprint at a pose.
struct Body {
  bool isBox = false;
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  double radius = 0.0;  ///< disks; for boxes the half diagonal
  OrientedBox box;      ///< boxes only
};

/// The bodies of `footprint` with its position at `position`, heading `yaw` (box footprints) and
/// trailer heading `trailerYaw` (with a trailer): the main body (a disk, or a box along the yaw),
/// then the trailer (its centre hitch_length behind the position along trailerYaw).
std::vector<Body> footprintAt(const Footprint& footprint, const Eigen::Vector2d& position, double yaw,
                              double trailerYaw);

/// The same at a state of `type` (its yaw and trailer yaw components).
std::vector<Body> footprintAt(const RobotType& type, const Eigen::VectorXd& state);

/// Exact signed distance between two bodies: their distance when disjoint, minus the penetration
/// depth when they overlap.
double bodyDistance(const Body& a, const Body& b);

/// Exact signed distance between a body and an obstacle box.
double bodyObstacleDistance(const Body& body, const Box& obstacle);

/// Smallest signed distance between two footprints (every body of one against every body of
/// the other).
double footprintDistance(const std::vector<Body>& a, const std::vector<Body>& b);

/// The obstacle closest to a footprint and the signed distance to it; obstacle -1 (distance
/// +inf) when the workspace has none.
struct ObstacleClearance {
  double distance = 0.0;
  int obstacle = -1;
};
ObstacleClearance obstacleClearance(const std::vector<Body>& footprint, const Workspace& ws);

}  // namespace cipher::geometry

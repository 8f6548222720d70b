#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <vector>

#include "cipher/model/problem.hpp"

namespace cipher::geometry {

/// Euclidean distance from a point to an axis-aligned box (0 inside).
double pointBoxDistance(const Eigen::Vector2d& p, const Box& box);

/// Smallest distance between the segment [a, b] and a box (0 if they intersect).
double segmentBoxDistance(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Box& box);

/// Smallest distance between a point and the segment [a, b].
double pointSegmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b);

/// Appends `p` to `polyline`, dropping a point equal to the last one (within 1e-9) and merging
/// points inside a straight run into its end (the last vertex dropped when it lies on the segment
/// from the one before to `p`, within a micrometre): the route of a trajectory's positions.
void appendPolylineVertex(std::vector<Eigen::Vector2d>& polyline, const Eigen::Vector2d& p);

/// Two points moving linearly over the same interval s in [0, 1], from a0 to a1 and b0 to b1:
/// the smallest distance between them and the s at which it occurs.
struct ClosestApproach {
  double distance = 0.0;
  double s = 0.0;
};
ClosestApproach closestApproach(const Eigen::Vector2d& a0, const Eigen::Vector2d& a1,
                                const Eigen::Vector2d& b0, const Eigen::Vector2d& b1);

/// True if a disk of `radius` at `p` touches no obstacle (distance >= radius to every box).
bool diskClearOfObstacles(const Eigen::Vector2d& p, double radius, const Workspace& ws);

/// The per-box test of diskClearOfObstacles (r2 = radius squared): distance to `box` >= radius.
inline bool diskClearOfBox(const Eigen::Vector2d& p, double r2, const Box& box) {
  const double dx = std::max(std::abs(p.x() - box.center.x()) - 0.5 * box.size.x(), 0.0);
  const double dy = std::max(std::abs(p.y() - box.center.y()) - 0.5 * box.size.y(), 0.0);
  return dx * dx + dy * dy >= r2;
}

/// The per-box test of sweptDiskClearOfObstacles: [lo, hi] is the segment [a, b]'s bounding box
/// grown by `radius` (boxes beyond it are clear at once).
bool sweptDiskClearOfBox(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double radius,
                         const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, const Box& box);

/// True if a disk of `radius` swept along [a, b] touches no obstacle.
bool sweptDiskClearOfObstacles(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double radius,
                               const Workspace& ws);

/// Earliest s in [0, 1] at which a point moving linearly from a (s = 0) to b (s = 1) is within
/// `distance` of the box (distance <= `distance`), or nullopt if it never is. Exact: the set of
/// points within `distance` of a box is the union of two expanded rectangles and four corner
/// disks, and the first entry into a union is the earliest entry into any of its parts.
std::optional<double> firstContactSegmentBox(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                             const Box& box, double distance);

/// Earliest s in [0, 1] at which two points moving linearly over the same interval (a0 to a1,
/// b0 to b1) are within `distance` of each other, or nullopt if they never are. Exact (quadratic).
std::optional<double> firstContactMovingPoints(const Eigen::Vector2d& a0, const Eigen::Vector2d& a1,
                                               const Eigen::Vector2d& b0, const Eigen::Vector2d& b1,
                                               double distance);

/// A rectangle in any orientation: centre, half extents along its own axes, and the rotation whose
/// columns are those axes (the body x axis is the heading `yaw`).
struct OrientedBox {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  Eigen::Vector2d halfExtents = Eigen::Vector2d::Zero();
  Eigen::Matrix2d axes = Eigen::Matrix2d::Identity();

  /// A `length` x `width` box centred on `centre`, its length along the heading `yaw`.
  static OrientedBox fromPose(const Eigen::Vector2d& centre, double yaw, double length, double width);
  /// The same region as an axis-aligned obstacle.
  static OrientedBox fromAxisAligned(const Box& box);
  /// The four corners, counter-clockwise.
  std::array<Eigen::Vector2d, 4> corners() const;
};

/// Separating-axis lower bound on the signed distance between two oriented boxes: the largest
/// gap between their projections on the four edge normals. Positive only if the boxes are
/// disjoint; never larger than the true distance (it equals it when the closest features are
/// parallel faces and can be smaller, down to 1/sqrt(2) of it, in corner-to-corner cases); when
/// the boxes overlap it is exactly minus the penetration depth.
double boxSeparationBound(const OrientedBox& a, const OrientedBox& b);

/// Exact signed distance between two oriented boxes: the Euclidean distance between them when
/// disjoint, 0 when they touch, minus the penetration depth (the shortest translation that
/// separates them) when they overlap. Separating-axis test, then vertex-edge distances.
double boxSignedDistance(const OrientedBox& a, const OrientedBox& b);

/// Exact signed distance from a point to an oriented box: Euclidean distance outside, minus the
/// distance to the nearest side inside. A disk of radius r at p has signed distance
/// pointBoxSignedDistance(p, box) - r to the box.
double pointBoxSignedDistance(const Eigen::Vector2d& p, const OrientedBox& box);

}  // namespace cipher::geometry

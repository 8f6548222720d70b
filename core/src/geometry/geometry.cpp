#include "cipher/geometry/geometry.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <utility>

namespace cipher::geometry {
namespace {

/// The four corners of a box, counter-clockwise from the lower-left one.
std::array<Eigen::Vector2d, 4> corners(const Box& box) {
  const Eigen::Vector2d lo = box.lower();
  const Eigen::Vector2d hi = box.upper();
  return {lo, Eigen::Vector2d(hi.x(), lo.y()), hi, Eigen::Vector2d(lo.x(), hi.y())};
}

/// Earliest s in [0, 1] at which a + s * d lies in the closed rectangle [lo, hi] (slab clipping).
std::optional<double> segmentRectangleEntry(const Eigen::Vector2d& a, const Eigen::Vector2d& d,
                                            const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) {
  double enter = 0.0;
  double leave = 1.0;
  for (int axis = 0; axis < 2; ++axis) {
    if (lo[axis] > hi[axis]) return std::nullopt;
    if (d[axis] == 0.0) {
      if (a[axis] < lo[axis] || a[axis] > hi[axis]) return std::nullopt;
      continue;
    }
    double t0 = (lo[axis] - a[axis]) / d[axis];
    double t1 = (hi[axis] - a[axis]) / d[axis];
    if (t0 > t1) std::swap(t0, t1);
    enter = std::max(enter, t0);
    leave = std::min(leave, t1);
    if (enter > leave) return std::nullopt;
  }
  return enter;
}

/// Earliest s in [0, 1] at which p0 + s * d lies in the closed disk of `radius` around `centre`.
std::optional<double> segmentDiskEntry(const Eigen::Vector2d& p0, const Eigen::Vector2d& d,
                                       const Eigen::Vector2d& centre, double radius) {
  if (radius < 0.0) return std::nullopt;
  const Eigen::Vector2d f = p0 - centre;
  // |f + s d|^2 - r^2 = A s^2 + 2 B s + C
  const double c = f.squaredNorm() - radius * radius;
  if (c <= 0.0) return 0.0;
  const double a = d.squaredNorm();
  const double b = f.dot(d);
  // Starting outside and not approaching: both roots (if any) are negative.
  if (a == 0.0 || b >= 0.0) return std::nullopt;
  const double disc = b * b - a * c;
  if (disc < 0.0) return std::nullopt;
  // Smaller root (-b - sqrt(disc)) / a, written without cancellation (b < 0 here).
  const double s = c / (-b + std::sqrt(disc));
  if (s > 1.0) return std::nullopt;
  return s;
}

void keepEarliest(std::optional<double>& best, const std::optional<double>& candidate) {
  if (candidate && (!best || *candidate < *best)) best = candidate;
}

}  // namespace

double pointBoxDistance(const Eigen::Vector2d& p, const Box& box) {
  const Eigen::Vector2d lo = box.lower();
  const Eigen::Vector2d hi = box.upper();
  const double dx = std::max({lo.x() - p.x(), 0.0, p.x() - hi.x()});
  const double dy = std::max({lo.y() - p.y(), 0.0, p.y() - hi.y()});
  return std::sqrt(dx * dx + dy * dy);  // workspace coordinates: no overflow for hypot to guard against
}

double segmentBoxDistance(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Box& box) {
  if (segmentRectangleEntry(a, b - a, box.lower(), box.upper())) return 0.0;
  // Disjoint convex sets: the closest pair involves an endpoint of the segment or a corner of the
  // box.
  double best = std::min(pointBoxDistance(a, box), pointBoxDistance(b, box));
  for (const Eigen::Vector2d& corner : corners(box)) {
    best = std::min(best, pointSegmentDistance(corner, a, b));
  }
  return best;
}

double pointSegmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d d = b - a;
  const double length2 = d.squaredNorm();
  if (length2 == 0.0) return (p - a).norm();
  const double t = std::clamp((p - a).dot(d) / length2, 0.0, 1.0);
  return (a + t * d - p).norm();
}

void appendPolylineVertex(std::vector<Eigen::Vector2d>& polyline, const Eigen::Vector2d& p) {
  if (!polyline.empty() && (polyline.back() - p).norm() <= 1e-9) return;
  if (polyline.size() >= 2) {
    const Eigen::Vector2d a = polyline[polyline.size() - 2];
    const Eigen::Vector2d ab = polyline.back() - a;
    const Eigen::Vector2d ap = p - a;
    const double cross = ap.x() * ab.y() - ap.y() * ab.x();
    if (ab.dot(p - polyline.back()) > 0.0 && std::abs(cross) <= 1e-6 * ap.norm()) {
      polyline.back() = p;
      return;
    }
  }
  polyline.push_back(p);
}

ClosestApproach closestApproach(const Eigen::Vector2d& a0, const Eigen::Vector2d& a1,
                                const Eigen::Vector2d& b0, const Eigen::Vector2d& b1) {
  // Relative position a(s) - b(s) = d0 + s * dv.
  const Eigen::Vector2d d0 = a0 - b0;
  const Eigen::Vector2d dv = (a1 - a0) - (b1 - b0);
  const double speed2 = dv.squaredNorm();
  ClosestApproach result;
  result.s = speed2 > 0.0 ? std::clamp(-d0.dot(dv) / speed2, 0.0, 1.0) : 0.0;
  result.distance = (d0 + result.s * dv).norm();
  return result;
}

bool diskClearOfObstacles(const Eigen::Vector2d& p, double radius, const Workspace& ws) {
  const double r2 = radius * radius;
  return std::all_of(ws.obstacles.begin(), ws.obstacles.end(),
                     [&](const Box& box) { return diskClearOfBox(p, r2, box); });
}

bool sweptDiskClearOfBox(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double radius,
                         const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, const Box& box) {
  // Boxes beyond the segment's bounding box grown by the radius are clear of it.
  const Eigen::Vector2d bl = box.lower();
  const Eigen::Vector2d bh = box.upper();
  if (bl.x() >= hi.x() || bh.x() <= lo.x() || bl.y() >= hi.y() || bh.y() <= lo.y()) return true;
  return segmentBoxDistance(a, b, box) >= radius;
}

bool sweptDiskClearOfObstacles(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double radius,
                               const Workspace& ws) {
  const Eigen::Vector2d lo = a.cwiseMin(b).array() - radius;
  const Eigen::Vector2d hi = a.cwiseMax(b).array() + radius;
  return std::all_of(ws.obstacles.begin(), ws.obstacles.end(),
                     [&](const Box& box) { return sweptDiskClearOfBox(a, b, radius, lo, hi, box); });
}

std::optional<double> firstContactSegmentBox(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                             const Box& box, double distance) {
  if (distance < 0.0) return std::nullopt;
  const Eigen::Vector2d d = b - a;
  const Eigen::Vector2d lo = box.lower();
  const Eigen::Vector2d hi = box.upper();
  if (lo.x() > hi.x() || lo.y() > hi.y()) return std::nullopt;
  const Eigen::Vector2d growX(distance, 0.0);
  const Eigen::Vector2d growY(0.0, distance);
  std::optional<double> best = segmentRectangleEntry(a, d, lo - growX, hi + growX);
  keepEarliest(best, segmentRectangleEntry(a, d, lo - growY, hi + growY));
  for (const Eigen::Vector2d& corner : corners(box)) {
    keepEarliest(best, segmentDiskEntry(a, d, corner, distance));
  }
  return best;
}

std::optional<double> firstContactMovingPoints(const Eigen::Vector2d& a0, const Eigen::Vector2d& a1,
                                               const Eigen::Vector2d& b0, const Eigen::Vector2d& b1,
                                               double distance) {
  const Eigen::Vector2d d0 = a0 - b0;
  const Eigen::Vector2d dv = (a1 - a0) - (b1 - b0);
  return segmentDiskEntry(d0, dv, Eigen::Vector2d::Zero(), distance);
}

OrientedBox OrientedBox::fromPose(const Eigen::Vector2d& centre, double yaw, double length, double width) {
  OrientedBox box;
  box.centre = centre;
  box.halfExtents = Eigen::Vector2d(0.5 * length, 0.5 * width);
  const double c = std::cos(yaw);
  const double s = std::sin(yaw);
  box.axes << c, -s, s, c;
  return box;
}

OrientedBox OrientedBox::fromAxisAligned(const Box& box) {
  OrientedBox result;
  result.centre = box.center;
  result.halfExtents = 0.5 * box.size;
  return result;
}

std::array<Eigen::Vector2d, 4> OrientedBox::corners() const {
  const Eigen::Vector2d u = halfExtents.x() * axes.col(0);
  const Eigen::Vector2d v = halfExtents.y() * axes.col(1);
  return {centre - u - v, centre + u - v, centre + u + v, centre - u + v};
}

namespace {

/// Half the width of `box`'s projection on the unit vector `axis`.
double projectedRadius(const OrientedBox& box, const Eigen::Vector2d& axis) {
  return box.halfExtents.x() * std::abs(box.axes.col(0).dot(axis)) +
         box.halfExtents.y() * std::abs(box.axes.col(1).dot(axis));
}

}  // namespace

double boxSeparationBound(const OrientedBox& a, const OrientedBox& b) {
  const Eigen::Vector2d offset = b.centre - a.centre;
  double best = -std::numeric_limits<double>::infinity();
  for (const OrientedBox* owner : {&a, &b}) {
    for (int i = 0; i < 2; ++i) {
      const Eigen::Vector2d axis = owner->axes.col(i);
      const double gap = std::abs(offset.dot(axis)) - projectedRadius(a, axis) - projectedRadius(b, axis);
      best = std::max(best, gap);
    }
  }
  return best;
}

double boxSignedDistance(const OrientedBox& a, const OrientedBox& b) {
  const double bound = boxSeparationBound(a, b);
  // Overlapping (or touching) convex polygons: the shortest separating translation is along one
  // of the edge normals, so the separating-axis overlap is the penetration depth.
  if (bound <= 0.0) return bound;
  // Disjoint convex polygons: the closest pair is a vertex of one and an edge of the other.
  const auto ca = a.corners();
  const auto cb = b.corners();
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < 4; ++i) {
    const std::size_t j = (i + 1) % 4;
    for (std::size_t k = 0; k < 4; ++k) {
      best = std::min(best, pointSegmentDistance(cb[k], ca[i], ca[j]));
      best = std::min(best, pointSegmentDistance(ca[k], cb[i], cb[j]));
    }
  }
  return best;
}

double pointBoxSignedDistance(const Eigen::Vector2d& p, const OrientedBox& box) {
  const Eigen::Vector2d local = box.axes.transpose() * (p - box.centre);
  const Eigen::Vector2d excess = local.cwiseAbs() - box.halfExtents;
  if (excess.x() <= 0.0 && excess.y() <= 0.0) return excess.maxCoeff();
  return excess.cwiseMax(0.0).norm();
}

}  // namespace cipher::geometry

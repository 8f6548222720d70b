// Part of validatePlan (validate.cpp): the workspace and the obstacles, for disk and box
// footprints (with a trailer).

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include "validator.hpp"

namespace cipher::validate_detail {

namespace {

/// Signed distance between a box footprint at (centre, yaw) and an obstacle, exact whenever it is
/// below `needed`, otherwise some value at least `needed`.
double boxObstacleDistance(const Track& track, const Eigen::Vector2d& centre, double yaw, double trailerYaw,
                           const Box& obstacle, const geometry::OrientedBox& obstacleBox, double needed) {
  const double bound = geometry::pointBoxDistance(centre, obstacle) - track.radius;
  if (bound >= needed) return bound;
  if (track.trailer) {
    double best = std::numeric_limits<double>::infinity();
    for (const geometry::Body& body : bodiesOf(track, centre, yaw, trailerYaw)) {
      best = std::min(best, geometry::bodyObstacleDistance(body, obstacle));
    }
    return best;
  }
  const geometry::OrientedBox body = footprintBox(track, centre, yaw);
  const double separation = geometry::boxSeparationBound(body, obstacleBox);
  if (separation >= needed) return separation;
  return geometry::boxSignedDistance(body, obstacleBox);
}

}  // namespace

bool Validator::insideWorkspace(const Eigen::Vector2d& p) const {
  const Workspace& ws = problem_.workspace;
  const double e = options_.epsilon;
  return p.x() >= ws.min.x() - e && p.x() <= ws.max.x() + e && p.y() >= ws.min.y() - e &&
         p.y() <= ws.max.y() + e;
}

/// A straight segment stays inside the (convex) workspace iff its endpoints do, so only states
/// are tested; the reported time is the instant the centre crosses the boundary.
void Validator::checkWorkspace(int robot, const Trajectory& trajectory) {
  const Workspace& ws = problem_.workspace;
  const double e = options_.epsilon;
  const auto& states = trajectory.states;
  bool previousInside = true;
  for (std::size_t k = 0; k < states.size() && !full(); ++k) {
    const Eigen::Vector2d b = states[k].head<2>();
    const bool inside = insideWorkspace(b);
    if (!inside && previousInside) {
      double s = 0.0;
      Eigen::Vector2d where = b;
      if (k > 0) {
        const Eigen::Vector2d a = states[k - 1].head<2>();
        s = 1.0;
        for (int axis = 0; axis < 2; ++axis) {
          const double lo = ws.min[axis] - e;
          const double hi = ws.max[axis] + e;
          if (b[axis] < lo) s = std::min(s, (lo - a[axis]) / (b[axis] - a[axis]));
          if (b[axis] > hi) s = std::min(s, (hi - a[axis]) / (b[axis] - a[axis]));
        }
        s = std::clamp(s, 0.0, 1.0);
        where = a + s * (b - a);
      }
      const double t = k > 0 ? (static_cast<double>(k - 1) + s) * plan_.dt : 0.0;
      add(ViolationKind::OutOfWorkspace, robot, -1, t, where,
          fmt::format("robot {} leaves the workspace [{}, {}] x [{}, {}] at {}, position {}", robot,
                      ws.min.x(), ws.max.x(), ws.min.y(), ws.max.y(), seconds(t), point(where)));
    }
    previousInside = inside;
  }
}

/// The trailer's centre stays inside the workspace too. Over a step it moves on the hitch's
/// straight segment minus a rotating offset of length hitch_length: at most hitch_length (1 -
/// cos(dyaw / 2)) from the chord between its sample positions, so both samples inside the
/// workspace shrunk by that much keep the whole step inside (the workspace is convex).
void Validator::checkTrailerWorkspace(const Track& track) {
  const Trailer& t = *track.trailer;
  auto centreAt = [&](std::size_t k) {
    const double yaw = track.trailerYawAt(k);
    return Eigen::Vector2d(track.at(k) - t.hitchLength * Eigen::Vector2d(std::cos(yaw), std::sin(yaw)));
  };
  const Workspace& ws = problem_.workspace;
  auto inside = [&](const Eigen::Vector2d& p, double shrink) {
    const double e = options_.epsilon - shrink;
    return p.x() >= ws.min.x() - e && p.x() <= ws.max.x() + e && p.y() >= ws.min.y() - e &&
           p.y() <= ws.max.y() + e;
  };
  bool previousOut = false;
  for (std::size_t k = 0; k <= track.intervals() && !full(); ++k) {
    double sagitta = 0.0;
    if (k < track.intervals()) sagitta = t.hitchLength * (1.0 - std::cos(0.5 * stepOf(track, k).trailerDyaw));
    if (k > 0)
      sagitta = std::max(sagitta, t.hitchLength * (1.0 - std::cos(0.5 * stepOf(track, k - 1).trailerDyaw)));
    const Eigen::Vector2d p = centreAt(k);
    const bool out = !inside(p, sagitta);
    if (out && !previousOut) {
      add(ViolationKind::OutOfWorkspace, track.robot, -1, timeOf(k), p,
          fmt::format(
              "robot {}'s trailer leaves the workspace [{}, {}] x [{}, {}] at {}: its centre is at {}",
              track.robot, ws.min.x(), ws.max.x(), ws.min.y(), ws.max.y(), seconds(timeOf(k)), point(p)));
    }
    previousOut = out;
  }
}

/// s in [0, 1] where a point moving from a to b is closest to the box (the distance is convex
/// in s). Only a fallback for floating-point ties in the exact first-contact computation.
double Validator::closestOnSegment(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Box& box) {
  double lo = 0.0;
  double hi = 1.0;
  for (int iteration = 0; iteration < 100; ++iteration) {
    const double m1 = lo + (hi - lo) / 3.0;
    const double m2 = hi - (hi - lo) / 3.0;
    if (geometry::pointBoxDistance(a + m1 * (b - a), box) <=
        geometry::pointBoxDistance(a + m2 * (b - a), box)) {
      hi = m2;
    } else {
      lo = m1;
    }
  }
  return 0.5 * (lo + hi);
}

void Validator::reportObstacle(int robot, std::size_t obstacle, double t, const Eigen::Vector2d& where) {
  add(ViolationKind::ObstacleCollision, robot, -1, t, where,
      fmt::format("robot {} touches obstacle {} at {}, position {}", robot, obstacle, seconds(t),
                  point(where)));
}

/// One violation per contact episode with each obstacle, at its first instant.
void Validator::checkObstacles(int robot, double radius, const Trajectory& trajectory) {
  const auto& obstacles = problem_.workspace.obstacles;
  if (obstacles.empty()) return;
  const double threshold = radius - options_.epsilon;
  const auto& states = trajectory.states;
  if (states.size() == 1) {
    const Eigen::Vector2d p = states[0].head<2>();
    for (std::size_t o = 0; o < obstacles.size(); ++o) {
      if (geometry::pointBoxDistance(p, obstacles[o]) < threshold) reportObstacle(robot, o, 0.0, p);
    }
    return;
  }
  // contactUntil[o] = k + 2 when the robot is in contact with obstacle o at the end of step k:
  // at step k + 1 that value says a contact going on is the same episode, reported once.
  std::vector<std::size_t> contactUntil(obstacles.size(), 0);
  std::vector<std::size_t> near;
  for (std::size_t k = 0; k + 1 < states.size() && !full(); ++k) {
    const Eigen::Vector2d a = states[k].head<2>();
    const Eigen::Vector2d b = states[k + 1].head<2>();
    const Eigen::Vector2d sweptLo = a.cwiseMin(b).array() - radius;
    const Eigen::Vector2d sweptHi = a.cwiseMax(b).array() + radius;
    near.clear();
    obstacleIndex_.forEachNear(sweptLo, sweptHi, [&near](std::size_t o) {
      near.push_back(o);
      return true;
    });
    std::sort(near.begin(), near.end());  // reports in obstacle order, as a scan of all would
    for (const std::size_t o : near) {
      const Box& box = obstacles[o];
      const Eigen::Vector2d lo = box.lower();
      const Eigen::Vector2d hi = box.upper();
      if (lo.x() > sweptHi.x() || hi.x() < sweptLo.x() || lo.y() > sweptHi.y() || hi.y() < sweptLo.y())
        continue;
      if (!(geometry::segmentBoxDistance(a, b, box) < threshold)) continue;
      if (contactUntil[o] != k + 1) {
        const double s =
            geometry::firstContactSegmentBox(a, b, box, threshold).value_or(closestOnSegment(a, b, box));
        reportObstacle(robot, o, (static_cast<double>(k) + s) * plan_.dt, a + s * (b - a));
      }
      if (geometry::pointBoxDistance(b, box) < threshold) contactUntil[o] = k + 2;
    }
  }
}

void Validator::reportBoxObstacle(const Track& track, std::size_t obstacle, const Contact& c) {
  if (c.distance < -options_.epsilon) {
    add(ViolationKind::ObstacleCollision, track.robot, -1, c.time, c.where,
        fmt::format("robot {} touches obstacle {} at {}, position {} (box footprint at yaw {:.4f} rad "
                    "overlaps it by {:.4f} m)",
                    track.robot, obstacle, seconds(c.time), point(c.where), c.yaw, -c.distance));
  } else {
    add(ViolationKind::ObstacleCollision, track.robot, -1, c.time, c.where,
        fmt::format("robot {} comes within the sweep margin of obstacle {} at {}, position {} (box "
                    "footprint at yaw {:.4f} rad: clearance {:.4f} m < margin {:.4f} m, so a contact "
                    "between sub-samples cannot be ruled out)",
                    track.robot, obstacle, seconds(c.time), point(c.where), c.yaw, c.distance, c.margin));
  }
}

/// Box footprints against the obstacles, continuously: every step is cut into sub-steps (see
/// SubSteps) and the exact signed distance is tested at every sub-sample with the sub-step's
/// margin. One violation per contact episode with each obstacle.
void Validator::checkBoxObstacles(const Track& track) {
  const auto& obstacles = problem_.workspace.obstacles;
  if (obstacles.empty()) return;
  const double eps = options_.epsilon;
  if (track.intervals() == 0) {
    Contact c;
    c.where = track.at(0);
    c.yaw = track.yawAt(0);
    c.trailerYaw = track.trailerYawAt(0);
    for (std::size_t o = 0; o < obstacles.size() && !full(); ++o) {
      c.distance =
          boxObstacleDistance(track, c.where, c.yaw, c.trailerYaw, obstacles[o], obstacleBoxes_[o], -eps);
      if (c.distance < -eps) reportBoxObstacle(track, o, c);
    }
    return;
  }
  std::vector<Episode> episodes(obstacles.size());
  for (std::size_t k = 0; k < track.intervals() && !full(); ++k) {
    const StepMotion m = stepOf(track, k);
    const SubSteps grid = subStepsFor(m.dc.norm() + rotationTravel(track, m), options_.sweepResolution);
    const double needed = grid.margin - eps;
    // Centres at least this far from an obstacle cannot be flagged.
    const double reach = track.radius + grid.margin;
    const Eigen::Vector2d c1 = m.centre(1.0);
    const Eigen::Vector2d sweptLo = m.c0.cwiseMin(c1).array() - reach;
    const Eigen::Vector2d sweptHi = m.c0.cwiseMax(c1).array() + reach;
    for (std::size_t o = 0; o < obstacles.size(); ++o) {
      const Box& box = obstacles[o];
      auto report = [&](const Contact& c) { reportBoxObstacle(track, o, c); };
      const Eigen::Vector2d lo = box.lower();
      const Eigen::Vector2d hi = box.upper();
      if (lo.x() > sweptHi.x() || hi.x() < sweptLo.x() || lo.y() > sweptHi.y() || hi.y() < sweptLo.y() ||
          geometry::segmentBoxDistance(m.c0, c1, box) >= reach) {
        close(episodes[o], report);
        continue;
      }
      for (int j = 0; j <= grid.count; ++j) {
        const double s = static_cast<double>(j) / grid.count;
        Contact c;
        c.time = (static_cast<double>(k) + s) * plan_.dt;
        c.where = m.centre(s);
        c.yaw = m.yaw(s);
        c.trailerYaw = m.trailerYaw(s);
        c.margin = grid.margin;
        c.distance = boxObstacleDistance(track, c.where, c.yaw, c.trailerYaw, box, obstacleBoxes_[o], needed);
        sample(episodes[o], c.distance < needed, c, report);
      }
    }
  }
  for (std::size_t o = 0; o < obstacles.size(); ++o) {
    close(episodes[o], [&](const Contact& c) { reportBoxObstacle(track, o, c); });
  }
}

}  // namespace cipher::validate_detail

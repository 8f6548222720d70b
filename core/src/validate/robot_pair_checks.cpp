// Part of validatePlan (validate.cpp): robot-robot collisions, continuously in time (between
// samples too, and after arrival).

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <optional>
#include <utility>
#include <vector>

#include "validator.hpp"

namespace cipher::validate_detail {

namespace {

/// Intervals per chunk in the robot-robot sweep: pairs whose chunk bounds are farther apart than
/// the sum of radii skip the whole chunk.
constexpr std::size_t kChunk = 16;

/// The s in [0, 1] where two points moving linearly (relative position d0 + s dv) are closer than
/// `reach` (one interval, the distance being convex in s); nullopt if never.
std::optional<std::pair<double, double>> closerThan(const Eigen::Vector2d& d0, const Eigen::Vector2d& dv,
                                                    double reach) {
  const double a = dv.squaredNorm();
  const double b = d0.dot(dv);
  const double c = d0.squaredNorm() - reach * reach;
  if (a == 0.0) {
    if (c < 0.0) return std::make_pair(0.0, 1.0);
    return std::nullopt;
  }
  const double disc = b * b - a * c;
  if (disc < 0.0) return std::nullopt;
  const double root = std::sqrt(disc);
  const double lo = (-b - root) / a;
  const double hi = (-b + root) / a;
  if (hi < 0.0 || lo > 1.0) return std::nullopt;
  return std::make_pair(std::max(0.0, lo), std::min(1.0, hi));
}

/// Signed distance between the footprints of `a` (at centre pa, yaw ya, trailer yaw ta) and `b`:
/// exact whenever it is below `needed`, otherwise some value at least `needed` (a cheaper lower
/// bound).
double footprintDistance(const Track& a, const Eigen::Vector2d& pa, double ya, double ta, const Track& b,
                         const Eigen::Vector2d& pb, double yb, double tb, double needed) {
  const double centres = (pa - pb).norm();
  const double bound = centres - a.radius - b.radius;  // bounding disks
  if (bound >= needed || (!a.box && !b.box)) return bound;
  if (a.trailer || b.trailer)
    return geometry::footprintDistance(bodiesOf(a, pa, ya, ta), bodiesOf(b, pb, yb, tb));
  if (a.box && b.box) {
    const geometry::OrientedBox boxA = footprintBox(a, pa, ya);
    const geometry::OrientedBox boxB = footprintBox(b, pb, yb);
    const double separation = geometry::boxSeparationBound(boxA, boxB);
    if (separation >= needed) return separation;
    return geometry::boxSignedDistance(boxA, boxB);
  }
  if (a.box) return geometry::pointBoxSignedDistance(pb, footprintBox(a, pa, ya)) - b.radius;
  return geometry::pointBoxSignedDistance(pa, footprintBox(b, pb, yb)) - a.radius;
}

}  // namespace

/// Bounds per chunk of kChunk intervals over the common horizon, positions resting at the end.
void Validator::buildChunks(Track& track, std::size_t horizon) {
  const std::size_t chunkCount = (horizon + kChunk - 1) / kChunk;
  track.chunks.assign(chunkCount, Bounds{});
  for (std::size_t c = 0; c < chunkCount; ++c) {
    const std::size_t first = c * kChunk;
    const std::size_t last = std::min(first + kChunk, horizon);  // position index, inclusive
    const std::size_t moving = std::min(last, track.intervals());
    Bounds& bounds = track.chunks[c];
    if (first >= track.intervals()) {
      bounds.extend(track.positions.back());
    } else {
      for (std::size_t k = first; k <= moving; ++k) bounds.extend(track.positions[k]);
    }
    track.all.extend(bounds);
  }
  if (chunkCount == 0) track.all.extend(track.positions.back());
}

void Validator::reportRobots(const Track& a, const Track& b, double t, const Eigen::Vector2d& pa,
                             const Eigen::Vector2d& pb) {
  add(ViolationKind::RobotCollision, a.robot, b.robot, t, pa,
      fmt::format("robot {} touches robot {} at {}, position {}; robot {} at {}", a.robot, b.robot,
                  seconds(t), point(pa), b.robot, point(pb)));
}

/// Every pair, every interval, exact closest approach; one violation per contact episode.
void Validator::checkRobotPairs(std::vector<Track>& tracks) {
  if (tracks.size() < 2 || full()) return;
  std::size_t horizon = 0;
  for (const Track& track : tracks) horizon = std::max(horizon, track.intervals());
  for (Track& track : tracks) buildChunks(track, horizon);

  for (std::size_t i = 0; i < tracks.size(); ++i) {
    for (std::size_t j = i + 1; j < tracks.size(); ++j) {
      if (full()) return;
      checkPair(tracks[i], tracks[j]);
    }
  }
}

void Validator::checkPair(const Track& a, const Track& b) {
  if (a.box || b.box) {
    checkFootprintPair(a, b);
  } else {
    checkDiskPair(a, b);
  }
}

void Validator::reportFootprints(const Track& a, const Track& b, const Contact& c) {
  if (c.distance < -options_.epsilon) {
    add(ViolationKind::RobotCollision, a.robot, b.robot, c.time, c.where,
        fmt::format("robot {} touches robot {} at {}, position {}; robot {} at {} (footprints overlap by "
                    "{:.4f} m)",
                    a.robot, b.robot, seconds(c.time), point(c.where), b.robot, point(c.other), -c.distance));
  } else {
    add(ViolationKind::RobotCollision, a.robot, b.robot, c.time, c.where,
        fmt::format("robot {} comes within the sweep margin of robot {} at {}, position {}; robot {} at {} "
                    "(clearance {:.4f} m < margin {:.4f} m, so a contact between sub-samples cannot be "
                    "ruled out)",
                    a.robot, b.robot, seconds(c.time), point(c.where), b.robot, point(c.other), c.distance,
                    c.margin));
  }
}

/// Largest sub-step margin any step of the pair can get (see subStepsFor).
double Validator::marginBound(const Track& a, const Track& b) const {
  const double travel = a.maxTravel + b.maxTravel;
  return std::min(0.5 * travel, std::max(0.5 * options_.sweepResolution, travel / (2.0 * kMaxSubSteps)));
}

/// Pairs with a box footprint: a bounding-disk filter (chunks, then the exact closest approach
/// of the centres per step), then the exact signed distance at the sub-samples of the steps
/// where the bounding disks come close, with the sub-step margin. One violation per episode.
void Validator::checkFootprintPair(const Track& a, const Track& b) {
  const double eps = options_.epsilon;
  const double coarse = a.radius + b.radius + marginBound(a, b);
  if (a.all.gap(b.all) >= coarse) return;
  auto report = [&](const Contact& c) { reportFootprints(a, b, c); };
  const std::size_t intervals = std::max(a.intervals(), b.intervals());
  if (intervals == 0) {
    Contact c;
    c.where = a.at(0);
    c.other = b.at(0);
    c.distance = footprintDistance(a, a.at(0), a.yawOr0(0), a.trailerYawAt(0), b, b.at(0), b.yawOr0(0),
                                   b.trailerYawAt(0), -eps);
    if (c.distance < -eps) report(c);
    return;
  }
  Episode episode;
  for (std::size_t chunk = 0; chunk * kChunk < intervals && !full(); ++chunk) {
    if (a.chunks[chunk].gap(b.chunks[chunk]) >= coarse) {
      close(episode, report);
      continue;
    }
    const std::size_t end = std::min((chunk + 1) * kChunk, intervals);
    for (std::size_t k = chunk * kChunk; k < end; ++k) {
      const StepMotion ma = stepOf(a, k);
      const StepMotion mb = stepOf(b, k);
      // The signed distance is unchanged by moving both bodies together, so only the relative
      // motion of the centres and each body's own rotation count.
      const SubSteps grid = subStepsFor(
          (ma.dc - mb.dc).norm() + rotationTravel(a, ma) + rotationTravel(b, mb), options_.sweepResolution);
      const double needed = grid.margin - eps;
      // Sub-samples whose centres are at least this far apart cannot be flagged.
      const double reach = a.radius + b.radius + grid.margin;
      const auto near = closerThan(ma.c0 - mb.c0, ma.dc - mb.dc, reach);
      if (!near) {
        close(episode, report);
        continue;
      }
      const double n = static_cast<double>(grid.count);
      const int first = std::max(0, static_cast<int>(std::floor(near->first * n)) - 1);
      const int last = std::min(grid.count, static_cast<int>(std::ceil(near->second * n)) + 1);
      if (first > 0) close(episode, report);
      for (int j = first; j <= last; ++j) {
        const double s = static_cast<double>(j) / n;
        Contact c;
        c.time = (static_cast<double>(k) + s) * plan_.dt;
        c.where = ma.centre(s);
        c.other = mb.centre(s);
        c.yaw = ma.yaw(s);
        c.margin = grid.margin;
        c.distance = footprintDistance(a, c.where, c.yaw, ma.trailerYaw(s), b, c.other, mb.yaw(s),
                                       mb.trailerYaw(s), needed);
        sample(episode, c.distance < needed, c, report);
      }
      if (last < grid.count) close(episode, report);
    }
  }
  close(episode, report);
}

void Validator::checkDiskPair(const Track& a, const Track& b) {
  const double threshold = a.radius + b.radius - options_.epsilon;
  if (threshold <= 0.0 || a.all.gap(b.all) >= threshold) return;
  const std::size_t intervals = std::max(a.intervals(), b.intervals());
  if (intervals == 0) {
    if ((a.at(0) - b.at(0)).norm() < threshold) reportRobots(a, b, 0.0, a.at(0), b.at(0));
    return;
  }
  bool inContact = false;  // contact at the end of the previous interval
  for (std::size_t c = 0; c * kChunk < intervals; ++c) {
    if (a.chunks[c].gap(b.chunks[c]) >= threshold) {
      inContact = false;
      continue;
    }
    const std::size_t end = std::min((c + 1) * kChunk, intervals);
    for (std::size_t k = c * kChunk; k < end; ++k) {
      const Eigen::Vector2d& a0 = a.at(k);
      const Eigen::Vector2d& a1 = a.at(k + 1);
      const Eigen::Vector2d& b0 = b.at(k);
      const Eigen::Vector2d& b1 = b.at(k + 1);
      const geometry::ClosestApproach approach = geometry::closestApproach(a0, a1, b0, b1);
      if (!(approach.distance < threshold)) {
        inContact = false;
        continue;
      }
      if (!inContact) {
        const double s = geometry::firstContactMovingPoints(a0, a1, b0, b1, threshold).value_or(approach.s);
        reportRobots(a, b, (static_cast<double>(k) + s) * plan_.dt, a0 + s * (a1 - a0), b0 + s * (b1 - b0));
        if (full()) return;
      }
      inContact = (a1 - b1).norm() < threshold;
    }
  }
}

}  // namespace cipher::validate_detail

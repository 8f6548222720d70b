#pragma once

// Internal to core/src/validate: the validator (the state of one validatePlan call) and the
// motion and footprint geometry its checks share. The plan's shape and the per-robot checks
// (structure, start, goal, state bounds, rest, steps, hitch angle, actions, dynamics) are in
// validate.cpp, the workspace and obstacle checks in workspace_checks.cpp, the robot-robot
// continuous collision checks in robot_pair_checks.cpp.

#include <fmt/format.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "cipher/geometry/footprint.hpp"
#include "cipher/geometry/geometry.hpp"
#include "cipher/geometry/obstacle_index.hpp"
#include "cipher/validate/validate.hpp"

namespace cipher::validate_detail {

inline constexpr double kTwoPi = 6.283185307179586476925286766559;

/// Sub-steps per step of a box footprint's sweep are capped; a step that moves farther than
/// kMaxSubSteps * sweepResolution (metres, relative) gets a proportionally larger margin.
inline constexpr int kMaxSubSteps = 1 << 14;

/// The shortest signed rotation from `from` to `to`, in [-pi, pi]: how the yaw of a box footprint
/// turns over a step (FORMATS.md).
inline double angleDelta(double from, double to) {
  return std::remainder(to - from, kTwoPi);
}

inline std::string point(const Eigen::Vector2d& p) {
  return fmt::format("({:.2f}, {:.2f})", p.x(), p.y());
}

inline std::string seconds(double t) {
  return fmt::format("t={:.3f} s", t);
}

/// Axis-aligned bounds of a set of points.
struct Bounds {
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector2d hi = Eigen::Vector2d::Constant(-std::numeric_limits<double>::infinity());

  void extend(const Eigen::Vector2d& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  void extend(const Bounds& other) {
    lo = lo.cwiseMin(other.lo);
    hi = hi.cwiseMax(other.hi);
  }
  /// Smallest distance between a point of this box and a point of `other`.
  double gap(const Bounds& other) const {
    const double dx = std::max({0.0, other.lo.x() - hi.x(), lo.x() - other.hi.x()});
    const double dy = std::max({0.0, other.lo.y() - hi.y(), lo.y() - other.hi.y()});
    return std::sqrt(dx * dx + dy * dy);
  }
};

/// A checked robot's footprint and poses, in time order, plus bounds for cheap rejection.
struct Track {
  int robot = -1;
  double radius = 0.0;  ///< bounding radius of the footprint (the disk's radius for disks)
  bool box = false;     ///< box footprint: its yaw matters
  double length = 0.0;  ///< box footprint only
  double width = 0.0;
  double bodyRadius = 0.0;               ///< bounding radius of the main body alone
  std::optional<Trailer> trailer;        ///< a trailer box behind the main (box) body
  const Footprint* footprint = nullptr;  ///< the type's (the problem outlives the validation)
  double maxTravel = 0.0;                ///< largest distance any body point moves in one step
  std::vector<Eigen::Vector2d> positions;
  std::vector<double> yaws;         ///< box footprints only
  std::vector<double> trailerYaws;  ///< with a trailer only
  std::vector<Bounds> chunks;       ///< bounds of the positions of each chunk of intervals
  Bounds all;

  /// Position at sample k, resting at the last state afterwards.
  const Eigen::Vector2d& at(std::size_t k) const { return positions[std::min(k, positions.size() - 1)]; }
  /// Yaw at sample k (box footprints), resting at the last state afterwards.
  double yawAt(std::size_t k) const { return yaws[std::min(k, yaws.size() - 1)]; }
  double yawOr0(std::size_t k) const { return box ? yawAt(k) : 0.0; }
  double trailerYawAt(std::size_t k) const {
    return trailer ? trailerYaws[std::min(k, trailerYaws.size() - 1)] : 0.0;
  }
  /// Number of straight intervals before the robot rests.
  std::size_t intervals() const { return positions.size() - 1; }
};

/// A track over one step, s in [0, 1] from sample k to k + 1: the centre moves on the straight
/// segment, the yaw turns linearly by the shortest angular difference (FORMATS.md).
struct StepMotion {
  Eigen::Vector2d c0 = Eigen::Vector2d::Zero();
  Eigen::Vector2d dc = Eigen::Vector2d::Zero();
  double yaw0 = 0.0;
  double dyaw = 0.0;
  double trailerYaw0 = 0.0;  ///< the trailer's yaw turns linearly too, by the shortest difference
  double trailerDyaw = 0.0;

  Eigen::Vector2d centre(double s) const { return c0 + s * dc; }
  double yaw(double s) const { return yaw0 + s * dyaw; }
  double trailerYaw(double s) const { return trailerYaw0 + s * trailerDyaw; }
};

inline StepMotion stepOf(const Track& track, std::size_t k) {
  StepMotion m;
  m.c0 = track.at(k);
  m.dc = track.at(k + 1) - m.c0;
  if (track.box) {
    m.yaw0 = track.yawAt(k);
    m.dyaw = angleDelta(m.yaw0, track.yawAt(k + 1));
  }
  if (track.trailer) {
    m.trailerYaw0 = track.trailerYawAt(k);
    m.trailerDyaw = angleDelta(m.trailerYaw0, track.trailerYawAt(k + 1));
  }
  return m;
}

/// How far rotation moves a body point relative to the centre over the step: at most the
/// bounding radius times the angle turned (an arc of that radius is at most that long); a trailer
/// point turns about the hitch (the centre) by the trailer's angle, at most its reach away.
inline double rotationTravel(const Track& track, const StepMotion& m) {
  const double body = track.box ? track.bodyRadius * std::abs(m.dyaw) : 0.0;
  return track.trailer ? std::max(body, track.trailer->reach() * std::abs(m.trailerDyaw)) : body;
}

/// The sub-samples of one step for a swept footprint test: `count` equal sub-steps over which
/// the bodies move at most `travel / count` relative to each other. Every instant is within half a
/// sub-step of a sub-sample, where the bodies are at most `margin` = travel / (2 count) from their
/// pose at that instant; the signed distance between two convex bodies changes by no more than
/// the distance their points move, so a contact at any instant shows at the nearest sub-sample
/// as a signed distance below `margin`.
struct SubSteps {
  int count = 1;
  double margin = 0.0;
};

inline SubSteps subStepsFor(double travel, double resolution) {
  SubSteps g;
  if (travel > 0.0) {
    const double wanted = std::ceil(travel / std::max(resolution, 1e-12));
    g.count = static_cast<int>(std::clamp(wanted, 1.0, static_cast<double>(kMaxSubSteps)));
  }
  g.margin = travel / (2.0 * g.count);
  return g;
}

/// One flagged sub-sample of a swept footprint test.
struct Contact {
  double time = 0.0;
  Eigen::Vector2d where = Eigen::Vector2d::Zero();  ///< centre of the (first) robot
  Eigen::Vector2d other = Eigen::Vector2d::Zero();  ///< centre of the other robot, if any
  double yaw = 0.0;                                 ///< yaw of the (first) robot's footprint
  double trailerYaw = 0.0;                          ///< its trailer's yaw, if it has one
  double otherYaw = 0.0;                            ///< yaw of the other robot's footprint, if any
  double otherTrailerYaw = 0.0;
  double distance = 0.0;  ///< exact signed distance there
  double margin = 0.0;    ///< the sub-step margin it was tested with
};

/// A run of consecutive flagged sub-samples: one violation, at its first sub-sample where the
/// footprints really overlap if there is one, else (a contact within the margin cannot be ruled
/// out) at its first sub-sample.
struct Episode {
  bool open = false;
  bool reported = false;
  Contact first;
};

inline geometry::OrientedBox footprintBox(const Track& track, const Eigen::Vector2d& centre, double yaw) {
  return geometry::OrientedBox::fromPose(centre, yaw, track.length, track.width);
}

/// The bodies of a track's footprint at a pose (main body, then the trailer).
inline std::vector<geometry::Body> bodiesOf(const Track& track, const Eigen::Vector2d& centre, double yaw,
                                            double trailerYaw) {
  return geometry::footprintAt(*track.footprint, centre, yaw, trailerYaw);
}

/// One validatePlan call: the plan, what it is checked against, and the report so far.
class Validator {
 public:
  Validator(const Problem& problem, const Plan& plan, const ValidationOptions& options)
      : problem_(problem),
        plan_(plan),
        options_(options),
        limit_(std::max<std::size_t>(1, options.maxViolations)) {}

  ValidationReport run();

 private:
  bool full() const { return report_.violations.size() >= limit_; }

  double timeOf(std::size_t k) const { return dtOk_ ? static_cast<double>(k) * plan_.dt : 0.0; }

  void add(ViolationKind kind, int robot, int other, double time, const Eigen::Vector2d& position,
           std::string message);

  // The plan's shape and the per-robot checks (validate.cpp).
  void checkPlanHeader();
  bool checkStructure(int robot, const Robot& spec, const Trajectory& trajectory);
  void checkStart(int robot, const Robot& spec, const Trajectory& trajectory);
  void checkGoal(int robot, const Robot& spec, const Trajectory& trajectory);
  void checkGoalYaw(int robot, const Robot& spec, const Trajectory& trajectory);
  void checkStateBounds(int robot, const RobotType& type, const Trajectory& trajectory);
  void checkRest(int robot, const RobotType& type, const Trajectory& trajectory);
  void checkSteps(int robot, const RobotType& type, const Trajectory& trajectory);
  void checkHitchAngle(int robot, const RobotType& type, const Trajectory& trajectory);
  void checkActions(int robot, const RobotType& type, const Trajectory& trajectory);
  void checkDynamics(int robot, const RobotType& type, const Trajectory& trajectory);
  static Track makeTrack(int robot, const RobotType& type, const Trajectory& trajectory);

  // The workspace and the obstacles (workspace_checks.cpp).
  bool insideWorkspace(const Eigen::Vector2d& p) const;
  void checkWorkspace(int robot, const Trajectory& trajectory);
  void checkTrailerWorkspace(const Track& track);
  static double closestOnSegment(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Box& box);
  void reportObstacle(int robot, std::size_t obstacle, double t, const Eigen::Vector2d& where);
  void checkObstacles(int robot, double radius, const Trajectory& trajectory);
  void reportBoxObstacle(const Track& track, std::size_t obstacle, const Contact& c);
  void checkBoxObstacles(const Track& track);

  // Contact episodes of the swept footprint tests, against obstacles and between robots.

  /// Feeds one sub-sample to an episode; `report` is called once per episode.
  template <typename Report>
  void sample(Episode& episode, bool flagged, const Contact& c, Report&& report) {
    if (!flagged) {
      close(episode, report);
      return;
    }
    if (!episode.open) {
      episode.open = true;
      episode.reported = false;
      episode.first = c;
    }
    if (!episode.reported && c.distance < -options_.epsilon) {
      report(c);
      episode.reported = true;
    }
  }

  template <typename Report>
  void close(Episode& episode, Report&& report) {
    if (episode.open && !episode.reported) report(episode.first);
    episode.open = false;
  }

  // Robot pairs (robot_pair_checks.cpp).
  static void buildChunks(Track& track, std::size_t horizon);
  void reportRobots(const Track& a, const Track& b, double t, const Eigen::Vector2d& pa,
                    const Eigen::Vector2d& pb);
  void checkRobotPairs(std::vector<Track>& tracks);
  void checkPair(const Track& a, const Track& b);
  void reportFootprints(const Track& a, const Track& b, const Contact& c);
  double marginBound(const Track& a, const Track& b) const;
  void checkFootprintPair(const Track& a, const Track& b);
  void checkDiskPair(const Track& a, const Track& b);

  const Problem& problem_;
  const Plan& plan_;
  const ValidationOptions& options_;
  std::size_t limit_;
  bool dtOk_ = false;
  geometry::ObstacleIndex obstacleIndex_;
  std::vector<geometry::OrientedBox> obstacleBoxes_;
  ValidationReport report_;
};

}  // namespace cipher::validate_detail

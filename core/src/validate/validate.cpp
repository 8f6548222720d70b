#include "cipher/validate/validate.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <utility>

#include "cipher/geometry/footprint.hpp"
#include "cipher/geometry/geometry.hpp"
#include "cipher/geometry/obstacle_index.hpp"

namespace cipher {

const char* toString(ViolationKind kind) {
  switch (kind) {
    case ViolationKind::NotSolved:
      return "not_solved";
    case ViolationKind::BadTimeStep:
      return "bad_time_step";
    case ViolationKind::WrongRobotCount:
      return "wrong_robot_count";
    case ViolationKind::EmptyTrajectory:
      return "empty_trajectory";
    case ViolationKind::WrongStateSize:
      return "wrong_state_size";
    case ViolationKind::NonFiniteState:
      return "non_finite_state";
    case ViolationKind::UnsupportedType:
      return "unsupported_type";
    case ViolationKind::StartMismatch:
      return "start_mismatch";
    case ViolationKind::GoalMissed:
      return "goal_missed";
    case ViolationKind::StepTooLong:
      return "step_too_long";
    case ViolationKind::OutOfWorkspace:
      return "out_of_workspace";
    case ViolationKind::ObstacleCollision:
      return "obstacle_collision";
    case ViolationKind::RobotCollision:
      return "robot_collision";
    case ViolationKind::WrongActionCount:
      return "wrong_action_count";
    case ViolationKind::ActionOutOfBounds:
      return "action_out_of_bounds";
    case ViolationKind::DynamicsMismatch:
      return "dynamics_mismatch";
    case ViolationKind::MissingActions:
      return "missing_actions";
    case ViolationKind::StateOutOfBounds:
      return "state_out_of_bounds";
    case ViolationKind::FinalVelocityNonZero:
      return "final_velocity_nonzero";
    case ViolationKind::GoalYawMissed:
      return "goal_yaw_missed";
    case ViolationKind::HitchAngleExceeded:
      return "hitch_angle_exceeded";
  }
  return "unknown";
}

namespace {

constexpr double kTwoPi = 6.283185307179586476925286766559;

/// Sub-steps per step of a box footprint's sweep are capped; a step that moves farther than
/// kMaxSubSteps * sweepResolution (metres, relative) gets a proportionally larger margin.
constexpr int kMaxSubSteps = 1 << 14;

/// |a - b| for angles, modulo 2 pi (in [0, pi]).
double angleDistance(double a, double b) {
  return std::abs(std::remainder(a - b, kTwoPi));
}

/// The shortest signed rotation from `from` to `to`, in [-pi, pi]: how the yaw of a box footprint
/// turns over a step (FORMATS.md).
double angleDelta(double from, double to) {
  return std::remainder(to - from, kTwoPi);
}

std::string point(const Eigen::Vector2d& p) {
  return fmt::format("({:.2f}, {:.2f})", p.x(), p.y());
}

std::string seconds(double t) {
  return fmt::format("t={:.3f} s", t);
}

bool allFinite(const Eigen::VectorXd& v) {
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v[i])) return false;
  }
  return true;
}

/// Whether state component `c` of `type` is an angle (compared modulo 2 pi): the yaw, and a
/// trailer's yaw.
bool isAngle(const RobotType& type, Eigen::Index c) {
  return c == type.yawIndex || (type.footprint.trailer && c == type.footprint.trailer->yawIndex);
}

/// Name of state component `index` of `type`, for messages.
std::string componentName(const RobotType& type, Eigen::Index index) {
  const auto i = static_cast<std::size_t>(index);
  if (i < type.stateNames.size()) return type.stateNames[i];
  return fmt::format("component {}", index);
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

StepMotion stepOf(const Track& track, std::size_t k) {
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
double rotationTravel(const Track& track, const StepMotion& m) {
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

SubSteps subStepsFor(double travel, double resolution) {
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

geometry::OrientedBox footprintBox(const Track& track, const Eigen::Vector2d& centre, double yaw) {
  return geometry::OrientedBox::fromPose(centre, yaw, track.length, track.width);
}

/// The bodies of a track's footprint at a pose (main body, then the trailer).
std::vector<geometry::Body> bodiesOf(const Track& track, const Eigen::Vector2d& centre, double yaw,
                                     double trailerYaw) {
  return geometry::footprintAt(*track.footprint, centre, yaw, trailerYaw);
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

/// Intervals per chunk in the robot-robot sweep: pairs whose chunk bounds are farther apart than
/// the sum of radii skip the whole chunk.
constexpr std::size_t kChunk = 16;

class Validator {
 public:
  Validator(const Problem& problem, const Plan& plan, const ValidationOptions& options)
      : problem_(problem),
        plan_(plan),
        options_(options),
        limit_(std::max<std::size_t>(1, options.maxViolations)) {}

  ValidationReport run() {
    checkPlanHeader();
    if (full() || plan_.result.size() != problem_.robots.size()) return std::move(report_);
    obstacleIndex_ = geometry::ObstacleIndex(problem_.workspace);
    obstacleBoxes_.reserve(problem_.workspace.obstacles.size());
    for (const Box& box : problem_.workspace.obstacles) {
      obstacleBoxes_.push_back(geometry::OrientedBox::fromAxisAligned(box));
    }

    std::vector<Track> tracks;
    for (std::size_t i = 0; i < problem_.robots.size() && !full(); ++i) {
      const int robot = static_cast<int>(i);
      const Robot& spec = problem_.robots[i];
      const Trajectory& trajectory = plan_.result[i];
      if (!checkStructure(robot, spec, trajectory)) continue;
      const RobotType& type = *spec.type;
      checkStart(robot, spec, trajectory);
      checkGoal(robot, spec, trajectory);
      checkGoalYaw(robot, spec, trajectory);
      checkStateBounds(robot, type, trajectory);
      checkRest(robot, type, trajectory);
      if (!dtOk_) continue;
      // Kinodynamic-only types, and any plan that carries actions of a type with dynamics: the
      // dynamics rules below bound every step instead (the single integrator's per-axis speed
      // limits allow diagonal steps longer than v_max dt).
      if (!type.kinodynamicOnly() && (trajectory.actions.empty() || !type.hasDynamics())) {
        checkSteps(robot, type, trajectory);
      }
      checkWorkspace(robot, trajectory);
      Track track = makeTrack(robot, type, trajectory);
      if (track.trailer) {
        checkHitchAngle(robot, type, trajectory);
        checkTrailerWorkspace(track);
      }
      if (track.box) {
        checkBoxObstacles(track);
      } else {
        checkObstacles(robot, track.radius, trajectory);
      }
      checkActions(robot, type, trajectory);
      tracks.push_back(std::move(track));
    }
    if (dtOk_) checkRobotPairs(tracks);
    return std::move(report_);
  }

 private:
  bool full() const { return report_.violations.size() >= limit_; }

  double timeOf(std::size_t k) const { return dtOk_ ? static_cast<double>(k) * plan_.dt : 0.0; }

  void add(ViolationKind kind, int robot, int other, double time, const Eigen::Vector2d& position,
           std::string message) {
    if (full()) return;
    Violation v;
    v.kind = kind;
    v.robot = robot;
    v.otherRobot = other;
    v.time = time;
    v.position = position;
    v.message = std::move(message);
    report_.violations.push_back(std::move(v));
  }

  void checkPlanHeader() {
    if (plan_.status != PlanStatus::Solved) {
      std::string message = fmt::format("plan status is '{}', not 'solved'", toString(plan_.status));
      if (!plan_.reason.empty()) message += ": " + plan_.reason;
      add(ViolationKind::NotSolved, -1, -1, 0.0, Eigen::Vector2d::Zero(), std::move(message));
    }
    dtOk_ = std::isfinite(plan_.dt) && plan_.dt > 0.0;
    if (!dtOk_) {
      add(ViolationKind::BadTimeStep, -1, -1, 0.0, Eigen::Vector2d::Zero(),
          fmt::format("dt = {} s is not a finite positive number of seconds", plan_.dt));
    }
    if (plan_.result.size() != problem_.robots.size()) {
      add(ViolationKind::WrongRobotCount, -1, -1, 0.0, Eigen::Vector2d::Zero(),
          fmt::format("plan has {} trajectories but the instance has {} robots", plan_.result.size(),
                      problem_.robots.size()));
    }
  }

  /// Type, sizes and finiteness. Returns false if the robot's motion cannot be checked further.
  bool checkStructure(int robot, const Robot& spec, const Trajectory& trajectory) {
    const RobotType* type = spec.type.get();
    if (type == nullptr) {
      add(ViolationKind::UnsupportedType, robot, -1, 0.0, Eigen::Vector2d::Zero(),
          fmt::format("robot {} has no robot type; the validator cannot check it", robot));
      return false;
    }
    // Geometric types are disks moving at v_max; every type with a propagator can be checked
    // against its dynamics. A box footprint needs a yaw.
    const bool footprintOk = type->footprint.shape == FootprintShape::Disk ||
                             (type->yawIndex >= 2 && type->yawIndex < type->stateDim);
    const bool trailerOk = !type->footprint.trailer || (type->footprint.trailer->yawIndex < type->stateDim &&
                                                        type->footprint.shape == FootprintShape::Box);
    if (!(type->geometricSupported || type->hasDynamics()) || !footprintOk || !trailerOk ||
        type->stateDim < 2) {
      add(ViolationKind::UnsupportedType, robot, -1, 0.0, Eigen::Vector2d::Zero(),
          fmt::format("robot {} has type '{}', which the validator cannot check yet (no dynamics)", robot,
                      type->name));
      return false;
    }
    if (trajectory.states.empty()) {
      add(ViolationKind::EmptyTrajectory, robot, -1, 0.0, Eigen::Vector2d::Zero(),
          fmt::format("robot {} has no states", robot));
      return false;
    }
    const auto& states = trajectory.states;
    for (std::size_t k = 0; k < states.size(); ++k) {
      if (states[k].size() != type->stateDim) {
        const Eigen::Vector2d where =
            states[k].size() >= 2 ? Eigen::Vector2d(states[k].head<2>()) : Eigen::Vector2d::Zero();
        add(ViolationKind::WrongStateSize, robot, -1, timeOf(k), where,
            fmt::format("robot {} state {} at {} has {} numbers; type '{}' needs {}", robot, k,
                        seconds(timeOf(k)), states[k].size(), type->name, type->stateDim));
        return false;
      }
    }
    for (std::size_t k = 0; k < states.size(); ++k) {
      if (!allFinite(states[k])) {
        add(ViolationKind::NonFiniteState, robot, -1, timeOf(k), Eigen::Vector2d::Zero(),
            fmt::format("robot {} state {} at {} contains NaN or inf", robot, k, seconds(timeOf(k))));
        return false;
      }
    }
    for (std::size_t k = 0; k < trajectory.actions.size(); ++k) {
      if (!allFinite(trajectory.actions[k])) {
        const Eigen::Vector2d where =
            k < states.size() ? Eigen::Vector2d(states[k].head<2>()) : Eigen::Vector2d::Zero();
        add(ViolationKind::NonFiniteState, robot, -1, timeOf(k), where,
            fmt::format("robot {} action {} at {}, position {} contains NaN or inf", robot, k,
                        seconds(timeOf(k)), point(where)));
        return false;
      }
    }
    return true;
  }

  void checkStart(int robot, const Robot& spec, const Trajectory& trajectory) {
    const RobotType& type = *spec.type;
    const Eigen::VectorXd& first = trajectory.states.front();
    const Eigen::Index n = std::min(first.size(), spec.start.size());
    for (Eigen::Index c = 0; c < n; ++c) {
      const double diff =
          isAngle(type, c) ? angleDistance(first[c], spec.start[c]) : std::abs(first[c] - spec.start[c]);
      if (!(diff <= options_.startTolerance)) {
        const Eigen::Vector2d where = first.head<2>();
        add(ViolationKind::StartMismatch, robot, -1, 0.0, where,
            fmt::format(
                "robot {} starts at {} at t=0.000 s, but its start is {}: {} is {:.6g} instead of {:.6g}",
                robot, point(where), spec.start.size() >= 2 ? point(spec.startPosition()) : std::string("?"),
                componentName(type, c), first[c], spec.start[c]));
        return;
      }
    }
  }

  void checkGoal(int robot, const Robot& spec, const Trajectory& trajectory) {
    if (spec.goal.size() < 2) return;
    const Eigen::Vector2d last = trajectory.states.back().head<2>();
    const double miss = (last - spec.goalPosition()).norm();
    if (!(miss <= options_.goalTolerance + options_.epsilon)) {
      const double t = timeOf(trajectory.states.size() - 1);
      add(ViolationKind::GoalMissed, robot, -1, t, last,
          fmt::format("robot {} ends at {}, position {}, {:.3f} m from its goal {} (tolerance {} m)", robot,
                      seconds(t), point(last), miss, point(spec.goalPosition()), options_.goalTolerance));
    }
  }

  /// Only with a yaw tolerance (ValidationOptions::yawTolerance >= 0) and a type with a yaw.
  void checkGoalYaw(int robot, const Robot& spec, const Trajectory& trajectory) {
    const RobotType& type = *spec.type;
    const Eigen::Index yaw = type.yawIndex;
    if (options_.yawTolerance < 0.0 || yaw < 0 || spec.goal.size() <= yaw) return;
    const Eigen::VectorXd& last = trajectory.states.back();
    const double miss = angleDistance(last[yaw], spec.goal[yaw]);
    if (!(miss <= options_.yawTolerance + options_.epsilon)) {
      const double t = timeOf(trajectory.states.size() - 1);
      const Eigen::Vector2d where = last.head<2>();
      add(ViolationKind::GoalYawMissed, robot, -1, t, where,
          fmt::format("robot {} ends at {}, position {}, with yaw {:.4f} rad, {:.4f} rad from its goal yaw "
                      "{:.4f} rad (yaw tolerance {} rad)",
                      robot, seconds(t), point(where), last[yaw], miss, spec.goal[yaw],
                      options_.yawTolerance));
    }
  }

  /// Every state component within [stateLower, stateUpper]; one violation per run of
  /// consecutive states out of bounds, at its first state.
  void checkStateBounds(int robot, const RobotType& type, const Trajectory& trajectory) {
    const std::size_t dim = std::min(type.stateLower.size(), type.stateUpper.size());
    bool bounded = false;
    for (std::size_t c = 0; c < dim; ++c) {
      bounded = bounded || std::isfinite(type.stateLower[c]) || std::isfinite(type.stateUpper[c]);
    }
    if (!bounded) return;
    const auto& states = trajectory.states;
    bool previousOut = false;
    for (std::size_t k = 0; k < states.size() && !full(); ++k) {
      const Eigen::VectorXd& state = states[k];
      bool out = false;
      for (std::size_t c = 0; c < dim && c < static_cast<std::size_t>(state.size()); ++c) {
        const double lo = type.stateLower[c];
        const double hi = type.stateUpper[c];
        const double value = state[static_cast<Eigen::Index>(c)];
        const double slack = options_.epsilon;
        if (value >= lo - slack * std::max(1.0, std::abs(lo)) &&
            value <= hi + slack * std::max(1.0, std::abs(hi)))
          continue;
        out = true;
        if (!previousOut) {
          const double t = timeOf(k);
          const Eigen::Vector2d where = state.head<2>();
          add(ViolationKind::StateOutOfBounds, robot, -1, t, where,
              fmt::format("robot {} state {} at {}, position {}: {} = {:.6g} is outside [{}, {}]", robot, k,
                          seconds(t), point(where), componentName(type, static_cast<Eigen::Index>(c)), value,
                          lo, hi));
        }
        break;
      }
      previousOut = out;
    }
  }

  /// After its last state a robot stays there for ever: a type with velocity states must have
  /// come to rest (every velocity component within restTolerance of zero).
  void checkRest(int robot, const RobotType& type, const Trajectory& trajectory) {
    if (type.velocityIndices.empty()) return;
    const Eigen::VectorXd& last = trajectory.states.back();
    std::string moving;
    for (int index : type.velocityIndices) {
      if (index < 0 || index >= last.size()) continue;
      if (std::abs(last[index]) <= options_.restTolerance) continue;
      if (!moving.empty()) moving += ", ";
      moving += fmt::format("{} = {:.6g}", componentName(type, index), last[index]);
    }
    if (moving.empty()) return;
    const double t = timeOf(trajectory.states.size() - 1);
    const Eigen::Vector2d where = last.head<2>();
    add(ViolationKind::FinalVelocityNonZero, robot, -1, t, where,
        fmt::format(
            "robot {} ends at {}, position {}, still moving: {} (every velocity component of its last "
            "state must be within {} of 0, it rests there for ever)",
            robot, seconds(t), point(where), moving, options_.restTolerance));
  }

  void checkSteps(int robot, const RobotType& type, const Trajectory& trajectory) {
    const double maxStep = type.maxSpeed * plan_.dt;
    const double allowed = maxStep + options_.epsilon * std::max(1.0, maxStep);
    const auto& states = trajectory.states;
    for (std::size_t k = 0; k + 1 < states.size() && !full(); ++k) {
      const Eigen::Vector2d a = states[k].head<2>();
      const double length = (Eigen::Vector2d(states[k + 1].head<2>()) - a).norm();
      if (!(length <= allowed)) {
        add(ViolationKind::StepTooLong, robot, -1, timeOf(k), a,
            fmt::format("robot {} moves {:.4f} m in one step from {}, position {} (at most {:.4f} m = v_max "
                        "{} m/s x dt {} s)",
                        robot, length, seconds(timeOf(k)), point(a), maxStep, type.maxSpeed, plan_.dt));
      }
    }
  }

  bool insideWorkspace(const Eigen::Vector2d& p) const {
    const Workspace& ws = problem_.workspace;
    const double e = options_.epsilon;
    return p.x() >= ws.min.x() - e && p.x() <= ws.max.x() + e && p.y() >= ws.min.y() - e &&
           p.y() <= ws.max.y() + e;
  }

  /// A straight segment stays inside the (convex) workspace iff its endpoints do, so only states
  /// are tested; the reported time is the instant the centre crosses the boundary.
  void checkWorkspace(int robot, const Trajectory& trajectory) {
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

  /// A trailer jack-knifes when |yaw - trailer_yaw| exceeds the type's hitch angle limit. Both
  /// yaws turn linearly over a step, so their difference does too and its extremes are at the
  /// samples. One violation per run of consecutive samples beyond the limit.
  void checkHitchAngle(int robot, const RobotType& type, const Trajectory& trajectory) {
    if (!type.footprint.trailer || !(type.hitchAngleMax > 0.0)) return;
    const int trailerIndex = type.footprint.trailer->yawIndex;
    bool previous = false;
    for (std::size_t k = 0; k < trajectory.states.size() && !full(); ++k) {
      const Eigen::VectorXd& state = trajectory.states[k];
      const double angle = angleDelta(state[trailerIndex], state[type.yawIndex]);
      const bool beyond = std::abs(angle) > type.hitchAngleMax + options_.epsilon;
      if (beyond && !previous) {
        add(ViolationKind::HitchAngleExceeded, robot, -1, timeOf(k), state.head<2>(),
            fmt::format(
                "robot {} jack-knifes at {}, position {}: yaw - trailer_yaw = {:.4f} rad is beyond the "
                "hitch angle limit {:.4f} rad of type '{}'",
                robot, seconds(timeOf(k)), point(state.head<2>()), angle, type.hitchAngleMax, type.name));
      }
      previous = beyond;
    }
  }

  /// The trailer's centre stays inside the workspace too. Over a step it moves on the hitch's
  /// straight segment minus a rotating offset of length hitch_length: at most hitch_length (1 -
  /// cos(dyaw / 2)) from the chord between its sample positions, so both samples inside the
  /// workspace shrunk by that much keep the whole step inside (the workspace is convex).
  void checkTrailerWorkspace(const Track& track) {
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
      if (k < track.intervals())
        sagitta = t.hitchLength * (1.0 - std::cos(0.5 * stepOf(track, k).trailerDyaw));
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
  static double closestOnSegment(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Box& box) {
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

  void reportObstacle(int robot, std::size_t obstacle, double t, const Eigen::Vector2d& where) {
    add(ViolationKind::ObstacleCollision, robot, -1, t, where,
        fmt::format("robot {} touches obstacle {} at {}, position {}", robot, obstacle, seconds(t),
                    point(where)));
  }

  /// One violation per contact episode with each obstacle, at its first instant.
  void checkObstacles(int robot, double radius, const Trajectory& trajectory) {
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

  void reportBoxObstacle(const Track& track, std::size_t obstacle, const Contact& c) {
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

  /// Box footprints against the obstacles, continuously: every step is cut into sub-steps (see
  /// SubSteps) and the exact signed distance is tested at every sub-sample with the sub-step's
  /// margin. One violation per contact episode with each obstacle.
  void checkBoxObstacles(const Track& track) {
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
          c.distance =
              boxObstacleDistance(track, c.where, c.yaw, c.trailerYaw, box, obstacleBoxes_[o], needed);
          sample(episodes[o], c.distance < needed, c, report);
        }
      }
    }
    for (std::size_t o = 0; o < obstacles.size(); ++o) {
      close(episodes[o], [&](const Contact& c) { reportBoxObstacle(track, o, c); });
    }
  }

  /// Actions are required with requireActions and for kinodynamic-only types; given actions are
  /// always checked against the bounds and the dynamics.
  void checkActions(int robot, const RobotType& type, const Trajectory& trajectory) {
    if (!trajectory.actions.empty()) {
      checkDynamics(robot, type, trajectory);
      return;
    }
    const std::size_t steps = trajectory.states.size() - 1;
    if (steps == 0 || !(options_.requireActions || type.kinodynamicOnly())) return;
    add(ViolationKind::MissingActions, robot, -1, 0.0, trajectory.states.front().head<2>(),
        fmt::format("robot {} has no actions for its {} states; {} needs {} actions, one per step", robot,
                    trajectory.states.size(),
                    type.kinodynamicOnly() ? fmt::format("type '{}' is kinodynamic: its plan", type.name)
                                           : std::string("this request requires actions: the plan"),
                    steps));
  }

  void checkDynamics(int robot, const RobotType& type, const Trajectory& trajectory) {
    const auto& states = trajectory.states;
    const auto& actions = trajectory.actions;
    if (actions.size() + 1 != states.size()) {
      add(ViolationKind::WrongActionCount, robot, -1, 0.0, states.front().head<2>(),
          fmt::format("robot {} has {} actions for {} states (needs {})", robot, actions.size(),
                      states.size(), states.size() - 1));
      return;
    }
    const bool bounded = !type.actionLower.empty() && type.actionLower.size() == type.actionUpper.size();
    for (std::size_t k = 0; k < actions.size() && !full(); ++k) {
      const Eigen::VectorXd& action = actions[k];
      const Eigen::Vector2d where = states[k].head<2>();
      const double t = timeOf(k);
      bool sizeOk = true;
      if (bounded) {
        if (static_cast<std::size_t>(action.size()) != type.actionLower.size()) {
          sizeOk = false;
          add(ViolationKind::ActionOutOfBounds, robot, -1, t, where,
              fmt::format("robot {} action {} at {}, position {} has {} components; type '{}' needs {}",
                          robot, k, seconds(t), point(where), action.size(), type.name,
                          type.actionLower.size()));
        } else {
          for (Eigen::Index c = 0; c < action.size(); ++c) {
            const auto ci = static_cast<std::size_t>(c);
            const double lo = type.actionLower[ci];
            const double hi = type.actionUpper[ci];
            if (action[c] < lo - options_.epsilon || action[c] > hi + options_.epsilon) {
              const std::string name =
                  ci < type.actionNames.size() ? type.actionNames[ci] : fmt::format("component {}", c);
              // A car's speed below its lower bound: it reverses faster than it may (or at all).
              const std::string why =
                  type.isCar() && c == 0 && action[c] < lo
                      ? fmt::format(" (reverses at {:.4g} m/s; it may reverse at most at {:.4g} m/s)",
                                    -action[c], -lo)
                      : std::string();
              add(ViolationKind::ActionOutOfBounds, robot, -1, t, where,
                  fmt::format("robot {} action {} at {}, position {}: {} = {:.6g} is outside [{}, {}]{}",
                              robot, k, seconds(t), point(where), name, action[c], lo, hi, why));
              break;
            }
          }
        }
      }
      if (!sizeOk || !type.propagate) continue;
      const Eigen::VectorXd predicted = type.propagate(states[k], action, plan_.dt);
      const Eigen::VectorXd& next = states[k + 1];
      if (predicted.size() != next.size()) {
        add(ViolationKind::DynamicsMismatch, robot, -1, t, where,
            fmt::format(
                "robot {} action {} at {}, position {}: integrating it gives {} numbers, state {} has {}",
                robot, k, seconds(t), point(where), predicted.size(), k + 1, next.size()));
        continue;
      }
      for (Eigen::Index c = 0; c < next.size(); ++c) {
        const double diff =
            isAngle(type, c) ? angleDistance(predicted[c], next[c]) : std::abs(predicted[c] - next[c]);
        if (!(diff <= options_.dynamicsTolerance)) {
          add(ViolationKind::DynamicsMismatch, robot, -1, t, where,
              fmt::format(
                  "robot {} action {} at {}, position {}: integrating it gives {} = {:.6g} but state {} has "
                  "{:.6g} (tolerance {})",
                  robot, k, seconds(t), point(where), componentName(type, c), predicted[c], k + 1, next[c],
                  options_.dynamicsTolerance));
          break;
        }
      }
    }
  }

  static Track makeTrack(int robot, const RobotType& type, const Trajectory& trajectory) {
    Track track;
    track.robot = robot;
    track.radius = type.footprint.boundingRadius();
    track.bodyRadius = type.footprint.bodyRadius();
    track.footprint = &type.footprint;
    track.trailer = type.footprint.trailer;
    // A trailer makes the footprint two bodies: swept with the sub-sample tests of boxes.
    track.box = type.footprint.shape == FootprintShape::Box || track.trailer.has_value();
    track.length = type.footprint.length;
    track.width = type.footprint.width;
    track.positions.reserve(trajectory.states.size());
    for (const Eigen::VectorXd& state : trajectory.states) track.positions.emplace_back(state.head<2>());
    if (track.box) {
      track.yaws.reserve(trajectory.states.size());
      for (const Eigen::VectorXd& state : trajectory.states) track.yaws.push_back(state[type.yawIndex]);
    }
    if (track.trailer) {
      track.trailerYaws.reserve(trajectory.states.size());
      for (const Eigen::VectorXd& state : trajectory.states)
        track.trailerYaws.push_back(state[track.trailer->yawIndex]);
    }
    for (std::size_t k = 0; k < track.intervals(); ++k) {
      const StepMotion m = stepOf(track, k);
      track.maxTravel = std::max(track.maxTravel, m.dc.norm() + rotationTravel(track, m));
    }
    return track;
  }

  /// Bounds per chunk of kChunk intervals over the common horizon, positions resting at the end.
  static void buildChunks(Track& track, std::size_t horizon) {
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

  void reportRobots(const Track& a, const Track& b, double t, const Eigen::Vector2d& pa,
                    const Eigen::Vector2d& pb) {
    add(ViolationKind::RobotCollision, a.robot, b.robot, t, pa,
        fmt::format("robot {} touches robot {} at {}, position {}; robot {} at {}", a.robot, b.robot,
                    seconds(t), point(pa), b.robot, point(pb)));
  }

  /// Every pair, every interval, exact closest approach; one violation per contact episode.
  void checkRobotPairs(std::vector<Track>& tracks) {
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

  void checkPair(const Track& a, const Track& b) {
    if (a.box || b.box) {
      checkFootprintPair(a, b);
    } else {
      checkDiskPair(a, b);
    }
  }

  void reportFootprints(const Track& a, const Track& b, const Contact& c) {
    if (c.distance < -options_.epsilon) {
      add(ViolationKind::RobotCollision, a.robot, b.robot, c.time, c.where,
          fmt::format("robot {} touches robot {} at {}, position {}; robot {} at {} (footprints overlap by "
                      "{:.4f} m)",
                      a.robot, b.robot, seconds(c.time), point(c.where), b.robot, point(c.other),
                      -c.distance));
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
  double marginBound(const Track& a, const Track& b) const {
    const double travel = a.maxTravel + b.maxTravel;
    return std::min(0.5 * travel, std::max(0.5 * options_.sweepResolution, travel / (2.0 * kMaxSubSteps)));
  }

  /// Pairs with a box footprint: a bounding-disk filter (chunks, then the exact closest approach
  /// of the centres per step), then the exact signed distance at the sub-samples of the steps
  /// where the bounding disks come close, with the sub-step margin. One violation per episode.
  void checkFootprintPair(const Track& a, const Track& b) {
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

  void checkDiskPair(const Track& a, const Track& b) {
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

  const Problem& problem_;
  const Plan& plan_;
  const ValidationOptions& options_;
  std::size_t limit_;
  bool dtOk_ = false;
  geometry::ObstacleIndex obstacleIndex_;
  std::vector<geometry::OrientedBox> obstacleBoxes_;
  ValidationReport report_;
};

}  // namespace

ValidationReport validatePlan(const Problem& problem, const Plan& plan, const ValidationOptions& options) {
  return Validator(problem, plan, options).run();
}

}  // namespace cipher

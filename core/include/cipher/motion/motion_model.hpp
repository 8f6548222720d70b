#pragma once

// How one robot follows a geometric path in time: the single motion layer every planner uses
// (prioritized planning, CIPHER's phases 3 and 5, the repairs). Built from the robot's type row:
// a geometric robot moves at will at up to v_max; a kinodynamic one follows the path with its
// type's motion primitives (kinodynamic/steering), waits only at rest and backs up only where its
// dynamics undo a step.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "cipher/kinodynamic/steering.hpp"
#include "cipher/model/plan.hpp"
#include "cipher/model/problem.hpp"
#include "cipher/motion/time_parameterization.hpp"
#include "cipher/planning/stop_condition.hpp"

namespace cipher {

/// The positions a robot passes following a path, at most one time step apart at top speed, and
/// for kinodynamic robots the states and actions of the motion primitives behind them.
struct PathFollowing {
  Eigen::VectorXd start;  ///< the state the robot follows the path from
  std::vector<Eigen::Vector2d> samples;
  std::optional<kino::PrimitiveTrack> primitives;
};

/// What every robot's motion model shares (a planner's settings).
struct MotionSettings {
  double dt = 0.1;  ///< plan time step
  /// Paths are followed with the robot types' motion primitives (trajectories carry actions that
  /// obey the dynamics) instead of at will at top speed.
  bool kinodynamic = false;
  bool goalYaw = false;  ///< kinodynamic: turn to the goal's heading at the end
  /// Kinodynamic planners that stop near the goal rather than on it (OMPL control planners):
  /// the largest distance they may stop from it (m). Motion primitives end on the goal.
  double goalTolerance = 0.1;
};

/// One robot's motion.
class MotionModel {
 public:
  MotionModel(const Robot& robot, const MotionSettings& settings) : robot_(&robot), settings_(settings) {}

  const Robot& robot() const { return *robot_; }
  const MotionSettings& settings() const { return settings_; }

  /// Longest path-sample spacing the robot covers in one time step (just under v_max * dt).
  double maxStep() const { return robot_->type->maxSpeed * settings_.dt * (1.0 - 1e-9); }
  /// How the robot follows `path` (its first vertex is the robot's start position).
  PathFollowing follow(const std::vector<Eigen::Vector2d>& path) const { return follow(robot_->start, path); }
  /// The same from any state `from` of the robot: how a repair continues a trajectory from one of
  /// its states. A moving kinodynamic robot first brakes to rest (brake); `path` begins where it
  /// stops (restPosition).
  PathFollowing follow(const Eigen::VectorXd& from, const std::vector<Eigen::Vector2d>& path) const;
  /// The fastest stop from `state` (kino::brakeToRest; only `state` for geometric robots and when
  /// at rest).
  kino::PrimitiveTrack brake(const Eigen::VectorXd& state) const;
  /// Where the robot comes to rest from state `from` (its position when it is at rest).
  Eigen::Vector2d restPosition(const Eigen::VectorXd& from) const;
  /// A trajectory along `following` that avoids `others` at every instant (the space-time search
  /// of tuneVelocity; kinodynamic robots wait only where they are at rest), or nothing.
  std::optional<Trajectory> timeAlong(const PathFollowing& following, const std::vector<MovingDisk>& others,
                                      VelocityTuningOptions tuning, const StopCondition& stop) const;
  /// follow(path) then timeAlong: the robot along `path` from its start, or from `from`.
  std::optional<Trajectory> alongPath(const std::vector<Eigen::Vector2d>& path,
                                      const std::vector<MovingDisk>& others,
                                      const VelocityTuningOptions& tuning, const StopCondition& stop) const {
    return timeAlong(follow(path), others, tuning, stop);
  }
  std::optional<Trajectory> alongPath(const Eigen::VectorXd& from, const std::vector<Eigen::Vector2d>& path,
                                      const std::vector<MovingDisk>& others,
                                      const VelocityTuningOptions& tuning, const StopCondition& stop) const {
    return timeAlong(follow(from, path), others, tuning, stop);
  }
  /// Empty when the robot can follow paths as the settings say; else why not (a kinodynamic
  /// robot that does not start at rest, a type without motion primitives).
  std::string unsupportedReason(int index) const;

 private:
  const Robot* robot_;
  MotionSettings settings_;
};

/// The first robot's unsupportedReason, or empty when every robot can follow paths.
std::string unsupportedReason(const Problem& problem, const MotionSettings& settings);

}  // namespace cipher

#pragma once

#include <Eigen/Core>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace cipher {

enum class FootprintShape { Disk, Box };

/// The family of a type's equations of motion; kinodynamic planners build their motion
/// primitives per family, with the bounds of the type's row.
enum class Dynamics {
  None,                 ///< not modelled (no propagator)
  UnicycleFirstOrder,   ///< (x, y, yaw), actions (v, w)
  UnicycleSecondOrder,  ///< (x, y, yaw, v, w), actions (a, w_dot)
  DoubleIntegrator,     ///< (x, y, vx, vy), actions (ax, ay)
};

/// The robot's body in its own frame: a disk of `radius`, or a box `length` x `width` centred
/// on the state's position and aligned with its yaw.
struct Footprint {
  FootprintShape shape = FootprintShape::Disk;
  double radius = 0.0;
  double length = 0.0;
  double width = 0.0;

  /// Radius of the smallest disk around the position that contains the footprint.
  double boundingRadius() const;
};

/// One step of a type's dynamics: integrate `action` for `dt` from `state`.
using Propagator =
    std::function<Eigen::VectorXd(const Eigen::VectorXd& state, const Eigen::VectorXd& action, double dt)>;

/// One row of the robot-type table: everything a planner or the validator needs to know about a
/// type. Adding a type is adding a row (and, for a new dynamics, a propagation function).
struct RobotType {
  std::string name;
  Footprint footprint;
  int stateDim = 3;                     ///< numbers per state in instance and plan files
  std::vector<std::string> stateNames;  ///< e.g. {"x", "y", "yaw"}
  int yawIndex = 2;                     ///< index of the heading in the state, -1 if none
  double maxSpeed = 0.0;                ///< v_max: the geometric speed limit of the position
  std::vector<double> actionLower;      ///< per-component action bounds, empty if no actions
  std::vector<double> actionUpper;
  /// Per-component state bounds (-inf/+inf where unbounded, e.g. position and yaw); the velocity
  /// states of second-order types are bounded here.
  std::vector<double> stateLower;
  std::vector<double> stateUpper;
  /// Indices of the state's velocity components: the robot is at rest (and may wait) only where
  /// all of them are zero. Empty for first-order types, which can stop at any state.
  std::vector<int> velocityIndices;
  /// Instance files may give a state this much shorter than stateDim; the missing trailing
  /// components are zero (the shared second-order instances give [x, y, yaw, v] without w).
  int omittableTrailing = 0;
  Propagator propagate;             ///< empty when the dynamics are not implemented
  bool geometricSupported = false;  ///< geometric planners accept it (a footprint moving at v_max)
  Dynamics dynamics = Dynamics::None;

  bool hasDynamics() const { return static_cast<bool>(propagate); }
  /// Only kinodynamic planners can plan it (its dynamics rule out moving at will).
  bool kinodynamicOnly() const { return hasDynamics() && !geometricSupported; }
};

/// The table of known types. Unknown names return nullptr.
const RobotType* findRobotType(std::string_view name);
const std::vector<RobotType>& robotTypes();

}  // namespace cipher

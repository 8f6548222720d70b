#pragma once

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <optional>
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
  SingleIntegrator,     ///< (x, y), actions (vx, vy)
  Car,                  ///< (x, y, yaw), actions (v, steering); kinematic bicycle
  CarWithTrailer,       ///< (x, y, yaw, trailer_yaw), actions (v, steering); one trailer on a hitch
};

/// Stable name of a family, e.g. "unicycle_first_order".
const char* toString(Dynamics dynamics);

/// A trailer pulled on a hitch at the robot's position (x, y): a `length` x `width` box whose
/// centre is `hitchLength` behind the hitch along the trailer's own heading (state component
/// `yawIndex`).
struct Trailer {
  double length = 0.0;
  double width = 0.0;
  double hitchLength = 0.0;
  int yawIndex = 3;

  /// Farthest point of the trailer from the hitch.
  double reach() const;
};

/// The robot's body in its own frame: a disk of `radius`, or a box `length` x `width` centred
/// on the state's position and aligned with its yaw; optionally a trailer behind it.
struct Footprint {
  FootprintShape shape = FootprintShape::Disk;
  double radius = 0.0;
  double length = 0.0;
  double width = 0.0;
  std::optional<Trailer> trailer;

  /// Radius of the smallest disk around the position that contains the footprint (the trailer
  /// included, at any hitch angle).
  double boundingRadius() const;
  /// The same for the main body alone.
  double bodyRadius() const;
};

/// One step of a type's dynamics: integrate `action` for `dt` from `state`.
using Propagator =
    std::function<Eigen::VectorXd(const Eigen::VectorXd& state, const Eigen::VectorXd& action, double dt)>;

/// One row of the robot-type table: everything a planner or the validator needs to know about a
/// type. Built-in rows follow the public dynobench models; a request's `robot_types` rows start
/// from one of them (docs/FORMATS.md).
struct RobotType {
  std::string name;
  /// The built-in row this one was made from (`like`); empty for built-in rows.
  std::string like;
  Footprint footprint;
  int stateDim = 3;                      ///< numbers per state in instance and plan files
  std::vector<std::string> stateNames;   ///< e.g. {"x", "y", "yaw"}
  std::vector<std::string> actionNames;  ///< e.g. {"v", "w"}
  int yawIndex = 2;                      ///< index of the heading in the state, -1 if none
  double maxSpeed = 0.0;                 ///< v_max: the geometric speed limit of the position
  std::vector<double> actionLower;       ///< per-component action bounds, empty if no actions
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
  /// Cars: distance between the axles (m); the yaw rate is v tan(steering) / wheelbase.
  double wheelbase = 0.0;
  /// Car with trailer: the largest |yaw - trailer_yaw| (rad) before the trailer jack-knifes.
  double hitchAngleMax = 0.0;
  Propagator propagate;             ///< empty when the dynamics are not implemented
  bool geometricSupported = false;  ///< geometric planners accept it (a footprint moving at v_max)
  Dynamics dynamics = Dynamics::None;

  bool hasDynamics() const { return static_cast<bool>(propagate); }
  /// Only kinodynamic planners can plan it (its dynamics rule out moving at will).
  bool kinodynamicOnly() const { return hasDynamics() && !geometricSupported; }
  /// Whether the type moves like a car: no turning on the spot.
  bool isCar() const { return dynamics == Dynamics::Car || dynamics == Dynamics::CarWithTrailer; }
};

using RobotTypePtr = std::shared_ptr<const RobotType>;

/// A state is at rest when every velocity component is within this of zero (first-order types:
/// always). The one threshold of braking, waiting and arriving, in every planner.
constexpr double kRestTolerance = 1e-9;

/// Whether `state` of a robot of `type` is at rest (it may wait there, for ever).
bool atRest(const RobotType& type, const Eigen::VectorXd& state);

/// A built-in type by its name or one of its aliases (`unicycle_first_order`, `single_integrator`,
/// the names the public db-CBS files also use). Unknown names return nullptr.
RobotTypePtr findRobotType(std::string_view name);
/// Every built-in type, in the order of docs/FORMATS.md.
const std::vector<RobotTypePtr>& robotTypes();
/// Alias -> built-in name pairs.
const std::vector<std::pair<std::string, std::string>>& robotTypeAliases();

/// One row of a request's `robot_types` list: a new type `name` made from the built-in type
/// `like` with some of its values overridden (docs/FORMATS.md, "Custom robot types").
struct RobotTypeRow {
  std::string name;
  std::string like;
  /// Overridden values by key, in the order given: one number (e.g. `radius`) or two (`size`).
  std::vector<std::pair<std::string, std::vector<double>>> values;
};

/// A key a custom row may set, for the families it applies to.
struct RobotTypeKey {
  std::string key;
  int count = 1;               ///< numbers it takes
  std::string unit;            ///< e.g. "m/s"
  double lower = 0.0;          ///< lower bound of every number: exclusive, or inclusive with lowerIncluded
  double upper = 0.0;          ///< inclusive upper bound
  std::string description;     ///< what it sets, for docs and errors
  bool lowerIncluded = false;  ///< the lower bound itself is allowed (v_reverse_max 0: never reverses)
};

/// The keys a row made from `base` may set (docs/FORMATS.md lists them all).
std::vector<RobotTypeKey> robotTypeKeys(const RobotType& base);

/// The type a row describes. `row` is its index in the list (for the field names of errors:
/// `robot_types[i].key`). Throws InputError (InvalidValue) naming the row and the field for an
/// empty or taken name (built-in names and aliases included, and `taken`), an unknown `like`, an
/// unknown key, a key that does not apply to the footprint or family, the wrong count of numbers,
/// or a value outside the key's range.
RobotTypePtr makeRobotType(const RobotTypeRow& row, int index, const std::vector<RobotTypePtr>& taken);

/// Every row of a `robot_types` list in order (later rows may not reuse earlier names).
std::vector<RobotTypePtr> makeRobotTypes(const std::vector<RobotTypeRow>& rows);

/// One line per aspect of a type, for `cipher planners` and docs: footprint, state, action,
/// bounds, the dynamics family and what plans it.
std::vector<std::string> describeRobotType(const RobotType& type);

/// Resolves a type name against the custom types of a request, then the built-in table.
RobotTypePtr resolveRobotType(std::string_view name, const std::vector<RobotTypePtr>& custom);

}  // namespace cipher

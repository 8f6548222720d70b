#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "cipher/model/plan.hpp"
#include "cipher/model/robot_types.hpp"

namespace cipher::kino {

/// A robot's exact motion along a polyline, one state per time step, made of the type's
/// rest-to-rest motion primitives: at each vertex the robot turns in place onto the next segment
/// (unicycles; forwards or backwards, whichever turn is shorter), then drives the segment with a
/// speed profile inside the type's bounds (constant speed for first-order types; accelerate,
/// cruise, brake for second-order types and the double integrator) and comes to rest at its end.
/// Every state is the type's propagator applied to the one before and its action, so the motion
/// satisfies the dynamics exactly; turning in place stays inside the footprint's bounding disk.
/// A car cannot turn in place: it shuffles (one step forwards, one backwards at its reverse
/// speed, steering opposite ways, both turning it the same way), which keeps its position within
/// about one step at that speed (reverse speed x dt: 1 cm for car_first_order_0) of the vertex,
/// then drives straight to the next vertex (exactly: it shuffles again by the small heading error
/// its drift made). The single integrator drives each segment at the fastest speed its per-axis bounds
/// allow in that direction.
struct PrimitiveTrack {
  std::vector<Eigen::VectorXd> states;   ///< states[0] is the start
  std::vector<Eigen::VectorXd> actions;  ///< actions[i] takes states[i] to states[i + 1]
  /// Where the robot may stop and wait (zero action): every state for first-order types, only the
  /// states between primitives (at rest) for types with velocity states.
  std::vector<char> restable;
  /// Whether a step may be undone by the opposite action (first-order types).
  bool reversible = false;
  int actionDim = 0;

  std::vector<Eigen::Vector2d> positions() const;
};

struct SteeringOptions {
  double dt = 0.1;
  /// Final heading to turn to at the end of the polyline (unicycles), or none (yaw free).
  std::optional<double> goalYaw;
  /// No final turn when the heading is already within this of goalYaw (rad); 0: always turn
  /// exactly onto it.
  double goalYawTolerance = 0.0;
};

/// Whether `type` has the primitives above (a propagator of a kind this module knows).
bool hasPrimitives(const RobotType& type);

/// The primitive motion along `polyline` (its first vertex is the start position) from `start`,
/// which must be at rest (velocity components zero). Throws std::invalid_argument if the type
/// has no primitives or the start is not at rest.
PrimitiveTrack followPolyline(const RobotType& type, const Eigen::VectorXd& start,
                              const std::vector<Eigen::Vector2d>& polyline, const SteeringOptions& options);

/// The fastest stop from `state`: its velocity components (speed and turn rate of a second-order
/// unicycle, the velocity of a double integrator; action component i accelerates velocity
/// component i) brought to zero with one constant deceleration within the action bounds, in
/// whole steps of dt. A robot on a primitive keeps moving the way it moves, so it stops on the
/// segment it drives (sooner than the primitive would) or on the spot it turns on. Only `state`
/// when it is at rest (always for first-order types). Throws std::invalid_argument as
/// followPolyline.
PrimitiveTrack brakeToRest(const RobotType& type, const Eigen::VectorXd& state, double dt);

/// How many steps brakeToRest takes from `state` (0 at rest), as a number: huge or infinite when
/// the type's deceleration is tiny or zero (brakeToRest then throws std::invalid_argument).
double brakingStepCount(const RobotType& type, const Eigen::VectorXd& state, double dt);

/// Continues from any `state`: brakeToRest, then followPolyline from where it stops (the first
/// vertex of `polyline` must be that position).
PrimitiveTrack continueAlong(const RobotType& type, const Eigen::VectorXd& state,
                             const std::vector<Eigen::Vector2d>& polyline, const SteeringOptions& options);

/// The trajectory that visits `track`'s states in the order of `schedule` (one state index per
/// time step, each equal to, one more or, for reversible tracks, one less than the one before;
/// staying only where the track is restable): advancing takes the track's action, waiting the
/// zero action, backing up the opposite action. The schedule must start at 0.
Trajectory realize(const PrimitiveTrack& track, const std::vector<std::size_t>& schedule);

/// The number of steps of the fastest rest-to-rest motion over `distance` with speed at most
/// `vmax` and acceleration at most `amax` under explicit Euler steps of `dt` (accelerate for k
/// steps, cruise for m, brake for k), and the acceleration it uses. Exposed for tests.
struct RestToRestProfile {
  int accelSteps = 0;
  int cruiseSteps = 0;
  double acceleration = 0.0;
  int steps() const { return 2 * accelSteps + cruiseSteps; }
};
RestToRestProfile restToRest(double distance, double vmax, double amax, double dt);

}  // namespace cipher::kino

// Motion primitives of the kinodynamic types (kino::followPolyline) and the trajectories made of
// them: exact dynamics, bounds, rest where waiting is allowed, and the path never left.

#include <gtest/gtest.h>

#include <cmath>

#include "cipher/geometry/geometry.hpp"
#include "cipher/kinodynamic/steering.hpp"
#include "cipher/model/robot_types.hpp"
#include "cipher/motion/time_parameterization.hpp"

namespace cipher {
namespace {

const RobotType& type(const char* name) {
  const RobotTypePtr t = findRobotType(name);
  EXPECT_NE(t, nullptr) << name;
  return *t;
}

Eigen::VectorXd restState(const RobotType& t, double x, double y, double yaw) {
  Eigen::VectorXd s = Eigen::VectorXd::Zero(t.stateDim);
  s[0] = x;
  s[1] = y;
  if (t.yawIndex >= 0) s[t.yawIndex] = yaw;
  return s;
}

double distanceToPolyline(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& polyline) {
  double best = (p - polyline.front()).norm();
  for (std::size_t i = 1; i < polyline.size(); ++i) {
    const Eigen::Vector2d a = polyline[i - 1];
    const Eigen::Vector2d d = polyline[i] - a;
    const double t = d.squaredNorm() > 0.0 ? std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
    best = std::min(best, (p - (a + t * d)).norm());
  }
  return best;
}

// Bounds hold up to rounding, far below the validator's epsilon (1e-9).
constexpr double kRounding = 1e-12;

// Every action within bounds, every state the propagation of the one before, every velocity
// state within bounds, rest wherever waiting is allowed.
void expectExactMotion(const RobotType& t, const std::vector<Eigen::VectorXd>& states,
                       const std::vector<Eigen::VectorXd>& actions, double dt) {
  ASSERT_EQ(actions.size() + 1, states.size());
  for (std::size_t k = 0; k < actions.size(); ++k) {
    for (Eigen::Index c = 0; c < actions[k].size(); ++c) {
      EXPECT_GE(actions[k][c], t.actionLower[static_cast<std::size_t>(c)] - kRounding) << "action " << k;
      EXPECT_LE(actions[k][c], t.actionUpper[static_cast<std::size_t>(c)] + kRounding) << "action " << k;
    }
    const Eigen::VectorXd predicted = t.propagate(states[k], actions[k], dt);
    EXPECT_LT((predicted - states[k + 1]).cwiseAbs().maxCoeff(), 1e-9) << t.name << " step " << k;
    for (Eigen::Index c = 0; c < states[k + 1].size(); ++c) {
      EXPECT_GE(states[k + 1][c], t.stateLower[static_cast<std::size_t>(c)] - kRounding) << "state " << k + 1;
      EXPECT_LE(states[k + 1][c], t.stateUpper[static_cast<std::size_t>(c)] + kRounding) << "state " << k + 1;
    }
  }
}

TEST(RestToRest, ProfileCoversTheDistanceWithinTheBoundsAndEndsAtRest) {
  const double dt = 0.1;
  for (double distance : {0.001, 0.02, 0.3, 1.0, 2.49, 7.3, 40.0}) {
    const kino::RestToRestProfile p = kino::restToRest(distance, 0.5, 0.25, dt);
    ASSERT_GT(p.steps(), 0) << distance;
    EXPECT_LE(p.acceleration, 0.25 + 1e-12) << distance;
    EXPECT_LE(p.accelSteps * p.acceleration * dt, 0.5 + 1e-12) << distance;
    double x = 0.0;
    double v = 0.0;
    for (int k = 0; k < p.steps(); ++k) {
      const double a =
          k < p.accelSteps ? p.acceleration : (k < p.accelSteps + p.cruiseSteps ? 0.0 : -p.acceleration);
      x += v * dt;
      v += a * dt;
    }
    EXPECT_NEAR(x, distance, 1e-9) << distance;
    EXPECT_NEAR(v, 0.0, 1e-12) << distance;
  }
}

TEST(RestToRest, NoFasterProfileOfThisShapeExists) {
  // Brute force over every (k, m) with fewer steps: none keeps both bounds.
  const double dt = 0.1;
  for (double distance : {0.05, 0.5, 1.7, 6.0}) {
    const kino::RestToRestProfile p = kino::restToRest(distance, 0.5, 0.25, dt);
    for (int k = 1; 2 * k < p.steps(); ++k) {
      for (int m = 0; 2 * k + m < p.steps(); ++m) {
        const double a = distance / (dt * dt * k * (k + m));
        EXPECT_TRUE(a > 0.25 * (1 - 1e-9) || k * a * dt > 0.5 * (1 - 1e-9))
            << distance << ": k=" << k << " m=" << m << " fits in " << 2 * k + m << " < " << p.steps();
      }
    }
  }
}

class PrimitivesPerType : public ::testing::TestWithParam<const char*> {};

TEST_P(PrimitivesPerType, FollowThePolylineExactlyAndComeToRestAtItsEnd) {
  const RobotType& t = type(GetParam());
  const std::vector<Eigen::Vector2d> polyline = {{1.0, 1.0}, {4.0, 1.5}, {4.5, 6.0}, {1.2, 3.0}, {1.25, 3.0}};
  const kino::PrimitiveTrack track = kino::followPolyline(t, restState(t, 1.0, 1.0, 2.0), polyline, {});
  expectExactMotion(t, track.states, track.actions, 0.1);
  ASSERT_EQ(track.restable.size(), track.states.size());
  EXPECT_LT((Eigen::Vector2d(track.states.back().head<2>()) - polyline.back()).norm(), 1e-9);
  for (const Eigen::VectorXd& s : track.states) {
    EXPECT_LT(distanceToPolyline(s.head<2>(), polyline), 1e-9) << s.transpose();
  }
  std::size_t restable = 0;
  for (std::size_t i = 0; i < track.states.size(); ++i) {
    if (track.restable[i] == 0) continue;
    ++restable;
    for (int c : t.velocityIndices) EXPECT_EQ(track.states[i][c], 0.0) << "state " << i;
  }
  EXPECT_EQ(track.restable.front(), 1);
  EXPECT_EQ(track.restable.back(), 1);
  if (t.velocityIndices.empty()) {
    EXPECT_EQ(restable, track.states.size());
    EXPECT_TRUE(track.reversible);
  } else {
    EXPECT_LT(restable, track.states.size() / 4) << "waiting only between primitives";
    EXPECT_FALSE(track.reversible);
  }
}

TEST_P(PrimitivesPerType, RealizedScheduleWithWaitsKeepsTheDynamics) {
  const RobotType& t = type(GetParam());
  const std::vector<Eigen::Vector2d> polyline = {{2.0, 2.0}, {5.0, 2.0}, {5.0, 4.0}};
  const kino::PrimitiveTrack track = kino::followPolyline(t, restState(t, 2.0, 2.0, 0.0), polyline, {});
  // Advance, waiting three steps wherever the track allows it, and back up once where it may.
  std::vector<std::size_t> schedule = {0};
  bool backedUp = false;
  for (std::size_t i = 0; i + 1 < track.states.size(); ++i) {
    if (track.restable[i] != 0 && i > 0) schedule.insert(schedule.end(), 3, i);
    if (track.reversible && !backedUp && i > 5) {
      schedule.push_back(i + 1);
      schedule.push_back(i);
      backedUp = true;
    }
    schedule.push_back(i + 1);
  }
  const Trajectory traj = kino::realize(track, schedule);
  ASSERT_EQ(traj.states.size(), schedule.size());
  expectExactMotion(t, traj.states, traj.actions, 0.1);
  EXPECT_EQ(backedUp, track.reversible);
}

// A repair continues a trajectory from any of its states: from every state of a primitive track
// the robot brakes to rest on the segment it drives (or the spot it turns on), sooner than the
// primitive would, then follows the new polyline, with exact dynamics throughout.
TEST_P(PrimitivesPerType, ContinueFromAnyStateBrakesOnTheSegmentThenFollows) {
  const RobotType& t = type(GetParam());
  const std::vector<Eigen::Vector2d> polyline = {{1.0, 1.0}, {6.0, 3.0}};
  const kino::PrimitiveTrack track = kino::followPolyline(t, restState(t, 1.0, 1.0, 0.0), polyline, {});
  std::size_t moving = 0;
  for (std::size_t i = 0; i < track.states.size(); ++i) {
    const kino::PrimitiveTrack brake = kino::brakeToRest(t, track.states[i], 0.1);
    expectExactMotion(t, brake.states, brake.actions, 0.1);
    for (int c : t.velocityIndices) EXPECT_EQ(brake.states.back()[c], 0.0) << "state " << i;
    EXPECT_EQ(brake.actions.empty(), track.restable[i] != 0) << "state " << i;
    if (!brake.actions.empty()) ++moving;
    // Stops on the segment, no farther than the primitive's own end.
    const Eigen::Vector2d stop = brake.states.back().head<2>();
    EXPECT_LT(distanceToPolyline(stop, polyline), 1e-9) << "state " << i;
    const Eigen::Vector2d from = track.states[i].head<2>();
    EXPECT_LE((stop - polyline.front()).norm(), (polyline.back() - polyline.front()).norm() + 1e-9);
    EXPECT_GE((stop - polyline.front()).norm(), (from - polyline.front()).norm() - 1e-9);
    const std::vector<Eigen::Vector2d> onward = {stop, {3.0, 5.0}};
    const kino::PrimitiveTrack next = kino::continueAlong(t, track.states[i], onward, {});
    expectExactMotion(t, next.states, next.actions, 0.1);
    EXPECT_EQ(next.states.front(), track.states[i]);
    EXPECT_LT((Eigen::Vector2d(next.states.back().head<2>()) - onward.back()).norm(), 1e-9);
    EXPECT_EQ(next.restable.front(), track.restable[i]);
  }
  EXPECT_EQ(moving > 0, !t.velocityIndices.empty());
}

TEST(Primitives, UnicyclesTurnToTheGoalYawWhenAsked) {
  for (const char* name : {"unicycle_first_order_0_sphere", "unicycle_second_order_0"}) {
    const RobotType& t = type(name);
    kino::SteeringOptions options;
    options.goalYaw = -2.5;
    const kino::PrimitiveTrack track =
        kino::followPolyline(t, restState(t, 1.0, 1.0, 0.3), {{1.0, 1.0}, {3.0, 3.0}}, options);
    expectExactMotion(t, track.states, track.actions, 0.1);
    EXPECT_NEAR(std::remainder(track.states.back()[t.yawIndex] + 2.5, 2.0 * std::acos(-1.0)), 0.0, 1e-9)
        << name;
  }
}

TEST(Primitives, NoFinalTurnWhenTheHeadingIsWithinTheGoalYawTolerance) {
  for (const char* name : {"unicycle_first_order_0_sphere", "unicycle_second_order_0"}) {
    SCOPED_TRACE(name);
    const RobotType& t = type(name);
    kino::SteeringOptions options;
    options.goalYaw = 0.3 + 0.004;
    options.goalYawTolerance = 0.005;
    const kino::PrimitiveTrack within =
        kino::followPolyline(t, restState(t, 1.0, 1.0, 0.3), {{1.0, 1.0}}, options);
    EXPECT_TRUE(within.actions.empty());
    options.goalYawTolerance = 0.003;
    const kino::PrimitiveTrack beyond =
        kino::followPolyline(t, restState(t, 1.0, 1.0, 0.3), {{1.0, 1.0}}, options);
    ASSERT_FALSE(beyond.actions.empty());
    expectExactMotion(t, beyond.states, beyond.actions, 0.1);
    EXPECT_NEAR(beyond.states.back()[t.yawIndex], 0.304, 1e-9);
  }
}

INSTANTIATE_TEST_SUITE_P(Types, PrimitivesPerType,
                         ::testing::Values("unicycle_first_order_0_sphere", "unicycle_first_order_0",
                                           "unicycle_second_order_0", "double_integrator_0",
                                           "single_integrator_0"));

// A car cannot turn on the spot: it shuffles (forwards and backwards, steering opposite ways), so
// its states leave the polyline by at most about one reverse step (0.1 m/s x 0.1 s), and it ends
// exactly on every vertex it drives to.
TEST(Primitives, CarShufflesOnTheSpotAndDrivesTheSegmentsExactly) {
  const RobotType& t = type("car_first_order_0");
  ASSERT_TRUE(kino::hasPrimitives(t));
  const std::vector<Eigen::Vector2d> polyline = {{1.0, 1.0}, {4.0, 1.5}, {4.5, 6.0}, {1.2, 3.0}, {1.25, 3.0}};
  kino::SteeringOptions options;
  options.goalYaw = 2.0;
  const kino::PrimitiveTrack track = kino::followPolyline(t, restState(t, 1.0, 1.0, -2.5), polyline, options);
  expectExactMotion(t, track.states, track.actions, 0.1);
  // The final turn to the goal's heading shuffles on the last vertex: its drift stays.
  EXPECT_LT((Eigen::Vector2d(track.states.back().head<2>()) - polyline.back()).norm(), 2e-3);
  EXPECT_NEAR(std::remainder(track.states.back()[2] - 2.0, 2.0 * std::acos(-1.0)), 0.0, 1e-9);
  double drift = 0.0;
  for (const Eigen::VectorXd& s : track.states)
    drift = std::max(drift, distanceToPolyline(s.head<2>(), polyline));
  EXPECT_LE(drift, 0.1 * 0.1 * 1.2);
  EXPECT_GT(drift, 0.0);  // it does shuffle
  EXPECT_FALSE(track.reversible);
  for (char r : track.restable) EXPECT_EQ(r, 1);
  // Every vertex is reached within a tenth of a millimetre by the straight drive into it.
  for (std::size_t v = 1; v + 1 < polyline.size(); ++v) {
    double best = 1e9;
    for (const Eigen::VectorXd& s : track.states)
      best = std::min(best, (Eigen::Vector2d(s.head<2>()) - polyline[v]).norm());
    EXPECT_LT(best, 1e-4) << "vertex " << v;
  }
  // A car that may not reverse has no primitives.
  RobotType forwardOnly = t;
  forwardOnly.actionLower[0] = 0.0;
  EXPECT_FALSE(kino::hasPrimitives(forwardOnly));
  EXPECT_FALSE(kino::hasPrimitives(type("car_first_order_with_1_trailers_0")));
}

TEST(Primitives, CarReversesAShortWayRatherThanShufflingRound) {
  const RobotType& t = type("car_first_order_0");
  // Facing +x, target 0.3 m behind: 3 s backwards beats turning round (pi at 0.69 rad/s = 4.5 s).
  const kino::PrimitiveTrack track =
      kino::followPolyline(t, restState(t, 5.0, 1.0, 0.0), {{5.0, 1.0}, {4.7, 1.0}}, {});
  ASSERT_EQ(track.actions.size(), 30u);
  for (const Eigen::VectorXd& a : track.actions) EXPECT_NEAR(a[0], -0.1, 1e-12);
}

TEST(Primitives, RefuseAStartThatIsNotAtRest) {
  const RobotType& t = type("unicycle_second_order_0");
  Eigen::VectorXd start = restState(t, 1.0, 1.0, 0.0);
  start[3] = 0.2;
  EXPECT_THROW(kino::followPolyline(t, start, {{1.0, 1.0}, {2.0, 1.0}}, {}), std::invalid_argument);
}

TEST(Primitives, RealizeRefusesWaitingWhileMoving) {
  const RobotType& t = type("double_integrator_0");
  const kino::PrimitiveTrack track =
      kino::followPolyline(t, restState(t, 1.0, 1.0, 0.0), {{1.0, 1.0}, {3.0, 1.0}}, {});
  ASSERT_EQ(track.restable[2], 0);
  EXPECT_THROW(kino::realize(track, {0, 1, 2, 2}), std::invalid_argument);
}

TEST(Primitives, FirstOrderUnicycleDrivesBackwardsRatherThanTurningAround) {
  const RobotType& t = type("unicycle_first_order_0_sphere");
  // Facing +x, goal 3 m behind: no turn, three seconds... of reverse driving at 0.5 m/s.
  const kino::PrimitiveTrack track =
      kino::followPolyline(t, restState(t, 5.0, 1.0, 0.0), {{5.0, 1.0}, {2.0, 1.0}}, {});
  ASSERT_EQ(track.actions.size(), 60u);
  for (const Eigen::VectorXd& a : track.actions) {
    EXPECT_DOUBLE_EQ(a[0], -0.5);
    EXPECT_DOUBLE_EQ(a[1], 0.0);
  }
}

}  // namespace
}  // namespace cipher

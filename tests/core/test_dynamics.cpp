// The propagators of the robot-type table against steps integrated by hand (explicit Euler, as
// docs/FORMATS.md specifies: the position moves with the velocity and heading at the START of the
// step). The expected numbers below were worked out on paper (cos/sin to 10 digits).
#include <gtest/gtest.h>

#include <cmath>
#include <initializer_list>

#include "cipher/model/robot_types.hpp"

namespace cipher {
namespace {

using Eigen::VectorXd;

VectorXd vec(std::initializer_list<double> values) {
  VectorXd v(static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (double x : values) v[i++] = x;
  return v;
}

void expectState(const VectorXd& actual, std::initializer_list<double> expected, const char* what) {
  ASSERT_EQ(actual.size(), static_cast<Eigen::Index>(expected.size())) << what;
  Eigen::Index i = 0;
  for (double x : expected) {
    EXPECT_NEAR(actual[i], x, 1e-9) << what << ", component " << i;
    ++i;
  }
}

const RobotType& type(const char* name) {
  const RobotTypePtr t = findRobotType(name);
  EXPECT_NE(t, nullptr) << name;
  return *t;
}

TEST(Propagators, UnicycleFirstOrderMatchesHandIntegration) {
  const RobotType& t = type("unicycle_first_order_0_sphere");
  ASSERT_TRUE(t.hasDynamics());
  // (1, 2, yaw 0), v = 0.5, w = 0.5 for 0.1 s: x += 0.05, yaw += 0.05.
  const VectorXd s1 = t.propagate(vec({1.0, 2.0, 0.0}), vec({0.5, 0.5}), 0.1);
  expectState(s1, {1.05, 2.0, 0.05}, "step 1");
  // v = 0.4, w = -0.5 at yaw 0.05: x += 0.04 cos(0.05) = 0.0399500104, y += 0.04 sin(0.05)
  // = 0.0019991668, yaw back to 0.
  const VectorXd s2 = t.propagate(s1, vec({0.4, -0.5}), 0.1);
  expectState(s2, {1.0899500104, 2.0019991668, 0.0}, "step 2");
}

TEST(Propagators, UnicycleSecondOrderMatchesHandIntegration) {
  const RobotType& t = type("unicycle_second_order_0");
  ASSERT_TRUE(t.hasDynamics());
  ASSERT_EQ(t.stateDim, 5);
  // (x, y, yaw, v, w) = (1, 2, 0, 0.2, 0.1), (a, w_dot) = (0.25, -0.25), dt = 0.1: the position
  // moves with the OLD v and yaw (x += 0.2 * 1 * 0.1), yaw with the old w (+= 0.01), then
  // v += 0.025, w -= 0.025.
  const VectorXd s1 = t.propagate(vec({1.0, 2.0, 0.0, 0.2, 0.1}), vec({0.25, -0.25}), 0.1);
  expectState(s1, {1.02, 2.0, 0.01, 0.225, 0.075}, "step 1");
  // (a, w_dot) = (-0.1, 0.05) at yaw 0.01, v 0.225: x += 0.0225 cos(0.01) = 0.0224988750,
  // y += 0.0225 sin(0.01) = 0.0002249963, yaw += 0.0075, v -= 0.01, w += 0.005.
  const VectorXd s2 = t.propagate(s1, vec({-0.1, 0.05}), 0.1);
  expectState(s2, {1.0424988750, 2.0002249963, 0.0175, 0.215, 0.08}, "step 2");
  // From rest, accelerating: the first step does not move the position at all.
  const VectorXd s3 = t.propagate(vec({3.0, 4.0, 1.0, 0.0, 0.0}), vec({0.25, 0.25}), 0.1);
  expectState(s3, {3.0, 4.0, 1.0, 0.025, 0.025}, "from rest");
}

TEST(Propagators, DoubleIntegratorMatchesHandIntegration) {
  const RobotType& t = type("double_integrator_0");
  ASSERT_TRUE(t.hasDynamics());
  ASSERT_EQ(t.stateDim, 4);
  // (x, y, vx, vy) = (1, 2, 0.5, -0.5), (ax, ay) = (1, 0.5): position with the old velocity.
  const VectorXd s1 = t.propagate(vec({1.0, 2.0, 0.5, -0.5}), vec({1.0, 0.5}), 0.1);
  expectState(s1, {1.05, 1.95, 0.6, -0.45}, "step 1");
  const VectorXd s2 = t.propagate(s1, vec({-1.0, 1.0}), 0.1);
  expectState(s2, {1.11, 1.905, 0.5, -0.35}, "step 2");
  const VectorXd s3 = t.propagate(s2, vec({-1.0, 1.0}), 0.1);
  expectState(s3, {1.16, 1.87, 0.4, -0.25}, "step 3");
}

TEST(Propagators, SingleIntegratorMatchesHandIntegration) {
  const RobotType& t = type("single_integrator_0");
  ASSERT_EQ(t.stateDim, 2);
  ASSERT_EQ(t.yawIndex, -1);
  expectState(t.propagate(vec({1.0, 2.0}), vec({0.5, -0.25}), 0.1), {1.05, 1.975}, "step");
  EXPECT_TRUE(t.geometricSupported);
  EXPECT_DOUBLE_EQ(t.maxSpeed, 0.5);
}

TEST(Propagators, BoxUnicycleIsTheFirstOrderUnicycleWithABoxFootprint) {
  const RobotType& t = type("unicycle_first_order_0");
  EXPECT_EQ(t.footprint.shape, FootprintShape::Box);
  EXPECT_DOUBLE_EQ(t.footprint.length, 0.5);
  EXPECT_DOUBLE_EQ(t.footprint.width, 0.25);
  expectState(t.propagate(vec({1.0, 2.0, 0.0}), vec({0.5, 0.5}), 0.1), {1.05, 2.0, 0.05}, "step");
  // Its yaw decides where the box is: only kinodynamic planners plan it.
  EXPECT_TRUE(t.kinodynamicOnly());
}

TEST(Propagators, CarMatchesHandIntegration) {
  const RobotType& t = type("car_first_order_0");
  ASSERT_TRUE(t.hasDynamics());
  // (1, 2, 0), v = 0.5, steering pi/4 (tan = 1), wheelbase 0.25: x += 0.05, yaw += 0.5 / 0.25 * 0.1.
  const VectorXd s1 = t.propagate(vec({1.0, 2.0, 0.0}), vec({0.5, std::atan(1.0)}), 0.1);
  expectState(s1, {1.05, 2.0, 0.2}, "step 1");
  // Reversing at 0.1 m/s with steering -pi/4 at yaw 0.2: x -= 0.01 cos(0.2) = 0.0098006658,
  // y -= 0.01 sin(0.2) = 0.0019866933, yaw += (-0.1)(-1) / 0.25 * 0.1 = 0.04.
  const VectorXd s2 = t.propagate(s1, vec({-0.1, -std::atan(1.0)}), 0.1);
  expectState(s2, {1.0401993342, 1.9980133067, 0.24}, "step 2");
  EXPECT_DOUBLE_EQ(t.actionLower[0], -0.1);
  EXPECT_DOUBLE_EQ(t.actionUpper[1], std::acos(-1.0) / 3.0);
}

TEST(Propagators, CarWithTrailerMatchesHandIntegration) {
  const RobotType& t = type("car_first_order_with_1_trailers_0");
  ASSERT_EQ(t.stateDim, 4);
  ASSERT_TRUE(t.footprint.trailer.has_value());
  EXPECT_DOUBLE_EQ(t.footprint.trailer->hitchLength, 0.5);
  EXPECT_DOUBLE_EQ(t.footprint.trailer->length, 0.3);
  EXPECT_DOUBLE_EQ(t.hitchAngleMax, std::acos(-1.0) / 4.0);
  // (0, 0, yaw 0.5, trailer 0), straight at 0.5 m/s: x += 0.05 cos 0.5 = 0.0438791281,
  // y += 0.05 sin 0.5 = 0.0239712769, trailer_yaw += 0.5 sin(0.5) / 0.5 * 0.1 = 0.0479425539.
  const VectorXd s1 = t.propagate(vec({0.0, 0.0, 0.5, 0.0}), vec({0.5, 0.0}), 0.1);
  expectState(s1, {0.0438791281, 0.0239712769, 0.5, 0.0479425539}, "step 1");
  // The trailer reaches 0.5 + hitch 0.5 + half its length 0.15 (at half its width 0.125).
  EXPECT_NEAR(t.footprint.boundingRadius(), std::hypot(0.65, 0.125), 1e-12);
}

TEST(RobotTypes, AliasesNameTheirBuiltInRow) {
  EXPECT_EQ(findRobotType("unicycle_first_order"), findRobotType("unicycle_first_order_0"));
  EXPECT_EQ(findRobotType("single_integrator"), findRobotType("single_integrator_0"));
  EXPECT_EQ(findRobotType("no_such_type"), nullptr);
  for (const RobotTypePtr& t : robotTypes()) {
    EXPECT_TRUE(t->hasDynamics()) << t->name;
    EXPECT_EQ(t->stateNames.size(), static_cast<std::size_t>(t->stateDim)) << t->name;
    EXPECT_EQ(t->actionNames.size(), t->actionLower.size()) << t->name;
  }
}

TEST(Propagators, TableBoundsMatchTheContract) {
  const RobotType& second = type("unicycle_second_order_0");
  EXPECT_EQ(second.footprint.shape, FootprintShape::Box);
  EXPECT_DOUBLE_EQ(second.footprint.length, 0.5);
  EXPECT_DOUBLE_EQ(second.footprint.width, 0.25);
  EXPECT_EQ(second.stateUpper[3], 0.5);
  EXPECT_EQ(second.stateLower[4], -0.5);
  EXPECT_EQ(second.actionUpper[0], 0.25);
  EXPECT_EQ(second.actionLower[1], -0.25);
  EXPECT_TRUE(second.kinodynamicOnly());
  const RobotType& di = type("double_integrator_0");
  EXPECT_EQ(di.footprint.shape, FootprintShape::Disk);
  EXPECT_DOUBLE_EQ(di.footprint.radius, 0.1);
  EXPECT_EQ(di.stateUpper[2], 1.0);
  EXPECT_EQ(di.stateLower[3], -1.0);
  EXPECT_EQ(di.actionUpper[1], 1.0);
  EXPECT_TRUE(di.kinodynamicOnly());
  EXPECT_FALSE(type("unicycle_first_order_0_sphere").kinodynamicOnly());
  EXPECT_TRUE(type("car_first_order_0").kinodynamicOnly());
}

}  // namespace
}  // namespace cipher

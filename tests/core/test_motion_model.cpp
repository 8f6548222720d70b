// The motion layer (core/motion): one robot following a path in time, with one at-rest test and
// one braking rule for every planner; and the one seed derivation (planning/seeds).

#include <gtest/gtest.h>

#include <set>

#include "cipher/motion/motion_model.hpp"
#include "cipher/planning/seeds.hpp"
#include "test_helpers.hpp"

namespace cipher {
namespace {

TEST(MotionModel, GeometricRobotsMoveAtWillAndStopAnywhere) {
  const Robot r = test::diskRobot(1.0, 1.0, 5.0, 1.0);
  const MotionModel motion(r, MotionSettings{});
  EXPECT_NEAR(motion.maxStep(), 0.05, 1e-9);
  const PathFollowing f = motion.follow({{1.0, 1.0}, {5.0, 1.0}});
  EXPECT_FALSE(f.primitives.has_value());
  for (std::size_t i = 1; i < f.samples.size(); ++i)
    EXPECT_LE((f.samples[i] - f.samples[i - 1]).norm(), 0.05);
  EXPECT_EQ(motion.brake(r.start).states.size(), 1u);
  EXPECT_EQ(motion.restPosition(r.start), r.startPosition());
  EXPECT_TRUE(motion.unsupportedReason(0).empty());
}

TEST(MotionModel, KinodynamicRobotsBrakeByTheOneRuleAndFollowPrimitives) {
  MotionSettings settings;
  settings.kinodynamic = true;
  Robot r = test::restingRobot("unicycle_second_order_0", 1.0, 1.0, 5.0, 1.0);
  const MotionModel motion(r, settings);
  const PathFollowing f = motion.follow({{1.0, 1.0}, {5.0, 1.0}});
  ASSERT_TRUE(f.primitives.has_value());
  EXPECT_FALSE(f.primitives->reversible);
  // Moving at 0.4 m/s: the brake is kino::brakeToRest's, and it ends at rest.
  Eigen::VectorXd moving = r.start;
  moving[3] = 0.4;
  const kino::PrimitiveTrack stop = motion.brake(moving);
  EXPECT_EQ(stop.states.size(), kino::brakeToRest(*r.type, moving, 0.1).states.size());
  EXPECT_TRUE(atRest(*r.type, stop.states.back()));
  EXPECT_GT(motion.restPosition(moving).x(), 1.0);
  // A start that is not at rest cannot be followed from.
  r.start[3] = 0.2;
  EXPECT_NE(MotionModel(r, settings).unsupportedReason(3).find("robot 3"), std::string::npos);
}

TEST(MotionModel, OneAtRestThreshold) {
  const RobotType& t = *findRobotType("double_integrator_0");
  Eigen::VectorXd s = Eigen::VectorXd::Zero(4);
  EXPECT_TRUE(atRest(t, s));
  s[2] = 0.5 * kRestTolerance;
  EXPECT_TRUE(atRest(t, s));
  s[3] = 2.0 * kRestTolerance;
  EXPECT_FALSE(atRest(t, s));
  // First-order types stop at any state.
  EXPECT_TRUE(atRest(*findRobotType("unicycle_first_order_0_sphere"), Eigen::Vector3d(1.0, 2.0, 3.0)));
}

TEST(Seeds, OneDerivationDistinctPerPurposeAndCoordinate) {
  EXPECT_EQ(deriveSeed(7, {seeds::kPrioritized, 0, 3}), deriveSeed(7, {seeds::kPrioritized, 0, 3}));
  std::set<std::uint64_t> seen;
  for (std::uint64_t seed : {1ULL, 2ULL}) {
    for (std::uint64_t purpose : {seeds::kPrioritized, seeds::kKinoPrioritized, seeds::kResolution}) {
      for (std::uint64_t a = 0; a < 4; ++a) {
        for (std::uint64_t b = 0; b < 4; ++b) seen.insert(deriveSeed(seed, {purpose, a, b}));
      }
    }
  }
  EXPECT_EQ(seen.size(), 2u * 3u * 16u);  // no two streams share a seed
  EXPECT_NE(deriveSeed(1, {1, 2}), deriveSeed(1, {2, 1}));
  EXPECT_EQ(deriveSeed32(9, {4}), deriveSeed(9, {4}) & 0xFFFFFFFFULL);
}

}  // namespace
}  // namespace cipher

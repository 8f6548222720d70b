// Path discretization and the space-time search that schedules a robot along its path.

#include <gtest/gtest.h>

#include <chrono>

#include "cipher/baselines/time_parameterization.hpp"
#include "cipher/geometry/geometry.hpp"

namespace cipher {
namespace {

constexpr double kRadius = 0.4;
constexpr double kStep = 0.05;  // v_max * dt

Trajectory stationary(const Eigen::Vector2d& p) {
  Trajectory t;
  t.states.push_back(Eigen::Vector3d(p.x(), p.y(), 0.0));
  return t;
}

Trajectory straightLine(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  Trajectory t;
  for (const Eigen::Vector2d& p : discretizePolyline({a, b}, kStep))
    t.states.push_back(Eigen::Vector3d(p.x(), p.y(), 0.0));
  return t;
}

// Smallest distance between two trajectories over all time, resting after arrival.
double minimumSeparation(const Trajectory& a, const Trajectory& b) {
  const std::size_t steps = std::max(a.states.size(), b.states.size());
  double best = std::numeric_limits<double>::infinity();
  auto at = [](const Trajectory& t, std::size_t k) -> Eigen::Vector2d {
    return t.states[std::min(k, t.states.size() - 1)].head<2>();
  };
  for (std::size_t k = 0; k + 1 < steps; ++k) {
    best = std::min(best, geometry::closestApproach(at(a, k), at(a, k + 1), at(b, k), at(b, k + 1)).distance);
  }
  return best;
}

TEST(DiscretizePolyline, KeepsEveryVertexAndNeverStepsTooFar) {
  const std::vector<Eigen::Vector2d> polyline = {
      {0.0, 0.0}, {1.0, 0.0}, {1.0, 0.33}, {1.0, 0.33}, {0.0, 2.0}};
  const auto samples = discretizePolyline(polyline, kStep);
  for (const Eigen::Vector2d& v : polyline) {
    const bool found = std::any_of(samples.begin(), samples.end(),
                                   [&](const Eigen::Vector2d& s) { return (s - v).norm() == 0.0; });
    EXPECT_TRUE(found) << v.transpose();
  }
  for (std::size_t k = 1; k < samples.size(); ++k) {
    EXPECT_LE((samples[k] - samples[k - 1]).norm(), kStep + 1e-12);
    EXPECT_GT((samples[k] - samples[k - 1]).norm(), 0.0);
  }
  EXPECT_EQ(samples.front(), polyline.front());
  EXPECT_EQ(samples.back(), polyline.back());
}

TEST(TuneVelocity, GoesStraightWhenNobodyIsInTheWay) {
  const auto samples = discretizePolyline({{0.0, 0.0}, {2.0, 0.0}}, kStep);
  const auto t =
      tuneVelocity(samples, kRadius, Eigen::Vector3d(0.0, 0.0, 0.3), 2, {}, {}, StopCondition::after(5.0));
  ASSERT_TRUE(t.has_value());
  EXPECT_EQ(t->states.size(), samples.size());  // one sample per step: full speed, no waiting
  EXPECT_EQ(t->states.front(), Eigen::VectorXd(Eigen::Vector3d(0.0, 0.0, 0.3)));
  EXPECT_DOUBLE_EQ(t->states.back()[0], 2.0);
}

TEST(TuneVelocity, WaitsForACrossingRobotInsteadOfTouchingIt) {
  const Trajectory crossing = straightLine({5.0, -3.0}, {5.0, 3.0});
  const auto samples = discretizePolyline({{2.0, 0.0}, {8.0, 0.0}}, kStep);
  const std::vector<MovingDisk> others = {{&crossing, kRadius}};
  const auto t = tuneVelocity(samples, kRadius, Eigen::Vector3d(2.0, 0.0, 0.0), 2, others, {},
                              StopCondition::after(5.0));
  ASSERT_TRUE(t.has_value());
  EXPECT_GT(t->states.size(), samples.size());  // it had to wait
  EXPECT_GE(minimumSeparation(*t, crossing), 2 * kRadius);
}

TEST(TuneVelocity, DoesNotStopWhereARobotWillPassLater) {
  // The path ends on the line another robot sweeps much later: the robot may only come to rest
  // once that robot has gone by.
  Trajectory late = stationary({5.0, -3.0});
  for (int k = 0; k < 300; ++k) late.states.push_back(late.states.back());
  for (const Eigen::Vector2d& p : discretizePolyline({{5.0, -3.0}, {5.0, 3.0}}, kStep)) {
    late.states.push_back(Eigen::Vector3d(p.x(), p.y(), 0.0));
  }
  const auto samples = discretizePolyline({{2.0, 0.0}, {5.0, 0.0}}, kStep);
  const std::vector<MovingDisk> others = {{&late, kRadius}};
  const auto t = tuneVelocity(samples, kRadius, Eigen::Vector3d(2.0, 0.0, 0.0), 2, others, {},
                              StopCondition::after(5.0));
  ASSERT_TRUE(t.has_value());
  EXPECT_GE(t->states.size(), late.states.size() - 100);
  EXPECT_GE(minimumSeparation(*t, late), 2 * kRadius);
}

TEST(TuneVelocity, FailsWhenARobotRestsOnThePathForEver) {
  const Trajectory blocker = stationary({5.0, 0.0});
  const auto samples = discretizePolyline({{2.0, 0.0}, {8.0, 0.0}}, kStep);
  const std::vector<MovingDisk> others = {{&blocker, kRadius}};
  VelocityTuningOptions options;
  options.horizonFactor = 1;
  EXPECT_FALSE(tuneVelocity(samples, kRadius, Eigen::Vector3d(2.0, 0.0, 0.0), 2, others, options,
                            StopCondition::after(5.0))
                   .has_value());
}

TEST(TuneVelocity, HonoursTheStopCondition) {
  const Trajectory blocker = stationary({5.0, 0.0});
  const auto samples = discretizePolyline({{2.0, 0.0}, {8.0, 0.0}}, kStep);
  const std::vector<MovingDisk> others = {{&blocker, kRadius}};
  CancelToken cancel;
  cancel.cancel();
  VelocityTuningOptions options;
  options.horizonFactor = 1000;  // without the cancel this search would run for a long time
  const auto started = std::chrono::steady_clock::now();
  EXPECT_FALSE(tuneVelocity(samples, kRadius, Eigen::Vector3d(2.0, 0.0, 0.0), 2, others, options,
                            StopCondition::after(60.0, cancel))
                   .has_value());
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count(), 0.1);
}

}  // namespace
}  // namespace cipher

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <random>

#include "cipher/geometry/geometry.hpp"
#include "cipher/model/problem.hpp"

namespace cipher {
namespace {

using Eigen::Vector2d;

Box makeBox(double cx, double cy, double w, double h) {
  Box b;
  b.center = Vector2d(cx, cy);
  b.size = Vector2d(w, h);
  return b;
}

/// Box [4, 6] x [4, 6].
Box unitBox() {
  return makeBox(5.0, 5.0, 2.0, 2.0);
}

Workspace workspaceWith(const Box& box) {
  Workspace ws;
  ws.min = Vector2d(0.0, 0.0);
  ws.max = Vector2d(10.0, 10.0);
  ws.obstacles = {box};
  return ws;
}

/// Dense-sampling reference for the distance from a moving point to a box.
double sampledSegmentBoxDistance(const Vector2d& a, const Vector2d& b, const Box& box, int samples) {
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= samples; ++i) {
    const double s = static_cast<double>(i) / samples;
    best = std::min(best, geometry::pointBoxDistance(a + s * (b - a), box));
  }
  return best;
}

TEST(GeometryPointBox, DistanceIsZeroInsideAndOnTheBoundary) {
  EXPECT_DOUBLE_EQ(geometry::pointBoxDistance(Vector2d(5.0, 5.0), unitBox()), 0.0);
  EXPECT_DOUBLE_EQ(geometry::pointBoxDistance(Vector2d(6.0, 5.5), unitBox()), 0.0);
  EXPECT_DOUBLE_EQ(geometry::pointBoxDistance(Vector2d(4.0, 4.0), unitBox()), 0.0);
}

TEST(GeometryPointBox, DistanceToASideIsPerpendicular) {
  EXPECT_DOUBLE_EQ(geometry::pointBoxDistance(Vector2d(7.5, 5.0), unitBox()), 1.5);
  EXPECT_DOUBLE_EQ(geometry::pointBoxDistance(Vector2d(5.2, 3.0), unitBox()), 1.0);
}

TEST(GeometryPointBox, DistanceToACornerIsEuclidean) {
  EXPECT_DOUBLE_EQ(geometry::pointBoxDistance(Vector2d(9.0, 10.0), unitBox()), 5.0);
  EXPECT_DOUBLE_EQ(geometry::pointBoxDistance(Vector2d(1.0, 1.0), unitBox()), std::sqrt(18.0));
}

TEST(GeometrySegmentBox, DistanceIsZeroWhenTheSegmentCrossesTheBox) {
  // Both endpoints are outside, the segment passes through the middle.
  EXPECT_DOUBLE_EQ(geometry::segmentBoxDistance(Vector2d(2.0, 5.0), Vector2d(8.0, 5.0), unitBox()), 0.0);
  // Diagonal that only cuts off the corner (6, 6).
  EXPECT_DOUBLE_EQ(geometry::segmentBoxDistance(Vector2d(5.5, 6.3), Vector2d(6.3, 5.5), unitBox()), 0.0);
  // Segment ending inside.
  EXPECT_DOUBLE_EQ(geometry::segmentBoxDistance(Vector2d(0.0, 0.0), Vector2d(4.5, 4.5), unitBox()), 0.0);
}

TEST(GeometrySegmentBox, DistanceParallelToASideIsTheGap) {
  EXPECT_NEAR(geometry::segmentBoxDistance(Vector2d(3.0, 6.3), Vector2d(7.0, 6.3), unitBox()), 0.3, 1e-12);
}

TEST(GeometrySegmentBox, DistancePassingACornerIsTheCornerToSegmentDistance) {
  // The line x + y = 13 passes the corner (6, 6) at distance 1 / sqrt(2); both endpoints are
  // farther away.
  const double d = geometry::segmentBoxDistance(Vector2d(5.0, 8.0), Vector2d(8.0, 5.0), unitBox());
  EXPECT_NEAR(d, 1.0 / std::sqrt(2.0), 1e-12);
  EXPECT_GT(geometry::pointBoxDistance(Vector2d(5.0, 8.0), unitBox()), d);
  EXPECT_GT(geometry::pointBoxDistance(Vector2d(8.0, 5.0), unitBox()), d);
}

TEST(GeometrySegmentBox, DistanceIsTheNearerEndpointWhenPointingAway) {
  EXPECT_NEAR(geometry::segmentBoxDistance(Vector2d(7.0, 5.0), Vector2d(9.0, 5.0), unitBox()), 1.0, 1e-12);
}

TEST(GeometrySegmentBox, DegenerateSegmentEqualsPointDistance) {
  const Vector2d p(8.0, 9.0);
  EXPECT_DOUBLE_EQ(geometry::segmentBoxDistance(p, p, unitBox()), geometry::pointBoxDistance(p, unitBox()));
  const Vector2d inside(5.0, 4.5);
  EXPECT_DOUBLE_EQ(geometry::segmentBoxDistance(inside, inside, unitBox()), 0.0);
}

TEST(GeometrySegmentBox, AgreesWithDenseSamplingOnRandomSegments) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> coord(0.0, 10.0);
  const Box box = makeBox(5.0, 5.0, 2.0, 1.0);
  for (int trial = 0; trial < 500; ++trial) {
    const Vector2d a(coord(rng), coord(rng));
    const Vector2d b(coord(rng), coord(rng));
    const double exact = geometry::segmentBoxDistance(a, b, box);
    const double sampled = sampledSegmentBoxDistance(a, b, box, 2000);
    // Sampling can only overestimate the minimum, by at most half a sample spacing.
    EXPECT_LE(exact, sampled + 1e-12) << "trial " << trial;
    EXPECT_GE(exact, sampled - 0.5 * (b - a).norm() / 2000.0 - 1e-12) << "trial " << trial;
  }
}

TEST(GeometryPointSegment, DistanceToInteriorAndEndpoints) {
  const Vector2d a(0.0, 0.0);
  const Vector2d b(4.0, 0.0);
  EXPECT_DOUBLE_EQ(geometry::pointSegmentDistance(Vector2d(2.0, 3.0), a, b), 3.0);
  EXPECT_DOUBLE_EQ(geometry::pointSegmentDistance(Vector2d(-3.0, 4.0), a, b), 5.0);
  EXPECT_DOUBLE_EQ(geometry::pointSegmentDistance(Vector2d(7.0, -4.0), a, b), 5.0);
  EXPECT_DOUBLE_EQ(geometry::pointSegmentDistance(Vector2d(1.0, 0.0), a, b), 0.0);
  EXPECT_DOUBLE_EQ(geometry::pointSegmentDistance(Vector2d(3.0, 4.0), a, a), 5.0);
}

TEST(GeometryClosestApproach, CrossingPointsMeetHalfwayBetweenSamples) {
  // Perpendicular paths through (5, 5), both reaching it at s = 0.5.
  const auto ca = geometry::closestApproach(Vector2d(4.0, 5.0), Vector2d(6.0, 5.0), Vector2d(5.0, 4.0),
                                            Vector2d(5.0, 6.0));
  EXPECT_NEAR(ca.distance, 0.0, 1e-12);
  EXPECT_NEAR(ca.s, 0.5, 1e-12);
}

TEST(GeometryClosestApproach, HeadOnInOffsetLanesPassesAtTheLaneGap) {
  const auto ca = geometry::closestApproach(Vector2d(0.0, 0.0), Vector2d(1.0, 0.0), Vector2d(0.8, 0.5),
                                            Vector2d(-0.2, 0.5));
  EXPECT_NEAR(ca.distance, 0.5, 1e-12);
  EXPECT_NEAR(ca.s, 0.4, 1e-12);
}

TEST(GeometryClosestApproach, ParallelMotionKeepsAConstantDistance) {
  const auto ca = geometry::closestApproach(Vector2d(0.0, 0.0), Vector2d(1.0, 1.0), Vector2d(3.0, 4.0),
                                            Vector2d(4.0, 5.0));
  EXPECT_DOUBLE_EQ(ca.distance, 5.0);
  EXPECT_DOUBLE_EQ(ca.s, 0.0);
}

TEST(GeometryClosestApproach, ClampsToTheIntervalWhenStillApproaching) {
  // They would meet at s = 2, outside the interval: the closest instant is its end.
  const auto ca = geometry::closestApproach(Vector2d(0.0, 0.0), Vector2d(1.0, 0.0), Vector2d(4.0, 0.0),
                                            Vector2d(3.0, 0.0));
  EXPECT_DOUBLE_EQ(ca.s, 1.0);
  EXPECT_DOUBLE_EQ(ca.distance, 2.0);
}

TEST(GeometryDiskClear, DistanceEqualToRadiusCountsAsClear) {
  const Workspace ws = workspaceWith(unitBox());
  EXPECT_TRUE(geometry::diskClearOfObstacles(Vector2d(7.0, 5.0), 1.0, ws));
  EXPECT_FALSE(geometry::diskClearOfObstacles(Vector2d(6.99, 5.0), 1.0, ws));
  EXPECT_TRUE(geometry::diskClearOfObstacles(Vector2d(1.0, 1.0), 0.4, Workspace{}));
}

TEST(GeometrySweptDisk, DetectsACornerClipBetweenTwoClearEndpoints) {
  const Workspace ws = workspaceWith(unitBox());
  const Vector2d a(5.5, 7.3);
  const Vector2d b(7.3, 5.5);
  // Both endpoints are 1.3 from the box; the sweep passes 0.57 from the corner (6, 6).
  ASSERT_TRUE(geometry::diskClearOfObstacles(a, 0.6, ws));
  ASSERT_TRUE(geometry::diskClearOfObstacles(b, 0.6, ws));
  EXPECT_NEAR(geometry::segmentBoxDistance(a, b, unitBox()), 0.8 / std::sqrt(2.0), 1e-12);
  EXPECT_FALSE(geometry::sweptDiskClearOfObstacles(a, b, 0.6, ws));
  EXPECT_TRUE(geometry::sweptDiskClearOfObstacles(a, b, 0.5, ws));
}

TEST(GeometryFirstContact, SegmentHitsAFlatSideAtTheExpandedFace) {
  // Moving +x along y = 5 towards the side x = 4: within 0.4 once x >= 3.6.
  const auto s = geometry::firstContactSegmentBox(Vector2d(2.0, 5.0), Vector2d(4.0, 5.0), unitBox(), 0.4);
  ASSERT_TRUE(s.has_value());
  EXPECT_NEAR(*s, 0.8, 1e-12);
}

TEST(GeometryFirstContact, SegmentHitsARoundedCorner) {
  // Moving -y along x = 6.3, the rounded corner at (6, 6) of radius 0.5 is reached at
  // y = 6 + sqrt(0.25 - 0.09) = 6.4.
  const auto s = geometry::firstContactSegmentBox(Vector2d(6.3, 8.0), Vector2d(6.3, 6.0), unitBox(), 0.5);
  ASSERT_TRUE(s.has_value());
  EXPECT_NEAR(*s, 0.8, 1e-12);
}

TEST(GeometryFirstContact, SegmentStartingInContactReturnsZeroAndMissReturnsNothing) {
  const auto inside =
      geometry::firstContactSegmentBox(Vector2d(6.2, 5.0), Vector2d(9.0, 5.0), unitBox(), 0.4);
  ASSERT_TRUE(inside.has_value());
  EXPECT_DOUBLE_EQ(*inside, 0.0);
  EXPECT_FALSE(geometry::firstContactSegmentBox(Vector2d(7.0, 8.0), Vector2d(9.0, 8.0), unitBox(), 0.4));
  // Passing the corner (6, 6) at 0.6 > 0.5.
  EXPECT_FALSE(geometry::firstContactSegmentBox(Vector2d(6.6, 8.0), Vector2d(6.6, 2.0), unitBox(), 0.5));
}

TEST(GeometryFirstContact, SegmentAgreesWithDenseSampling) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> coord(2.0, 8.0);
  const Box box = makeBox(5.0, 5.0, 1.0, 2.0);
  const int samples = 5000;
  for (int trial = 0; trial < 300; ++trial) {
    const Vector2d a(coord(rng), coord(rng));
    const Vector2d b(coord(rng), coord(rng));
    const double r = 0.4;
    const auto exact = geometry::firstContactSegmentBox(a, b, box, r);
    std::optional<double> sampled;
    for (int i = 0; i <= samples && !sampled; ++i) {
      const double s = static_cast<double>(i) / samples;
      if (geometry::pointBoxDistance(a + s * (b - a), box) <= r) sampled = s;
    }
    if (sampled) {
      ASSERT_TRUE(exact.has_value()) << "trial " << trial;
      EXPECT_LE(*exact, *sampled + 1e-12) << "trial " << trial;
      EXPECT_GE(*exact, *sampled - 1.0 / samples - 1e-12) << "trial " << trial;
    } else if (exact) {
      // A contact shorter than the sample spacing: it must be a graze.
      EXPECT_NEAR(geometry::segmentBoxDistance(a, b, box), r, 1e-3) << "trial " << trial;
    }
  }
}

TEST(GeometryFirstContact, MovingPointsHeadOnTouchWhenGapEqualsDistance) {
  // Gap closes from 4 to 0 over the interval: within 0.8 once 4 - 4 s <= 0.8.
  const auto s = geometry::firstContactMovingPoints(Vector2d(0.0, 0.0), Vector2d(2.0, 0.0),
                                                    Vector2d(4.0, 0.0), Vector2d(2.0, 0.0), 0.8);
  ASSERT_TRUE(s.has_value());
  EXPECT_NEAR(*s, 0.8, 1e-12);
}

TEST(GeometryFirstContact, MovingPointsThatStayApartNeverTouch) {
  EXPECT_FALSE(geometry::firstContactMovingPoints(Vector2d(0.0, 0.0), Vector2d(1.0, 0.0), Vector2d(0.0, 1.0),
                                                  Vector2d(1.0, 1.0), 0.8));
  EXPECT_FALSE(geometry::firstContactMovingPoints(Vector2d(0.0, 0.0), Vector2d(1.0, 0.0), Vector2d(1.0, 0.9),
                                                  Vector2d(0.0, 0.9), 0.8));
  const auto already = geometry::firstContactMovingPoints(Vector2d(0.0, 0.0), Vector2d(1.0, 0.0),
                                                          Vector2d(0.5, 0.0), Vector2d(1.5, 0.0), 0.8);
  ASSERT_TRUE(already.has_value());
  EXPECT_DOUBLE_EQ(*already, 0.0);
}

}  // namespace
}  // namespace cipher

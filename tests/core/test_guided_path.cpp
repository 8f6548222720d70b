// Single-robot RRT-Connect paths, plain and region-guided.

#include <gtest/gtest.h>

#include "cipher/geometry/geometry.hpp"
#include "cipher/guided/guided_path.hpp"
#include "test_helpers.hpp"

namespace cipher {
namespace {

// A wall down the middle with a way round on either side.
Workspace wallWorkspace() {
  Workspace ws;
  ws.min = Eigen::Vector2d(0.0, 0.0);
  ws.max = Eigen::Vector2d(20.0, 20.0);
  ws.obstacles = {{Eigen::Vector2d(10.0, 10.0), Eigen::Vector2d(2.0, 14.0)}};
  return ws;
}

bool passesLeft(const std::vector<Eigen::Vector2d>& path) {
  return std::any_of(path.begin(), path.end(), [](const Eigen::Vector2d& p) { return p.x() < 9.0; });
}

void expectCollisionFree(const Workspace& ws, const std::vector<Eigen::Vector2d>& path, double radius) {
  for (std::size_t i = 1; i < path.size(); ++i) {
    EXPECT_TRUE(geometry::sweptDiskClearOfObstacles(path[i - 1], path[i], radius, ws)) << i;
  }
}

TEST(GuidedPath, StraightLineWhenNothingIsInTheWay) {
  const Workspace ws = test::openProblem(10.0).workspace;
  const auto path = planDiskPath(ws, 0.4, {1.0, 1.0}, {9.0, 8.0}, {}, {}, 1, StopCondition::after(5.0));
  ASSERT_TRUE(path.has_value());
  ASSERT_EQ(path->size(), 2U);
  EXPECT_EQ(path->front(), Eigen::Vector2d(1.0, 1.0));
  EXPECT_EQ(path->back(), Eigen::Vector2d(9.0, 8.0));
}

TEST(GuidedPath, FindsAWayRoundAWallAndEndsExactlyOnTheGoal) {
  const Workspace ws = wallWorkspace();
  const auto path = planDiskPath(ws, 0.4, {10.0, 1.5}, {10.0, 18.5}, {}, {}, 3, StopCondition::after(5.0));
  ASSERT_TRUE(path.has_value());
  EXPECT_EQ(path->front(), Eigen::Vector2d(10.0, 1.5));
  EXPECT_EQ(path->back(), Eigen::Vector2d(10.0, 18.5));
  expectCollisionFree(ws, *path, 0.4);
}

// A start 0.01 m from the wall (closer than the 0.02 m clearance, as a replan's start mid-plan
// may be): the path steps straight out, then goes round; a start touching the wall has none.
TEST(GuidedPath, AStartCloserThanTheClearanceStepsOutFirst) {
  const Workspace ws = wallWorkspace();
  PathPlanningOptions options;
  options.clearance = 0.02;
  const Eigen::Vector2d start(8.59, 10.0);  // the wall's face is at x = 9, the disk's r = 0.4
  const auto path = planDiskPath(ws, 0.4, start, {11.5, 10.0}, {}, options, 3, StopCondition::after(5.0));
  ASSERT_TRUE(path.has_value());
  EXPECT_EQ(path->front(), start);
  ASSERT_GE(path->size(), 3U);
  EXPECT_LT((*path)[1].x(), start.x());  // away from the wall
  EXPECT_LE((path->at(1) - start).norm(), 3 * 0.02 + 1e-12);
  expectCollisionFree(ws, *path, 0.4);
  EXPECT_FALSE(planDiskPath(ws, 0.4, {8.7, 10.0}, {11.5, 10.0}, {}, options, 3, StopCondition::after(5.0)));
}

TEST(GuidedPath, RegionGuideSteersThePathThroughItsCells) {
  const Workspace ws = wallWorkspace();
  RegionGuide left;
  left.cells = {Eigen::AlignedBox2d(Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(8.0, 20.0))};
  left.bias = 0.9;
  RegionGuide right;
  right.cells = {Eigen::AlignedBox2d(Eigen::Vector2d(12.0, 0.0), Eigen::Vector2d(20.0, 20.0))};
  right.bias = 0.9;
  int leftWhenGuidedLeft = 0;
  int leftWhenGuidedRight = 0;
  const int seeds = 20;
  for (int seed = 1; seed <= seeds; ++seed) {
    PathPlanningOptions options;
    options.guide = &left;
    const auto a =
        planDiskPath(ws, 0.4, {10.0, 1.5}, {10.0, 18.5}, {}, options, seed, StopCondition::after(5.0));
    options.guide = &right;
    const auto b =
        planDiskPath(ws, 0.4, {10.0, 1.5}, {10.0, 18.5}, {}, options, seed, StopCondition::after(5.0));
    ASSERT_TRUE(a && b);
    expectCollisionFree(ws, *a, 0.4);
    leftWhenGuidedLeft += passesLeft(*a) ? 1 : 0;
    leftWhenGuidedRight += passesLeft(*b) ? 1 : 0;
  }
  EXPECT_GE(leftWhenGuidedLeft, seeds * 8 / 10);
  EXPECT_LE(leftWhenGuidedRight, seeds * 2 / 10);
}

TEST(GuidedPath, StaticDisksAreAvoidedUnlessTheyBlockTheEndpoints) {
  const Workspace ws = test::openProblem(10.0).workspace;
  const std::vector<omplx::DiskSet::StaticDisk> disks = {{Eigen::Vector2d(5.0, 5.0), 0.4}};
  const auto path = planDiskPath(ws, 0.4, {1.0, 5.0}, {9.0, 5.0}, disks, {}, 2, StopCondition::after(5.0));
  ASSERT_TRUE(path.has_value());
  for (std::size_t i = 1; i < path->size(); ++i) {
    EXPECT_GE(geometry::pointSegmentDistance({5.0, 5.0}, (*path)[i - 1], (*path)[i]), 0.8);
  }
  EXPECT_FALSE(
      planDiskPath(ws, 0.4, {5.0, 5.3}, {9.0, 5.0}, disks, {}, 2, StopCondition::after(1.0)).has_value());
}

TEST(GuidedPath, SameSeedSamePath) {
  const Workspace ws = wallWorkspace();
  const auto a = planDiskPath(ws, 0.4, {10.0, 1.5}, {10.0, 18.5}, {}, {}, 11, StopCondition::after(5.0));
  const auto b = planDiskPath(ws, 0.4, {10.0, 1.5}, {10.0, 18.5}, {}, {}, 11, StopCondition::after(5.0));
  ASSERT_TRUE(a && b);
  EXPECT_EQ(*a, *b);
}

}  // namespace
}  // namespace cipher

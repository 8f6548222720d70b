#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "cipher/geometry/geometry.hpp"
#include "cipher/geometry/obstacle_index.hpp"
#include "cipher/model/problem.hpp"

namespace cipher {
namespace {

using Eigen::Vector2d;

/// Boxes of 0.5-6 m scattered over (and a little beyond) a 100 x 60 m workspace, some touching
/// the border, plus a few thin walls: the shapes the generated and shared maps carry.
Workspace scatteredBoxes(unsigned seed, int count) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> x(-2.0, 102.0);
  std::uniform_real_distribution<double> y(-2.0, 62.0);
  std::uniform_real_distribution<double> size(0.5, 6.0);
  Workspace ws;
  ws.min = Vector2d(0.0, 0.0);
  ws.max = Vector2d(100.0, 60.0);
  for (int k = 0; k < count; ++k) {
    Box box;
    box.center = Vector2d(x(rng), y(rng));
    box.size = k % 7 == 0 ? Vector2d(size(rng) * 5.0, 0.1) : Vector2d(size(rng), size(rng));
    ws.obstacles.push_back(box);
  }
  return ws;
}

bool overlaps(const Box& box, const Vector2d& lo, const Vector2d& hi) {
  return !(box.lower().x() > hi.x() || box.upper().x() < lo.x() || box.lower().y() > hi.y() ||
           box.upper().y() < lo.y());
}

TEST(ObstacleIndex, VisitsEveryOverlappingBoxExactlyOnce) {
  for (const int count : {1, 5, 300}) {
    const Workspace ws = scatteredBoxes(7U + static_cast<unsigned>(count), count);
    const geometry::ObstacleIndex index(ws);
    ASSERT_EQ(index.size(), ws.obstacles.size());
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> x(-10.0, 110.0);
    std::uniform_real_distribution<double> y(-10.0, 70.0);
    std::uniform_real_distribution<double> span(0.0, 15.0);
    for (int q = 0; q < 2000; ++q) {
      const Vector2d lo(x(rng), y(rng));
      const Vector2d hi = lo + Vector2d(span(rng), span(rng));
      std::vector<std::size_t> seen;
      index.forEachNear(lo, hi, [&seen](std::size_t k) {
        seen.push_back(k);
        return true;
      });
      std::vector<std::size_t> sorted = seen;
      std::sort(sorted.begin(), sorted.end());
      EXPECT_TRUE(std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end()) << "a box visited twice";
      for (std::size_t k = 0; k < ws.obstacles.size(); ++k) {
        if (overlaps(ws.obstacles[k], lo, hi)) {
          EXPECT_TRUE(std::binary_search(sorted.begin(), sorted.end(), k))
              << "box " << k << " overlaps the query but was skipped (" << count << " boxes)";
        }
      }
    }
  }
}

TEST(ObstacleIndex, ClearanceAnswersEqualTheScanOfAllBoxes) {
  const Workspace ws = scatteredBoxes(3, 400);
  const geometry::ObstacleIndex index(ws);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> x(-1.0, 101.0);
  std::uniform_real_distribution<double> y(-1.0, 61.0);
  std::uniform_real_distribution<double> step(-3.0, 3.0);
  std::uniform_real_distribution<double> radius(0.0, 2.0);
  int clear = 0;
  int blocked = 0;
  for (int q = 0; q < 20000; ++q) {
    const Vector2d a(x(rng), y(rng));
    const Vector2d b = a + Vector2d(step(rng), step(rng));
    const double r = radius(rng);
    const bool disk = geometry::diskClearOfObstacles(a, r, ws);
    EXPECT_EQ(index.diskClear(a, r), disk) << "disk at (" << a.x() << ", " << a.y() << ") r " << r;
    const bool swept = geometry::sweptDiskClearOfObstacles(a, b, r, ws);
    EXPECT_EQ(index.sweptDiskClear(a, b, r), swept);
    (swept ? clear : blocked) += 1;
  }
  EXPECT_GT(clear, 1000);  // both answers are exercised
  EXPECT_GT(blocked, 1000);
}

TEST(ObstacleIndex, BoundaryContactCountsAsTheScanDoes) {
  // A disk exactly touching a box (distance == radius) is clear, a hair closer is not, also
  // where the contact falls on a grid line between cells.
  Workspace ws;
  ws.min = Vector2d(0.0, 0.0);
  ws.max = Vector2d(40.0, 40.0);
  for (int k = 0; k < 16; ++k) {
    Box box;
    box.center = Vector2d(5.0 + 10.0 * (k % 4), 5.0 + 10.0 * (k / 4));
    box.size = Vector2d(2.0, 2.0);
    ws.obstacles.push_back(box);
  }
  const geometry::ObstacleIndex index(ws);
  for (const double gap : {0.0, 1e-12, -1e-12, 0.5, 2.5}) {
    const Vector2d p(6.0 + 1.0 + gap, 5.0);
    EXPECT_EQ(index.diskClear(p, 1.0), geometry::diskClearOfObstacles(p, 1.0, ws)) << gap;
    const Vector2d q(20.0, 4.0 - 1.0 - gap);
    EXPECT_EQ(index.sweptDiskClear(q, Vector2d(30.0, 4.0 - 1.0 - gap), 1.0),
              geometry::sweptDiskClearOfObstacles(q, Vector2d(30.0, 4.0 - 1.0 - gap), 1.0, ws))
        << gap;
  }
}

TEST(ObstacleIndex, EmptyWorkspaceIsClearEverywhere) {
  Workspace ws;
  ws.max = Vector2d(10.0, 10.0);
  const geometry::ObstacleIndex index(ws);
  EXPECT_TRUE(index.diskClear(Vector2d(5.0, 5.0), 3.0));
  EXPECT_TRUE(index.sweptDiskClear(Vector2d(-5.0, 5.0), Vector2d(50.0, 5.0), 3.0));
  EXPECT_TRUE(index.forEachNear(Vector2d(0.0, 0.0), Vector2d(10.0, 10.0), [](std::size_t) { return false; }));
}

}  // namespace
}  // namespace cipher

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "cipher/decomposition/decomposition.hpp"
#include "cipher/model/problem.hpp"

namespace cipher {
namespace {

using Eigen::Vector2d;
using Ids = std::vector<int>;

/// Box [x0, x1] x [y0, y1].
Box boxFromCorners(double x0, double y0, double x1, double y1) {
  Box b;
  b.center = Vector2d(0.5 * (x0 + x1), 0.5 * (y0 + y1));
  b.size = Vector2d(x1 - x0, y1 - y0);
  return b;
}

Workspace square(double size, std::vector<Box> obstacles = {}) {
  Workspace ws;
  ws.min = Vector2d(0.0, 0.0);
  ws.max = Vector2d(size, size);
  ws.obstacles = std::move(obstacles);
  return ws;
}

/// 13 x 13 coarse cells of side 4 over [0, 50]^2; the last row and column are 2 wide.
Decomposition fiftyByFifty(std::vector<Box> obstacles = {}, double minCellSize = 0.0) {
  return Decomposition(square(50.0, std::move(obstacles)), 4.0, 0.5, minCellSize);
}

constexpr int kCols = 13;
int coarseId(int row, int col) {
  return row * kCols + col;
}

bool contains(const Ids& ids, int id) {
  return std::find(ids.begin(), ids.end(), id) != ids.end();
}

/// Independent side-sharing test for the brute-force checks.
bool shareSide(const Eigen::AlignedBox2d& a, const Eigen::AlignedBox2d& b) {
  constexpr double eps = 1e-9;
  const double xOverlap = std::min(a.max().x(), b.max().x()) - std::max(a.min().x(), b.min().x());
  const double yOverlap = std::min(a.max().y(), b.max().y()) - std::max(a.min().y(), b.min().y());
  const bool verticalContact =
      std::abs(a.max().x() - b.min().x()) < eps || std::abs(b.max().x() - a.min().x()) < eps;
  const bool horizontalContact =
      std::abs(a.max().y() - b.min().y()) < eps || std::abs(b.max().y() - a.min().y()) < eps;
  return (verticalContact && yOverlap > eps) || (horizontalContact && xOverlap > eps);
}

/// The region graph is exactly "unblocked leaves sharing a side", every leaf's centre maps back
/// to it, and the leaves tile the workspace.
void expectConsistent(const Decomposition& d) {
  const Ids leaves = d.leaves();
  ASSERT_EQ(static_cast<int>(leaves.size()), d.leafCount());
  double area = 0.0;
  for (int a : leaves) {
    area += d.cell(a).bounds.volume();
    EXPECT_EQ(d.cellAt(d.center(a)), a);
    Ids expected;
    for (int b : leaves) {
      if (b != a && !d.cell(a).blocked && !d.cell(b).blocked &&
          shareSide(d.cell(a).bounds, d.cell(b).bounds)) {
        expected.push_back(b);
      }
    }
    EXPECT_EQ(d.neighbours(a), expected) << "leaf " << a;
  }
  for (int id = 0; id < d.cellCount(); ++id) {
    if (!d.cell(id).isLeaf()) {
      EXPECT_TRUE(d.neighbours(id).empty());
    }
  }
  const Eigen::Vector2d extent = d.workspace().max - d.workspace().min;
  EXPECT_NEAR(area, extent.x() * extent.y(), 1e-9);
}

// --- Grid -----------------------------------------------------------------------------------

TEST(DecompositionGrid, FiftyByFiftyWithCellFourHasThirteenByThirteenClippedCells) {
  const Decomposition d = fiftyByFifty();
  EXPECT_EQ(d.rows(), 13);
  EXPECT_EQ(d.cols(), 13);
  EXPECT_EQ(d.leafCount(), 169);
  EXPECT_EQ(d.cellCount(), 169);
  const Ids leaves = d.leaves();
  ASSERT_EQ(leaves.size(), 169u);
  EXPECT_TRUE(std::is_sorted(leaves.begin(), leaves.end()));

  const Cell& first = d.cell(0);
  EXPECT_EQ(first.level, 0);
  EXPECT_EQ(first.parent, -1);
  EXPECT_EQ(first.coarse, 0);
  EXPECT_TRUE(first.isLeaf());
  EXPECT_FALSE(first.blocked);
  EXPECT_DOUBLE_EQ(first.obstacleFraction, 0.0);
  EXPECT_EQ(first.bounds.min(), Vector2d(0.0, 0.0));
  EXPECT_EQ(first.bounds.max(), Vector2d(4.0, 4.0));

  // Last column clipped to x in [48, 50], last row to y in [48, 50].
  EXPECT_EQ(d.cell(coarseId(0, 12)).bounds.min(), Vector2d(48.0, 0.0));
  EXPECT_EQ(d.cell(coarseId(0, 12)).bounds.max(), Vector2d(50.0, 4.0));
  EXPECT_EQ(d.cell(coarseId(12, 0)).bounds.max(), Vector2d(4.0, 50.0));
  EXPECT_EQ(d.cell(168).bounds.min(), Vector2d(48.0, 48.0));
  EXPECT_EQ(d.cell(168).bounds.max(), Vector2d(50.0, 50.0));
  EXPECT_EQ(d.center(168), Vector2d(49.0, 49.0));
  EXPECT_EQ(d.coarseCell(12, 12), 168);
  EXPECT_EQ(d.coarseCell(13, 0), -1);
  expectConsistent(d);
}

TEST(DecompositionGrid, ExactMultipleHasNoSliverColumn) {
  const Decomposition d(square(48.0), 4.0);
  EXPECT_EQ(d.rows(), 12);
  EXPECT_EQ(d.cols(), 12);
  EXPECT_EQ(d.cell(143).bounds.max(), Vector2d(48.0, 48.0));

  // A rectangle that is not a multiple either way, offset from the origin.
  Workspace ws;
  ws.min = Vector2d(-3.0, 2.0);
  ws.max = Vector2d(7.0, 5.0);
  const Decomposition r(ws, 2.5);
  EXPECT_EQ(r.cols(), 4);
  EXPECT_EQ(r.rows(), 2);
  EXPECT_EQ(r.cell(7).bounds.min(), Vector2d(4.5, 4.5));
  EXPECT_EQ(r.cell(7).bounds.max(), Vector2d(7.0, 5.0));
  expectConsistent(r);
}

TEST(DecompositionGrid, RejectsBadArguments) {
  EXPECT_THROW(Decomposition(square(10.0), 0.0), std::invalid_argument);
  EXPECT_THROW(Decomposition(square(10.0), -1.0), std::invalid_argument);
  EXPECT_THROW(Decomposition(square(10.0), 2.0, 1.5), std::invalid_argument);
  EXPECT_THROW(Decomposition(square(10.0), 2.0, 0.5, -1.0), std::invalid_argument);
  EXPECT_THROW(Decomposition(square(0.0), 2.0), std::invalid_argument);
  EXPECT_THROW(Decomposition(square(1e9), 1e-3), std::invalid_argument);
  Workspace nan = square(10.0);
  nan.max.x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(Decomposition(nan, 2.0), std::invalid_argument);
}

// --- Blocking -------------------------------------------------------------------------------

TEST(DecompositionBlocking, WallBlocksExactlyTheCellsItCoversOverHalf) {
  // A 2 x 14 wall filling the clipped last column up to y = 14: rows 0-2 are fully covered,
  // row 3 (y in [12, 16]) only half, which does not exceed the threshold.
  const Decomposition d = fiftyByFifty({boxFromCorners(48.0, 0.0, 50.0, 14.0)});
  Ids blocked;
  for (int id : d.leaves()) {
    if (d.cell(id).blocked) blocked.push_back(id);
  }
  EXPECT_EQ(blocked, (Ids{coarseId(0, 12), coarseId(1, 12), coarseId(2, 12)}));
  EXPECT_DOUBLE_EQ(d.cell(coarseId(0, 12)).obstacleFraction, 1.0);
  EXPECT_DOUBLE_EQ(d.cell(coarseId(3, 12)).obstacleFraction, 0.5);
  EXPECT_FALSE(d.cell(coarseId(3, 12)).blocked);
  EXPECT_DOUBLE_EQ(d.cell(coarseId(0, 11)).obstacleFraction, 0.0);

  // The same wall inside full cells covers half of each; a lower threshold blocks them.
  const Workspace ws = square(50.0, {boxFromCorners(4.0, 0.0, 6.0, 14.0)});
  const Decomposition half(ws, 4.0, 0.5);
  const Decomposition strict(ws, 4.0, 0.4);
  for (int row = 0; row < 3; ++row) {
    EXPECT_DOUBLE_EQ(half.cell(coarseId(row, 1)).obstacleFraction, 0.5);
    EXPECT_FALSE(half.cell(coarseId(row, 1)).blocked);
    EXPECT_TRUE(strict.cell(coarseId(row, 1)).blocked);
  }
  EXPECT_DOUBLE_EQ(strict.cell(coarseId(3, 1)).obstacleFraction, 0.25);
  EXPECT_FALSE(strict.cell(coarseId(3, 1)).blocked);
  EXPECT_FALSE(strict.cell(coarseId(0, 0)).blocked);
  EXPECT_FALSE(strict.cell(coarseId(0, 2)).blocked);
}

TEST(DecompositionBlocking, FortyPercentCoveredCellStaysFree) {
  const Decomposition d = fiftyByFifty({boxFromCorners(4.0, 0.0, 8.0, 1.6)});
  EXPECT_NEAR(d.cell(1).obstacleFraction, 0.4, 1e-12);
  EXPECT_FALSE(d.cell(1).blocked);
  EXPECT_EQ(d.neighbours(0), (Ids{1, coarseId(1, 0)}));
}

TEST(DecompositionBlocking, OverlappingBoxesAreCountedOnce) {
  const Decomposition d = fiftyByFifty({
      // Two 37.5% boxes in cell 0 overlapping by 25%: union 50%, not blocked (the sum, 75%,
      // would be).
      boxFromCorners(0.0, 0.0, 4.0, 1.5),
      boxFromCorners(0.0, 0.5, 4.0, 2.0),
      // Cell 2: an L of two 3 x 1 bars sharing a unit square, 5 / 16 in all.
      boxFromCorners(8.0, 0.0, 11.0, 1.0),
      boxFromCorners(8.0, 0.0, 9.0, 3.0),
      // Cell 4: the same 75% box three times.
      boxFromCorners(16.0, 0.0, 20.0, 3.0),
      boxFromCorners(16.0, 0.0, 20.0, 3.0),
      boxFromCorners(16.0, 0.0, 20.0, 3.0),
      // Cell 6: a 60% box inside a 30% box's span still gives 60%.
      boxFromCorners(24.0, 0.0, 28.0, 2.4),
      boxFromCorners(24.0, 0.0, 28.0, 1.2),
  });
  EXPECT_DOUBLE_EQ(d.cell(0).obstacleFraction, 0.5);
  EXPECT_FALSE(d.cell(0).blocked);
  EXPECT_DOUBLE_EQ(d.cell(2).obstacleFraction, 5.0 / 16.0);
  EXPECT_DOUBLE_EQ(d.cell(4).obstacleFraction, 0.75);
  EXPECT_TRUE(d.cell(4).blocked);
  EXPECT_NEAR(d.cell(6).obstacleFraction, 0.6, 1e-12);
  EXPECT_TRUE(d.cell(6).blocked);
}

TEST(DecompositionBlocking, BoxSpanningManyCellsIsSplitAmongThem) {
  // [2, 10] x [2, 6]: cell (0,0) gets [2,4]^2 = 25%, cell (0,1) [4,8] x [2,4] = 50%,
  // cell (1,2) [8,10] x [4,6] = 25%.
  const Decomposition d = fiftyByFifty({boxFromCorners(2.0, 2.0, 10.0, 6.0)});
  EXPECT_DOUBLE_EQ(d.cell(coarseId(0, 0)).obstacleFraction, 0.25);
  EXPECT_DOUBLE_EQ(d.cell(coarseId(0, 1)).obstacleFraction, 0.5);
  EXPECT_DOUBLE_EQ(d.cell(coarseId(1, 2)).obstacleFraction, 0.25);
  EXPECT_DOUBLE_EQ(d.cell(coarseId(0, 3)).obstacleFraction, 0.0);
}

// --- cellAt ---------------------------------------------------------------------------------

TEST(DecompositionCellAt, InteriorBoundaryAndOutsidePoints) {
  const Decomposition d = fiftyByFifty();
  EXPECT_EQ(d.cellAt(Vector2d(1.0, 1.0)), 0);
  EXPECT_EQ(d.cellAt(Vector2d(0.0, 0.0)), 0);
  EXPECT_EQ(d.cellAt(Vector2d(21.0, 22.5)), coarseId(5, 5));
  // Shared boundaries go to the cell above / to the right.
  EXPECT_EQ(d.cellAt(Vector2d(4.0, 1.0)), 1);
  EXPECT_EQ(d.cellAt(Vector2d(1.0, 4.0)), coarseId(1, 0));
  EXPECT_EQ(d.cellAt(Vector2d(4.0, 4.0)), coarseId(1, 1));
  EXPECT_EQ(d.cellAt(Vector2d(48.0, 0.0)), coarseId(0, 12));
  // The workspace's max edges belong to the last row / column.
  EXPECT_EQ(d.cellAt(Vector2d(50.0, 1.0)), coarseId(0, 12));
  EXPECT_EQ(d.cellAt(Vector2d(50.0, 50.0)), 168);
  EXPECT_EQ(d.cellAt(Vector2d(49.0, 49.9)), 168);
  // Outside.
  EXPECT_EQ(d.cellAt(Vector2d(-0.1, 5.0)), -1);
  EXPECT_EQ(d.cellAt(Vector2d(5.0, 50.01)), -1);
  EXPECT_EQ(d.cellAt(Vector2d(std::numeric_limits<double>::quiet_NaN(), 5.0)), -1);
}

TEST(DecompositionCellAt, DescendsIntoRefinedCells) {
  Decomposition d = fiftyByFifty();
  const int parent = coarseId(5, 5);  // [20, 24]^2
  const Ids children = d.refine(parent);
  ASSERT_EQ(children.size(), 4u);
  EXPECT_EQ(d.cellAt(Vector2d(21.0, 21.0)), children[0]);
  EXPECT_EQ(d.cellAt(Vector2d(23.0, 21.0)), children[1]);
  EXPECT_EQ(d.cellAt(Vector2d(21.0, 23.0)), children[2]);
  EXPECT_EQ(d.cellAt(Vector2d(22.0, 22.0)), children[3]);
  EXPECT_EQ(d.cellAt(Vector2d(20.0, 20.0)), children[0]);
  EXPECT_EQ(d.cellAt(Vector2d(24.0, 21.0)), coarseId(5, 6));
  EXPECT_EQ(d.cellAt(Vector2d(19.99, 21.0)), coarseId(5, 4));
  const Ids grand = d.refine(children[3]);
  ASSERT_EQ(grand.size(), 4u);
  EXPECT_EQ(d.cellAt(Vector2d(23.5, 23.5)), grand[3]);
  EXPECT_EQ(d.cellAt(Vector2d(22.5, 22.5)), grand[0]);
  EXPECT_EQ(d.cellAt(Vector2d(21.0, 23.5)), children[2]);

  // A clipped cell refines into clipped halves: [48, 50] x [0, 4] gives 1 x 2 children.
  const Ids clipped = d.refine(coarseId(0, 12));
  ASSERT_EQ(clipped.size(), 4u);
  EXPECT_EQ(d.cell(clipped[0]).bounds.max(), Vector2d(49.0, 2.0));
  EXPECT_EQ(d.cellAt(Vector2d(50.0, 4.0)), coarseId(1, 12));
  EXPECT_EQ(d.cellAt(Vector2d(50.0, 3.9)), clipped[3]);
  expectConsistent(d);
}

// --- Neighbours -----------------------------------------------------------------------------

TEST(DecompositionNeighbours, CoarseGridIsFourConnected) {
  const Decomposition d = fiftyByFifty();
  EXPECT_EQ(d.neighbours(0), (Ids{1, coarseId(1, 0)}));
  EXPECT_EQ(d.neighbours(168), (Ids{coarseId(11, 12), coarseId(12, 11)}));
  EXPECT_EQ(d.neighbours(6), (Ids{5, 7, coarseId(1, 6)}));
  EXPECT_EQ(d.neighbours(coarseId(6, 0)), (Ids{coarseId(5, 0), coarseId(6, 1), coarseId(7, 0)}));
  const int interior = coarseId(5, 5);
  EXPECT_EQ(d.neighbours(interior), (Ids{coarseId(4, 5), coarseId(5, 4), coarseId(5, 6), coarseId(6, 5)}));
  EXPECT_FALSE(contains(d.neighbours(interior), coarseId(4, 4)));
  EXPECT_FALSE(contains(d.neighbours(interior), coarseId(6, 6)));
  // Symmetric.
  for (int a : d.leaves()) {
    for (int b : d.neighbours(a)) EXPECT_TRUE(contains(d.neighbours(b), a));
  }
  EXPECT_TRUE(d.neighbours(-1).empty());
  EXPECT_TRUE(d.neighbours(100000).empty());
}

TEST(DecompositionNeighbours, BlockedCellsAreIsolated) {
  const int blocked = coarseId(5, 5);
  const Decomposition d = fiftyByFifty({boxFromCorners(20.0, 20.0, 24.0, 24.0)});
  ASSERT_TRUE(d.cell(blocked).blocked);
  EXPECT_TRUE(d.neighbours(blocked).empty());
  for (int id : d.leaves()) EXPECT_FALSE(contains(d.neighbours(id), blocked));
  EXPECT_EQ(d.neighbours(coarseId(5, 4)), (Ids{coarseId(4, 4), coarseId(5, 3), coarseId(6, 4)}));
}

// --- Refinement -----------------------------------------------------------------------------

TEST(DecompositionRefine, OneCellBecomesFourLeafChildren) {
  Decomposition d = fiftyByFifty();
  const int parent = coarseId(5, 5);
  const Ids children = d.refine(parent);
  EXPECT_EQ(children, (Ids{169, 170, 171, 172}));
  EXPECT_EQ(d.leafCount(), 172);
  EXPECT_EQ(d.cellCount(), 173);
  EXPECT_FALSE(d.cell(parent).isLeaf());
  EXPECT_EQ(d.cell(parent).children, children);
  EXPECT_TRUE(d.neighbours(parent).empty());
  EXPECT_FALSE(contains(d.leaves(), parent));
  for (int c : children) {
    const Cell& cell = d.cell(c);
    EXPECT_TRUE(cell.isLeaf());
    EXPECT_TRUE(contains(d.leaves(), c));
    EXPECT_EQ(cell.level, 1);
    EXPECT_EQ(cell.parent, parent);
    EXPECT_EQ(cell.coarse, parent);
    EXPECT_DOUBLE_EQ(cell.side, 2.0);
    EXPECT_DOUBLE_EQ(cell.bounds.volume(), 4.0);
  }
  EXPECT_EQ(d.cell(169).bounds.min(), Vector2d(20.0, 20.0));
  EXPECT_EQ(d.cell(172).bounds.max(), Vector2d(24.0, 24.0));
  // Refining a non-leaf or with factor < 2 changes nothing.
  EXPECT_TRUE(d.refine(parent).empty());
  EXPECT_TRUE(d.refine(0, 1).empty());
  EXPECT_TRUE(d.refine(-3).empty());
  EXPECT_EQ(d.leafCount(), 172);
  expectConsistent(d);
}

TEST(DecompositionRefine, NeighboursAcrossLevels) {
  Decomposition d = fiftyByFifty();
  const int parent = coarseId(5, 5);
  const int left = coarseId(5, 4);
  const int right = coarseId(5, 6);
  const int below = coarseId(4, 5);
  const int above = coarseId(6, 5);
  const Ids c = d.refine(parent);
  ASSERT_EQ(c.size(), 4u);
  // The coarse neighbour on each side sees the two children on that side, not the parent.
  EXPECT_EQ(d.neighbours(left), (Ids{coarseId(4, 4), coarseId(5, 3), coarseId(6, 4), c[0], c[2]}));
  EXPECT_EQ(d.neighbours(right), (Ids{coarseId(4, 6), coarseId(5, 7), coarseId(6, 6), c[1], c[3]}));
  EXPECT_EQ(d.neighbours(below), (Ids{coarseId(3, 5), coarseId(4, 4), coarseId(4, 6), c[0], c[1]}));
  EXPECT_EQ(d.neighbours(above), (Ids{coarseId(6, 4), coarseId(6, 6), coarseId(7, 5), c[2], c[3]}));
  // And each child sees its two siblings plus the coarse cells on its outer sides.
  EXPECT_EQ(d.neighbours(c[0]), (Ids{below, left, c[1], c[2]}));
  EXPECT_EQ(d.neighbours(c[1]), (Ids{below, right, c[0], c[3]}));
  EXPECT_EQ(d.neighbours(c[2]), (Ids{left, above, c[0], c[3]}));
  EXPECT_EQ(d.neighbours(c[3]), (Ids{right, above, c[1], c[2]}));
  // Diagonal coarse cells touch the children only at a corner.
  EXPECT_FALSE(contains(d.neighbours(c[0]), coarseId(4, 4)));
  expectConsistent(d);
}

TEST(DecompositionRefine, RefiningTwiceLinksThreeLevels) {
  Decomposition d = fiftyByFifty();
  const int left = coarseId(5, 4);
  const int below = coarseId(4, 5);
  const Ids c = d.refine(coarseId(5, 5));
  const Ids g = d.refine(c[0]);  // [20, 22]^2 into unit cells
  EXPECT_EQ(g, (Ids{173, 174, 175, 176}));
  EXPECT_EQ(d.leafCount(), 175);
  for (int id : g) {
    EXPECT_EQ(d.cell(id).level, 2);
    EXPECT_EQ(d.cell(id).parent, c[0]);
    EXPECT_EQ(d.cell(id).coarse, coarseId(5, 5));
    EXPECT_DOUBLE_EQ(d.cell(id).side, 1.0);
  }
  EXPECT_EQ(d.neighbours(left), (Ids{coarseId(4, 4), coarseId(5, 3), coarseId(6, 4), c[2], g[0], g[2]}));
  EXPECT_EQ(d.neighbours(below), (Ids{coarseId(3, 5), coarseId(4, 4), coarseId(4, 6), c[1], g[0], g[1]}));
  EXPECT_EQ(d.neighbours(c[1]), (Ids{coarseId(4, 5), coarseId(5, 6), c[3], g[1], g[3]}));
  EXPECT_EQ(d.neighbours(c[2]), (Ids{left, coarseId(6, 5), c[3], g[2], g[3]}));
  EXPECT_EQ(d.neighbours(g[0]), (Ids{below, left, g[1], g[2]}));
  EXPECT_EQ(d.neighbours(g[3]), (Ids{c[1], c[2], g[1], g[2]}));
  expectConsistent(d);
}

TEST(DecompositionRefine, FactorThreeAndAreaRefinement) {
  Decomposition d = fiftyByFifty();
  const Ids nine = d.refine(coarseId(2, 2), 3);
  ASSERT_EQ(nine.size(), 9u);
  EXPECT_EQ(d.cell(coarseId(2, 2)).factor, 3);
  EXPECT_NEAR(d.cell(nine[4]).bounds.center().x(), 10.0, 1e-12);
  EXPECT_NEAR(d.cell(nine[4]).side, 4.0 / 3.0, 1e-12);
  // A coarse neighbour of a 3 x 3 refinement sees three children.
  EXPECT_EQ(d.neighbours(coarseId(2, 1)).size(), 3u + 3u);

  // Area refinement: duplicates and inner nodes are skipped, ids come back ascending.
  const Ids created = d.refine(Ids{coarseId(0, 1), coarseId(0, 0), coarseId(0, 1), coarseId(2, 2)});
  EXPECT_EQ(created.size(), 8u);
  EXPECT_TRUE(std::is_sorted(created.begin(), created.end()));
  EXPECT_EQ(d.leafCount(), 169 + 8 + 3 + 3);
  expectConsistent(d);
}

TEST(DecompositionRefine, RefusesBelowMinCellSize) {
  Decomposition d = fiftyByFifty({}, 1.5);
  const Ids c = d.refine(coarseId(5, 5));
  ASSERT_EQ(c.size(), 4u);  // side 2 >= 1.5
  const auto revision = d.revision();
  EXPECT_TRUE(d.refine(c[0]).empty());  // side 1 < 1.5
  EXPECT_TRUE(d.cell(c[0]).isLeaf());
  EXPECT_EQ(d.leafCount(), 172);
  EXPECT_EQ(d.cellCount(), 173);
  EXPECT_EQ(d.revision(), revision);
  EXPECT_TRUE(d.refine(Ids{c[0], c[1]}).empty());
  // A child side equal to the minimum is allowed.
  Decomposition exact = fiftyByFifty({}, 2.0);
  EXPECT_EQ(exact.refine(0).size(), 4u);
  EXPECT_TRUE(exact.refine(exact.cellCount() - 1).empty());
}

TEST(DecompositionRefine, NarrowGapReappearsAfterRefiningBlockedCells) {
  // 16 x 16 map, 4 x 4 cells. A wall over x in [4, 12] with a gap at y in [8.25, 9.75],
  // narrower than a coarse cell: the gap's cells are 62.5% covered, so the coarse graph is cut.
  const Workspace ws =
      square(16.0, {boxFromCorners(4.0, 0.0, 12.0, 8.25), boxFromCorners(4.0, 9.75, 12.0, 16.0)});
  Decomposition d(ws, 4.0);
  const RegionGraph graph(d);
  const int gapLeft = 9;    // row 2, col 1
  const int gapRight = 10;  // row 2, col 2
  for (int id : {1, 2, 5, 6, 9, 10, 13, 14}) EXPECT_TRUE(d.cell(id).blocked) << id;
  EXPECT_DOUBLE_EQ(d.cell(gapLeft).obstacleFraction, 0.625);
  EXPECT_EQ(graph.hopDistance(8, 11), -1);

  const Ids children = d.refine(Ids{gapLeft, gapRight});
  ASSERT_EQ(children.size(), 8u);
  // The lower children (y in [8, 10]) are 25% covered and free; the upper ones are walls.
  for (int side : {gapLeft, gapRight}) {
    const Ids& c = d.cell(side).children;
    EXPECT_DOUBLE_EQ(d.cell(c[0]).obstacleFraction, 0.25);
    EXPECT_FALSE(d.cell(c[0]).blocked);
    EXPECT_FALSE(d.cell(c[1]).blocked);
    EXPECT_TRUE(d.cell(c[2]).blocked);
    EXPECT_TRUE(d.cell(c[3]).blocked);
  }
  EXPECT_EQ(graph.hopDistance(8, 11), 5);  // left cell, four children, right cell
  EXPECT_EQ(graph.hopDistance(0, 15), 8);
  EXPECT_TRUE(contains(d.neighbours(8), d.cell(gapLeft).children[0]));
  EXPECT_FALSE(contains(d.neighbours(8), d.cell(gapLeft).children[2]));
  expectConsistent(d);
}

// --- Areas ----------------------------------------------------------------------------------

TEST(DecompositionArea, RingsGrowSquareBlocksClippedAtTheBorder) {
  Decomposition d = fiftyByFifty();
  const int centre = coarseId(6, 6);
  EXPECT_EQ(d.area(centre, 0), (Ids{centre}));
  EXPECT_EQ(d.area(centre, 1).size(), 9u);
  EXPECT_EQ(d.area(centre, 2).size(), 25u);
  EXPECT_EQ(d.area(centre, -1), (Ids{centre}));
  EXPECT_TRUE(contains(d.area(centre, 1), coarseId(5, 5)));  // diagonals included
  EXPECT_FALSE(contains(d.area(centre, 1), coarseId(4, 6)));
  EXPECT_EQ(d.area(0, 1), (Ids{0, 1, coarseId(1, 0), coarseId(1, 1)}));
  EXPECT_EQ(d.area(0, 2).size(), 9u);
  EXPECT_EQ(d.area(6, 1).size(), 6u);
  EXPECT_EQ(d.area(6, 2).size(), 15u);
  EXPECT_EQ(d.area(centre, 6).size(), 169u);
  EXPECT_TRUE(d.area(-1, 1).empty());

  // Refined cells contribute their leaves; a child's area is its coarse ancestor's.
  const Ids c = d.refine(coarseId(6, 7));
  EXPECT_EQ(d.area(centre, 1).size(), 12u);
  EXPECT_EQ(d.area(coarseId(6, 7), 0), c);
  EXPECT_EQ(d.area(c[2], 1), d.area(coarseId(6, 7), 1));
  const Ids ring = d.area(centre, 1);
  EXPECT_TRUE(std::is_sorted(ring.begin(), ring.end()));
  EXPECT_FALSE(contains(ring, coarseId(6, 7)));
}

TEST(DecompositionArea, CoversWorkspaceOnlyWhenTheBlockSpansTheGrid) {
  const Decomposition d = fiftyByFifty();
  const int centre = coarseId(6, 6);
  EXPECT_FALSE(d.coversWorkspace(centre, 5));
  EXPECT_TRUE(d.coversWorkspace(centre, 6));
  EXPECT_FALSE(d.coversWorkspace(0, 11));
  EXPECT_TRUE(d.coversWorkspace(0, 12));
  EXPECT_FALSE(d.coversWorkspace(coarseId(0, 6), 6));  // rows reach only 6
  EXPECT_TRUE(d.coversWorkspace(coarseId(0, 6), 12));
  const Decomposition single(square(3.0), 4.0);
  EXPECT_TRUE(single.coversWorkspace(0, 0));
}

// --- Capacity -------------------------------------------------------------------------------

TEST(DecompositionCapacity, GrowsWithFreeAreaAndIsAtLeastOneWhenFree) {
  Decomposition d =
      fiftyByFifty({boxFromCorners(4.0, 0.0, 8.0, 1.6), boxFromCorners(20.0, 20.0, 24.0, 24.0)});
  const double r = 0.5;
  EXPECT_EQ(d.capacity(0, r), 16);               // 4 x 4, unit disks in a 4 x 4 lattice
  EXPECT_EQ(d.capacity(coarseId(0, 12), r), 8);  // clipped 2 x 4
  EXPECT_EQ(d.capacity(168, r), 4);              // clipped 2 x 2
  EXPECT_EQ(d.capacity(1, r), 9);                // 60% free: floor(9.6)
  EXPECT_EQ(d.capacity(coarseId(5, 5), r), 0);   // blocked
  EXPECT_EQ(d.capacity(0, 3.0), 1);              // too big for the lattice, still 1
  EXPECT_GE(d.capacity(0, 0.25), d.capacity(0, 0.5));

  const Ids c = d.refine(coarseId(3, 3));
  EXPECT_EQ(d.capacity(c[0], r), 4);
  EXPECT_EQ(d.capacity(coarseId(3, 3), r), 0);  // inner node
  // Monotone with area over cells of the same (empty) content.
  std::vector<std::pair<double, int>> byArea;
  for (int id : d.leaves()) {
    if (d.cell(id).obstacleFraction == 0.0)
      byArea.emplace_back(d.cell(id).bounds.volume(), d.capacity(id, r));
  }
  std::sort(byArea.begin(), byArea.end());
  for (std::size_t i = 1; i < byArea.size(); ++i) EXPECT_LE(byArea[i - 1].second, byArea[i].second);

  EXPECT_THROW(d.capacity(0, 0.0), std::invalid_argument);
  EXPECT_THROW(d.capacity(0, -1.0), std::invalid_argument);
}

// --- Graph view -----------------------------------------------------------------------------

TEST(DecompositionGraph, HopDistanceIsExactAndDistanceAdmissible) {
  Decomposition d = fiftyByFifty({boxFromCorners(8.0, 0.0, 12.0, 40.0)});  // column 2 blocked up to row 9
  const RegionGraph graph(d);
  EXPECT_EQ(graph.vertexCount(), 169);
  EXPECT_EQ(graph.hopDistance(0, 0), 0);
  EXPECT_EQ(graph.hopDistance(0, 1), 1);
  EXPECT_EQ(graph.hopDistance(0, 168), 24);
  // Around the wall: from (0,1) up to row 10, across to column 3, back down to (0,3).
  EXPECT_EQ(graph.hopDistance(1, 3), 10 + 2 + 10);
  EXPECT_EQ(graph.hopDistance(0, 2), -1);  // blocked target
  EXPECT_EQ(graph.hopDistance(-1, 2), -1);

  d.refine(Ids{coarseId(5, 5), coarseId(5, 6)});
  d.refine(d.cell(coarseId(5, 5)).children[3]);
  EXPECT_EQ(graph.vertexCount(), d.cellCount());
  EXPECT_EQ(graph.hopDistance(coarseId(5, 5), 0), -1);  // no longer a leaf
  const int target = 168;
  for (int v : d.leaves()) {
    const int hops = graph.hopDistance(v, target);
    if (hops < 0) continue;
    EXPECT_LE(graph.distance(v, target), hops + 1e-9) << v;
  }
  EXPECT_DOUBLE_EQ(d.maxNeighbourDistance(), 4.0);
  EXPECT_NEAR(graph.distance(0, 168), (d.center(168) - d.center(0)).norm() / 4.0, 1e-12);
}

// --- Determinism ----------------------------------------------------------------------------

Decomposition clutteredAndRefined() {
  std::vector<Box> boxes;
  for (int k = 0; k < 40; ++k) {
    const double x = std::fmod(k * 7.3, 46.0);
    const double y = std::fmod(k * 11.9 + 3.0, 46.0);
    boxes.push_back(boxFromCorners(x, y, x + 1.0 + (k % 4), y + 1.0 + (k % 3)));
  }
  Decomposition d = fiftyByFifty(boxes, 0.5);
  for (int id = 0; id < 169; id += 7) d.refine(id);
  d.refine(d.area(coarseId(6, 6), 1));
  const Ids leaves = d.leaves();
  for (std::size_t i = 0; i < leaves.size(); i += 5) d.refine(leaves[i], 3);
  return d;
}

TEST(DecompositionDeterminism, SameInputsGiveIdenticalDecompositions) {
  const Decomposition a = clutteredAndRefined();
  const Decomposition b = clutteredAndRefined();
  ASSERT_EQ(a.cellCount(), b.cellCount());
  EXPECT_EQ(a.leaves(), b.leaves());
  for (int id = 0; id < a.cellCount(); ++id) {
    const Cell& x = a.cell(id);
    const Cell& y = b.cell(id);
    EXPECT_EQ(x.parent, y.parent);
    EXPECT_EQ(x.children, y.children);
    EXPECT_EQ(x.bounds.min(), y.bounds.min());
    EXPECT_EQ(x.bounds.max(), y.bounds.max());
    EXPECT_EQ(x.obstacleFraction, y.obstacleFraction);
    EXPECT_EQ(x.blocked, y.blocked);
    EXPECT_EQ(a.neighbours(id), b.neighbours(id));
  }
}

TEST(DecompositionDeterminism, MixedRefinementsKeepTheGraphConsistent) {
  const Decomposition d = clutteredAndRefined();
  EXPECT_GT(d.leafCount(), 169);
  int blocked = 0;
  for (int id : d.leaves()) blocked += d.cell(id).blocked ? 1 : 0;
  EXPECT_GT(blocked, 0);
  expectConsistent(d);
}

}  // namespace
}  // namespace cipher

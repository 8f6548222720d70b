#pragma once

// Phase 1 (workspace decomposition) and the cell refinement of phase 5: a uniform grid of
// square cells over the workspace whose cells can be split locally, and the 4-connected region
// graph over its leaves.

#include <Eigen/Geometry>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "cipher/model/problem.hpp"

namespace cipher {

/// One cell of the decomposition. Level-0 cells form the coarse grid; refining a leaf gives it
/// factor x factor children and makes it an inner node. Ids are stable and never reused.
struct Cell {
  int id = -1;
  int level = 0;    ///< 0 = coarse grid
  int parent = -1;  ///< -1 for coarse cells
  int coarse = -1;  ///< level-0 ancestor (the cell itself for coarse cells)
  int factor = 0;   ///< children per side once refined, 0 while a leaf
  /// Row-major from the lower-left corner: children[j * factor + i] is column i, row j.
  std::vector<int> children;
  /// Actual extent. Cells in the last coarse row/column may be clipped to the workspace.
  Eigen::AlignedBox2d bounds;
  /// Nominal side: cellSize for coarse cells, parent.side / factor below (clipping ignored).
  double side = 0.0;
  double obstacleFraction = 0.0;  ///< exact fraction of the cell's area covered by obstacles
  bool blocked = false;           ///< obstacleFraction > blockedThreshold

  bool isLeaf() const { return children.empty(); }
};

/// The decomposition of a workspace into cells. Leaves are the vertices of the region graph:
/// two unblocked leaves are adjacent when they share a side segment of positive length (across
/// refinement levels too; never diagonally). Blocked leaves have no neighbours.
///
/// Coarse cell (row, col) has id row * cols() + col (row 0 at workspace min y, col 0 at min x);
/// refined cells get the next free ids in creation order. Everything is deterministic.
/// Not thread-safe for writes: refine() must not run concurrently with readers.
class Decomposition {
 public:
  /// Uniform grid of cells of side `cellSize` covering [ws.min, ws.max]; the last row/column is
  /// clipped to the workspace. A cell is blocked when its obstacle fraction (union of the boxes,
  /// overlaps counted once) exceeds `blockedThreshold`. refine() never creates cells whose
  /// nominal side is below `minCellSize` (0 = no limit besides the caller's).
  /// Throws std::invalid_argument for a non-finite or empty workspace, cellSize <= 0, a threshold
  /// outside [0, 1], a negative minCellSize, or more than 10^7 coarse cells.
  Decomposition(const Workspace& ws, double cellSize, double blockedThreshold = 0.5,
                double minCellSize = 0.0);

  // --- Cells --------------------------------------------------------------------------------

  /// Every id ever created ranges over [0, cellCount()), leaves and inner nodes alike.
  int cellCount() const { return static_cast<int>(cells_.size()); }
  bool isValid(int id) const { return id >= 0 && id < cellCount(); }
  /// Precondition: isValid(id).
  const Cell& cell(int id) const { return cells_[static_cast<std::size_t>(id)]; }
  /// Centre of a cell's (possibly clipped) bounds. Precondition: isValid(id).
  Eigen::Vector2d center(int id) const { return cell(id).bounds.center(); }

  int leafCount() const { return leafCount_; }
  /// All current leaves (blocked ones included), ascending ids.
  std::vector<int> leaves() const;
  /// The leaves below `id` (the cell itself if it is a leaf), ascending; empty for invalid ids.
  std::vector<int> descendantLeaves(int id) const;

  int rows() const { return rows_; }
  int cols() const { return cols_; }
  /// Id of coarse cell (row, col), -1 outside the grid.
  int coarseCell(int row, int col) const;
  double cellSize() const { return cellSize_; }
  double blockedThreshold() const { return blockedThreshold_; }
  double minCellSize() const { return minCellSize_; }
  const Workspace& workspace() const { return workspace_; }

  /// The leaf containing p, -1 outside the workspace (closed box) or for non-finite p. Cells are
  /// half-open [min, max) on each axis, except that the workspace's max edges belong to the last
  /// row/column, so a point on a shared boundary goes to the cell above / to the right of it.
  /// O(1) on the coarse grid, then one step per refinement level. Blocked leaves are returned too.
  int cellAt(const Eigen::Vector2d& p) const;

  // --- Region graph ----------------------------------------------------------------------

  /// Unblocked leaves sharing a side with `leaf`, ascending ids. Empty for blocked leaves, inner
  /// nodes and invalid ids (never throws).
  const std::vector<int>& neighbours(int leaf) const;
  /// Euclidean distance between two cells' centres (workspace units).
  double centreDistance(int a, int b) const { return (center(a) - center(b)).norm(); }
  /// Largest centre distance between two adjacent leaves (0 when there are no edges). O(edges).
  double maxNeighbourDistance() const;

  /// Incremented by every successful refine(); lets views drop their caches.
  std::uint64_t revision() const { return revision_; }

  // --- Refinement (phase 5) ------------------------------------------------------------------

  /// Split `leaf` into factor x factor children (obstacle fractions and blocked flags computed
  /// afresh, so a blocked cell may yield free children) and rewire the adjacency around them.
  /// Returns the new leaf ids in children order, or empty with no change when `leaf` is not a
  /// leaf, factor < 2, or a child's nominal side would be smaller than minCellSize().
  std::vector<int> refine(int leaf, int factor = 2);
  /// Refine every listed leaf that can be refined (duplicates, non-leaves and leaves at the
  /// minimum size are skipped), in ascending id order. Returns all new leaf ids, ascending.
  std::vector<int> refine(const std::vector<int>& leaves, int factor = 2);

  /// The leaves (blocked ones included) inside the square block of coarse cells centred on the
  /// coarse ancestor of `id`, extended by `rings` rings (diagonals included) and clipped to the
  /// grid. rings = 0 gives the leaves of that coarse cell; negative rings count as 0. Ascending
  /// ids; empty for invalid ids.
  std::vector<int> area(int id, int rings) const;
  /// True when area(id, rings) spans the whole coarse grid (growing it further changes nothing).
  bool coversWorkspace(int id, int rings) const;

  /// How many disks of `robotRadius` the cell can hold at once, a conservative estimate:
  /// min(floor(freeArea / (2r)^2), floor(w / 2r) * floor(h / 2r)) (square packing, at most what
  /// fits by the cell's size), but at least 1 for an unblocked leaf; 0 for blocked leaves, inner
  /// nodes and invalid ids. Monotone in the cell's width, height and free fraction.
  /// Throws std::invalid_argument for robotRadius <= 0 or non-finite.
  int capacity(int leaf, double robotRadius) const;

 private:
  double coveredArea(const Eigen::AlignedBox2d& bounds, int coarse) const;
  bool sharesSide(int a, int b) const;
  void rebuildNeighbours(int leaf);
  void link(int a, int b);

  Workspace workspace_;
  double cellSize_;
  double blockedThreshold_;
  double minCellSize_;
  double tolerance_;  ///< geometric comparisons, relative to cellSize
  int rows_ = 0;
  int cols_ = 0;
  int leafCount_ = 0;
  std::uint64_t revision_ = 0;
  std::vector<Cell> cells_;
  std::vector<std::vector<int>> obstaclesByCoarse_;  ///< obstacles overlapping each coarse cell
  std::vector<std::vector<int>> touching_;           ///< side-sharing leaves, blocked included
  std::vector<std::vector<int>> neighbours_;         ///< touching_ filtered to unblocked leaves
};

/// Read-only view of a Decomposition as the graph a MAPF search runs on (a template over this
/// concept):
///   int vertexCount() const;                       // vertex ids are [0, vertexCount())
///   const std::vector<int>& neighbours(int v) const; // inner nodes/blocked leaves: none
///   double distance(int a, int b) const;           // admissible lower bound on hops
///   int hopDistance(int from, int to) const;       // exact hops, -1 if unreachable
/// One move between adjacent leaves costs 1. The view reads the decomposition live; it caches
/// BFS tables per target and drops them when the decomposition is refined (revision()). The
/// cache makes const calls non-thread-safe: give each thread its own view.
class RegionGraph {
 public:
  /// The decomposition must outlive the view.
  explicit RegionGraph(const Decomposition& decomposition) : dec_(&decomposition) {}

  int vertexCount() const { return dec_->cellCount(); }
  const std::vector<int>& neighbours(int v) const { return dec_->neighbours(v); }
  /// Centre distance divided by maxNeighbourDistance(): a path of k moves covers at most k times
  /// that distance, so this never overestimates the number of moves. 0 when there are no edges.
  double distance(int a, int b) const;
  /// Fewest moves from `from` to `to` through unblocked leaves (BFS from `to`, cached per
  /// target). 0 when from == to and it is a leaf; -1 if unreachable, invalid or not a leaf.
  int hopDistance(int from, int to) const;

  const Decomposition& decomposition() const { return *dec_; }

 private:
  void syncCache() const;

  const Decomposition* dec_;
  mutable std::uint64_t cachedRevision_ = 0;
  mutable bool cacheValid_ = false;
  mutable double maxStep_ = 0.0;
  mutable std::unordered_map<int, std::vector<int>> hopsToTarget_;
};

}  // namespace cipher

#pragma once

// Phases 1-2 of CIPHER, shared by every region-guided planner: decompose the workspace, solve
// MAPF on the region graph, and turn each robot's region path into a sampling guide.

#include <memory>
#include <optional>
#include <vector>

#include "cipher/decomposition/decomposition.hpp"
#include "cipher/guided/guided_path.hpp"
#include "cipher/mapf/mapf.hpp"
#include "cipher/planning/parameters.hpp"
#include "cipher/planning/planner.hpp"

namespace cipher {

struct RegionSettings {
  double regionSize = 5.0;         ///< cell side in robot diameters (published: 5 geometric)
  double blockedThreshold = 0.5;   ///< obstacle fraction above which a cell is blocked
  double minCellFactor = 1.3;      ///< cells never smaller than this many robot diameters
  int cellCapacity = 1;            ///< robots per cell per MAPF step (raised where starts/goals share)
  double mapfShare = 0.3;          ///< share of the time limit MAPF may use at most
  int ecbsNodes = 500;             ///< ECBS constraint-tree nodes before prioritized MAPF takes over
  double mapfSuboptimality = 1.5;  ///< ECBS bound
  double guideBias = 0.7;          ///< probability that a sample is drawn inside the region path

  void declare(ParameterSet& params);
  /// The published kinodynamic setting, cells of 10 robot diameters, at least 1.8; capacity 2.
  static RegionSettings kinodynamicDefaults();
};

/// The region graph of a decomposition with a capacity per vertex, as the MAPF templates expect.
class CapacityGraph {
 public:
  CapacityGraph(const Decomposition& decomposition, std::vector<int> capacity)
      : dec_(&decomposition), capacity_(std::move(capacity)) {}
  int vertexCount() const { return dec_->cellCount(); }
  const std::vector<int>& neighbours(int v) const { return dec_->neighbours(v); }
  int capacity(int v) const {
    return v >= 0 && v < static_cast<int>(capacity_.size()) ? capacity_[static_cast<std::size_t>(v)] : 0;
  }

 private:
  const Decomposition* dec_;
  std::vector<int> capacity_;
};

/// The outcome of phases 1-2.
struct RegionPlan {
  std::unique_ptr<Decomposition> decomposition;
  /// The decomposition started as a copy of the one handed in to reuse (planRegions).
  bool reused = false;
  mapf::Result mapf;
  std::vector<int> startCells;
  std::vector<int> goalCells;
  /// One guide per robot (empty cells when the robot has no region path).
  std::vector<RegionGuide> guides;
};

/// Decomposes the workspace (refining blocked cells that hold a start or goal until they are
/// free or minimal), solves MAPF with per-cell capacities, and builds the guides. The MAPF share
/// of the deadline is bounded by `settings.mapfShare`. Emits phase events. Robots whose region
/// path could not be found get an empty guide (their planner then samples uniformly).
RegionPlan planRegions(const Problem& problem, const RegionSettings& settings,
                       const PlanningContext& context);
/// The same with region paths (MAPF agents) for the robots `routed` only: the others get an
/// empty guide and no MAPF path (e.g. a replan's kept robots, which are not planned again);
/// the decomposition is the same. With `reuse` (e.g. a previous plan's refined decomposition)
/// compatible with the fresh one (reusableFor), the decomposition starts as a copy of it, its
/// refinements included, instead of the coarse grid; the rest is the same.
RegionPlan planRegions(const Problem& problem, const RegionSettings& settings, const PlanningContext& context,
                       const std::vector<int>& routed, const Decomposition* reuse = nullptr);

/// Whether `dec` is what a fresh decomposition of `ws` with these settings would refine: the same
/// workspace bounds and obstacle boxes, cell size, blocked threshold and minimum cell size
/// (within 1e-12).
bool reusableFor(const Decomposition& dec, const Workspace& ws, double cellSize, double blockedThreshold,
                 double minCellSize);

}  // namespace cipher

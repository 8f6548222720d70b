#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "cipher/model/problem.hpp"

namespace cipher::geometry {

/// A uniform grid over a workspace's obstacle boxes, so that a query near a point or a short
/// segment looks at the few boxes around it instead of all of them (large maps carry hundreds).
/// Each box is listed in every cell it overlaps and visited once per query. The clearance tests
/// are the same per-box tests as diskClearOfObstacles / sweptDiskClearOfObstacles, so the answers
/// are identical; only boxes that cannot matter are skipped. Immutable after construction, so
/// one index may be shared by threads.
class ObstacleIndex {
 public:
  ObstacleIndex() = default;
  explicit ObstacleIndex(const Workspace& ws);

  /// Calls f(k) for every obstacle k whose box overlaps the rectangle [lo, hi] (grown by a
  /// rounding margin), each once, in no particular order; stops early when f returns false.
  template <typename F>
  bool forEachNear(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, F&& f) const;

  /// Same answer as diskClearOfObstacles(p, radius, ws).
  bool diskClear(const Eigen::Vector2d& p, double radius) const;
  /// Same answer as sweptDiskClearOfObstacles(a, b, radius, ws).
  bool sweptDiskClear(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double radius) const;

  std::size_t size() const { return boxes_.size(); }

 private:
  struct Entry {
    std::uint32_t box;
    std::int32_t x0;  ///< the box's first cell column and row: where a query visits it
    std::int32_t y0;
  };
  int column(double x) const;
  int row(double y) const;

  std::vector<Box> boxes_;
  Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();
  double cell_ = 1.0;
  int nx_ = 0;
  int ny_ = 0;
  std::vector<std::size_t> start_;  ///< CSR: entries of cell c are [start_[c], start_[c + 1])
  std::vector<Entry> entries_;
};

template <typename F>
bool ObstacleIndex::forEachNear(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, F&& f) const {
  if (nx_ == 0) return true;
  // A margin well above rounding, so that a box the exact test could reject is never skipped.
  const double margin = 1e-9 * (1.0 + cell_ * static_cast<double>(nx_ + ny_));
  const int qx0 = column(lo.x() - margin);
  const int qx1 = column(hi.x() + margin);
  const int qy0 = row(lo.y() - margin);
  const int qy1 = row(hi.y() + margin);
  for (int y = qy0; y <= qy1; ++y) {
    for (int x = qx0; x <= qx1; ++x) {
      const std::size_t c =
          static_cast<std::size_t>(y) * static_cast<std::size_t>(nx_) + static_cast<std::size_t>(x);
      for (std::size_t k = start_[c]; k < start_[c + 1]; ++k) {
        const Entry& e = entries_[k];
        // Visit a box only in the first cell it shares with the query.
        if (x != (e.x0 > qx0 ? e.x0 : qx0) || y != (e.y0 > qy0 ? e.y0 : qy0)) continue;
        if (!f(static_cast<std::size_t>(e.box))) return false;
      }
    }
  }
  return true;
}

}  // namespace cipher::geometry

#include "cipher/geometry/obstacle_index.hpp"

#include <algorithm>
#include <cmath>

#include "cipher/geometry/geometry.hpp"

namespace cipher::geometry {

ObstacleIndex::ObstacleIndex(const Workspace& ws) : boxes_(ws.obstacles) {
  if (boxes_.empty()) return;
  // The grid spans the workspace and every box (boxes may reach outside it); cells of about the
  // area per box, at most 512 per side.
  Eigen::Vector2d lo = ws.min;
  Eigen::Vector2d hi = ws.max;
  for (const Box& box : boxes_) {
    lo = lo.cwiseMin(box.lower()).cwiseMin(box.upper());
    hi = hi.cwiseMax(box.lower()).cwiseMax(box.upper());
  }
  const Eigen::Vector2d extent = (hi - lo).cwiseMax(Eigen::Vector2d::Constant(1e-6));
  const double perBox = std::sqrt(extent.x() * extent.y() / static_cast<double>(boxes_.size()));
  cell_ = std::max({perBox, extent.x() / 512.0, extent.y() / 512.0, 1e-6});
  origin_ = lo;
  nx_ = static_cast<int>(std::floor(extent.x() / cell_)) + 1;
  ny_ = static_cast<int>(std::floor(extent.y() / cell_)) + 1;
  const auto cells = static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_);
  start_.assign(cells + 1, 0);
  const auto forCells = [this](const Box& box, auto&& visit) {
    const Eigen::Vector2d bl = box.lower().cwiseMin(box.upper());
    const Eigen::Vector2d bh = box.lower().cwiseMax(box.upper());
    const int x0 = column(bl.x());
    const int y0 = row(bl.y());
    for (int y = y0; y <= row(bh.y()); ++y) {
      for (int x = x0; x <= column(bh.x()); ++x) {
        visit(static_cast<std::size_t>(y) * static_cast<std::size_t>(nx_) + static_cast<std::size_t>(x), x0,
              y0);
      }
    }
  };
  for (const Box& box : boxes_) forCells(box, [this](std::size_t c, int, int) { ++start_[c + 1]; });
  for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
  entries_.resize(start_.back());
  std::vector<std::size_t> fill(start_.begin(), start_.end() - 1);
  for (std::size_t k = 0; k < boxes_.size(); ++k) {
    forCells(boxes_[k], [&](std::size_t c, int x0, int y0) {
      entries_[fill[c]++] = Entry{static_cast<std::uint32_t>(k), x0, y0};
    });
  }
}

int ObstacleIndex::column(double x) const {
  const double v = std::floor((x - origin_.x()) / cell_);
  if (!(v > 0.0)) return 0;  // also NaN
  return v >= static_cast<double>(nx_ - 1) ? nx_ - 1 : static_cast<int>(v);
}

int ObstacleIndex::row(double y) const {
  const double v = std::floor((y - origin_.y()) / cell_);
  if (!(v > 0.0)) return 0;
  return v >= static_cast<double>(ny_ - 1) ? ny_ - 1 : static_cast<int>(v);
}

bool ObstacleIndex::diskClear(const Eigen::Vector2d& p, double radius) const {
  const double r2 = radius * radius;
  const Eigen::Vector2d reach = Eigen::Vector2d::Constant(std::abs(radius));
  return forEachNear(p - reach, p + reach, [&](std::size_t k) { return diskClearOfBox(p, r2, boxes_[k]); });
}

bool ObstacleIndex::sweptDiskClear(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double radius) const {
  const Eigen::Vector2d lo = a.cwiseMin(b).array() - radius;
  const Eigen::Vector2d hi = a.cwiseMax(b).array() + radius;
  return forEachNear(lo, hi,
                     [&](std::size_t k) { return sweptDiskClearOfBox(a, b, radius, lo, hi, boxes_[k]); });
}

}  // namespace cipher::geometry

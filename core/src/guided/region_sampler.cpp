#include "cipher/guided/region_sampler.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace cipher {

namespace {

// (hi - lo) * u + lo: OMPL's RNG::uniformReal(lo, hi) from the same uniform.
double between(double lo, double hi, double u) {
  return (hi - lo) * u + lo;
}

}  // namespace

std::size_t guideCellIndex(const RegionGuide& guide, double u) {
  if (guide.cells.empty()) throw std::invalid_argument("guideCellIndex: the guide has no cells");
  const std::size_t count = guide.cells.size();
  const double scaled = std::floor(static_cast<double>(count) * u);
  if (!(scaled > 0.0)) return 0;
  return std::min(static_cast<std::size_t>(scaled), count - 1);
}

Eigen::Vector2d sampleGuideCell(const RegionGuide& guide, const Uniform01& uniform01) {
  const Eigen::AlignedBox2d& cell = guide.cells[guideCellIndex(guide, uniform01())];
  const double x = between(cell.min().x(), cell.max().x(), uniform01());
  const double y = between(cell.min().y(), cell.max().y(), uniform01());
  return {x, y};
}

Eigen::Vector2d sampleGuided(const RegionGuide& guide, const Workspace& workspace,
                             const Uniform01& uniform01) {
  if (!guide.cells.empty() && uniform01() < guide.bias) return sampleGuideCell(guide, uniform01);
  const double x = between(workspace.min.x(), workspace.max.x(), uniform01());
  const double y = between(workspace.min.y(), workspace.max.y(), uniform01());
  return {x, y};
}

void guideControlPlanner(kino::ControlPlanningOptions& options, const RegionGuide& guide) {
  if (guide.cells.empty()) {
    options.positionSampler = nullptr;
    return;
  }
  options.biasShare = guide.bias;
  options.positionSampler = [guide](const std::function<double()>& uniform01) {
    return sampleGuideCell(guide, uniform01);
  };
}

}  // namespace cipher

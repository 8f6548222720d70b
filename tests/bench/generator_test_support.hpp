#pragma once

// What the generator tests share: the clearance an instance's start or goal has, computed here
// independently of the generator's own code.

#include <Eigen/Core>
#include <algorithm>

#include "cipher/model/problem.hpp"

namespace bench::test {

/// Distance from `p` to the nearest box of `ws` or to its border.
inline double clearance(const cipher::Workspace& ws, const Eigen::Vector2d& p) {
  double c = std::min({p.x() - ws.min.x(), ws.max.x() - p.x(), p.y() - ws.min.y(), ws.max.y() - p.y()});
  for (const cipher::Box& box : ws.obstacles) {
    c = std::min(c, ((p - box.center).cwiseAbs() - 0.5 * box.size).cwiseMax(0.0).norm());
  }
  return c;
}

}  // namespace bench::test

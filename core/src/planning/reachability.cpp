#include "cipher/planning/reachability.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <vector>

#include "cipher/geometry/geometry.hpp"

namespace cipher {

double inscribedRadius(const RobotType& type) {
  const Footprint& f = type.footprint;
  return f.shape == FootprintShape::Disk ? f.radius : 0.5 * std::min(f.length, f.width);
}

namespace {

/// Open cells of side `h` for a disk of radius `r`, labelled by 8-connected component.
class ClearanceGrid {
 public:
  ClearanceGrid(const Workspace& ws, double r, double h, const std::function<bool()>& stop) : ws_(ws), h_(h) {
    const Eigen::Vector2d extent = ws.max - ws.min;
    cols_ = std::max(1, static_cast<int>(std::ceil(extent.x() / h)));
    rows_ = std::max(1, static_cast<int>(std::ceil(extent.y() / h)));
    open_.assign(static_cast<std::size_t>(cols_) * static_cast<std::size_t>(rows_), 1);
    // A cell may hold a centre with clearance r only if its own centre is farther than this from
    // every obstacle (a point of the cell is at most h / sqrt(2) from the cell's centre).
    const double threshold = r - h / std::sqrt(2.0);
    for (const Box& box : ws.obstacles) {
      if (stop && stop()) {
        abandoned_ = true;
        return;
      }
      const Eigen::Vector2d lo = box.lower().array() - std::max(threshold, 0.0);
      const Eigen::Vector2d hi = box.upper().array() + std::max(threshold, 0.0);
      const int c0 = std::max(0, static_cast<int>(std::floor((lo.x() - ws.min.x()) / h)));
      const int c1 = std::min(cols_ - 1, static_cast<int>(std::floor((hi.x() - ws.min.x()) / h)));
      const int r0 = std::max(0, static_cast<int>(std::floor((lo.y() - ws.min.y()) / h)));
      const int r1 = std::min(rows_ - 1, static_cast<int>(std::floor((hi.y() - ws.min.y()) / h)));
      for (int row = r0; row <= r1; ++row) {
        if (stop && (row - r0) % 256 == 255 && stop()) {
          abandoned_ = true;
          return;
        }
        for (int col = c0; col <= c1; ++col) {
          if (geometry::pointBoxDistance(centre(col, row), box) < threshold) open_[index(col, row)] = 0;
        }
      }
    }
    label(stop);
  }

  bool abandoned() const { return abandoned_; }

  /// Component of the cell holding `p` (-1: a closed cell).
  int componentAt(const Eigen::Vector2d& p) const {
    const int col = std::clamp(static_cast<int>(std::floor((p.x() - ws_.min.x()) / h_)), 0, cols_ - 1);
    const int row = std::clamp(static_cast<int>(std::floor((p.y() - ws_.min.y()) / h_)), 0, rows_ - 1);
    return component_[index(col, row)];
  }

 private:
  std::size_t index(int col, int row) const {
    return static_cast<std::size_t>(row) * static_cast<std::size_t>(cols_) + static_cast<std::size_t>(col);
  }
  Eigen::Vector2d centre(int col, int row) const {
    return ws_.min + h_ * Eigen::Vector2d(col + 0.5, row + 0.5);
  }

  void label(const std::function<bool()>& stop) {
    component_.assign(open_.size(), -1);
    std::vector<std::size_t> stack;
    int next = 0;
    for (std::size_t start = 0; start < open_.size(); ++start) {
      if (stop && start % 65536 == 0 && stop()) {
        abandoned_ = true;
        return;
      }
      if (open_[start] == 0 || component_[start] >= 0) continue;
      component_[start] = next;
      stack.push_back(start);
      for (std::size_t popped = 1; !stack.empty(); ++popped) {
        if (stop && popped % 65536 == 0 && stop()) {
          abandoned_ = true;
          return;
        }
        const std::size_t cell = stack.back();
        stack.pop_back();
        const int col = static_cast<int>(cell % static_cast<std::size_t>(cols_));
        const int row = static_cast<int>(cell / static_cast<std::size_t>(cols_));
        for (int dr = -1; dr <= 1; ++dr) {
          for (int dc = -1; dc <= 1; ++dc) {
            const int c = col + dc;
            const int r = row + dr;
            if (c < 0 || r < 0 || c >= cols_ || r >= rows_) continue;
            const std::size_t n = index(c, r);
            if (open_[n] == 0 || component_[n] >= 0) continue;
            component_[n] = next;
            stack.push_back(n);
          }
        }
      }
      ++next;
    }
  }

  const Workspace& ws_;
  double h_;
  int cols_ = 1;
  int rows_ = 1;
  std::vector<std::uint8_t> open_;
  std::vector<int> component_;
  bool abandoned_ = false;
};

// Cells at most this many: finer grids prove more, but cost memory and time (4 million cells:
// about 20 MB and tens of milliseconds).
constexpr double kMaxCells = 4e6;

}  // namespace

std::optional<Unreachable> provenUnreachable(const Problem& problem, const std::function<bool()>& stop) {
  const Workspace& ws = problem.workspace;
  const double area = (ws.max - ws.min).prod();
  // One grid per inscribed radius, built and dropped in turn (a hetero fleet has a few).
  std::map<double, std::vector<std::size_t>> byRadius;
  for (std::size_t i = 0; i < problem.robots.size(); ++i) {
    const double r = inscribedRadius(*problem.robots[i].type);
    if (r > 0.0) byRadius[r].push_back(i);
  }
  std::optional<Unreachable> first;
  for (const auto& [r, robots] : byRadius) {
    const ClearanceGrid grid(ws, r, std::max(0.5 * r, std::sqrt(area / kMaxCells)), stop);
    if (grid.abandoned()) return std::nullopt;
    for (std::size_t i : robots) {
      if (first && static_cast<int>(i) > first->robot) break;
      const Robot& robot = problem.robots[i];
      const int from = grid.componentAt(robot.startPosition());
      const int to = grid.componentAt(robot.goalPosition());
      if (from >= 0 && to >= 0 && from == to) continue;
      first =
          Unreachable{static_cast<int>(i),
                      fmt::format("robot {} cannot reach its goal: no passage from its start to its goal is "
                                  "wide enough for its footprint (type '{}', a disk of radius {:.3g} m fits "
                                  "inside it at every heading and already does not pass)",
                                  i, robot.type->name, r)};
      break;
    }
  }
  return first;
}

}  // namespace cipher

#pragma once

// Inside the instance generator: what its files share. generator.cpp: fleets, instance kinds
// and generateInstance, and the drawing below (free space, positions, the checked file text);
// generator_crowded.cpp: the crowded families; generator_puzzles.cpp: the coordination puzzles.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "cipher/model/problem.hpp"
#include "cipher/model/robot_types.hpp"

namespace bench::detail {

constexpr int kMaxGeneratedRobots = 10000;  ///< robots per generated instance at most
constexpr double kMargin = 0.1;             ///< extra clearance to obstacles, borders and other robots (m)
constexpr double kPi = 3.14159265358979323846;
constexpr double kDiskRadius = 0.4;  ///< unicycle_first_order_0_sphere
constexpr const char* kSphereType = "unicycle_first_order_0_sphere";

/// Uniform numbers from std::mt19937_64 through explicit arithmetic (the standard distributions'
/// algorithms differ between standard libraries, this does not).
class Random {
 public:
  explicit Random(std::seed_seq& seq) : engine_(seq) {}
  /// Uniform in [0, 1).
  double unit() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * unit(); }
  /// Uniform in [0, n), n > 0.
  std::size_t below(std::size_t n) { return static_cast<std::size_t>(unit() * static_cast<double>(n)) % n; }

 private:
  std::mt19937_64 engine_;
};

/// The value of `all` whose toString is `text`; false (out untouched) for any other text.
template <typename Enum>
bool parseByName(const std::string& text, const std::vector<Enum>& all, Enum& out) {
  const auto it =
      std::find_if(all.begin(), all.end(), [&text](Enum value) { return text == toString(value); });
  if (it == all.end()) return false;
  out = *it;
  return true;
}

inline double rounded(double value, double step) {
  return std::round(value / step) * step;
}
inline double round6(double value) {
  return std::round(value * 1e6) / 1e6;
}

/// A box of centre (cx, cy) and size w x h, every number rounded to 1e-6.
cipher::Box makeBox(double cx, double cy, double w, double h);

/// Distance from `p` to the nearest obstacle or workspace border.
double clearance(const cipher::Workspace& ws, const Eigen::Vector2d& p);

/// The free cells of the largest 4-connected component of an occupancy grid of the workspace. A
/// cell is free when its centre is clear of every obstacle and border by radius + margin + cell
/// size, so that the straight moves between neighbouring free cells, and a point anywhere in a free
/// cell, stay clear by more than radius + margin.
struct FreeSpace {
  double cell = 0.1;
  int columns = 0;
  std::vector<std::size_t> cells;  ///< index = row * columns + column

  Eigen::Vector2d centre(std::size_t index, const cipher::Workspace& ws) const {
    const auto column = static_cast<double>(index % static_cast<std::size_t>(columns));
    const auto row = static_cast<double>(index / static_cast<std::size_t>(columns));
    return ws.min + Eigen::Vector2d((column + 0.5) * cell, (row + 0.5) * cell);
  }
};

FreeSpace largestFreeComponent(const cipher::Workspace& ws, double radius);

/// `n` positions in the free component, pairwise at least `separation` apart; nullopt when the
/// tries run out.
std::optional<std::vector<Eigen::Vector2d>> drawPositions(int n, const FreeSpace& space,
                                                          const cipher::Workspace& ws, double radius,
                                                          double separation, Random& random);

/// Starts and goals of `n` robots of `radius` in the largest free component of `ws`: each set
/// pairwise 2 radius + kMargin apart, the starts drawn first; nullopt (with nothing drawn for the
/// goals) when either set does not fit.
struct Endpoints {
  std::vector<Eigen::Vector2d> starts;
  std::vector<Eigen::Vector2d> goals;
};
std::optional<Endpoints> drawEndpoints(int n, const cipher::Workspace& ws, double radius, Random& random);

/// The instance file of `problem`, read back with cipher::parseInstance and checked with
/// cipher::checkProblem exactly as every consumer will read it, every robot keeping its type and
/// state size. Throws what the read-back or the check throws.
std::string checkedText(const cipher::Problem& problem, const cipher::ProblemLimits& limits);

}  // namespace bench::detail

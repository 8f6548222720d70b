#pragma once

// Helpers shared by the kinodynamic steering primitives (steering.cpp) and the OMPL control
// planners (control_planner.cpp). Internal to cipher_core.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace cipher::kino::detail {

constexpr double kPi = 3.14159265358979323846;

/// `a` wrapped into [-pi, pi]; exact, and the identity on angles already in that range.
inline double wrapAngle(double a) {
  return std::remainder(a, 2.0 * kPi);
}

/// The smaller magnitude of a bound pair, i.e. what may be used both ways. Step counts derived
/// from it round up with a 1e-9 slack, so a speed may exceed its bound by rounding only (far
/// below the validator's epsilon).
inline double symmetricBound(const std::vector<double>& lower, const std::vector<double>& upper,
                             std::size_t i) {
  return std::min(-lower.at(i), upper.at(i));
}

}  // namespace cipher::kino::detail

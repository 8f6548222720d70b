#pragma once

// Small builders shared by the core tests.

#include <string>

#include "cipher/io/instance_io.hpp"
#include "cipher/model/problem.hpp"

namespace cipher::test {

inline std::string instancePath(const std::string& relative) {
  return std::string(CIPHER_INSTANCES_DIR) + "/" + relative;
}

inline Problem loadShared(const std::string& relative) {
  return loadInstance(instancePath(relative));
}

inline Robot diskRobot(double sx, double sy, double gx, double gy) {
  Robot r;
  r.type = findRobotType("unicycle_first_order_0_sphere");
  r.start = Eigen::Vector3d(sx, sy, 0.0);
  r.goal = Eigen::Vector3d(gx, gy, 0.0);
  return r;
}

inline Problem openProblem(double size) {
  Problem p;
  p.workspace.min = Eigen::Vector2d(0.0, 0.0);
  p.workspace.max = Eigen::Vector2d(size, size);
  return p;
}

}  // namespace cipher::test

#include "cipher/model/robot_types.hpp"

#include <algorithm>
#include <cmath>

namespace cipher {

double Footprint::boundingRadius() const {
  if (shape == FootprintShape::Disk) return radius;
  return 0.5 * std::hypot(length, width);
}

namespace {

Eigen::VectorXd propagateUnicycleFirstOrder(const Eigen::VectorXd& s, const Eigen::VectorXd& u, double dt) {
  Eigen::VectorXd next = s;
  next[0] += u[0] * std::cos(s[2]) * dt;
  next[1] += u[0] * std::sin(s[2]) * dt;
  next[2] += u[1] * dt;
  return next;
}

// Parameters follow the public dynobench model files of each type. Types without a propagator
// are known (their instances load) but no planner accepts them yet.
std::vector<RobotType> makeTable() {
  std::vector<RobotType> table;

  RobotType unicycle1;
  unicycle1.name = "unicycle_first_order_0_sphere";
  unicycle1.footprint = {FootprintShape::Disk, 0.4, 0.0, 0.0};
  unicycle1.stateDim = 3;
  unicycle1.stateNames = {"x", "y", "yaw"};
  unicycle1.yawIndex = 2;
  unicycle1.maxSpeed = 0.5;
  unicycle1.actionLower = {-0.5, -0.5};
  unicycle1.actionUpper = {0.5, 0.5};
  unicycle1.propagate = propagateUnicycleFirstOrder;
  unicycle1.geometricSupported = true;
  table.push_back(unicycle1);

  RobotType unicycle2;
  unicycle2.name = "unicycle_second_order_0";
  unicycle2.footprint = {FootprintShape::Box, 0.0, 0.5, 0.25};
  // The shared instance files give four numbers for this type; issue 5 pins down their meaning.
  unicycle2.stateDim = 4;
  unicycle2.stateNames = {"x", "y", "yaw", "v"};
  unicycle2.yawIndex = 2;
  unicycle2.maxSpeed = 0.5;
  unicycle2.actionLower = {-0.25, -0.25};
  unicycle2.actionUpper = {0.25, 0.25};
  table.push_back(unicycle2);

  RobotType doubleIntegrator;
  doubleIntegrator.name = "double_integrator_0";
  doubleIntegrator.footprint = {FootprintShape::Disk, 0.1, 0.0, 0.0};
  doubleIntegrator.stateDim = 4;
  doubleIntegrator.stateNames = {"x", "y", "vx", "vy"};
  doubleIntegrator.yawIndex = -1;
  doubleIntegrator.maxSpeed = 0.5;
  doubleIntegrator.actionLower = {-2.0, -2.0};
  doubleIntegrator.actionUpper = {2.0, 2.0};
  table.push_back(doubleIntegrator);

  RobotType car;
  car.name = "car_first_order_0";
  car.footprint = {FootprintShape::Box, 0.0, 0.5, 0.25};
  car.stateDim = 3;
  car.stateNames = {"x", "y", "yaw"};
  car.yawIndex = 2;
  car.maxSpeed = 0.5;
  car.actionLower = {-0.1, -M_PI / 3.0};
  car.actionUpper = {0.5, M_PI / 3.0};
  table.push_back(car);

  return table;
}

}  // namespace

const std::vector<RobotType>& robotTypes() {
  static const std::vector<RobotType> table = makeTable();
  return table;
}

const RobotType* findRobotType(std::string_view name) {
  const auto& table = robotTypes();
  auto it = std::find_if(table.begin(), table.end(), [&](const RobotType& t) { return t.name == name; });
  return it == table.end() ? nullptr : &*it;
}

}  // namespace cipher

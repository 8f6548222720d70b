#include "cipher/model/robot_types.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace cipher {

double Footprint::boundingRadius() const {
  if (shape == FootprintShape::Disk) return radius;
  return 0.5 * std::hypot(length, width);
}

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Explicit Euler steps, the integration FORMATS.md (docs/FORMATS.md) specifies: the position
// moves with the velocity and heading at the start of the step, so between two states a robot
// moves in a straight line at constant speed.
Eigen::VectorXd propagateUnicycleFirstOrder(const Eigen::VectorXd& s, const Eigen::VectorXd& u, double dt) {
  Eigen::VectorXd next = s;
  next[0] += u[0] * std::cos(s[2]) * dt;
  next[1] += u[0] * std::sin(s[2]) * dt;
  next[2] += u[1] * dt;
  return next;
}

// State (x, y, yaw, v, w), action (a, w_dot).
Eigen::VectorXd propagateUnicycleSecondOrder(const Eigen::VectorXd& s, const Eigen::VectorXd& u, double dt) {
  Eigen::VectorXd next = s;
  next[0] += s[3] * std::cos(s[2]) * dt;
  next[1] += s[3] * std::sin(s[2]) * dt;
  next[2] += s[4] * dt;
  next[3] += u[0] * dt;
  next[4] += u[1] * dt;
  return next;
}

// State (x, y, vx, vy), action (ax, ay).
Eigen::VectorXd propagateDoubleIntegrator(const Eigen::VectorXd& s, const Eigen::VectorXd& u, double dt) {
  Eigen::VectorXd next = s;
  next[0] += s[2] * dt;
  next[1] += s[3] * dt;
  next[2] += u[0] * dt;
  next[3] += u[1] * dt;
  return next;
}

RobotType makeType(std::string name, Footprint footprint, std::vector<std::string> stateNames, int yawIndex,
                   double maxSpeed) {
  RobotType t;
  t.name = std::move(name);
  t.footprint = footprint;
  t.stateDim = static_cast<int>(stateNames.size());
  t.stateNames = std::move(stateNames);
  t.yawIndex = yawIndex;
  t.maxSpeed = maxSpeed;
  t.stateLower.assign(t.stateNames.size(), -kInf);
  t.stateUpper.assign(t.stateNames.size(), kInf);
  return t;
}

// Parameters follow the public dynobench models of each type (docs/FORMATS.md lists them).
// Types without a propagator are known (their instances load) but no planner accepts them.
std::vector<RobotType> makeTable() {
  const Footprint disk04{FootprintShape::Disk, 0.4, 0.0, 0.0};
  const Footprint disk01{FootprintShape::Disk, 0.1, 0.0, 0.0};
  const Footprint box{FootprintShape::Box, 0.0, 0.5, 0.25};
  std::vector<RobotType> table;

  RobotType first = makeType("unicycle_first_order_0_sphere", disk04, {"x", "y", "yaw"}, 2, 0.5);
  first.actionLower = {-0.5, -0.5};  // v, w
  first.actionUpper = {0.5, 0.5};
  first.propagate = propagateUnicycleFirstOrder;
  first.dynamics = Dynamics::UnicycleFirstOrder;
  first.geometricSupported = true;
  table.push_back(std::move(first));

  RobotType second = makeType("unicycle_second_order_0", box, {"x", "y", "yaw", "v", "w"}, 2, 0.5);
  second.actionLower = {-0.25, -0.25};  // a, w_dot
  second.actionUpper = {0.25, 0.25};
  second.stateLower = {-kInf, -kInf, -kInf, -0.5, -0.5};
  second.stateUpper = {kInf, kInf, kInf, 0.5, 0.5};
  second.velocityIndices = {3, 4};
  second.omittableTrailing = 1;  // the shared instances give [x, y, yaw, v]
  second.propagate = propagateUnicycleSecondOrder;
  second.dynamics = Dynamics::UnicycleSecondOrder;
  table.push_back(std::move(second));

  // |vx|, |vy| <= 1 bounds the speed by sqrt(2).
  RobotType dint = makeType("double_integrator_0", disk01, {"x", "y", "vx", "vy"}, -1, std::sqrt(2.0));
  dint.actionLower = {-1.0, -1.0};  // ax, ay
  dint.actionUpper = {1.0, 1.0};
  dint.stateLower = {-kInf, -kInf, -1.0, -1.0};
  dint.stateUpper = {kInf, kInf, 1.0, 1.0};
  dint.velocityIndices = {2, 3};
  dint.propagate = propagateDoubleIntegrator;
  dint.dynamics = Dynamics::DoubleIntegrator;
  table.push_back(std::move(dint));

  RobotType car = makeType("car_first_order_0", box, {"x", "y", "yaw"}, 2, 0.5);
  car.actionLower = {-0.1, -M_PI / 3.0};
  car.actionUpper = {0.5, M_PI / 3.0};
  table.push_back(std::move(car));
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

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

RobotType row(std::string name, Footprint footprint, std::vector<std::string> stateNames, int yawIndex,
              double maxSpeed, std::vector<double> actionLower, std::vector<double> actionUpper,
              Propagator propagate, bool geometricSupported) {
  RobotType t;
  t.name = std::move(name);
  t.footprint = footprint;
  t.stateDim = static_cast<int>(stateNames.size());
  t.stateNames = std::move(stateNames);
  t.yawIndex = yawIndex;
  t.maxSpeed = maxSpeed;
  t.actionLower = std::move(actionLower);
  t.actionUpper = std::move(actionUpper);
  t.propagate = std::move(propagate);
  t.geometricSupported = geometricSupported;
  return t;
}

// Parameters follow the public dynobench model files of each type. Types without a propagator
// are known (their instances load) but no planner accepts them yet. The shared instance files
// give four numbers for the second-order unicycle; issue 5 pins down their meaning.
std::vector<RobotType> makeTable() {
  const Footprint disk04{FootprintShape::Disk, 0.4, 0.0, 0.0};
  const Footprint disk01{FootprintShape::Disk, 0.1, 0.0, 0.0};
  const Footprint box{FootprintShape::Box, 0.0, 0.5, 0.25};
  return {
      row("unicycle_first_order_0_sphere", disk04, {"x", "y", "yaw"}, 2, 0.5, {-0.5, -0.5}, {0.5, 0.5},
          propagateUnicycleFirstOrder, true),
      row("unicycle_second_order_0", box, {"x", "y", "yaw", "v"}, 2, 0.5, {-0.25, -0.25}, {0.25, 0.25}, {},
          false),
      row("double_integrator_0", disk01, {"x", "y", "vx", "vy"}, -1, 0.5, {-2.0, -2.0}, {2.0, 2.0}, {},
          false),
      row("car_first_order_0", box, {"x", "y", "yaw"}, 2, 0.5, {-0.1, -M_PI / 3.0}, {0.5, M_PI / 3.0}, {},
          false),
  };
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

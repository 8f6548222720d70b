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

struct Row {
  std::string name;
  Footprint footprint;
  std::vector<std::string> stateNames;
  int yawIndex = -1;
  double maxSpeed = 0.0;
  std::vector<double> actionLower, actionUpper, stateLower, stateUpper;
  std::vector<int> velocityIndices;
  int omittableTrailing = 0;
  Propagator propagate;
  bool geometricSupported = false;
};

RobotType makeType(Row r) {
  RobotType t;
  t.name = std::move(r.name);
  t.footprint = r.footprint;
  t.stateDim = static_cast<int>(r.stateNames.size());
  t.stateNames = std::move(r.stateNames);
  t.yawIndex = r.yawIndex;
  t.maxSpeed = r.maxSpeed;
  t.actionLower = std::move(r.actionLower);
  t.actionUpper = std::move(r.actionUpper);
  t.stateLower =
      r.stateLower.empty() ? std::vector<double>(t.stateNames.size(), -kInf) : std::move(r.stateLower);
  t.stateUpper =
      r.stateUpper.empty() ? std::vector<double>(t.stateNames.size(), kInf) : std::move(r.stateUpper);
  t.velocityIndices = std::move(r.velocityIndices);
  t.omittableTrailing = r.omittableTrailing;
  t.propagate = std::move(r.propagate);
  t.geometricSupported = r.geometricSupported;
  return t;
}

// Parameters follow the public dynobench models of each type (docs/FORMATS.md lists them).
// Types without a propagator are known (their instances load) but no planner accepts them.
std::vector<RobotType> makeTable() {
  const Footprint disk04{FootprintShape::Disk, 0.4, 0.0, 0.0};
  const Footprint disk01{FootprintShape::Disk, 0.1, 0.0, 0.0};
  const Footprint box{FootprintShape::Box, 0.0, 0.5, 0.25};
  std::vector<RobotType> table;
  table.push_back(makeType({"unicycle_first_order_0_sphere",
                            disk04,
                            {"x", "y", "yaw"},
                            2,
                            0.5,
                            {-0.5, -0.5},
                            {0.5, 0.5},
                            {},
                            {},
                            {},
                            0,
                            propagateUnicycleFirstOrder,
                            true}));
  table.push_back(makeType({"unicycle_second_order_0",
                            box,
                            {"x", "y", "yaw", "v", "w"},
                            2,
                            0.5,
                            {-0.25, -0.25},
                            {0.25, 0.25},
                            {-kInf, -kInf, -kInf, -0.5, -0.5},
                            {kInf, kInf, kInf, 0.5, 0.5},
                            {3, 4},
                            1,
                            propagateUnicycleSecondOrder,
                            false}));
  // |vx|, |vy| <= 1 bounds the speed by sqrt(2).
  table.push_back(makeType({"double_integrator_0",
                            disk01,
                            {"x", "y", "vx", "vy"},
                            -1,
                            std::sqrt(2.0),
                            {-1.0, -1.0},
                            {1.0, 1.0},
                            {-kInf, -kInf, -1.0, -1.0},
                            {kInf, kInf, 1.0, 1.0},
                            {2, 3},
                            0,
                            propagateDoubleIntegrator,
                            false}));
  table.push_back(makeType({"car_first_order_0",
                            box,
                            {"x", "y", "yaw"},
                            2,
                            0.5,
                            {-0.1, -M_PI / 3.0},
                            {0.5, M_PI / 3.0},
                            {},
                            {},
                            {},
                            0,
                            {},
                            false}));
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

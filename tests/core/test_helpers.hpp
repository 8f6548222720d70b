#pragma once

// Small builders shared by the core tests.

#include <gtest/gtest.h>

#include <functional>
#include <optional>
#include <string>

#include "cipher/io/instance_io.hpp"
#include "cipher/model/plan.hpp"
#include "cipher/model/problem.hpp"
#include "cipher/model/robot_types.hpp"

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

/// A robot of type `typeName` at rest (every other state component zero, yaw 0) going from
/// (sx, sy) to (gx, gy).
inline Robot restingRobot(const char* typeName, double sx, double sy, double gx, double gy) {
  Robot r;
  r.type = findRobotType(typeName);
  r.start = Eigen::VectorXd::Zero(r.type->stateDim);
  r.start[0] = sx;
  r.start[1] = sy;
  r.goal = r.start;
  r.goal[0] = gx;
  r.goal[1] = gy;
  return r;
}

/// Both plans solved, with the same states and actions for every robot.
inline void expectSamePlans(const Plan& a, const Plan& b) {
  ASSERT_EQ(a.status, PlanStatus::Solved) << a.reason;
  ASSERT_EQ(b.status, PlanStatus::Solved) << b.reason;
  ASSERT_EQ(a.result.size(), b.result.size());
  for (std::size_t i = 0; i < a.result.size(); ++i) {
    EXPECT_EQ(a.result[i].states, b.result[i].states) << "robot " << i;
    EXPECT_EQ(a.result[i].actions, b.result[i].actions) << "robot " << i;
  }
}

/// Every robot's actions (one fewer than its states) integrate with its type's propagator to the
/// next state within 1e-3 (FORMATS.md).
inline void expectActionsReproduceStates(const Problem& problem, const Plan& plan) {
  ASSERT_EQ(plan.result.size(), problem.robots.size());
  for (std::size_t i = 0; i < plan.result.size(); ++i) {
    const Trajectory& t = plan.result[i];
    const RobotType& type = *problem.robots[i].type;
    ASSERT_EQ(t.actions.size() + 1, t.states.size()) << "robot " << i;
    for (std::size_t k = 0; k < t.actions.size(); ++k) {
      const Eigen::VectorXd next = type.propagate(t.states[k], t.actions[k], plan.dt);
      ASSERT_LT((next - t.states[k + 1]).cwiseAbs().maxCoeff(), 1e-3) << "robot " << i << " step " << k;
    }
  }
}

/// The box [x0, x1] x [y0, y1].
inline Box wall(double x0, double y0, double x1, double y1) {
  Box b;
  b.center = Eigen::Vector2d(0.5 * (x0 + x1), 0.5 * (y0 + y1));
  b.size = Eigen::Vector2d(x1 - x0, y1 - y0);
  return b;
}

inline Problem openProblem(double size) {
  Problem p;
  p.workspace.min = Eigen::Vector2d(0.0, 0.0);
  p.workspace.max = Eigen::Vector2d(size, size);
  return p;
}

/// Two disks swapping ends of a 12 m corridor (y in [1, 2]) with one alcove (x in [5.4, 6.6],
/// y in [2, 3.4]): one of them has to step into the alcove and wait for the other.
inline Problem alcoveSwap() {
  Problem problem = openProblem(12.0);
  problem.workspace.max = Eigen::Vector2d(12.0, 4.0);
  problem.workspace.obstacles = {wall(0.0, 0.0, 12.0, 1.0), wall(0.0, 2.0, 5.4, 4.0),
                                 wall(6.6, 2.0, 12.0, 4.0), wall(5.4, 3.4, 6.6, 4.0)};
  problem.robots = {diskRobot(0.6, 1.5, 11.4, 1.5), diskRobot(11.4, 1.5, 0.6, 1.5)};
  return problem;
}

/// A 20 x 20 m workspace whose box [11, 19] x [8, 12] is walled off but for a door of `door`
/// metres in its west wall, centred on y = 10 (tests/data/sealed_room.yaml has the 0.76 m door).
/// A robot wider than the door never reaches a goal inside, and a door wider than 0.9 of the
/// robot's inscribed diameter keeps that from being proved (reachability.hpp proves gaps below
/// 2 r - 0.2 r shut), so the planners search until their deadline or a cancel: 0.76 m for the
/// 0.8 m disks, 0.24 m for 0.25 m wide boxes. `door` 0: sealed, proved unreachable at once.
inline Problem sealedGoalWorkspace(double door = 0.76) {
  Problem problem;
  problem.workspace.min = Eigen::Vector2d(0.0, 0.0);
  problem.workspace.max = Eigen::Vector2d(20.0, 20.0);
  problem.workspace.obstacles = {wall(10, 12, 20, 13), wall(10, 7, 20, 8), wall(10, 10 + 0.5 * door, 11, 13),
                                 wall(10, 7, 11, 10 - 0.5 * door), wall(19, 7, 20, 13)};
  return problem;
}

inline bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

/// The InputError `action` throws; a test failure (and nullopt) if it throws none.
inline std::optional<InputError> thrown(const std::function<void()>& action) {
  try {
    action();
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "expected an InputError, nothing was thrown";
  return std::nullopt;
}

/// Checks every attribute of the error and that its message names the file, robot and field.
inline void expectError(const std::optional<InputError>& e, InputErrorCode code, int robot,
                        const std::string& field, const std::string& file) {
  ASSERT_TRUE(e.has_value());
  const std::string what = e->what();
  EXPECT_EQ(e->code(), code) << "got " << toString(e->code()) << ", expected " << toString(code) << ": "
                             << what;
  EXPECT_EQ(e->robot(), robot) << what;
  EXPECT_EQ(e->field(), field) << what;
  EXPECT_EQ(e->file(), file) << what;
  if (robot >= 0) {
    EXPECT_TRUE(contains(what, "robot " + std::to_string(robot) + ":")) << what;
  }
  if (!field.empty()) {
    EXPECT_TRUE(contains(what, "'" + field + "'")) << what;
  }
  if (!file.empty()) {
    EXPECT_TRUE(contains(what, file)) << what;
  }
  EXPECT_TRUE(contains(what, toString(code))) << what;
}

}  // namespace cipher::test

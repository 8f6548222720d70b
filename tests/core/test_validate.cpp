#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <iterator>
#include <limits>
#include <optional>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "cipher/geometry/geometry.hpp"
#include "cipher/model/plan.hpp"
#include "cipher/model/problem.hpp"
#include "cipher/model/robot_types.hpp"
#include "cipher/validate/validate.hpp"

namespace cipher {
namespace {

using Eigen::Vector2d;
using Eigen::VectorXd;

constexpr double kDt = 0.1;
constexpr double kRadius = 0.4;
const double kPi = std::acos(-1.0);

VectorXd pose(double x, double y, double yaw = 0.0) {
  VectorXd s(3);
  s << x, y, yaw;
  return s;
}

VectorXd pose(const Vector2d& p, double yaw = 0.0) {
  return pose(p.x(), p.y(), yaw);
}

Box makeBox(double cx, double cy, double w, double h) {
  Box b;
  b.center = Vector2d(cx, cy);
  b.size = Vector2d(w, h);
  return b;
}

/// `steps` equal straight steps from `from` to `to` (steps + 1 states), constant yaw.
Trajectory linear(const Vector2d& from, const Vector2d& to, int steps, double yaw = 0.0) {
  Trajectory t;
  for (int k = 0; k <= steps; ++k) {
    t.states.push_back(pose(from + (to - from) * (static_cast<double>(k) / steps), yaw));
  }
  return t;
}

/// Appends `more` to `t`, dropping the first state of `more` (it repeats t's last).
void append(Trajectory& t, const Trajectory& more) {
  t.states.insert(t.states.end(), more.states.begin() + 1, more.states.end());
}

Plan solvedPlan(std::vector<Trajectory> trajectories) {
  Plan plan;
  plan.status = PlanStatus::Solved;
  plan.planner = "test";
  plan.dt = kDt;
  plan.result = std::move(trajectories);
  return plan;
}

std::string describe(const ValidationReport& report) {
  std::string text;
  for (const Violation& v : report.violations)
    text += std::string(toString(v.kind)) + ": " + v.message + "\n";
  return text.empty() ? "(no violations)" : text;
}

/// Passes if the report is not empty and every violation in it is of `kind`.
::testing::AssertionResult onlyKind(const ValidationReport& report, ViolationKind kind) {
  if (report.violations.empty()) {
    return ::testing::AssertionFailure() << "expected " << toString(kind) << ", got no violations";
  }
  for (const Violation& v : report.violations) {
    if (v.kind != kind) {
      return ::testing::AssertionFailure() << "expected only " << toString(kind) << ", got:\n"
                                           << describe(report);
    }
  }
  return ::testing::AssertionSuccess();
}

class ValidatorTest : public ::testing::Test {
 protected:
  void SetUp() override {
    type_ = findRobotType("unicycle_first_order_0_sphere");
    ASSERT_NE(type_, nullptr);
    ASSERT_DOUBLE_EQ(type_->footprint.radius, kRadius);
    ASSERT_DOUBLE_EQ(type_->maxSpeed * kDt, 0.05);
  }

  Robot robot(const Vector2d& start, const Vector2d& goal, double startYaw = 0.0) const {
    Robot r;
    r.type = type_;
    r.start = pose(start, startYaw);
    r.goal = pose(goal);
    return r;
  }

  /// A robot whose start and goal are the first and last states of `t`.
  Robot robotFor(const Trajectory& t) const {
    Robot r;
    r.type = type_;
    r.start = t.states.front();
    r.goal = t.states.back();
    return r;
  }

  /// The [0, 10] x [0, 10] workspace.
  static Problem problemWith(std::vector<Robot> robots, std::vector<Box> obstacles = {}) {
    Problem p;
    p.workspace.min = Vector2d(0.0, 0.0);
    p.workspace.max = Vector2d(10.0, 10.0);
    p.workspace.obstacles = std::move(obstacles);
    p.robots = std::move(robots);
    return p;
  }

  /// Two robots on straight, clear, valid paths of different lengths.
  void twoRobotPlan(Problem& problem, Plan& plan) const {
    Trajectory a = linear(Vector2d(1.0, 1.0), Vector2d(3.0, 1.0), 50);
    Trajectory b = linear(Vector2d(1.0, 5.0), Vector2d(8.0, 5.0), 140);
    problem = problemWith({robotFor(a), robotFor(b)});
    plan = solvedPlan({a, b});
  }

  RobotTypePtr type_;
};

// A path along direction (1, -1) past the corner (6, 6) of the box [4, 6] x [4, 6], whose closest
// point to the corner is at distance `h`; the samples straddle that point at +-0.025 m.
// The straddling step is the one from state `half` to state `half + 1`.
Trajectory cornerPass(double h, int half) {
  const Vector2d corner(6.0, 6.0);
  const Vector2d normal = Vector2d(1.0, 1.0).normalized();
  const Vector2d along = Vector2d(1.0, -1.0).normalized();
  const Vector2d foot = corner + h * normal;
  Trajectory t;
  for (int j = -half; j <= half + 1; ++j) t.states.push_back(pose(foot + (-0.025 + 0.05 * j) * along));
  return t;
}

Box cornerBox() {
  return makeBox(5.0, 5.0, 2.0, 2.0);
}

// ---------------------------------------------------------------------------------------------
// Valid plans

TEST_F(ValidatorTest, AcceptsStraightLinePlan) {
  const Trajectory t = linear(Vector2d(1.0, 1.0), Vector2d(4.0, 1.0), 75);
  const auto report =
      validatePlan(problemWith({robot(Vector2d(1.0, 1.0), Vector2d(4.0, 1.0))}), solvedPlan({t}));
  EXPECT_TRUE(report.valid()) << describe(report);
}

TEST_F(ValidatorTest, AcceptsTwoRobotsWithDifferentPathLengths) {
  Problem problem;
  Plan plan;
  twoRobotPlan(problem, plan);
  const auto report = validatePlan(problem, plan);
  EXPECT_TRUE(report.valid()) << describe(report);
}

TEST_F(ValidatorTest, AcceptsPathPassingCloseToObstacleCornerButClear) {
  const Trajectory t = cornerPass(0.401, 20);
  ASSERT_LT(geometry::segmentBoxDistance(t.states[20].head<2>(), t.states[21].head<2>(), cornerBox()), 0.402);
  const auto report = validatePlan(problemWith({robotFor(t)}, {cornerBox()}), solvedPlan({t}));
  EXPECT_TRUE(report.valid()) << describe(report);
}

TEST_F(ValidatorTest, AcceptsSlidingAlongWallAtExactlyTheRadius) {
  // Top side of the box is y = 6; the centre stays at y = 6.4.
  const Trajectory t = linear(Vector2d(3.0, 6.4), Vector2d(7.0, 6.4), 80);
  const auto report = validatePlan(problemWith({robotFor(t)}, {cornerBox()}), solvedPlan({t}));
  EXPECT_TRUE(report.valid()) << describe(report);
}

TEST_F(ValidatorTest, AcceptsStartYawDifferingByTwoPi) {
  Trajectory t = linear(Vector2d(1.0, 1.0), Vector2d(2.0, 1.0), 20, 0.5);
  t.states[0][2] = 0.5 + 2.0 * kPi;
  const auto report =
      validatePlan(problemWith({robot(Vector2d(1.0, 1.0), Vector2d(2.0, 1.0), 0.5)}), solvedPlan({t}));
  EXPECT_TRUE(report.valid()) << describe(report);
}

TEST_F(ValidatorTest, AcceptsEndingWithinGoalTolerance) {
  const Trajectory t = linear(Vector2d(1.0, 1.0), Vector2d(3.91, 1.0), 60);
  const auto report =
      validatePlan(problemWith({robot(Vector2d(1.0, 1.0), Vector2d(4.0, 1.0))}), solvedPlan({t}));
  EXPECT_TRUE(report.valid()) << describe(report);
}

TEST_F(ValidatorTest, AcceptsHeadOnPassInLanesJustOverTwoRadiiApart) {
  const Trajectory a = linear(Vector2d(3.0, 5.0), Vector2d(7.0, 5.0), 80);
  const Trajectory b = linear(Vector2d(7.05, 5.801), Vector2d(3.05, 5.801), 80);
  const auto report = validatePlan(problemWith({robotFor(a), robotFor(b)}), solvedPlan({a, b}));
  EXPECT_TRUE(report.valid()) << describe(report);
}

// ---------------------------------------------------------------------------------------------
// Plan-level rules

TEST_F(ValidatorTest, RejectsPlanWhoseStatusIsNotSolved) {
  Problem problem;
  Plan plan;
  twoRobotPlan(problem, plan);
  for (PlanStatus status : {PlanStatus::Failed, PlanStatus::Timeout, PlanStatus::Cancelled}) {
    plan.status = status;
    const auto report = validatePlan(problem, plan);
    ASSERT_EQ(report.violations.size(), 1u) << describe(report);
    EXPECT_EQ(report.violations[0].kind, ViolationKind::NotSolved);
    EXPECT_EQ(report.violations[0].robot, -1);
    EXPECT_NE(report.violations[0].message.find(toString(status)), std::string::npos);
  }
}

TEST_F(ValidatorTest, RejectsZeroNegativeAndNonFiniteTimeSteps) {
  Problem problem;
  Plan plan;
  twoRobotPlan(problem, plan);
  for (double dt :
       {0.0, -0.1, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    plan.dt = dt;
    const auto report = validatePlan(problem, plan);
    EXPECT_TRUE(onlyKind(report, ViolationKind::BadTimeStep)) << "dt = " << dt;
  }
}

TEST_F(ValidatorTest, RejectsWrongNumberOfTrajectories) {
  Problem problem;
  Plan plan;
  twoRobotPlan(problem, plan);
  plan.result.pop_back();
  const auto report = validatePlan(problem, plan);
  ASSERT_TRUE(onlyKind(report, ViolationKind::WrongRobotCount));
  EXPECT_EQ(report.violations.size(), 1u);
  plan.result.resize(3, plan.result[0]);
  EXPECT_TRUE(onlyKind(validatePlan(problem, plan), ViolationKind::WrongRobotCount));
}

// ---------------------------------------------------------------------------------------------
// Per-trajectory structure

TEST_F(ValidatorTest, RejectsEmptyTrajectory) {
  Problem problem;
  Plan plan;
  twoRobotPlan(problem, plan);
  plan.result[1].states.clear();
  const auto report = validatePlan(problem, plan);
  ASSERT_TRUE(onlyKind(report, ViolationKind::EmptyTrajectory));
  EXPECT_EQ(report.violations[0].robot, 1);
}

TEST_F(ValidatorTest, RejectsStateWithWrongSize) {
  Problem problem;
  Plan plan;
  twoRobotPlan(problem, plan);
  plan.result[1].states[5].conservativeResize(2);
  const auto report = validatePlan(problem, plan);
  ASSERT_TRUE(onlyKind(report, ViolationKind::WrongStateSize));
  EXPECT_EQ(report.violations[0].robot, 1);
  EXPECT_NEAR(report.violations[0].time, 0.5, 1e-12);
}

TEST_F(ValidatorTest, RejectsNaNAndInfInStates) {
  Problem problem;
  Plan plan;
  twoRobotPlan(problem, plan);
  plan.result[0].states[3][0] = std::numeric_limits<double>::quiet_NaN();
  plan.result[1].states[7][2] = std::numeric_limits<double>::infinity();
  const auto report = validatePlan(problem, plan);
  ASSERT_TRUE(onlyKind(report, ViolationKind::NonFiniteState));
  ASSERT_EQ(report.violations.size(), 2u);
  EXPECT_EQ(report.violations[0].robot, 0);
  EXPECT_NEAR(report.violations[0].time, 0.3, 1e-12);
  EXPECT_EQ(report.violations[1].robot, 1);
  EXPECT_NEAR(report.violations[1].time, 0.7, 1e-12);
}

TEST_F(ValidatorTest, RejectsRobotTypesItCannotCheck) {
  // Neither geometric nor with a propagator.
  RobotType unsupported = *type_;
  unsupported.name = "not_geometric";
  unsupported.geometricSupported = false;
  unsupported.propagate = {};
  // A box footprint without a yaw in its state.
  RobotType boxShaped = *type_;
  boxShaped.name = "box_shaped";
  boxShaped.footprint = {FootprintShape::Box, 0.0, 0.5, 0.25, std::nullopt};
  boxShaped.yawIndex = -1;

  Problem problem;
  Plan plan;
  twoRobotPlan(problem, plan);
  problem.robots[1].type = std::make_shared<const RobotType>(unsupported);
  auto report = validatePlan(problem, plan);
  ASSERT_TRUE(onlyKind(report, ViolationKind::UnsupportedType));
  EXPECT_EQ(report.violations[0].robot, 1);
  EXPECT_NE(report.violations[0].message.find("not_geometric"), std::string::npos);

  problem.robots[1].type = type_;
  problem.robots[0].type = std::make_shared<const RobotType>(boxShaped);
  report = validatePlan(problem, plan);
  ASSERT_TRUE(onlyKind(report, ViolationKind::UnsupportedType));
  EXPECT_EQ(report.violations[0].robot, 0);

  // With its yaw, a box footprint is checked like any other.
  boxShaped.yawIndex = 2;
  problem.robots[0].type = std::make_shared<const RobotType>(boxShaped);
  report = validatePlan(problem, plan);
  EXPECT_TRUE(report.valid()) << describe(report);
}

// ---------------------------------------------------------------------------------------------
// Start and goal

TEST_F(ValidatorTest, RejectsPlanStartingElsewhere) {
  Problem problem;
  Plan plan;
  twoRobotPlan(problem, plan);
  plan.result[1] = linear(Vector2d(1.2, 5.0), Vector2d(8.0, 5.0), 140);
  const auto report = validatePlan(problem, plan);
  ASSERT_TRUE(onlyKind(report, ViolationKind::StartMismatch));
  EXPECT_EQ(report.violations[0].robot, 1);
  EXPECT_DOUBLE_EQ(report.violations[0].time, 0.0);
}

TEST_F(ValidatorTest, RejectsPlanStartingWithWrongYaw) {
  Problem problem;
  Plan plan;
  twoRobotPlan(problem, plan);
  plan.result[0].states[0][2] += 0.3;
  const auto report = validatePlan(problem, plan);
  ASSERT_TRUE(onlyKind(report, ViolationKind::StartMismatch));
  EXPECT_EQ(report.violations[0].robot, 0);
  EXPECT_NE(report.violations[0].message.find("yaw"), std::string::npos);
}

TEST_F(ValidatorTest, RejectsPlanThatMissesTheGoal) {
  const Trajectory t = linear(Vector2d(1.0, 1.0), Vector2d(3.7, 1.0), 54);
  const auto report =
      validatePlan(problemWith({robot(Vector2d(1.0, 1.0), Vector2d(4.0, 1.0))}), solvedPlan({t}));
  ASSERT_TRUE(onlyKind(report, ViolationKind::GoalMissed));
  EXPECT_EQ(report.violations[0].robot, 0);
  EXPECT_NEAR(report.violations[0].time, 5.4, 1e-9);
  EXPECT_NEAR(report.violations[0].position.x(), 3.7, 1e-12);
}

// ---------------------------------------------------------------------------------------------
// Motion between samples

TEST_F(ValidatorTest, RejectsStepLongerThanMaxSpeedTimesDt) {
  Problem problem;
  Plan plan;
  twoRobotPlan(problem, plan);
  Trajectory t;
  double x = 1.0;
  for (int k = 0; k <= 30; ++k) {
    t.states.push_back(pose(x, 5.0));
    x += k == 10 ? 0.06 : 0.05;
  }
  plan.result[1] = t;
  problem.robots[1].goal = t.states.back();
  const auto report = validatePlan(problem, plan);
  ASSERT_TRUE(onlyKind(report, ViolationKind::StepTooLong));
  ASSERT_EQ(report.violations.size(), 1u);
  EXPECT_EQ(report.violations[0].robot, 1);
  EXPECT_NEAR(report.violations[0].time, 1.0, 1e-12);
}

TEST_F(ValidatorTest, RejectsCentreLeavingTheWorkspace) {
  Trajectory t = linear(Vector2d(9.5, 5.0), Vector2d(10.1, 5.0), 12);
  append(t, linear(Vector2d(10.1, 5.0), Vector2d(9.5, 5.0), 12));
  const auto report = validatePlan(problemWith({robotFor(t)}), solvedPlan({t}));
  ASSERT_TRUE(onlyKind(report, ViolationKind::OutOfWorkspace));
  ASSERT_EQ(report.violations.size(), 1u);
  EXPECT_EQ(report.violations[0].robot, 0);
  EXPECT_NEAR(report.violations[0].time, 1.0, 1e-6);
  EXPECT_NEAR(report.violations[0].position.x(), 10.0, 1e-6);
}

TEST_F(ValidatorTest, RejectsObstacleCornerClippedBetweenTwoClearSamples) {
  const double h = 0.3993;
  const int half = 20;
  const Trajectory t = cornerPass(h, half);
  Problem problem = problemWith({robotFor(t)}, {cornerBox()});
  // Every sample is clear; only the motion between states `half` and `half + 1` clips the corner.
  for (const VectorXd& s : t.states) {
    ASSERT_TRUE(geometry::diskClearOfObstacles(s.head<2>(), kRadius, problem.workspace));
  }
  ASSERT_FALSE(geometry::sweptDiskClearOfObstacles(t.states[half].head<2>(), t.states[half + 1].head<2>(),
                                                   kRadius, problem.workspace));

  const auto report = validatePlan(problem, solvedPlan({t}));
  ASSERT_TRUE(onlyKind(report, ViolationKind::ObstacleCollision));
  ASSERT_EQ(report.violations.size(), 1u);
  EXPECT_EQ(report.violations[0].robot, 0);
  const double s = (0.025 - std::sqrt(kRadius * kRadius - h * h)) / 0.05;
  EXPECT_NEAR(report.violations[0].time, (half + s) * kDt, 1e-6);
}

TEST_F(ValidatorTest, ReportsEarliestObstacleContactWithRobotTimeAndPosition) {
  // Robot 1 drives +x along y = 5 towards the side x = 5 of the box [5, 7] x [4, 6] and stops at
  // x = 4.7; the disk first touches it when x = 4.6, i.e. after 1.6 / 0.034 steps.
  const Trajectory a = linear(Vector2d(1.0, 1.0), Vector2d(2.0, 1.0), 20);
  const Trajectory b = linear(Vector2d(3.0, 5.0), Vector2d(4.7, 5.0), 50);
  const auto report = validatePlan(problemWith({robotFor(a), robotFor(b)}, {makeBox(6.0, 5.0, 2.0, 2.0)}),
                                   solvedPlan({a, b}));
  ASSERT_TRUE(onlyKind(report, ViolationKind::ObstacleCollision));
  ASSERT_EQ(report.violations.size(), 1u);
  const Violation& v = report.violations[0];
  EXPECT_EQ(v.robot, 1);
  EXPECT_NEAR(v.time, 1.6 / 0.034 * kDt, 1e-6);
  EXPECT_NEAR(v.position.x(), 4.6, 1e-6);
  EXPECT_NEAR(v.position.y(), 5.0, 1e-12);
  EXPECT_EQ(v.message, "robot 1 touches obstacle 0 at t=4.706 s, position (4.60, 5.00)");
}

TEST_F(ValidatorTest, RejectsRobotsTouchingOnlyBetweenSamples) {
  // Head-on in lanes 0.799 apart; the samples straddle the meeting instant, so at every sample the
  // centres are at least 0.8 apart but in between they come within 0.799.
  const double h = 0.799;
  const Trajectory a = linear(Vector2d(3.0, 5.0), Vector2d(7.0, 5.0), 80);
  const Trajectory b = linear(Vector2d(7.05, 5.0 + h), Vector2d(3.05, 5.0 + h), 80);
  for (std::size_t k = 0; k < a.states.size(); ++k) {
    ASSERT_GE((a.states[k].head<2>() - b.states[k].head<2>()).norm(), 2.0 * kRadius) << "sample " << k;
  }
  const auto report = validatePlan(problemWith({robotFor(a), robotFor(b)}), solvedPlan({a, b}));
  ASSERT_TRUE(onlyKind(report, ViolationKind::RobotCollision));
  ASSERT_EQ(report.violations.size(), 1u);
  const Violation& v = report.violations[0];
  EXPECT_EQ(v.robot, 0);
  EXPECT_EQ(v.otherRobot, 1);
  // Relative x goes from -0.05 to +0.05 over step 40; contact once |dx| < sqrt(0.8^2 - h^2).
  const double s = (0.05 - std::sqrt(0.64 - h * h)) / 0.1;
  EXPECT_NEAR(v.time, (40.0 + s) * kDt, 1e-6);
  EXPECT_NE(v.message.find("robot 0"), std::string::npos);
  EXPECT_NE(v.message.find("robot 1"), std::string::npos);
}

TEST_F(ValidatorTest, RejectsRobotRunningIntoAnotherRestingAtItsGoal) {
  // Robot 0 arrives at (5, 5) at t = 3 s and rests there; robot 1 comes down x = 5 afterwards and
  // reaches 0.8 from it at y = 5.8, i.e. t = 6.4 s.
  const Trajectory a = linear(Vector2d(2.0, 5.0), Vector2d(5.0, 5.0), 60);
  const Trajectory b = linear(Vector2d(5.0, 9.0), Vector2d(5.0, 2.0), 140);
  const auto report = validatePlan(problemWith({robotFor(a), robotFor(b)}), solvedPlan({a, b}));
  ASSERT_TRUE(onlyKind(report, ViolationKind::RobotCollision));
  ASSERT_EQ(report.violations.size(), 1u) << "one contact episode, one violation";
  const Violation& v = report.violations[0];
  EXPECT_EQ(v.robot, 0);
  EXPECT_EQ(v.otherRobot, 1);
  EXPECT_NEAR(v.time, 6.4, 1e-6);
  EXPECT_NEAR(v.position.x(), 5.0, 1e-9);
  EXPECT_NEAR(v.position.y(), 5.0, 1e-9);
}

TEST_F(ValidatorTest, RejectsRobotPassingThroughOneThatNeverMoves) {
  Trajectory still;
  still.states.push_back(pose(5.0, 5.0));
  const Trajectory mover = linear(Vector2d(2.0, 5.3), Vector2d(8.0, 5.3), 120);
  const auto report =
      validatePlan(problemWith({robotFor(mover), robotFor(still)}), solvedPlan({mover, still}));
  ASSERT_TRUE(onlyKind(report, ViolationKind::RobotCollision));
  EXPECT_EQ(report.violations[0].robot, 0);
  EXPECT_EQ(report.violations[0].otherRobot, 1);
  // Contact once |x - 5| < sqrt(0.64 - 0.09).
  EXPECT_NEAR(report.violations[0].time, (3.0 - std::sqrt(0.55)) / 0.05 * kDt, 1e-6);
}

TEST_F(ValidatorTest, RejectsTwoSingleStatePlansThatOverlap) {
  Trajectory a;
  a.states.push_back(pose(5.0, 5.0));
  Trajectory b;
  b.states.push_back(pose(5.5, 5.0));
  const auto report = validatePlan(problemWith({robotFor(a), robotFor(b)}), solvedPlan({a, b}));
  ASSERT_TRUE(onlyKind(report, ViolationKind::RobotCollision));
  EXPECT_DOUBLE_EQ(report.violations[0].time, 0.0);
}

TEST_F(ValidatorTest, RobotCollisionVerdictAgreesWithDenseSampling) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const int perStep = 100;
  int collisions = 0;
  int clear = 0;
  for (int trial = 0; trial < 200; ++trial) {
    auto walk = [&](Vector2d p, int steps) {
      Trajectory t;
      t.states.push_back(pose(p));
      for (int k = 0; k < steps; ++k) {
        const double angle = 2.0 * kPi * unit(rng);
        p += 0.05 * unit(rng) * Vector2d(std::cos(angle), std::sin(angle));
        t.states.push_back(pose(p));
      }
      return t;
    };
    const Trajectory a = walk(Vector2d(5.0, 5.0), 40);
    const Trajectory b =
        walk(Vector2d(5.8 + 0.6 * unit(rng), 4.7 + 0.6 * unit(rng)), 10 + static_cast<int>(30 * unit(rng)));
    const auto report = validatePlan(problemWith({robotFor(a), robotFor(b)}), solvedPlan({a, b}));
    ASSERT_TRUE(report.valid() || onlyKind(report, ViolationKind::RobotCollision)) << describe(report);

    auto at = [](const Trajectory& t, double k) -> Vector2d {
      const double last = static_cast<double>(t.states.size() - 1);
      if (k >= last) return t.states.back().head<2>();
      const auto i = static_cast<std::size_t>(std::floor(k));
      const double f = k - static_cast<double>(i);
      return (1.0 - f) * t.states[i].head<2>() + f * t.states[i + 1].head<2>();
    };
    const int steps = static_cast<int>(std::max(a.states.size(), b.states.size())) - 1;
    double sampledMin = std::numeric_limits<double>::infinity();
    std::optional<double> sampledFirst;
    for (int i = 0; i <= steps * perStep; ++i) {
      const double k = static_cast<double>(i) / perStep;
      const double d = (at(a, k) - at(b, k)).norm();
      sampledMin = std::min(sampledMin, d);
      if (!sampledFirst && d < 2.0 * kRadius) sampledFirst = k * kDt;
    }
    // Sampling overestimates the true minimum by at most (relative speed) * (spacing) / 2.
    const double samplingError = 0.1 / perStep / 2.0;
    if (sampledMin < 2.0 * kRadius - 1e-6) {
      ++collisions;
      ASSERT_FALSE(report.valid()) << "trial " << trial << " sampled min " << sampledMin;
      EXPECT_LE(report.violations[0].time, *sampledFirst + 1e-9) << "trial " << trial;
      EXPECT_GE(report.violations[0].time, *sampledFirst - kDt / perStep - 1e-9) << "trial " << trial;
    } else if (sampledMin > 2.0 * kRadius + samplingError) {
      ++clear;
      EXPECT_TRUE(report.valid()) << "trial " << trial << " sampled min " << sampledMin << "\n"
                                  << describe(report);
    }
  }
  // The scenario is built to produce both outcomes often.
  EXPECT_GT(collisions, 20);
  EXPECT_GT(clear, 20);
}

// ---------------------------------------------------------------------------------------------
// Reporting

TEST(ValidatorNames, ToStringGivesDistinctSnakeCaseNames) {
  EXPECT_STREQ(toString(ViolationKind::RobotCollision), "robot_collision");
  EXPECT_STREQ(toString(ViolationKind::ObstacleCollision), "obstacle_collision");
  EXPECT_STREQ(toString(ViolationKind::NotSolved), "not_solved");
  EXPECT_STREQ(toString(ViolationKind::DynamicsMismatch), "dynamics_mismatch");
  std::set<std::string> names;
  const ViolationKind all[] = {
      ViolationKind::NotSolved,
      ViolationKind::BadTimeStep,
      ViolationKind::WrongRobotCount,
      ViolationKind::EmptyTrajectory,
      ViolationKind::WrongStateSize,
      ViolationKind::NonFiniteState,
      ViolationKind::UnsupportedType,
      ViolationKind::StartMismatch,
      ViolationKind::GoalMissed,
      ViolationKind::StepTooLong,
      ViolationKind::OutOfWorkspace,
      ViolationKind::ObstacleCollision,
      ViolationKind::RobotCollision,
      ViolationKind::WrongActionCount,
      ViolationKind::ActionOutOfBounds,
      ViolationKind::DynamicsMismatch,
      ViolationKind::MissingActions,
      ViolationKind::StateOutOfBounds,
      ViolationKind::FinalVelocityNonZero,
      ViolationKind::GoalYawMissed,
  };
  for (ViolationKind kind : all) {
    const std::string name = toString(kind);
    EXPECT_EQ(name.find_first_not_of("abcdefghijklmnopqrstuvwxyz_"), std::string::npos) << name;
    names.insert(name);
  }
  EXPECT_EQ(names.size(), std::size(all));
}

TEST_F(ValidatorTest, StopsCollectingAtMaxViolations) {
  // Every one of the 30 steps is too long.
  const Trajectory t = linear(Vector2d(1.0, 1.0), Vector2d(2.8, 1.0), 30);
  ValidationOptions options;
  options.maxViolations = 5;
  const auto report = validatePlan(problemWith({robotFor(t)}), solvedPlan({t}), options);
  EXPECT_EQ(report.violations.size(), 5u);
  EXPECT_TRUE(onlyKind(report, ViolationKind::StepTooLong));
  EXPECT_EQ(validatePlan(problemWith({robotFor(t)}), solvedPlan({t})).violations.size(), 30u);
}

// ---------------------------------------------------------------------------------------------
// Kinodynamic rules

class ValidatorKinodynamicTest : public ValidatorTest {
 protected:
  /// Integrates `actions` from `start` with the type's own dynamics.
  Trajectory integrate(const VectorXd& start, const std::vector<VectorXd>& actions) const {
    Trajectory t;
    t.states.push_back(start);
    for (const VectorXd& u : actions) {
      t.states.push_back(type_->propagate(t.states.back(), u, kDt));
      t.actions.push_back(u);
    }
    return t;
  }

  static std::vector<VectorXd> constantActions(double v, double w, int steps) {
    VectorXd u(2);
    u << v, w;
    return std::vector<VectorXd>(static_cast<std::size_t>(steps), u);
  }

  /// Robot 0 drives straight at y = 8; robot 1 drives a left arc from (2, 2).
  void kinodynamicPlan(Problem& problem, Plan& plan, const std::vector<VectorXd>& arcActions,
                       double startYaw = 0.3) const {
    const Trajectory a = integrate(pose(1.0, 8.0, 0.0), constantActions(0.3, 0.0, 30));
    const Trajectory b = integrate(pose(2.0, 2.0, startYaw), arcActions);
    problem = problemWith({robotFor(a), robotFor(b)});
    plan = solvedPlan({a, b});
  }
};

TEST_F(ValidatorKinodynamicTest, AcceptsPlanThatIntegratesItsActions) {
  Problem problem;
  Plan plan;
  kinodynamicPlan(problem, plan, constantActions(0.5, 0.2, 40));
  const auto report = validatePlan(problem, plan);
  EXPECT_TRUE(report.valid()) << describe(report);
}

TEST_F(ValidatorKinodynamicTest, AcceptsYawStoredWrappedToPlusMinusPi) {
  // Start at yaw 3.0 and turn past pi; every stored yaw is wrapped into [-pi, pi].
  Problem problem;
  Plan plan;
  kinodynamicPlan(problem, plan, constantActions(0.4, 0.5, 40), 3.0);
  for (VectorXd& s : plan.result[1].states) s[2] = std::remainder(s[2], 2.0 * kPi);
  ASSERT_LT(plan.result[1].states.back()[2], 0.0);
  problem.robots[1].goal = plan.result[1].states.back();
  const auto report = validatePlan(problem, plan);
  EXPECT_TRUE(report.valid()) << describe(report);
}

TEST_F(ValidatorKinodynamicTest, RejectsWrongNumberOfActions) {
  Problem problem;
  Plan plan;
  kinodynamicPlan(problem, plan, constantActions(0.5, 0.2, 40));
  plan.result[1].actions.pop_back();
  const auto report = validatePlan(problem, plan);
  ASSERT_TRUE(onlyKind(report, ViolationKind::WrongActionCount));
  EXPECT_EQ(report.violations[0].robot, 1);
}

TEST_F(ValidatorKinodynamicTest, RejectsActionOutsideTheTypeBounds) {
  std::vector<VectorXd> actions = constantActions(0.5, 0.2, 40);
  actions[5][1] = 0.7;  // turn rate limit is 0.5
  Problem problem;
  Plan plan;
  kinodynamicPlan(problem, plan, actions);
  const auto report = validatePlan(problem, plan);
  ASSERT_TRUE(onlyKind(report, ViolationKind::ActionOutOfBounds));
  ASSERT_EQ(report.violations.size(), 1u);
  EXPECT_EQ(report.violations[0].robot, 1);
  EXPECT_NEAR(report.violations[0].time, 0.5, 1e-12);
}

TEST_F(ValidatorKinodynamicTest, RejectsStatesThatDoNotFollowFromTheActions) {
  Problem problem;
  Plan plan;
  kinodynamicPlan(problem, plan, constantActions(0.5, 0.2, 40));
  // Within bounds, but integrating it no longer gives the next state (yaw off by 0.005).
  plan.result[1].actions[7][1] += 0.05;
  const auto report = validatePlan(problem, plan);
  ASSERT_TRUE(onlyKind(report, ViolationKind::DynamicsMismatch));
  ASSERT_EQ(report.violations.size(), 1u);
  EXPECT_EQ(report.violations[0].robot, 1);
  EXPECT_NEAR(report.violations[0].time, 0.7, 1e-12);
  EXPECT_NE(report.violations[0].message.find("yaw"), std::string::npos);
}

TEST_F(ValidatorKinodynamicTest, AcceptsDynamicsErrorWithinTolerance) {
  Problem problem;
  Plan plan;
  kinodynamicPlan(problem, plan, constantActions(0.5, 0.2, 40));
  plan.result[1].actions[7][1] += 0.005;  // yaw off by 0.0005 < 1e-3
  const auto report = validatePlan(problem, plan);
  EXPECT_TRUE(report.valid()) << describe(report);
}

// ---------------------------------------------------------------------------------------------
// Oriented boxes (the geometry behind the box-footprint checks)

geometry::OrientedBox orientedBox(double x, double y, double yaw, double length, double width) {
  return geometry::OrientedBox::fromPose(Vector2d(x, y), yaw, length, width);
}

/// Brute-force reference: the smallest distance from points sampled densely on each boundary to
/// the other box's sides, negative if a sampled point lies strictly inside the other box.
double sampledBoxDistance(const geometry::OrientedBox& a, const geometry::OrientedBox& b, int perSide) {
  double best = std::numeric_limits<double>::infinity();
  bool inside = false;
  for (const auto& [from, to] : {std::make_pair(&a, &b), std::make_pair(&b, &a)}) {
    const auto c = from->corners();
    const auto d = to->corners();
    for (std::size_t i = 0; i < 4; ++i) {
      for (int k = 0; k < perSide; ++k) {
        const double f = static_cast<double>(k) / perSide;
        const Vector2d p = (1.0 - f) * c[i] + f * c[(i + 1) % 4];
        inside = inside || geometry::pointBoxSignedDistance(p, *to) < -1e-12;
        for (std::size_t e = 0; e < 4; ++e)
          best = std::min(best, geometry::pointSegmentDistance(p, d[e], d[(e + 1) % 4]));
      }
    }
  }
  return inside ? -best : best;
}

TEST(OrientedBoxes, SignedDistanceOfSimpleConfigurations) {
  // Side by side along x: 0.3 apart.
  EXPECT_NEAR(geometry::boxSignedDistance(orientedBox(0, 0, 0, 0.5, 0.25), orientedBox(0.8, 0, 0, 0.5, 0.25)),
              0.3, 1e-12);
  // Corner to corner: (0.25, 0.125) to (0.55, 0.525).
  const double diagonal = std::hypot(0.3, 0.4);
  EXPECT_NEAR(
      geometry::boxSignedDistance(orientedBox(0, 0, 0, 0.5, 0.25), orientedBox(0.8, 0.65, 0, 0.5, 0.25)),
      diagonal, 1e-12);
  EXPECT_LT(
      geometry::boxSeparationBound(orientedBox(0, 0, 0, 0.5, 0.25), orientedBox(0.8, 0.65, 0, 0.5, 0.25)),
      diagonal);
  // A unit square turned 45 degrees, its lowest corner 0.1 above the top side (y = 0.125).
  const double h = 0.5 * std::sqrt(2.0);
  EXPECT_NEAR(geometry::boxSignedDistance(orientedBox(0, 0, 0, 0.5, 0.25),
                                          orientedBox(0, 0.225 + h, kPi / 4, 1.0, 1.0)),
              0.1, 1e-12);
  // Overlapping by 0.05 along y: the penetration depth.
  EXPECT_NEAR(
      geometry::boxSignedDistance(orientedBox(0, 0, 0, 0.5, 0.25), orientedBox(0.1, 0.2, 0, 0.5, 0.25)),
      -0.05, 1e-12);
  // Touching exactly.
  EXPECT_NEAR(geometry::boxSignedDistance(orientedBox(0, 0, 0, 0.5, 0.25), orientedBox(0.5, 0, 0, 0.5, 0.25)),
              0.0, 1e-12);
  // Point: outside a corner, inside near a side.
  const auto box = orientedBox(1, 1, kPi / 2, 0.5, 0.25);  // spans x 0.875..1.125, y 0.75..1.25
  EXPECT_NEAR(geometry::pointBoxSignedDistance(Vector2d(1.125 + 0.3, 1.25 + 0.4), box), 0.5, 1e-12);
  EXPECT_NEAR(geometry::pointBoxSignedDistance(Vector2d(1.1, 1.0), box), -0.025, 1e-12);
}

TEST(OrientedBoxes, SignedDistanceAgreesWithDenseSampling) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int disjoint = 0;
  int overlapping = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const auto a = orientedBox(0, 0, 2 * kPi * unit(rng), 0.2 + 0.6 * unit(rng), 0.1 + 0.4 * unit(rng));
    const auto b = orientedBox(-0.8 + 1.6 * unit(rng), -0.8 + 1.6 * unit(rng), 2 * kPi * unit(rng),
                               0.2 + 0.6 * unit(rng), 0.1 + 0.4 * unit(rng));
    const double exact = geometry::boxSignedDistance(a, b);
    const double bound = geometry::boxSeparationBound(a, b);
    const double sampled = sampledBoxDistance(a, b, 400);
    EXPECT_LE(bound, exact + 1e-12) << "trial " << trial;
    if (sampled > 0.0) {
      ++disjoint;
      // Boundary samples are at most 2 mm apart: the sampled distance overestimates by at most
      // 1 mm (and misses only overlaps thinner than that).
      EXPECT_GE(exact, -1e-3) << "trial " << trial;
      EXPECT_NEAR(exact, sampled, 1e-3) << "trial " << trial;
    } else {
      ++overlapping;
      EXPECT_LT(exact, 0.0) << "trial " << trial;
    }
  }
  EXPECT_GT(disjoint, 50);
  EXPECT_GT(overlapping, 50);
}

// ---------------------------------------------------------------------------------------------
// Dynamic types: unicycle_first_order_0_sphere, unicycle_second_order_0, double_integrator_0

VectorXd vec(std::initializer_list<double> values) {
  VectorXd v(static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (double x : values) v[i++] = x;
  return v;
}

/// The test's own explicit Euler step (docs/FORMATS.md), written independently of the table's
/// propagators: the position moves with the velocity and heading at the start of the step.
VectorXd handStep(const std::string& type, const VectorXd& s, const VectorXd& u, double dt) {
  VectorXd n = s;
  if (type == "unicycle_first_order_0_sphere") {
    n[0] += u[0] * std::cos(s[2]) * dt;
    n[1] += u[0] * std::sin(s[2]) * dt;
    n[2] += u[1] * dt;
  } else if (type == "unicycle_second_order_0") {
    n[0] += s[3] * std::cos(s[2]) * dt;
    n[1] += s[3] * std::sin(s[2]) * dt;
    n[2] += s[4] * dt;
    n[3] += u[0] * dt;
    n[4] += u[1] * dt;
  } else if (type == "double_integrator_0") {
    n[0] += s[2] * dt;
    n[1] += s[3] * dt;
    n[2] += u[0] * dt;
    n[3] += u[1] * dt;
  } else {
    ADD_FAILURE() << "no hand integration for " << type;
  }
  return n;
}

Trajectory handIntegrate(const std::string& type, const VectorXd& start, const std::vector<VectorXd>& actions,
                         double dt = kDt) {
  Trajectory t;
  t.states.push_back(start);
  for (const VectorXd& u : actions) {
    t.states.push_back(handStep(type, t.states.back(), u, dt));
    t.actions.push_back(u);
  }
  return t;
}

/// `count` copies of the action (u0, u1).
std::vector<VectorXd> repeat(double u0, double u1, int count) {
  return std::vector<VectorXd>(static_cast<std::size_t>(count), vec({u0, u1}));
}

std::vector<VectorXd> concat(std::initializer_list<std::vector<VectorXd>> parts) {
  std::vector<VectorXd> all;
  for (const auto& part : parts) all.insert(all.end(), part.begin(), part.end());
  return all;
}

RobotTypePtr typeNamed(const std::string& name) {
  const RobotTypePtr t = findRobotType(name);
  EXPECT_NE(t, nullptr) << name;
  return t;
}

Robot robotOf(const RobotTypePtr& type, const Trajectory& t) {
  Robot r;
  r.type = type;
  r.start = t.states.front();
  r.goal = t.states.back();
  return r;
}

/// A robot of `type` resting at (x, y) for the whole plan (a single state, zero velocities).
Trajectory parkedAt(const RobotTypePtr& type, double x, double y, double yaw = 0.0) {
  VectorXd s = VectorXd::Zero(type->stateDim);
  s[0] = x;
  s[1] = y;
  if (type->yawIndex >= 0) s[type->yawIndex] = yaw;
  Trajectory t;
  t.states.push_back(s);
  return t;
}

/// One dynamic type's test scenario: robot 0 parked at (8, 8), robot 1 driving a hand-integrated
/// plan from (2, 2) that starts and ends at rest.
struct Scenario {
  std::string type;
  VectorXd start;
  std::vector<VectorXd> actions;
};

/// Second-order unicycle: accelerate 2 s while turning left and back (w 0 -> 0.25 -> 0), cruise
/// 1 s at 0.5 m/s, brake 2 s to rest.
Scenario secondOrderDrive() {
  return {"unicycle_second_order_0", vec({2.0, 2.0, 0.3, 0.0, 0.0}),
          concat({repeat(0.25, 0.25, 10), repeat(0.25, -0.25, 10), repeat(0.0, 0.0, 10),
                  repeat(-0.25, 0.0, 20)})};
}

/// Double integrator: accelerate 1 s at (1, 0.5), cruise 1 s at (1, 0.5) m/s, brake 1 s to rest.
Scenario doubleIntegratorDrive() {
  return {"double_integrator_0", vec({2.0, 2.0, 0.0, 0.0}),
          concat({repeat(1.0, 0.5, 10), repeat(0.0, 0.0, 10), repeat(-1.0, -0.5, 10)})};
}

/// First-order unicycle: a left arc at v = 0.5, w = 0.2 for 4 s.
Scenario firstOrderDrive() {
  return {"unicycle_first_order_0_sphere", vec({2.0, 2.0, 0.3}), repeat(0.5, 0.2, 40)};
}

class DynamicTypesTest : public ValidatorTest {
 protected:
  /// The problem and plan of `scenario` (robot 1 driving, robot 0 parked), its states
  /// integrated by hand from its actions.
  static void build(const Scenario& scenario, Problem& problem, Plan& plan) {
    const RobotTypePtr type = typeNamed(scenario.type);
    ASSERT_NE(type, nullptr);
    const Trajectory parked = parkedAt(type, 8.0, 8.0);
    const Trajectory moving = handIntegrate(scenario.type, scenario.start, scenario.actions);
    problem = problemWith({robotOf(type, parked), robotOf(type, moving)});
    plan = solvedPlan({parked, moving});
  }

  /// Exactly one violation, of `kind`, about robot 1 at `time`.
  static ::testing::AssertionResult oneViolation(const ValidationReport& report, ViolationKind kind,
                                                 double time) {
    if (report.violations.size() != 1 || report.violations[0].kind != kind) {
      return ::testing::AssertionFailure() << "expected one " << toString(kind) << ", got:\n"
                                           << describe(report);
    }
    const Violation& v = report.violations[0];
    if (v.robot != 1 || std::abs(v.time - time) > 1e-9) {
      return ::testing::AssertionFailure() << "expected robot 1 at t=" << time << ", got robot " << v.robot
                                           << " at t=" << v.time << ": " << v.message;
    }
    return ::testing::AssertionSuccess();
  }
};

TEST_F(DynamicTypesTest, HandIntegratedPlansOfEveryDynamicTypePass) {
  for (const Scenario& scenario : {secondOrderDrive(), doubleIntegratorDrive(), firstOrderDrive()}) {
    Problem problem;
    Plan plan;
    build(scenario, problem, plan);
    const auto report = validatePlan(problem, plan);
    EXPECT_TRUE(report.valid()) << scenario.type << "\n" << describe(report);
    ValidationOptions strict;
    strict.requireActions = true;
    EXPECT_TRUE(validatePlan(problem, plan, strict).valid()) << scenario.type;
  }
}

TEST_F(DynamicTypesTest, SecondOrderStatesFollowTheContractExactly) {
  Problem problem;
  Plan plan;
  build(secondOrderDrive(), problem, plan);
  const auto& states = plan.result[1].states;
  ASSERT_EQ(states.size(), 51u);
  // The first step starts at rest: the position does not move, v and w grow by 0.025.
  EXPECT_DOUBLE_EQ(states[1][0], 2.0);
  EXPECT_NEAR(states[1][3], 0.025, 1e-15);
  EXPECT_NEAR(states[1][4], 0.025, 1e-15);
  // Top speed and straight heading after 2 s, at rest after 5 s.
  EXPECT_NEAR(states[20][3], 0.5, 1e-12);
  EXPECT_NEAR(states[20][4], 0.0, 1e-12);
  EXPECT_NEAR(states[50][3], 0.0, 1e-12);
}

TEST_F(DynamicTypesTest, RejectsActionsOutsideTheBoundsOfEveryType) {
  // One action over its bound, the next under by as much, so the states stay in bounds and end at
  // rest; the states are integrated from the actions, so only the bound rule can fail.
  struct Case {
    Scenario scenario;
    std::size_t step;
    Eigen::Index component;
    double overBy;
  };
  const Case cases[] = {
      {secondOrderDrive(), 5, 0, 0.05},       // a = 0.3 > 0.25
      {secondOrderDrive(), 25, 1, -0.3},      // w_dot = -0.3 < -0.25
      {doubleIntegratorDrive(), 3, 0, 0.2},   // ax = 1.2 > 1
      {doubleIntegratorDrive(), 15, 1, 1.1},  // ay = 1.1 > 1
      {firstOrderDrive(), 5, 1, 0.5},         // w = 0.7 > 0.5
  };
  for (const Case& c : cases) {
    Scenario scenario = c.scenario;
    scenario.actions[c.step][c.component] += c.overBy;
    scenario.actions[c.step + 1][c.component] -= c.overBy;
    Problem problem;
    Plan plan;
    build(scenario, problem, plan);
    const auto report = validatePlan(problem, plan);
    // The compensating action may itself be out of bounds: then two violations, both bounds.
    ASSERT_TRUE(onlyKind(report, ViolationKind::ActionOutOfBounds)) << scenario.type;
    EXPECT_EQ(report.violations[0].robot, 1);
    EXPECT_NEAR(report.violations[0].time, static_cast<double>(c.step) * kDt, 1e-12) << scenario.type;
    EXPECT_NE(report.violations[0].message.find("outside"), std::string::npos);
  }
}

TEST_F(DynamicTypesTest, RejectsStatesThatDoNotFollowFromTheActionsForEveryType) {
  struct Case {
    Scenario scenario;
    std::size_t step;
    Eigen::Index component;
    const char* mismatched;  ///< the state component that no longer matches
  };
  const Case cases[] = {
      {secondOrderDrive(), 25, 1, "w"},  // w_dot 0 -> 0.05: w off by 0.005
      {secondOrderDrive(), 25, 0, "v"},
      {doubleIntegratorDrive(), 15, 1, "vy"},
      {firstOrderDrive(), 7, 1, "yaw"},
  };
  for (const Case& c : cases) {
    Problem problem;
    Plan plan;
    build(c.scenario, problem, plan);
    plan.result[1].actions[c.step][c.component] += 0.05;  // within bounds; states unchanged
    const auto report = validatePlan(problem, plan);
    ASSERT_TRUE(oneViolation(report, ViolationKind::DynamicsMismatch, static_cast<double>(c.step) * kDt))
        << c.scenario.type;
    EXPECT_NE(report.violations[0].message.find(std::string(c.mismatched) + " ="), std::string::npos)
        << report.violations[0].message;
  }
}

TEST_F(DynamicTypesTest, RejectsAPositionThatDoesNotFollowFromTheVelocity) {
  // Second order: moving a state sideways by 2 mm breaks x += v cos(yaw) dt, y += v sin(yaw) dt.
  Problem problem;
  Plan plan;
  build(secondOrderDrive(), problem, plan);
  for (std::size_t k = 26; k < plan.result[1].states.size(); ++k) plan.result[1].states[k][1] += 0.002;
  problem.robots[1].goal = plan.result[1].states.back();
  const auto report = validatePlan(problem, plan);
  ASSERT_TRUE(oneViolation(report, ViolationKind::DynamicsMismatch, 2.5));
  EXPECT_NE(report.violations[0].message.find("y ="), std::string::npos) << report.violations[0].message;
}

TEST_F(DynamicTypesTest, KinodynamicTypesMustCarryActions) {
  for (const Scenario& scenario : {secondOrderDrive(), doubleIntegratorDrive()}) {
    Problem problem;
    Plan plan;
    build(scenario, problem, plan);
    plan.result[1].actions.clear();
    const auto report = validatePlan(problem, plan);
    ASSERT_TRUE(oneViolation(report, ViolationKind::MissingActions, 0.0)) << scenario.type;
    EXPECT_NE(report.violations[0].message.find(std::to_string(scenario.actions.size()) + " actions"),
              std::string::npos)
        << report.violations[0].message;
  }
  // The parked robot (one state, no step) needs none; a wrong non-zero count is another rule.
  Problem problem;
  Plan plan;
  build(secondOrderDrive(), problem, plan);
  plan.result[1].actions.pop_back();
  EXPECT_TRUE(oneViolation(validatePlan(problem, plan), ViolationKind::WrongActionCount, 0.0));
}

TEST_F(DynamicTypesTest, FirstOrderActionsAreRequiredOnlyWhenTheRequestSaysSo) {
  Problem problem;
  Plan plan;
  build(firstOrderDrive(), problem, plan);
  plan.result[1].actions.clear();
  EXPECT_TRUE(validatePlan(problem, plan).valid()) << "a geometric plan";
  ValidationOptions options;
  options.requireActions = true;
  const auto report = validatePlan(problem, plan, options);
  ASSERT_TRUE(oneViolation(report, ViolationKind::MissingActions, 0.0));
  EXPECT_NE(report.violations[0].message.find("requires actions"), std::string::npos);
}

TEST_F(DynamicTypesTest, RejectsVelocityStatesOutsideTheirBounds) {
  // Second order: accelerating 2.2 s reaches v = 0.55 > 0.5; first out at state 21 (v = 0.525).
  Scenario second{"unicycle_second_order_0", vec({2.0, 2.0, 0.3, 0.0, 0.0}),
                  concat({repeat(0.25, 0.0, 22), repeat(-0.25, 0.0, 22)})};
  // Double integrator: 1.1 s at ax = 1 reaches vx = 1.1 > 1; first out at state 11.
  Scenario di{"double_integrator_0", vec({2.0, 2.0, 0.0, 0.0}),
              concat({repeat(1.0, 0.0, 11), repeat(-1.0, 0.0, 11)})};
  // Second order turning: w_dot = 0.25 for 2.4 s gives w = 0.6 > 0.5; first out at state 21.
  Scenario turning{"unicycle_second_order_0", vec({2.0, 2.0, 0.3, 0.0, 0.0}),
                   concat({repeat(0.0, 0.25, 24), repeat(0.0, -0.25, 24)})};
  struct Case {
    Scenario scenario;
    std::size_t state;
    const char* component;
  };
  for (const Case& c : {Case{second, 21, "v"}, Case{di, 11, "vx"}, Case{turning, 21, "w"}}) {
    Problem problem;
    Plan plan;
    build(c.scenario, problem, plan);
    const auto report = validatePlan(problem, plan);
    // One violation for the whole run of states out of bounds.
    ASSERT_TRUE(oneViolation(report, ViolationKind::StateOutOfBounds, static_cast<double>(c.state) * kDt))
        << c.scenario.type;
    EXPECT_NE(report.violations[0].message.find(std::string(c.component) + " = "), std::string::npos)
        << report.violations[0].message;
  }
}

TEST_F(DynamicTypesTest, RejectsAPlanThatEndsWhileStillMoving) {
  // Drop the last braking steps: the robot would have to stop at once to stay at its last state.
  struct Case {
    Scenario scenario;
    std::size_t drop;
    const char* moving;
  };
  for (const Case& c :
       {Case{secondOrderDrive(), 4, "v = 0.1"}, Case{doubleIntegratorDrive(), 3, "vx = 0.3"}}) {
    Scenario scenario = c.scenario;
    scenario.actions.resize(scenario.actions.size() - c.drop);
    Problem problem;
    Plan plan;
    build(scenario, problem, plan);
    const auto report = validatePlan(problem, plan);
    ASSERT_TRUE(oneViolation(report, ViolationKind::FinalVelocityNonZero,
                             static_cast<double>(scenario.actions.size()) * kDt))
        << scenario.type;
    EXPECT_NE(report.violations[0].message.find(c.moving), std::string::npos) << report.violations[0].message;
  }
  // Within the rest tolerance (1e-3) is at rest.
  Scenario almost = secondOrderDrive();
  almost.actions.back()[0] += 0.009;  // final v = 0.0009
  Problem problem;
  Plan plan;
  build(almost, problem, plan);
  EXPECT_TRUE(validatePlan(problem, plan).valid()) << describe(validatePlan(problem, plan));
  // A first-order robot has no velocity state: it stops whenever its actions stop.
  Scenario first = firstOrderDrive();
  build(first, problem, plan);
  EXPECT_TRUE(validatePlan(problem, plan).valid());
}

TEST_F(DynamicTypesTest, FinalYawIsFreeUnlessTheRequestGivesAYawTolerance) {
  Problem problem;
  Plan plan;
  build(secondOrderDrive(), problem, plan);
  const double finalYaw = plan.result[1].states.back()[2];
  problem.robots[1].goal[2] = finalYaw + 0.3;
  EXPECT_TRUE(validatePlan(problem, plan).valid());
  ValidationOptions options;
  options.yawTolerance = 0.2;
  const auto report = validatePlan(problem, plan, options);
  ASSERT_TRUE(oneViolation(report, ViolationKind::GoalYawMissed, 5.0));
  EXPECT_NE(report.violations[0].message.find("0.3000 rad from its goal yaw"), std::string::npos)
      << report.violations[0].message;
  options.yawTolerance = 0.31;
  EXPECT_TRUE(validatePlan(problem, plan, options).valid());
  // Modulo 2 pi.
  problem.robots[1].goal[2] = finalYaw + 2.0 * kPi - 0.1;
  options.yawTolerance = 0.2;
  EXPECT_TRUE(validatePlan(problem, plan, options).valid());
}

TEST_F(DynamicTypesTest, KinodynamicStepsAreBoundByTheDynamicsNotByTheGeometricStepRule) {
  // Cruising at v = 0.5 m/s (a step of exactly v_max * dt = 0.05 m), the states from 2.6 s on are
  // moved 0.9 mm further along the heading: within the dynamics tolerance (1e-3), but the step
  // from 2.5 s is then longer than v_max * dt. For a kinodynamic-only type the dynamics decide.
  Problem problem;
  Plan plan;
  build(secondOrderDrive(), problem, plan);
  auto& states = plan.result[1].states;
  const double yaw = states[25][2];
  ASSERT_NEAR(states[25][3], 0.5, 1e-12);
  for (std::size_t k = 26; k < states.size(); ++k) {
    states[k][0] += 0.0009 * std::cos(yaw);
    states[k][1] += 0.0009 * std::sin(yaw);
  }
  problem.robots[1].goal = states.back();
  ASSERT_GT((states[26].head<2>() - states[25].head<2>()).norm(), 0.05 + 1e-4);
  const auto report = validatePlan(problem, plan);
  EXPECT_TRUE(report.valid()) << describe(report);
}

TEST_F(DynamicTypesTest, TypesWithoutAPropagatorAreUnsupported) {
  RobotType row = *typeNamed("car_first_order_0");
  row.name = "car_without_dynamics";
  row.propagate = {};
  const RobotTypePtr car = std::make_shared<const RobotType>(row);
  const Trajectory t = parkedAt(car, 5.0, 5.0);
  const auto report = validatePlan(problemWith({robotOf(car, t)}), solvedPlan({t}));
  ASSERT_TRUE(onlyKind(report, ViolationKind::UnsupportedType));
  EXPECT_NE(report.violations[0].message.find("car_without_dynamics"), std::string::npos);
}

// ---------------------------------------------------------------------------------------------
// Box footprints (unicycle_second_order_0): oriented boxes, continuous in time

const double kHalfDiagonal = 0.5 * std::hypot(0.5, 0.25);  // the box's bounding radius
const double kCornerAngle = std::atan2(0.125, 0.25);       // body angle of the corner (0.25, 0.125)

/// A second-order unicycle at (x, y) turning in place with dt = 1 s: yaw goes yaw0 -> yaw0 + 0.5
/// -> yaw0 + 0.75 while w goes 0.5 -> 0.25 -> 0 (w_dot = -0.25). Halfway through the first step
/// (t = 0.5 s, yaw0 + 0.25) its corner (0.25, 0.125) points along yaw0 + 0.25 + kCornerAngle.
Trajectory turnInPlace(double x, double y, double yaw0) {
  return handIntegrate("unicycle_second_order_0", vec({x, y, yaw0, 0.0, 0.5}), repeat(0.0, -0.25, 2), 1.0);
}

/// A second-order unicycle driving +x at 0.5 m/s along y = `y` from x = 1: 2 s accelerating, `cruise`
/// steps, 2 s braking (dt = 0.1).
Trajectory driveAlongX(double y, int cruise) {
  return handIntegrate("unicycle_second_order_0", vec({1.0, y, 0.0, 0.0, 0.0}),
                       concat({repeat(0.25, 0.0, 20), repeat(0.0, 0.0, cruise), repeat(-0.25, 0.0, 20)}));
}

/// The signed distance between two box footprints at plan time t (states linear in between, yaw
/// by the shortest difference), for dense-sampling references.
geometry::OrientedBox boxAt(const Trajectory& t, double time, double dt) {
  const double k = time / dt;
  const double last = static_cast<double>(t.states.size() - 1);
  if (k >= last) {
    const VectorXd& s = t.states.back();
    return orientedBox(s[0], s[1], s[2], 0.5, 0.25);
  }
  const auto i = static_cast<std::size_t>(std::floor(k));
  const double f = k - static_cast<double>(i);
  const VectorXd& a = t.states[i];
  const VectorXd& b = t.states[i + 1];
  const double yaw = a[2] + f * std::remainder(b[2] - a[2], 2.0 * kPi);
  return orientedBox((1 - f) * a[0] + f * b[0], (1 - f) * a[1] + f * b[1], yaw, 0.5, 0.25);
}

class BoxFootprintTest : public ValidatorTest {
 protected:
  void SetUp() override {
    ValidatorTest::SetUp();
    box_ = typeNamed("unicycle_second_order_0");
    ASSERT_NE(box_, nullptr);
    ASSERT_NEAR(box_->footprint.boundingRadius(), kHalfDiagonal, 1e-15);
  }

  /// Plan with dt; robots are box robots, with starts and goals from their trajectories.
  Plan planOf(std::vector<Trajectory> trajectories, double dt) const {
    Plan plan = solvedPlan(std::move(trajectories));
    plan.dt = dt;
    return plan;
  }

  std::vector<Robot> robotsOf(const std::vector<Trajectory>& trajectories) const {
    std::vector<Robot> robots;
    for (const Trajectory& t : trajectories) robots.push_back(robotOf(box_, t));
    return robots;
  }

  /// A parked box robot whose long side faces the direction `angle` from (cx, cy), that side at
  /// distance `d` from (cx, cy).
  Trajectory parkedFacing(double cx, double cy, double angle, double d) const {
    const Vector2d u(std::cos(angle), std::sin(angle));
    const Vector2d centre = Vector2d(cx, cy) + (d + 0.125) * u;
    return parkedAt(box_, centre.x(), centre.y(), angle + kPi / 2);
  }

  RobotTypePtr box_;
};

TEST_F(BoxFootprintTest, AcceptsBoxesWhoseBoundingDisksOverlapButBoxesDoNot) {
  // Side by side 0.3 m apart (centres): bounding disks (r = 0.28) overlap, the boxes are 0.05 m
  // apart; robot 0 drives past robot 1 parked beside its lane.
  const Trajectory mover = driveAlongX(5.0, 20);
  const Trajectory parked = parkedAt(box_, 2.5, 5.3);
  ASSERT_LT(0.3, 2.0 * kHalfDiagonal);
  const auto report = validatePlan(problemWith(robotsOf({mover, parked})), planOf({mover, parked}, kDt));
  EXPECT_TRUE(report.valid()) << describe(report);
  // Nose to tail, 0.55 m apart: the boxes' ends are 0.05 m apart, their disks overlap.
  const Trajectory a = parkedAt(box_, 5.0, 2.0);
  const Trajectory b = parkedAt(box_, 5.55, 2.0);
  EXPECT_TRUE(validatePlan(problemWith(robotsOf({a, b})), planOf({a, b}, kDt)).valid());
  // ... and overlapping at 0.45 m.
  const Trajectory c = parkedAt(box_, 5.45, 2.0);
  const auto bad = validatePlan(problemWith(robotsOf({a, c})), planOf({a, c}, kDt));
  ASSERT_TRUE(onlyKind(bad, ViolationKind::RobotCollision));
  EXPECT_NE(bad.violations[0].message.find("overlap by 0.0500 m"), std::string::npos) << describe(bad);
}

TEST_F(BoxFootprintTest, OneCentimetreClearancePassesAndAnyOverlapFails) {
  // Robot 0 drives along y = 5; robot 1 is parked with its long side 0.25 / 2 + clearance from
  // the lane's edge (y = 5.125).
  const Trajectory mover = driveAlongX(5.0, 20);
  for (double clearance : {0.01, 0.002}) {
    const Trajectory parked = parkedAt(box_, 2.5, 5.25 + clearance);
    const auto report = validatePlan(problemWith(robotsOf({mover, parked})), planOf({mover, parked}, kDt));
    EXPECT_TRUE(report.valid()) << "clearance " << clearance << "\n" << describe(report);
  }
  for (double overlap : {0.01, 1e-4}) {
    const Trajectory parked = parkedAt(box_, 2.5, 5.25 - overlap);
    const auto report = validatePlan(problemWith(robotsOf({mover, parked})), planOf({mover, parked}, kDt));
    ASSERT_TRUE(onlyKind(report, ViolationKind::RobotCollision)) << "overlap " << overlap;
    EXPECT_EQ(report.violations.size(), 1u) << describe(report);
    EXPECT_EQ(report.violations[0].robot, 0);
    EXPECT_EQ(report.violations[0].otherRobot, 1);
  }
}

TEST_F(BoxFootprintTest, RejectsBoxesThatTouchOnlyWhileRotatingMidStep) {
  // Robot 0 turns in place at (5, 5); robot 1 is parked with its long side across the direction
  // robot 0's corner points at t = 0.5 s, 1 mm inside the corner's circle. At the samples
  // (t = 0, 1, 2 s) the corner is 0.25 rad away from that direction and the boxes are clear by
  // more than 7 mm; in between the corner sweeps 1 mm into robot 1.
  const double yaw0 = 0.1;
  const double angle = yaw0 + 0.25 + kCornerAngle;
  const Trajectory turner = turnInPlace(5.0, 5.0, yaw0);
  const Trajectory parked = parkedFacing(5.0, 5.0, angle, kHalfDiagonal - 0.001);
  const auto other = boxAt(parked, 0.0, 1.0);
  for (double t : {0.0, 1.0, 2.0}) {
    ASSERT_GT(geometry::boxSignedDistance(boxAt(turner, t, 1.0), other), 0.007) << "t = " << t;
  }
  ASSERT_LT(geometry::boxSignedDistance(boxAt(turner, 0.5, 1.0), other), -0.0009);
  // The first instant of contact, from the corner's angle: cos(0.25 - 0.5 t) = 1 - 0.001 / r.
  const double firstContact = (0.25 - std::acos(1.0 - 0.001 / kHalfDiagonal)) / 0.5;

  const auto report = validatePlan(problemWith(robotsOf({turner, parked})), planOf({turner, parked}, 1.0));
  ASSERT_TRUE(onlyKind(report, ViolationKind::RobotCollision)) << describe(report);
  ASSERT_EQ(report.violations.size(), 1u) << describe(report);
  const Violation& v = report.violations[0];
  EXPECT_EQ(v.robot, 0);
  EXPECT_EQ(v.otherRobot, 1);
  // Reported at the first sub-sample that really overlaps: within one sub-step (the turn moves
  // the corner 0.14 m in the step, sub-steps move it at most 2 mm, i.e. 1/70 s) after the
  // first contact.
  EXPECT_GE(v.time, firstContact);
  EXPECT_LE(v.time, firstContact + 1.0 / 70.0 + 1e-9);
  EXPECT_NEAR(v.position.x(), 5.0, 1e-12);
  EXPECT_NE(v.message.find("overlap by"), std::string::npos) << v.message;

  // The same with the side 1 cm outside the corner's circle passes.
  const Trajectory clear = parkedFacing(5.0, 5.0, angle, kHalfDiagonal + 0.01);
  const auto ok = validatePlan(problemWith(robotsOf({turner, clear})), planOf({turner, clear}, 1.0));
  EXPECT_TRUE(ok.valid()) << describe(ok);
}

TEST_F(BoxFootprintTest, RejectsABoxGrazingAnObstacleCornerWhileRotating) {
  // Robot 0 turns in place at (5, 5); the obstacle's lower-left corner lies 2 mm inside the circle
  // of robot 0's corner, in the direction that corner points at t = 0.5 s (45 degrees). The box
  // clears the obstacle at every sample and cuts across its corner in between.
  const double angle = kPi / 4;
  const double yaw0 = angle - 0.25 - kCornerAngle;
  const Trajectory turner = turnInPlace(5.0, 5.0, yaw0);
  const Vector2d corner =
      Vector2d(5.0, 5.0) + (kHalfDiagonal - 0.002) * Vector2d(std::cos(angle), std::sin(angle));
  const Box obstacle = makeBox(corner.x() + 1.0, corner.y() + 1.0, 2.0, 2.0);
  const auto obstacleBox = geometry::OrientedBox::fromAxisAligned(obstacle);
  for (double t : {0.0, 1.0, 2.0}) {
    ASSERT_GT(geometry::boxSignedDistance(boxAt(turner, t, 1.0), obstacleBox), 0.01) << "t = " << t;
  }
  // Dense reference for the contact interval.
  std::optional<double> firstContact;
  for (int i = 0; i <= 100000 && !firstContact; ++i) {
    const double t = i * 1e-5;
    if (geometry::boxSignedDistance(boxAt(turner, t, 1.0), obstacleBox) < 0.0) firstContact = t;
  }
  ASSERT_TRUE(firstContact.has_value());
  ASSERT_GT(*firstContact, 0.4);

  const auto report = validatePlan(problemWith(robotsOf({turner}), {obstacle}), planOf({turner}, 1.0));
  ASSERT_TRUE(onlyKind(report, ViolationKind::ObstacleCollision)) << describe(report);
  ASSERT_EQ(report.violations.size(), 1u);
  EXPECT_EQ(report.violations[0].robot, 0);
  // The overlap lasts less than a sub-step here, so it may be reported at the episode's first
  // sub-sample (within the margin), never after the contact ends.
  EXPECT_GE(report.violations[0].time, *firstContact - 0.1);
  EXPECT_LE(report.violations[0].time, *firstContact + 1.0 / 70.0);

  // 1 cm outside the corner's circle: clear.
  const Vector2d far =
      Vector2d(5.0, 5.0) + (kHalfDiagonal + 0.01) * Vector2d(std::cos(angle), std::sin(angle));
  const Box clear = makeBox(far.x() + 1.0, far.y() + 1.0, 2.0, 2.0);
  const auto ok = validatePlan(problemWith(robotsOf({turner}), {clear}), planOf({turner}, 1.0));
  EXPECT_TRUE(ok.valid()) << describe(ok);
}

TEST_F(BoxFootprintTest, BoxAlongAWallOneCentimetreAwayPassesAndTouchingItFails) {
  // Driving +x along y = 5 below the obstacle [2, 4] x [5.135, 6]: 1 cm between the box's top
  // side (y = 5.125) and the wall.
  const Trajectory mover = driveAlongX(5.0, 20);
  const auto ok =
      validatePlan(problemWith(robotsOf({mover}), {makeBox(3.0, 5.5675, 2.0, 0.865)}), planOf({mover}, kDt));
  EXPECT_TRUE(ok.valid()) << describe(ok);
  // Wall at y = 5.12: 5 mm overlap, first when the box's front (x + 0.25) reaches x = 2.
  const auto bad =
      validatePlan(problemWith(robotsOf({mover}), {makeBox(3.0, 5.56, 2.0, 0.88)}), planOf({mover}, kDt));
  ASSERT_TRUE(onlyKind(bad, ViolationKind::ObstacleCollision)) << describe(bad);
  ASSERT_EQ(bad.violations.size(), 1u);
  EXPECT_NEAR(bad.violations[0].position.x() + 0.25, 2.0, 0.002);
  EXPECT_NE(bad.violations[0].message.find("touches obstacle 0"), std::string::npos) << describe(bad);
}

TEST_F(BoxFootprintTest, MixedBoxAndDiskPairs) {
  // A double integrator (disk r = 0.1) parked beside the box's lane: 1 cm clear, then 1 cm inside.
  const RobotTypePtr disk = typeNamed("double_integrator_0");
  const Trajectory mover = driveAlongX(5.0, 20);
  for (double offset : {0.01, -0.01}) {
    const Trajectory parked = parkedAt(disk, 2.5, 5.125 + 0.1 + offset);
    const std::vector<Robot> robots = {robotOf(box_, mover), robotOf(disk, parked)};
    const auto report = validatePlan(problemWith(robots), planOf({mover, parked}, kDt));
    if (offset > 0) {
      EXPECT_TRUE(report.valid()) << describe(report);
    } else {
      ASSERT_TRUE(onlyKind(report, ViolationKind::RobotCollision)) << describe(report);
      EXPECT_EQ(report.violations[0].robot, 0);
      EXPECT_EQ(report.violations[0].otherRobot, 1);
    }
  }
}

/// Random second-order plans that stay in bounds and end at rest, dt = 0.5 s so that a step
/// turns up to 0.25 rad.
Trajectory randomSecondOrder(std::mt19937& rng, const Vector2d& start, int steps, double dt) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const RobotTypePtr type = typeNamed("unicycle_second_order_0");
  Trajectory t;
  t.states.push_back(vec({start.x(), start.y(), 2.0 * kPi * unit(rng), 0.0, 0.0}));
  auto push = [&](double a, double wdot) {
    const VectorXd& s = t.states.back();
    // Keep v and w in their bounds.
    a = std::clamp(a, (type->stateLower[3] - s[3]) / dt, (type->stateUpper[3] - s[3]) / dt);
    wdot = std::clamp(wdot, (type->stateLower[4] - s[4]) / dt, (type->stateUpper[4] - s[4]) / dt);
    const VectorXd u = vec({a, wdot});
    t.states.push_back(handStep("unicycle_second_order_0", s, u, dt));
    t.actions.push_back(u);
  };
  for (int k = 0; k < steps; ++k) push(-0.25 + 0.5 * unit(rng), -0.25 + 0.5 * unit(rng));
  // Brake to rest: the last braking step lands exactly on zero.
  while (std::abs(t.states.back()[3]) > 1e-12 || std::abs(t.states.back()[4]) > 1e-12) {
    const VectorXd& s = t.states.back();
    push(std::clamp(-s[3] / dt, -0.25, 0.25), std::clamp(-s[4] / dt, -0.25, 0.25));
  }
  return t;
}

TEST_F(BoxFootprintTest, BoxPairVerdictAgreesWithDenseSampling) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double dt = 0.5;
  const int perStep = 300;
  int collisions = 0;
  int clear = 0;
  for (int trial = 0; trial < 120; ++trial) {
    const Trajectory a = randomSecondOrder(rng, Vector2d(5.0, 5.0), 6, dt);
    const Trajectory b =
        randomSecondOrder(rng, Vector2d(5.4 + 0.5 * unit(rng), 4.8 + 0.4 * unit(rng)), 2 + trial % 6, dt);
    const Plan plan = planOf({a, b}, dt);
    const auto report = validatePlan(problemWith(robotsOf({a, b})), plan);
    ASSERT_TRUE(report.valid() || onlyKind(report, ViolationKind::RobotCollision)) << describe(report);

    const double horizon = static_cast<double>(std::max(a.states.size(), b.states.size()) - 1) * dt;
    const int samples = static_cast<int>(std::lround(horizon / dt)) * perStep;
    double sampledMin = std::numeric_limits<double>::infinity();
    for (int i = 0; i <= samples; ++i) {
      const double t = horizon * i / samples;
      const auto boxA = boxAt(a, t, dt);
      const auto boxB = boxAt(b, t, dt);
      // Bounding disks farther apart than the best so far cannot lower it.
      if ((boxA.centre - boxB.centre).norm() - 2.0 * kHalfDiagonal >= sampledMin) continue;
      sampledMin = std::min(sampledMin, geometry::boxSignedDistance(boxA, boxB));
    }
    // Each box point moves at most 0.25 + 0.28 * 0.25 m per step; the sampled minimum is at most
    // that times 2 / (2 perStep) above the true one. The validator's margin is at most 1 mm.
    const double samplingError = 2.0 * (0.25 + kHalfDiagonal * 0.25) / (2.0 * perStep);
    if (sampledMin < -1e-9) {
      ++collisions;
      EXPECT_FALSE(report.valid()) << "trial " << trial << ": sampled overlap " << -sampledMin;
    } else if (sampledMin > 1e-3 + samplingError) {
      ++clear;
      EXPECT_TRUE(report.valid()) << "trial " << trial << ": sampled clearance " << sampledMin << "\n"
                                  << describe(report);
    }
  }
  EXPECT_GT(collisions, 15);
  EXPECT_GT(clear, 15);
}

TEST_F(BoxFootprintTest, BoxObstacleVerdictAgreesWithDenseSampling) {
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double dt = 0.5;
  const int perStep = 300;
  const Box obstacle = makeBox(5.9, 5.9, 1.0, 1.0);  // corner (5.4, 5.4) near the starts
  const auto obstacleBox = geometry::OrientedBox::fromAxisAligned(obstacle);
  int collisions = 0;
  int clear = 0;
  for (int trial = 0; trial < 200; ++trial) {
    // Starts 0.22-0.42 m from the corner, on the free side.
    const double bearing = kPi + 0.5 * kPi * unit(rng);
    const Vector2d start =
        Vector2d(5.4, 5.4) + (0.22 + 0.2 * unit(rng)) * Vector2d(std::cos(bearing), std::sin(bearing));
    const Trajectory a = randomSecondOrder(rng, start, 2 + trial % 5, dt);
    const auto report = validatePlan(problemWith(robotsOf({a}), {obstacle}), planOf({a}, dt));
    ASSERT_TRUE(report.valid() || onlyKind(report, ViolationKind::ObstacleCollision)) << describe(report);
    const double horizon = static_cast<double>(a.states.size() - 1) * dt;
    const int samples = static_cast<int>(std::lround(horizon / dt)) * perStep;
    double sampledMin = std::numeric_limits<double>::infinity();
    for (int i = 0; i <= samples; ++i) {
      const auto body = boxAt(a, horizon * i / samples, dt);
      if (geometry::pointBoxDistance(body.centre, obstacle) - kHalfDiagonal >= sampledMin) continue;
      sampledMin = std::min(sampledMin, geometry::boxSignedDistance(body, obstacleBox));
    }
    const double samplingError = (0.25 + kHalfDiagonal * 0.25) / (2.0 * perStep);
    if (sampledMin < -1e-9) {
      ++collisions;
      EXPECT_FALSE(report.valid()) << "trial " << trial << ": sampled overlap " << -sampledMin;
    } else if (sampledMin > 1e-3 + samplingError) {
      ++clear;
      EXPECT_TRUE(report.valid()) << "trial " << trial << ": sampled clearance " << sampledMin << "\n"
                                  << describe(report);
    }
  }
  EXPECT_GT(collisions, 15);
  EXPECT_GT(clear, 15);
}

// ---------------------------------------------------------------------------------------------
// Scale

TEST_F(ValidatorTest, ValidatesThirtyTwoRobotsWithTwoThousandSteps) {
  // 32 robots in a column 1 m apart, all driving the same diagonal: neighbours stay 1 m apart, so
  // the plan is valid, but their bounding boxes overlap and the exact checks run.
  std::vector<Robot> robots;
  std::vector<Trajectory> trajectories;
  const Vector2d travel = 60.0 * Vector2d(1.0, 1.0).normalized();
  for (int i = 0; i < 32; ++i) {
    const Vector2d start(1.0, 1.0 + i);
    trajectories.push_back(linear(start, start + travel, 2000));
    robots.push_back(robotFor(trajectories.back()));
  }
  Problem problem = problemWith(robots);
  problem.workspace.max = Vector2d(60.0, 90.0);
  // How fast this runs is a benchmark question, not a test's; here only the verdicts count.
  const auto report = validatePlan(problem, solvedPlan(trajectories));
  EXPECT_TRUE(report.valid()) << describe(report);

  // Shift one robot into its neighbour's lane for the second half: exactly that pair collides.
  Trajectory& moved = trajectories[7];
  for (std::size_t k = 1000; k < moved.states.size(); ++k) moved.states[k][1] += 0.5;
  // Keep the step limit: replace the jump by a gradual sideways drift.
  for (std::size_t k = 900; k < 1000; ++k) moved.states[k][1] += 0.5 * static_cast<double>(k - 899) / 101.0;
  problem.robots[7] = robotFor(moved);
  const auto bad = validatePlan(problem, solvedPlan(trajectories));
  ASSERT_TRUE(onlyKind(bad, ViolationKind::RobotCollision)) << describe(bad);
  EXPECT_EQ(bad.violations[0].robot, 7);
  EXPECT_EQ(bad.violations[0].otherRobot, 8);
}

TEST_F(ValidatorTest, ValidatesThirtyTwoBoxRobotsWithTwoThousandSteps) {
  // 32 second-order unicycles in a column 0.4 m apart, all driving +x the same way: the bounding
  // disks of neighbours overlap (0.4 < 0.56) for the whole plan, the boxes stay 0.15 m apart.
  const RobotTypePtr box = typeNamed("unicycle_second_order_0");
  auto drive = [&](double y, bool laneChange) {
    std::vector<VectorXd> actions =
        concat({repeat(0.25, 0.0, 20), repeat(0.0, 0.0, 1960), repeat(-0.25, 0.0, 20)});
    if (laneChange) {
      // At 100 s turn to yaw 0.04 rad and drift up 0.02 m/s for 20 s, into the next lane.
      for (std::size_t k = 0; k < 8; ++k) {
        actions[1000 + k][1] = k < 4 ? 0.25 : -0.25;
        actions[1200 + k][1] = k < 4 ? -0.25 : 0.25;
      }
    }
    return handIntegrate("unicycle_second_order_0", vec({1.0, y, 0.0, 0.0, 0.0}), actions);
  };
  std::vector<Trajectory> trajectories;
  for (int i = 0; i < 32; ++i) trajectories.push_back(drive(1.0 + 0.4 * i, false));
  auto problemFor = [&](const std::vector<Trajectory>& ts) {
    std::vector<Robot> robots;
    for (const Trajectory& t : ts) robots.push_back(robotOf(box, t));
    Problem problem = problemWith(robots);
    problem.workspace.max = Vector2d(110.0, 20.0);
    return problem;
  };
  const auto report = validatePlan(problemFor(trajectories), solvedPlan(trajectories));
  EXPECT_TRUE(report.valid()) << describe(report);

  trajectories[7] = drive(1.0 + 0.4 * 7, true);
  const auto bad = validatePlan(problemFor(trajectories), solvedPlan(trajectories));
  ASSERT_TRUE(onlyKind(bad, ViolationKind::RobotCollision)) << describe(bad);
  ASSERT_EQ(bad.violations.size(), 1u) << describe(bad);
  EXPECT_EQ(bad.violations[0].robot, 7);
  EXPECT_EQ(bad.violations[0].otherRobot, 8);
  EXPECT_GT(bad.violations[0].time, 100.0);
}

// ---------------------------------------------------------------------------------------------
// Cars and cars with a trailer: one wrong plan per rule.

/// The test's own car step (docs/FORMATS.md): yaw += v tan(steering) / wheelbase dt; a trailer
/// hitched at (x, y): trailer_yaw += v sin(yaw - trailer_yaw) / hitch dt. Old values throughout.
Trajectory carIntegrate(const RobotType& type, const VectorXd& start, const std::vector<VectorXd>& actions) {
  Trajectory t;
  t.states.push_back(start);
  for (const VectorXd& u : actions) {
    const VectorXd& s = t.states.back();
    VectorXd n = s;
    n[0] += u[0] * std::cos(s[2]) * kDt;
    n[1] += u[0] * std::sin(s[2]) * kDt;
    n[2] += u[0] * std::tan(u[1]) / type.wheelbase * kDt;
    if (type.footprint.trailer)
      n[3] += u[0] * std::sin(s[2] - s[3]) / type.footprint.trailer->hitchLength * kDt;
    t.states.push_back(n);
    t.actions.push_back(u);
  }
  return t;
}

class CarTest : public ValidatorTest {
 protected:
  void SetUp() override {
    ValidatorTest::SetUp();
    car_ = typeNamed("car_first_order_0");
    truck_ = typeNamed("car_first_order_with_1_trailers_0");
  }
  static Plan plan(const Trajectory& t) { return solvedPlan({t}); }
  RobotTypePtr car_;
  RobotTypePtr truck_;
};

TEST_F(CarTest, ACarArcAndATrailerFollowingItAreValid) {
  // Forward arc at half steering, then straight: the trailer swings in behind.
  const auto actions = concat({repeat(0.5, 0.4, 20), repeat(0.5, 0.0, 20)});
  const Trajectory car = carIntegrate(*car_, vec({2.0, 2.0, 0.0}), actions);
  EXPECT_TRUE(validatePlan(problemWith({robotOf(car_, car)}), plan(car)).valid());
  const Trajectory truck = carIntegrate(*truck_, vec({2.0, 5.0, 0.0, 0.0}), actions);
  const auto report = validatePlan(problemWith({robotOf(truck_, truck)}), plan(truck));
  EXPECT_TRUE(report.valid()) << describe(report);
  // A slow reverse within the limit (0.1 m/s) is fine too.
  const Trajectory back = carIntegrate(*car_, vec({5.0, 5.0, 0.0}), repeat(-0.1, 0.3, 10));
  EXPECT_TRUE(validatePlan(problemWith({robotOf(car_, back)}), plan(back)).valid());
}

TEST_F(CarTest, ReversingFasterThanTheLimitIsNamed) {
  const Trajectory t = carIntegrate(*car_, vec({5.0, 5.0, 0.0}), repeat(-0.3, 0.0, 5));
  const auto report = validatePlan(problemWith({robotOf(car_, t)}), plan(t));
  ASSERT_TRUE(onlyKind(report, ViolationKind::ActionOutOfBounds)) << describe(report);
  EXPECT_EQ(report.violations[0].robot, 0);
  EXPECT_NE(report.violations[0].message.find("reverses at 0.3 m/s"), std::string::npos)
      << report.violations[0].message;
  // Steering beyond pi/3.
  const Trajectory sharp = carIntegrate(*car_, vec({5.0, 5.0, 0.0}), repeat(0.5, 1.2, 2));
  const auto steer = validatePlan(problemWith({robotOf(car_, sharp)}), plan(sharp));
  ASSERT_TRUE(onlyKind(steer, ViolationKind::ActionOutOfBounds)) << describe(steer);
  EXPECT_NE(steer.violations[0].message.find("steering"), std::string::npos) << steer.violations[0].message;
}

TEST_F(CarTest, ATrailerThatJackKnifesIsNamedWithItsTime) {
  // Full steering: the car turns on a 0.14 m radius, far inside the 0.5 m hitch, and the trailer
  // angle grows past pi/4.
  const Trajectory t = carIntegrate(*truck_, vec({5.0, 5.0, 0.0, 0.0}), repeat(0.5, kPi / 3.0, 6));
  const auto report = validatePlan(problemWith({robotOf(truck_, t)}), plan(t));
  ASSERT_FALSE(report.valid());
  ASSERT_EQ(report.violations[0].kind, ViolationKind::HitchAngleExceeded) << describe(report);
  EXPECT_EQ(report.violations[0].robot, 0);
  EXPECT_GT(report.violations[0].time, 0.0);
  EXPECT_NE(report.violations[0].message.find("jack-knifes"), std::string::npos);
  // Exactly one violation for the one episode.
  int episodes = 0;
  for (const Violation& v : report.violations)
    episodes += v.kind == ViolationKind::HitchAngleExceeded ? 1 : 0;
  EXPECT_EQ(episodes, 1);
}

TEST_F(CarTest, TheTrailerTouchingAnObstacleIsACollisionEvenWhenTheCarIsClear) {
  // A wide trailer (0.6 m) behind a 0.25 m wide car driving along y = 1; the obstacle's lower side
  // at y = 1.2: 7.5 cm above the car, 10 cm inside the trailer.
  RobotTypeRow row{"wide_trailer", "car_first_order_with_1_trailers_0", {{"trailer_size", {0.3, 0.6}}}};
  const RobotTypePtr wide = makeRobotType(row, 0, {});
  const Trajectory t = carIntegrate(*wide, vec({2.0, 1.0, 0.0, 0.0}), repeat(0.5, 0.0, 40));
  const Box wall = makeBox(3.0, 1.6, 1.0, 0.8);  // x in [2.5, 3.5], y in [1.2, 2.0]
  const auto report = validatePlan(problemWith({robotOf(wide, t)}, {wall}), plan(t));
  ASSERT_TRUE(onlyKind(report, ViolationKind::ObstacleCollision)) << describe(report);
  // The trailer's front (hitch - 0.35) reaches x = 2.5 when the hitch is at 2.85: t = 1.7 s.
  EXPECT_NEAR(report.violations[0].time, 1.7, 0.01);
  // The same plan for the narrow built-in trailer is clear.
  EXPECT_TRUE(validatePlan(problemWith({robotOf(truck_, t)}, {wall}), plan(t)).valid());
}

TEST_F(CarTest, TheTrailerLeavingTheWorkspaceAndHittingARobotAreNamed) {
  // Reversing 0.1 m towards x = 0 with the trailer's centre starting 0.05 m inside.
  const Trajectory back = carIntegrate(*truck_, vec({0.55, 5.0, 0.0, 0.0}), repeat(-0.1, 0.0, 10));
  const auto out = validatePlan(problemWith({robotOf(truck_, back)}), plan(back));
  ASSERT_TRUE(onlyKind(out, ViolationKind::OutOfWorkspace)) << describe(out);
  EXPECT_NE(out.violations[0].message.find("trailer"), std::string::npos);
  // A disk robot parked where the trailer passes (0.5 m behind the hitch): a robot collision.
  const Trajectory drive = carIntegrate(*truck_, vec({2.0, 5.0, 0.0, 0.0}), repeat(0.5, 0.0, 20));
  const RobotTypePtr disk = typeNamed("double_integrator_0");
  const Trajectory parked = parkedAt(disk, 2.2, 5.0);
  const auto hit =
      validatePlan(problemWith({robotOf(truck_, drive), robotOf(disk, parked)}), solvedPlan({drive, parked}));
  ASSERT_TRUE(onlyKind(hit, ViolationKind::RobotCollision)) << describe(hit);
}

TEST_F(CarTest, ATrailerYawThatDoesNotFollowTheHitchIsADynamicsMismatch) {
  Trajectory t = carIntegrate(*truck_, vec({2.0, 5.0, 0.5, 0.0}), repeat(0.5, 0.0, 10));
  t.states[5][3] += 0.01;
  for (std::size_t k = 6; k < t.states.size(); ++k) t.states[k][3] += 0.01;
  const auto report = validatePlan(problemWith({robotOf(truck_, t)}), plan(t));
  ASSERT_FALSE(report.valid());
  EXPECT_EQ(report.violations[0].kind, ViolationKind::DynamicsMismatch) << describe(report);
  EXPECT_NE(report.violations[0].message.find("trailer_yaw"), std::string::npos)
      << report.violations[0].message;
  // Wrapping the trailer's yaw by 2 pi is not a mismatch.
  Trajectory wrapped = carIntegrate(*truck_, vec({2.0, 5.0, 0.5, 0.0}), repeat(0.5, 0.0, 10));
  for (VectorXd& s : wrapped.states) s[3] += 2.0 * kPi;
  wrapped.states[0][3] -= 2.0 * kPi;
  const auto ok = validatePlan(problemWith({robotOf(truck_, wrapped)}), plan(wrapped));
  EXPECT_TRUE(ok.valid()) << describe(ok);
}

}  // namespace
}  // namespace cipher

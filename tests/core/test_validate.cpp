#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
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

  const RobotType* type_ = nullptr;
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
  RobotType unsupported = *type_;
  unsupported.name = "not_geometric";
  unsupported.geometricSupported = false;
  RobotType boxShaped = *type_;
  boxShaped.name = "box_shaped";
  boxShaped.footprint = {FootprintShape::Box, 0.0, 0.5, 0.25};

  Problem problem;
  Plan plan;
  twoRobotPlan(problem, plan);
  problem.robots[1].type = &unsupported;
  auto report = validatePlan(problem, plan);
  ASSERT_TRUE(onlyKind(report, ViolationKind::UnsupportedType));
  EXPECT_EQ(report.violations[0].robot, 1);
  EXPECT_NE(report.violations[0].message.find("not_geometric"), std::string::npos);

  problem.robots[1].type = type_;
  problem.robots[0].type = &boxShaped;
  report = validatePlan(problem, plan);
  ASSERT_TRUE(onlyKind(report, ViolationKind::UnsupportedType));
  EXPECT_EQ(report.violations[0].robot, 0);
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
      ViolationKind::NotSolved,        ViolationKind::BadTimeStep,      ViolationKind::WrongRobotCount,
      ViolationKind::EmptyTrajectory,  ViolationKind::WrongStateSize,   ViolationKind::NonFiniteState,
      ViolationKind::UnsupportedType,  ViolationKind::StartMismatch,    ViolationKind::GoalMissed,
      ViolationKind::StepTooLong,      ViolationKind::OutOfWorkspace,   ViolationKind::ObstacleCollision,
      ViolationKind::RobotCollision,   ViolationKind::WrongActionCount, ViolationKind::ActionOutOfBounds,
      ViolationKind::DynamicsMismatch,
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

/// Brute-force reference: the smallest distance between points sampled densely on the two
/// boundaries, negative if a sampled point of either lies strictly inside the other.
double sampledBoxDistance(const geometry::OrientedBox& a, const geometry::OrientedBox& b, int perSide) {
  auto boundary = [perSide](const geometry::OrientedBox& box) {
    std::vector<Vector2d> points;
    const auto c = box.corners();
    for (std::size_t i = 0; i < 4; ++i) {
      for (int k = 0; k < perSide; ++k) {
        const double f = static_cast<double>(k) / perSide;
        points.push_back((1.0 - f) * c[i] + f * c[(i + 1) % 4]);
      }
    }
    return points;
  };
  const auto pa = boundary(a);
  const auto pb = boundary(b);
  double best = std::numeric_limits<double>::infinity();
  bool inside = false;
  for (const Vector2d& p : pa) {
    inside = inside || geometry::pointBoxSignedDistance(p, b) < -1e-12;
    for (const Vector2d& q : pb) best = std::min(best, (p - q).norm());
  }
  for (const Vector2d& q : pb) inside = inside || geometry::pointBoxSignedDistance(q, a) < -1e-12;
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
  for (int trial = 0; trial < 150; ++trial) {
    const auto a = orientedBox(0, 0, 2 * kPi * unit(rng), 0.2 + 0.6 * unit(rng), 0.1 + 0.4 * unit(rng));
    const auto b = orientedBox(-0.8 + 1.6 * unit(rng), -0.8 + 1.6 * unit(rng), 2 * kPi * unit(rng),
                               0.2 + 0.6 * unit(rng), 0.1 + 0.4 * unit(rng));
    const double exact = geometry::boxSignedDistance(a, b);
    const double bound = geometry::boxSeparationBound(a, b);
    const double sampled = sampledBoxDistance(a, b, 200);
    EXPECT_LE(bound, exact + 1e-12) << "trial " << trial;
    if (sampled > 0.0) {
      ++disjoint;
      // Boundary samples are at most 4 mm apart: the sampled distance overestimates by less than
      // that (and misses overlaps thinner than that).
      EXPECT_GE(exact, -4e-3) << "trial " << trial;
      EXPECT_NEAR(exact, sampled, 4e-3) << "trial " << trial;
    } else {
      ++overlapping;
      EXPECT_LT(exact, 0.0) << "trial " << trial;
    }
  }
  EXPECT_GT(disjoint, 25);
  EXPECT_GT(overlapping, 25);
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

}  // namespace
}  // namespace cipher

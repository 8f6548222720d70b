// Kinodynamic planning on OMPL's control planners (cipher::kino::planControl) and the two
// kinodynamic baselines built on it.
//
// Plans of the baselines go through runPlanner, whose validator checks every type (the
// second-order box and the double integrator included). Every trajectory is also checked here,
// independently of both the planner and the validator: each action re-integrated with the type's
// propagator, bounds, rest at the goal, boxes, and every pair of robots, continuously.

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <map>

#include "cipher/baselines/kino_baselines.hpp"
#include "cipher/geometry/geometry.hpp"
#include "cipher/kinodynamic/control_planner.hpp"
#include "cipher/kinodynamic/steering.hpp"
#include "cipher/planning/registry.hpp"
#include "cipher/planning/run.hpp"
#include "cipher/validate/validate.hpp"
#include "test_helpers.hpp"

namespace cipher {
namespace {

const std::vector<std::string> kTypes = {"unicycle_first_order_0_sphere", "unicycle_second_order_0",
                                         "double_integrator_0"};
constexpr double kDt = 0.1;

Robot makeRobot(const std::string& type, const Eigen::Vector2d& start, const Eigen::Vector2d& goal) {
  Robot r;
  r.type = findRobotType(type);
  r.start = Eigen::VectorXd::Zero(r.type->stateDim);
  r.goal = Eigen::VectorXd::Zero(r.type->stateDim);
  r.start.head<2>() = start;
  r.goal.head<2>() = goal;
  return r;
}

/// 12 x 8 m, one 2 x 3 m box in the middle, between the robot's start and goal.
Problem oneBoxProblem(const std::string& type) {
  Problem p = test::openProblem(12.0);
  p.workspace.max = Eigen::Vector2d(12.0, 8.0);
  p.workspace.obstacles = {{Eigen::Vector2d(6.0, 4.0), Eigen::Vector2d(2.0, 3.0)}};
  p.robots = {makeRobot(type, {2.0, 4.0}, {10.0, 4.0})};
  return p;
}

double angleGap(double a, double b) {
  return std::abs(std::remainder(a - b, 2.0 * M_PI));
}

/// FORMATS.md's kinodynamic rules, checked here without the planner's code: starts at the
/// start, actions within bounds, each action integrates to the next state within 1e-3, states
/// within the type's bounds.
void expectDynamicallyConsistent(const Robot& r, const Trajectory& t) {
  const RobotType& type = *r.type;
  ASSERT_FALSE(t.states.empty());
  ASSERT_EQ(t.actions.size() + 1, t.states.size());
  EXPECT_LT((t.states.front() - r.start).cwiseAbs().maxCoeff(), 1e-9);
  for (std::size_t k = 0; k < t.actions.size(); ++k) {
    ASSERT_EQ(t.actions[k].size(), static_cast<Eigen::Index>(type.actionLower.size()));
    for (Eigen::Index c = 0; c < t.actions[k].size(); ++c) {
      EXPECT_GE(t.actions[k][c], type.actionLower[static_cast<std::size_t>(c)] - 1e-9) << "action " << k;
      EXPECT_LE(t.actions[k][c], type.actionUpper[static_cast<std::size_t>(c)] + 1e-9) << "action " << k;
    }
    const Eigen::VectorXd predicted = type.propagate(t.states[k], t.actions[k], kDt);
    for (Eigen::Index c = 0; c < predicted.size(); ++c) {
      const double gap = c == type.yawIndex ? angleGap(predicted[c], t.states[k + 1][c])
                                            : std::abs(predicted[c] - t.states[k + 1][c]);
      ASSERT_LE(gap, 1e-3) << type.name << " step " << k << " component " << c;
    }
  }
  for (std::size_t k = 0; k < t.states.size(); ++k) {
    for (Eigen::Index c = 0; c < t.states[k].size(); ++c) {
      EXPECT_GE(t.states[k][c], type.stateLower[static_cast<std::size_t>(c)] - 1e-9) << "state " << k;
      EXPECT_LE(t.states[k][c], type.stateUpper[static_cast<std::size_t>(c)] + 1e-9) << "state " << k;
    }
  }
}

void expectEndsAtRest(const Robot& r, const Trajectory& t, double tolerance = 0.1) {
  ASSERT_FALSE(t.states.empty());
  const Eigen::VectorXd& last = t.states.back();
  EXPECT_LE((last.head<2>() - r.goalPosition()).norm(), tolerance) << r.type->name;
  for (int v : r.type->velocityIndices) EXPECT_EQ(last[v], 0.0) << r.type->name << " velocity " << v;
}

/// Inside the workspace and clear of every box (the robot's bounding disk), between samples too.
void expectClearOfBoxes(const Workspace& ws, const Robot& r, const Trajectory& t) {
  for (std::size_t k = 0; k + 1 < t.states.size(); ++k) {
    const Eigen::Vector2d a = t.states[k].head<2>();
    const Eigen::Vector2d b = t.states[k + 1].head<2>();
    ASSERT_TRUE(ws.contains(b)) << "state " << k + 1;
    for (const Box& box : ws.obstacles) {
      ASSERT_GE(geometry::segmentBoxDistance(a, b, box), r.radius()) << r.type->name << " step " << k;
    }
  }
}

/// Smallest gap between two bounding disks over all time (each resting at its last state after
/// it), continuous between samples; negative if they ever overlap.
double smallestGap(const Trajectory& a, double ra, const Trajectory& b, double rb) {
  const auto at = [](const Trajectory& t, std::size_t k) -> Eigen::Vector2d {
    return t.states[std::min(k, t.states.size() - 1)].head<2>();
  };
  const std::size_t length = std::max(a.states.size(), b.states.size());
  double gap = (at(a, 0) - at(b, 0)).norm() - ra - rb;
  for (std::size_t k = 0; k + 1 < length; ++k) {
    gap = std::min(
        gap, geometry::closestApproach(at(a, k), at(a, k + 1), at(b, k), at(b, k + 1)).distance - ra - rb);
  }
  return gap;
}

void expectValidKinoPlan(const Problem& problem, const std::vector<Trajectory>& trajectories) {
  ASSERT_EQ(trajectories.size(), problem.robots.size());
  for (std::size_t i = 0; i < trajectories.size(); ++i) {
    SCOPED_TRACE("robot " + std::to_string(i));
    expectDynamicallyConsistent(problem.robots[i], trajectories[i]);
    expectEndsAtRest(problem.robots[i], trajectories[i]);
    expectClearOfBoxes(problem.workspace, problem.robots[i], trajectories[i]);
    for (std::size_t j = i + 1; j < trajectories.size(); ++j) {
      EXPECT_GE(smallestGap(trajectories[i], problem.robots[i].radius(), trajectories[j],
                            problem.robots[j].radius()),
                0.0)
          << "robots " << i << " and " << j;
    }
  }
}

kino::ControlPlanningResult planOne(const Problem& p, const std::vector<MovingDisk>& others = {},
                                    kino::ControlPlanningOptions options = {}, double seconds = 30.0) {
  return kino::planControl(p.workspace, p.robots.front(), others, options, StopCondition::after(seconds));
}

TEST(KinoControlPlanner, EveryTypeGetsAroundOneBoxAndStopsAtItsGoal) {
  for (const std::string& type : kTypes) {
    SCOPED_TRACE(type);
    const Problem p = oneBoxProblem(type);
    const auto result = planOne(p);
    ASSERT_TRUE(result.solved) << result.message;
    ASSERT_EQ(result.trajectories.size(), 1u);
    expectValidKinoPlan(p, result.trajectories);
  }
}

TEST(KinoControlPlanner, RrtAndKpieceAreSelectable) {
  for (const auto kind : {kino::ControlPlannerKind::Rrt, kino::ControlPlannerKind::Kpiece1}) {
    SCOPED_TRACE(kino::toString(kind));
    for (const std::string& type : kTypes) {
      SCOPED_TRACE(type);
      const Problem p = oneBoxProblem(type);
      kino::ControlPlanningOptions options;
      options.planner = kind;
      const auto result = planOne(p, {}, options);
      ASSERT_TRUE(result.solved) << result.message;
      expectValidKinoPlan(p, result.trajectories);
    }
  }
}

TEST(KinoControlPlanner, PlannerNamesRoundTrip) {
  for (const std::string& name : kino::controlPlannerNames()) {
    const auto kind = kino::parseControlPlanner(name);
    ASSERT_TRUE(kind.has_value()) << name;
    EXPECT_EQ(kino::toString(*kind), name);
  }
  EXPECT_FALSE(kino::parseControlPlanner("prm").has_value());
}

// A robot crossing the straight line from start to goal back and forth for the whole time, and
// one that drives onto that line and rests there for ever: the trajectory must keep clear of both
// at every instant.
TEST(KinoControlPlanner, AvoidsMovingObstaclesAndTheirRest) {
  Trajectory crossing;
  for (int lap = 0; lap < 4; ++lap) {
    for (int k = 0; k <= 120; ++k) {
      const double y = lap % 2 == 0 ? 7.0 - 0.05 * k : 1.0 + 0.05 * k;
      crossing.states.push_back(Eigen::Vector3d(5.0, y, 0.0));
    }
  }
  Trajectory resting;
  for (int k = 0; k <= 60; ++k) resting.states.push_back(Eigen::Vector3d(8.5, 7.0 - 0.05 * k, 0.0));
  const std::vector<MovingDisk> others = {{&crossing, 0.4, nullptr}, {&resting, 0.4, nullptr}};
  for (const std::string& type : kTypes) {
    SCOPED_TRACE(type);
    Problem p = test::openProblem(12.0);
    p.workspace.max = Eigen::Vector2d(12.0, 8.0);
    p.robots = {makeRobot(type, {1.0, 4.0}, {11.0, 4.0})};
    const auto result = planOne(p, others);
    ASSERT_TRUE(result.solved) << result.message;
    expectValidKinoPlan(p, result.trajectories);
    const Trajectory& t = result.trajectories.front();
    EXPECT_GE(smallestGap(t, p.robots[0].radius(), crossing, 0.4), 0.0);
    EXPECT_GE(smallestGap(t, p.robots[0].radius(), resting, 0.4), 0.0);
  }
}

TEST(KinoControlPlanner, PositionSamplerBiasesTheSamples) {
  // All samples from a band above the box (region bias with biasShare 1): the tree is drawn over
  // the box, and the plan is still valid and reproducible.
  const Problem p = oneBoxProblem("unicycle_first_order_0_sphere");
  int calls = 0;
  kino::ControlPlanningOptions options;
  options.biasShare = 1.0;
  options.positionSampler = [&calls](const std::function<double()>& uniform01) {
    ++calls;
    return Eigen::Vector2d(1.0 + 10.0 * uniform01(), 6.0 + 1.5 * uniform01());
  };
  const auto a = planOne(p, {}, options);
  ASSERT_TRUE(a.solved) << a.message;
  EXPECT_GT(calls, 0);
  expectValidKinoPlan(p, a.trajectories);
  double highest = 0.0;
  for (const Eigen::VectorXd& s : a.trajectories.front().states) highest = std::max(highest, s[1]);
  EXPECT_GT(highest, 5.5) << "the trajectory should pass above the box, where the samples are";
  const auto b = planOne(p, {}, options);
  ASSERT_TRUE(b.solved);
  EXPECT_EQ(a.trajectories.front().states, b.trajectories.front().states);
}

TEST(KinoControlPlanner, SameSeedGivesTheSameTrajectory) {
  for (const std::string& type : kTypes) {
    SCOPED_TRACE(type);
    const Problem p = oneBoxProblem(type);
    kino::ControlPlanningOptions options;
    options.seed = 7;
    const auto a = planOne(p, {}, options);
    const auto b = planOne(p, {}, options);
    ASSERT_TRUE(a.solved && b.solved);
    const Trajectory& ta = a.trajectories.front();
    const Trajectory& tb = b.trajectories.front();
    ASSERT_EQ(ta.states.size(), tb.states.size());
    for (std::size_t k = 0; k < ta.states.size(); ++k) ASSERT_EQ(ta.states[k], tb.states[k]) << "state " << k;
    for (std::size_t k = 0; k < ta.actions.size(); ++k)
      ASSERT_EQ(ta.actions[k], tb.actions[k]) << "action " << k;
  }
}

TEST(KinoControlPlanner, ReturnsPromptlyWhenStopped) {
  Problem p = test::sealedGoalWorkspace(0.24);
  p.robots = {makeRobot("unicycle_second_order_0", {3.0, 10.0}, {15.0, 10.0})};
  const auto started = std::chrono::steady_clock::now();
  const auto result = planOne(p, {}, {}, 0.2);
  const double seconds = secondsSince(started);
  EXPECT_FALSE(result.solved);
  EXPECT_TRUE(result.stopped);
  EXPECT_LT(seconds, 0.35);
}

TEST(KinoControlPlanner, JointPlanningKeepsEveryPairApart) {
  // Two robots swapping sides: their straight lines cross in the middle.
  Problem p = test::openProblem(8.0);
  p.robots = {makeRobot("double_integrator_0", {1.0, 4.0}, {7.0, 4.0}),
              makeRobot("double_integrator_0", {7.0, 4.0}, {1.0, 4.0})};
  const auto result = kino::planControlJoint(p.workspace, p.robots, {}, {}, StopCondition::after(30.0));
  ASSERT_TRUE(result.solved) << result.message;
  expectValidKinoPlan(p, result.trajectories);
}

// A start within connect_radius of the goal, in the open: the plan is the closing manoeuvre alone
// (brake, then the type's primitives to the goal), here from a moving start for the types with
// velocity states, with and without a goal yaw.
TEST(KinoControlPlanner, TheClosingManoeuvreEndsAtRestWithinTheTolerancesForEveryType) {
  for (const std::string& type : kTypes) {
    for (const bool withYaw : {false, true}) {
      SCOPED_TRACE(type + (withYaw ? " with goal yaw" : ""));
      Problem p = test::openProblem(12.0);
      p.workspace.max = Eigen::Vector2d(12.0, 8.0);
      p.robots = {makeRobot(type, {3.0, 4.0}, {6.0, 5.0})};
      Robot& r = p.robots.front();
      if (type == "unicycle_first_order_0_sphere") r.start[2] = 2.5;
      if (type == "unicycle_second_order_0") r.start.tail<3>() = Eigen::Vector3d(0.5, 0.4, -0.3);
      if (type == "double_integrator_0") r.start.tail<2>() = Eigen::Vector2d(0.8, -0.6);
      if (r.type->yawIndex >= 0) r.goal[r.type->yawIndex] = -2.0;
      kino::ControlPlanningOptions options;
      if (withYaw) options.yawTolerance = 1e-6;
      const auto result = planOne(p, {}, options);
      ASSERT_TRUE(result.solved) << result.message;
      EXPECT_EQ(result.propagations, 0u) << "no search: the manoeuvre from the start";
      expectValidKinoPlan(p, result.trajectories);
      const Trajectory& t = result.trajectories.front();
      if (withYaw && r.type->yawIndex >= 0) {
        EXPECT_LE(angleGap(t.states.back()[r.type->yawIndex], -2.0), 1e-6);
      }
      Plan plan;
      plan.status = PlanStatus::Solved;
      plan.dt = kDt;
      plan.result = result.trajectories;
      ValidationOptions validation;
      if (withYaw) validation.yawTolerance = 1e-6;
      const ValidationReport report = validatePlan(p, plan, validation);
      EXPECT_TRUE(report.valid()) << (report.valid() ? "" : report.violations.front().message);
    }
  }
}

// What is already within the tolerances is not steered again: no drive when the rest position is
// within the goal tolerance, no final turn when the heading is within the yaw tolerance.
TEST(KinoControlPlanner, TheClosingManoeuvreSkipsWhatIsAlreadyWithinTheTolerance) {
  for (const char* type : {"unicycle_first_order_0_sphere", "unicycle_second_order_0"}) {
    SCOPED_TRACE(type);
    Problem p = test::openProblem(12.0);
    p.robots = {makeRobot(type, {3.0, 4.0}, {3.05, 4.0})};
    p.robots.front().start[2] = 0.3;
    p.robots.front().goal[2] = 0.305;
    kino::ControlPlanningOptions options;
    options.yawTolerance = 0.01;
    const auto still = planOne(p, {}, options);
    ASSERT_TRUE(still.solved) << still.message;
    EXPECT_EQ(still.trajectories.front().states.size(), 1u) << "already there: nothing to do";

    p.robots.front().goal[2] = 1.3;
    const auto turned = planOne(p, {}, options);
    ASSERT_TRUE(turned.solved) << turned.message;
    expectValidKinoPlan(p, turned.trajectories);
    const Trajectory& t = turned.trajectories.front();
    EXPECT_GT(t.states.size(), 1u);
    for (const Eigen::VectorXd& s : t.states) {
      EXPECT_LT((s.head<2>() - p.robots.front().startPosition()).norm(), 1e-9) << "turns in place only";
    }
    EXPECT_LE(angleGap(t.states.back()[2], 1.3), 0.01);
  }
}

// The planner goes by the row's dynamics family and bounds, never by the type's name: a new row
// of a known family (here a slower, renamed second-order unicycle and double integrator) plans.
// A car with a trailer has no primitives; it reaches its goal by pure pursuit from a tree state
// within the connection radius, its curvature capped so that the hitch angle stays in bounds.
TEST(KinoControlPlanner, ATrailerPursuesItsGoalWithoutJackKnifing) {
  Problem p = test::openProblem(12.0);
  // Goal 4 m ahead and 2 m to the left, and one behind it (a loop first).
  for (const Eigen::Vector2d& goal : {Eigen::Vector2d(7.0, 8.0), Eigen::Vector2d(3.0, 6.0)}) {
    SCOPED_TRACE(goal.transpose());
    p.robots = {makeRobot("car_first_order_with_1_trailers_0", {3.0, 6.0}, goal)};
    p.robots[0].start[0] = 5.0;
    const auto result = planOne(p);
    ASSERT_TRUE(result.solved) << result.message;
    EXPECT_LT(result.propagations, 5000u);  // the manoeuvre, not a search of the map
    Plan plan;
    plan.status = PlanStatus::Solved;
    plan.dt = kDt;
    plan.result = result.trajectories;
    const ValidationReport report = validatePlan(p, plan);
    EXPECT_TRUE(report.valid()) << (report.valid() ? "" : report.violations.front().message);
  }
}

TEST(KinoControlPlanner, ANewTableRowOfAKnownFamilyNeedsNoPlannerChange) {
  for (const char* base : {"unicycle_second_order_0", "double_integrator_0"}) {
    SCOPED_TRACE(base);
    RobotType row = *findRobotType(base);
    row.name = std::string("slow_") + base;
    for (double& b : row.actionLower) b *= 0.5;
    for (double& b : row.actionUpper) b *= 0.5;
    EXPECT_TRUE(kino::canPlan(row));
    Problem p = oneBoxProblem(base);
    p.robots.front().type = std::make_shared<const RobotType>(row);
    const auto result = planOne(p);
    ASSERT_TRUE(result.solved) << result.message;
    expectValidKinoPlan(p, result.trajectories);
  }
}

TEST(KinoControlPlanner, OnlyTypesWithASteeringManoeuvre) {
  for (const std::string& type : kTypes) EXPECT_TRUE(kino::canPlan(*findRobotType(type))) << type;
  EXPECT_TRUE(kino::canPlan(*findRobotType("car_first_order_0")));
  EXPECT_TRUE(kino::canPlan(*findRobotType("single_integrator_0")));
  // A trailer cannot shuffle on the spot (it would jack-knife): no primitives, but as a
  // first-order type it stops anywhere, so a tree state near the goal is a final state.
  EXPECT_FALSE(kino::hasPrimitives(*findRobotType("car_first_order_with_1_trailers_0")));
  EXPECT_TRUE(kino::canPlan(*findRobotType("car_first_order_with_1_trailers_0")));
  // A type with velocity states and no primitives could never stop at its goal.
  RobotType noPrimitives = *findRobotType("unicycle_second_order_0");
  noPrimitives.dynamics = Dynamics::None;
  EXPECT_FALSE(kino::canPlan(noPrimitives));
}

// --- the baselines --------------------------------------------------------------------------

/// 14 x 14 m with one box; three robots whose straight lines cross.
Problem smallFleet(const std::string& type, int robots) {
  Problem p = test::openProblem(14.0);
  p.workspace.obstacles = {{Eigen::Vector2d(7.0, 7.0), Eigen::Vector2d(2.0, 2.0)}};
  p.robots = {makeRobot(type, {2.0, 2.0}, {12.0, 12.0}), makeRobot(type, {12.0, 2.0}, {2.0, 12.0}),
              makeRobot(type, {7.0, 12.5}, {7.0, 1.5})};
  p.robots.resize(static_cast<std::size_t>(robots));
  return p;
}

Plan runKino(const Problem& problem, const std::string& planner, double seconds, std::uint64_t seed = 1,
             const std::map<std::string, std::string>& options = {}) {
  PlanRequest request;
  request.planner = planner;
  request.timeLimitS = seconds;
  request.seed = seed;
  request.options = options;
  return runPlanner(problem, request);
}

class KinoBaselines : public ::testing::TestWithParam<std::string> {};

/// Three robots for the prioritized planner; two for the composite one, whose search space grows
/// with every robot (three take it 0.1-3 s here, ten times that under the sanitizers).
int fleetSize(const std::string& planner) {
  return planner == "kino-coupled-rrt" ? 2 : 3;
}

TEST_P(KinoBaselines, SolveAFirstOrderFleetWithAValidatedPlan) {
  const Problem problem = smallFleet("unicycle_first_order_0_sphere", fleetSize(GetParam()));
  const Plan plan = runKino(problem, GetParam(), 60.0);
  ASSERT_EQ(plan.status, PlanStatus::Solved) << plan.reason;
  EXPECT_TRUE(validatePlan(problem, plan).valid());
  expectValidKinoPlan(problem, plan.result);
}

TEST_P(KinoBaselines, SolveWithEveryControlPlanner) {
  const Problem problem = smallFleet("unicycle_first_order_0_sphere", 2);
  for (const std::string& name : kino::controlPlannerNames()) {
    SCOPED_TRACE(name);
    const Plan plan = runKino(problem, GetParam(), 60.0, 1, {{"planner", name}});
    ASSERT_EQ(plan.status, PlanStatus::Solved) << plan.reason;
    expectValidKinoPlan(problem, plan.result);
  }
}

TEST_P(KinoBaselines, SolveSecondOrderAndDoubleIntegratorFleetsWithValidatedPlans) {
  for (const char* type : {"unicycle_second_order_0", "double_integrator_0"}) {
    SCOPED_TRACE(type);
    const Problem problem = smallFleet(type, fleetSize(GetParam()));
    const Plan plan = runKino(problem, GetParam(), 60.0);
    ASSERT_EQ(plan.status, PlanStatus::Solved) << plan.reason;
    expectValidKinoPlan(problem, plan.result);
  }
}

TEST_P(KinoBaselines, EndFacingTheGoalHeadingWhenTheRequestHasAYawTolerance) {
  for (const char* type : {"unicycle_first_order_0_sphere", "unicycle_second_order_0"}) {
    SCOPED_TRACE(type);
    Problem problem = smallFleet(type, fleetSize(GetParam()));
    for (std::size_t i = 0; i < problem.robots.size(); ++i) problem.robots[i].goal[2] = -1.0 + 1.1 * i;
    PlanRequest request;
    request.planner = GetParam();
    request.timeLimitS = 60.0;
    request.yawTolerance = 0.01;  // runPlanner sets goal_yaw; the validator checks the final yaw
    const Plan plan = runPlanner(problem, request);
    ASSERT_EQ(plan.status, PlanStatus::Solved) << plan.reason;
    expectValidKinoPlan(problem, plan.result);
    for (std::size_t i = 0; i < plan.result.size(); ++i) {
      EXPECT_LT(angleGap(plan.result[i].states.back()[2], problem.robots[i].goal[2]), 1e-6) << "robot " << i;
    }
  }
}

TEST_P(KinoBaselines, HonourAShortDeadline) {
  Problem problem = test::sealedGoalWorkspace();
  problem.robots = {makeRobot("unicycle_first_order_0_sphere", {3.0, 10.0}, {15.0, 10.0}),
                    makeRobot("unicycle_first_order_0_sphere", {3.0, 4.0}, {6.0, 16.0})};
  const auto started = std::chrono::steady_clock::now();
  const Plan plan = runKino(problem, GetParam(), 0.2);
  EXPECT_LT(secondsSince(started), 0.35);
  EXPECT_EQ(plan.status, PlanStatus::Timeout) << plan.reason;
}

TEST_P(KinoBaselines, SameSeedGivesTheSamePlan) {
  const Problem problem = smallFleet("unicycle_first_order_0_sphere", 2);
  const Plan a = runKino(problem, GetParam(), 60.0, 5);
  const Plan b = runKino(problem, GetParam(), 60.0, 5);
  ASSERT_EQ(a.status, PlanStatus::Solved) << a.reason;
  ASSERT_EQ(b.status, PlanStatus::Solved) << b.reason;
  for (std::size_t i = 0; i < a.result.size(); ++i) {
    ASSERT_EQ(a.result[i].states.size(), b.result[i].states.size());
    for (std::size_t k = 0; k < a.result[i].states.size(); ++k)
      ASSERT_EQ(a.result[i].states[k], b.result[i].states[k]);
  }
}

TEST_P(KinoBaselines, DeclareParametersAndTypes) {
  auto planner = PlannerRegistry::builtin().create(GetParam());
  EXPECT_TRUE(planner->kinodynamic());
  for (const std::string& type : kTypes) EXPECT_TRUE(planner->supports(*findRobotType(type))) << type;
  EXPECT_TRUE(planner->supports(*findRobotType("car_first_order_0")));
  EXPECT_TRUE(planner->supports(*findRobotType("car_first_order_with_1_trailers_0")));
  planner->params().set("planner", "rrt");
  planner->params().set("max_steps", "30");
  planner->params().set("goal_bias", "0.2");
  planner->params().set("clearance", "0.05");
  planner->params().set("goal_yaw", "true");
  EXPECT_THROW(planner->params().set("planner", "prm"), InputError);
  EXPECT_THROW(planner->params().set("goal_bias", "2"), InputError);
}

INSTANTIATE_TEST_SUITE_P(Both, KinoBaselines, ::testing::Values("kino-decoupled-rrt", "kino-coupled-rrt"),
                         [](const ::testing::TestParamInfo<std::string>& param) {
                           return param.param == "kino-decoupled-rrt" ? std::string("Decoupled")
                                                                      : std::string("Coupled");
                         });

TEST(KinoBaselines, DecoupledRestartsReportProgress) {
  class Counter : public ProgressObserver {
   public:
    void onEvent(const ProgressEvent& e) override {
      if (const auto* r = std::get_if<events::RobotPlanned>(&e); r != nullptr && r->success) ++planned;
    }
    int planned = 0;
  } counter;
  const Problem problem = smallFleet("unicycle_first_order_0_sphere", 3);
  PlanRequest request;
  request.planner = "kino-decoupled-rrt";
  request.timeLimitS = 60.0;
  const Plan plan = runPlanner(problem, request, &counter);
  ASSERT_EQ(plan.status, PlanStatus::Solved) << plan.reason;
  EXPECT_GE(counter.planned, 3);
}

}  // namespace
}  // namespace cipher

// RMF export (core/io/rmf_export): the exported cubic Hermite curves, sampled finely, are plans
// the validator accepts (no collisions, start and goal reached), with strictly increasing times and
// every dependency's checkpoints on the routes.

#include "cipher/io/rmf_export.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "cipher/execution/dependencies.hpp"
#include "cipher/planning/run.hpp"
#include "cipher/validate/validate.hpp"
#include "core/test_helpers.hpp"

namespace cipher {
namespace {

Plan solved(const Problem& problem, const std::string& planner, const char* clearance = nullptr) {
  PlanRequest request;
  request.planner = planner;
  request.timeLimitS = 30.0;
  if (clearance != nullptr) request.options["clearance"] = clearance;
  Plan plan = runPlanner(problem, request);
  EXPECT_EQ(plan.status, PlanStatus::Solved) << plan.reason;
  return plan;
}

// The footprints, start and goal of `problem` with no dynamics and no speed or velocity-state
// bounds: what the curves are checked against (an RMF curve slows to rest at corners and
// overshoots the plan's speed there, see docs/RMF.md; the footprints are what matter).
Problem footprintsOnly(const Problem& problem) {
  Problem out = geometryOnly(problem);
  for (Robot& r : out.robots) {
    auto type = std::make_shared<RobotType>(*r.type);
    const double inf = std::numeric_limits<double>::infinity();
    for (int c : type->velocityIndices) {
      type->stateLower[static_cast<std::size_t>(c)] = -inf;
      type->stateUpper[static_cast<std::size_t>(c)] = inf;
    }
    r.type = type;
  }
  return out;
}

// Times strictly increasing; every state's waypoint at the state's time and pose; every
// dependency's two states checkpoints of their routes, and its RMF form on them.
void expectWellFormed(const Plan& plan, const ExecutionDependencies& deps, const RmfExport& e) {
  ASSERT_EQ(e.participants.size(), plan.result.size());
  for (std::size_t i = 0; i < e.participants.size(); ++i) {
    const RmfRoute& r = e.participants[i].itinerary.at(0);
    for (std::size_t k = 1; k < r.waypoints.size(); ++k)
      ASSERT_LT(r.waypoints[k - 1].time, r.waypoints[k].time) << "robot " << i << " waypoint " << k;
    const auto& index = e.participants[i].stateWaypoint;
    ASSERT_EQ(index.size(), plan.result[i].states.size());
    for (std::size_t k = 0; k < index.size(); ++k) {
      if (index[k] == kNotAWaypoint) continue;  // inside a straight run
      const RmfWaypoint& w = r.waypoints.at(index[k]);
      EXPECT_EQ(w.time, e.startNs + std::llround(static_cast<double>(k) * plan.dt * 1e9));
      EXPECT_LT((w.position.head<2>() - plan.result[i].states[k].head<2>()).norm(), 1e-9);
    }
  }
  for (const Dependency& d : deps.dependencies) {
    const RmfParticipant& p = e.participants[static_cast<std::size_t>(d.robot)];
    const RmfParticipant& q = e.participants[static_cast<std::size_t>(d.after)];
    const auto& mine = p.itinerary[0].checkpoints;
    const auto& theirs = q.itinerary[0].checkpoints;
    ASSERT_TRUE(std::count(mine.begin(), mine.end(), p.stateWaypoint[d.step]) == 1);
    ASSERT_TRUE(std::count(theirs.begin(), theirs.end(), q.stateWaypoint[d.reached]) == 1);
    // Written, or implied by an earlier checkpoint of the same robot waiting for the same one.
    const auto& list = p.itinerary[0].dependencies;
    EXPECT_TRUE(std::any_of(list.begin(), list.end(), [&](const RmfDependency& r) {
      return r.onParticipant == q.id && r.onCheckpoint == q.stateWaypoint[d.reached] &&
             r.dependentCheckpoint <= p.stateWaypoint[d.step];
    }));
  }
}

// Inside the corner ramps (segments shorter than half a step, at most dt / 10, often far less):
// no two robots whose bounding circles are apart in the plan at that instant touch on the curves.
void expectRampsClear(const Problem& problem, const Plan& plan, const RmfExport& e) {
  std::vector<double> times;
  for (const RmfParticipant& p : e.participants) {
    const std::vector<RmfWaypoint>& w = p.itinerary[0].waypoints;
    for (std::size_t k = 1; k < w.size(); ++k) {
      const double from = static_cast<double>(w[k - 1].time - e.startNs) * 1e-9;
      const double span = static_cast<double>(w[k].time - w[k - 1].time) * 1e-9;
      if (span >= 0.5 * plan.dt) continue;
      for (int m = 1; m < 8; ++m) times.push_back(from + span * m / 8.0);
    }
  }
  const std::size_t n = e.participants.size();
  for (double t : times) {
    for (std::size_t i = 0; i < n; ++i) {
      const Eigen::Vector2d ci = sampleRoute(e.participants[i].itinerary[0], t).position.head<2>();
      for (std::size_t j = i + 1; j < n; ++j) {
        const double reach = problem.robots[i].radius() + problem.robots[j].radius();
        const double planned =
            (plan.result[i].positionAt(t, plan.dt) - plan.result[j].positionAt(t, plan.dt)).norm() - reach;
        if (planned < 0.0) continue;  // boxes whose bounding circles overlap: the validator checks them
        const Eigen::Vector2d cj = sampleRoute(e.participants[j].itinerary[0], t).position.head<2>();
        ASSERT_GE((ci - cj).norm() - reach, -1e-9) << "robots " << i << ", " << j << " at " << t << " s";
      }
    }
  }
}

// The curves sampled every `step` (default dt / 40: 4 samples inside a full corner ramp) pass the
// validator, and the ramps keep robots apart.
void expectCurvesValid(const Problem& problem, const Plan& plan, const RmfExport& e, double step = 0.0) {
  const Plan sampled = sampledPlan(problem, plan, e, step > 0.0 ? step : plan.dt / 40.0);
  const ValidationReport report = validatePlan(footprintsOnly(problem), sampled);
  ASSERT_TRUE(report.valid()) << report.violations.size()
                              << " violations, first: " << report.violations.front().message;
  expectRampsClear(problem, plan, e);
}

struct Family {
  const char* instance;
  const char* planner;
  const char* clearance;  ///< the planner's clearance option, nullptr: its default (0.02 m)
};

class RmfExportOnShared : public ::testing::TestWithParam<Family> {};

TEST_P(RmfExportOnShared, SampledCurvesAreValidPlans) {
  const Problem problem = test::loadShared(GetParam().instance);
  const Plan plan = solved(problem, GetParam().planner, GetParam().clearance);
  ExecutionDependencies deps = deriveDependencies(problem, plan);
  if (!deps.couplings.empty()) {
    EXPECT_THROW(exportRmf(problem, plan, deps), InputError);
    GTEST_SKIP() << deps.couplings.size() << " couplings: not exportable";
  }
  RmfExportOptions options;
  options.startNs = 1'700'000'000'000'000'000;
  const RmfExport e = exportRmf(problem, plan, deps, options);
  expectWellFormed(plan, deps, e);
  expectCurvesValid(problem, plan, e);
}

// The last two plan with clearance 0: robots pass within 0.04-0.14 mm of each other, closer than a
// full corner ramp departs from the plan (0.74 mm at 0.5 m/s), so some ramps are shortened.
INSTANTIATE_TEST_SUITE_P(
    Families, RmfExportOnShared,
    ::testing::Values(Family{"rooms_70x70/seeds/16/1.yaml", "cipher", nullptr},
                      Family{"high_clutter_70x70/seeds/32/1.yaml", "cipher", nullptr},
                      Family{"boxes_70x70/seeds/16/1.yaml", "cipher", nullptr},
                      Family{"rooms_70x70_second/seeds/16/1.yaml", "kino-cipher", nullptr},
                      Family{"medium_clutter_70x70_double/seeds/16/1.yaml", "kino-cipher", nullptr},
                      Family{"open_70x70_car/seeds/2/1.yaml", "kino-cipher", nullptr},
                      Family{"high_clutter_70x70/seeds/32/1.yaml", "cipher", "0"},
                      Family{"open_70x70/seeds/32/1.yaml", "cipher", "0"}));

// Tight following: a follower 0.4 mm behind its leader in a 1 m corridor stops for one step, and
// arrives 0.4 mm behind the leader at rest. A full ramp (dt / 10) before either stop would put it
// 0.74 mm ahead of its plan, into the leader; those ramps are shortened to keep the departure
// within half the gap.
TEST(RmfExport, TightFollowingShortensTheRamp) {
  Problem problem = test::openProblem(12.0);
  problem.workspace.max = Eigen::Vector2d(12.0, 1.0);
  const double behind = 0.8004;
  problem.robots = {test::diskRobot(2.0, 0.5, 10.0, 0.5),
                    test::diskRobot(2.0 - behind, 0.5, 10.0 - behind, 0.5)};
  Plan plan;
  plan.status = PlanStatus::Solved;
  plan.dt = 0.1;
  plan.result.resize(2);
  for (int k = 0; k <= 160; ++k)
    plan.result[0].states.emplace_back(Eigen::Vector3d(2.0 + 0.05 * k, 0.5, 0.0));
  for (int k = 0; k <= 161; ++k) {
    const int moved = k <= 80 ? k : k - 1;  // waits one step at state 80
    plan.result[1].states.emplace_back(Eigen::Vector3d(2.0 - behind + 0.05 * moved, 0.5, 0.0));
  }
  ASSERT_TRUE(validatePlan(problem, plan).valid());
  const RmfExport e = exportRmf(problem, plan, {});
  EXPECT_EQ(e.shortenedRamps, 2U);  // the stop, and the arrival 0.4 mm behind the leader at rest
  const std::vector<RmfWaypoint>& w = e.participants[1].itinerary[0].waypoints;
  const std::size_t stop = e.participants[1].stateWaypoint[80];
  const std::int64_t ramp = w[stop].time - w[stop - 1].time;
  EXPECT_LT(ramp, 10'000'000);  // shorter than dt / 10
  EXPECT_GT(ramp, 1'000'000);
  expectCurvesValid(problem, plan, e, plan.dt / 400.0);
}

// First-order unicycles with a box footprint (kinodynamic): in every step the curve moves with the
// velocity of the step's controls (v cos yaw, v sin yaw, w).
TEST(RmfExport, KinodynamicUnicycleVelocitiesAreTheControls) {
  Problem problem = test::loadShared("rooms_70x70/seeds/8/1.yaml");
  for (Robot& r : problem.robots) r.type = findRobotType("unicycle_first_order_0");
  const Plan plan = solved(problem, "kino-cipher");
  const ExecutionDependencies deps = deriveDependencies(problem, plan);
  ASSERT_TRUE(deps.couplings.empty());
  const RmfExport e = exportRmf(problem, plan, deps);
  expectWellFormed(plan, deps, e);
  expectCurvesValid(problem, plan, e);
  std::size_t compared = 0;
  for (std::size_t i = 0; i < plan.result.size(); ++i) {
    const Trajectory& t = plan.result[i];
    const RmfRoute& r = e.participants[i].itinerary[0];
    for (std::size_t k = 0; k + 1 < t.states.size(); ++k) {
      // Mid-step the curve is past any corner ramp: the plan's straight, uniform step.
      const RmfSample s = sampleRoute(r, (static_cast<double>(k) + 0.5) * plan.dt);
      const double v = t.actions[k][0];
      const double yaw = t.states[k][2];
      const Eigen::Vector3d controls(v * std::cos(yaw), v * std::sin(yaw), t.actions[k][1]);
      EXPECT_LT((s.velocity - controls).cwiseAbs().maxCoeff(), 1e-6) << "robot " << i << " step " << k;
      ++compared;
    }
  }
  EXPECT_GT(compared, 0U);
}

// A straight run at constant velocity is two waypoints whatever its length, and the curve between
// them is the plan; a corner is a stop with a ramp on either side.
TEST(RmfExport, StraightRunsMergeAndCornersStop) {
  Problem problem = test::openProblem(10.0);
  problem.robots = {test::diskRobot(1.0, 1.0, 3.0, 2.0)};
  Plan plan;
  plan.status = PlanStatus::Solved;
  plan.dt = 0.1;
  plan.result.resize(1);
  for (int k = 0; k <= 40; ++k) plan.result[0].states.emplace_back(Eigen::Vector3d(1.0 + 0.05 * k, 1.0, 0.0));
  for (int k = 1; k <= 5; ++k) plan.result[0].states.emplace_back(Eigen::Vector3d(3.0, 1.0, 0.0));  // wait
  for (int k = 1; k <= 20; ++k) plan.result[0].states.emplace_back(Eigen::Vector3d(3.0, 1.0 + 0.05 * k, 0.0));
  ASSERT_TRUE(validatePlan(problem, plan).valid());
  const RmfExport e = exportRmf(problem, plan, {});
  const std::vector<RmfWaypoint>& w = e.participants[0].itinerary[0].waypoints;
  // start, ramp in, stop at 4 s, end of the wait, ramp out, ramp in, stop at the goal.
  ASSERT_EQ(w.size(), 7U);
  EXPECT_EQ(w[0].time, 0);
  EXPECT_EQ(w[1].time, 3'990'000'000);
  EXPECT_EQ(w[2].time, 4'000'000'000);
  EXPECT_EQ(w[3].time, 4'500'000'000);
  EXPECT_EQ(w[6].time, 6'500'000'000);
  EXPECT_TRUE(w[0].velocity.isApprox(Eigen::Vector3d(0.5, 0.0, 0.0)));
  EXPECT_TRUE(w[2].velocity.isZero());
  EXPECT_TRUE(w[4].velocity.isApprox(Eigen::Vector3d(0.0, 0.5, 0.0)));
  // On the straight run the curve is the plan at every instant.
  for (double t = 0.0; t <= 3.99; t += 0.013) {
    EXPECT_NEAR(sampleRoute(e.participants[0].itinerary[0], t).position.x(), 1.0 + 0.5 * t, 1e-9);
  }
  expectCurvesValid(problem, plan, e);
}

// The file is YAML that reads back to the same waypoints, checkpoints and dependencies.
TEST(RmfExport, FileReadsBack) {
  const Problem problem = test::loadShared("rooms_70x70/seeds/8/1.yaml");
  const Plan plan = solved(problem, "cipher");
  const ExecutionDependencies deps = deriveDependencies(problem, plan);
  ASSERT_TRUE(deps.couplings.empty());
  RmfExportOptions options;
  options.map = "level_1";
  options.startNs = 42;
  const RmfExport e = exportRmf(problem, plan, deps, options);
  const YAML::Node root = YAML::Load(formatRmf(e));
  EXPECT_EQ(root["start_ns"].as<long long>(), 42);
  ASSERT_EQ(root["participants"].size(), e.participants.size());
  for (std::size_t i = 0; i < e.participants.size(); ++i) {
    const YAML::Node p = root["participants"][i];
    EXPECT_EQ(p["description"]["profile"]["shape_context"]["circles"][0]["radius"].as<double>(),
              problem.robots[i].radius());
    const YAML::Node route = p["itinerary"][0];
    EXPECT_EQ(route["map"].as<std::string>(), "level_1");
    const RmfRoute& r = e.participants[i].itinerary[0];
    ASSERT_EQ(route["trajectory"]["waypoints"].size(), r.waypoints.size());
    for (std::size_t k = 0; k < r.waypoints.size(); ++k) {
      const YAML::Node w = route["trajectory"]["waypoints"][k];
      EXPECT_EQ(w["time"].as<long long>(), r.waypoints[k].time);
      for (int c = 0; c < 3; ++c) {
        EXPECT_EQ(w["position"][c].as<double>(), r.waypoints[k].position[c]);
        EXPECT_EQ(w["velocity"][c].as<double>(), r.waypoints[k].velocity[c]);
      }
    }
    EXPECT_EQ(route["checkpoints"].size(), r.checkpoints.size());
    ASSERT_EQ(route["dependencies"].size(), r.dependencies.size());
    for (std::size_t k = 0; k < r.dependencies.size(); ++k) {
      EXPECT_EQ(route["dependencies"][k]["on_checkpoint"].as<unsigned long long>(),
                r.dependencies[k].onCheckpoint);
    }
  }
}

// Bad input names its field: an unsolved plan, another robot count, a negative start, a state of
// the wrong size, a coupling (RMF cannot make two robots step together), a dependency beyond the
// plan.
TEST(RmfExport, BadInputNamesTheField) {
  Problem problem = test::openProblem(10.0);
  problem.robots = {test::diskRobot(1.0, 1.0, 2.0, 1.0), test::diskRobot(1.0, 3.0, 2.0, 3.0)};
  Plan plan;
  plan.status = PlanStatus::Solved;
  plan.result.resize(2);
  for (int k = 0; k <= 20; ++k) {
    plan.result[0].states.emplace_back(Eigen::Vector3d(1.0 + 0.05 * k, 1.0, 0.0));
    plan.result[1].states.emplace_back(Eigen::Vector3d(1.0 + 0.05 * k, 3.0, 0.0));
  }
  const auto field = [&](const Plan& p, const ExecutionDependencies& d, const RmfExportOptions& o) {
    try {
      exportRmf(problem, p, d, o);
    } catch (const InputError& error) {
      return error.field();
    }
    return std::string("none");
  };
  EXPECT_EQ(field(plan, {}, {}), "none");
  Plan failed = plan;
  failed.status = PlanStatus::Timeout;
  EXPECT_EQ(field(failed, {}, {}), "status");
  Plan one = plan;
  one.result.pop_back();
  EXPECT_EQ(field(one, {}, {}), "result");
  RmfExportOptions negative;
  negative.startNs = -1;
  EXPECT_EQ(field(plan, {}, negative), "start_ns");
  ExecutionDependencies coupled;
  coupled.couplings = {{0, 1, 4}};
  EXPECT_EQ(field(plan, coupled, {}), "couplings[0]");
  Plan shortState = plan;
  shortState.result[1].states[7] = Eigen::Vector2d(1.0, 3.0);
  EXPECT_EQ(field(shortState, {}, {}), "result[1].states[7]");
  ExecutionDependencies beyond;
  beyond.dependencies = {{0, 20, 1, 3}};  // robot 0 has no step 20 (21 states)
  EXPECT_EQ(field(plan, beyond, {}), "dependencies[0]");
}

}  // namespace
}  // namespace cipher

// kino-cipher's phase 3 with guided_planner=control: the region-path position sampler, the
// reduction of a control trajectory to the robot's geometric path, and the pipeline end to end.

#include <gtest/gtest.h>
#include <ompl/util/RandomNumbers.h>

#include <cmath>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "cipher/guided/guided_path.hpp"
#include "cipher/guided/region_sampler.hpp"
#include "cipher/ompl/ompl_support.hpp"
#include "cipher/planning/registry.hpp"
#include "cipher/planning/run.hpp"
#include "test_helpers.hpp"

namespace cipher {
namespace {

// Four disjoint cells of different sizes along a path through a 70 x 70 m workspace.
RegionGuide fourCellGuide(double bias) {
  RegionGuide guide;
  guide.bias = bias;
  guide.cells = {Eigen::AlignedBox2d(Eigen::Vector2d(0, 0), Eigen::Vector2d(10, 10)),
                 Eigen::AlignedBox2d(Eigen::Vector2d(10, 0), Eigen::Vector2d(12, 2)),
                 Eigen::AlignedBox2d(Eigen::Vector2d(20, 20), Eigen::Vector2d(25, 30)),
                 Eigen::AlignedBox2d(Eigen::Vector2d(60, 60), Eigen::Vector2d(70, 70))};
  return guide;
}

double cellArea(const RegionGuide& guide) {
  double area = 0.0;
  for (const auto& c : guide.cells) area += c.volume();
  return area;
}

int cellOf(const RegionGuide& guide, const Eigen::Vector2d& p) {
  for (std::size_t k = 0; k < guide.cells.size(); ++k) {
    if (guide.cells[k].contains(p)) return static_cast<int>(k);
  }
  return -1;
}

Uniform01 stream(std::uint64_t seed) {
  auto engine = std::make_shared<std::mt19937_64>(seed);
  return [engine] { return std::uniform_real_distribution<double>(0.0, 1.0)(*engine); };
}

TEST(RegionSampler, EveryCellOfThePathHasTheSameWeightWhateverItsPositionOrSize) {
  const RegionGuide guide = fourCellGuide(1.0);
  const Uniform01 u = stream(7);
  const int samples = 40000;
  std::vector<int> hits(guide.cells.size(), 0);
  for (int i = 0; i < samples; ++i) {
    const Eigen::Vector2d p = sampleGuideCell(guide, u);
    const int k = cellOf(guide, p);
    ASSERT_GE(k, 0) << p.transpose();
    ++hits[static_cast<std::size_t>(k)];
  }
  // Binomial(40000, 1/4): standard deviation 0.0022 of the share; 5 sigma.
  for (std::size_t k = 0; k < hits.size(); ++k) {
    EXPECT_NEAR(hits[k] / static_cast<double>(samples), 0.25, 0.011) << "cell " << k;
  }
}

TEST(RegionSampler, PicksTheCellAsOmplsUniformIntDoes) {
  // The geometric guided RRT-Connect used RNG::uniformInt; the shared rule keeps its stream.
  ompl::RNG a(12345);
  ompl::RNG b(12345);
  const RegionGuide guide = fourCellGuide(1.0);
  for (int i = 0; i < 1000; ++i) {
    EXPECT_EQ(guideCellIndex(guide, a.uniform01()), static_cast<std::size_t>(b.uniformInt(0, 3)));
  }
  // The whole guided sample draws what the geometric sampler drew before it was shared.
  const Problem problem = test::openProblem(70.0);
  const RegionGuide half = fourCellGuide(0.5);
  ompl::RNG before(99);
  ompl::RNG now(99);
  for (int i = 0; i < 1000; ++i) {
    Eigen::Vector2d expected;
    if (before.uniform01() >= half.bias) {
      expected = {before.uniformReal(0.0, 70.0), before.uniformReal(0.0, 70.0)};
    } else {
      const auto& cell = half.cells[static_cast<std::size_t>(before.uniformInt(0, 3))];
      expected = {before.uniformReal(cell.min().x(), cell.max().x()),
                  before.uniformReal(cell.min().y(), cell.max().y())};
    }
    EXPECT_EQ(sampleGuided(half, problem.workspace, [&now] { return now.uniform01(); }), expected);
  }
  EXPECT_EQ(guideCellIndex(guide, 0.0), 0u);
  EXPECT_EQ(guideCellIndex(guide, 0.999999999), 3u);
  EXPECT_THROW(guideCellIndex(RegionGuide{}, 0.5), std::invalid_argument);
}

TEST(RegionSampler, TheShareOfSamplesInsideTheCellsMatchesTheBias) {
  const Problem problem = test::openProblem(70.0);
  const int samples = 40000;
  for (double bias : {0.0, 0.3, 0.7, 1.0}) {
    const RegionGuide guide = fourCellGuide(bias);
    // A uniform sample falls inside the cells by their share of the workspace.
    const double expected = bias + (1.0 - bias) * cellArea(guide) / (70.0 * 70.0);
    const Uniform01 u = stream(11);
    int inside = 0;
    for (int i = 0; i < samples; ++i) {
      const Eigen::Vector2d p = sampleGuided(guide, problem.workspace, u);
      ASSERT_TRUE(problem.workspace.contains(p)) << p.transpose();
      inside += cellOf(guide, p) >= 0 ? 1 : 0;
    }
    EXPECT_NEAR(inside / static_cast<double>(samples), expected, 0.012) << "bias " << bias;
  }
  // No cells: uniform, whatever the bias.
  RegionGuide empty;
  empty.bias = 1.0;
  const Uniform01 u = stream(3);
  double meanX = 0.0;
  for (int i = 0; i < samples; ++i) meanX += sampleGuided(empty, problem.workspace, u).x() / samples;
  EXPECT_NEAR(meanX, 35.0, 0.6);
}

TEST(RegionSampler, TheControlPlannerGetsTheGuideAsItsPositionSamplerAndBiasShare) {
  const RegionGuide guide = fourCellGuide(0.6);
  kino::ControlPlanningOptions options;
  guideControlPlanner(options, guide);
  ASSERT_TRUE(options.positionSampler);
  EXPECT_DOUBLE_EQ(options.biasShare, 0.6);
  // The sampler always draws inside the cells (planControl draws the uniform share itself), and
  // only from the stream it is given: same stream, same positions.
  const Uniform01 u1 = stream(5);
  const Uniform01 u2 = stream(5);
  for (int i = 0; i < 1000; ++i) {
    const Eigen::Vector2d p = options.positionSampler(u1);
    EXPECT_GE(cellOf(guide, p), 0) << p.transpose();
    EXPECT_EQ(p, options.positionSampler(u2));
  }
  kino::ControlPlanningOptions unguided;
  guideControlPlanner(unguided, RegionGuide{});
  EXPECT_FALSE(unguided.positionSampler);
}

TEST(ReducePolyline, PullsATrajectoryTautAroundTheBoxesAndKeepsItsEnds) {
  Problem problem = test::openProblem(20.0);
  problem.workspace.obstacles = {{Eigen::Vector2d(10.0, 10.0), Eigen::Vector2d(4.0, 4.0)}};
  // A wiggly detour below the box, one position every 5 cm.
  std::vector<Eigen::Vector2d> positions;
  for (int i = 0; i <= 300; ++i) {
    const double x = 2.0 + 16.0 * i / 300.0;
    const double y = 10.0 - 6.0 * std::sin(M_PI * i / 300.0) + 0.05 * std::sin(i * 0.7);
    positions.emplace_back(x, y);
  }
  const double radius = 0.5;
  const double clearance = 0.02;
  const auto path = reducePolyline(problem.workspace, radius, clearance, positions);
  ASSERT_TRUE(path.has_value());
  EXPECT_EQ(path->front(), positions.front());
  EXPECT_EQ(path->back(), positions.back());
  EXPECT_LE(path->size(), 8u);
  EXPECT_GE(path->size(), 3u);  // the straight line crosses the box
  const omplx::DiskSet disks(problem.workspace, {radius}, clearance);
  for (std::size_t k = 0; k + 1 < path->size(); ++k) {
    EXPECT_TRUE(disks.motionValid((*path)[k].data(), (*path)[k + 1].data())) << "segment " << k;
  }

  // A straight trajectory in the open keeps only its ends; a resting start is one vertex.
  const std::vector<Eigen::Vector2d> straight{{1, 1}, {1, 1}, {2, 2}, {3, 3}, {3, 3}};
  const auto line = reducePolyline(problem.workspace, radius, clearance, straight);
  ASSERT_TRUE(line.has_value());
  EXPECT_EQ(*line, (std::vector<Eigen::Vector2d>{{1, 1}, {3, 3}}));

  // Two consecutive positions whose chord crosses the box: no polyline.
  EXPECT_FALSE(reducePolyline(problem.workspace, radius, clearance, {{2, 10}, {18, 10}}).has_value());
  EXPECT_FALSE(reducePolyline(problem.workspace, radius, clearance, {{2, 10}}).has_value());
}

PlanRequest controlRequest() {
  PlanRequest request;
  request.planner = "kino-cipher";
  request.timeLimitS = 60.0;
  request.options = {{"guided_planner", "control"}};
  return request;
}

TEST(GuidedControl, KinoCipherSolvesEveryKinodynamicTypeWithTheControlPlanner) {
  for (const char* file : {"low_clutter_70x70/seeds/4/1.yaml", "open_70x70_second/seeds/4/1.yaml",
                           "low_clutter_70x70_double/seeds/4/1.yaml"}) {
    const Problem problem = test::loadShared(file);
    const Plan plan = runPlanner(problem, controlRequest());  // validated: footprints, bounds, rest
    ASSERT_EQ(plan.status, PlanStatus::Solved) << file << ": " << plan.reason;
    EXPECT_EQ(plan.planner, "kino-cipher");
    test::expectActionsReproduceStates(problem, plan);
    // Phase 3 planned the robots with controls (not the primitives fallback).
    ASSERT_EQ(plan.stats.count("control_planned"), 1u) << file;
    EXPECT_EQ(plan.stats.at("control_planned"), static_cast<double>(problem.robots.size())) << file;
    EXPECT_EQ(plan.stats.at("control_fallbacks"), 0.0) << file;
    for (const Trajectory& t : plan.result) {
      for (int c : problem.robots.front().type->velocityIndices) EXPECT_EQ(t.states.back()[c], 0.0) << file;
    }
  }
}

TEST(GuidedControl, SameSeedGivesTheSamePlan) {
  const Problem problem = test::loadShared("low_clutter_70x70/seeds/4/2.yaml");
  PlanRequest request = controlRequest();
  request.options["control_planner"] = "sst";
  test::expectSamePlans(runPlanner(problem, request), runPlanner(problem, request));
}

TEST(GuidedControl, PrimitivesStayTheDefault) {
  const std::unique_ptr<Planner> planner = PlannerRegistry::builtin().create("kino-cipher");
  std::map<std::string, std::string> defaults;
  for (const auto& spec : planner->params().specs()) defaults[spec.name] = spec.defaultValue;
  EXPECT_EQ(defaults["guided_planner"], "primitives");
  EXPECT_EQ(defaults["control_planner"], "rrt");
  // The geometric pipeline has no such choice.
  EXPECT_FALSE(PlannerRegistry::builtin().create("cipher")->params().has("guided_planner"));
}

TEST(GuidedControl, ABadGuidedPlannerOrControlPlannerIsRefusedNamingTheParameter) {
  const Problem problem = test::loadShared("open_70x70_second/seeds/2/1.yaml");
  for (const auto& [name, value] : std::vector<std::pair<std::string, std::string>>{
           {"guided_planner", "idb-rrt"}, {"guided_planner", ""}, {"control_planner", "prm"}}) {
    PlanRequest request = controlRequest();
    request.options[name] = value;
    const auto e = test::thrown([&] { runPlanner(problem, request); });
    ASSERT_TRUE(e.has_value()) << name;
    EXPECT_EQ(e->code(), InputErrorCode::InvalidOption) << e->what();
    EXPECT_EQ(e->field(), name) << e->what();
    EXPECT_TRUE(test::contains(e->what(), name)) << e->what();
  }
}

}  // namespace
}  // namespace cipher

// A replan's CIPHER stage starts from the previous plan's refined decomposition: planRegions
// reuses a compatible one (its refinements kept) and builds a fresh one otherwise; a cipher plan
// carries its decomposition, and a warm replan of it reuses it.

#include <gtest/gtest.h>

#include <memory>
#include <vector>

#include "cipher/decomposition/decomposition.hpp"
#include "cipher/planning/run.hpp"
#include "cipher/regions/region_plan.hpp"
#include "cipher/replanning/replan.hpp"
#include "cipher/validate/validate.hpp"
#include "core/replan_test_helpers.hpp"
#include "core/test_helpers.hpp"

namespace cipher {
namespace {

PlanningContext contextFor(double seconds) {
  return PlanningContext{StopCondition::after(seconds), 1, nullptr, {}};
}

std::vector<int> allRobots(const Problem& problem) {
  std::vector<int> routed;
  for (std::size_t i = 0; i < problem.robots.size(); ++i) routed.push_back(static_cast<int>(i));
  return routed;
}

/// The decomposition planRegions would build for `problem` with the default settings, with the
/// coarse cells around the door (x 9.5-10.5, y 4.3-5.7) refined twice, as phase 5 may have.
Decomposition refinedDecomposition(const Problem& problem, double cellFactor = RegionSettings{}.regionSize) {
  const double diameter = 2.0 * problem.robots.front().radius();
  const RegionSettings settings;
  Decomposition dec(problem.workspace, cellFactor * diameter, settings.blockedThreshold,
                    settings.minCellFactor * diameter);
  const int door = dec.cellAt(Eigen::Vector2d(10.0, 5.0));
  const std::vector<int> first = dec.refine(dec.area(door, 1));
  EXPECT_FALSE(first.empty());
  dec.refine(dec.cellAt(Eigen::Vector2d(10.0, 5.0)));
  return dec;
}

// The refined cells (ids, bounds) are all there, and nothing is coarser than it was.
TEST(DecompositionReuse, ACompatibleDecompositionIsTheStartWithItsRefinements) {
  const test::Doorway d = test::doorway(0);
  const Decomposition previous = refinedDecomposition(d.instance);
  const RegionPlan fresh = planRegions(d.instance, RegionSettings{}, contextFor(10.0));
  const RegionPlan plan =
      planRegions(d.instance, RegionSettings{}, contextFor(10.0), allRobots(d.instance), &previous);
  EXPECT_TRUE(plan.reused);
  EXPECT_FALSE(fresh.reused);
  ASSERT_TRUE(plan.decomposition);
  EXPECT_GE(plan.decomposition->leafCount(), previous.leafCount());
  EXPECT_GT(plan.decomposition->leafCount(), fresh.decomposition->leafCount());
  ASSERT_GE(plan.decomposition->cellCount(), previous.cellCount());
  for (int id = 0; id < previous.cellCount(); ++id) {
    EXPECT_TRUE(plan.decomposition->cell(id).bounds.isApprox(previous.cell(id).bounds)) << "cell " << id;
    EXPECT_GE(plan.decomposition->cell(id).children.size(), previous.cell(id).children.size())
        << "cell " << id;
  }
  ASSERT_TRUE(plan.mapf.solved) << plan.mapf.message;
  for (std::size_t i = 0; i < d.instance.robots.size(); ++i) {
    EXPECT_EQ(plan.mapf.paths[i].front(), plan.startCells[i]);
    EXPECT_EQ(plan.mapf.paths[i].back(), plan.goalCells[i]);
  }
}

TEST(DecompositionReuse, AnIncompatibleDecompositionIsNotReused) {
  const test::Doorway d = test::doorway(0);
  const RegionPlan fresh = planRegions(d.instance, RegionSettings{}, contextFor(10.0));

  Problem otherObstacles = d.instance;
  otherObstacles.workspace.obstacles.push_back(test::wall(15.0, 7.0, 16.0, 9.0));
  const Decomposition moved = refinedDecomposition(otherObstacles);
  const Decomposition otherSize = refinedDecomposition(d.instance, 4.0);
  for (const Decomposition* previous : {&moved, &otherSize}) {
    const RegionPlan plan =
        planRegions(d.instance, RegionSettings{}, contextFor(10.0), allRobots(d.instance), previous);
    EXPECT_FALSE(plan.reused);
    EXPECT_EQ(plan.decomposition->leafCount(), fresh.decomposition->leafCount());
    EXPECT_EQ(plan.decomposition->cellCount(), fresh.decomposition->cellCount());
  }
}

TEST(DecompositionReuse, ReusableForComparesWorkspaceAndSettings) {
  const test::Doorway d = test::doorway(0);
  const Decomposition dec(d.instance.workspace, 2.0, 0.5, 0.5);
  EXPECT_TRUE(reusableFor(dec, d.instance.workspace, 2.0, 0.5, 0.5));
  EXPECT_FALSE(reusableFor(dec, d.instance.workspace, 2.0 + 1e-9, 0.5, 0.5));
  EXPECT_FALSE(reusableFor(dec, d.instance.workspace, 2.0, 0.4, 0.5));
  EXPECT_FALSE(reusableFor(dec, d.instance.workspace, 2.0, 0.5, 0.6));
  Workspace larger = d.instance.workspace;
  larger.max.x() += 1.0;
  EXPECT_FALSE(reusableFor(dec, larger, 2.0, 0.5, 0.5));
  Workspace shifted = d.instance.workspace;
  shifted.obstacles.front().center.y() += 0.1;
  EXPECT_FALSE(reusableFor(dec, shifted, 2.0, 0.5, 0.5));
}

// A cipher plan of the doorway scene carries its decomposition; the doorway replan (robot 1 in
// the door for 300 s, which only the CIPHER stage solves) starts from it and carries its own.
TEST(DecompositionReuse, TheWarmReplansCipherStageStartsFromThePlansDecomposition) {
  const test::Doorway d = test::doorway(3000);
  const Plan planned = runPlanner(d.instance, test::replanRequest("cipher"));
  ASSERT_EQ(planned.status, PlanStatus::Solved) << planned.reason;
  ASSERT_TRUE(planned.decomposition);
  EXPECT_GT(planned.decomposition->leafCount(), 0);

  ReplanInput input = test::newGoalForC(d);
  input.previous.decomposition = planned.decomposition;
  const Plan next = replan(d.instance, input, test::replanRequest("cipher"));
  ASSERT_EQ(next.status, PlanStatus::Solved) << next.reason;
  EXPECT_EQ(next.stats.at("warm_cipher"), 1.0);
  EXPECT_EQ(next.stats.at("warm_cipher_reused_decomposition"), 1.0);
  EXPECT_EQ(next.stats.at("warm_cipher_leaves_start"), planned.decomposition->leafCount());
  ASSERT_TRUE(next.decomposition);
  EXPECT_NE(next.decomposition, planned.decomposition);  // a copy, the previous plan's unchanged
  EXPECT_GE(next.decomposition->leafCount(), planned.decomposition->leafCount());
  test::expectContinues(d.instance, input, next);

  // Without one, the stage builds its own.
  const Plan cold = replan(d.instance, test::newGoalForC(d), test::replanRequest("cipher"));
  ASSERT_EQ(cold.status, PlanStatus::Solved) << cold.reason;
  EXPECT_EQ(cold.stats.at("warm_cipher_reused_decomposition"), 0.0);
  EXPECT_TRUE(cold.decomposition);
}

// Replanning a replan: the plan's decomposition goes on (a replan with nothing changed keeps it).
TEST(DecompositionReuse, AReplanWithNothingChangedKeepsThePreviousDecomposition) {
  const test::Doorway d = test::doorway(0);
  const Plan planned = runPlanner(d.instance, test::replanRequest("cipher"));
  ASSERT_EQ(planned.status, PlanStatus::Solved) << planned.reason;
  ReplanInput input;
  input.previous = planned;
  input.basedOn = "doorway";
  input.t0 = 0.0;
  input.commit = 1.0;
  const Plan next = replan(d.instance, input, test::replanRequest("cipher"));
  ASSERT_EQ(next.status, PlanStatus::Solved) << next.reason;
  EXPECT_EQ(next.decomposition, planned.decomposition);
}

}  // namespace
}  // namespace cipher

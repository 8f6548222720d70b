// Phase 5 escalation of CIPHER: refinement with local MAPF, then expansion by rings.

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <string>
#include <variant>
#include <vector>

#include "cipher/planning/run.hpp"
#include "cipher/validate/validate.hpp"
#include "core/test_helpers.hpp"

namespace cipher {
namespace {

struct Recorder : ProgressObserver {
  std::vector<events::CellRefined> refined;
  std::vector<events::AreaExpanded> areas;
  void onEvent(const ProgressEvent& event) override {
    if (const auto* r = std::get_if<events::CellRefined>(&event)) refined.push_back(*r);
    if (const auto* a = std::get_if<events::AreaExpanded>(&event)) areas.push_back(*a);
  }
};

// Two robots swapping places along one straight line in open space: re-timing along the line
// cannot let them pass, and re-routing around resting robots changes nothing (each one's goal is
// the other's start), so the cheap repair fails and the escalation has to route one around the
// other through refined cells.
Problem swapProblem() {
  Problem problem = test::openProblem(24.0);
  problem.robots = {test::diskRobot(2.0, 10.0, 21.0, 10.0), test::diskRobot(21.0, 10.0, 2.0, 10.0)};
  return problem;
}

// The same swap in a corridor too narrow to pass (1.4 m for disks of 0.8 m): nothing can resolve
// it, so the area grows ring by ring until it covers the workspace.
Problem corridorProblem() {
  Problem problem = test::openProblem(24.0);
  problem.workspace.max = Eigen::Vector2d(24.0, 8.0);
  problem.workspace.obstacles = {{Eigen::Vector2d(12.0, 1.65), Eigen::Vector2d(24.0, 3.3)},
                                 {Eigen::Vector2d(12.0, 6.35), Eigen::Vector2d(24.0, 3.3)}};
  problem.robots = {test::diskRobot(1.0, 4.0, 23.0, 4.0), test::diskRobot(23.0, 4.0, 1.0, 4.0)};
  return problem;
}

// The swap with robots of a kinodynamic type, at rest, heading along x.
Problem kinoSwapProblem(const char* typeName) {
  Problem problem = test::openProblem(24.0);
  problem.robots = {test::restingRobot(typeName, 2.0, 10.0, 21.0, 10.0),
                    test::restingRobot(typeName, 21.0, 10.0, 2.0, 10.0)};
  return problem;
}

PlanRequest cipherRequest(double timeLimit) {
  PlanRequest request;
  request.planner = "cipher";
  request.timeLimitS = timeLimit;
  request.seed = 3;
  // Generous re-timing budget: the outcome must not depend on the machine (or the sanitizers).
  request.options["retime_expansions"] = "100000000";
  return request;
}

TEST(Resolution, RefinementAndLocalMapfResolveASwapTheCheapRepairCannot) {
  const Problem problem = swapProblem();
  Recorder recorder;
  const Plan plan = runPlanner(problem, cipherRequest(20.0), &recorder);
  ASSERT_EQ(plan.status, PlanStatus::Solved) << plan.reason;
  EXPECT_TRUE(validatePlan(problem, plan).valid());
  EXPECT_GE(plan.stats.at("conflicts"), 1.0);
  EXPECT_GT(plan.stats.at("refinements"), 0.0);
  EXPECT_EQ(plan.stats.at("fallback"), 0.0);
  EXPECT_FALSE(recorder.refined.empty());
  EXPECT_FALSE(recorder.areas.empty());
  for (const auto& cell : recorder.refined) EXPECT_EQ(cell.children, 4);
}

// Kinodynamic robots are re-planned from their state at the area entry: the escalation keeps
// each agent's trajectory up to there and continues from that state (a moving robot with
// velocity states brakes first), so the plan validates with every action, no jump at the splice.
// The unicycles start 6 m outside the conflict cell (8 m cells: 10 diameters of 0.8 m), so the
// part kept is several seconds of driving. The double integrators (disks of 0.1 m: 2 m cells)
// meet in a 2 x 2 m area they both enter at 1 m/s: braking from there leaves no schedule, and
// the same path is re-timed from the start instead.
TEST(Resolution, KinodynamicAgentsContinueFromTheirStateAtTheAreaEntry) {
  for (const char* type :
       {"unicycle_first_order_0_sphere", "unicycle_second_order_0", "double_integrator_0"}) {
    SCOPED_TRACE(type);
    const Problem problem = kinoSwapProblem(type);
    PlanRequest request = cipherRequest(30.0);
    request.planner = "kino-cipher";
    const Plan plan = runPlanner(problem, request);
    ASSERT_EQ(plan.status, PlanStatus::Solved) << plan.reason;
    const ValidationReport report = validatePlan(problem, plan);
    EXPECT_TRUE(report.valid());
    EXPECT_GE(plan.stats.at("escalations"), 1.0);
    EXPECT_EQ(plan.stats.at("fallback"), 0.0);
    for (const Trajectory& t : plan.result) EXPECT_EQ(t.actions.size() + 1, t.states.size());
    if (std::string(type) != "double_integrator_0") {
      EXPECT_GE(plan.stats.at("continued"), 1.0);
      EXPECT_GE(plan.stats.at("kept_steps"), 10.0);
    }
  }
}

TEST(Resolution, SameSeedGivesTheSameRepair) {
  const Problem problem = swapProblem();
  const Plan a = runPlanner(problem, cipherRequest(20.0));
  const Plan b = runPlanner(problem, cipherRequest(20.0));
  ASSERT_EQ(a.status, PlanStatus::Solved) << a.reason;
  ASSERT_EQ(b.status, PlanStatus::Solved) << b.reason;
  EXPECT_EQ(a.stats.at("refinements"), b.stats.at("refinements"));
  ASSERT_EQ(a.result.size(), b.result.size());
  for (std::size_t i = 0; i < a.result.size(); ++i) EXPECT_EQ(a.result[i].states, b.result[i].states);
}

TEST(Resolution, AreaGrowsRingByRingUntilItCoversTheWorkspaceAndTheDeadlineHolds) {
  const Problem problem = corridorProblem();
  Recorder recorder;
  const double limit = 2.0;
  const auto started = std::chrono::steady_clock::now();
  const Plan plan = runPlanner(problem, cipherRequest(limit), &recorder);
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  EXPECT_NE(plan.status, PlanStatus::Solved);
  EXPECT_LT(elapsed, limit + 0.15);
  ASSERT_FALSE(recorder.areas.empty());
  // Rings 0, 1, 2, ... in order; 6 coarse columns of 4 m with the conflict in column 2 or 3 need 3
  // rings to cover the workspace, and the growth stops there.
  for (std::size_t k = 0; k < recorder.areas.size(); ++k) {
    EXPECT_EQ(recorder.areas[k].ring, static_cast<int>(k));
    EXPECT_EQ(recorder.areas[k].robots, (std::vector<int>{0, 1}));
  }
  EXPECT_EQ(recorder.areas.back().ring, 3);
  for (std::size_t k = 1; k < recorder.areas.size(); ++k) {
    EXPECT_GE(recorder.areas[k].cells, recorder.areas[k - 1].cells);
  }
  EXPECT_EQ(plan.stats.at("expansions"), 3.0);
}

TEST(Resolution, ShortDeadlineIsHonouredDuringEscalation) {
  const Problem problem = swapProblem();
  const double limit = 0.3;
  const auto started = std::chrono::steady_clock::now();
  const Plan plan = runPlanner(problem, cipherRequest(limit));
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  EXPECT_LT(elapsed, limit + 0.1);
  if (plan.status == PlanStatus::Solved) {
    EXPECT_TRUE(validatePlan(problem, plan).valid());
  }
}

}  // namespace
}  // namespace cipher

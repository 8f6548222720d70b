// Robots joining and leaving at a replan (cipher/replanning/fleet_change.hpp): the new plan is a
// plan of the changed fleet, continues every kept robot's trajectory over the commit horizon, and
// plans the added robots from where they stand; bad changes are named.

#include "cipher/replanning/fleet_change.hpp"

#include <gtest/gtest.h>

#include "cipher/io/plan_io.hpp"
#include "cipher/io/replan_io.hpp"
#include "core/test_helpers.hpp"

namespace cipher {
namespace {

struct Planned {
  Problem instance;
  Plan plan;
};

Planned rooms16() {
  Planned p;
  p.instance = test::loadShared("rooms_70x70/seeds/16/1.yaml");
  PlanRequest request;
  request.timeLimitS = 30.0;
  p.plan = runPlanner(p.instance, request);
  EXPECT_EQ(p.plan.status, PlanStatus::Solved) << p.plan.reason;
  return p;
}

ReplanInput at(const Planned& p, double t0) {
  ReplanInput input;
  input.previous = p.plan;
  input.basedOn = "previous.yaml";
  input.t0 = t0;
  return input;
}

PlanRequest request() {
  PlanRequest r;
  r.timeLimitS = 30.0;
  return r;
}

Eigen::VectorXd stateAt(const Trajectory& t, std::size_t k) {
  return t.states[std::min(k, t.states.size() - 1)];
}

TEST(FleetChange, RobotsLeaveAndJoinAndTheOthersKeepTheirPlans) {
  const Planned p = rooms16();
  const ReplanInput input = at(p, 4.0);
  const std::size_t first = 40;  // t0 / dt
  // Robots 2 and 9 leave; a new disk robot stands where robot 2 is at t0 and goes to robot 9's goal.
  FleetChange change;
  change.removed = {9, 2};
  Robot joining;
  joining.type = p.instance.robots[2].type;
  joining.start = stateAt(p.plan.result[2], first);
  joining.goal = p.instance.robots[9].goal;
  change.added.push_back(joining);

  const ChangedFleet changed = applyFleetChange(p.instance, input, change);
  ASSERT_EQ(changed.instance.robots.size(), 15u);
  EXPECT_EQ(changed.newIndex[2], -1);
  EXPECT_EQ(changed.newIndex[9], -1);
  EXPECT_EQ(changed.newIndex[10], 8);
  ASSERT_EQ(changed.added, std::vector<int>{14});

  const Plan next = replanFleet(p.instance, input, change, request());
  ASSERT_EQ(next.status, PlanStatus::Solved) << next.reason;
  ASSERT_EQ(next.result.size(), 15u);
  // Valid from t0 for the changed fleet, and every kept robot keeps its commit horizon.
  const ContinuationProblem c = continuationOf(changed.instance, changed.input);
  const ValidationReport valid = validatePlan(c.fromT0, next);
  EXPECT_TRUE(valid.valid()) << valid.violations.front().message;
  const ValidationReport kept =
      validateContinuation(changed.input.previous, next, input.t0, input.commit, {14});
  EXPECT_TRUE(kept.valid()) << kept.violations.front().message;
  for (std::size_t old = 0; old < 16; ++old) {
    const int now = changed.newIndex[old];
    if (now < 0) continue;
    for (std::size_t k = 0; k <= 10; ++k) {
      EXPECT_LT(
          (next.result[static_cast<std::size_t>(now)].states[k] - stateAt(p.plan.result[old], first + k))
              .norm(),
          1e-9)
          << "robot " << old << " (now " << now << ") step " << k;
    }
  }
  // The new robot starts where it stands, holds it over the commit horizon, and arrives.
  const Trajectory& added = next.result[14];
  EXPECT_LT((added.states.front() - joining.start).norm(), 1e-12);
  EXPECT_LT((added.states[10] - joining.start).norm(), 1e-12);
  EXPECT_LT((added.states.back().head<2>() - joining.goal.head<2>()).norm(), 0.1);
  ASSERT_TRUE(next.continuation.has_value());
  EXPECT_EQ(next.continuation->removedRobots, (std::vector<int>{2, 9}));
  EXPECT_EQ(next.continuation->addedRobots, std::vector<int>{14});
  EXPECT_TRUE(next.continuation->reportedRobots.empty());
  // The plan file records both and reads them back.
  const Plan read = parsePlan(formatPlan(next));
  ASSERT_TRUE(read.continuation.has_value());
  EXPECT_EQ(read.continuation->removedRobots, (std::vector<int>{2, 9}));
  EXPECT_EQ(read.continuation->addedRobots, std::vector<int>{14});
}

TEST(FleetChange, BadChangesAreNamed) {
  const Planned p = rooms16();
  const ReplanInput input = at(p, 4.0);
  const auto field = [&](const FleetChange& change, ReplanInput in) -> std::string {
    try {
      (void)replanFleet(p.instance, in, change, request());
    } catch (const InputError& e) {
      return e.field();
    }
    return "accepted";
  };
  FleetChange change;
  change.removed = {16};
  EXPECT_EQ(field(change, input), "remove[0]");
  change.removed = {3, 3};
  EXPECT_EQ(field(change, input), "remove[1]");
  change.removed = {3};
  ReplanInput withGoal = input;
  withGoal.goals[3] = p.instance.robots[3].start;
  EXPECT_EQ(field(change, withGoal), "goals");
  // A robot joining on top of another one, or inside an obstacle.
  FleetChange crowd;
  Robot onTop;
  onTop.type = p.instance.robots[0].type;
  onTop.start = stateAt(p.plan.result[5], 40);
  onTop.goal = p.instance.robots[5].start;
  crowd.added.push_back(onTop);
  EXPECT_EQ(field(crowd, input), "states");
  Robot wrongSize = onTop;
  wrongSize.start = Eigen::Vector2d(1, 1);
  crowd.added = {wrongSize};
  EXPECT_EQ(field(crowd, input), "add[0].start");
}

TEST(FleetChange, FleetFilesNameTheEntry) {
  const Problem instance = test::loadShared("rooms_70x70/seeds/16/1.yaml");
  const FleetChange change = parseFleetChange(
      "remove: [2, 5]\nadd:\n  - {type: unicycle_first_order_0_sphere, start: [5, 5, 0], goal: [10, 10, "
      "0]}\n",
      instance);
  EXPECT_EQ(change.removed, (std::vector<int>{2, 5}));
  ASSERT_EQ(change.added.size(), 1u);
  EXPECT_EQ(change.added[0].type->name, "unicycle_first_order_0_sphere");
  const auto field = [&](const std::string& yaml) -> std::string {
    try {
      (void)parseFleetChange(yaml, instance, "fleet.yaml");
    } catch (const InputError& e) {
      return e.field();
    }
    return "accepted";
  };
  EXPECT_EQ(field("remove: [16]\n"), "remove[0]");
  EXPECT_EQ(field("remove: [1.5]\n"), "remove[0]");
  EXPECT_EQ(field("add:\n  - {type: hovercraft, start: [1, 1, 0], goal: [2, 2, 0]}\n"), "add[0].type");
  EXPECT_EQ(field("add:\n  - {type: unicycle_first_order_0_sphere, start: [1], goal: [2, 2, 0]}\n"),
            "add[0].start");
  EXPECT_EQ(field("add:\n  - {type: unicycle_first_order_0_sphere, start: [1, 1, 0]}\n"), "add[0].goal");
  EXPECT_EQ(field("leave: [1]\n"), "leave");
}

}  // namespace
}  // namespace cipher

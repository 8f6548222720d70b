// The warm replan's CIPHER stage (core/replanning/warm_resolution): the changed robots planned by
// region-guided planning around the kept ones, phases 4-5 touching only the robots in conflict,
// kept robots that start moving never changed (ConflictResolver::setFixed).

#include "cipher/replanning/warm_resolution.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "cipher/prioritized/prioritized.hpp"
#include "cipher/regions/region_plan.hpp"
#include "cipher/replanning/replan.hpp"
#include "cipher/resolution/conflict_resolver.hpp"
#include "cipher/validate/validate.hpp"
#include "core/replan_test_helpers.hpp"
#include "core/test_helpers.hpp"

namespace cipher {
namespace {

constexpr double kDt = test::kDoorwayDt;
using test::doorway;
using test::Doorway;
using test::newGoalForC;
using test::waitThenDrive;

PlanRequest request(double timeLimit = 30.0) {
  PlanRequest r;
  r.timeLimitS = timeLimit;
  return r;
}

PlanningContext contextFor(double seconds, std::uint64_t seed = 1) {
  return PlanningContext{StopCondition(std::chrono::steady_clock::now() +
                                           std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                               std::chrono::duration<double>(seconds)),
                                       CancelToken{}),
                         seed,
                         nullptr,
                         {}};
}

TEST(WarmResolution, TheDoorwayPreviousPlanIsValid) {
  const Doorway d = doorway(3000);
  const ValidationReport report = validatePlan(d.instance, d.previous);
  EXPECT_TRUE(report.valid()) << report.violations.front().message;
}

// Robot 1 stands in the only door for 300 s: robot 0, given a goal beyond it, cannot be
// scheduled around it (prioritized planning with the kept robots fixed fails for every seed),
// but the CIPHER stage plans robot 0, finds its conflict with robot 1 and re-times robot 1
// (it leaves the door at once), touching no other kept robot.
TEST(WarmResolution, ReTimesTheKeptRobotInTheWayWherePrioritizedPlanningAroundItFails) {
  const Doorway d = doorway(3000);
  const ReplanInput input = newGoalForC(d);
  const ContinuationProblem c = continuationOf(d.instance, input);
  ASSERT_EQ(c.keepable, (std::vector<char>{0, 1, 1, 1}));

  PrioritizedSettings settings;
  settings.motion.dt = kDt;
  settings.maxRestarts = 0;
  std::vector<const Trajectory*> kept{nullptr, &c.keptTails[1], &c.keptTails[2], &c.keptTails[3]};
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const PlannerOutput around =
        planPrioritized(c.afterCommit, contextFor(20.0, seed), settings, {}, {}, kept);
    EXPECT_NE(around.status, PlanStatus::Solved) << "seed " << seed;
  }

  PlanningContext context = contextFor(20.0);
  const PlannerOutput out = resolveWarm(c, c.keepable, request(), false, kDt, context);
  ASSERT_EQ(out.status, PlanStatus::Solved) << out.reason;
  EXPECT_EQ(out.stats.at("warm_cipher_planned"), 1.0);
  EXPECT_GE(out.stats.at("warm_cipher_conflicts"), 1.0);
  EXPECT_EQ(out.stats.at("warm_cipher_touched"), 1.0);
  ASSERT_EQ(out.trajectories.size(), 4u);
  EXPECT_NE(out.trajectories[1].states, c.keptTails[1].states);
  EXPECT_EQ(out.trajectories[2].states, c.keptTails[2].states);
  EXPECT_EQ(out.trajectories[3].states, c.keptTails[3].states);
  // Robot 1 leaves the door long before its previous 300 s.
  EXPECT_LT(static_cast<double>(out.trajectories[1].states.size()) * kDt, 100.0);
  Plan continuation;
  continuation.status = PlanStatus::Solved;
  continuation.dt = kDt;
  continuation.result = out.trajectories;
  const ValidationReport report = validatePlan(c.afterCommit, continuation);
  EXPECT_TRUE(report.valid()) << report.violations.front().message;
}

// Through replan(): a warm replan (no cold plan of all robots) that names robots 0 and 1 as
// replanned, validated from t0 and continuous with the previous plan over the commit horizon.
TEST(WarmResolution, TheReplanIsWarmAndNamesTheTouchedKeptRobot) {
  const Doorway d = doorway(3000);
  const ReplanInput input = newGoalForC(d);
  const Plan next = replan(d.instance, input, request());
  ASSERT_EQ(next.status, PlanStatus::Solved) << next.reason;
  EXPECT_EQ(next.stats.at("replan_warm"), 1.0);
  EXPECT_EQ(next.stats.at("warm_cipher"), 1.0);
  EXPECT_EQ(next.planner, "cipher");
  ASSERT_TRUE(next.continuation.has_value());
  EXPECT_EQ(next.continuation->replannedRobots, (std::vector<int>{0, 1}));
  const ContinuationProblem c = continuationOf(d.instance, input);
  const ValidationReport valid = validatePlan(c.fromT0, next);
  EXPECT_TRUE(valid.valid()) << valid.violations.front().message;
  const ValidationReport continues = validateContinuation(d.previous, next, input.t0, input.commit);
  EXPECT_TRUE(continues.valid()) << continues.violations.front().message;
  for (const std::size_t i : {2u, 3u}) {
    ASSERT_EQ(next.result[i].states.size(), std::max<std::size_t>(d.previous.result[i].states.size(), 11))
        << "robot " << i;
  }
  EXPECT_LT((next.result[0].states.back().head<2>() - Eigen::Vector2d(17.0, 8.0)).norm(), 0.1);
}

/// The door scene's two robots in a resolver: robot 0 planned through the door at top speed
/// (from (3, 5) to (17, 8), clear of robot 1's goal), robot 1 standing in it for `doorWait` steps.
struct DoorResolver {
  Problem problem;
  PlanningContext context = contextFor(20.0);
  PrioritizedSettings settings;
  RegionPlan regions;
  std::unique_ptr<ConflictResolver> resolver;
  Trajectory standing;
};

void setUp(DoorResolver& s, std::size_t doorWait) {
  s.problem.workspace.min = Eigen::Vector2d(0.0, 0.0);
  s.problem.workspace.max = Eigen::Vector2d(20.0, 10.0);
  s.problem.workspace.obstacles = {test::wall(9.5, 0.0, 10.5, 4.3), test::wall(9.5, 5.7, 10.5, 10.0)};
  s.problem.robots = {test::diskRobot(3, 5, 17, 8), test::diskRobot(10, 5, 15, 5)};
  s.settings.motion.dt = kDt;
  s.regions = planRegions(s.problem, RegionSettings{}, s.context);
  s.resolver = std::make_unique<ConflictResolver>(s.problem, s.context, s.settings, s.regions,
                                                  *s.regions.decomposition, ResolutionSettings{});
  const std::vector<Eigen::Vector2d> way{{3, 5}, {10, 5}, {17, 8}};
  s.resolver->setPlan(0, way, waitThenDrive(way, 0));
  s.standing = waitThenDrive({{10, 5}, {15, 5}}, doorWait);
  s.resolver->setPlan(1, {{10, 5}, {15, 5}}, s.standing);
}

// A fixed robot is never re-timed, re-routed or re-planned by phase 5: with robot 1 fixed in
// the door for 30 s, robot 0 waits for it; for 300 s, the conflict stays (it is not repaired by
// moving robot 1, as it is when robot 1 is not fixed).
TEST(WarmResolution, PhaseFiveNeverChangesAFixedRobot) {
  for (const std::size_t wait : {300u, 3000u}) {
    DoorResolver s;
    setUp(s, wait);
    s.resolver->setFixed(1);
    std::vector<Conflict> conflicts = s.resolver->findAll();
    ASSERT_FALSE(conflicts.empty());
    conflicts = s.resolver->resolve(std::move(conflicts), s.context.stop.withBudget(5.0));
    EXPECT_EQ(s.resolver->trajectories()[1].states, s.standing.states) << "wait " << wait;
    if (wait == 300u) {
      EXPECT_TRUE(conflicts.empty()) << "robot 0 can wait 30 s for robot 1";
    } else {
      EXPECT_FALSE(conflicts.empty()) << "only moving robot 1 repairs it";
    }
  }
  DoorResolver free;
  setUp(free, 3000);
  const auto left = free.resolver->resolve(free.resolver->findAll(), free.context.stop.withBudget(5.0));
  EXPECT_TRUE(left.empty());
  EXPECT_NE(free.resolver->trajectories()[1].states, free.standing.states);
}

// Second-order unicycles in motion (kino-cipher's plan of a shared rooms instance): a replan at
// a step where a robot drives on past the commit horizon, another robot (one at rest there if
// there is one) given a new goal. The CIPHER stage plans it and leaves every kept robot that is
// moving where the continuation starts exactly on its previous trajectory.
TEST(WarmResolution, KeptRobotsMovingWhereTheContinuationStartsAreNeverChanged) {
  const test::Fleet f = test::planned("rooms_70x70_second/seeds/8/1.yaml", "kino-cipher");
  const std::size_t n = f.instance.robots.size();
  const auto stateAt = [&f](std::size_t i, std::size_t k) {
    const Trajectory& t = f.plan.result[i];
    return t.states[std::min(k, t.states.size() - 1)];
  };
  std::size_t k0 = 30;
  int moving = -1;
  for (; k0 < 400 && moving < 0; ++k0) {
    for (std::size_t i = 0; i < n && moving < 0; ++i) {
      if (!atRest(*f.instance.robots[i].type, stateAt(i, k0 + 10))) moving = static_cast<int>(i);
    }
  }
  ASSERT_GE(moving, 0);
  --k0;
  int changed = (moving + 1) % static_cast<int>(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (static_cast<int>(i) != moving && atRest(*f.instance.robots[i].type, stateAt(i, k0 + 10))) {
      changed = static_cast<int>(i);
      break;
    }
  }
  ReplanInput input = test::inputFor(f, static_cast<double>(k0) * f.plan.dt);
  input.goals[changed] = f.instance.robots[static_cast<std::size_t>(changed)].start;
  std::vector<char> planned(n, 0);
  planned[static_cast<std::size_t>(changed)] = 1;
  const ContinuationProblem c = withLeadIn(continuationOf(f.instance, input), planned, f.plan.dt);
  const std::vector<char> fixed = movingKeptRobots(c, c.keepable);
  ASSERT_GE(std::count(fixed.begin(), fixed.end(), 1), 1);
  EXPECT_EQ(fixed[static_cast<std::size_t>(changed)], 0);

  PlanningContext context = contextFor(20.0);
  const PlannerOutput out =
      resolveWarm(c, c.keepable, test::replanRequest("kino-cipher"), true, f.plan.dt, context);
  ASSERT_EQ(out.status, PlanStatus::Solved) << out.reason;
  EXPECT_GE(out.stats.at("warm_cipher_fixed"), 1.0);
  for (std::size_t i = 0; i < n; ++i) {
    if (fixed[i] != 0) {
      EXPECT_EQ(out.trajectories[i].states, c.keptTails[i].states) << "robot " << i;
    }
  }
  Plan continuation;
  continuation.status = PlanStatus::Solved;
  continuation.dt = f.plan.dt;
  continuation.result = out.trajectories;
  ValidationOptions options;
  options.requireActions = true;
  const ValidationReport report = validatePlan(c.afterCommit, continuation, options);
  EXPECT_TRUE(report.valid()) << report.violations.front().message;
}

// A kept robot of a type with velocity states whose tail starts moving is fixed; one at rest is
// not; a robot being replanned never is.
TEST(WarmResolution, KeptRobotsThatStartMovingAreFixed) {
  ContinuationProblem c;
  Robot moving = test::restingRobot("unicycle_second_order_0", 1, 1, 5, 1);
  Robot resting = test::restingRobot("unicycle_second_order_0", 1, 3, 5, 3);
  c.afterCommit.robots = {moving, resting, moving};
  Eigen::VectorXd driving = moving.start;
  driving[3] = 0.2;  // v
  Trajectory tail;
  tail.states = {driving};
  c.keptTails = {tail, Trajectory{{resting.start}, {}}, tail};
  EXPECT_EQ(movingKeptRobots(c, {1, 1, 0}), (std::vector<char>{1, 0, 0}));
}

}  // namespace
}  // namespace cipher

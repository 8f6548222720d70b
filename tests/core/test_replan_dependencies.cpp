// Execution dependencies of replans (deriveReplanDependencies): the previous plan's dependencies
// from t0 on, with only the pairs the replan changed derived, are entry for entry the ones
// deriveDependencies derives from scratch, over many seeded replans (new goals, reported states,
// robots leaving and joining, replans of replans) of geometric and kinodynamic plans.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "cipher/execution/dependencies.hpp"
#include "cipher/geometry/geometry.hpp"
#include "cipher/replanning/fleet_change.hpp"
#include "cipher/replanning/replan.hpp"
#include "core/test_helpers.hpp"

namespace cipher {
namespace {

constexpr double kCommit = 1.0;

/// The plan the fleet follows: its instance (goals as replanned so far) and its dependencies.
struct Followed {
  Problem instance;
  Plan plan;
  ExecutionDependencies deps;
};

PlanRequest requestWith(const std::string& planner, std::uint64_t seed) {
  PlanRequest r;
  r.planner = planner;
  r.timeLimitS = 30.0;
  r.seed = seed;
  return r;
}

std::size_t stepsOf(const Plan& plan) {
  std::size_t steps = 0;
  for (const Trajectory& t : plan.result) steps = std::max(steps, t.states.size() - 1);
  return steps;
}

/// Steps t0 / dt of `plan` at which a replan may start: every robot with velocity states rests
/// at the end of the commit horizon (replanning starts from rest).
std::vector<std::size_t> replanSteps(const Problem& instance, const Plan& plan, std::size_t commitSteps) {
  std::vector<std::size_t> out;
  for (std::size_t k = 0; k <= stepsOf(plan); ++k) {
    bool rest = true;
    for (std::size_t i = 0; i < plan.result.size() && rest; ++i) {
      const auto& s = plan.result[i].states;
      const Eigen::VectorXd& end = s[std::min(k + commitSteps, s.size() - 1)];
      for (const int v : instance.robots[i].type->velocityIndices) rest = rest && std::abs(end[v]) <= 1e-3;
    }
    if (rest) out.push_back(k);
  }
  return out;
}

/// A goal for `robot` clear of obstacles and of every other robot's goal.
std::optional<Eigen::VectorXd> freeGoal(const Problem& instance, int robot,
                                        const std::map<int, Eigen::VectorXd>& goals, std::mt19937_64& rng) {
  const Robot& r = instance.robots[static_cast<std::size_t>(robot)];
  const double radius = r.radius();
  std::uniform_real_distribution<double> ux(instance.workspace.min.x() + radius,
                                            instance.workspace.max.x() - radius);
  std::uniform_real_distribution<double> uy(instance.workspace.min.y() + radius,
                                            instance.workspace.max.y() - radius);
  for (int draw = 0; draw < 2000; ++draw) {
    const Eigen::Vector2d p(ux(rng), uy(rng));
    if (!geometry::diskClearOfObstacles(p, radius + 0.05, instance.workspace)) continue;
    bool clear = true;
    for (std::size_t j = 0; j < instance.robots.size() && clear; ++j) {
      if (static_cast<int>(j) == robot) continue;
      const auto given = goals.find(static_cast<int>(j));
      const Eigen::Vector2d other =
          given != goals.end() ? given->second.head<2>() : instance.robots[j].goalPosition();
      clear = (p - other).norm() > radius + instance.robots[j].radius() + 0.1;
    }
    if (!clear) continue;
    Eigen::VectorXd goal = r.goal;
    goal.head<2>() = p;
    return goal;
  }
  return std::nullopt;
}

void expectSameDependencies(const ExecutionDependencies& incremental, const ExecutionDependencies& scratch,
                            const std::string& what) {
  ASSERT_EQ(incremental.dependencies.size(), scratch.dependencies.size()) << what;
  for (std::size_t k = 0; k < scratch.dependencies.size(); ++k) {
    const Dependency& a = incremental.dependencies[k];
    const Dependency& b = scratch.dependencies[k];
    ASSERT_TRUE(a == b) << what << ": entry " << k << " is [" << a.robot << ", " << a.step << ", " << a.after
                        << ", " << a.reached << "], from scratch [" << b.robot << ", " << b.step << ", "
                        << b.after << ", " << b.reached << "]";
  }
  ASSERT_TRUE(incremental.couplings == scratch.couplings) << what << ": couplings differ";
}

struct Family {
  const char* instance;
  const char* planner;
  int replans;
};

class ReplanDependencies : public ::testing::TestWithParam<Family> {};

// Seeded replans: 1-4 new goals, every third one also a robot reporting its state, every fourth
// one continuing the last replan instead of the first plan.
TEST_P(ReplanDependencies, EqualTheOnesDerivedFromScratch) {
  const Family family = GetParam();
  Followed first;
  first.instance = test::loadShared(family.instance);
  first.plan = runPlanner(first.instance, requestWith(family.planner, 1));
  ASSERT_EQ(first.plan.status, PlanStatus::Solved) << first.plan.reason;
  first.deps = deriveDependencies(first.instance, first.plan);
  const auto commitSteps = static_cast<std::size_t>(std::ceil(kCommit / first.plan.dt - 1e-6));
  Followed followed = first;
  std::mt19937_64 rng(std::hash<std::string>{}(family.instance));
  int compared = 0;
  int reused = 0;
  for (int trial = 0; trial < family.replans; ++trial) {
    const std::vector<std::size_t> steps = replanSteps(followed.instance, followed.plan, commitSteps);
    ASSERT_FALSE(steps.empty());
    const std::size_t step = steps[std::uniform_int_distribution<std::size_t>(0, steps.size() - 1)(rng)];
    ReplanInput input;
    input.previous = followed.plan;
    input.basedOn = "followed";
    input.t0 = static_cast<double>(step) * followed.plan.dt;
    input.commit = kCommit;
    std::vector<int> robots(followed.instance.robots.size());
    for (std::size_t i = 0; i < robots.size(); ++i) robots[i] = static_cast<int>(i);
    std::shuffle(robots.begin(), robots.end(), rng);
    for (int c = 0; c <= trial % 4 && c + 1 < static_cast<int>(robots.size()); ++c) {
      const int robot = robots[static_cast<std::size_t>(c)];
      if (auto goal = freeGoal(followed.instance, robot, input.goals, rng)) input.goals[robot] = *goal;
    }
    if (trial % 3 == 2) {
      // A robot reports where the plan says it is: it holds that state over the commit horizon.
      const auto robot = static_cast<std::size_t>(robots.back());
      const auto& s = followed.plan.result[robot].states;
      input.states[robots.back()] = s[std::min(step, s.size() - 1)];
    }
    Plan next;
    try {
      next = replan(followed.instance, input,
                    requestWith(family.planner, 2 + static_cast<std::uint64_t>(trial)));
    } catch (const InputError&) {
      continue;  // e.g. the reported robot would touch another one holding still
    }
    if (next.status != PlanStatus::Solved) continue;
    const ContinuationProblem c = continuationOf(followed.instance, input);
    const ExecutionDependencies scratch = deriveDependencies(c.fromT0, next);
    const ExecutionDependencies incremental = deriveReplanDependencies(
        c.fromT0, next, followed.plan, followed.deps, boundingRadii(followed.instance), c.firstStep);
    expectSameDependencies(incremental, scratch,
                           std::string(family.instance) + " replan " + std::to_string(trial) + " at step " +
                               std::to_string(step));
    if (HasFatalFailure()) return;
    ++compared;
    reused += next.continuation->replannedRobots.size() < next.result.size() ? 1 : 0;
    if (trial % 4 == 3) {
      followed = {c.fromT0, next, scratch};
    } else if (trial % 4 == 0) {
      followed = first;
    }
  }
  RecordProperty("compared", compared);
  RecordProperty("reused", reused);
  EXPECT_GE(compared, family.replans / 2) << "too few replans were made to compare";
  EXPECT_GE(reused, compared / 2) << "too few replans kept robots";
}

INSTANTIATE_TEST_SUITE_P(Families, ReplanDependencies,
                         ::testing::Values(Family{"rooms_70x70/seeds/16/1.yaml", "cipher", 24},
                                           Family{"high_clutter_70x70/seeds/32/1.yaml", "cipher", 16},
                                           Family{"open_70x70/seeds/32/2.yaml", "cipher", 16},
                                           Family{"boxes_70x70/seeds/16/1.yaml", "cipher", 12},
                                           Family{"rooms_70x70_second/seeds/16/1.yaml", "kino-cipher", 16},
                                           Family{"medium_clutter_70x70_double/seeds/16/1.yaml",
                                                  "kino-cipher", 16},
                                           Family{"open_70x70_car/seeds/2/1.yaml", "kino-cipher", 8}));

// Robots leave and join: the kept robots are renumbered (previousIndices), the added ones derived.
TEST(ReplanDependencies, EqualTheOnesDerivedFromScratchWhenTheFleetChanges) {
  const Problem instance = test::loadShared("rooms_70x70/seeds/16/1.yaml");
  const Plan plan = runPlanner(instance, requestWith("cipher", 1));
  ASSERT_EQ(plan.status, PlanStatus::Solved) << plan.reason;
  const ExecutionDependencies deps = deriveDependencies(instance, plan);
  std::mt19937_64 rng(7);
  const std::size_t steps = stepsOf(plan);
  int compared = 0;
  for (int trial = 0; trial < 12; ++trial) {
    ReplanInput input;
    input.previous = plan;
    input.basedOn = "previous";
    input.t0 = static_cast<double>(std::uniform_int_distribution<std::size_t>(0, steps)(rng)) * plan.dt;
    input.commit = kCommit;
    const auto first = static_cast<std::size_t>(std::llround(input.t0 / plan.dt));
    std::vector<int> robots(instance.robots.size());
    for (std::size_t i = 0; i < robots.size(); ++i) robots[i] = static_cast<int>(i);
    std::shuffle(robots.begin(), robots.end(), rng);
    // Robots a and b leave; one joins where a stands at t0, going to b's goal; c gets a new goal.
    FleetChange change;
    change.removed = {robots[0], robots[1]};
    if (trial % 2 == 0) {
      Robot joining = instance.robots[static_cast<std::size_t>(robots[0])];
      const auto& s = plan.result[static_cast<std::size_t>(robots[0])].states;
      joining.start = s[std::min(first, s.size() - 1)];
      joining.goal = instance.robots[static_cast<std::size_t>(robots[1])].goal;
      change.added.push_back(joining);
    }
    if (auto goal = freeGoal(instance, robots[2], {}, rng)) input.goals[robots[2]] = *goal;
    Plan next;
    try {
      next =
          replanFleet(instance, input, change, requestWith("cipher", 2 + static_cast<std::uint64_t>(trial)));
    } catch (const InputError&) {
      continue;
    }
    if (next.status != PlanStatus::Solved) continue;
    const ChangedFleet changed = applyFleetChange(instance, input, change);
    const std::vector<int> previous = previousIndices(*next.continuation, instance.robots.size());
    for (std::size_t old = 0; old < changed.newIndex.size(); ++old) {
      if (changed.newIndex[old] < 0) continue;
      EXPECT_EQ(previous[static_cast<std::size_t>(changed.newIndex[old])], static_cast<int>(old));
    }
    const ExecutionDependencies scratch = deriveDependencies(changed.instance, next);
    const ExecutionDependencies incremental = deriveReplanDependencies(
        changed.instance, next, plan, deps, boundingRadii(instance), first, previous);
    expectSameDependencies(incremental, scratch, "fleet change " + std::to_string(trial));
    if (HasFatalFailure()) return;
    ++compared;
  }
  RecordProperty("compared", compared);
  EXPECT_GE(compared, 8);
}

// Three disks (0.8 m wide) round a ring of radius 0.5 m, 0.3 rad a step, each close behind the
// next: at every step index each may go before the one behind it, but those orders wait in a
// circle, so all three are coupled. Robot 2's trajectory `third` (all three have `steps` steps).
std::pair<Problem, Plan> ring(std::size_t steps, const std::function<Eigen::Vector2d(std::size_t)>& third) {
  Problem problem = test::openProblem(20.0);
  Plan plan;
  plan.status = PlanStatus::Solved;
  plan.dt = 0.1;
  for (int i = 0; i < 3; ++i) {
    problem.robots.push_back(test::diskRobot(10.0, 10.0, 10.0, 10.0));
    Trajectory t;
    for (std::size_t k = 0; k <= steps; ++k) {
      const double a = 2.0 * M_PI * i / 3.0 + 0.3 * static_cast<double>(k);
      const Eigen::Vector2d p =
          i == 2 ? third(k) : Eigen::Vector2d(10.0 + 0.5 * std::cos(a), 10.0 + 0.5 * std::sin(a));
      t.states.emplace_back(Eigen::Vector3d(p.x(), p.y(), 0.0));
    }
    plan.result.push_back(t);
  }
  return {problem, plan};
}

Eigen::Vector2d onRing(std::size_t k) {
  const double a = 4.0 * M_PI / 3.0 + 0.3 * static_cast<double>(k);
  return {10.0 + 0.5 * std::cos(a), 10.0 + 0.5 * std::sin(a)};
}

/// t0 / dt of the replans of the ring.
constexpr std::size_t kFirst = 10;

bool coupled(const ExecutionDependencies& deps, int a, int b, std::size_t step) {
  return std::find(deps.couplings.begin(), deps.couplings.end(), Coupling{a, b, step}) !=
         deps.couplings.end();
}

bool ordered(const ExecutionDependencies& deps, int a, int b, std::size_t step) {
  return std::any_of(deps.dependencies.begin(), deps.dependencies.end(), [&](const Dependency& d) {
    return d.step == step && d.reached == step + 1 &&
           ((d.robot == a && d.after == b) || (d.robot == b && d.after == a));
  });
}

// Which pairs of steps with the same index are ordered and which coupled is not decided pair by
// pair: a replanned robot that leaves (or joins) a circle of followers turns the couplings of the
// kept robots in it into orders (or their orders into couplings), and those are found too.
TEST(ReplanDependencies, ARobotLeavingOrJoiningACircleOfFollowersChangesTheKeptPairs) {
  const auto [problem, circling] = ring(40, onRing);
  // Robot 2 leaves the ring at step 10, outwards.
  const auto leaving = [](std::size_t k) {
    const Eigen::Vector2d at = onRing(std::min<std::size_t>(k, kFirst) + kFirst);
    const double out = 0.3 * static_cast<double>(std::min<std::size_t>(k, 20));
    return Eigen::Vector2d(at + out * (at - Eigen::Vector2d(10.0, 10.0)).normalized());
  };
  Plan left = ring(30, leaving).second;
  for (int i = 0; i < 2; ++i) {
    auto& s = left.result[static_cast<std::size_t>(i)].states;
    s.assign(circling.result[static_cast<std::size_t>(i)].states.begin() + kFirst,
             circling.result[static_cast<std::size_t>(i)].states.end());
  }
  const ExecutionDependencies before = deriveDependencies(problem, circling);
  const ExecutionDependencies scratch = deriveDependencies(problem, left);
  ASSERT_TRUE(coupled(before, 0, 1, kFirst + 15));
  ASSERT_TRUE(ordered(scratch, 0, 1, 15));  // the kept pair, no longer in a circle
  expectSameDependencies(
      deriveReplanDependencies(problem, left, circling, before, boundingRadii(problem), kFirst), scratch,
      "robot 2 leaves the circle");

  // The other way round: robot 2 stands far off, then joins the ring (its new trajectory).
  const Plan apart = ring(40, [](std::size_t) { return Eigen::Vector2d(16.0, 16.0); }).second;
  Plan joined = circling;
  for (auto& t : joined.result) t.states.erase(t.states.begin(), t.states.begin() + kFirst);
  const ExecutionDependencies alone = deriveDependencies(problem, apart);
  const ExecutionDependencies together = deriveDependencies(problem, joined);
  ASSERT_TRUE(ordered(alone, 0, 1, kFirst + 5));
  ASSERT_TRUE(coupled(together, 0, 1, 5));
  expectSameDependencies(
      deriveReplanDependencies(problem, joined, apart, alone, boundingRadii(problem), kFirst), together,
      "robot 2 joins the circle");
}

// Robot 0 waits all along at x = 0, from step 11 on 0.9e-12 m further left: less than the still
// tolerance, so it is one run of waits on the segment of its first step. Robot 1 waits just
// within reach of x = 0 and just out of reach of where robot 0 is from step 11 on. Cut at t0 = step
// 11 the run lies on another segment, out of reach: the pair is derived again, not shifted.
TEST(ReplanDependencies, ARunOfWaitsAcrossT0IsCutOnItsOwnSegment) {
  Problem problem = test::openProblem(20.0);
  problem.robots = {test::diskRobot(5.0, 5.0, 5.0, 5.0), test::diskRobot(6.0, 5.0, 6.0, 5.0)};
  const double reach = 2.0 * problem.robots[0].radius() + 1e-9;
  Plan plan;
  plan.status = PlanStatus::Solved;
  plan.dt = 0.1;
  plan.result.resize(2);
  for (std::size_t k = 0; k <= 30; ++k) {
    plan.result[0].states.emplace_back(Eigen::Vector3d(k <= 10 ? 5.0 : 5.0 - 0.9e-12, 5.0, 0.0));
    plan.result[1].states.emplace_back(Eigen::Vector3d(5.0 + reach - 0.45e-12, 5.0, 0.0));
  }
  const ExecutionDependencies deps = deriveDependencies(problem, plan);
  ASSERT_FALSE(deps.couplings.empty());  // in reach all along
  for (const std::size_t first : {0, 5, 10, 11, 12, 20}) {
    Plan next = plan;
    for (auto& t : next.result)
      t.states.erase(t.states.begin(), t.states.begin() + static_cast<std::ptrdiff_t>(first));
    const ExecutionDependencies scratch = deriveDependencies(problem, next);
    EXPECT_EQ(scratch.couplings.empty(), first >= 11) << first;  // out of reach once the run starts later
    expectSameDependencies(deriveReplanDependencies(problem, next, plan, deps, boundingRadii(problem), first),
                           scratch, "from step " + std::to_string(first));
  }
}

// A plan that is not a continuation of the previous one at all (another plan, another seed): no
// robot is kept, the result is still the one from scratch; sizes that do not fit are refused.
TEST(ReplanDependencies, UnrelatedPlansAndSizesThatDoNotFit) {
  const Problem instance = test::loadShared("rooms_70x70/seeds/16/1.yaml");
  const Plan a = runPlanner(instance, requestWith("cipher", 1));
  const Plan b = runPlanner(instance, requestWith("pp-rg-rrt", 3));
  ASSERT_EQ(a.status, PlanStatus::Solved) << a.reason;
  ASSERT_EQ(b.status, PlanStatus::Solved) << b.reason;
  const ExecutionDependencies deps = deriveDependencies(instance, a);
  const std::vector<double> radii = boundingRadii(instance);
  for (const std::size_t first : {0, 5, 40}) {
    expectSameDependencies(deriveReplanDependencies(instance, b, a, deps, radii, first),
                           deriveDependencies(instance, b),
                           "unrelated plan from step " + std::to_string(first));
  }
  // The plan itself from step 0: every robot kept, the dependencies unchanged.
  expectSameDependencies(deriveReplanDependencies(instance, a, a, deps, radii, 0), deps, "the same plan");
  // Another radius for a robot: it is derived again, not taken from the previous dependencies.
  std::vector<double> other = radii;
  other[3] += 0.5;
  expectSameDependencies(deriveReplanDependencies(instance, a, a, deps, other, 0), deps, "another radius");
  EXPECT_THROW(deriveReplanDependencies(instance, a, a, deps, {1.0}, 0), std::invalid_argument);
  EXPECT_THROW(deriveReplanDependencies(instance, a, a, deps, radii, 0, {0, 1}), std::invalid_argument);
  std::vector<int> twice(instance.robots.size(), 0);
  EXPECT_THROW(deriveReplanDependencies(instance, a, a, deps, radii, 0, twice), std::invalid_argument);
}

}  // namespace
}  // namespace cipher

#pragma once

// What the replanning tests share: a fleet following a solved plan, and replan inputs of it.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "cipher/planning/run.hpp"
#include "cipher/replanning/replan.hpp"
#include "core/test_helpers.hpp"

namespace cipher::test {

/// An instance and the plan its robots follow.
struct Fleet {
  Problem instance;
  Plan plan;
};

/// A plan request of `planner` with a 30 s limit.
inline PlanRequest replanRequest(const std::string& planner = "cipher") {
  PlanRequest r;
  r.planner = planner;
  r.timeLimitS = 30.0;
  return r;
}

/// A solved plan of the shared instance `relative` by `planner` (checked).
inline Fleet planned(const std::string& relative, const std::string& planner = "cipher") {
  Fleet f;
  f.instance = loadShared(relative);
  f.plan = runPlanner(f.instance, replanRequest(planner));
  EXPECT_EQ(f.plan.status, PlanStatus::Solved) << f.plan.reason;
  return f;
}

/// A replan of `f`'s plan from `t0` with a commit horizon of `commit` seconds, nothing changed yet.
inline ReplanInput inputFor(const Fleet& f, double t0, double commit = 1.0) {
  ReplanInput input;
  input.previous = f.plan;
  input.basedOn = "previous.yaml";
  input.t0 = t0;
  input.commit = commit;
  return input;
}

/// `next` is valid from t0 (starts there, new goals; with actions if it has any) and keeps the
/// previous plan over the commit horizon (the reported robots exempt).
inline void expectContinues(const Problem& instance, const ReplanInput& input, const Plan& next) {
  ASSERT_EQ(next.status, PlanStatus::Solved) << next.reason;
  const ContinuationProblem c = continuationOf(instance, input);
  ValidationOptions options;
  options.requireActions = std::any_of(next.result.begin(), next.result.end(),
                                       [](const Trajectory& t) { return !t.actions.empty(); });
  const ValidationReport valid = validatePlan(c.fromT0, next, options);
  EXPECT_TRUE(valid.valid()) << valid.violations.front().message;
  std::vector<int> reported;
  for (const auto& entry : input.states) reported.push_back(entry.first);
  const ValidationReport kept = validateContinuation(input.previous, next, input.t0, input.commit, reported);
  EXPECT_TRUE(kept.valid()) << kept.violations.front().message;
}

// The doorway scene of the warm replan's CIPHER stage (test_warm_resolution.cpp).

constexpr double kDoorwayDt = 0.1;
constexpr double kDoorwaySpeed = 0.5;  // unicycle_first_order_0_sphere's top speed

/// Waits `waitSteps` steps at the first point, then drives along the polyline `points` at (just
/// under) top speed.
inline Trajectory waitThenDrive(const std::vector<Eigen::Vector2d>& points, std::size_t waitSteps) {
  Trajectory t;
  const Eigen::Vector2d& first = points.front();
  t.states.assign(waitSteps + 1, Eigen::Vector3d(first.x(), first.y(), 0.0));
  for (std::size_t s = 1; s < points.size(); ++s) {
    const Eigen::Vector2d from = points[s - 1];
    const Eigen::Vector2d to = points[s];
    const auto steps =
        static_cast<std::size_t>(std::ceil((to - from).norm() / (kDoorwaySpeed * kDoorwayDt * (1.0 - 1e-6))));
    for (std::size_t k = 1; k <= steps; ++k) {
      const Eigen::Vector2d p = from + (to - from) * (static_cast<double>(k) / static_cast<double>(steps));
      t.states.emplace_back(Eigen::Vector3d(p.x(), p.y(), 0.0));
    }
  }
  return t;
}

/// A 20 x 10 m workspace split by a wall at x = 9.5-10.5 with one door (y 4.3-5.7) that one
/// disk passes at a time. Robot 1 (K) stands in the door for `doorWait` steps and then drives
/// east to its goal; robot 0 (C) rests at (3, 5) in the west; robot 2 rests in the west corner
/// and robot 3 drives along the east side's south edge, far from the door.
struct Doorway {
  Problem instance;
  Plan previous;
};

inline Doorway doorway(std::size_t doorWait) {
  Doorway d;
  d.instance.workspace.min = Eigen::Vector2d(0.0, 0.0);
  d.instance.workspace.max = Eigen::Vector2d(20.0, 10.0);
  d.instance.workspace.obstacles = {test::wall(9.5, 0.0, 10.5, 4.3), test::wall(9.5, 5.7, 10.5, 10.0)};
  d.instance.robots = {test::diskRobot(3, 5, 3, 5), test::diskRobot(10, 5, 15, 5),
                       test::diskRobot(2, 1, 2, 1), test::diskRobot(15, 1, 18, 1)};
  d.previous.status = PlanStatus::Solved;
  d.previous.dt = kDoorwayDt;
  d.previous.result = {waitThenDrive({{3, 5}}, 0), waitThenDrive({{10, 5}, {15, 5}}, doorWait),
                       waitThenDrive({{2, 1}}, 0), waitThenDrive({{15, 1}, {18, 1}}, 0)};
  return d;
}

inline ReplanInput newGoalForC(const Doorway& d) {
  ReplanInput input;
  input.previous = d.previous;
  input.basedOn = "doorway";
  input.t0 = 0.0;
  input.commit = 1.0;
  input.goals[0] = Eigen::Vector3d(17.0, 8.0, 0.0);
  return input;
}

}  // namespace cipher::test

#pragma once

// What the replanning tests share: a fleet following a solved plan, and replan inputs of it.

#include <gtest/gtest.h>

#include <algorithm>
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

}  // namespace cipher::test

// The planner interface: stop conditions, declared parameters, the registry and runPlanner's
// guarantee that nothing invalid is reported as solved.

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <thread>

#include "cipher/planning/registry.hpp"
#include "cipher/planning/run.hpp"
#include "test_helpers.hpp"

namespace cipher {
namespace {

TEST(StopCondition, FiresAtTheDeadlineAndOnCancel) {
  CancelToken cancel;
  const StopCondition stop = StopCondition::after(0.05, cancel);
  EXPECT_FALSE(stop.shouldStop());
  std::this_thread::sleep_for(std::chrono::milliseconds(60));
  EXPECT_EQ(stop.reason(), StopReason::Deadline);

  const StopCondition later = StopCondition::after(60.0, cancel);
  EXPECT_FALSE(later.shouldStop());
  cancel.cancel();
  EXPECT_EQ(later.reason(), StopReason::Cancelled);
}

TEST(StopCondition, BudgetNeverExtendsTheDeadline) {
  const StopCondition stop = StopCondition::after(1.0);
  EXPECT_LE(stop.withBudget(100.0).deadline(), stop.deadline());
  EXPECT_LT(stop.withBudget(0.1).secondsLeft(), 0.2);
}

TEST(Parameters, SetFromStringsWithinTheirRange) {
  double clearance = 0.02;
  int restarts = 3;
  bool simplify = true;
  ParameterSet params;
  params.declare("clearance", clearance, 0.0, 1.0, "m");
  params.declare("restarts", restarts, 0, 10, "count");
  params.declare("simplify", simplify, "flag");
  params.setAll({{"clearance", "0.5"}, {"restarts", "7"}, {"simplify", "false"}});
  EXPECT_DOUBLE_EQ(clearance, 0.5);
  EXPECT_EQ(restarts, 7);
  EXPECT_FALSE(simplify);
  EXPECT_EQ(params.specs().front().defaultValue, "0.02");

  for (const auto& [name, value] : std::vector<std::pair<std::string, std::string>>{{"clearance", "2"},
                                                                                    {"clearance", "abc"},
                                                                                    {"restarts", "2.5"},
                                                                                    {"simplify", "maybe"},
                                                                                    {"nope", "1"}}) {
    try {
      params.set(name, value);
      FAIL() << name << "=" << value << " accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.code(), InputErrorCode::InvalidOption);
      EXPECT_EQ(e.field(), name);
    }
  }
  EXPECT_DOUBLE_EQ(clearance, 0.5);  // a rejected value leaves the parameter alone
}

TEST(Registry, KnowsTheBaselinesAndNamesUnknownPlanners) {
  const PlannerRegistry& registry = PlannerRegistry::builtin();
  EXPECT_TRUE(registry.contains("decoupled-rrt"));
  EXPECT_TRUE(registry.contains("coupled-rrt"));
  EXPECT_EQ(registry.create("coupled-rrt")->name(), "coupled-rrt");
  try {
    registry.create("rrt-sharp");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.code(), InputErrorCode::UnknownPlanner);
    EXPECT_NE(std::string(e.what()).find("rrt-sharp"), std::string::npos);
  }
}

// Claims success with a plan that teleports every robot to its goal.
class LyingPlanner : public Planner {
 public:
  std::string name() const override { return "liar"; }
  PlannerOutput solve(const Problem& problem, const PlanningContext& /*context*/) override {
    PlannerOutput out;
    out.status = PlanStatus::Solved;
    for (const Robot& r : problem.robots) out.trajectories.push_back({{r.start, r.goal}, {}});
    return out;
  }
};

// Throws from solve(), as a buggy plug-in might.
class ThrowingPlanner : public Planner {
 public:
  std::string name() const override { return "thrower"; }
  PlannerOutput solve(const Problem& /*problem*/, const PlanningContext& /*context*/) override {
    throw std::runtime_error("boom");
  }
};

// Hands over to the planner "inner" of whatever registry it runs from, as CIPHER's fallbacks do.
class HandingOverPlanner : public Planner {
 public:
  HandingOverPlanner() {
    params_.declare("clearance", clearance_, 0.0, 1.0, "shared with inner");
    params_.declare("outer_only", outerOnly_, 0, 10, "not declared by inner");
  }
  std::string name() const override { return "outer"; }
  PlannerOutput solve(const Problem& problem, const PlanningContext& context) override {
    EXPECT_EQ(context.createPlanner("missing"), nullptr);
    std::unique_ptr<Planner> inner = context.createPlanner("inner");
    if (!inner) {
      PlannerOutput out;
      out.reason = "no inner planner";
      return out;
    }
    return inner->solve(problem, context);
  }

 private:
  double clearance_ = 0.0;
  int outerOnly_ = 0;
};

// Reports the clearance and goal tolerance it was configured with.
class ReportingPlanner : public Planner {
 public:
  ReportingPlanner() {
    params_.declare("clearance", clearance_, 0.0, 1.0, "shared with outer");
    params_.declare("goal_tolerance", goalTolerance_, 0.0, 10.0, "from the request");
  }
  std::string name() const override { return "inner"; }
  PlannerOutput solve(const Problem& /*problem*/, const PlanningContext& /*context*/) override {
    PlannerOutput out;
    out.reason = fmt::format("inner: clearance {}, goal tolerance {}", clearance_, goalTolerance_);
    return out;
  }

 private:
  double clearance_ = 0.0;
  double goalTolerance_ = 0.0;
};

TEST(RunPlanner, APlannerHandsOverToThePlannersOfItsOwnRegistryConfiguredForTheRequest) {
  Problem problem = test::openProblem(10.0);
  problem.robots = {test::diskRobot(1.0, 1.0, 9.0, 9.0)};
  PlanRequest request;
  request.planner = "outer";
  request.goalTolerance = 0.25;
  request.options = {{"clearance", "0.3"}, {"outer_only", "2"}};
  PlannerRegistry registry;
  registry.add("outer", "test", [] { return std::make_unique<HandingOverPlanner>(); });
  const Plan alone = runPlanner(problem, request, registry);
  EXPECT_EQ(alone.status, PlanStatus::Failed);
  EXPECT_EQ(alone.reason, "no inner planner");
  // The inner planner takes the request's option it declares (not outer_only, which it would
  // refuse) and the request's goal tolerance.
  registry.add("inner", "test", [] { return std::make_unique<ReportingPlanner>(); });
  const Plan handedOver = runPlanner(problem, request, registry);
  EXPECT_EQ(handedOver.status, PlanStatus::Failed);
  EXPECT_EQ(handedOver.reason, "inner: clearance 0.3, goal tolerance 0.25");
}

TEST(RunPlanner, NeverReportsAnInvalidPlanAsSolved) {
  PlannerRegistry registry;
  registry.add("liar", "test", [] { return std::make_unique<LyingPlanner>(); });
  Problem problem = test::openProblem(10.0);
  problem.robots = {test::diskRobot(1.0, 1.0, 9.0, 9.0)};
  PlanRequest request;
  request.planner = "liar";
  const Plan plan = runPlanner(problem, request, registry);
  EXPECT_EQ(plan.status, PlanStatus::Failed);
  EXPECT_TRUE(plan.result.empty());
  EXPECT_NE(plan.reason.find("validator"), std::string::npos) << plan.reason;
  EXPECT_NE(plan.reason.find("robot 0"), std::string::npos) << plan.reason;
}

TEST(RunPlanner, TurnsAPlannerExceptionIntoAFailedPlan) {
  PlannerRegistry registry;
  registry.add("thrower", "test", [] { return std::make_unique<ThrowingPlanner>(); });
  Problem problem = test::openProblem(10.0);
  problem.robots = {test::diskRobot(1.0, 1.0, 9.0, 9.0)};
  PlanRequest request;
  request.planner = "thrower";
  const Plan plan = runPlanner(problem, request, registry);
  EXPECT_EQ(plan.status, PlanStatus::Failed);
  EXPECT_NE(plan.reason.find("boom"), std::string::npos);
}

TEST(RunPlanner, RejectsBadRequestsBeforePlanning) {
  Problem problem = test::openProblem(10.0);
  problem.robots = {test::diskRobot(1.0, 1.0, 9.0, 9.0)};
  PlanRequest request;
  request.options = {{"clearance", "-1"}};
  EXPECT_THROW(runPlanner(problem, request), InputError);
  request.options.clear();
  request.timeLimitS = 0.0;
  try {
    runPlanner(problem, request);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "time_limit_s");
  }
  request.timeLimitS = 1.0;
  problem.robots.push_back(test::diskRobot(1.2, 1.2, 5.0, 5.0));  // overlaps robot 0's start
  try {
    runPlanner(problem, request);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.code(), InputErrorCode::StartsOverlap);
    EXPECT_EQ(e.robot(), 1);
  }
}

}  // namespace
}  // namespace cipher

#include "replan_command.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <spdlog/spdlog.h>

#include <unistd.h>

#include "cipher/io/instance_io.hpp"
#include "cipher/io/plan_io.hpp"
#include "cipher/io/replan_io.hpp"
#include "cipher/planning/admission.hpp"
#include "cli_common.hpp"

namespace cipher::cli {

ReplanInput replanInput(const Problem& instance, const std::string& previous, double t0, double commit,
                        const std::string& goals, const std::string& states) {
  ReplanInput input;
  input.previous = loadPlan(previous);
  input.basedOn = previous;
  input.t0 = t0;
  input.commit = commit;
  if (!goals.empty()) input.goals = loadGoalChanges(goals, instance);
  if (!states.empty()) input.states = loadReportedStates(states, instance);
  return input;
}

CLI::App* addReplanCommand(CLI::App& app, ReplanArgs& args) {
  CLI::App* replan = app.add_subcommand(
      "replan", "Replan a plan the robots are following, from a time on it (new goals, reported states)");
  replan->add_option("previous", args.previous, "the plan file being followed")->required();
  replan->add_option("--instance", args.instance, "the instance file the previous plan solves")->required();
  replan->add_option("--at", args.at, "t0: seconds on the previous plan the new plan starts at (on a step)")
      ->required();
  replan->add_option("--commit", args.commit, "h: seconds from t0 every robot keeps its old trajectory")
      ->capture_default_str();
  replan->add_option("--goals", args.goals, "new goals: goals: [{robot: 3, goal: [x, y, yaw]}, ...]");
  replan->add_option(
      "--states", args.states,
      "reported states at t0 of robots off their plan: states: [{robot: 5, state: [...]}, ...]");
  replan->add_option("-o,--output", args.output, "plan file to write")->capture_default_str();
  replan->add_option("--planner", args.planner, "planner of a cold replan (default: the previous plan's)");
  replan->add_option("--time-limit", args.timeLimit, "seconds before replanning gives up")
      ->capture_default_str();
  replan->add_option("--seed", args.seed, "random seed; the same seed gives the same plan")
      ->capture_default_str();
  replan->add_option("--option", args.options, "planner parameter NAME=VALUE (repeatable)");
  replan
      ->add_option("--goal-tolerance", args.goalTolerance, "final position within this of the goal (m, > 0)")
      ->capture_default_str();
  replan->add_flag("--local", args.local, "replan in this process (replanning through a server: not yet)");
  replan->add_flag("-q,--quiet", args.quiet, "no progress lines");
  replan->footer(
      "The new plan's time 0 is t0 of the previous plan; it records based_on, replanned_robots and\n"
      "reported_robots (docs/FORMATS.md, \"Replanned plans\").\n"
      "Exit codes: 0 solved (valid plan written), 1 not solved (plan file with status and reason),\n"
      "2 bad input (the message names the file, robot and field).");
  return replan;
}

int runReplan(const ReplanArgs& args) {
  if (!args.local) {
    throw InputError(
        InputErrorCode::InvalidOption, "--local", -1,
        "replanning through a DDS server is not supported yet: add --local to replan in this process");
  }
  const Problem instance = loadInstance(args.instance);
  const ReplanInput input =
      replanInput(instance, args.previous, args.at, args.commit, args.goals, args.states);
  PlanRequest request;
  request.planner = args.planner.empty() ? input.previous.planner : args.planner;
  request.timeLimitS = args.timeLimit;
  request.seed = args.seed;
  request.goalTolerance = args.goalTolerance;
  setPlannerOptions(request, args.options);
  ProgressDisplay observer(isatty(STDERR_FILENO) != 0);
  Plan plan = replan(instance, input, request, args.quiet ? nullptr : &observer, interruptToken());
  observer.finish();
  addDependencies(instance, plan, false);
  writePlan(plan, args.output);
  fmt::print("status: {}\n", toString(plan.status));
  if (!plan.reason.empty()) fmt::print("reason: {}\n", plan.reason);
  fmt::print("planner: {}\nplanning_time_s: {:.3f}\n", plan.planner, plan.planningTimeS);
  if (plan.continuation) {
    fmt::print("replanned_robots: [{}]\n", fmt::join(plan.continuation->replannedRobots, ", "));
    fmt::print("warm: {}\n",
               plan.stats.count("replan_warm") != 0 && plan.stats.at("replan_warm") > 0 ? "yes" : "no");
  }
  if (plan.status == PlanStatus::Solved)
    fmt::print("makespan_s: {:.1f}\nsum_of_costs: {:.2f}\n", plan.makespan(), plan.sumOfCosts());
  fmt::print("plan: {}\n", args.output);
  return plan.status == PlanStatus::Solved ? kSolved : kNotSolved;
}

void addContinuesOptions(CLI::App& validate, ContinuesArgs& args) {
  validate.add_option("--continues", args.previous,
                      "the plan this one replans: check it against the instance from t0 (starts at t0, new "
                      "goals) and that it keeps the previous plan over the commit horizon");
  validate.add_option("--from", args.from, "t0 of --continues (s)")->capture_default_str();
  validate.add_option("--commit", args.commit, "h of --continues (s)")->capture_default_str();
  validate.add_option("--goals", args.goals, "the new goals of the replan (--continues)");
  validate.add_option("--states", args.states, "the reported states of the replan (--continues)");
}

}  // namespace cipher::cli

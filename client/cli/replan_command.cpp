#include "replan_command.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <spdlog/spdlog.h>

#include <unistd.h>

#include <algorithm>
#include <fstream>

#include "cipher/io/instance_io.hpp"
#include "cipher/io/plan_io.hpp"
#include "cipher/io/replan_io.hpp"
#include "cipher/planning/admission.hpp"
#include "cipher/validate/validate.hpp"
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

Continued continuedFor(const Problem& instance, const ContinuesArgs& args) {
  const ReplanInput input =
      replanInput(instance, args.previous, args.from, args.commit, args.goals, args.states);
  return checkReplan(instance, input,
                     args.fleet.empty() ? FleetChange{} : loadFleetChange(args.fleet, instance));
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
  replan->add_option(
      "--fleet", args.fleet,
      "robots leaving and joining at t0: remove: [2, 5], add: [{type: T, start: [...], goal: [...]}]");
  replan->add_option("-o,--output", args.output, "plan file to write")->capture_default_str();
  replan->add_option(
      "--instance-out", args.instanceOut,
      "also write the instance the new plan solves (starts at t0, its goals; the fleet changed)");
  replan->add_option("--planner", args.planner, "planner of a cold replan (default: the previous plan's)");
  replan->add_option("--time-limit", args.timeLimit, "seconds before replanning gives up")
      ->capture_default_str();
  replan->add_option("--seed", args.seed, "random seed; the same seed gives the same plan")
      ->capture_default_str();
  replan->add_option("--option", args.options, "planner parameter NAME=VALUE (repeatable)");
  replan
      ->add_option("--goal-tolerance", args.goalTolerance, "final position within this of the goal (m, > 0)")
      ->capture_default_str();
  replan->add_flag("--local", args.local, "replan in this process instead of on a DDS server");
  replan->add_flag("-q,--quiet", args.quiet, "no progress lines");
  replan->add_flag("--no-dependencies", args.noDependencies, "leave the execution dependencies out");
  replan->add_option("--domain", args.domain, "DDS domain id")->capture_default_str();
  replan->add_option("--server", args.server,
                     "server id (default: the server that made the previous plan, its plan file's `server`)");
  replan->add_option("--server-timeout", args.serverTimeout, "seconds to find a server")
      ->capture_default_str();
  replan->add_option("--profiles", args.profiles, "Fast DDS XML profiles file");
  replan->add_flag("--shm", args.shm, "shared memory + UDP transports (default: UDP only)");
  replan->add_flag("--udp", "UDP only: the default (kept for scripts)");
  replan->add_option("--security", securityDir(), "DDS-Security identity folder (docs/SECURITY.md)");
  replan->add_flag(
      "--send-plan", args.sendPlan,
      "send the previous plan in full (default: by its plan_id when the server that made it keeps it)");
  replan->footer(
      "The new plan's time 0 is t0 of the previous plan; it records based_on, replanned_robots and\n"
      "reported_robots (docs/FORMATS.md, \"Replanned plans\"). Through a server, a previous plan that\n"
      "a server made (plan_id, server in its file) is named by its id; others are sent in full.\n"
      "Exit codes: 0 solved (valid plan written), 1 not solved (plan file with status and reason),\n"
      "2 bad input (the message names the file, robot and field).");
  return replan;
}

namespace {

void writeInstanceOut(const ReplanArgs& args, const Continued& c) {
  if (args.instanceOut.empty()) return;
  std::ofstream out(args.instanceOut);
  out << formatInstance(c.fromT0);
  if (!out) {
    throw InputError(InputErrorCode::FileNotFound, "--instance-out", -1, "cannot write the file",
                     args.instanceOut);
  }
  fmt::print("instance: {}\n", args.instanceOut);
}

void printReplan(const Plan& plan, const std::string& output) {
  fmt::print("status: {}\n", toString(plan.status));
  if (!plan.reason.empty()) fmt::print("reason: {}\n", plan.reason);
  fmt::print("planner: {}\nplanning_time_s: {:.3f}\n", plan.planner, plan.planningTimeS);
  if (plan.continuation) {
    fmt::print("based_on: {}\n", plan.continuation->basedOn);
    fmt::print("replanned_robots: [{}]\n", fmt::join(plan.continuation->replannedRobots, ", "));
    if (!plan.continuation->removedRobots.empty())
      fmt::print("removed_robots: [{}]\n", fmt::join(plan.continuation->removedRobots, ", "));
    if (!plan.continuation->addedRobots.empty())
      fmt::print("added_robots: [{}]\n", fmt::join(plan.continuation->addedRobots, ", "));
    fmt::print("warm: {}\n",
               plan.stats.count("replan_warm") != 0 && plan.stats.at("replan_warm") > 0 ? "yes" : "no");
  }
  if (plan.status == PlanStatus::Solved)
    fmt::print("makespan_s: {:.1f}\nsum_of_costs: {:.2f}\n", plan.makespan(), plan.sumOfCosts());
  fmt::print("plan: {}\n", output);
}

// A replan received from a server, checked here as the server checked it: valid from t0 against
// the instance with the new starts and goals, and continuing the previous plan over the commit
// horizon. A plan that fails is not written as solved.
void checkReceived(const Continued& c, const PlanRequest& request, Plan& plan) {
  if (plan.status != PlanStatus::Solved) return;
  ValidationOptions options;
  options.goalTolerance = request.goalTolerance;
  ValidationReport report = validatePlan(c.fromT0, plan, options);
  if (report.valid())
    report = validateContinuation(c.input.previous, plan, c.input.t0, c.input.commit, c.reported);
  if (!report.valid()) {
    plan.status = PlanStatus::Failed;
    plan.reason = "replan received from the server fails validation: " + report.violations.front().message;
    plan.result.clear();
    plan.execution.reset();
  }
}

// `cipher replan` through a DDS server: the previous plan by id on the server that made it, or
// in full; live progress, Ctrl-C cancels.
int runRemoteReplan(const ReplanArgs& args, const Problem& instance, const ReplanInput& input,
                    const FleetChange& change, const PlanRequest& request) {
  const auto client = connect(clientOptions(args.domain, args.profiles, args.shm));
  if (!client) return kTransport;
  client::ReplanGoal goal;
  goal.input = input;
  goal.change = change;
  std::string server = args.server;
  if (!args.sendPlan && !input.previous.planId.empty() && !input.previous.server.empty() &&
      (server.empty() || server == input.previous.server)) {
    goal.basedOn = input.previous.planId;
    server = input.previous.server;
  }
  client::GoalOptions options = goalOptions(server, args.serverTimeout);
  options.withoutDependencies = args.noDependencies;
  ProgressDisplay observer(isatty(STDERR_FILENO) != 0);
  client::ProgressCallback progress;
  if (!args.quiet) {
    progress = [&observer](const ProgressEvent& e, unsigned long long, double) { observer.onEvent(e); };
  }
  spdlog::info("replanning from t0 = {} s of {} ({}) on a server of DDS domain {}", input.t0, args.previous,
               goal.basedOn.empty() ? "sent in full" : "plan " + goal.basedOn + " kept by server " + server,
               args.domain);
  const client::GoalHandle handle = client->sendReplan(instance, goal, request, progress, options);
  const client::GoalResult result = awaitGoal(handle);
  observer.finish();
  if (const auto exit = exitOfUnanswered(result, args.previous, args.domain)) return *exit;
  Plan plan = result.plan;
  const Continued c = checkReplan(instance, input, change);
  checkReceived(c, request, plan);
  plan.planId = result.goalId;
  plan.server = result.serverId;
  addDependencies(c.fromT0, plan, args.noDependencies);
  writePlan(plan, args.output);
  writeInstanceOut(args, c);
  fmt::print("goal: {}\nserver: {}\n", result.goalId, result.serverId);
  printReplan(plan, args.output);
  fmt::print("round_trip_s: {:.3f}\n", result.roundTripS);
  return plan.status == PlanStatus::Solved ? kSolved : kNotSolved;
}

}  // namespace

int runReplan(const ReplanArgs& args) {
  const Problem instance = loadInstance(args.instance);
  const ReplanInput input =
      replanInput(instance, args.previous, args.at, args.commit, args.goals, args.states);
  PlanRequest request;
  request.planner = args.planner.empty() ? input.previous.planner : args.planner;
  request.timeLimitS = args.timeLimit;
  request.seed = args.seed;
  request.goalTolerance = args.goalTolerance;
  setPlannerOptions(request, args.options);
  const FleetChange change = args.fleet.empty() ? FleetChange{} : loadFleetChange(args.fleet, instance);
  if (!args.local) return runRemoteReplan(args, instance, input, change, request);
  const Continued c = checkReplan(instance, input, change);  // bad input named before planning
  ProgressDisplay observer(isatty(STDERR_FILENO) != 0);
  Plan plan =
      replanFleet(instance, input, change, request, args.quiet ? nullptr : &observer, interruptToken());
  observer.finish();
  addDependencies(c.fromT0, plan, args.noDependencies);
  writePlan(plan, args.output);
  writeInstanceOut(args, c);
  printReplan(plan, args.output);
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
  validate.add_option("--fleet", args.fleet, "the robots the replan removed and added (--continues)");
}

}  // namespace cipher::cli

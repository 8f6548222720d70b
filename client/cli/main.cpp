// `cipher`: plan, validate and render multi-robot plans from the command line.

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <mutex>
#include <optional>
#include <thread>

#include "cipher/client/client.hpp"
#include "cipher/io/instance_io.hpp"
#include "cipher/io/plan_io.hpp"
#include "cipher/model/robot_types.hpp"
#include "cipher/planning/admission.hpp"
#include "cipher/planning/registry.hpp"
#include "cipher/planning/run.hpp"
#include "cipher/protocol/convert.hpp"
#include "cipher/render/svg.hpp"
#include "cipher/validate/validate.hpp"
#include "cli_common.hpp"
#include "export_command.hpp"
#include "replan_command.hpp"

namespace {

using namespace cipher::cli;

extern "C" void onInterrupt(int /*signal*/) {
  interruptToken().cancel();
}

double straightLineSum(const cipher::Problem& problem) {
  double sum = 0.0;
  for (const auto& r : problem.robots) sum += (r.goalPosition() - r.startPosition()).norm();
  return sum;
}

void writeSvg(const cipher::Problem& problem, const cipher::Plan* plan, const std::string& path) {
  std::ofstream out(path);
  if (!out)
    throw cipher::InputError(cipher::InputErrorCode::FileNotFound, "", -1, "cannot write picture", path);
  out << cipher::renderSvg(problem, plan);
}

// --goal-tolerance: a positive, finite distance (m).
void checkGoalToleranceFlag(double value) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    throw cipher::InputError(
        cipher::InputErrorCode::InvalidValue, "--goal-tolerance", -1,
        fmt::format("the goal tolerance must be a positive distance in metres, got {}", value));
  }
}

// --yaw-tolerance: a finite angle >= 0 (rad); leave the flag out for a free final heading.
void checkYawToleranceFlag(double value) {
  if (!(value >= 0.0) || !std::isfinite(value)) {
    throw cipher::InputError(
        cipher::InputErrorCode::InvalidValue, "--yaw-tolerance", -1,
        fmt::format("the yaw tolerance must be an angle >= 0 in radians (leave the flag out for a free "
                    "final heading), got {}",
                    value));
  }
}

// A yaw tolerance only constrains robots whose type has a yaw; say so when none has. Returns
// whether some robot has one.
bool warnIfNoYaw(const cipher::Problem& problem) {
  const bool anyYaw = std::any_of(problem.robots.begin(), problem.robots.end(), [](const cipher::Robot& r) {
    return r.type != nullptr && r.type->yawIndex >= 0;
  });
  if (!anyYaw) spdlog::warn("--yaw-tolerance: no robot of this instance has a yaw; it has no effect");
  return anyYaw;
}

// Only planners with a `goal_yaw` parameter turn to the goal heading (a request with a yaw
// tolerance goes to the kino- counterpart where there is one); any other's plan is checked
// against the yaw tolerance all the same, and then usually fails. Say so before planning.
void warnIfPlannerIgnoresYaw(const cipher::Problem& problem, const std::string& requested) {
  const cipher::PlannerRegistry& registry = cipher::PlannerRegistry::builtin();
  const std::string name = cipher::plannerFor(problem, requested, registry, true);
  if (!registry.contains(name) || registry.create(name)->params().has("goal_yaw")) return;
  spdlog::warn(
      "--yaw-tolerance: planner {} does not turn to the goal heading, so its plan will likely fail the yaw "
      "check; a kinodynamic planner does (e.g. --planner kino-{})",
      name, name);
}

struct PlanArgs {
  std::string instance;
  std::string output = "plan.yaml";
  std::string svg;
  std::string planner = "cipher";
  double timeLimit = 60.0;
  std::uint64_t seed = 1;
  std::vector<std::string> options;
  double goalTolerance = 0.1;  // m
  double yawTolerance = 0.0;   // rad; used only when yawGiven
  bool yawGiven = false;       // --yaw-tolerance given; otherwise the final heading is free
  bool local = false;
  bool quiet = false;
  int domain = 0;
  std::string server;           // server id; empty: the least loaded
  double serverTimeout = 5.0;   // seconds to find a server
  std::string profiles;         // Fast DDS XML profiles
  bool shm = false;             // shared memory + UDP instead of UDP only
  bool noDependencies = false;  // leave the execution dependencies out of the plan file
};

struct ValidateArgs {
  std::string instance;
  std::string plan;
  ContinuesArgs continues;
  double goalTolerance = 0.1;  // m
  double yawTolerance = 0.0;   // rad; used only when --yaw-tolerance is given
};

struct RenderArgs {
  std::string instance;
  std::string plan;  // optional
  std::string output;
};

// The DDS settings of status and cancel (one set: only one subcommand runs).
struct DdsArgs {
  int domain = 0;
  double wait = 2.0;  // seconds
  std::string profiles;
  bool shm = false;
};

struct CancelArgs {
  std::string goal;
  std::string server;  // empty: ask every server
};

void printSummary(const cipher::Problem& problem, const cipher::Plan& plan, const PlanArgs& args) {
  fmt::print("status: {}\n", cipher::toString(plan.status));
  fmt::print("planner: {}\n", plan.planner);
  fmt::print("robots: {}\n", problem.robots.size());
  fmt::print("planning_time_s: {:.3f}\n", plan.planningTimeS);
  if (plan.status == cipher::PlanStatus::Solved) {
    const double lower = straightLineSum(problem);
    fmt::print("makespan_s: {:.1f}\n", plan.makespan());
    fmt::print("sum_of_costs: {:.2f}\n", plan.sumOfCosts());
    fmt::print("cost_ratio: {:.3f}\n", lower > 0.0 ? plan.sumOfCosts() / lower : 1.0);
    fmt::print("validated: yes\n");
  } else {
    fmt::print("reason: {}\n", plan.reason);
  }
  fmt::print("plan: {}\n", args.output);
  if (!args.svg.empty()) fmt::print("svg: {}\n", args.svg);
}

// `cipher plan` through a DDS server: live progress, Ctrl-C cancels the goal on the server.
int runRemotePlan(const cipher::Problem& problem, const cipher::PlanRequest& request, const PlanArgs& args) {
  std::signal(SIGINT, onInterrupt);
  std::signal(SIGTERM, onInterrupt);
  const auto client = connect(clientOptions(args.domain, args.profiles, args.shm));
  if (!client) return kTransport;
  ProgressDisplay observer(isatty(fileno(stderr)) != 0);
  cipher::client::GoalOptions options = goalOptions(args.server, args.serverTimeout);
  cipher::client::ProgressCallback progress;
  if (!args.quiet) {
    progress = [&observer](const cipher::ProgressEvent& e, unsigned long long, double) {
      observer.onEvent(e);
    };
  }
  spdlog::info("planning {} robots with {} on a server of DDS domain {} (time limit {} s, seed {})",
               problem.robots.size(), request.planner, args.domain, request.timeLimitS, request.seed);
  options.withoutDependencies = args.noDependencies;
  const cipher::client::GoalHandle handle = client->sendGoal(problem, request, progress, options);
  if (!handle.serverId().empty())
    spdlog::info("goal {} sent to server {}", handle.goalId(), handle.serverId());
  const cipher::client::GoalResult result = awaitGoal(handle);
  observer.finish();
  if (const auto exit = exitOfUnanswered(result, args.instance, args.domain)) return *exit;
  cipher::Plan plan = result.plan;
  if (plan.status == cipher::PlanStatus::Solved) {
    // The server validated it; check again here so a corrupted transfer can never pass as solved.
    // Same tolerances as the request (the server validated with those).
    cipher::ValidationOptions vopts;
    vopts.goalTolerance = request.goalTolerance;
    vopts.yawTolerance = request.yawTolerance;
    const cipher::ValidationReport report = cipher::validatePlan(problem, plan, vopts);
    if (!report.valid()) {
      plan.status = cipher::PlanStatus::Failed;
      plan.reason = "plan received from the server fails validation: " + report.violations.front().message;
      plan.result.clear();
    }
  }
  plan.planId = result.goalId;
  plan.server = result.serverId;
  addDependencies(problem, plan, args.noDependencies);
  cipher::writePlan(plan, args.output);
  if (!args.svg.empty()) writeSvg(problem, &plan, args.svg);
  fmt::print("goal: {}\n", result.goalId);
  fmt::print("server: {}\n", result.serverId);
  if (!result.resubmittedFrom.empty()) {
    fmt::print("resubmitted_from: [{}]\n", fmt::join(result.resubmittedFrom, ", "));
  }
  printSummary(problem, plan, args);
  fmt::print("round_trip_s: {:.3f}\n", result.roundTripS);
  return plan.status == cipher::PlanStatus::Solved ? kSolved : kNotSolved;
}

int runStatus(int domain, double wait, const std::string& profiles, bool shm) {
  const auto client = connect(clientOptions(domain, profiles, shm));
  if (!client) return kTransport;
  client->waitForServers(std::chrono::milliseconds(static_cast<long long>(wait * 1000.0)));
  // Give servers that appear together a moment to be seen together.
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  const auto servers = client->servers();
  if (servers.empty()) {
    spdlog::error("no Cipher server on DDS domain {} within {} s", domain, wait);
    return kTransport;
  }
  fmt::print("{:<28} {:<8} {:>7} {:>7} {:>9} {:>9} {:>6} {:<9} {}\n", "server", "version", "workers",
             "active", "queued", "completed", "load", "accepting", "host/pid");
  for (const auto& s : servers) {
    fmt::print("{:<28} {:<8} {:>7} {:>7} {:>4}/{:<4} {:>9} {:>6.2f} {:<9} {}/{}\n", s.id, s.version,
               s.workers, s.activeGoals, s.queueLength, s.queueCapacity, s.goalsCompleted, s.load(),
               s.accepting ? "yes" : "no", s.hostname, s.pid);
  }
  return kSolved;
}

int runCancel(const std::string& goalId, const std::string& server, int domain, double wait,
              const std::string& profiles, bool shm) {
  if (!cipher::protocol::parseGoalId(goalId)) {
    spdlog::error("'{}' is not a goal id (32 hex digits, dashes optional)", goalId);
    return kBadInput;
  }
  const auto client = connect(clientOptions(domain, profiles, shm));
  if (!client) return kTransport;
  const auto outcome =
      client->cancel(goalId, server, std::chrono::milliseconds(static_cast<long long>(wait * 1000.0)));
  switch (outcome) {
    case cipher::client::CancelOutcome::Accepted:
      fmt::print("cancelling: {}\n", goalId);
      return kSolved;
    case cipher::client::CancelOutcome::AlreadyDone:
      fmt::print("already finished: {}\n", goalId);
      return kNotSolved;
    case cipher::client::CancelOutcome::UnknownGoal:
      fmt::print("unknown goal: {}\n", goalId);
      return kNotSolved;
    case cipher::client::CancelOutcome::NotOwner:
      spdlog::error("goal {} belongs to another client: only the participant that sent it may cancel it",
                    goalId);
      return kNotSolved;
    case cipher::client::CancelOutcome::NoServer:
      spdlog::error("no Cipher server on DDS domain {} within {} s", domain, wait);
      return kTransport;
    case cipher::client::CancelOutcome::NoAnswer:
      spdlog::error("no server answered the cancel request within {} s", wait);
      return kTransport;
  }
  return kTransport;
}

int runPlan(const PlanArgs& args) {
  checkGoalToleranceFlag(args.goalTolerance);
  if (args.yawGiven) checkYawToleranceFlag(args.yawTolerance);
  const cipher::Problem problem = cipher::loadInstance(args.instance);
  if (args.yawGiven && warnIfNoYaw(problem)) warnIfPlannerIgnoresYaw(problem, args.planner);
  cipher::PlanRequest request;
  request.planner = args.planner;
  request.timeLimitS = args.timeLimit;
  request.seed = args.seed;
  request.goalTolerance = args.goalTolerance;
  request.yawTolerance = args.yawGiven ? args.yawTolerance : -1.0;  // core: negative = free
  setPlannerOptions(request, args.options);
  // The one request admission (core/planning/admission) before anything is sent or planned, so
  // `cipher plan` answers the same in both modes (what a server would default, an empty planner
  // or a time limit of 0, is refused here as it is locally); a server admits again with its own
  // limits.
  if (!args.local) {
    (void)cipher::admitRequest(problem, request, cipher::PlannerRegistry::builtin());
    return runRemotePlan(problem, request, args);
  }
  std::signal(SIGINT, onInterrupt);
  std::signal(SIGTERM, onInterrupt);
  ProgressDisplay observer(isatty(fileno(stderr)) != 0);
  spdlog::info("planning {} robots with {} (time limit {} s, seed {})", problem.robots.size(),
               request.planner, request.timeLimitS, request.seed);
  cipher::Plan plan =
      cipher::runPlanner(problem, request, args.quiet ? nullptr : &observer, interruptToken());
  addDependencies(problem, plan, args.noDependencies);
  cipher::writePlan(plan, args.output);
  if (!args.svg.empty()) writeSvg(problem, &plan, args.svg);
  printSummary(problem, plan, args);
  return plan.status == cipher::PlanStatus::Solved ? kSolved : kNotSolved;
}

// `yawTolerance`: none when --yaw-tolerance was not given (final heading free).
// `continues`: with a previous plan, the plan is checked as its replan (starts at t0, new goals,
// the commit horizon kept).
int runValidate(const std::string& instancePath, const std::string& planPath, double goalTolerance,
                std::optional<double> yawTolerance, const ContinuesArgs& continues) {
  checkGoalToleranceFlag(goalTolerance);
  if (yawTolerance) checkYawToleranceFlag(*yawTolerance);
  cipher::Problem problem = cipher::loadInstance(instancePath);
  if (yawTolerance) warnIfNoYaw(problem);
  const cipher::Plan plan = cipher::loadPlan(planPath);
  cipher::ValidationOptions options;
  options.goalTolerance = goalTolerance;
  options.yawTolerance = yawTolerance.value_or(-1.0);
  std::optional<Continued> replan;
  if (!continues.previous.empty()) {
    replan = continuedFor(problem, continues);
    problem = replan->fromT0;
  }
  cipher::ValidationReport report = cipher::validatePlan(problem, plan, options);
  if (replan) {
    const cipher::ValidationReport kept = cipher::validateContinuation(
        replan->input.previous, plan, continues.from, continues.commit, replan->reported);
    report.violations.insert(report.violations.end(), kept.violations.begin(), kept.violations.end());
  }
  if (report.valid()) {
    fmt::print("valid: {} robots, makespan {:.1f} s, sum of costs {:.2f}\n", problem.robots.size(),
               plan.makespan(), plan.sumOfCosts());
    return kSolved;
  }
  for (const auto& v : report.violations) fmt::print("{}: {}\n", cipher::toString(v.kind), v.message);
  fmt::print("invalid: {} violation(s)\n", report.violations.size());
  return kNotSolved;
}

int runRender(const std::string& instancePath, const std::string& planPath, const std::string& output) {
  const cipher::Problem problem = cipher::loadInstance(instancePath);
  if (planPath.empty()) {
    writeSvg(problem, nullptr, output);
  } else {
    const cipher::Plan plan = cipher::loadPlan(planPath);
    writeSvg(problem, &plan, output);
  }
  fmt::print("svg: {}\n", output);
  return kSolved;
}

std::string plannerList() {
  std::string text = "planners:\n";
  for (const auto& e : cipher::PlannerRegistry::builtin().entries()) {
    text += fmt::format("  {:<16} {}\n", e.name, e.description);
    auto planner = e.factory();
    for (const auto& p : planner->params().specs()) {
      text += fmt::format("      {}={} {} {}\n", p.name, p.defaultValue, p.range, p.description);
    }
  }
  text += "robot types (instance files may add their own: robot_types, docs/FORMATS.md):\n";
  for (const cipher::RobotTypePtr& t : cipher::robotTypes()) {
    text += fmt::format("  {}\n", t->name);
    for (const std::string& line : cipher::describeRobotType(*t)) text += fmt::format("      {}\n", line);
    std::string planners;
    for (const auto& e : cipher::PlannerRegistry::builtin().entries()) {
      if (e.factory()->supports(*t)) planners += (planners.empty() ? "" : ", ") + e.name;
    }
    text +=
        fmt::format("      planned by: {}\n", planners.empty() ? std::string("no planner yet") : planners);
    std::string keys;
    for (const cipher::RobotTypeKey& k : cipher::robotTypeKeys(*t))
      keys += (keys.empty() ? "" : ", ") + k.key;
    text += fmt::format("      robot_types keys: {}\n", keys);
  }
  for (const auto& [alias, target] : cipher::robotTypeAliases())
    text += fmt::format("  {} = {}\n", alias, target);
  return text;
}

// `cipher plan` and its options (PlanArgs::yawGiven is set from --yaw-tolerance after parsing).
CLI::App* addPlanCommand(CLI::App& app, PlanArgs& args) {
  CLI::App* plan = app.add_subcommand("plan", "Plan an instance file and write a plan file");
  plan->add_option("instance", args.instance, "instance file (FORMATS.md)")->required();
  plan->add_option("-o,--output", args.output, "plan file to write")->capture_default_str();
  plan->add_option("--svg", args.svg, "also write an animated SVG picture of the plan");
  plan->add_option("--planner", args.planner, "planner id (see `cipher planners`)")->capture_default_str();
  plan->add_option("--time-limit", args.timeLimit, "seconds before the planner gives up")
      ->capture_default_str();
  plan->add_option("--seed", args.seed, "random seed; the same seed gives the same plan")
      ->capture_default_str();
  plan->add_option("--option", args.options, "planner parameter NAME=VALUE (repeatable)");
  plan->add_option("--goal-tolerance", args.goalTolerance,
                   "final position within this of the goal (m, > 0); the plan is validated with it")
      ->capture_default_str();
  plan->add_option(
      "--yaw-tolerance", args.yawTolerance,
      "final heading within this of the goal's (rad, >= 0, types with a yaw): kinodynamic planners turn "
      "to it and the plan is validated with it; default: the final heading is free");
  plan->add_flag("--local", args.local, "plan in this process instead of through a DDS server");
  plan->add_option("--domain", args.domain, "DDS domain id of the server (server mode)")
      ->capture_default_str();
  plan->add_option("--server", args.server, "server id (see `cipher status`); default: the least loaded");
  plan->add_option("--server-timeout", args.serverTimeout, "seconds to wait for a server (server mode)")
      ->capture_default_str();
  plan->add_option("--profiles", args.profiles, "Fast DDS XML profiles file (default: $CIPHER_DDS_PROFILES)");
  plan->add_flag("--shm", args.shm, "shared memory + UDP instead of UDP only (server/README.md, \"Load\")");
  plan->add_flag("--udp", "UDP only: the default (kept for scripts)");
  plan->add_option("--security", securityDir(),
                   "DDS-Security identity folder (docs/SECURITY.md; default: $CIPHER_DDS_SECURITY)");
  plan->add_flag("-q,--quiet", args.quiet, "no progress lines");
  plan->add_flag("--no-dependencies", args.noDependencies,
                 "leave the execution dependencies (docs/FORMATS.md) out of the plan file");
  plan->footer(
      "Exit codes: 0 solved (valid plan written), 1 not solved (plan file with status and reason),\n"
      "2 bad input (the message names the file, robot and field), 3 no server or transport error.");
  return plan;
}

// `cipher validate`.
CLI::App* addValidateCommand(CLI::App& app, ValidateArgs& args) {
  CLI::App* validate =
      app.add_subcommand("validate", "Check a plan file against an instance (FORMATS.md rules)");
  validate->add_option("instance", args.instance, "instance file")->required();
  validate->add_option("plan", args.plan, "plan file")->required();
  validate
      ->add_option("--goal-tolerance", args.goalTolerance,
                   "final position within this of the goal (m, > 0), as in the request")
      ->capture_default_str();
  validate->add_option(
      "--yaw-tolerance", args.yawTolerance,
      "final heading within this of the goal's (rad, >= 0, types with a yaw), as in the request; "
      "default: the final heading is free");
  addContinuesOptions(*validate, args.continues);
  validate->footer(
      "Exit codes: 0 valid, 1 invalid (each violation printed), 2 unreadable input or bad tolerance.");
  return validate;
}

// `cipher render`.
CLI::App* addRenderCommand(CLI::App& app, RenderArgs& args) {
  CLI::App* render = app.add_subcommand("render", "Draw an instance (and a plan) as an animated SVG");
  render->add_option("instance", args.instance, "instance file")->required();
  render->add_option("plan", args.plan, "plan file (optional)");
  render->add_option("-o,--output", args.output, "SVG file to write")->required();
  render->footer("Exit codes: 0 written, 2 unreadable input.");
  return render;
}

// `cipher status`.
CLI::App* addStatusCommand(CLI::App& app, DdsArgs& dds) {
  CLI::App* status = app.add_subcommand("status", "List the DDS planning servers and their load");
  status->add_option("--domain", dds.domain, "DDS domain id")->capture_default_str();
  status->add_option("--wait", dds.wait, "seconds to wait for servers")->capture_default_str();
  status->add_option("--profiles", dds.profiles, "Fast DDS XML profiles file");
  status->add_flag("--shm", dds.shm, "shared memory + UDP instead of UDP only");
  status->add_flag("--udp", "UDP only: the default (kept for scripts)");
  status->add_option("--security", securityDir(), "DDS-Security identity folder (docs/SECURITY.md)");
  status->footer("Exit codes: 0 servers listed, 3 no server.");
  return status;
}

// `cipher cancel`.
CLI::App* addCancelCommand(CLI::App& app, CancelArgs& args, DdsArgs& dds) {
  CLI::App* cancel = app.add_subcommand("cancel", "Cancel a goal running on a DDS planning server");
  cancel->add_option("goal_id", args.goal, "goal id (printed by `cipher plan`)")->required();
  cancel->add_option("--server", args.server, "server id; default: ask every server");
  cancel->add_option("--domain", dds.domain, "DDS domain id")->capture_default_str();
  cancel->add_option("--wait", dds.wait, "seconds to wait for an answer")->capture_default_str();
  cancel->add_option("--profiles", dds.profiles, "Fast DDS XML profiles file");
  cancel->add_flag("--shm", dds.shm, "shared memory + UDP instead of UDP only");
  cancel->add_flag("--udp", "UDP only: the default (kept for scripts)");
  cancel->add_option("--security", securityDir(), "DDS-Security identity folder (docs/SECURITY.md)");
  cancel->footer(
      "Exit codes: 0 cancelling, 1 unknown or already finished goal, 2 malformed id, 3 no server.");
  return cancel;
}

// What `command` returns, or the exit code of the error it throws (logged).
template <typename Command>
int exitCodeOf(Command command) {
  try {
    return command();
  } catch (const cipher::InputError& e) {
    spdlog::error("{}", e.what());
    return kBadInput;
  } catch (const std::exception& e) {
    spdlog::critical("unexpected error: {}", e.what());
    return kNotSolved;
  }
}

}  // namespace

int main(int argc, char** argv) {
  auto logger = spdlog::stderr_color_mt("cipher");
  spdlog::set_default_logger(logger);
  spdlog::set_pattern("[%H:%M:%S.%e] [%^%l%$] %v");

  CLI::App app{"Cipher: multi-robot motion planning (CIPHER and baselines)"};
  app.require_subcommand(1);
  std::string logLevel = "info";
  app.add_option("--log-level", logLevel, "trace, debug, info, warn, error, off")->capture_default_str();

  PlanArgs planArgs;
  CLI::App* plan = addPlanCommand(app, planArgs);
  ValidateArgs validateArgs;
  CLI::App* validate = addValidateCommand(app, validateArgs);
  RenderArgs renderArgs;
  CLI::App* render = addRenderCommand(app, renderArgs);
  ReplanArgs replanArgs;
  CLI::App* replanCommand = addReplanCommand(app, replanArgs);
  ExportArgs exportArgs;
  CLI::App* exportCommand = addExportCommand(app, exportArgs);
  CLI::App* planners = app.add_subcommand("planners", "List planners and their parameters");
  DdsArgs dds;  // status and cancel
  CLI::App* status = addStatusCommand(app, dds);
  CancelArgs cancelArgs;
  CLI::App* cancel = addCancelCommand(app, cancelArgs, dds);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : kBadInput;
  }
  spdlog::set_level(spdlog::level::from_str(logLevel));
  planArgs.yawGiven = plan->get_option("--yaw-tolerance")->count() > 0;
  if (planArgs.quiet || replanArgs.quiet) spdlog::set_level(spdlog::level::warn);

  return exitCodeOf([&] {
    if (*plan) return runPlan(planArgs);
    if (*validate) {
      const bool yawGiven = validate->get_option("--yaw-tolerance")->count() > 0;
      return runValidate(validateArgs.instance, validateArgs.plan, validateArgs.goalTolerance,
                         yawGiven ? std::optional<double>(validateArgs.yawTolerance) : std::nullopt,
                         validateArgs.continues);
    }
    if (*replanCommand) {
      std::signal(SIGINT, onInterrupt);
      std::signal(SIGTERM, onInterrupt);
      return runReplan(replanArgs);
    }
    if (*exportCommand) return runExport(exportArgs);
    if (*render) return runRender(renderArgs.instance, renderArgs.plan, renderArgs.output);
    if (*status) return runStatus(dds.domain, dds.wait, dds.profiles, dds.shm);
    if (*cancel) {
      return runCancel(cancelArgs.goal, cancelArgs.server, dds.domain, dds.wait, dds.profiles, dds.shm);
    }
    if (*planners) {
      fmt::print("{}", plannerList());
      return kSolved;
    }
    return kBadInput;
  });
}

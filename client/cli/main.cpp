// `cipher`: plan, validate and render multi-robot plans from the command line.

#include <fmt/format.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>

#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <fstream>

#include "cipher/io/instance_io.hpp"
#include "cipher/io/plan_io.hpp"
#include "cipher/planning/registry.hpp"
#include "cipher/planning/run.hpp"
#include "cipher/render/svg.hpp"
#include "cipher/validate/validate.hpp"

namespace {

// Exit codes, shared by every subcommand.
constexpr int kSolved = 0;     // plan solved / plan valid / picture written
constexpr int kNotSolved = 1;  // planning failed, timed out or was cancelled / plan invalid
constexpr int kBadInput = 2;   // unreadable or invalid instance, plan or option
constexpr int kTransport = 3;  // no server reachable (server mode)

cipher::CancelToken& interruptToken() {
  static cipher::CancelToken token;
  return token;
}

extern "C" void onInterrupt(int /*signal*/) {
  interruptToken().cancel();
}

// Shows progress events: on a terminal as one status line rewritten in place (phase changes,
// fallbacks and the verdict stay on screen), otherwise as plain log lines on stderr.
class ProgressDisplay : public cipher::ProgressObserver {
 public:
  explicit ProgressDisplay(bool terminal) : terminal_(terminal) {}
  ~ProgressDisplay() override { finish(); }
  ProgressDisplay(const ProgressDisplay&) = delete;
  ProgressDisplay& operator=(const ProgressDisplay&) = delete;

  void onEvent(const cipher::ProgressEvent& event) override {
    const std::string text = cipher::describe(event);
    if (!terminal_) {
      spdlog::info("{}", text);
      return;
    }
    const bool keep = std::holds_alternative<cipher::events::PhaseFinished>(event) ||
                      std::holds_alternative<cipher::events::FallbackEntered>(event) ||
                      std::holds_alternative<cipher::events::MapfSolved>(event) ||
                      std::holds_alternative<cipher::events::ConflictsFound>(event) ||
                      std::holds_alternative<cipher::events::PlanValidated>(event);
    std::string line = text.substr(0, 110);
    line.resize(std::max(line.size(), width_), ' ');
    fmt::print(stderr, "\r{}", line);
    width_ = keep ? 0 : text.substr(0, 110).size();
    if (keep) fmt::print(stderr, "\n");
    std::fflush(stderr);
  }

  void finish() {
    if (terminal_ && width_ > 0) fmt::print(stderr, "\n");
    width_ = 0;
  }

 private:
  bool terminal_;
  std::size_t width_ = 0;
};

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

struct PlanArgs {
  std::string instance;
  std::string output = "plan.yaml";
  std::string svg;
  std::string planner = "decoupled-rrt";
  double timeLimit = 60.0;
  std::uint64_t seed = 1;
  std::vector<std::string> options;
  bool local = false;
  bool quiet = false;
  int domain = 0;
};

int runPlan(const PlanArgs& args) {
  if (!args.local) {
    spdlog::error(
        "planning through the DDS server is not available in this build yet; pass --local to plan "
        "in-process");
    return kTransport;
  }
  const cipher::Problem problem = cipher::loadInstance(args.instance);
  cipher::PlanRequest request;
  request.planner = args.planner;
  request.timeLimitS = args.timeLimit;
  request.seed = args.seed;
  for (const std::string& option : args.options) {
    const auto eq = option.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw cipher::InputError(cipher::InputErrorCode::InvalidOption, "--option", -1,
                               fmt::format("'{}' is not NAME=VALUE", option));
    }
    request.options[option.substr(0, eq)] = option.substr(eq + 1);
  }
  std::signal(SIGINT, onInterrupt);
  std::signal(SIGTERM, onInterrupt);
  ProgressDisplay observer(isatty(fileno(stderr)) != 0);
  spdlog::info("planning {} robots with {} (time limit {} s, seed {})", problem.robots.size(),
               request.planner, request.timeLimitS, request.seed);
  const cipher::Plan plan =
      cipher::runPlanner(problem, request, args.quiet ? nullptr : &observer, interruptToken());
  cipher::writePlan(plan, args.output);
  if (!args.svg.empty()) writeSvg(problem, &plan, args.svg);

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
  return plan.status == cipher::PlanStatus::Solved ? kSolved : kNotSolved;
}

int runValidate(const std::string& instancePath, const std::string& planPath, double goalTolerance) {
  const cipher::Problem problem = cipher::loadInstance(instancePath);
  const cipher::Plan plan = cipher::loadPlan(planPath);
  cipher::ValidationOptions options;
  options.goalTolerance = goalTolerance;
  const cipher::ValidationReport report = cipher::validatePlan(problem, plan, options);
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
  return text;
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
  CLI::App* plan = app.add_subcommand("plan", "Plan an instance file and write a plan file");
  plan->add_option("instance", planArgs.instance, "instance file (FORMATS.md)")->required();
  plan->add_option("-o,--output", planArgs.output, "plan file to write")->capture_default_str();
  plan->add_option("--svg", planArgs.svg, "also write an animated SVG picture of the plan");
  plan->add_option("--planner", planArgs.planner, "planner id (see `cipher planners`)")
      ->capture_default_str();
  plan->add_option("--time-limit", planArgs.timeLimit, "seconds before the planner gives up")
      ->capture_default_str();
  plan->add_option("--seed", planArgs.seed, "random seed; the same seed gives the same plan")
      ->capture_default_str();
  plan->add_option("--option", planArgs.options, "planner parameter NAME=VALUE (repeatable)");
  plan->add_flag("--local", planArgs.local, "plan in this process instead of through a DDS server");
  plan->add_option("--domain", planArgs.domain, "DDS domain id of the server (server mode)")
      ->capture_default_str();
  plan->add_flag("-q,--quiet", planArgs.quiet, "no progress lines");
  plan->footer(
      "Exit codes: 0 solved (valid plan written), 1 not solved (plan file with status and reason),\n"
      "2 bad input (the message names the file, robot and field), 3 no server or transport error.");

  std::string valInstance;
  std::string valPlan;
  double valTolerance = 0.1;
  CLI::App* validate =
      app.add_subcommand("validate", "Check a plan file against an instance (FORMATS.md rules)");
  validate->add_option("instance", valInstance, "instance file")->required();
  validate->add_option("plan", valPlan, "plan file")->required();
  validate->add_option("--goal-tolerance", valTolerance, "final position tolerance (m)")
      ->capture_default_str();
  validate->footer("Exit codes: 0 valid, 1 invalid (each violation printed), 2 unreadable input.");

  std::string renInstance;
  std::string renPlan;
  std::string renOutput;
  CLI::App* render = app.add_subcommand("render", "Draw an instance (and a plan) as an animated SVG");
  render->add_option("instance", renInstance, "instance file")->required();
  render->add_option("plan", renPlan, "plan file (optional)");
  render->add_option("-o,--output", renOutput, "SVG file to write")->required();
  render->footer("Exit codes: 0 written, 2 unreadable input.");

  CLI::App* planners = app.add_subcommand("planners", "List planners and their parameters");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : kBadInput;
  }
  spdlog::set_level(spdlog::level::from_str(logLevel));
  if (planArgs.quiet) spdlog::set_level(spdlog::level::warn);

  try {
    if (*plan) return runPlan(planArgs);
    if (*validate) return runValidate(valInstance, valPlan, valTolerance);
    if (*render) return runRender(renInstance, renPlan, renOutput);
    if (*planners) {
      fmt::print("{}", plannerList());
      return kSolved;
    }
  } catch (const cipher::InputError& e) {
    spdlog::error("{}", e.what());
    return kBadInput;
  } catch (const std::exception& e) {
    spdlog::critical("unexpected error: {}", e.what());
    return kNotSolved;
  }
  return kBadInput;
}

#include "simulate.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <filesystem>
#include <fstream>

#include "cipher/execution/dependencies.hpp"
#include "cipher/planning/run.hpp"
#include "cipher/validate/validate.hpp"
#include "instances.hpp"

namespace bench {

using namespace cipher;

int simulatePlans(const std::vector<std::string>& paths, const SimulateSettings& settings) {
  std::filesystem::create_directories(settings.out);
  std::ofstream csv(std::filesystem::path(settings.out) / "simulate.csv");
  csv << "family,robots,seed,planner,status,dependencies,couplings,derive_s,run,plan_steps,executed_steps,"
         "stopped,waited,deadlock,safe,violation\n";
  int unsafe = 0;
  int executions = 0;
  int unsolved = 0;
  std::size_t instances = 0;
  for (const std::string& path : collectInstanceFiles(paths)) {
    const Instance instance = loadBenchInstance(path);
    ++instances;
    const std::string label =
        fmt::format("{},{},{},{}", instance.family, instance.robots, instance.seed, settings.planner);
    if (!instance.problem) {
      csv << label << ",load_error,,,,,,,,,,,\n";
      ++unsolved;
      continue;
    }
    const Problem& problem = *instance.problem;
    PlanRequest request;
    request.planner = settings.planner;
    request.timeLimitS = settings.timeLimit;
    request.seed = settings.seed;
    const Plan plan = runPlanner(problem, request);
    if (plan.status != PlanStatus::Solved) {
      csv << label << "," << toString(plan.status) << ",,,,,,,,,,,\n";
      ++unsolved;
      continue;
    }
    const auto started = std::chrono::steady_clock::now();
    const ExecutionDependencies deps = deriveDependencies(problem, plan);
    const double derive = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    std::size_t planSteps = 0;
    for (const Trajectory& t : plan.result) planSteps = std::max(planSteps, t.states.size() - 1);
    for (int run = 1; run <= settings.runs; ++run) {
      DelaySettings delays;
      delays.seed = static_cast<std::uint64_t>(run);
      delays.stopProbability = settings.stopProbability;
      delays.maxStopSteps = settings.maxStopSteps;
      const Execution executed = simulateExecution(plan, deps, delays);
      const ValidationReport report = validateExecution(problem, plan, executed);
      const bool safe = report.valid() && !executed.deadlock;
      ++executions;
      if (!safe) {
        ++unsafe;
        spdlog::error("{} run {}: {}", instance.label(), run,
                      executed.deadlock ? "deadlock" : report.violations.front().message);
      }
      std::string why =
          executed.deadlock ? "deadlock" : (report.valid() ? "" : report.violations.front().message);
      for (char& c : why) c = c == ',' ? ';' : c;
      csv << fmt::format("{},solved,{},{},{:.4f},{},{},{},{},{},{},{},\"{}\"\n", label,
                         deps.dependencies.size(), deps.couplings.size(), derive, run, planSteps,
                         executed.steps, executed.stopped, executed.waited, executed.deadlock ? 1 : 0,
                         safe ? 1 : 0, why);
    }
    spdlog::info("{}: {} dependencies, {} couplings ({:.3f} s), {} executions", instance.label(),
                 deps.dependencies.size(), deps.couplings.size(), derive, settings.runs);
  }
  std::ofstream summary(std::filesystem::path(settings.out) / "summary.md");
  summary << fmt::format(
      "# Execution with random stops\n\n- planner: {} (time limit {} s, seed {})\n- instances: {} ({} not "
      "solved, not executed)\n- executions: {} ({} per plan; each robot stops with probability {} per time "
      "step, for 1-{} steps)\n- collided, deadlocked or not arrived: **{}**\n\nPer run: simulate.csv.\n",
      settings.planner, settings.timeLimit, settings.seed, instances, unsolved, executions, settings.runs,
      settings.stopProbability, settings.maxStopSteps, unsafe);
  fmt::print("instances: {}\nnot solved: {}\nexecutions: {}\nunsafe: {}\n", instances, unsolved, executions,
             unsafe);
  return unsafe;
}

}  // namespace bench

#include "replan_bench.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>

#include "cipher/execution/dependencies.hpp"
#include "cipher/geometry/geometry.hpp"
#include "cipher/replanning/replan.hpp"
#include "instances.hpp"
#include "report.hpp"

namespace bench {

using namespace cipher;

std::optional<Eigen::VectorXd> freeGoal(const Problem& problem, int robot,
                                        const std::map<int, Eigen::VectorXd>& goals, std::mt19937_64& rng) {
  const Robot& r = problem.robots[static_cast<std::size_t>(robot)];
  const double radius = r.radius();
  std::uniform_real_distribution<double> ux(problem.workspace.min.x() + radius,
                                            problem.workspace.max.x() - radius);
  std::uniform_real_distribution<double> uy(problem.workspace.min.y() + radius,
                                            problem.workspace.max.y() - radius);
  for (int draw = 0; draw < 10000; ++draw) {
    const Eigen::Vector2d p(ux(rng), uy(rng));
    if (!geometry::diskClearOfObstacles(p, radius + 0.05, problem.workspace)) continue;
    bool clear = true;
    for (std::size_t j = 0; j < problem.robots.size() && clear; ++j) {
      if (static_cast<int>(j) == robot) continue;
      const auto given = goals.find(static_cast<int>(j));
      const Eigen::Vector2d other =
          given != goals.end() ? given->second.head<2>() : problem.robots[j].goalPosition();
      clear = (p - other).norm() > radius + problem.robots[j].radius() + 0.1;
    }
    if (!clear) continue;
    Eigen::VectorXd goal = r.goal;
    goal.head<2>() = p;
    return goal;
  }
  return std::nullopt;
}

namespace {

using Clock = std::chrono::steady_clock;

struct DependencyTimes {
  double fullS = 0.0;    ///< deriveDependencies
  double replanS = 0.0;  ///< deriveReplanDependencies from the previous plan's
  bool equal = false;
};

/// Both derivations of a replan's dependencies, timed in turn (`scratchFirst`: which one first,
/// alternated so that neither always finds the caches warm).
DependencyTimes timeDependencies(const Problem& problem, const Plan& next, const Plan& previous,
                                 const ExecutionDependencies& previousDeps, const std::vector<double>& radii,
                                 double t0, bool scratchFirst) {
  DependencyTimes out;
  ExecutionDependencies full;
  ExecutionDependencies reused;
  const auto first = static_cast<std::size_t>(std::llround(t0 / previous.dt));
  for (int pass = 0; pass < 2; ++pass) {
    const auto started = Clock::now();
    if ((pass == 0) == scratchFirst) {
      full = deriveDependencies(problem, next);
      out.fullS = std::chrono::duration<double>(Clock::now() - started).count();
    } else {
      reused = deriveReplanDependencies(problem, next, previous, previousDeps, radii, first);
      out.replanS = std::chrono::duration<double>(Clock::now() - started).count();
    }
  }
  out.equal = full.dependencies == reused.dependencies && full.couplings == reused.couplings;
  return out;
}

/// What the replans of every instance add up to, by the number of robots changed.
struct Tally {
  int failures = 0;
  int unequal = 0;  ///< replans whose two derivations of the dependencies differ
  std::map<int, std::vector<double>> times;
  std::map<int, std::vector<double>> ratios;
  std::map<int, int> warm;
  std::map<int, int> braked;  ///< replans whose replanned robots first braked from a moving state
  std::map<int, std::vector<double>> fullDeps;
  std::map<int, std::vector<double>> replanDeps;
  std::vector<double> colds;
};

void writeSummary(const ReplanBenchSettings& settings, const Tally& tally) {
  const auto braked = [&](int k) { return tally.braked.count(k) != 0 ? tally.braked.at(k) : 0; };
  const auto deps = [](const std::map<int, std::vector<double>>& m, int k) {
    return m.count(k) != 0 ? m.at(k) : std::vector<double>{};
  };
  std::ofstream summary(std::filesystem::path(settings.out) / "summary.md");
  summary << fmt::format(
      "# Replanning a few robots' goals\n\n- planner: {} (time limit {} s, seed {}), commit {} s\n"
      "- cold plans: {} (median {:.3f} s)\n- not solved replans: **{}**\n"
      "- replans whose dependencies from the previous plan's differ from those from scratch: **{}**\n\n"
      "| robots changed | replans | warm | braked first | median replan [s] | max replan [s] | median replan "
      "/ "
      "cold | median dependencies from scratch [s] | median from the previous plan's [s] |\n"
      "|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n",
      settings.planner, settings.timeLimit, settings.seed, settings.commit, tally.colds.size(),
      median(tally.colds).value_or(0.0), tally.failures, tally.unequal);
  for (const auto& [k, t] : tally.times) {
    summary << fmt::format("| {} | {} | {} | {} | {:.4f} | {:.4f} | {:.4f} | {:.4f} | {:.4f} |\n", k,
                           t.size(), tally.warm.at(k), braked(k), median(t).value_or(0.0),
                           *std::max_element(t.begin(), t.end()), median(tally.ratios.at(k)).value_or(0.0),
                           median(deps(tally.fullDeps, k)).value_or(0.0),
                           median(deps(tally.replanDeps, k)).value_or(0.0));
    fmt::print(
        "changed {}: {} replans, {} warm, median {:.4f} s, median ratio {:.4f}, dependencies median {:.4f} s "
        "from scratch, {:.4f} s from the previous plan's\n",
        k, t.size(), tally.warm.at(k), median(t).value_or(0.0), median(tally.ratios.at(k)).value_or(0.0),
        median(deps(tally.fullDeps, k)).value_or(0.0), median(deps(tally.replanDeps, k)).value_or(0.0));
  }
  summary
      << "\nMedians count a replan that is not solved as the time limit (the dependencies: solved replans "
         "only). Braked first: replans in which robots moving at t0 + commit (velocity states) braked to "
         "rest before being replanned (lead_s in replan.csv). Per replan: replan.csv.\n";
}

}  // namespace

int benchmarkReplans(const std::vector<std::string>& paths, const ReplanBenchSettings& settings) {
  std::filesystem::create_directories(settings.out);
  std::ofstream csv(std::filesystem::path(settings.out) / "replan.csv");
  csv << "family,robots,seed,cold_status,cold_s,changed,trial,t0,status,warm,replan_s,replanned,ratio,lead_s,"
         "deps_full_s,deps_replan_s,deps_equal,goals\n";
  Tally tally;
  for (const std::string& path : collectInstanceFiles(paths)) {
    const Instance instance = loadBenchInstance(path);
    if (!instance.problem) continue;
    const Problem& problem = *instance.problem;
    const std::string label = fmt::format("{},{},{}", instance.family, instance.robots, instance.seed);
    PlanRequest request;
    request.planner = settings.planner;
    request.timeLimitS = settings.timeLimit;
    request.seed = settings.seed;
    const Plan cold = runPlanner(problem, request);
    if (cold.status != PlanStatus::Solved) {
      csv << label << "," << toString(cold.status) << "," << cold.planningTimeS << ",,,,,,,,,,,,,\n";
      continue;
    }
    const ExecutionDependencies coldDeps = deriveDependencies(problem, cold);
    const std::vector<double> radii = boundingRadii(problem);
    tally.colds.push_back(cold.planningTimeS);
    std::mt19937_64 rng(settings.seed * 1000003u + std::hash<std::string>{}(instance.label()));
    const std::size_t steps = static_cast<std::size_t>(std::llround(cold.makespan() / cold.dt));
    for (const int k : settings.changed) {
      for (int trial = 1; trial <= settings.trials; ++trial) {
        ReplanInput input;
        input.previous = cold;
        input.basedOn = "cold";
        input.commit = settings.commit;
        input.t0 =
            static_cast<double>(std::uniform_int_distribution<std::size_t>(0, steps / 2)(rng)) * cold.dt;
        std::vector<int> robots(problem.robots.size());
        for (std::size_t i = 0; i < robots.size(); ++i) robots[i] = static_cast<int>(i);
        std::shuffle(robots.begin(), robots.end(), rng);
        for (int c = 0; c < k && c < static_cast<int>(robots.size()); ++c) {
          if (auto goal = freeGoal(problem, robots[static_cast<std::size_t>(c)], input.goals, rng)) {
            input.goals[robots[static_cast<std::size_t>(c)]] = *goal;
          }
        }
        PlanRequest again = request;
        again.seed = settings.seed + static_cast<std::uint64_t>(trial);
        Plan next;
        try {
          next = replan(problem, input, again);
        } catch (const InputError& e) {
          spdlog::warn("{} replan {}/{} refused: {}", instance.label(), k, trial, e.what());
          next.status = PlanStatus::InvalidRequest;
        }
        const bool solved = next.status == PlanStatus::Solved;
        const bool isWarm = next.stats.count("replan_warm") != 0 && next.stats.at("replan_warm") > 0.0;
        tally.failures += solved ? 0 : 1;
        const double ratio = next.planningTimeS / std::max(cold.planningTimeS, 1e-9);
        tally.times[k].push_back(solved ? next.planningTimeS : settings.timeLimit);
        tally.ratios[k].push_back(solved ? ratio : settings.timeLimit / std::max(cold.planningTimeS, 1e-9));
        tally.warm[k] += isWarm ? 1 : 0;
        tally.braked[k] +=
            next.stats.count("replan_lead_steps") != 0 && next.stats.at("replan_lead_steps") > 0 ? 1 : 0;
        // The replan's dependencies from scratch and from the cold plan's, timed; they must be equal.
        DependencyTimes deps;
        if (solved) {
          deps = timeDependencies(problem, next, cold, coldDeps, radii, input.t0, trial % 2 == 1);
          tally.fullDeps[k].push_back(deps.fullS);
          tally.replanDeps[k].push_back(deps.replanS);
          if (!deps.equal) {
            ++tally.unequal;
            spdlog::error(
                "{} replan {}/{}: dependencies from the previous plan's differ from those from scratch",
                instance.label(), k, trial);
          }
        }
        std::string goals;
        for (const auto& [robot, goal] : input.goals) {
          goals += fmt::format("{}{}: {:.3f} {:.3f}", goals.empty() ? "" : " | ", robot, goal[0], goal[1]);
        }
        // Seconds the replanned robots spent braking to rest (or holding) before being planned.
        const double lead =
            next.stats.count("replan_lead_steps") != 0 ? next.stats.at("replan_lead_steps") : 0.0;
        csv << fmt::format(
            "{},solved,{:.4f},{},{},{:.1f},{},{},{:.4f},{},{:.4f},{:.1f},{:.5f},{:.5f},{},\"{}\"\n", label,
            cold.planningTimeS, k, trial, input.t0, toString(next.status), isWarm ? 1 : 0, next.planningTimeS,
            next.continuation ? next.continuation->replannedRobots.size() : 0, ratio, lead * cold.dt,
            deps.fullS, deps.replanS, solved ? (deps.equal ? 1 : 0) : -1, goals);
      }
    }
    spdlog::info("{}: cold {:.3f} s; replans done", instance.label(), cold.planningTimeS);
  }
  writeSummary(settings, tally);
  return tally.failures + tally.unequal;
}

}  // namespace bench

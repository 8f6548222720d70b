#include "lifelong.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <optional>
#include <random>
#include <stdexcept>

#include "cipher/execution/dependencies.hpp"
#include "cipher/io/instance_io.hpp"
#include "cipher/planning/run.hpp"
#include "cipher/replanning/replan.hpp"
#include "cipher/validate/validate.hpp"
#include "cipher_commit.hpp"
#include "generator.hpp"
#include "replan_bench.hpp"

namespace bench {

using namespace cipher;

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

/// Executes a plan step by step by simulateExecution's rule (ExecutionSchedule): a robot takes its
/// next planned step when it is not stopped, its dependencies hold and its coupled partners take
/// theirs too.
class Executor {
 public:
  void reset(Plan plan, ExecutionDependencies deps) {
    plan_ = std::move(plan);
    deps_ = std::move(deps);
    schedule_.emplace(plan_, deps_);
    q_.assign(plan_.result.size(), 0);
    ticks_ = 0;
  }

  const Plan& plan() const { return plan_; }
  const ExecutionDependencies& dependencies() const { return deps_; }
  /// Time steps executed since reset: a robot never held since then is at this step of plan().
  std::size_t ticks() const { return ticks_; }
  std::size_t size() const { return q_.size(); }
  bool done(std::size_t i) const { return q_[i] >= schedule_->last(i); }
  const Eigen::VectorXd& state(std::size_t i) const { return plan_.result[i].states[q_[i]]; }

  /// One time step; `stopped` robots hold. Returns whether a robot moved; `moving` says which.
  bool tick(const std::vector<char>& stopped, std::vector<char>& moving) {
    ++ticks_;
    return schedule_->advance(q_, stopped, moving);
  }

  /// What the fleet does from now on without further stops: a plan from the current states
  /// (first-order robots may wait anywhere, so it is a plan). Nullopt on a deadlock.
  std::optional<Plan> predicted() const {
    std::vector<std::size_t> q = q_;
    Plan out;
    out.status = PlanStatus::Solved;
    out.dt = plan_.dt;
    out.planner = plan_.planner;
    out.decomposition = plan_.decomposition;  // the same workspace: the replan's CIPHER stage starts from it
    out.result.resize(q.size());
    std::size_t remaining = 0;
    for (std::size_t i = 0; i < q.size(); ++i) {
      out.result[i].states.push_back(plan_.result[i].states[q[i]]);
      remaining = std::max(remaining, schedule_->last(i) - std::min(schedule_->last(i), q[i]));
    }
    const std::vector<char> none(q.size(), 0);
    std::vector<char> moving(q.size(), 0);
    for (std::size_t tick = 0; tick < 10 * (remaining + 1); ++tick) {
      bool unfinished = false;
      for (std::size_t i = 0; i < q.size(); ++i) unfinished = unfinished || q[i] < schedule_->last(i);
      if (!unfinished) return out;
      if (!schedule_->advance(q, none, moving)) return std::nullopt;
      for (std::size_t i = 0; i < q.size(); ++i) {
        if (q[i] < schedule_->last(i) || moving[i] != 0)
          out.result[i].states.push_back(plan_.result[i].states[q[i]]);
      }
    }
    return std::nullopt;
  }

 private:
  Plan plan_;
  ExecutionDependencies deps_;
  std::optional<ExecutionSchedule> schedule_;  // the rule of simulateExecution, for plan_
  std::vector<std::size_t> q_;
  std::size_t ticks_ = 0;
};

/// The seeded task stream: a new goal for a robot, clear of every other robot's goal.
class Tasks {
 public:
  Tasks(InstanceKind kind, int size, std::uint64_t seed) : rng_(seed) {
    if (kind == InstanceKind::Warehouse) spots_ = warehouseLayout(size).taskSpots;
  }

  /// A goal for `robot`, more than 2 m from where it is (`at`): a warehouse task spot, else a
  /// free point.
  std::optional<Eigen::VectorXd> next(const Problem& problem, int robot, const Eigen::Vector2d& at,
                                      const std::map<int, Eigen::VectorXd>& goals) {
    const Robot& r = problem.robots[static_cast<std::size_t>(robot)];
    for (int draw = 0; draw < 1000; ++draw) {
      std::optional<Eigen::VectorXd> goal;
      if (spots_.empty()) {
        goal = freeGoal(problem, robot, goals, rng_);
        if (!goal) return std::nullopt;
      } else {
        goal = r.goal;
        goal->head<2>() = spots_[std::uniform_int_distribution<std::size_t>(0, spots_.size() - 1)(rng_)];
        if (!clearOfGoals(problem, robot, goals, goal->head<2>())) continue;
      }
      if ((goal->head<2>() - at).norm() > 2.0) return goal;
    }
    return std::nullopt;
  }

 private:
  static bool clearOfGoals(const Problem& problem, int robot, const std::map<int, Eigen::VectorXd>& goals,
                           const Eigen::Vector2d& p) {
    const double radius = problem.robots[static_cast<std::size_t>(robot)].radius();
    for (std::size_t j = 0; j < problem.robots.size(); ++j) {
      if (static_cast<int>(j) == robot) continue;
      const auto given = goals.find(static_cast<int>(j));
      const Eigen::Vector2d other =
          given != goals.end() ? given->second.head<2>() : problem.robots[j].goalPosition();
      if ((p - other).norm() <= radius + problem.robots[j].radius() + 0.1) return false;
    }
    return true;
  }

  std::mt19937_64 rng_;
  std::vector<Eigen::Vector2d> spots_;
};

/// One lifelong run: the event loop in simulated time (one iteration per plan time step).
class Simulation {
 public:
  Simulation(const LifelongSettings& settings, InstanceKind kind, bool warm)
      : settings_(settings),
        warm_(warm),
        tasks_(kind, settings.size, settings.seed * 7919U + static_cast<std::uint64_t>(kind)),
        stops_(settings.seed * 104729U + 17U) {
    GeneratorOptions options;
    options.kind = kind;
    options.size = settings.size;
    options.robots = settings.robots;
    options.seed = settings.seed;
    problem_ = parseInstance(generateInstance(options), fmt::format("<{}>", toString(kind)));
    run_.kind = toString(kind);
    run_.mode = warm ? "warm" : "cold";
  }

  LifelongRun run() {
    const auto started = Clock::now();
    if (!start()) return run_;
    const auto steps = static_cast<std::size_t>(std::llround(settings_.minutes * 60.0 / dt_));
    const std::size_t commitSteps = static_cast<std::size_t>(std::ceil(settings_.commit / dt_ - 1e-6));
    std::size_t retryAt = 0;
    for (now_ = 0; now_ < steps;) {
      if (stall_ > 0) {
        hold();
        continue;
      }
      if (!tick()) break;
      arrivals();
      if (!pending_.empty() && now_ >= retryAt) {
        if (!replanNow()) retryAt = now_ + std::max<std::size_t>(1, commitSteps);
      }
      if (now_ % 3000 == 0) {
        spdlog::info("lifelong {} {}: {:.0f} s simulated, {} tasks, {} replans", run_.kind, run_.mode,
                     static_cast<double>(now_) * dt_, run_.tasks, run_.replans.size());
      }
    }
    run_.simulatedS = static_cast<double>(now_) * dt_;
    checkExecuted();
    run_.wallS = secondsSince(started);
    return std::move(run_);
  }

 private:
  bool start() {
    for (std::size_t i = 0; i < problem_.robots.size(); ++i) {
      std::map<int, Eigen::VectorXd> drawn;
      for (std::size_t j = 0; j < i; ++j) drawn[static_cast<int>(j)] = problem_.robots[j].goal;
      const auto goal = tasks_.next(problem_, static_cast<int>(i), problem_.robots[i].startPosition(), drawn);
      if (!goal) {
        run_.error = fmt::format("no first task for robot {}", i);
        return false;
      }
      problem_.robots[i].goal = *goal;
    }
    initial_ = problem_;
    PlanRequest request = requestFor(0);
    const Plan plan = runPlanner(problem_, request);
    run_.initialPlanS = plan.planningTimeS;
    if (plan.status != PlanStatus::Solved) {
      run_.error = fmt::format("first plan {}: {}", toString(plan.status), plan.reason);
      return false;
    }
    dt_ = plan.dt;
    run_.dt = dt_;
    executor_.reset(plan, deriveDependencies(problem_, plan));
    executed_.resize(problem_.robots.size());
    for (std::size_t i = 0; i < problem_.robots.size(); ++i)
      executed_[i].states.push_back(problem_.robots[i].start);
    counted_.assign(problem_.robots.size(), 0);
    stopLeft_.assign(problem_.robots.size(), 0);
    return true;
  }

  PlanRequest requestFor(std::size_t index) const {
    PlanRequest request;
    request.planner = settings_.planner;
    request.timeLimitS = settings_.timeLimit;
    request.seed = settings_.seed + index;
    return request;
  }

  /// One time step of the execution with random stops; false on a deadlock.
  bool tick() {
    const std::size_t n = executor_.size();
    std::vector<char> stopped(n, 0);
    std::uniform_real_distribution<double> coin(0.0, 1.0);
    std::uniform_int_distribution<int> length(1, std::max(1, settings_.maxStopSteps));
    bool anyStopped = false;
    bool unfinished = false;
    for (std::size_t i = 0; i < n; ++i) {
      if (executor_.done(i)) continue;
      unfinished = true;
      if (stopLeft_[i] == 0 && coin(stops_) < settings_.stopProbability) stopLeft_[i] = length(stops_);
      if (stopLeft_[i] > 0) {
        --stopLeft_[i];
        stopped[i] = 1;
        anyStopped = true;
        ++run_.stopped;
      }
    }
    std::vector<char> moving;
    const bool moved = executor_.tick(stopped, moving);
    for (std::size_t i = 0; i < n; ++i) {
      if (executor_.done(i) && moving[i] == 0) {
        if (counted_[i] != 0) ++run_.idle;
      } else if (stopped[i] == 0 && moving[i] == 0) {
        ++run_.waited;
      }
      executed_[i].states.push_back(executor_.state(i));
    }
    ++now_;
    if (unfinished && !moved && !anyStopped) {
      spdlog::error("lifelong {} {}: deadlock at {:.1f} s", run_.kind, run_.mode,
                    static_cast<double>(now_) * dt_);
      run_.deadlock = true;
      return false;
    }
    return true;
  }

  /// One time step of a stall: every robot holds its state (stops run on).
  void hold() {
    for (std::size_t i = 0; i < executor_.size(); ++i) {
      executed_[i].states.push_back(executor_.state(i));
      if (stopLeft_[i] > 0) --stopLeft_[i];
    }
    --stall_;
    ++now_;
    ++run_.stalledSteps;
  }

  /// Robots that reached their goals: a task done, the next one drawn.
  void arrivals() {
    for (std::size_t i = 0; i < executor_.size(); ++i) {
      if (!executor_.done(i) || counted_[i] != 0) continue;
      counted_[i] = 1;
      ++run_.tasks;
    }
    for (std::size_t i = 0; i < executor_.size(); ++i) {
      const int robot = static_cast<int>(i);
      if (counted_[i] == 0 || pending_.count(robot) != 0) continue;
      if (auto goal = tasks_.next(problem_, robot, executor_.state(i).head<2>(), pending_))
        pending_[robot] = *goal;
    }
  }

  /// Replans with the pending goals from now; false when the fleet keeps its plan.
  bool replanNow() {
    ReplanRecord record;
    record.time = static_cast<double>(now_) * dt_;
    record.goals = pending_.size();
    const auto started = Clock::now();
    std::optional<Plan> predicted = executor_.predicted();
    if (!predicted) {
      record.status = "prediction_deadlock";
      run_.replans.push_back(record);
      return false;
    }
    if (settings_.checkInputs) checkPredicted(*predicted);
    ReplanInput input;
    input.previous = std::move(*predicted);
    input.basedOn = fmt::format("predicted at {:.1f} s", record.time);
    input.t0 = 0.0;
    input.commit = settings_.commit;
    input.goals = pending_;
    input.warm = warm_;
    Plan next;
    const auto replanStarted = Clock::now();
    try {
      next = replan(problem_, input, requestFor(run_.replans.size() + 1));
      record.status = toString(next.status);
    } catch (const InputError& e) {
      spdlog::warn("lifelong {} {}: replan refused at {:.1f} s: {}", run_.kind, run_.mode, record.time,
                   e.what());
      record.status = "refused";
    }
    record.replanS = secondsSince(replanStarted);
    const bool solved = next.status == PlanStatus::Solved;
    if (solved) {
      record.warm = next.stats.count("replan_warm") != 0 && next.stats.at("replan_warm") > 0.0;
      record.replanned = next.continuation ? next.continuation->replannedRobots.size() : 0;
      Problem fromNow = problem_;
      for (const auto& [robot, goal] : pending_) fromNow.robots[static_cast<std::size_t>(robot)].goal = goal;
      const auto deriveStarted = Clock::now();
      // The replan continued the predicted plan, whose dependencies are not known; the robots
      // never held since the executed plan started are at its step ticks() and keep it from there
      // (deriveReplanDependencies finds which): their pairs' dependencies are the executed plan's.
      ExecutionDependencies deps =
          settings_.deriveInFull
              ? deriveDependencies(fromNow, next)
              : deriveReplanDependencies(fromNow, next, executor_.plan(), executor_.dependencies(),
                                         boundingRadii(problem_), executor_.ticks());
      record.deriveS = secondsSince(deriveStarted);
      if (settings_.checkInputs && !settings_.deriveInFull) checkDependencies(fromNow, next, deps);
      executor_.reset(std::move(next), std::move(deps));
      problem_ = std::move(fromNow);
      for (const auto& entry : pending_) counted_[static_cast<std::size_t>(entry.first)] = 0;
      pending_.clear();
    }
    record.latencyS = secondsSince(started);
    // Late: the robots have run through the committed motion; they hold until the plan is there.
    if (record.latencyS > settings_.commit)
      stall_ = static_cast<std::size_t>(std::ceil((record.latencyS - settings_.commit) / dt_));
    if (!solved)
      spdlog::warn("lifelong {} {}: replan at {:.1f} s {}", run_.kind, run_.mode, record.time, record.status);
    run_.replans.push_back(record);
    return solved;
  }

  void checkPredicted(const Plan& predicted) const {
    Problem fromNow = problem_;
    for (std::size_t i = 0; i < fromNow.robots.size(); ++i)
      fromNow.robots[i].start = predicted.result[i].states.front();
    const ValidationReport report = validatePlan(geometryOnly(fromNow), predicted);
    if (!report.valid())
      throw std::runtime_error(
          fmt::format("predicted plan at {} is not valid: {}", now_, report.violations.front().message));
  }

  /// The dependencies derived from the executed plan's are those derived from scratch.
  void checkDependencies(const Problem& fromNow, const Plan& next, const ExecutionDependencies& deps) const {
    const ExecutionDependencies scratch = deriveDependencies(fromNow, next);
    if (scratch.dependencies != deps.dependencies || scratch.couplings != deps.couplings)
      throw std::runtime_error(
          fmt::format("replan dependencies at {} differ from those derived from scratch", now_));
  }

  /// The whole executed run against the map: footprints, continuous in time.
  void checkExecuted() {
    Problem whole = initial_;
    for (std::size_t i = 0; i < whole.robots.size(); ++i) whole.robots[i].goal = executed_[i].states.back();
    Execution execution;
    execution.trajectories = executed_;
    Plan timing;
    timing.dt = dt_;
    const ValidationReport report = validateExecution(whole, timing, execution);
    run_.collisions = report.violations.size();
    if (!report.valid()) run_.firstViolation = report.violations.front().message;
  }

  const LifelongSettings& settings_;
  bool warm_;
  Tasks tasks_;
  std::mt19937_64 stops_;
  Problem problem_;  ///< the current goals (starts: the first ones)
  Problem initial_;
  LifelongRun run_;
  double dt_ = 0.1;
  std::size_t now_ = 0;
  std::size_t stall_ = 0;  ///< time steps the fleet still holds for a late replan
  Executor executor_;
  std::vector<Trajectory> executed_;
  std::vector<char> counted_;  ///< the robot's current goal was reached (and counted)
  std::vector<int> stopLeft_;
  std::map<int, Eigen::VectorXd> pending_;  ///< next goals not planned yet
};

}  // namespace

double quantile(std::vector<double> values, double q) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(values.size())));
  return values[std::min(values.size() - 1, rank == 0 ? 0 : rank - 1)];
}

int lifelongBenchmark(const LifelongSettings& settings) {
  std::vector<LifelongRun> runs;
  int unsafe = 0;
  for (const std::string& name : settings.kinds) {
    InstanceKind kind{};
    if (!parseInstanceKind(name, kind))
      throw std::invalid_argument(fmt::format("unknown map kind '{}'", name));
    for (const std::string& mode : settings.modes) {
      if (mode != "warm" && mode != "cold")
        throw std::invalid_argument(fmt::format("unknown mode '{}' (warm or cold)", mode));
    }
  }
  for (const std::string& name : settings.kinds) {
    InstanceKind kind{};
    parseInstanceKind(name, kind);
    for (const std::string& mode : settings.modes) {
      spdlog::info("lifelong {} {}: {} robots, {} simulated minutes", name, mode, settings.robots,
                   settings.minutes);
      Simulation simulation(settings, kind, mode == "warm");
      runs.push_back(simulation.run());
      const LifelongRun& r = runs.back();
      if (!r.error.empty()) spdlog::error("lifelong {} {}: {}", name, mode, r.error);
      if (r.collisions > 0) spdlog::error("lifelong {} {}: {}", name, mode, r.firstViolation);
      unsafe += (!r.error.empty() || r.collisions > 0 || r.deadlock) ? 1 : 0;
    }
  }
  writeLifelongReport(runs, settings, CIPHER_COMMIT);
  return unsafe;
}

}  // namespace bench

// Planning: the worker pool takes queued goals, plans each with cipher::runPlanner (its own
// deadline and cancel token, the threads it may use) and streams its progress as Feedback.

#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <thread>

#include "cipher/execution/dependencies.hpp"
#include "cipher/replanning/fleet_change.hpp"
#include "server_impl.hpp"

namespace cipher::server {

void Server::Impl::FeedbackStream::onEvent(const ProgressEvent& event) {
  msg::Feedback feedback;
  feedback.client_id(goal_.clientId);
  feedback.goal_id().uuid(goal_.id);
  feedback.server_id(impl_.id);
  feedback.sequence_number(++goal_.feedbackSequence);
  feedback.stamp_ns(protocol::nowNs());
  feedback.elapsed_s(secondsSince(started_));
  feedback.event(protocol::toWire(event));
  if (!impl_.feedbackWriter->write(&feedback)) {
    spdlog::warn("goal={} feedback {} not written", goal_.idText, feedback.sequence_number());
  }
  if (spdlog::should_log(spdlog::level::debug)) {  // describe() formats: only when it is logged
    spdlog::debug("goal={} progress seq={} {}", goal_.idText, feedback.sequence_number(), describe(event));
  }
}

void Server::Impl::workerLoop() {
  if (config.workerNiceness > 0) {
    // Linux: a thread's nice value is its own (setpriority on its thread id).
    errno = 0;
    if (setpriority(PRIO_PROCESS, static_cast<id_t>(gettid()), config.workerNiceness) != 0) {
      spdlog::warn("server={} cannot lower the planning threads' priority: {}", id, std::strerror(errno));
    }
  }
  for (;;) {
    std::shared_ptr<Goal> goal;
    std::size_t activeGoals = 0;
    {
      std::unique_lock<std::mutex> lock(mutex);
      workAvailable.wait(lock, [&] { return stopping || !queue.empty(); });
      if (queue.empty()) return;  // stopping and drained
      goal = queue.front();
      queue.pop_front();
      goal->running = true;
      ++active;
      activeGoals = active;
      markStatusDirty();
    }
    plan(goal, threadsFor(*goal, activeGoals));
    std::lock_guard<std::mutex> lock(mutex);
    --active;
    markStatusDirty();
  }
}

std::map<std::string, std::string> Server::Impl::threadsFor(const Goal& goal, std::size_t running) const {
  std::map<std::string, std::string> options = goal.request.options;
  const auto planner = registry.create(goal.request.planner);
  if (!planner || !planner->params().has("threads")) return options;
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  const unsigned busy =
      static_cast<unsigned>(std::min<std::size_t>(running > 0 ? running - 1 : 0, cores - 1));
  const unsigned free = cores - busy;
  unsigned threads =
      config.planningThreads > 0 ? config.planningThreads : std::max(1u, cores / config.workers);
  if (const auto it = options.find("threads"); it != options.end()) {
    threads = static_cast<unsigned>(std::max(1L, std::strtol(it->second.c_str(), nullptr, 10)));
  }
  options["threads"] = std::to_string(std::min(threads, free));
  return options;
}

namespace {

// A replan of a kept plan whose dependencies are at hand: only the pairs the replan changed are
// derived (deriveReplanDependencies: the same dependencies as deriveDependencies, in less time).
std::optional<ExecutionDependencies> reusedDependencies(const Problem& problem, const Plan& plan,
                                                        const std::optional<ReplanInput>& replan,
                                                        const std::vector<double>& baseRadii) {
  if (!replan || !replan->previous.execution || baseRadii.empty() || !plan.continuation) return std::nullopt;
  const Plan& previous = replan->previous;
  try {
    const auto first = static_cast<std::size_t>(std::llround(replan->t0 / previous.dt));
    return deriveReplanDependencies(problem, plan, previous, *previous.execution, baseRadii, first,
                                    previousIndices(*plan.continuation, previous.result.size()));
  } catch (const std::invalid_argument& e) {
    spdlog::warn("replan dependencies derived in full: {}", e.what());
    return std::nullopt;
  }
}

}  // namespace

void Server::Impl::finishPlan(Goal& goal, Plan plan, protocol::OutgoingResult& sent) const {
  msg::Result& result = sent.header;
  if (plan.status == PlanStatus::Solved && !goal.withoutDependencies) {
    const auto started = Clock::now();
    std::optional<ExecutionDependencies> reused =
        reusedDependencies(goal.problem, plan, goal.replan, goal.baseRadii);
    plan.stats["dependencies_reused"] = reused ? 1.0 : 0.0;
    plan.execution = reused ? std::move(*reused) : deriveDependencies(goal.problem, plan);
    plan.stats["dependencies_s"] = secondsSince(started);
  }
  protocol::fillResultHeader(result, plan);
  if (plan.status == PlanStatus::Failed) result.error_code(msg::ERROR_NO_PLAN_FOUND);
  if (plan.status == PlanStatus::Solved) {
    // Moved, not copied: encoded straight from here, and kept for re-delivery.
    for (std::size_t i = 0; i < plan.result.size(); ++i) {
      const RobotTypePtr type = i < goal.problem.robots.size() ? goal.problem.robots[i].type : nullptr;
      protocol::shapeOf(i, plan.result[i], type.get());  // throws for mixed state sizes
      sent.types.push_back(type);
    }
    sent.trajectories = std::move(plan.result);
    goal.decomposition = std::move(plan.decomposition);
  }
}

void Server::Impl::plan(const std::shared_ptr<Goal>& goal, std::map<std::string, std::string> options) {
  goal->request.options = std::move(options);
  spdlog::info("goal={} planning started planner={} threads={}", goal->idText, goal->request.planner,
               goal->request.options.count("threads") != 0 ? goal->request.options.at("threads") : "-");
  auto sent = resultFor(*goal);
  msg::Result& result = sent->header;
  FeedbackStream feedback(*this, *goal);
  try {
    if (goal->replan && !goal->fleet.empty()) {
      // The plan is one of the changed fleet: its robots' types (result) and dependencies.
      ChangedFleet changed = applyFleetChange(goal->problem, *goal->replan, goal->fleet);
      Plan plan = replanFleet(changed, goal->fleet.removed, goal->request, &feedback, goal->cancel);
      goal->problem = std::move(changed.instance);
      finishPlan(*goal, std::move(plan), *sent);
    } else {
      finishPlan(*goal,
                 goal->replan ? replan(goal->problem, *goal->replan, goal->request, &feedback, goal->cancel)
                              : runPlanner(goal->problem, goal->request, registry, &feedback, goal->cancel),
                 *sent);
    }
  } catch (const InputError& e) {
    const detail::Rejection r = detail::rejectionOf(e);
    result.status(msg::STATUS_REJECTED);
    result.error_code(r.code);
    result.error_field(r.field);
    result.error_robot(r.robot);
    result.message(r.message);
  } catch (const std::exception& e) {
    sent->trajectories.clear();
    result.status(msg::STATUS_ABORTED);
    result.error_code(msg::ERROR_INTERNAL);
    result.message(fmt::format("internal error: {}", e.what()));
  }
  spdlog::info(
      "goal={} finished status={} planning_time={:.3f}s makespan={:.1f}s sum_of_costs={:.2f} feedback={}{}",
      goal->idText, protocol::toString(result.status()), result.planning_time_s(), result.makespan_s(),
      result.sum_of_costs(), goal->feedbackSequence.load(),
      result.message().empty() ? "" : " reason=" + result.message());
  publishResult(goal, std::move(sent));
}

}  // namespace cipher::server

// Replanning on the server (protocol 6): solved plans kept for replans that name them by goal id,
// how long and how many, and replans that arrive while the plan they continue is still being made.

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>

#include "server_impl.hpp"

namespace cipher::server {

namespace {

// Ids of plans no longer kept that are still told apart from ids never seen.
constexpr std::size_t kExpiredRemembered = 4096;

detail::Rejection refusal(msg::ErrorCode code, std::string message) {
  return {code, "replan.based_on", -1, std::move(message)};
}

Plan keptPlanOf(const protocol::OutgoingResult& result) {
  Plan plan;
  plan.status = PlanStatus::Solved;
  plan.planner = result.header.planner();
  plan.dt = result.header.dt();
  plan.result = result.trajectories;
  return plan;
}

/// The kept plan's dependencies and its robots' radii, for the replan's dependencies
/// (deriveReplanDependencies); nothing when the plan has none or a robot has no type.
void reuseDependencies(const protocol::OutgoingResult& result, Plan& previous, std::vector<double>& radii) {
  radii.clear();
  if (!result.header.has_dependencies() || result.types.size() != result.trajectories.size()) return;
  for (const RobotTypePtr& type : result.types) {
    if (!type) {
      radii.clear();
      return;
    }
    radii.push_back(type->footprint.boundingRadius());
  }
  ExecutionDependencies deps;
  deps.dependencies.reserve(result.header.dependencies().size());
  for (const msg::ExecutionDependency& d : result.header.dependencies())
    deps.dependencies.push_back({d.robot(), d.step(), d.after(), d.reached()});
  for (const msg::ExecutionCoupling& c : result.header.couplings())
    deps.couplings.push_back({c.a(), c.b(), c.step()});
  previous.execution = std::move(deps);
}

}  // namespace

bool Server::Impl::mayContinue(const Owner& owner, const GuidPrefix_t& requester) const {
  // Without DDS-Security no participant is authenticated: the plan's id (random, 122 bits, in
  // its owner's plan files) is what entitles a replan, so a fleet manager's new process (or the
  // CLI) can continue its plans. With it, the authenticated identity decides (mayControl).
  return config.securityDir.empty() || mayControl(owner, requester);
}

Server::Impl::Base Server::Impl::resolveBaseLocked(Goal& goal, const GuidPrefix_t& requester) {
  const GoalIdBytes base = *goal.basedOn;
  const std::string text = protocol::toString(base);
  expirePlansLocked(Clock::now());
  if (auto pending = goals.find(base); pending != goals.end() && pending->second.get() != &goal) {
    if (!mayContinue(pending->second->owner, requester)) {
      throw detail::ServiceError(refusal(
          msg::ERROR_NOT_OWNER, fmt::format("the plan of goal {} belongs to another participant", text)));
    }
    return Base::Pending;
  }
  if (auto kept = keptPlans.find(base); kept != keptPlans.end()) {
    if (!mayContinue(kept->second.owner, requester)) {
      throw detail::ServiceError(refusal(
          msg::ERROR_NOT_OWNER, fmt::format("the plan of goal {} belongs to another participant", text)));
    }
    goal.replan->previous = keptPlanOf(*kept->second.result);
    goal.replan->previous.decomposition = kept->second.decomposition;
    if (!goal.withoutDependencies)
      reuseDependencies(*kept->second.result, goal.replan->previous, goal.baseRadii);
    goal.baseLoaded = true;
    return Base::Ready;
  }
  if (auto gone = expiredPlans.find(base); gone != expiredPlans.end()) {
    throw detail::ServiceError(refusal(
        msg::ERROR_PLAN_EXPIRED,
        fmt::format("the plan of goal {} is no longer kept by this server ({}); send the plan itself instead",
                    text, gone->second)));
  }
  if (auto done = finished.find(base); done != finished.end() && mayContinue(done->second.owner, requester)) {
    const msg::GoalStatus status = done->second.result->header.status();
    throw detail::ServiceError(refusal(
        msg::ERROR_PLAN_NOT_SOLVED,
        fmt::format("goal {} ended {}: it has no plan to continue", text, protocol::toString(status))));
  }
  throw detail::ServiceError(
      refusal(msg::ERROR_UNKNOWN_PLAN,
              fmt::format("this server never had a plan of goal {} (based_on names the goal id "
                          "whose result is the plan being followed)",
                          text)));
}

void Server::Impl::admitReplanBase(Goal& goal, const GuidPrefix_t& prefix) {
  Base base = Base::Pending;
  {
    std::lock_guard<std::mutex> lock(mutex);
    base = resolveBaseLocked(goal, prefix);
  }
  if (base == Base::Ready) checkReplan(goal);
}

void Server::Impl::checkReplan(const Goal& goal) {
  (void)cipher::checkReplan(goal.problem, *goal.replan, goal.fleet);
}

bool Server::Impl::enqueueLocked(const std::shared_ptr<Goal>& goal, detail::Rejection& failed) {
  if (goal->basedOn && !goal->baseLoaded) {
    try {
      if (resolveBaseLocked(*goal, goal->clientPrefix) == Base::Pending) {
        waitingForBase.emplace(*goal->basedOn, goal);
        spdlog::info("goal={} waits for goal={}: its plan is not done yet", goal->idText,
                     protocol::toString(*goal->basedOn));
        return true;
      }
    } catch (const detail::ServiceError& e) {
      failed = e.rejection;
      return false;
    }
  }
  queue.push_back(goal);
  workAvailable.notify_one();
  return true;
}

void Server::Impl::keepPlanLocked(const Goal& goal,
                                  const std::shared_ptr<const protocol::OutgoingResult>& result) {
  if (config.planKeepCount == 0 || config.planKeepS <= 0.0) return;
  const std::size_t bytes = result->memoryBytes();
  const auto keep =
      std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(config.planKeepS));
  keptPlans[goal.id] = {result, goal.decomposition, goal.owner, Clock::now() + keep, bytes};
  keptOrder.push_back(goal.id);
  keptBytes += bytes;
  while (!keptOrder.empty() &&
         (keptPlans.size() > config.planKeepCount || keptBytes > config.planKeepBytes)) {
    forgetPlanLocked(keptOrder.front(),
                     keptPlans.size() > config.planKeepCount
                         ? fmt::format("more than plan_keep_count = {} plans", config.planKeepCount)
                         : fmt::format("the kept plans held more than plan_keep_mb = {:.0f} MB",
                                       static_cast<double>(config.planKeepBytes) / double(1 << 20)));
  }
}

void Server::Impl::forgetPlanLocked(GoalIdBytes planId, std::string why) {
  auto it = keptPlans.find(planId);
  if (it == keptPlans.end()) return;
  keptBytes -= it->second.bytes;
  keptPlans.erase(it);
  keptOrder.erase(std::remove(keptOrder.begin(), keptOrder.end(), planId), keptOrder.end());
  spdlog::debug("goal={} plan no longer kept: {}", protocol::toString(planId), why);
  if (expiredPlans.emplace(planId, std::move(why)).second) expiredOrder.push_back(planId);
  while (expiredOrder.size() > kExpiredRemembered) {
    expiredPlans.erase(expiredOrder.front());
    expiredOrder.pop_front();
  }
}

void Server::Impl::expirePlansLocked(Clock::time_point now) {
  // keptOrder is the order plans were kept, and each is kept equally long: oldest expire first.
  while (!keptOrder.empty()) {
    const auto it = keptPlans.find(keptOrder.front());
    if (it == keptPlans.end()) {
      keptOrder.pop_front();
      continue;
    }
    if (it->second.expires > now) break;
    forgetPlanLocked(keptOrder.front(), fmt::format("kept for plan_keep_s = {} s", config.planKeepS));
  }
}

void Server::Impl::removeWaitingLocked(const std::shared_ptr<Goal>& goal) {
  for (auto it = waitingForBase.begin(); it != waitingForBase.end();) {
    it = it->second == goal ? waitingForBase.erase(it) : std::next(it);
  }
}

void Server::Impl::releaseWaiters(const GoalIdBytes& base) {
  std::vector<std::pair<std::shared_ptr<Goal>, detail::Rejection>> refused;
  std::vector<std::shared_ptr<Goal>> canceled;
  {
    std::lock_guard<std::mutex> lock(mutex);
    auto [first, last] = waitingForBase.equal_range(base);
    std::vector<std::shared_ptr<Goal>> waiters;
    for (auto it = first; it != last; ++it) waiters.push_back(it->second);
    waitingForBase.erase(first, last);
    for (const auto& goal : waiters) {
      if (!accepting) {
        canceled.push_back(goal);
        continue;
      }
      detail::Rejection why;
      if (!enqueueLocked(goal, why)) refused.emplace_back(goal, std::move(why));
    }
    if (!waiters.empty()) markStatusDirty();
  }
  for (const auto& goal : canceled) cancelQueued(goal, "the server is shutting down");
  for (const auto& [goal, why] : refused) refuse(goal, why);
}

void Server::Impl::refuse(const std::shared_ptr<Goal>& goal, const detail::Rejection& why) {
  auto result = resultFor(*goal);
  result->header.status(msg::STATUS_REJECTED);
  result->header.error_code(why.code);
  result->header.error_field(why.field);
  result->header.error_robot(why.robot);
  result->header.message(why.message);
  spdlog::warn("goal={} refused before planning: {}", goal->idText, why.message);
  publishResult(goal, std::move(result));
}

}  // namespace cipher::server

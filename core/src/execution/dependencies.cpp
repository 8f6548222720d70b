#include "cipher/execution/dependencies.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <random>
#include <stdexcept>
#include <utility>

#include "dependency_builder.hpp"

// Why the dependencies keep robots apart under any delays. Each robot i executes its steps in
// order and is always at a state q_i or taking its step q_i; what it occupies is then a part of
// the disk swept along its step q_i (radius: its bounding radius). Two steps "touch" when those
// swept disks do. Invariant: two robots never occupy touching parts. For touching steps a of i
// and b of j with a < b, j starts b only after i has finished a (a dependency); with a == b, one
// of them goes first only if it keeps clear of the other where the other waits (the waiting
// robot's state vs the moving robot's step, before and after), else both take the step in the
// same time step, as the plan does (a coupling; the plan keeps them apart at every instant).
// Suppose i and j occupy touching parts, i at q_i <= q_j. If j waits at its state q_j (the end
// of its step q_j - 1, which then touches i's step q_i): q_j - 1 > q_i contradicts the dependency
// of j's step q_j - 1 on i's step q_i; q_j - 1 == q_i means j went first at that index, and the
// order was chosen only if i's step keeps clear of j's state q_j. If j moves, its step q_j touches
// i's step q_i: q_j > q_i contradicts the dependency, q_j == q_i the order or the coupling. Orders
// at one index form no cycle (checked; a cycle becomes couplings), and every dependency points to
// an earlier or the same index, so the robots at the lowest index can always move: no deadlock.

namespace cipher {

std::vector<double> boundingRadii(const Problem& problem) {
  std::vector<double> radius;
  radius.reserve(problem.robots.size());
  for (const Robot& r : problem.robots) radius.push_back(r.radius());
  return radius;
}

ExecutionDependencies deriveDependencies(const Problem& problem, const Plan& plan) {
  if (plan.result.size() != problem.robots.size()) {
    throw std::invalid_argument(fmt::format("deriveDependencies: {} trajectories for {} robots",
                                            plan.result.size(), problem.robots.size()));
  }
  return execution_detail::DependencyBuilder(plan, boundingRadii(problem)).build();
}

ExecutionSchedule::ExecutionSchedule(const Plan& plan, const ExecutionDependencies& deps) {
  const std::size_t n = plan.result.size();
  last_.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i) last_[i] = plan.result[i].states.size() - 1;
  waitsFor_.resize(n);
  for (const Dependency& d : deps.dependencies)
    waitsFor_[static_cast<std::size_t>(d.robot)].emplace(d.step, Wait{d.after, d.reached});
  partners_.resize(n);
  for (const Coupling& c : deps.couplings) {
    partners_[static_cast<std::size_t>(c.a)].emplace(c.step, c.b);
    partners_[static_cast<std::size_t>(c.b)].emplace(c.step, c.a);
  }
}

bool ExecutionSchedule::advance(std::vector<std::size_t>& q, const std::vector<char>& stopped,
                                std::vector<char>& moving) const {
  const std::size_t n = q.size();
  moving.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    if (q[i] >= last_[i] || stopped[i] != 0) continue;
    moving[i] = 1;
    const auto range = waitsFor_[i].equal_range(q[i]);
    for (auto d = range.first; d != range.second; ++d) {
      if (q[static_cast<std::size_t>(d->second.after)] < d->second.reached) moving[i] = 0;
    }
  }
  // Coupled robots move together or not at all.
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t i = 0; i < n; ++i) {
      if (moving[i] == 0) continue;
      const auto range = partners_[i].equal_range(q[i]);
      for (auto p = range.first; p != range.second; ++p) {
        const auto j = static_cast<std::size_t>(p->second);
        const bool together = moving[j] != 0 && q[j] == q[i];
        if (!together && q[j] < q[i] + 1) {
          moving[i] = 0;
          changed = true;
          break;
        }
      }
    }
  }
  bool any = false;
  for (std::size_t i = 0; i < n; ++i) {
    if (moving[i] == 0) continue;
    ++q[i];
    any = true;
  }
  return any;
}

Execution simulateExecution(const Plan& plan, const ExecutionDependencies& deps,
                            const DelaySettings& delays) {
  const std::size_t n = plan.result.size();
  const ExecutionSchedule schedule(plan, deps);
  Execution out;
  out.trajectories.resize(n);
  std::vector<std::size_t> q(n, 0);
  std::vector<int> stopLeft(n, 0);
  std::size_t planSteps = 0;
  for (std::size_t i = 0; i < n; ++i) {
    planSteps = std::max(planSteps, schedule.last(i));
    out.trajectories[i].states.push_back(plan.result[i].states.front());
  }
  std::mt19937_64 rng(delays.seed);
  std::uniform_real_distribution<double> coin(0.0, 1.0);
  std::uniform_int_distribution<int> length(1, std::max(1, delays.maxStopSteps));
  const std::size_t limit =
      10 * (planSteps + 1) + 1000 * static_cast<std::size_t>(std::max(1, delays.maxStopSteps));
  std::vector<char> stopped(n, 0);
  std::vector<char> moving(n, 0);
  for (std::size_t tick = 0; tick < limit; ++tick) {
    bool unfinished = false;
    bool anyStopped = false;
    for (std::size_t i = 0; i < n; ++i) {
      stopped[i] = 0;
      if (q[i] >= schedule.last(i)) continue;
      unfinished = true;
      if (stopLeft[i] == 0 && coin(rng) < delays.stopProbability) stopLeft[i] = length(rng);
      if (stopLeft[i] > 0) {
        --stopLeft[i];
        ++out.stopped;
        anyStopped = true;
        stopped[i] = 1;
      }
    }
    if (!unfinished) break;
    const bool anyMoved = schedule.advance(q, stopped, moving);
    for (std::size_t i = 0; i < n; ++i) {
      if (moving[i] == 0 && q[i] < schedule.last(i) && stopLeft[i] == 0) ++out.waited;
      out.trajectories[i].states.push_back(plan.result[i].states[q[i]]);
    }
    ++out.steps;
    if (!anyMoved && !anyStopped) {
      out.deadlock = true;
      break;
    }
  }
  for (Trajectory& t : out.trajectories) {
    while (t.states.size() > 1 && t.states.back() == t.states[t.states.size() - 2]) t.states.pop_back();
  }
  return out;
}

Problem geometryOnly(const Problem& problem) {
  Problem out = problem;
  std::map<const RobotType*, RobotTypePtr> made;
  for (Robot& r : out.robots) {
    auto& type = made[r.type.get()];
    if (!type) {
      auto copy = std::make_shared<RobotType>(*r.type);
      copy->propagate = {};
      copy->geometricSupported = true;
      copy->maxSpeed = 1e9;
      type = copy;
    }
    r.type = type;
  }
  return out;
}

ValidationReport validateExecution(const Problem& problem, const Plan& plan, const Execution& run) {
  Plan executed;
  executed.status = PlanStatus::Solved;
  executed.dt = plan.dt;
  executed.result = run.trajectories;
  return validatePlan(geometryOnly(problem), executed);
}

}  // namespace cipher

// The execution dependencies of a replan from those of the plan it continues: deriveDependencies'
// pieces (dependency_builder.hpp) run only where the replan changed something.
//
// Why the result is deriveDependencies(problem, next), entry for entry. Call a robot of `next`
// kept when its positions are those of its previous trajectory from step f = firstStep on (as
// many, each equal), its bounding radius is the one the previous dependencies were derived with,
// and a run of waits across step f starts at f on the same segment as it did before f (then its
// elements are the previous ones from f on, a run across f cut at f: same segments, same tests).
// Every other robot is fresh. deriveDependencies' raw entries of a robot waiting for another come
// from the touching pairs of their elements (`after`) and from the orders of their touching steps
// with the same index; compress then keeps, per pair, the entries where the state to wait for
// increases. For two kept robots:
// - `after` gives, for steps k >= f + 1 waiting for states > f, the same entries as before (the
//   elements from f on are the previous ones; a run cut at f starts its waits at f + 1 either way)
//   and, from elements before f, only states <= f. Every new entry waits for a state > f (in the
//   previous plan's numbering), every previous entry before f for one <= f (an entry's state is
//   at most its step + 1): the previous compressed entries with step >= f and state > f, shifted
//   by f, are the new compressed entries, as long as the same-index orders are the same.
// - A same-index order at step m (an entry [robot, m, after, m + 1]; `after` never gives a state
//   above its step) or coupling of two kept robots at m >= f is in the previous dependencies, so
//   their touching same-index pairs are known without a test. Which pairs are ordered and which
//   coupled is not pairwise: orders that would wait in a circle through a fresh robot become
//   couplings. So every step index is ordered again with all its pairs (kept ones from the
//   previous dependencies, the others found now); a kept pair whose outcome differs from the
//   previous one is derived from scratch, as pairs with a fresh robot are.

#include <fmt/format.h>

#include <algorithm>
#include <iterator>
#include <set>
#include <stdexcept>
#include <tuple>
#include <utility>

#include "cipher/execution/dependencies.hpp"
#include "dependency_builder.hpp"

namespace cipher {

namespace {

using execution_detail::Order;
using execution_detail::SameIndexOutcome;

/// Whether `now` is `old` from step `first` on with the same elements (see the top of the file).
bool continuesWithSameElements(const Trajectory& old, const Trajectory& now, std::size_t first) {
  if (old.states.size() <= first || now.states.size() != old.states.size() - first) return false;
  for (std::size_t k = 0; k < now.states.size(); ++k) {
    if (now.states[k].size() < 2 || old.states[first + k].size() < 2) return false;
    if (now.states[k].head<2>() != old.states[first + k].head<2>()) return false;
  }
  if (first == 0 || now.states.size() < 2) return true;
  const std::size_t start = execution_detail::elementStart(old, first);
  return start == first || (old.states[start].head<2>() == old.states[first].head<2>() &&
                            old.states[start + 1].head<2>() == old.states[first + 1].head<2>());
}

void checkSizes(const Problem& problem, const Plan& next, const Plan& previous,
                const std::vector<double>& previousRadii, const std::vector<int>& previousIndex) {
  const std::size_t n = next.result.size();
  if (n != problem.robots.size()) {
    throw std::invalid_argument(
        fmt::format("deriveReplanDependencies: {} trajectories for {} robots", n, problem.robots.size()));
  }
  if (previousRadii.size() != previous.result.size()) {
    throw std::invalid_argument(fmt::format("deriveReplanDependencies: {} radii for {} previous trajectories",
                                            previousRadii.size(), previous.result.size()));
  }
  if (previousIndex.empty() && previous.result.size() != n) {
    throw std::invalid_argument(
        fmt::format("deriveReplanDependencies: {} robots, {} before, and no previous indices", n,
                    previous.result.size()));
  }
  if (!previousIndex.empty() && previousIndex.size() != n) {
    throw std::invalid_argument(
        fmt::format("deriveReplanDependencies: {} previous indices for {} robots", previousIndex.size(), n));
  }
  std::vector<char> seen(previous.result.size(), 0);
  for (const int o : previousIndex) {
    if (o < -1 || o >= static_cast<int>(previous.result.size()) ||
        (o >= 0 && seen[static_cast<std::size_t>(o)]++ != 0))
      throw std::invalid_argument(
          fmt::format("deriveReplanDependencies: previous index {} is not a robot's or twice", o));
  }
}

}  // namespace

ExecutionDependencies deriveReplanDependencies(const Problem& problem, const Plan& next, const Plan& previous,
                                               const ExecutionDependencies& previousDeps,
                                               const std::vector<double>& previousRadii,
                                               std::size_t firstStep, const std::vector<int>& previousIndex) {
  checkSizes(problem, next, previous, previousRadii, previousIndex);
  const std::size_t n = next.result.size();
  const std::vector<double> radius = boundingRadii(problem);
  // Kept robots: by index in the previous plan, the new index.
  std::vector<int> keptAs(previous.result.size(), -1);
  std::vector<char> fresh(n, 1);
  std::size_t kept = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const int o = previousIndex.empty() ? static_cast<int>(i) : previousIndex[i];
    if (o < 0) continue;
    const auto old = static_cast<std::size_t>(o);
    if (radius[i] != previousRadii[old] ||
        !continuesWithSameElements(previous.result[old], next.result[i], firstStep))
      continue;
    keptAs[old] = static_cast<int>(i);
    fresh[i] = 0;
    ++kept;
  }
  if (kept == 0) return deriveDependencies(problem, next);
  const auto keptIndex = [&](int old) {
    return old >= 0 && static_cast<std::size_t>(old) < keptAs.size() ? keptAs[static_cast<std::size_t>(old)]
                                                                     : -1;
  };

  execution_detail::DependencyBuilder builder(next, radius);
  builder.touchPairsWith(fresh);
  // The kept pairs' same-index outcomes as the previous derivation found them, from t0 on.
  std::vector<SameIndexOutcome> before;
  for (const Dependency& d : previousDeps.dependencies) {
    if (d.reached != d.step + 1 || d.step < firstStep) continue;
    const int robot = keptIndex(d.robot);
    const int other = keptIndex(d.after);
    if (robot < 0 || other < 0) continue;
    before.push_back({d.step - firstStep, std::min(robot, other), std::max(robot, other),
                      other < robot ? Order::LowerFirst : Order::HigherFirst});
  }
  for (const Coupling& c : previousDeps.couplings) {
    const int a = keptIndex(c.a);
    const int b = keptIndex(c.b);
    if (c.step < firstStep || a < 0 || b < 0) continue;
    before.push_back({c.step - firstStep, std::min(a, b), std::max(a, b), Order::Together});
  }
  std::sort(before.begin(), before.end());
  for (const SameIndexOutcome& o : before) builder.addSameIndexPair(o.step, o.lower, o.higher);
  const std::vector<SameIndexOutcome> outcomes = builder.orderSameIndexSteps();

  // Kept pairs whose same-index outcome changed (a circle through a fresh robot, or one no
  // longer there): derived from scratch.
  std::vector<SameIndexOutcome> now;
  for (const SameIndexOutcome& o : outcomes) {
    if (fresh[static_cast<std::size_t>(o.lower)] == 0 && fresh[static_cast<std::size_t>(o.higher)] == 0)
      now.push_back(o);
  }
  std::vector<SameIndexOutcome> changed;
  std::set_symmetric_difference(before.begin(), before.end(), now.begin(), now.end(),
                                std::back_inserter(changed));
  std::set<std::pair<int, int>> rederived;
  for (const SameIndexOutcome& o : changed) rederived.emplace(o.lower, o.higher);
  for (const auto& [lower, higher] : rederived) builder.touchRobots(lower, higher);
  const auto derivedNow = [&](int a, int b) {
    return fresh[static_cast<std::size_t>(a)] != 0 || fresh[static_cast<std::size_t>(b)] != 0 ||
           rederived.count({std::min(a, b), std::max(a, b)}) != 0;
  };

  ExecutionDependencies out;
  std::vector<Dependency> raw = builder.takeWaits();
  for (const SameIndexOutcome& o : outcomes) {
    if (o.order == Order::Together) {
      out.couplings.push_back({o.lower, o.higher, o.step});
    } else if (derivedNow(o.lower, o.higher)) {
      raw.push_back(execution_detail::orderDependency(o));
    }
  }
  const std::vector<Dependency> derived = execution_detail::compress(std::move(raw));
  // The other kept pairs: the previous entries from t0 on.
  std::vector<Dependency> shifted;
  shifted.reserve(previousDeps.dependencies.size());
  for (const Dependency& d : previousDeps.dependencies) {
    if (d.step < firstStep || d.reached <= firstStep) continue;
    const int robot = keptIndex(d.robot);
    const int other = keptIndex(d.after);
    if (robot < 0 || other < 0 || derivedNow(robot, other)) continue;
    shifted.push_back({robot, d.step - firstStep, other, d.reached - firstStep});
  }
  const auto byRobotStepAfter = [](const Dependency& x, const Dependency& y) {
    return std::tie(x.robot, x.step, x.after) < std::tie(y.robot, y.step, y.after);
  };
  // Kept robots keep their order when the fleet changes: then `shifted` is sorted already.
  if (!std::is_sorted(shifted.begin(), shifted.end(), byRobotStepAfter))
    std::sort(shifted.begin(), shifted.end(), byRobotStepAfter);
  out.dependencies.reserve(derived.size() + shifted.size());
  std::merge(derived.begin(), derived.end(), shifted.begin(), shifted.end(),
             std::back_inserter(out.dependencies), byRobotStepAfter);
  execution_detail::sortCouplings(out.couplings);
  return out;
}

}  // namespace cipher

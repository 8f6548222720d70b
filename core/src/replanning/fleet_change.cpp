// Robots joining and leaving at a replan: a renumbering of the instance, the previous plan and
// the replan input, so that replan() itself is unchanged (an added robot is a robot that rested
// at its start all along and reports it at t0).

#include "cipher/replanning/fleet_change.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>
#include <utility>

#include "cipher/model/errors.hpp"

namespace cipher {

namespace {

InputError bad(const std::string& field, int robot, const std::string& detail) {
  return InputError(InputErrorCode::InvalidValue, field, robot, detail);
}

// The entries of `byRobot` (goals or reported states) under the robots' new indices.
std::map<int, Eigen::VectorXd> renumbered(const std::map<int, Eigen::VectorXd>& byRobot,
                                          const std::vector<int>& newIndex, const char* field) {
  std::map<int, Eigen::VectorXd> out;
  for (const auto& [robot, value] : byRobot) {
    const bool known = robot >= 0 && static_cast<std::size_t>(robot) < newIndex.size();
    if (!known) continue;  // continuationOf names robots that do not exist
    if (newIndex[static_cast<std::size_t>(robot)] < 0) {
      throw bad(field, robot, fmt::format("robot {} is removed at t0: it has no {} to give", robot, field));
    }
    out[newIndex[static_cast<std::size_t>(robot)]] = value;
  }
  return out;
}

}  // namespace

ChangedFleet applyFleetChange(const Problem& instance, const ReplanInput& input, const FleetChange& change) {
  const std::size_t n = instance.robots.size();
  ChangedFleet out;
  out.newIndex.assign(n, 0);
  for (std::size_t k = 0; k < change.removed.size(); ++k) {
    const int robot = change.removed[k];
    const std::string field = fmt::format("remove[{}]", k);
    if (robot < 0 || static_cast<std::size_t>(robot) >= n) {
      throw bad(field, robot, fmt::format("no robot {}: the instance has {} robots", robot, n));
    }
    if (out.newIndex[static_cast<std::size_t>(robot)] < 0) throw bad(field, robot, "removed twice");
    out.newIndex[static_cast<std::size_t>(robot)] = -1;
  }
  if (change.removed.size() == n && change.added.empty()) {
    throw bad("remove", -1, "every robot is removed and none added: there is nothing to plan");
  }
  if (input.previous.result.size() != n) {
    throw bad(
        "result", -1,
        fmt::format("the previous plan has {} trajectories for {} robots", input.previous.result.size(), n));
  }
  out.instance = instance;
  out.instance.robots.clear();
  out.input = input;
  out.input.previous.result.clear();
  out.input.previous.execution.reset();
  for (std::size_t i = 0; i < n; ++i) {
    if (out.newIndex[i] < 0) continue;
    out.newIndex[i] = static_cast<int>(out.instance.robots.size());
    out.instance.robots.push_back(instance.robots[i]);
    out.input.previous.result.push_back(input.previous.result[i]);
  }
  out.input.goals = renumbered(input.goals, out.newIndex, "goals");
  out.input.states = renumbered(input.states, out.newIndex, "states");
  for (std::size_t k = 0; k < change.added.size(); ++k) {
    const Robot& robot = change.added[k];
    const std::string field = fmt::format("add[{}]", k);
    if (robot.type == nullptr) throw bad(field + ".type", -1, "has no robot type");
    for (const auto& [what, state] : {std::pair{"start", &robot.start}, std::pair{"goal", &robot.goal}}) {
      if (state->size() != robot.type->stateDim) {
        throw bad(field + "." + what, -1,
                  fmt::format("has {} numbers; type '{}' has {}", state->size(), robot.type->name,
                              robot.type->stateDim));
      }
      if (!state->allFinite()) {
        throw InputError(InputErrorCode::NonFiniteNumber, field + "." + what, -1, "is not finite");
      }
    }
    const int index = static_cast<int>(out.instance.robots.size());
    out.instance.robots.push_back(robot);
    Trajectory resting;
    resting.states.push_back(robot.start);
    out.input.previous.result.push_back(std::move(resting));
    out.input.states[index] = robot.start;  // it reports where it is, and holds it over the horizon
    out.added.push_back(index);
  }
  return out;
}

std::vector<int> previousIndices(const Continuation& continuation, std::size_t previousRobots) {
  std::vector<char> removed(previousRobots, 0);
  for (const int r : continuation.removedRobots) {
    if (r < 0 || static_cast<std::size_t>(r) >= previousRobots) {
      throw std::invalid_argument(
          fmt::format("removed robot {} is not one of the previous plan's {} robots", r, previousRobots));
    }
    removed[static_cast<std::size_t>(r)] = 1;
  }
  std::vector<int> out;
  for (std::size_t i = 0; i < previousRobots; ++i) {
    if (removed[i] == 0) out.push_back(static_cast<int>(i));
  }
  for (const int added : continuation.addedRobots) {
    if (added != static_cast<int>(out.size())) {
      throw std::invalid_argument(fmt::format("added robot {}: the added robots follow the {} kept ones",
                                              added, previousRobots - continuation.removedRobots.size()));
    }
    out.push_back(-1);
  }
  return out;
}

CheckedReplan checkReplan(const Problem& instance, const ReplanInput& input, const FleetChange& change) {
  CheckedReplan out;
  std::vector<int> added;
  if (change.empty()) {
    out.input = input;
    out.fromT0 = continuationOf(instance, input).fromT0;
  } else {
    ChangedFleet changed = applyFleetChange(instance, input, change);
    out.fromT0 = continuationOf(changed.instance, changed.input).fromT0;
    out.input = std::move(changed.input);
    added = std::move(changed.added);
  }
  for (const auto& entry : out.input.states) {
    if (std::find(added.begin(), added.end(), entry.first) == added.end())
      out.reported.push_back(entry.first);
  }
  return out;
}

Plan replanFleet(const Problem& instance, const ReplanInput& input, const FleetChange& change,
                 const PlanRequest& request, ProgressObserver* observer, CancelToken cancel) {
  if (change.empty()) return replan(instance, input, request, observer, std::move(cancel));
  return replanFleet(applyFleetChange(instance, input, change), change.removed, request, observer,
                     std::move(cancel));
}

Plan replanFleet(const ChangedFleet& changed, const std::vector<int>& removed, const PlanRequest& request,
                 ProgressObserver* observer, CancelToken cancel) {
  Plan plan = replan(changed.instance, changed.input, request, observer, std::move(cancel));
  if (plan.continuation) {
    plan.continuation->removedRobots = removed;
    std::sort(plan.continuation->removedRobots.begin(), plan.continuation->removedRobots.end());
    plan.continuation->addedRobots = changed.added;
    // An added robot is planned, not a robot that deviated from its plan: it is listed as added.
    auto& reported = plan.continuation->reportedRobots;
    reported.erase(std::remove_if(reported.begin(), reported.end(),
                                  [&](int r) {
                                    return std::find(changed.added.begin(), changed.added.end(), r) !=
                                           changed.added.end();
                                  }),
                   reported.end());
  }
  return plan;
}

}  // namespace cipher

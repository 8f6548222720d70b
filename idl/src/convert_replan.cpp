// Replanning on the wire (protocol 6): replan requests <-> ReplanInput, and the extras a result
// carries since then (execution dependencies, what a replanned plan continues).

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "cipher/protocol/convert.hpp"

namespace cipher::protocol {

namespace {

void requireFinite(double value, const std::string& field, int robot) {
  if (!std::isfinite(value)) {
    throw InputError(InputErrorCode::NonFiniteNumber, field, robot,
                     fmt::format("{} must be a finite number, got {}", field, value));
  }
}

Eigen::VectorXd vectorOf(const std::vector<double>& numbers, const std::string& field, int robot) {
  for (double x : numbers) requireFinite(x, field, robot);
  return Eigen::Map<const Eigen::VectorXd>(numbers.data(), static_cast<Eigen::Index>(numbers.size()));
}

// The entries of `goals` or `states` by robot: each index in [0, robots), none twice.
template <typename Entry, typename Numbers>
std::map<int, Eigen::VectorXd> byRobot(const std::vector<Entry>& entries, std::size_t robots,
                                       const char* list, const char* numbersKey, Numbers numbers) {
  std::map<int, Eigen::VectorXd> out;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const int robot = entries[i].robot();
    const std::string at = fmt::format("replan.{}[{}]", list, i);
    if (robot < 0 || static_cast<std::size_t>(robot) >= robots) {
      throw InputError(InputErrorCode::InvalidValue, at + ".robot", robot,
                       fmt::format("robot {} does not exist (the problem has {} robots)", robot, robots));
    }
    if (out.count(robot) != 0) {
      throw InputError(InputErrorCode::InvalidValue, at + ".robot", robot,
                       fmt::format("robot {} is listed twice in replan.{}", robot, list));
    }
    out[robot] = vectorOf(numbers(entries[i]), at + "." + numbersKey, robot);
  }
  return out;
}

Plan previousOf(const msg::ReplanRequest& wire, std::size_t robots) {
  if (wire.previous().size() != robots) {
    throw InputError(InputErrorCode::InvalidValue, "replan.previous", -1,
                     fmt::format("the previous plan has {} trajectories, the problem {} robots",
                                 wire.previous().size(), robots));
  }
  if (!(wire.previous_dt() > 0.0) || !std::isfinite(wire.previous_dt())) {
    throw InputError(InputErrorCode::InvalidValue, "replan.previous_dt", -1,
                     fmt::format("the previous plan's time step must be a positive number of seconds, got {}",
                                 wire.previous_dt()));
  }
  const std::size_t first = wire.previous_first_step();
  if (first * robots > msg::MAX_PREVIOUS_STEPS) {
    throw InputError(InputErrorCode::LimitExceeded, "replan.previous_first_step", -1,
                     fmt::format("the previous plan starts at step {} for {} robots, over the limit of {} "
                                 "robot-steps (MAX_PREVIOUS_STEPS)",
                                 first, robots, msg::MAX_PREVIOUS_STEPS));
  }
  msg::Result carrier;
  carrier.status(msg::STATUS_SUCCEEDED);
  carrier.dt(wire.previous_dt());
  carrier.trajectories(wire.previous());
  Plan previous;
  try {
    previous = planOf(carrier);
  } catch (const InputError& e) {
    throw InputError(InputErrorCode::InvalidValue, "replan.previous", e.robot(),
                     fmt::format("previous plan: {}", e.what()));
  }
  // The steps before previous_first_step were left out: each robot rests at its first state sent
  // there (never read: a replan starts at t0, at or after that step).
  for (Trajectory& t : previous.result) {
    if (first == 0 || t.states.empty()) continue;
    t.states.insert(t.states.begin(), first, t.states.front());
    if (!t.actions.empty()) t.actions.insert(t.actions.begin(), first, t.actions.front());
  }
  for (std::size_t i = 0; i < previous.result.size(); ++i) {
    const Trajectory& t = previous.result[i];
    if (t.states.empty()) {
      throw InputError(InputErrorCode::InvalidValue, "replan.previous", static_cast<int>(i),
                       fmt::format("robot {}: the previous plan has no states", i));
    }
    for (const auto& rows : {&t.states, &t.actions}) {
      for (const Eigen::VectorXd& row : *rows) {
        if (!row.allFinite()) {
          throw InputError(InputErrorCode::NonFiniteNumber, "replan.previous", static_cast<int>(i),
                           fmt::format("robot {}: the previous plan has a number that is not finite", i));
        }
      }
    }
  }
  return previous;
}

// The previous plan's trajectories from the step t0 is on (or the one before it) on: what a
// replan reads of it. `first` is that step; a robot that arrived before it is its last state.
std::vector<msg::RobotTrajectory> trimmedTrajectories(const ReplanInput& input, const Problem& problem,
                                                      std::uint32_t& first) {
  const Plan& previous = input.previous;
  const double steps = previous.dt > 0.0 && input.t0 > 0.0 ? std::floor(input.t0 / previous.dt + 1e-6) : 0.0;
  first = static_cast<std::uint32_t>(std::isfinite(steps) ? std::min(steps, 1e9) : 0.0);
  Plan trimmed;
  trimmed.status = previous.status;
  trimmed.dt = previous.dt;
  for (const Trajectory& t : previous.result) {
    Trajectory rest;
    if (!t.states.empty()) {
      const std::size_t from = std::min<std::size_t>(first, t.states.size() - 1);
      rest.states.assign(t.states.begin() + static_cast<std::ptrdiff_t>(from), t.states.end());
      if (from < t.actions.size()) {
        rest.actions.assign(t.actions.begin() + static_cast<std::ptrdiff_t>(from), t.actions.end());
      }
    }
    trimmed.result.push_back(std::move(rest));
  }
  msg::Result carrier;
  fillResult(carrier, problem, trimmed);
  return std::move(carrier.trajectories());
}

}  // namespace

bool isNil(const GoalIdBytes& id) {
  return std::all_of(id.begin(), id.end(), [](std::uint8_t b) { return b == 0; });
}

void fillReplan(msg::ReplanRequest& out, const ReplanInput& input, const std::optional<GoalIdBytes>& basedOn,
                const Problem& problem, const FleetChange& change) {
  out = msg::ReplanRequest();
  out.enabled(true);
  out.t0(input.t0);
  out.commit_s(input.commit);
  if (basedOn) {
    out.based_on().uuid(*basedOn);
  } else {
    out.based_on_name(input.basedOn);
    out.previous_dt(input.previous.dt);
    out.previous(trimmedTrajectories(input, problem, out.previous_first_step()));
  }
  for (const auto& [robot, goal] : input.goals) {
    msg::RobotGoalChange entry;
    entry.robot(robot);
    entry.goal().assign(goal.data(), goal.data() + goal.size());
    out.goals().push_back(std::move(entry));
  }
  for (const auto& [robot, state] : input.states) {
    msg::RobotStateReport report;
    report.robot(robot);
    report.state().assign(state.data(), state.data() + state.size());
    out.states().push_back(std::move(report));
  }
  out.removed().assign(change.removed.begin(), change.removed.end());
  if (!change.added.empty()) {
    Problem joining;
    joining.robots = change.added;
    out.added(toWire(joining).robots());
  }
}

FleetChange fleetChangeOf(const msg::ReplanRequest& wire, const Problem& problem,
                          const ProblemWireLimits& limits) {
  FleetChange change;
  change.removed.assign(wire.removed().begin(), wire.removed().end());
  if (wire.added().empty()) return change;
  // Resolved as the problem's own robots are: against its rows, then the built-in table.
  Problem rows;
  rows.robotTypes = problem.robotTypes;
  msg::Problem carrier = toWire(rows);
  carrier.robots(wire.added());
  try {
    change.added = fromWire(carrier, limits).robots;
  } catch (const InputError& e) {
    throw InputError(e.code(), fmt::format("replan.added[{}].{}", std::max(e.robot(), 0), e.field()), -1,
                     e.detail());
  }
  return change;
}

std::optional<GoalIdBytes> basedOnOf(const msg::ReplanRequest& wire) {
  const GoalIdBytes id = wire.based_on().uuid();
  if (isNil(id)) return std::nullopt;
  return id;
}

ReplanInput replanOf(const msg::ReplanRequest& wire, std::size_t robots) {
  ReplanInput input;
  requireFinite(wire.t0(), "replan.t0", -1);
  requireFinite(wire.commit_s(), "replan.commit_s", -1);
  input.t0 = wire.t0();
  input.commit = wire.commit_s();
  input.goals = byRobot(wire.goals(), robots, "goals", "goal",
                        [](const msg::RobotGoalChange& e) -> const std::vector<double>& { return e.goal(); });
  input.states =
      byRobot(wire.states(), robots, "states", "state",
              [](const msg::RobotStateReport& e) -> const std::vector<double>& { return e.state(); });
  const auto id = basedOnOf(wire);
  if (id) {
    if (!wire.previous().empty()) {
      throw InputError(InputErrorCode::InvalidValue, "replan.previous", -1,
                       "a replan names its previous plan by id (based_on) or sends it (previous), not both");
    }
    input.basedOn = toString(*id);
  } else {
    if (wire.previous().empty()) {
      throw InputError(
          InputErrorCode::MissingField, "replan.based_on", -1,
          "a replan needs its previous plan: the id of a plan this server keeps (based_on) or the "
          "plan itself (previous)");
    }
    input.previous = previousOf(wire, robots);
    input.basedOn = wire.based_on_name().empty() ? "sent with the request" : wire.based_on_name();
  }
  return input;
}

void fillResultExtras(msg::Result& result, const Plan& plan) {
  result.has_dependencies(plan.execution.has_value());
  result.dependencies().clear();
  result.couplings().clear();
  if (plan.execution) {
    result.dependencies().reserve(plan.execution->dependencies.size());
    for (const Dependency& d : plan.execution->dependencies) {
      msg::ExecutionDependency out;
      out.robot(d.robot);
      out.step(static_cast<std::uint32_t>(d.step));
      out.after(d.after);
      out.reached(static_cast<std::uint32_t>(d.reached));
      result.dependencies().push_back(out);
    }
    for (const Coupling& c : plan.execution->couplings) {
      msg::ExecutionCoupling out;
      out.a(c.a);
      out.b(c.b);
      out.step(static_cast<std::uint32_t>(c.step));
      result.couplings().push_back(out);
    }
  }
  msg::ReplanOutcome replan;
  if (plan.continuation) {
    const Continuation& c = *plan.continuation;
    replan.replanned(true);
    replan.based_on(c.basedOn);
    replan.from_s(c.from);
    replan.commit_s(c.commit);
    replan.replanned_robots(c.replannedRobots);
    replan.reported_robots(c.reportedRobots);
    replan.removed_robots(c.removedRobots);
    replan.added_robots(c.addedRobots);
  }
  result.replan(std::move(replan));
}

void fillPlanExtras(Plan& plan, const msg::Result& result) {
  plan.execution.reset();
  if (result.has_dependencies()) {
    ExecutionDependencies deps;
    deps.dependencies.reserve(result.dependencies().size());
    for (const msg::ExecutionDependency& d : result.dependencies())
      deps.dependencies.push_back({d.robot(), d.step(), d.after(), d.reached()});
    for (const msg::ExecutionCoupling& c : result.couplings())
      deps.couplings.push_back({c.a(), c.b(), c.step()});
    plan.execution = std::move(deps);
  }
  plan.continuation.reset();
  if (result.replan().replanned()) {
    const msg::ReplanOutcome& r = result.replan();
    Continuation c;
    c.basedOn = r.based_on();
    c.from = r.from_s();
    c.commit = r.commit_s();
    c.replannedRobots = r.replanned_robots();
    c.reportedRobots = r.reported_robots();
    c.removedRobots = r.removed_robots();
    c.addedRobots = r.added_robots();
    plan.continuation = std::move(c);
  }
}

}  // namespace cipher::protocol

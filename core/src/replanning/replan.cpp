#include "cipher/replanning/replan.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

#include "cipher/geometry/geometry.hpp"
#include "cipher/kinodynamic/steering.hpp"
#include "cipher/planning/registry.hpp"
#include "cipher/planning/seeds.hpp"
#include "cipher/prioritized/prioritized.hpp"
#include "cipher/replanning/warm_resolution.hpp"

namespace cipher {

namespace {

using Clock = std::chrono::steady_clock;

/// Tolerance of "t0 is on a step" (in steps) and of equal states.
constexpr double kOnStep = 1e-6;
constexpr double kSameState = 1e-9;
/// A reported state this far outside its type's state bounds is refused.
constexpr double kBoundSlack = 1e-9;
/// Rounds of releasing the kept robots a braking robot's lead-in would collide with.
constexpr int kLeadInRounds = 4;
/// A moving robot whose braking to rest would take more steps than this is refused (a custom
/// type's tiny deceleration, or a hostile state): no lead-in is that long.
constexpr double kMaxBrakingSteps = 1e5;
/// Commit horizons longer than this many steps are refused (no plan is that long).
constexpr double kMaxCommitSteps = 1e8;
/// Share of the time limit the warm attempts may use.
constexpr double kWarmShare = 1.0 / 3.0;
/// Seeds a warm attempt tries (its robots' RRT paths differ) before it counts as failed.
constexpr int kWarmSeeds = 4;
/// First coordinate (after seeds::kRetry) of the seeds of the further warm tries: apart from the
/// attempt numbers CIPHER uses.
constexpr std::uint64_t kWarmRetryStream = 1000;

InputError bad(const char* field, int robot, const std::string& detail) {
  return InputError(InputErrorCode::InvalidValue, field, robot, detail);
}

const Eigen::VectorXd& stateAt(const Trajectory& t, std::size_t k) {
  return t.states[std::min(k, t.states.size() - 1)];
}

/// The action taken at step k: the trajectory's, or none (zero, `dim` numbers) once it rests at its end.
Eigen::VectorXd actionAt(const Trajectory& t, std::size_t k, Eigen::Index dim) {
  if (k < t.actions.size()) return t.actions[k];
  return Eigen::VectorXd::Zero(dim);
}

/// The number of action components of `type`.
Eigen::Index actionDim(const RobotType& type) {
  return static_cast<Eigen::Index>(type.actionLower.size());
}

/// Appends to `t` (which ends at `t.states.back()`) `steps` steps of its type's braking
/// (kino::brakeToRest, the one braking rule of every planner), holding still (zero actions) once
/// at rest; with actions when `withActions`. The velocities of a state reached at rest are exactly
/// zero.
void appendBraking(Trajectory& t, const RobotType& type, std::size_t steps, bool withActions, double dt) {
  std::size_t k = 0;
  if (!atRest(type, t.states.back())) {
    const kino::PrimitiveTrack brake = kino::brakeToRest(type, t.states.back(), dt);
    for (; k < steps && k < brake.actions.size(); ++k) {
      t.states.push_back(brake.states[k + 1]);
      if (withActions) t.actions.push_back(brake.actions[k]);
    }
    if (atRest(type, t.states.back())) {
      for (const int c : type.velocityIndices) t.states.back()[c] = 0.0;
    }
  }
  for (; k < steps; ++k) {
    t.states.push_back(t.states.back());
    if (withActions) t.actions.push_back(Eigen::VectorXd::Zero(actionDim(type)));
  }
}

/// Refuses a robot whose braking from `state` would take more than kMaxBrakingSteps.
void checkBraking(const char* field, int robot, const RobotType& type, const Eigen::VectorXd& state,
                  double dt, const char* what) {
  const double steps = kino::brakingStepCount(type, state, dt);
  if (steps > kMaxBrakingSteps) {
    throw bad(field, robot,
              fmt::format(
                  "{}: braking to rest at type '{}''s action bounds would take {:.4g} s, more than {:.4g} s",
                  what, type.name, steps * dt, kMaxBrakingSteps * dt));
  }
}

std::size_t checkedStep(const Plan& previous, double t0, const char* field) {
  const double makespan = previous.makespan();
  if (!std::isfinite(t0) || t0 < 0.0 || t0 > makespan + kOnStep * previous.dt) {
    throw bad(field, -1, fmt::format("t0 = {} s is outside the previous plan, [0, {} s]", t0, makespan));
  }
  const double steps = t0 / previous.dt;
  const double k = std::round(steps);
  if (std::abs(steps - k) > kOnStep) {
    throw bad(
        field, -1,
        fmt::format("t0 = {} s is not on a step of the previous plan (dt = {} s): {:.6g} s or {:.6g} s are",
                    t0, previous.dt, std::floor(steps) * previous.dt, std::ceil(steps) * previous.dt));
  }
  return static_cast<std::size_t>(k);
}

void checkSize(const char* field, int robot, const RobotType& type, const Eigen::VectorXd& v) {
  if (v.size() != type.stateDim) {
    throw bad(field, robot,
              fmt::format("has {} numbers; type '{}' needs {}", v.size(), type.name, type.stateDim));
  }
  if (!v.allFinite()) throw InputError(InputErrorCode::NonFiniteNumber, field, robot, "is not finite");
}

void checkIndex(const char* field, int robot, std::size_t n) {
  if (robot < 0 || static_cast<std::size_t>(robot) >= n) {
    throw bad(field, robot, fmt::format("no such robot: the instance has {} robots (0 to {})", n, n - 1));
  }
}

/// checkProblem on the problem at t0, its errors said in the replan's terms: a start is a
/// reported state (field `states`), a goal a new goal (field `goals`).
void checkAtT0(const Problem& fromT0, const ReplanInput& input) {
  // A reported state on another robot: named as the reported robot's (checkProblem would name
  // whichever of the two comes later).
  for (const auto& entry : input.states) {
    const Robot& r = fromT0.robots[static_cast<std::size_t>(entry.first)];
    for (std::size_t j = 0; j < fromT0.robots.size(); ++j) {
      const Robot& other = fromT0.robots[j];
      if (static_cast<int>(j) == entry.first) continue;
      const double overlap = r.radius() + other.radius() - (r.startPosition() - other.startPosition()).norm();
      if (overlap > 0.0) {
        throw InputError(
            InputErrorCode::StartsOverlap, "states", entry.first,
            fmt::format("reported state overlaps robot {} at t0 ({} state; footprints overlap by "
                        "{:.3f} m)",
                        j, input.states.count(static_cast<int>(j)) != 0 ? "its reported" : "its planned",
                        overlap));
      }
    }
  }
  try {
    checkProblem(fromT0);
  } catch (const InputError& e) {
    const int robot = e.robot();
    const bool aboutGoal = e.field().rfind("goal", 0) == 0;
    const bool aboutStart = e.field().rfind("start", 0) == 0;
    if (aboutStart && robot >= 0) {
      const bool reported = input.states.count(robot) != 0;
      throw InputError(e.code(), "states", robot,
                       reported ? fmt::format("reported state: {}", e.detail())
                                : fmt::format("overlaps a reported state at t0: {}", e.detail()));
    }
    if (aboutGoal && robot >= 0)
      throw InputError(e.code(), "goals", robot, fmt::format("goal: {}", e.detail()));
    throw;
  }
}

/// The prefixes (every robot's motion from t0 over the commit horizon and any lead-in) checked
/// by the validator as a plan of their own; a robot may be moving at the end of its prefix (it
/// goes on), so only the rules of motion and collision apply.
ValidationReport prefixReport(const Problem& fromT0, const std::vector<Trajectory>& prefixes, double dt,
                              bool withActions) {
  Problem held = fromT0;
  for (std::size_t i = 0; i < held.robots.size(); ++i) held.robots[i].goal = prefixes[i].states.back();
  Plan prefix;
  prefix.status = PlanStatus::Solved;
  prefix.dt = dt;
  prefix.result = prefixes;
  ValidationOptions options;
  options.goalTolerance = 1e-6;
  options.restTolerance = std::numeric_limits<double>::infinity();
  options.requireActions = withActions;
  return validatePlan(held, prefix, options);
}

/// Robots holding a reported state over the commit horizon, or braking from it, must not touch
/// the others or leave the free space.
void checkPrefixes(const Problem& fromT0, const ContinuationProblem& c, double dt, const ReplanInput& input) {
  if (input.states.empty()) return;
  for (const Violation& v : prefixReport(fromT0, c.prefixes, dt, c.withActions).violations) {
    const bool reported = input.states.count(v.robot) != 0;
    if (v.kind == ViolationKind::RobotCollision) {
      const int robot = reported ? v.robot : v.otherRobot;
      throw bad("states", robot,
                fmt::format("holding or braking from its reported state over the commit horizon it would "
                            "collide: {}",
                            v.message));
    }
    // The others' prefixes are the previous plan's: the new plan's validation judges them.
    if (reported) {
      throw bad(
          "states", v.robot,
          fmt::format("holding or braking from its reported state over the commit horizon: {}", v.message));
    }
  }
}

}  // namespace

ContinuationProblem continuationOf(const Problem& instance, const ReplanInput& input) {
  const Plan& previous = input.previous;
  const std::size_t n = instance.robots.size();
  if (previous.status != PlanStatus::Solved) {
    throw bad("previous", -1,
              fmt::format("the previous plan is {}, not solved: there is nothing to continue",
                          toString(previous.status)));
  }
  if (previous.result.size() != n) {
    throw bad("previous", -1,
              fmt::format("the previous plan has {} trajectories for the instance's {} robots",
                          previous.result.size(), n));
  }
  if (!(previous.dt > 0.0) || !std::isfinite(previous.dt)) {
    throw bad("previous", -1, fmt::format("the previous plan's dt {} is not a positive number", previous.dt));
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (previous.result[i].states.empty()) throw bad("previous", static_cast<int>(i), "has no states");
  }
  ContinuationProblem c;
  c.firstStep = checkedStep(previous, input.t0, "t0");
  if (!std::isfinite(input.commit) || input.commit < 0.0 || input.commit / previous.dt > kMaxCommitSteps) {
    throw bad("commit", -1,
              fmt::format("commit = {} s: the commit horizon is a number of seconds >= 0", input.commit));
  }
  c.commitSteps = static_cast<std::size_t>(std::ceil(input.commit / previous.dt - kOnStep));
  for (const auto& [robot, goal] : input.goals) {
    checkIndex("goals", robot, n);
    checkSize("goals", robot, *instance.robots[static_cast<std::size_t>(robot)].type, goal);
  }
  for (const auto& [robot, state] : input.states) {
    checkIndex("states", robot, n);
    const RobotType& type = *instance.robots[static_cast<std::size_t>(robot)].type;
    checkSize("states", robot, type, state);
    for (std::size_t k = 0; k < type.stateLower.size() && k < static_cast<std::size_t>(state.size()); ++k) {
      const double v = state[static_cast<Eigen::Index>(k)];
      if (v < type.stateLower[k] - kBoundSlack || v > type.stateUpper[k] + kBoundSlack) {
        throw bad("states", robot,
                  fmt::format("{} = {} is outside type '{}''s bounds [{}, {}]", type.stateNames[k], v,
                              type.name, type.stateLower[k], type.stateUpper[k]));
      }
    }
  }

  c.fromT0 = instance;
  c.withActions = std::any_of(previous.result.begin(), previous.result.end(),
                              [](const Trajectory& t) { return !t.actions.empty(); });
  const bool withActions = c.withActions;
  for (std::size_t i = 0; i < n; ++i) {
    const int robot = static_cast<int>(i);
    Robot& r = c.fromT0.robots[i];
    const Trajectory& old = previous.result[i];
    const auto reported = input.states.find(robot);
    const auto goal = input.goals.find(robot);
    if (goal != input.goals.end()) r.goal = goal->second;
    Trajectory prefix;
    if (reported != input.states.end()) {
      // It holds the reported state, or brakes from it to rest and then holds.
      checkBraking("states", robot, *r.type, reported->second, previous.dt, "reported state");
      r.start = reported->second;
      prefix.states.push_back(r.start);
      appendBraking(prefix, *r.type, c.commitSteps, withActions, previous.dt);
    } else {
      r.start = stateAt(old, c.firstStep);
      for (std::size_t k = 0; k <= c.commitSteps; ++k) prefix.states.push_back(stateAt(old, c.firstStep + k));
      if (withActions) {
        for (std::size_t k = 0; k < c.commitSteps; ++k)
          prefix.actions.push_back(actionAt(old, c.firstStep + k, actionDim(*r.type)));
      }
    }
    c.moving.push_back(atRest(*r.type, prefix.states.back()) ? 0 : 1);
    const bool sameGoal =
        goal == input.goals.end() || (goal->second - instance.robots[i].goal).norm() <= kSameState;
    c.keepable.push_back(reported == input.states.end() && sameGoal ? 1 : 0);
    // A robot that must be replanned must be able to stop first; a kept one need not.
    if (c.moving.back() != 0 && c.keepable.back() == 0)
      checkBraking("commit", robot, *r.type, prefix.states.back(), previous.dt,
                   "moving at the end of the commit horizon with a new goal");
    Trajectory tail;
    if (c.keepable.back() != 0) {
      const std::size_t from = std::min(c.firstStep + c.commitSteps, old.states.size() - 1);
      tail.states.assign(old.states.begin() + static_cast<std::ptrdiff_t>(from), old.states.end());
      if (!old.actions.empty() && from < old.actions.size()) {
        tail.actions.assign(old.actions.begin() + static_cast<std::ptrdiff_t>(from), old.actions.end());
      }
    }
    c.keptTails.push_back(std::move(tail));
    c.prefixes.push_back(std::move(prefix));
  }
  checkAtT0(c.fromT0, input);
  checkPrefixes(c.fromT0, c, previous.dt, input);
  c.afterCommit = c.fromT0;
  for (std::size_t i = 0; i < n; ++i) c.afterCommit.robots[i].start = c.prefixes[i].states.back();
  return c;
}

namespace {

/// withLeadIn, or nothing when no robot `planned` marks is moving (the lead-in is empty: `c`).
std::optional<ContinuationProblem> leadIn(const ContinuationProblem& c, const std::vector<char>& planned,
                                          double dt) {
  const std::size_t n = c.prefixes.size();
  // A robot without a tail to keep (a new goal, a reported state) is planned whatever `planned` says.
  const auto isPlanned = [&](std::size_t i) { return planned[i] != 0 || c.keptTails[i].states.empty(); };
  std::size_t lead = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!isPlanned(i) || c.moving[i] == 0) continue;
    const double steps =
        kino::brakingStepCount(*c.afterCommit.robots[i].type, c.prefixes[i].states.back(), dt);
    if (!(steps <= kMaxBrakingSteps))
      throw std::invalid_argument(fmt::format("withLeadIn: robot {} needs {:.4g} steps to brake", i, steps));
    lead = std::max(lead, static_cast<std::size_t>(steps));
  }
  if (lead == 0) return std::nullopt;
  ContinuationProblem out = c;
  out.leadSteps = c.leadSteps + lead;
  for (std::size_t i = 0; i < n; ++i) {
    Trajectory& prefix = out.prefixes[i];
    Trajectory& tail = out.keptTails[i];
    const RobotType& type = *out.afterCommit.robots[i].type;
    if (isPlanned(i)) {
      appendBraking(prefix, type, lead, c.withActions, dt);
    } else {
      for (std::size_t k = 1; k <= lead; ++k) {
        prefix.states.push_back(stateAt(tail, k));
        if (c.withActions) prefix.actions.push_back(actionAt(tail, k - 1, actionDim(type)));
      }
    }
    out.moving[i] = atRest(type, prefix.states.back()) ? 0 : 1;
    if (!tail.states.empty()) {
      const std::size_t from = std::min(lead, tail.states.size() - 1);
      tail.states.erase(tail.states.begin(), tail.states.begin() + static_cast<std::ptrdiff_t>(from));
      tail.actions.erase(tail.actions.begin(), tail.actions.begin() + static_cast<std::ptrdiff_t>(std::min(
                                                                          from, tail.actions.size())));
    }
    out.afterCommit.robots[i].start = prefix.states.back();
  }
  return out;
}

/// The first collision of the prefixes (commit horizon and lead-in) with the workspace's bounds,
/// an obstacle or each other, or another broken rule of motion; none if there is none.
std::optional<Violation> prefixViolation(const ContinuationProblem& a, double dt) {
  ValidationReport report = prefixReport(a.fromT0, a.prefixes, dt, a.withActions);
  if (report.valid()) return std::nullopt;
  return std::move(report.violations.front());
}

/// The lead-in of the robots `keep` does not keep (leadIn): where a braking robot would collide
/// with a kept one, that one is planned too (keep = 0) and the lead-in made again, up to
/// kLeadInRounds times. `ok` false, with `why`, when it still collides.
struct LeadIn {
  std::optional<ContinuationProblem> changed;  ///< none: the continuation itself
  bool ok = true;
  std::string why;
};

LeadIn leadInAround(const ContinuationProblem& c, std::vector<char>& keep, double dt, bool mayKeep) {
  LeadIn result;
  // A robot that cannot brake within kMaxBrakingSteps keeps its trajectory (continuationOf
  // refused those that cannot keep it); a cold replan of every robot cannot have it.
  for (std::size_t i = 0; i < keep.size(); ++i) {
    const RobotType& type = *c.afterCommit.robots[i].type;
    if (keep[i] != 0 || c.moving[i] == 0 ||
        kino::brakingStepCount(type, c.prefixes[i].states.back(), dt) <= kMaxBrakingSteps)
      continue;
    if (mayKeep && c.keepable[i] != 0) {
      keep[i] = 1;
      continue;
    }
    result.ok = false;
    result.why = fmt::format("robot {} cannot brake to rest within {:.4g} s at type '{}''s action bounds", i,
                             kMaxBrakingSteps * dt, type.name);
    return result;
  }
  for (int round = 0; round < kLeadInRounds; ++round) {
    std::vector<char> planned(keep.size());
    for (std::size_t i = 0; i < keep.size(); ++i) planned[i] = keep[i] != 0 ? 0 : 1;
    result.changed = leadIn(c, planned, dt);
    if (!result.changed) return result;  // nobody brakes; continuationOf checked the prefixes
    const std::optional<Violation> v = prefixViolation(*result.changed, dt);
    if (!v) return result;
    result.why = fmt::format("braking to rest before replanning: {}", v->message);
    bool released = false;
    if (v->kind == ViolationKind::RobotCollision) {
      for (const int r : {v->robot, v->otherRobot}) {
        if (r >= 0 && keep[static_cast<std::size_t>(r)] != 0) {
          keep[static_cast<std::size_t>(r)] = 0;
          released = true;
        }
      }
    }
    if (!released) break;
    spdlog::debug("replan: {}; planning the kept robot too", result.why);
  }
  result.ok = false;
  result.changed.reset();
  return result;
}

}  // namespace

ContinuationProblem withLeadIn(const ContinuationProblem& c, const std::vector<char>& planned, double dt) {
  std::optional<ContinuationProblem> out = leadIn(c, planned, dt);
  return out ? std::move(*out) : c;
}

namespace {

/// The prefixes followed by `continuation` (which starts where they end). Actions are kept when
/// both parts have them; a robot with actions in one part only gets none (the validator then
/// holds it to the geometric rules, which a kinodynamic-only type fails).
std::vector<Trajectory> stitched(const ContinuationProblem& c, const std::vector<Trajectory>& continuation) {
  std::vector<Trajectory> out = c.prefixes;
  for (std::size_t i = 0; i < out.size(); ++i) {
    const Trajectory& next = continuation[i];
    const bool withActions = out[i].states.size() == 1 ? !next.actions.empty() : !out[i].actions.empty();
    out[i].states.insert(out[i].states.end(), next.states.begin() + 1, next.states.end());
    if (withActions && next.actions.size() + 1 == next.states.size()) {
      out[i].actions.insert(out[i].actions.end(), next.actions.begin(), next.actions.end());
    } else if (withActions && next.states.size() == 1) {
      // nothing after the commit horizon: the prefix's actions are all there is
    } else {
      out[i].actions.clear();
    }
  }
  return out;
}

/// A warm attempt: the robots `keep`s keeps placed first, unchanged (their previous tails), the
/// others planned around them by prioritized planning (no restarts).
PlannerOutput warmAttempt(const ContinuationProblem& c, const std::vector<char>& keep,
                          const PlanRequest& request, bool kinodynamic, double dt,
                          const PlanningContext& context) {
  PrioritizedSettings settings;
  settings.motion.dt = dt;
  settings.motion.kinodynamic = kinodynamic;
  settings.motion.goalTolerance = std::min(request.goalTolerance, settings.motion.goalTolerance);
  settings.motion.goalYaw = request.yawTolerance >= 0.0;
  settings.maxRestarts = 0;
  std::vector<const Trajectory*> kept;
  for (std::size_t i = 0; i < c.keptTails.size(); ++i)
    kept.push_back(keep[i] != 0 ? &c.keptTails[i] : nullptr);
  PlannerOutput out = planPrioritized(c.afterCommit, context, settings, {}, {}, kept);
  out.dt = dt;
  return out;
}

/// warmAttempt with the request's seed, then, while it fails and there is time, with up to
/// kWarmSeeds - 1 other seeds (the paths of the robots planned differ, and so whether they can be
/// scheduled around the kept ones).
PlannerOutput warmAttempts(const ContinuationProblem& c, const std::vector<char>& keep,
                           const PlanRequest& request, bool kinodynamic, double dt,
                           PlanningContext& context) {
  const std::uint64_t seed = context.seed;
  PlannerOutput out = warmAttempt(c, keep, request, kinodynamic, dt, context);
  for (int retry = 1; retry < kWarmSeeds && out.status != PlanStatus::Solved && !context.stop.shouldStop();
       ++retry) {
    spdlog::debug("replan: warm attempt failed ({}); trying another seed", out.reason);
    context.seed = deriveSeed(seed, {seeds::kRetry, kWarmRetryStream, static_cast<std::uint64_t>(retry)});
    out = warmAttempt(c, keep, request, kinodynamic, dt, context);
  }
  context.seed = seed;
  return out;
}

/// Releases (keep = 0) the kept robots whose previous tails come within `margin` (plus both
/// radii) of the straight way of a robot being replanned, from where it starts to its goal: the
/// robots most likely to stand in its way. Returns how many it released.
std::size_t releaseNear(const ContinuationProblem& c, std::vector<char>& keep, double margin) {
  const std::vector<char> before = keep;
  std::size_t released = 0;
  for (std::size_t j = 0; j < keep.size(); ++j) {
    if (before[j] != 0) continue;
    const Robot& moving = c.afterCommit.robots[j];
    for (std::size_t i = 0; i < keep.size(); ++i) {
      if (keep[i] == 0) continue;
      const double reach = margin + moving.radius() + c.afterCommit.robots[i].radius();
      for (const Eigen::VectorXd& s : c.keptTails[i].states) {
        if (geometry::pointSegmentDistance(s.head<2>(), moving.startPosition(), moving.goalPosition()) <
            reach) {
          keep[i] = 0;
          ++released;
          break;
        }
      }
    }
  }
  return released;
}

/// A warm attempt with its lead-in (leadInAround, which may plan more of the kept robots): the
/// continuation it planned goes to `used`.
PlannerOutput warmWithLeadIn(const ContinuationProblem& c, std::vector<char>& keep,
                             const PlanRequest& request, bool kinodynamic, double dt,
                             PlanningContext& context, LeadIn& used) {
  LeadIn lead = leadInAround(c, keep, dt, true);
  if (!lead.ok) {
    PlannerOutput failed;
    failed.status = PlanStatus::Failed;
    failed.reason = lead.why;
    return failed;
  }
  PlannerOutput out = warmAttempts(lead.changed ? *lead.changed : c, keep, request, kinodynamic, dt, context);
  used = std::move(lead);
  return out;
}

/// The warm ladder: the changed robots around the kept ones, then also the kept robots near
/// their way (1 m, then 5 m), within a third of the time limit.
/// `previous`: the previous plan's decomposition (may be null), for the CIPHER stage.
PlannerOutput warmReplan(const ContinuationProblem& c, const PlanRequest& request, bool kinodynamic,
                         double dt, Clock::time_point started, ProgressObserver* observer,
                         const CancelToken& cancel, LeadIn& used, const Decomposition* previous) {
  PlanningContext context{
      // A third of the time at most: a cold plan of all robots gets the rest.
      StopCondition(started + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(
                                  std::min(request.timeLimitS, 1e7) * kWarmShare)),
                    cancel.child()),
      request.seed,
      observer,
      {}};
  context.emit(events::PhaseStarted{"replan-warm"});
  std::vector<char> keep = c.keepable;
  PlannerOutput out = warmWithLeadIn(c, keep, request, kinodynamic, dt, context, used);
  // Then CIPHER's phases 2-5 around the kept robots, re-timing or re-routing those in the way.
  if (out.status != PlanStatus::Solved && !context.stop.shouldStop())
    out = resolveWarm(used.changed ? *used.changed : c, keep, request, kinodynamic, dt, context, previous);
  for (const double margin : {1.0, 5.0}) {
    if (out.status == PlanStatus::Solved || context.stop.shouldStop()) break;
    const std::size_t released = releaseNear(c, keep, margin);
    if (released == 0) continue;
    spdlog::debug("replan: warm attempt failed ({}); releasing {} kept robots within {} m of their way",
                  out.reason, released, margin);
    out = warmWithLeadIn(c, keep, request, kinodynamic, dt, context, used);
  }
  context.emit(events::PhaseFinished{"replan-warm",
                                     std::chrono::duration<double>(Clock::now() - started).count(),
                                     out.status == PlanStatus::Solved});
  return out;
}

}  // namespace

Plan replan(const Problem& instance, const ReplanInput& input, const PlanRequest& request,
            ProgressObserver* observer, CancelToken cancel) {
  const auto started = Clock::now();
  const ContinuationProblem c = continuationOf(instance, input);
  const double dt = input.previous.dt;
  const std::size_t n = instance.robots.size();
  const bool kinodynamic = c.withActions;
  const std::size_t changed =
      static_cast<std::size_t>(std::count(c.keepable.begin(), c.keepable.end(), static_cast<char>(0)));
  Plan plan;
  plan.dt = dt;
  plan.planner = request.planner;
  std::vector<Trajectory> continuation;
  LeadIn used;  // the lead-in of the continuation planned (none: `c` itself)
  bool warm = false;
  if (changed == 0 && input.warm) {
    continuation = c.keptTails;
    warm = true;
    plan.decomposition = input.previous.decomposition;  // the same workspace
  } else if (changed < n && input.warm) {
    PlannerOutput out = warmReplan(c, request, kinodynamic, dt, started, observer, cancel, used,
                                   input.previous.decomposition.get());
    warm = out.status == PlanStatus::Solved;
    if (warm) {
      continuation = std::move(out.trajectories);
      // The CIPHER stage's refined decomposition; the previous one when prioritized planning
      // around the kept robots solved it (the same workspace).
      plan.decomposition = out.decomposition ? std::move(out.decomposition) : input.previous.decomposition;
      // Prioritized planning without region guides around the kept robots: decoupled RRT's.
      plan.planner = kinodynamic ? "kino-decoupled-rrt" : "decoupled-rrt";
      if (out.stats.count("warm_cipher") != 0) plan.planner = kinodynamic ? "kino-cipher" : "cipher";
      plan.stats = std::move(out.stats);
    } else {
      spdlog::info("replan: planning {} robots around the others failed ({}); planning all robots", changed,
                   out.reason);
    }
  }
  if (!warm) {
    PlanRequest cold = request;
    cold.timeLimitS = request.timeLimitS - secondsSince(started);
    if (!(cold.timeLimitS > 0.0) || cancel.cancelled()) {
      plan.status = cancel.cancelled() ? PlanStatus::Cancelled : PlanStatus::Timeout;
      plan.reason = "stopped before a cold replan of all robots";
      plan.planningTimeS = secondsSince(started);
      return plan;
    }
    // Every robot is planned: the moving ones brake to rest first, the others hold still.
    std::vector<char> none(n, 0);
    used = leadInAround(c, none, dt, false);
    if (!used.ok) {
      plan.status = PlanStatus::Failed;
      plan.reason = fmt::format("replanning every robot from rest: {}", used.why);
      plan.planningTimeS = secondsSince(started);
      return plan;
    }
    Plan planned = runPlanner((used.changed ? *used.changed : c).afterCommit, cold, observer, cancel);
    if (planned.status != PlanStatus::Solved) {
      planned.planningTimeS = secondsSince(started);
      planned.reason = fmt::format("replanning from t0 + commit: {}", planned.reason);
      return planned;
    }
    plan.planner = planned.planner;
    plan.stats = std::move(planned.stats);
    plan.decomposition = std::move(planned.decomposition);
    continuation = std::move(planned.result);
  }
  const ContinuationProblem& done = used.changed ? *used.changed : c;
  plan.stats["replan_warm"] = warm ? 1.0 : 0.0;
  plan.stats["replan_lead_steps"] = static_cast<double>(done.leadSteps);
  plan.result = stitched(done, continuation);
  Continuation info;
  info.basedOn = input.basedOn;
  info.from = input.t0;
  info.commit = static_cast<double>(c.commitSteps) * dt;
  for (std::size_t i = 0; i < n; ++i) {
    if (c.keepable[i] == 0 || continuation[i].states != done.keptTails[i].states)
      info.replannedRobots.push_back(static_cast<int>(i));
  }
  for (const auto& entry : input.states) info.reportedRobots.push_back(entry.first);
  plan.continuation = info;

  ValidationOptions options;
  options.goalTolerance = request.goalTolerance;
  options.yawTolerance = request.yawTolerance;
  options.requireActions = kinodynamic;
  plan.status = PlanStatus::Solved;
  ValidationReport report = validatePlan(c.fromT0, plan, options);
  if (report.valid())
    report = validateContinuation(input.previous, plan, input.t0, input.commit, info.reportedRobots);
  plan.planningTimeS = secondsSince(started);
  if (!report.valid()) {
    spdlog::error("replanned plan rejected by the validator: {}", report.violations.front().message);
    plan.status = PlanStatus::Failed;
    plan.reason = fmt::format("plan rejected by the validator ({} violations): {}", report.violations.size(),
                              report.violations.front().message);
    plan.result.clear();
    plan.decomposition.reset();
  }
  return plan;
}

ValidationReport validateContinuation(const Plan& previous, const Plan& next, double t0, double commit,
                                      const std::vector<int>& reported) {
  ValidationReport report;
  const auto add = [&report](int robot, double time, const Eigen::Vector2d& where, std::string message) {
    Violation v;
    v.kind = ViolationKind::CommitMismatch;
    v.robot = robot;
    v.time = time;
    v.position = where;
    v.message = std::move(message);
    report.violations.push_back(std::move(v));
  };
  if (!(previous.dt > 0.0) || std::abs(previous.dt - next.dt) > 1e-12) {
    add(-1, 0.0, Eigen::Vector2d::Zero(),
        fmt::format("dt {} s differs from the previous plan's {} s", next.dt, previous.dt));
    return report;
  }
  if (previous.result.size() != next.result.size()) {
    add(-1, 0.0, Eigen::Vector2d::Zero(),
        fmt::format("{} robots; the previous plan has {}", next.result.size(), previous.result.size()));
    return report;
  }
  std::size_t k0 = 0;
  try {
    k0 = checkedStep(previous, t0, "from");
  } catch (const InputError& e) {
    add(-1, 0.0, Eigen::Vector2d::Zero(), e.detail());
    return report;
  }
  const auto steps = static_cast<std::size_t>(std::ceil(std::max(0.0, commit) / previous.dt - kOnStep));
  for (std::size_t i = 0; i < next.result.size(); ++i) {
    const int robot = static_cast<int>(i);
    if (std::find(reported.begin(), reported.end(), robot) != reported.end()) continue;
    const Trajectory& a = previous.result[i];
    const Trajectory& b = next.result[i];
    if (a.states.empty() || b.states.empty()) continue;  // validatePlan reports empty trajectories
    for (std::size_t k = 0; k <= steps; ++k) {
      const Eigen::VectorXd& sa = stateAt(a, k0 + k);
      const Eigen::VectorXd& sb = stateAt(b, k);
      const bool sameState = sa.size() == sb.size() && (sa - sb).cwiseAbs().maxCoeff() <= kSameState;
      bool sameAction = k == steps || a.actions.empty() || b.actions.empty();
      if (!sameAction) {
        const Eigen::VectorXd ua = actionAt(a, k0 + k, a.actions.front().size());
        const Eigen::VectorXd ub = actionAt(b, k, b.actions.front().size());
        sameAction =
            ua.size() == ub.size() && (ua.size() == 0 || (ua - ub).cwiseAbs().maxCoeff() <= kSameState);
      }
      if (!sameState || !sameAction) {
        add(robot, static_cast<double>(k) * next.dt, sb.head<2>(),
            fmt::format(
                "robot {} leaves the previous plan at t = {} s (t0 + {} s, within the commit horizon of {} "
                "s): its {} differs",
                robot, t0 + static_cast<double>(k) * next.dt, static_cast<double>(k) * next.dt,
                static_cast<double>(steps) * next.dt, sameState ? "action" : "state"));
        break;
      }
    }
  }
  return report;
}

}  // namespace cipher

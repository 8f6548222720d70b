#pragma once

#include <Eigen/Core>
#include <map>
#include <string>
#include <vector>

#include "cipher/model/plan.hpp"
#include "cipher/model/problem.hpp"
#include "cipher/planning/run.hpp"
#include "cipher/validate/validate.hpp"

namespace cipher {

/// A replanning request (docs/FORMATS.md "Replanned plans"): the fleet follows `previous`, a
/// solved plan of the instance; at time `t0` on it some robots get new goals and some report
/// where they really are. The new plan starts at `t0` and every robot that did not report keeps
/// its old trajectory exactly for `commit` seconds.
struct ReplanInput {
  Plan previous;
  std::string basedOn;                    ///< the previous plan's id or file, recorded in the new plan
  double t0 = 0.0;                        ///< seconds on the previous plan, a multiple of its dt
  double commit = 1.0;                    ///< h: seconds kept from t0 (rounded up to whole steps)
  std::map<int, Eigen::VectorXd> goals;   ///< new goals by robot index (the others keep theirs)
  std::map<int, Eigen::VectorXd> states;  ///< reported states at t0 of robots off their plan
  /// false: no warm attempt, every robot is planned from the end of the commit horizon by the
  /// request's planner (a cold replan, the baseline of `cipher-bench lifelong`).
  bool warm = true;
};

/// The pieces a replan is made of, checked (continuationOf).
struct ContinuationProblem {
  /// The instance with every robot's start at t0 (its previous plan's state, or the reported
  /// one) and its goal (the new one, or its own): what the new plan is validated against.
  Problem fromT0;
  /// The same with every start at the end of the commit horizon: what is planned.
  Problem afterCommit;
  std::size_t firstStep = 0;    ///< t0 / dt
  std::size_t commitSteps = 0;  ///< ceil(commit / dt)
  /// Steps after the commit horizon that the prefixes also cover (withLeadIn): the robots being
  /// replanned brake to rest, the others go on along their previous trajectories. 0 from
  /// continuationOf.
  std::size_t leadSteps = 0;
  bool withActions = false;  ///< the previous plan carries actions (kinodynamic)
  /// Per robot: its motion over the commit horizon and the lead-in (commitSteps + leadSteps + 1
  /// states; actions if the previous plan has them): the previous plan's, or from the reported
  /// state, which it holds or, moving, brakes from to rest (kino::brakeToRest) and then holds.
  std::vector<Trajectory> prefixes;
  /// Per robot: its previous trajectory from the end of the prefix on (empty for robots that
  /// reported or got a new goal: it cannot be kept).
  std::vector<Trajectory> keptTails;
  std::vector<char> keepable;  ///< per robot: the previous tail may be kept (goal and state unchanged)
  /// Per robot: it is moving (a velocity state not at rest) at the end of its prefix; it can
  /// keep its tail, or brake first to be replanned (withLeadIn).
  std::vector<char> moving;
};

/// Checks `input` against `instance` and builds the continuation. Throws InputError naming the
/// field (`t0`, `commit`, `goals`, `states`) and the robot for: a previous plan that is not
/// solved or has another robot count, t0 outside [0, makespan] or not on a step, a negative
/// commit, a robot index that does not exist, a state of the wrong size or outside its type's
/// state bounds (a velocity), a reported state outside the workspace, in an obstacle or
/// overlapping another robot at t0 or, holding or braking, over the commit horizon, and a goal
/// outside the workspace or in an obstacle.
ContinuationProblem continuationOf(const Problem& instance, const ReplanInput& input);

/// The continuation in which the robots `planned` marks, and those without a tail to keep, start
/// from rest (the others keep their tails): each one moving at the end of its prefix brakes to rest
/// (kino::brakeToRest), and every prefix is extended by the longest of those brakings (leadSteps; planned
/// robots hold still once at rest, kept robots go on along their previous trajectories, their tails start
/// that much later). `c` itself when no planned robot is moving.
ContinuationProblem withLeadIn(const ContinuationProblem& c, const std::vector<char>& planned, double dt);

/// Replans: the robots whose goals changed or that reported are planned from the end of the
/// commit horizon around the others, whose previous trajectories are kept (warm: prioritized
/// planning with them fixed, then CIPHER's phases 2-5 around them, resolveWarm, which may re-time
/// or re-route the kept robots in conflict but never one that is moving there, then with the kept
/// robots near the changed robots' way released); if that fails, `request`'s planner plans every robot from
/// there (cold; at once when `input.warm` is false). Planned robots that are moving there first brake to rest
/// (withLeadIn); a kept robot the braking would collide with is planned too, and a braking that collides
/// otherwise fails the attempt (cold: the replan, with the collision said). The result is the prefixes
/// followed by the continuation, validated against `fromT0` and checked to continue the previous plan
/// (validateContinuation) before it is called solved; `continuation` records what it continues and which
/// robots were replanned; stats["replan_warm"] is 1 when the warm attempt did it. Bad input throws InputError
/// (continuationOf).
Plan replan(const Problem& instance, const ReplanInput& input, const PlanRequest& request,
            ProgressObserver* observer = nullptr, CancelToken cancel = {});

/// Checks that `next` continues `previous` from `t0` (a multiple of dt, both plans with the same
/// dt): for the first ceil(commit / dt) steps every robot not in `reported` has exactly the
/// previous plan's states (within 1e-9; a robot past its end rests at its last state) and
/// actions. Violations have kind CommitMismatch and name robot, time and the first difference.
ValidationReport validateContinuation(const Plan& previous, const Plan& next, double t0, double commit,
                                      const std::vector<int>& reported = {});

}  // namespace cipher

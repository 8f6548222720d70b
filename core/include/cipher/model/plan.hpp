#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace cipher {

class Decomposition;

/// Outcome of a planning request, as written in plan files.
enum class PlanStatus { Solved, Failed, Timeout, Cancelled, InvalidRequest };

const char* toString(PlanStatus status);
/// Parses "solved", "failed", ...; returns false for anything else.
bool parsePlanStatus(const std::string& text, PlanStatus& out);

/// One robot's time-stamped motion: state k is the pose at time k * dt.
struct Trajectory {
  std::vector<Eigen::VectorXd> states;
  std::vector<Eigen::VectorXd> actions;  ///< kinodynamic plans only: states.size() - 1

  /// Position at time t, linear between samples, resting at the last state afterwards.
  Eigen::Vector2d positionAt(double t, double dt) const;
  /// Sum of the straight segments between consecutive positions.
  double pathLength() const;
};

/// What a replanned plan continues (cipher replan, docs/FORMATS.md "Replanned plans"): its time
/// 0 is time `from` of the plan `basedOn`, and every robot not in `reportedRobots` follows that
/// plan exactly for the first `commit` seconds.
struct Continuation {
  std::string basedOn;               ///< the previous plan's id or file
  double from = 0.0;                 ///< t0: seconds on the previous plan
  double commit = 0.0;               ///< h: seconds of the previous plan kept from t0
  std::vector<int> replannedRobots;  ///< robots whose motion after the commit horizon changed
  std::vector<int> reportedRobots;   ///< robots that started from a reported state instead
  /// The fleet changed at t0 (fleet_change.hpp): robots of the previous plan no longer in it
  /// (their indices there) and robots that joined (their indices here, after the others).
  std::vector<int> removedRobots;
  std::vector<int> addedRobots;
};

/// Robot `robot` may take its step `step` (from its state `step` to state `step + 1`) only once
/// robot `after` has reached its state `reached`.
struct Dependency {
  int robot = 0;
  std::size_t step = 0;
  int after = 0;
  std::size_t reached = 0;
  bool operator==(const Dependency& o) const {
    return robot == o.robot && step == o.step && after == o.after && reached == o.reached;
  }
};

/// Robots `a` and `b` take their step `step` in the same time step: at the plan's resolution no
/// order of the two steps is safe (robots passing or circling closer than one step's length).
struct Coupling {
  int a = 0;
  int b = 0;
  std::size_t step = 0;
  bool operator==(const Coupling& o) const { return a == o.a && b == o.b && step == o.step; }
};

/// A plan's temporal plan graph: what each robot waits for so that any delays keep the robots
/// apart (docs/FORMATS.md, "Execution dependencies").
struct ExecutionDependencies {
  std::vector<Dependency> dependencies;  ///< sorted by robot, step, after
  std::vector<Coupling> couplings;       ///< sorted by step, a, b (a < b)
};

/// A plan file's content.
struct Plan {
  PlanStatus status = PlanStatus::Failed;
  std::string planner;
  double planningTimeS = 0.0;
  double dt = 0.1;
  std::string reason;  ///< why it is not solved (empty when solved)
  /// A plan made by a DDS server: the goal id that made it and the server (plan files:
  /// `plan_id`, `server`); a replan through that server may name the plan by this id.
  std::string planId;
  std::string server;
  std::vector<Trajectory> result;
  std::optional<Continuation> continuation;  ///< set on replanned plans only
  /// What each robot waits for when executed with delays (deriveDependencies); written by
  /// `cipher plan` and `cipher replan`.
  std::optional<ExecutionDependencies> execution;
  /// Planner statistics by name (e.g. "conflicts", "refinements", "fallback"); not part of the
  /// plan file, reported by benchmarks and the service.
  std::map<std::string, double> stats;
  /// In memory only (neither plan files nor DDS carry it): the refined decomposition the plan
  /// was made on, which a warm replan's CIPHER stage starts from; empty when none.
  std::shared_ptr<const Decomposition> decomposition;

  /// (longest states.size() - 1) * dt.
  double makespan() const;
  /// Sum over robots of path length.
  double sumOfCosts() const;
};

}  // namespace cipher

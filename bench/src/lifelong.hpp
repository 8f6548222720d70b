#pragma once

// `cipher-bench lifelong`: a fleet on a generated map gets a seeded stream of tasks (a new goal
// whenever a robot arrives), executes its plan with random stops honouring the plan's execution
// dependencies, and is replanned on every arrival for a number of simulated minutes; warm
// replanning against a cold-replanning baseline.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace bench {

struct LifelongSettings {
  std::vector<std::string> kinds{"warehouse", "rooms"};  ///< generator kinds (bench/README.md)
  std::vector<std::string> modes{"warm", "cold"};        ///< warm: replan(); cold: input.warm = false
  int robots = 64;
  int size = 50;           ///< side of the square map (m)
  double minutes = 30.0;   ///< simulated minutes per run
  std::uint64_t seed = 1;  ///< map, tasks, stops and planner seeds
  std::string planner = "cipher";
  double timeLimit = 10.0;        ///< seconds per plan and replan
  double commit = 1.0;            ///< commit horizon h (s): also the latency budget of a replan
  double stopProbability = 0.01;  ///< per robot and time step, the chance to stop
  int maxStopSteps = 20;          ///< a stop lasts 1 to this many time steps
  /// Validate every predicted plan handed to replan, and compare each replan's dependencies
  /// with those derived from scratch (slower).
  bool checkInputs = false;
  /// Derive each replan's dependencies from scratch, not from the executed plan's
  /// (deriveReplanDependencies: the same dependencies, in less time).
  bool deriveInFull = false;
  std::string out;
};

/// One replan of a run.
struct ReplanRecord {
  double time = 0.0;          ///< simulated seconds when it was asked for
  std::size_t goals = 0;      ///< robots with new goals (arrivals batched in the step)
  std::string status;         ///< the plan's status, or "refused" (the input was refused)
  bool warm = false;          ///< stats["replan_warm"]
  std::size_t replanned = 0;  ///< robots whose trajectories changed
  double latencyS = 0.0;      ///< wall time: prediction + replan + dependencies
  double replanS = 0.0;       ///< wall time of replan() alone
  double deriveS = 0.0;       ///< wall time of deriving the dependencies
};

/// One run (map kind x mode).
struct LifelongRun {
  std::string kind;
  std::string mode;
  std::string error;  ///< why the run did not start (empty when it ran)
  double initialPlanS = 0.0;
  double simulatedS = 0.0;
  double dt = 0.1;        ///< the plans' time step
  std::size_t tasks = 0;  ///< goals reached
  std::vector<ReplanRecord> replans;
  std::size_t collisions = 0;  ///< validator violations of the whole executed run
  std::string firstViolation;
  bool deadlock = false;
  std::size_t stopped = 0;       ///< robot-steps in random stops
  std::size_t waited = 0;        ///< robot-steps waiting for a dependency
  std::size_t idle = 0;          ///< robot-steps at a reached goal waiting for its next task's plan
  std::size_t stalledSteps = 0;  ///< time steps the whole fleet held for late replans
  double wallS = 0.0;
};

/// Runs every kind x mode; writes OUT/runs.csv, OUT/replans.csv, OUT/summary.md and
/// OUT/latency_<kind>.svg. Returns the number of runs that collided, deadlocked or did not run.
int lifelongBenchmark(const LifelongSettings& settings);

/// The report files and the stdout table (lifelong_report.cpp).
void writeLifelongReport(const std::vector<LifelongRun>& runs, const LifelongSettings& settings,
                         const std::string& commit);

/// The q-quantile (nearest rank) of `values`; 0 for none.
double quantile(std::vector<double> values, double q);

}  // namespace bench

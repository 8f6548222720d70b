#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "instances.hpp"
#include "report.hpp"

namespace bench {

/// How every (instance, planner) run is made.
struct RunSettings {
  std::vector<std::string> planners;
  /// Planner parameters per planner: options[planner][name] = value.
  std::map<std::string, std::map<std::string, std::string>> options;
  double timeLimitS = 60.0;
  double graceS = 2.0;  ///< a child still running at time limit + grace is killed (hang)
  std::uint64_t seed = 1;
  unsigned jobs = 1;
  std::string logLevel = "warn";  ///< passed to the children
  std::string keepPlansDir;       ///< copy every plan file here when not empty
};

/// Runs every (instance, planner) pair, each in its own child process (this binary re-executed
/// with the hidden `run-one` subcommand), at most `jobs` at once, from a single-threaded
/// scheduler. Validates every plan file against its instance in this process. Instances that
/// failed to load are recorded as invalid_request without running anything. Results come back in
/// (instance, planner) order; `interrupted` is set (and unfinished runs are left out) when SIGINT
/// or SIGTERM arrives.
std::vector<RunResult> runBenchmark(const std::vector<Instance>& instances, const RunSettings& settings,
                                    bool& interrupted);

/// The child side: plans `instancePath` with `planner` through cipher::runPlanner and writes
/// `outDir`/plan.yaml and `outDir`/stats.txt (status, planning_time_s, reason and every Plan::stats
/// entry as `stats.NAME: VALUE`). Bad requests are written as status invalid_request. Returns the
/// process exit code (0 whenever the sidecar was written).
int runOne(const std::string& instancePath, const std::string& planner, double timeLimitS, std::uint64_t seed,
           const std::map<std::string, std::string>& options, const std::string& outDir);

}  // namespace bench

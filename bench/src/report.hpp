#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "instances.hpp"

namespace bench {

/// The outcome of one (instance, planner) run as the parent saw it.
struct RunResult {
  std::size_t instance = 0;  ///< index into the benchmark's instances
  std::string planner;
  /// solved | failed | timeout | cancelled | invalid_request (from the child's plan), or
  /// crash (signal / abnormal exit) | hang (killed at the hard limit).
  std::string status;
  bool valid = false;  ///< the parent's validator accepted the plan file
  std::optional<double> planningTimeS;
  std::optional<double> makespanS;  ///< valid plans only
  std::optional<double> sumOfCosts;
  std::optional<double> costRatio;
  std::optional<double> maxRssMb;       ///< peak resident memory of the run's process (MiB)
  std::map<std::string, double> stats;  ///< Plan::stats reported by the child
  std::string reason;                   ///< why it is not a success (empty when it is)
};

/// The benchmark's settings, as the report states them.
struct ReportSettings {
  std::vector<std::string> planners;
  std::string baseline;
  double timeLimitS = 60.0;
  double hardLimitS = 62.0;
  std::uint64_t seed = 1;
  unsigned jobs = 1;
  bool interrupted = false;
};

/// Success as every benchmark table counts it: solved, accepted by the validator, and within the
/// time limit.
bool isSuccess(const RunResult& run, double timeLimitS);

/// results.csv: one row per run, columns
/// family,robots,seed,planner,status,valid,planning_time_s,makespan_s,sum_of_costs,cost_ratio,
/// conflicts,refinements,expansions,fallback,max_rss_mb,commit (the commit of the sources cipher-bench
/// was built from, "-dirty" with uncommitted changes, "unknown" outside git; cmake/commit.cmake).
std::string formatResultsCsv(const std::vector<Instance>& instances, const std::vector<RunResult>& runs);

/// Per (family, robot count, planner) aggregates.
struct GroupStats {
  int runs = 0;
  int successes = 0;
  std::vector<double> successTimes;  ///< planning times of successful runs
  std::vector<double> allTimes;      ///< every run, a failure counting as the time limit
};
struct GroupKey {
  std::string family;
  int robots = -1;
  bool operator<(const GroupKey& other) const;
};
using Groups = std::map<GroupKey, std::map<std::string, GroupStats>>;

Groups groupRuns(const std::vector<Instance>& instances, const std::vector<RunResult>& runs,
                 double timeLimitS);

/// Median (mean of the two middle values for an even count); nullopt for none.
std::optional<double> median(std::vector<double> values);
std::optional<double> maximum(const std::vector<double>& values);

/// The aligned Markdown table of groups (also printed to stdout).
std::string formatSummaryTable(const Groups& groups, const ReportSettings& settings);

/// summary.md: settings, how to read it, the table, status counts, runs that did not succeed, and
/// links to the plots.
std::string formatSummaryMarkdown(const std::vector<Instance>& instances, const std::vector<RunResult>& runs,
                                  const Groups& groups, const ReportSettings& settings,
                                  const std::vector<std::string>& plotFiles);

/// Writes time_<family>.svg and success_<family>.svg for every family into `outDir`; returns the
/// file names written.
std::vector<std::string> writePlots(const Groups& groups, const ReportSettings& settings,
                                    const std::string& outDir);

/// A family name made safe for a file name.
std::string fileSafe(const std::string& name);

}  // namespace bench

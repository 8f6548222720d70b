#pragma once

// `cipher-bench replan`: cold plans of instances, then seeded replans that give a few robots new
// goals at a random time on the plan, timed side by side with the cold plan.

#include <cstdint>
#include <string>
#include <vector>

namespace bench {

struct ReplanBenchSettings {
  std::string planner = "cipher";
  double timeLimit = 60.0;
  std::uint64_t seed = 1;
  std::vector<int> changed{1, 2, 4};  ///< robots given new goals per replan
  int trials = 5;                     ///< replans per instance and count
  double commit = 1.0;
  std::string out;
};

/// Returns the number of replans that did not come back solved.
int benchmarkReplans(const std::vector<std::string>& paths, const ReplanBenchSettings& settings);

}  // namespace bench

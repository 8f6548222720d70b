#pragma once

// `cipher-bench simulate`: plan instances, derive the execution dependencies, execute each plan
// many times with random stops and check what the robots did with the validator.

#include <cstdint>
#include <string>
#include <vector>

namespace bench {

struct SimulateSettings {
  std::string planner = "cipher";
  double timeLimit = 30.0;
  std::uint64_t seed = 1;  ///< planning seed
  int runs = 5;            ///< executions per plan (seeds 1..runs)
  double stopProbability = 0.05;
  int maxStopSteps = 50;
  std::string out;  ///< folder for simulate.csv and summary.md
};

/// Returns the number of executions that collided, deadlocked or did not arrive (0: all safe).
/// Instances the planner does not solve are listed, not executed.
int simulatePlans(const std::vector<std::string>& paths, const SimulateSettings& settings);

}  // namespace bench

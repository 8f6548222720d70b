#pragma once

// `cipher-bench replan`: cold plans of instances, then seeded replans that give a few robots new
// goals at a random time on the plan, timed side by side with the cold plan.

#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "cipher/model/problem.hpp"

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

/// A free goal for robot `robot`: clear of obstacles and of every other robot's goal (`goals`
/// first, the instance's for the others) by a robot's width; nothing after 10000 draws.
std::optional<Eigen::VectorXd> freeGoal(const cipher::Problem& problem, int robot,
                                        const std::map<int, Eigen::VectorXd>& goals, std::mt19937_64& rng);

/// Returns the number of replans that did not come back solved or whose dependencies derived
/// from the cold plan's (deriveReplanDependencies) differ from those derived from scratch.
int benchmarkReplans(const std::vector<std::string>& paths, const ReplanBenchSettings& settings);

}  // namespace bench

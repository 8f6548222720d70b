#pragma once

#include <optional>
#include <string>
#include <vector>

#include "cipher/model/problem.hpp"

namespace bench {

/// One instance file of a benchmark, with the labels the tables use.
struct Instance {
  std::string path;
  std::string family;  ///< e.g. "rooms" for .../rooms/seeds/8/3.yaml, else the parent folder's name
  int robots = -1;     ///< robot count (from the file, else from the path; -1 when unknown)
  std::string seed;    ///< e.g. "3" for .../seeds/8/3.yaml, else the file's stem
  std::optional<cipher::Problem> problem;  ///< empty when the file failed to load
  std::string loadError;                   ///< why it failed to load
  double straightLineSum = 0.0;            ///< sum over robots of |goal - start|

  /// "rooms/8/3": family, robot count and seed, for log lines.
  std::string label() const;
};

/// Instance files named by `paths`: files as given, folders recursed for *.yaml (following
/// symlinks), each folder's files in natural order ("2" before "10"), duplicates dropped. A path
/// that does not exist is kept, so that it is reported as a failed load and never skipped.
std::vector<std::string> collectInstanceFiles(const std::vector<std::string>& paths);

/// Loads one instance and labels it; a file that fails to load comes back with `loadError` set.
Instance loadBenchInstance(const std::string& path);

/// Natural order: digit runs compare as numbers.
bool naturalLess(const std::string& a, const std::string& b);

}  // namespace bench

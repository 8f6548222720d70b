#pragma once

#include <string>

#include "cipher/model/problem.hpp"

namespace cipher {

/// Loads an instance file (FORMATS.md). Throws InputError naming the file, the robot index and
/// the field: missing file, malformed YAML, missing or mistyped fields, unknown types, NaN/inf,
/// and every semantic problem checkProblem() finds.
Problem loadInstance(const std::string& path, const ProblemLimits& limits = {});

/// The same, from YAML text (`source` names it in errors).
Problem parseInstance(const std::string& yaml, const std::string& source = "<string>",
                      const ProblemLimits& limits = {});

/// Writes an instance file that loadInstance() reads back unchanged.
std::string formatInstance(const Problem& problem);

}  // namespace cipher

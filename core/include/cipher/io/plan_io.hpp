#pragma once

#include <string>

#include "cipher/model/plan.hpp"

namespace cipher {

/// Plan file text exactly as FORMATS.md describes (status, planner, planning_time_s, dt,
/// result, plus `reason` when not solved). Numbers are written in shortest round-trip form, so
/// a plan read back is bit-identical to the one validated in memory.
std::string formatPlan(const Plan& plan);
void writePlan(const Plan& plan, const std::string& path);

/// Reads a plan file. Throws InputError(FileNotFound / MalformedYaml / MissingField /
/// InvalidValue) naming the file, robot and field.
Plan loadPlan(const std::string& path);
Plan parsePlan(const std::string& yaml, const std::string& source = "<string>");

}  // namespace cipher

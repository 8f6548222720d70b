// Plan parser (core/include/cipher/io/plan_io.hpp): any bytes as a plan file. A well-formed plan
// loads, anything else is refused with cipher::InputError; any other exception, crash or
// sanitizer report is a finding. A loaded plan is written back and must read back the same
// (formatPlan writes numbers in shortest round-trip form).

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "cipher/io/plan_io.hpp"
#include "cipher/model/errors.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  cipher::Plan plan;
  try {
    plan = cipher::parsePlan(text, "fuzz-plan.yaml");
  } catch (const cipher::InputError&) {
    return 0;
  }
  const std::string written = cipher::formatPlan(plan);
  const cipher::Plan again = cipher::parsePlan(written, "fuzz-plan-written.yaml");
  if (cipher::formatPlan(again) != written) std::abort();
  return 0;
}

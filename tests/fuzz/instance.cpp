// Instance parser (core/include/cipher/io/instance_io.hpp): any bytes as an instance file. A
// well-formed instance loads, anything else is refused with cipher::InputError; any other
// exception, crash or sanitizer report is a finding. A loaded instance is written back and must
// read back the same (formatInstance's promise).

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "cipher/io/instance_io.hpp"
#include "cipher/model/errors.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  cipher::Problem problem;
  try {
    problem = cipher::parseInstance(text, "fuzz.yaml");
  } catch (const cipher::InputError&) {
    return 0;
  }
  const std::string written = cipher::formatInstance(problem);
  // What formatInstance wrote must load again (no InputError allowed here) and write the same.
  const cipher::Problem again = cipher::parseInstance(written, "fuzz-written.yaml");
  if (cipher::formatInstance(again) != written) std::abort();
  return 0;
}

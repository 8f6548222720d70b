// ResultRequest (client -> server): one serialized sample decoded as the receiving process's reader does
// (protocol::decodeSample: Fast CDR, then malformation), re-encoded and decoded again (wire.hpp).
// Any crash, sanitizer report or exception is a finding.

#include <cstddef>
#include <cstdint>

#include "cipher/protocol/convert.hpp"
#include "wire.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace cipher;
  msg::ResultRequest sample;
  if (!fuzzing::decode<msg::ResultRequestPubSubType>(data, size, sample)) return 0;
  (void)protocol::toString(sample.goal_id().uuid());
  return 0;
}

// CancelRequest (client -> server): one serialized sample decoded as the receiving process's reader does
// (protocol::decodeSample: Fast CDR, then malformation), re-encoded and decoded again (wire.hpp).
// Any crash, sanitizer report or exception is a finding.

#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "cipher/protocol/convert.hpp"
#include "wire.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace cipher;
  msg::CancelRequest sample;
  if (!fuzzing::decode<msg::CancelRequestPubSubType>(data, size, sample)) return 0;
  // The id's text (what the server logs, what `cipher cancel` takes) parses back to the id.
  const auto id = protocol::parseGoalId(protocol::toString(sample.goal_id().uuid()));
  if (!id || *id != sample.goal_id().uuid()) std::abort();
  return 0;
}

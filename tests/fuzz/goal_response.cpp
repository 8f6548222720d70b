// GoalResponse (server -> client): one serialized sample decoded as the client's reader does,
// then mapped as the client maps it (error code to the core's, its name, bad input or not, the
// goal id's text). Any crash, sanitizer report or exception is a finding.

#include <cstddef>
#include <cstdint>

#include "cipher/protocol/convert.hpp"
#include "wire.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace cipher;
  msg::GoalResponse response;
  if (!fuzzing::decode<msg::GoalResponsePubSubType>(data, size, response)) return 0;
  (void)protocol::fromWire(response.error_code());
  (void)protocol::toString(response.error_code());
  (void)protocol::isInputError(response.error_code());
  (void)protocol::toString(response.goal_id().uuid());
  return 0;
}

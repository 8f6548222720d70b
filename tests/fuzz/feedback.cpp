// Feedback (server -> client): one serialized sample decoded as the client's reader does, its
// progress event mapped to the core's (protocol::fromWire, what the client hands to the
// callback) and described as the CLI prints it. Any crash, sanitizer report or exception is a
// finding.

#include <cstddef>
#include <cstdint>

#include "cipher/planning/progress.hpp"
#include "cipher/protocol/convert.hpp"
#include "wire.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace cipher;
  msg::Feedback feedback;
  if (!fuzzing::decode<msg::FeedbackPubSubType>(data, size, feedback)) return 0;
  const ProgressEvent event = protocol::fromWire(feedback.event());
  (void)describe(event);
  // The core event maps back to the same wire event.
  const msg::ProgressEvent back = protocol::toWire(event);
  if (back._d() != feedback.event()._d()) std::abort();
  return 0;
}

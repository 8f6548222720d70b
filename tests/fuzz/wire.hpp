#pragma once

// What every wire harness shares: decoding one sample exactly as the process's readers do
// (protocol::decodeSample, guarded.hpp), and the property that whatever a reader accepts its
// writer encodes again into a sample the reader accepts and that encodes to the same bytes.

#include <fastdds/rtps/common/SerializedPayload.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>

#include "cipher/protocol/dds.hpp"
#include "cipher/protocol/guarded.hpp"

namespace cipher::fuzzing {

/// The payload limit of every topic's reader but the goal's; the goal reader's is msg::MAX_GOAL_BYTES.
using protocol::kMaxSampleBytes;

/// Serializes `sample` as a DataWriter does (encapsulation + CDR).
template <typename PubSub>
eprosima::fastrtps::rtps::SerializedPayload_t encode(typename PubSub::type& sample) {
  PubSub pubsub;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(pubsub.getSerializedSizeProvider(&sample)());
  if (!pubsub.serialize(&sample, &payload)) std::abort();  // the writer cannot encode what was read
  return payload;
}

/// Decodes one sample; for an accepted one, checks that encoding it, decoding that and encoding
/// again gives the same bytes (aborts otherwise: a finding).
template <typename PubSub>
bool decode(const std::uint8_t* data, std::size_t size, typename PubSub::type& out,
            std::size_t maxBytes = kMaxSampleBytes) {
  std::string why;
  if (!protocol::decodeSample<PubSub>(data, size, out, &why, maxBytes)) return false;
  auto first = encode<PubSub>(out);
  typename PubSub::type again;
  if (!protocol::decodeSample<PubSub>(first.data, first.length, again, &why)) std::abort();
  const auto second = encode<PubSub>(again);
  if (first.length != second.length || std::memcmp(first.data, second.data, first.length) != 0) std::abort();
  return true;
}

}  // namespace cipher::fuzzing

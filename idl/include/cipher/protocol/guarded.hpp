#pragma once

// No sample can crash or blind a Cipher process. The generated PubSubType::deserialize catches
// only Fast CDR's NotEnoughMemoryException, so a bool byte of 2 (BadParamException) or any other
// decoding error escapes take_next_sample and ends the process. Every protocol type is
// registered as Guarded<PubSubType> instead: it catches everything, checks what the generated
// code does not (enum and union values in range, the size limit of the topic), and on failure
// resets the sample and marks it malformed for the taking thread. takeNext() reads that mark,
// drops the sample and reports it (rate-limited, naming topic and writer).

#include <cipher/msg/cipher_planning.h>
#include <cipher/msg/cipher_planningPubSubTypes.h>
#include <fastdds/rtps/common/Guid.h>
#include <fastdds/rtps/common/SerializedPayload.h>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/topic/TopicDescription.hpp>

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <map>
#include <mutex>
#include <string>

namespace cipher::protocol {

/// Why a decoded sample is not acceptable, empty when it is: enum values out of range, an
/// unknown union discriminator. (Sizes, strings and sequences are checked by Fast CDR itself.)
std::string malformation(const msg::Goal& sample);
std::string malformation(const msg::GoalResponse& sample);
std::string malformation(const msg::Feedback& sample);
std::string malformation(const msg::ResultPart& sample);
std::string malformation(const msg::ResultRequest& sample);
std::string malformation(const msg::CancelRequest& sample);
std::string malformation(const msg::CancelResponse& sample);
std::string malformation(const msg::ServerStatus& sample);
std::string malformation(const msg::Result& sample);

/// A sample of another protocol version that does not decode as this one (a goal of an older
/// client: protocol 4 ends before Problem.robot_types) but whose leading fields do: they are kept
/// so that the receiver can answer it (a Goal: server_id, client_id, goal_id and
/// protocol_version; the server replies PROTOCOL_MISMATCH). False when the sample is of this
/// version or its leading fields do not decode either: it stays malformed.
bool salvageOtherVersion(const eprosima::fastrtps::rtps::SerializedPayload_t& payload, msg::Goal& sample);
template <typename Sample>
bool salvageOtherVersion(const eprosima::fastrtps::rtps::SerializedPayload_t& /*payload*/,
                         Sample& /*sample*/) {
  return false;  // only goals carry a protocol version a reply can name
}

/// The outcome of the last Guarded deserialize on this thread (take_next_sample deserializes on
/// the calling thread). takeNext() clears it before each take.
struct DecodeMark {
  bool malformed = false;
  std::string why;
};
DecodeMark& lastDecode();

/// A generated PubSubType whose deserialize never throws and refuses malformed samples.
/// `maxBytes` (0: no limit) refuses larger payloads before decoding them.
template <typename PubSub>
class Guarded final : public PubSub {
 public:
  using Sample = typename PubSub::type;

  explicit Guarded(std::size_t maxBytes = 0) : maxBytes_(maxBytes) {}

  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override {
    auto* sample = static_cast<Sample*>(data);
    std::string why;
    const bool tooLarge = maxBytes_ != 0 && payload->length > maxBytes_;
    try {
      if (tooLarge) {
        why = "payload of " + std::to_string(payload->length) + " bytes exceeds the limit of " +
              std::to_string(maxBytes_);
      } else if (!PubSub::deserialize(payload, data)) {
        why = "truncated sample";
      } else {
        why = malformation(*sample);
      }
    } catch (const std::exception& e) {
      why = e.what();
      if (why.empty()) why = "undecodable sample";
    } catch (...) {
      why = "undecodable sample";
    }
    if (why.empty()) return true;
    *sample = Sample();
    // Another version's sample (within the size limit) may still be answered.
    if (!tooLarge && salvageOtherVersion(*payload, *sample)) return true;
    DecodeMark& mark = lastDecode();
    mark.malformed = true;
    mark.why = std::move(why);
    return false;
  }

 private:
  std::size_t maxBytes_;
};

/// Decodes one serialized sample (CDR with its 4-byte encapsulation header) of wire type
/// `Sample` exactly as a reader of this process would. False (and `why`) when it is malformed;
/// never throws. For the fuzz harnesses and tests.
template <typename PubSub>
bool decodeSample(const std::uint8_t* data, std::size_t size, typename PubSub::type& out,
                  std::string* why = nullptr, std::size_t maxBytes = 0) {
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(size));
  if (size > 0) std::copy(data, data + size, payload.data);
  payload.length = static_cast<std::uint32_t>(size);
  Guarded<PubSub> type(maxBytes);
  lastDecode() = {};
  const bool ok = type.deserialize(&payload, &out);
  if (!ok && why != nullptr) *why = lastDecode().why;
  return ok;
}

/// Counts malformed samples per topic and warns about them at most once per second per topic,
/// naming the topic, the writer and how many were dropped since the last warning. Thread-safe.
class MalformedSamples {
 public:
  void report(const std::string& topic, const eprosima::fastrtps::rtps::GUID_t& writer,
              const std::string& why);
  unsigned long long total() const;

 private:
  struct PerTopic {
    unsigned long long count = 0;
    unsigned long long unreported = 0;
    std::chrono::steady_clock::time_point lastWarning{};
  };
  mutable std::mutex mutex_;
  std::map<std::string, PerTopic> topics_;
  unsigned long long total_ = 0;
};

/// What takeNext found.
enum class Taken {
  Sample,     ///< `sample` and `info` hold the next sample (info.valid_data may be false: a dispose)
  Malformed,  ///< the next sample was malformed: dropped and reported; keep taking
  None        ///< nothing more to take
};

/// take_next_sample that never throws and drops malformed samples (reported to `malformed`).
template <typename Sample>
Taken takeNext(eprosima::fastdds::dds::DataReader* reader, Sample& sample,
               eprosima::fastdds::dds::SampleInfo& info, MalformedSamples& malformed) {
  lastDecode() = {};
  bool took = false;
  try {
    // A sample that fails to deserialize is removed from the history all the same, but Fast DDS
    // then returns an error code: the mark, not the code, says what happened.
    took = reader->take_next_sample(&sample, &info) == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK;
  } catch (const std::exception& e) {
    lastDecode() = {true, e.what()};
  } catch (...) {
    lastDecode() = {true, "undecodable sample"};
  }
  if (!took && !lastDecode().malformed) return Taken::None;
  if (lastDecode().malformed) {
    malformed.report(reader->get_topicdescription()->get_name(), info.sample_identity.writer_guid(),
                     lastDecode().why);
    sample = Sample();
    return Taken::Malformed;
  }
  return Taken::Sample;
}

}  // namespace cipher::protocol

#include "cipher/protocol/guarded.hpp"

#include <fastcdr/Cdr.h>
#include <fastcdr/FastBuffer.h>
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <array>
#include <sstream>

namespace cipher::protocol {

namespace {

// The last enumerator of each wire enum (idl/cipher_planning.idl): values above it are malformed.
constexpr auto kLastErrorCode = msg::ERROR_PLAN_NOT_SOLVED;
constexpr auto kLastGoalStatus = msg::STATUS_REJECTED;
constexpr auto kLastEventKind = msg::EVENT_MESSAGE;
constexpr auto kLastCancelCode = msg::CANCEL_NOT_OWNER;

template <typename Enum>
std::string outOfRange(const char* field, Enum value, Enum last) {
  const auto raw = static_cast<std::uint32_t>(value);
  if (raw <= static_cast<std::uint32_t>(last)) return {};
  return fmt::format("field '{}' has the value {}, beyond the last one ({})", field, raw,
                     static_cast<std::uint32_t>(last));
}

}  // namespace

std::string malformation(const msg::Goal& /*sample*/) {
  return {};  // no enums; strings, sequences and bools are checked while decoding
}

std::string malformation(const msg::GoalResponse& sample) {
  return outOfRange("error_code", sample.error_code(), kLastErrorCode);
}

std::string malformation(const msg::Feedback& sample) {
  return outOfRange("event", sample.event()._d(), kLastEventKind);
}

std::string malformation(const msg::ResultPart& sample) {
  return outOfRange("status", sample.status(), kLastGoalStatus);
}

std::string malformation(const msg::ResultRequest& /*sample*/) {
  return {};
}

std::string malformation(const msg::CancelRequest& /*sample*/) {
  return {};
}

std::string malformation(const msg::CancelResponse& sample) {
  return outOfRange("code", sample.code(), kLastCancelCode);
}

std::string malformation(const msg::ServerStatus& /*sample*/) {
  return {};
}

std::string malformation(const msg::Result& sample) {
  std::string why = outOfRange("status", sample.status(), kLastGoalStatus);
  if (why.empty()) why = outOfRange("error_code", sample.error_code(), kLastErrorCode);
  return why;
}

bool salvageOtherVersion(const eprosima::fastrtps::rtps::SerializedPayload_t& payload, msg::Goal& sample) {
  try {
    // Goal's leading members, as the generated Goal::deserialize reads them.
    namespace cdr = eprosima::fastcdr;
    cdr::FastBuffer buffer(reinterpret_cast<char*>(payload.data), payload.length);
    cdr::Cdr in(buffer, cdr::Cdr::DEFAULT_ENDIAN, cdr::Cdr::DDS_CDR);
    in.read_encapsulation();
    std::string serverId;
    std::string clientId;
    std::array<std::uint8_t, 16> uuid{};
    std::uint32_t version = 0;
    in >> serverId >> clientId >> uuid >> version;
    if (version == msg::PROTOCOL_VERSION) return false;  // this version's layout: truly malformed
    sample = msg::Goal();
    sample.server_id(std::move(serverId));
    sample.client_id(std::move(clientId));
    sample.goal_id().uuid(uuid);
    sample.protocol_version(version);
    return true;
  } catch (...) {
    return false;
  }
}

DecodeMark& lastDecode() {
  thread_local DecodeMark mark;
  return mark;
}

void MalformedSamples::report(const std::string& topic, const eprosima::fastrtps::rtps::GUID_t& writer,
                              const std::string& why) {
  const auto now = std::chrono::steady_clock::now();
  std::lock_guard<std::mutex> lock(mutex_);
  ++total_;
  PerTopic& t = topics_[topic];
  ++t.count;
  ++t.unreported;
  if (t.count > 1 && now - t.lastWarning < std::chrono::seconds(1)) return;
  std::ostringstream guid;
  if (writer == eprosima::fastrtps::rtps::GUID_t::unknown()) {
    guid << "unknown (a sample that fails to decode comes without its sample info)";
  } else {
    guid << writer;
  }
  spdlog::warn("dds: dropped {} malformed sample(s) on {} (last writer: {}): {}", t.unreported, topic,
               guid.str(), why);
  t.unreported = 0;
  t.lastWarning = now;
}

unsigned long long MalformedSamples::total() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return total_;
}

}  // namespace cipher::protocol

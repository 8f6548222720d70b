#include "cipher/protocol/result_parts.hpp"

#include <fastcdr/Cdr.h>
#include <fastcdr/FastBuffer.h>
#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

namespace cipher::protocol {

namespace cdr = eprosima::fastcdr;

std::vector<std::uint8_t> encodeResult(const msg::Result& result) {
  // Encapsulation (4 bytes) + the body; the generated size is an upper bound.
  std::vector<std::uint8_t> bytes(4 + msg::Result::getCdrSerializedSize(result));
  cdr::FastBuffer buffer(reinterpret_cast<char*>(bytes.data()), bytes.size());
  cdr::Cdr out(buffer, cdr::Cdr::DEFAULT_ENDIAN, cdr::Cdr::DDS_CDR);
  out.serialize_encapsulation();
  result.serialize(out);
  bytes.resize(out.getSerializedDataLength());
  return bytes;
}

msg::Result decodeResult(std::vector<std::uint8_t> bytes) {
  cdr::FastBuffer buffer(reinterpret_cast<char*>(bytes.data()), bytes.size());
  cdr::Cdr in(buffer, cdr::Cdr::DEFAULT_ENDIAN, cdr::Cdr::DDS_CDR);
  msg::Result result;
  try {
    in.read_encapsulation();
    result.deserialize(in);
  } catch (const std::exception& e) {
    throw std::runtime_error(fmt::format("result of {} bytes cannot be decoded: {}", bytes.size(), e.what()));
  }
  return result;
}

std::vector<msg::ResultPart> splitResult(const msg::Result& result, std::size_t partBytes) {
  if (partBytes == 0) throw std::invalid_argument("result part size 0");
  const std::vector<std::uint8_t> bytes = encodeResult(result);
  const std::size_t parts = std::max<std::size_t>(1, (bytes.size() + partBytes - 1) / partBytes);
  std::vector<msg::ResultPart> out(parts);
  for (std::size_t i = 0; i < parts; ++i) {
    msg::ResultPart& part = out[i];
    part.client_id(result.client_id());
    part.goal_id(result.goal_id());
    part.server_id(result.server_id());
    part.status(result.status());
    part.part(static_cast<std::uint32_t>(i));
    part.parts(static_cast<std::uint32_t>(parts));
    part.total_bytes(static_cast<std::uint32_t>(bytes.size()));
    const std::size_t begin = i * partBytes;
    const std::size_t end = std::min(bytes.size(), begin + partBytes);
    part.data().assign(bytes.begin() + static_cast<std::ptrdiff_t>(begin),
                       bytes.begin() + static_cast<std::ptrdiff_t>(end));
  }
  return out;
}

std::optional<msg::Result> ResultAssembler::add(const msg::ResultPart& part) {
  const GoalIdBytes goal = part.goal_id().uuid();
  if (part.part() == 0) {
    Partial fresh;
    fresh.serverId = part.server_id();
    fresh.parts = part.parts();
    fresh.totalBytes = part.total_bytes();
    fresh.bytes.reserve(part.total_bytes());
    partial_[goal] = std::move(fresh);
  }
  auto it = partial_.find(goal);
  const auto fail = [&](const std::string& why) {
    if (it != partial_.end()) partial_.erase(it);
    throw std::runtime_error(
        fmt::format("result part {}/{} of goal {}: {}", part.part() + 1, part.parts(), toString(goal), why));
  };
  if (it == partial_.end()) fail("no part 1 before it");
  Partial& p = it->second;
  if (part.part() != p.next || part.parts() != p.parts || part.total_bytes() != p.totalBytes ||
      part.server_id() != p.serverId) {
    fail(fmt::format("expected part {}/{} from {}", p.next + 1, p.parts, p.serverId));
  }
  if (p.bytes.size() + part.data().size() > p.totalBytes) fail("more bytes than announced");
  p.bytes.insert(p.bytes.end(), part.data().begin(), part.data().end());
  ++p.next;
  if (p.next < p.parts) return std::nullopt;
  if (p.bytes.size() != p.totalBytes)
    fail(fmt::format("{} bytes, {} announced", p.bytes.size(), p.totalBytes));
  std::vector<std::uint8_t> bytes = std::move(p.bytes);
  partial_.erase(it);
  return decodeResult(std::move(bytes));
}

void ResultAssembler::drop(const GoalIdBytes& goal) {
  partial_.erase(goal);
}

}  // namespace cipher::protocol

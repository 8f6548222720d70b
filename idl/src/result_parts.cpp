#include "cipher/protocol/result_parts.hpp"

#include <fastcdr/Cdr.h>
#include <fastcdr/FastBuffer.h>
#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

namespace cipher::protocol {

namespace cdr = eprosima::fastcdr;

namespace {

// Encodes into `bytes` (resized, capacity kept); returns the encoded length.
std::size_t encodeInto(const msg::Result& result, std::vector<std::uint8_t>& bytes) {
  // Encapsulation (4 bytes) + the body; the generated size is an upper bound.
  const std::size_t bound = 4 + msg::Result::getCdrSerializedSize(result);
  if (bytes.size() < bound) bytes.resize(bound);
  cdr::FastBuffer buffer(reinterpret_cast<char*>(bytes.data()), bytes.size());
  cdr::Cdr out(buffer, cdr::Cdr::DEFAULT_ENDIAN, cdr::Cdr::DDS_CDR);
  out.serialize_encapsulation();
  result.serialize(out);
  return out.getSerializedDataLength();
}

}  // namespace

std::vector<std::uint8_t> encodeResult(const msg::Result& result) {
  std::vector<std::uint8_t> bytes;
  bytes.resize(encodeInto(result, bytes));
  return bytes;
}

msg::Result decodeResult(std::vector<std::uint8_t>& bytes) {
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

std::size_t ResultSplitter::encode(const msg::Result& result, std::size_t partBytes) {
  if (partBytes == 0) throw std::invalid_argument("result part size 0");
  length_ = encodeInto(result, buffer_);
  partBytes_ = partBytes;
  parts_ = std::max<std::size_t>(1, (length_ + partBytes - 1) / partBytes);
  clientId_ = result.client_id();
  serverId_ = result.server_id();
  goalId_ = result.goal_id();
  status_ = result.status();
  return parts_;
}

void ResultSplitter::fill(std::size_t index, msg::ResultPart& part) const {
  if (index >= parts_) throw std::out_of_range(fmt::format("result part {} of {}", index, parts_));
  part.client_id(clientId_);
  part.goal_id(goalId_);
  part.server_id(serverId_);
  part.status(status_);
  part.part(static_cast<std::uint32_t>(index));
  part.parts(static_cast<std::uint32_t>(parts_));
  part.total_bytes(static_cast<std::uint32_t>(length_));
  const std::size_t begin = std::min(length_, index * partBytes_);
  const std::size_t end = std::min(length_, begin + partBytes_);
  part.data().assign(buffer_.begin() + static_cast<std::ptrdiff_t>(begin),
                     buffer_.begin() + static_cast<std::ptrdiff_t>(end));
}

std::vector<msg::ResultPart> splitResult(const msg::Result& result, std::size_t partBytes) {
  ResultSplitter splitter;
  std::vector<msg::ResultPart> out(splitter.encode(result, partBytes));
  for (std::size_t i = 0; i < out.size(); ++i) splitter.fill(i, out[i]);
  return out;
}

std::optional<msg::Result> ResultAssembler::add(const msg::ResultPart& part) {
  const GoalIdBytes goal = part.goal_id().uuid();
  if (part.part() == 0) {
    Partial fresh;
    fresh.serverId = part.server_id();
    fresh.parts = part.parts();
    fresh.totalBytes = part.total_bytes();
    fresh.bytes = std::move(spare_);  // warm memory from the last result, when there is one
    fresh.bytes.clear();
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
  msg::Result result = decodeResult(bytes);
  spare_ = std::move(bytes);
  return result;
}

void ResultAssembler::drop(const GoalIdBytes& goal) {
  partial_.erase(goal);
}

}  // namespace cipher::protocol

#pragma once

// A Result travels as ResultPart samples of at most RESULT_PART_BYTES each, so no sample is ever
// fragmented by Fast DDS (see idl/cipher_planning.idl, "cipher/result"). This is the cutting
// (server) and the reassembly (client).

#include <cipher/msg/cipher_planning.h>

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "cipher/protocol/convert.hpp"

namespace cipher::protocol {

/// CDR encoding (with encapsulation header) of a result.
std::vector<std::uint8_t> encodeResult(const msg::Result& result);
/// Decodes encodeResult's bytes (not changed, but Fast CDR reads through a mutable buffer);
/// throws std::runtime_error when they are not a Result.
msg::Result decodeResult(std::vector<std::uint8_t>& bytes);

/// Cuts results into parts, reusing its buffers from one result to the next: a fresh multi-MB
/// buffer per result costs more in page faults (about 3 ms per MB measured here) than encoding
/// it. One per writing thread.
class ResultSplitter {
 public:
  /// Encodes `result`; returns how many parts it has (at least one).
  std::size_t encode(const msg::Result& result, std::size_t partBytes = msg::RESULT_PART_BYTES);
  /// Part `index` of the last encoded result, into `part` (whose buffers are reused too).
  void fill(std::size_t index, msg::ResultPart& part) const;
  std::size_t bytes() const { return length_; }

 private:
  std::vector<std::uint8_t> buffer_;
  std::size_t length_ = 0;
  std::size_t partBytes_ = msg::RESULT_PART_BYTES;
  std::size_t parts_ = 0;
  std::string clientId_;
  std::string serverId_;
  msg::GoalId goalId_;
  msg::GoalStatus status_ = msg::STATUS_UNKNOWN;
};

/// The parts of `result`, in sending order (at least one, even for an empty plan).
std::vector<msg::ResultPart> splitResult(const msg::Result& result,
                                         std::size_t partBytes = msg::RESULT_PART_BYTES);

/// Collects the parts of results (from one reliable writer they arrive in order; a part 0
/// restarts a goal's result, e.g. when a ResultRequest re-sends it). Not thread-safe.
class ResultAssembler {
 public:
  /// Adds one part. Returns the whole result when this was its last part; throws
  /// std::runtime_error (and drops the goal's parts) when the parts do not fit together.
  std::optional<msg::Result> add(const msg::ResultPart& part);
  /// Forgets a goal's partial result (goal finished otherwise, or timed out).
  void drop(const GoalIdBytes& goal);
  /// Goals with a partial result.
  std::size_t partial() const { return partial_.size(); }

 private:
  struct Partial {
    std::string serverId;
    std::uint32_t parts = 0;
    std::uint32_t next = 0;
    std::uint32_t totalBytes = 0;
    std::vector<std::uint8_t> bytes;
  };
  std::map<GoalIdBytes, Partial> partial_;
  std::vector<std::uint8_t> spare_;  // the last decoded result's buffer, for the next one
};

}  // namespace cipher::protocol

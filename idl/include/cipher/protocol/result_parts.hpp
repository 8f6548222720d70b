#pragma once

// A Result travels as ResultPart samples of at most RESULT_PART_BYTES each, so no sample is ever
// fragmented by Fast DDS (see idl/cipher_planning.idl, "cipher/result"). This is the cutting
// (server) and the reassembly (client), plus the direct path between the core Plan and the CDR
// bytes that the server and the client use: a plan is encoded straight from its trajectories and
// decoded straight into them, trajectory by trajectory as the parts arrive, never copied into
// wire types (for a 32-robot plan those copies and their fresh memory were most of the time
// between "planned" and "received").

#include <cipher/msg/cipher_planning.h>

#include "cipher/protocol/transport_options.hpp"

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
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

/// A result as the server sends and keeps it: every field but the trajectories in `header` (its
/// own trajectories stay empty) and the plan's trajectories beside it, moved, not copied.
struct OutgoingResult {
  msg::Result header;
  std::vector<Trajectory> trajectories;  ///< empty unless the plan is solved
  std::vector<RobotTypePtr> types;       ///< robot type of each trajectory (nullptr: unnamed)

  /// Heap memory the result holds (each state and action with its allocation), an estimate for
  /// bounding caches of results.
  std::size_t memoryBytes() const;
};

/// The CDR encoding of `result` with its trajectories, addressed to `clientId`: byte for byte what
/// fillResult and encodeResult give for the same plan. `bytes` grows as needed and keeps its
/// capacity; returns the encoded length. Throws std::invalid_argument as shapeOf does.
std::size_t encodeResult(const OutgoingResult& result, const std::string& clientId,
                         std::vector<std::uint8_t>& bytes);

/// Cuts results into parts, reusing its buffers from one result to the next: a fresh multi-MB
/// buffer per result costs more in page faults (about 3 ms per MB measured here) than encoding
/// it. One per writing thread.
class ResultSplitter {
 public:
  /// Encodes `result`; returns how many parts it has (at least one).
  std::size_t encode(const msg::Result& result, std::size_t partBytes = msg::RESULT_PART_BYTES);
  /// Encodes `result` for `clientId` (its own client, or whoever asked for it again).
  std::size_t encode(const OutgoingResult& result, const std::string& clientId,
                     std::size_t partBytes = msg::RESULT_PART_BYTES);
  /// Part `index` of the last encoded result, into `part` (whose buffers are reused too).
  void fill(std::size_t index, msg::ResultPart& part) const;
  std::size_t bytes() const { return length_; }

 private:
  std::size_t cut(const msg::Result& header, const std::string& clientId, std::size_t partBytes);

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

/// The order in which one goal's parts must arrive: part 0 first (it restarts the goal's result,
/// e.g. when a ResultRequest re-sends it), then 1, 2, ... with the same count, size and server.
struct PartSequence {
  std::string serverId;
  std::uint32_t parts = 0;
  std::uint32_t next = 0;
  std::uint32_t totalBytes = 0;

  explicit PartSequence(const msg::ResultPart& first);
  /// Empty when `part` is the next one and its bytes fit in what was announced after `received`;
  /// else why not.
  std::string refuse(const msg::ResultPart& part, std::size_t received) const;
};

/// Collects the parts of results into msg::Result (from one reliable writer they arrive in
/// order). Not thread-safe.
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
    PartSequence sequence;
    std::vector<std::uint8_t> bytes;
  };
  std::map<GoalIdBytes, Partial> partial_;
  std::vector<std::uint8_t> spare_;  // the last decoded result's buffer, for the next one
};

/// A result decoded from its parts straight into the core plan.
struct ReceivedResult {
  msg::Result header;  ///< every field but the trajectories (left empty)
  Plan plan;           ///< what planOf gives for the whole result
  std::string error;   ///< non-empty: the trajectories did not check out (checkTrajectory) and
                       ///< `plan` has none
  /// robot_type of each trajectory in `plan`, as the sender named it (a built-in type, or one of
  /// the request's robot_types rows).
  std::vector<std::string> robotTypes;
};

/// Whether a result's trajectories answer the request they were asked for: when solved, one per
/// robot, each of the robot's type (`types[i]`, as the request resolved it: built-in or one of
/// its robot_types rows) with states of that type's size. The decoder alone cannot know a custom
/// type's size (it takes it from the wire); this is the check against the request's own types.
/// Empty when they fit, otherwise why not (robot named). A null type is not checked.
std::string checkAgainstRequest(const ReceivedResult& result, const std::vector<RobotTypePtr>& types);

/// Whether a plan's execution dependencies and couplings name only robots and steps it has: each
/// entry's robots exist and differ, each step is one of its robot's own (a motion from state k to
/// k + 1 of its trajectory), each state to wait for one the robot waited for reaches (an entry
/// past a trajectory would make an executor wait for ever). Empty when they do (or there are
/// none), else why not, the entry and robot named. Part of checkAgainstRequest.
std::string checkDependencies(const Plan& plan);

/// Collects the parts of results like ResultAssembler, but decodes each trajectory into the plan
/// as soon as its bytes are in, so decoding overlaps the transfer of the later parts and no wire
/// copy of the trajectories is ever made. Not thread-safe.
class ResultReceiver {
 public:
  /// Memory a receiver may hold for results not yet complete.
  using Limits = ResultLimits;
  ResultReceiver();
  explicit ResultReceiver(Limits limits);
  ~ResultReceiver();
  ResultReceiver(const ResultReceiver&) = delete;
  ResultReceiver& operator=(const ResultReceiver&) = delete;

  /// Adds one part. Returns the result when this was its last part; throws std::runtime_error
  /// (and drops the goal's parts) when the parts do not fit together, do not decode, or a first
  /// part announces more than the limits allow (nothing is reserved then).
  std::optional<ReceivedResult> add(const msg::ResultPart& part);
  void drop(const GoalIdBytes& goal);
  std::size_t partial() const { return partial_.size(); }
  /// Bytes announced by the partial results (what they may grow to).
  std::size_t bufferedBytes() const;

 private:
  struct Partial;
  Limits limits_;
  std::map<GoalIdBytes, std::unique_ptr<Partial>> partial_;
  std::vector<std::uint8_t> spare_;
};

}  // namespace cipher::protocol

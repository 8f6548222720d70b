#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace bench {

/// The instance families the generator draws, after the shared ones.
enum class InstanceKind { Open, Rooms, LowClutter, MediumClutter, HighClutter };

const char* toString(InstanceKind kind);
/// "open", "rooms", "low_clutter", "medium_clutter", "high_clutter"; false for anything else.
bool parseInstanceKind(const std::string& text, InstanceKind& out);
const std::vector<InstanceKind>& allInstanceKinds();

/// No draw gave a valid instance (e.g. too many robots for the free space).
class GenerationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct GeneratorOptions {
  InstanceKind kind = InstanceKind::Rooms;
  int size = 100;    ///< square workspace [0, size]^2
  int robots = 128;  ///< unicycle_first_order_0_sphere robots
  std::uint64_t seed = 1;
  int maxAttempts = 200;  ///< draws tried before giving up
};

/// Draws an instance and returns its file text (cipher::formatInstance). The same options give
/// byte-identical text. Obstacles: none (open); four walls from the middle of each border leaving
/// four rooms joined around the centre (rooms); five square boxes with side 8 / 16 / 24 % of the
/// workspace at random places, apart from each other (clutter). Starts and goals are drawn in the
/// largest connected component of the free space of a fine occupancy grid (so every goal is
/// reachable from its start), clear of the boxes and borders by the radius plus a margin, and
/// apart from every other start (goal) by twice the radius plus a margin. The text is read back
/// with cipher::parseInstance and checked with cipher::checkProblem; a draw that fails is
/// redrawn. Throws std::invalid_argument for bad options and GenerationError when no draw
/// succeeds.
std::string generateInstance(const GeneratorOptions& options);

}  // namespace bench

#pragma once

// The one seed derivation of every planner. A plan depends only on the request's seed: every
// random stream of a run (a robot's RRT in a priority attempt, a repair's re-plan, an OMPL
// sampler) gets its own seed derived from it and the stream's coordinates, so the same request
// gives the same plan and nearby seeds or coordinates give unrelated streams.

#include <cstdint>
#include <initializer_list>

namespace cipher {

/// What a stream is for: the first coordinate of every derived seed, so that streams of
/// different purposes never coincide.
namespace seeds {
constexpr std::uint64_t kPrioritized = 1;      ///< {attempt, robot}: prioritized planning's RRT
constexpr std::uint64_t kKinoPrioritized = 2;  ///< {attempt, robot}: kino-decoupled-rrt's control planner
constexpr std::uint64_t kGuided = 3;           ///< {robot}: CIPHER phase 3
constexpr std::uint64_t kResolution = 4;       ///< {round, piece, robot}: CIPHER phase 5 re-plans (round 0:
                                               ///< wide re-timing's re-routes, piece = its round)
constexpr std::uint64_t kLocalMapf = 5;        ///< {round, rings}: phase 5's local MAPF
constexpr std::uint64_t kRetry = 6;            ///< {attempt}: CIPHER's run seed after a failed attempt
constexpr std::uint64_t kLocalComposite = 7;  ///< {group size}: CIPHER's joint plan of the robots in conflict
}  // namespace seeds

/// `seed` mixed with each coordinate in turn (a splitmix64 step per coordinate).
std::uint64_t deriveSeed(std::uint64_t seed, std::initializer_list<std::uint64_t> coordinates);

/// The same, cut to the 32 bits OMPL's random number generators take.
std::uint_fast32_t deriveSeed32(std::uint64_t seed, std::initializer_list<std::uint64_t> coordinates);

}  // namespace cipher

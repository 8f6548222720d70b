#include "cipher/planning/seeds.hpp"

namespace cipher {

namespace {

std::uint64_t splitmix(std::uint64_t seed, std::uint64_t salt) {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ULL * (salt + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

}  // namespace

std::uint64_t deriveSeed(std::uint64_t seed, std::initializer_list<std::uint64_t> coordinates) {
  std::uint64_t z = seed;
  for (std::uint64_t c : coordinates) z = splitmix(z, c);
  return z;
}

std::uint_fast32_t deriveSeed32(std::uint64_t seed, std::initializer_list<std::uint64_t> coordinates) {
  return static_cast<std::uint_fast32_t>(deriveSeed(seed, coordinates) & 0xFFFFFFFFULL);
}

}  // namespace cipher

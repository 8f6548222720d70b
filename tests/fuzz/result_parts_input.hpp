#pragma once

// The input format of tests/fuzz/result_parts.cpp, shared with the seed generator
// (seeds/make_seeds.cpp). First byte: the mode (its lowest bit).
//  - kWholeResult: second byte B, then one Result encoding (encapsulation + CDR), decoded with
//    decodeResult (+ malformation, planOf) and fed to a ResultReceiver as the parts of one
//    result, cut every 1 + 8 * B bytes.
//  - kPartSamples: the rest is a sequence of serialized ResultPart samples separated by
//    kSeparator, each decoded as the result reader does and added to one ResultReceiver.

#include <cstdint>

namespace cipher::fuzzing {

inline constexpr std::uint8_t kWholeResult = 0;
inline constexpr std::uint8_t kPartSamples = 1;
inline constexpr std::uint8_t kSeparator[8] = {0xC1, 0x9E, 'P', 'A', 'R', 'T', 0x9E, 0xC1};

}  // namespace cipher::fuzzing

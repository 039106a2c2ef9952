// A counter-based random number: the n-th output of SplitMix64 seeded with `seed`
// (Steele, Lea, Flood 2014), computed directly from n, so a draw does not depend
// on the order in which draws are made. Stage 1's consensus circle fit and stage
// 8's Firefly algorithm (Alg. 2) use it: deterministic for a seed, no state.
#pragma once

#include <cstdint>

namespace flisp::ugv {

/// Uniform in [0, 1), 53 bits.
inline double unit_random(std::uint64_t seed, std::uint64_t n) {
  std::uint64_t z = seed + (n + 1) * 0x9E3779B97F4A7C15ULL;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  z ^= z >> 31;
  return static_cast<double>(z >> 11) * 0x1.0p-53;
}

}  // namespace flisp::ugv

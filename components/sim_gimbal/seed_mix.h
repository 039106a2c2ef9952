// Per-frame random seeds: frame n of a run with seed s gets its own stream,
// whatever frames came before or were skipped (same seed, same frames).
#pragma once

#include <cstdint>

namespace flisp::sim {

/// SplitMix64's finaliser: a well-mixed 64-bit value of (seed, index).
inline uint64_t mix_seed(uint64_t seed, uint64_t index) {
  uint64_t z = seed + 0x9E3779B97F4A7C15ULL * (index + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

}  // namespace flisp::sim

// Counter-based random numbers: each pixel's draws are a hash of (seed, scan,
// pixel, draw), so a scan is the same for a seed whatever order or thread
// computes its pixels, and scans do not depend on the ones before.
#pragma once

#include <cmath>
#include <cstdint>

namespace flisp::sim {

/// splitmix64's finaliser: a bijective 64-bit mix with full avalanche.
inline uint64_t mix64(uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

class PixelRandom {
 public:
  PixelRandom(uint64_t seed, uint64_t scan, uint64_t pixel)
      : state_(mix64(seed ^ mix64(scan ^ mix64(pixel)))) {}
  /// Uniform in (0, 1].
  double uniform() { return (static_cast<double>(mix64(state_++) >> 11) + 1.0) * 0x1.0p-53; }
  /// Standard normal (Box-Muller).
  double normal() {
    const double radius = std::sqrt(-2.0 * std::log(uniform()));
    return radius * std::cos(2.0 * M_PI * uniform());
  }

 private:
  uint64_t state_;
};

}  // namespace flisp::sim

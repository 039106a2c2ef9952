// The standalone fuzz driver's mutations (fuzz_driver.cc): deterministic for a
// seed, aimed at what a PCD reader trusts (header numbers, DATA kinds, sizes)
// and, with mutate_u32, at a binary format's u32 lengths and counts.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace flisp::fuzz {

/// xorshift64*: the same sequence on every machine.
class Random {
 public:
  explicit Random(std::uint64_t seed) : state_(seed * 0x9E3779B97F4A7C15ull + 1) {}
  std::uint64_t next();
  /// Uniform in [0, n); 0 when n is 0.
  std::size_t below(std::size_t n) { return n == 0 ? 0 : static_cast<std::size_t>(next() % n); }

 private:
  std::uint64_t state_;
};

/// `input` changed by 1-4 stacked mutations: bit flips, interesting bytes,
/// truncation, inserted/removed/duplicated ranges, header numbers replaced by
/// edge values, DATA kinds swapped, header lines dropped or repeated, or a
/// splice with `other` (another corpus file).
std::string mutate(const std::string& input, const std::string& other, Random& random);

/// For binary formats (ROS bags: FuzzTarget::mutate_u32_fields): half the time
/// `mutate`, then 0-2 u32s at random offsets (at least 1 when `mutate` was not
/// used) replaced by edge values, a neighbour of themselves or about the
/// input's size.
std::string mutate_u32(const std::string& input, const std::string& other, Random& random);

}  // namespace flisp::fuzz

// Four float lanes for the pass over a whole cloud (corridor_points.cc): GCC and
// Clang vector extensions, which compile to SSE2 on x86-64 and NEON on aarch64
// without intrinsics or -march flags. Arithmetic and comparisons act lane by lane
// with the scalar operations' IEEE rounding, so a lane computes what the same
// scalar expression computes.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>

namespace flisp::uav::lanes {

constexpr std::size_t kCount = 4;
using Floats = float __attribute__((vector_size(16)));
/// A comparison's result: -1 (all bits set) where true, 0 where false.
using Mask = std::int32_t __attribute__((vector_size(16)));

inline bool none(Mask m) {
  std::uint64_t words[2];
  std::memcpy(words, &m, sizeof words);
  return (words[0] | words[1]) == 0;
}

/// Lanes of `value` where `m` is set, 0 elsewhere (bitwise: no arithmetic on
/// the masked lanes, so NaN and inf there vanish).
inline Floats keep(Mask m, Floats value) { return reinterpret_cast<Floats>(reinterpret_cast<Mask>(value) & m); }

inline float load_float(const std::uint8_t* p) {
  float value;
  std::memcpy(&value, p, sizeof value);
  return value;
}

/// The floats at p, p + step, p + 2 step, p + 3 step (any layout).
inline Floats load_strided(const std::uint8_t* p, std::size_t step) {
  return Floats{load_float(p), load_float(p + step), load_float(p + 2 * step), load_float(p + 3 * step)};
}

namespace detail {
// (a0, b0, a1, b1), (a2, b2, a3, b3), (a0, a1, b0, b1), (a2, a3, b2, b3).
#if defined(__clang__)
inline Floats interleave_low(Floats a, Floats b) { return __builtin_shufflevector(a, b, 0, 4, 1, 5); }
inline Floats interleave_high(Floats a, Floats b) { return __builtin_shufflevector(a, b, 2, 6, 3, 7); }
inline Floats low_halves(Floats a, Floats b) { return __builtin_shufflevector(a, b, 0, 1, 4, 5); }
inline Floats high_halves(Floats a, Floats b) { return __builtin_shufflevector(a, b, 2, 3, 6, 7); }
#else
inline Floats interleave_low(Floats a, Floats b) { return __builtin_shuffle(a, b, Mask{0, 4, 1, 5}); }
inline Floats interleave_high(Floats a, Floats b) { return __builtin_shuffle(a, b, Mask{2, 6, 3, 7}); }
inline Floats low_halves(Floats a, Floats b) { return __builtin_shuffle(a, b, Mask{0, 1, 4, 5}); }
inline Floats high_halves(Floats a, Floats b) { return __builtin_shuffle(a, b, Mask{2, 3, 6, 7}); }
#endif
}  // namespace detail

/// x, y, z of the four points at p, p + step, ... whose coordinates are three
/// consecutive floats at p: one 16-byte load a point (it reads 4 bytes past z,
/// which must be readable) and a 4 x 4 transpose.
inline void load_xyz_consecutive(const std::uint8_t* p, std::size_t step, Floats& x, Floats& y,
                                 Floats& z) {
  Floats p0, p1, p2, p3;
  std::memcpy(&p0, p, sizeof p0);
  std::memcpy(&p1, p + step, sizeof p1);
  std::memcpy(&p2, p + 2 * step, sizeof p2);
  std::memcpy(&p3, p + 3 * step, sizeof p3);
  const Floats xy01 = detail::interleave_low(p0, p1), xy23 = detail::interleave_low(p2, p3);
  const Floats zw01 = detail::interleave_high(p0, p1), zw23 = detail::interleave_high(p2, p3);
  x = detail::low_halves(xy01, xy23);
  y = detail::high_halves(xy01, xy23);
  z = detail::low_halves(zw01, zw23);
}

}  // namespace flisp::uav::lanes

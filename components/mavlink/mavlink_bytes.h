// Little-endian field access inside a MAVLink payload (the wire order on every
// host). Callers give offsets from formats.md's layouts; the payload is always
// padded to the message's full length first, so offsets are in range.
#pragma once

#include <cstdint>
#include <cstring>
#include <vector>

namespace flisp::mavlink {

using Payload = std::vector<std::uint8_t>;

inline void put_u8(Payload& p, std::size_t at, std::uint8_t v) { p.at(at) = v; }
inline void put_u16(Payload& p, std::size_t at, std::uint16_t v) {
  p.at(at) = static_cast<std::uint8_t>(v);
  p.at(at + 1) = static_cast<std::uint8_t>(v >> 8);
}
inline void put_u32(Payload& p, std::size_t at, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) p.at(at + i) = static_cast<std::uint8_t>(v >> (8 * i));
}
inline void put_i32(Payload& p, std::size_t at, std::int32_t v) { put_u32(p, at, static_cast<std::uint32_t>(v)); }
inline void put_f32(Payload& p, std::size_t at, float v) {
  std::uint32_t bits;
  std::memcpy(&bits, &v, sizeof bits);
  put_u32(p, at, bits);
}

inline std::uint8_t get_u8(const Payload& p, std::size_t at) { return p.at(at); }
inline std::uint16_t get_u16(const Payload& p, std::size_t at) {
  return static_cast<std::uint16_t>(p.at(at) | (p.at(at + 1) << 8));
}
inline std::uint32_t get_u32(const Payload& p, std::size_t at) {
  std::uint32_t v = 0;
  for (int i = 0; i < 4; ++i) v |= static_cast<std::uint32_t>(p.at(at + i)) << (8 * i);
  return v;
}
inline std::int32_t get_i32(const Payload& p, std::size_t at) { return static_cast<std::int32_t>(get_u32(p, at)); }
inline float get_f32(const Payload& p, std::size_t at) {
  const std::uint32_t bits = get_u32(p, at);
  float v;
  std::memcpy(&v, &bits, sizeof v);
  return v;
}

}  // namespace flisp::mavlink

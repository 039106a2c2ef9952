// CRC-16/MCRF4XX (the X.25 CRC MAVLink uses): polynomial 0x1021 reflected,
// initial value 0xFFFF, no final xor. Check value: "123456789" -> 0x6F91.
#pragma once

#include <cstddef>
#include <cstdint>

namespace flisp::mavlink {

constexpr std::uint16_t kCrcInit = 0xFFFF;

/// Adds one byte to a running CRC.
std::uint16_t crc_accumulate(std::uint8_t byte, std::uint16_t crc);
/// Adds `size` bytes to a running CRC (start with kCrcInit).
std::uint16_t crc_accumulate(const std::uint8_t* data, std::size_t size, std::uint16_t crc = kCrcInit);

}  // namespace flisp::mavlink

// CRC-32 as MCAP uses it (zlib's: poly 0xEDB88320 reflected, init and final xor 0xFFFFFFFF).
#pragma once

#include <cstddef>
#include <cstdint>

namespace flisp::recording::mcap {

/// Continues `crc` (0 to start) over `size` bytes.
uint32_t crc32_update(uint32_t crc, const uint8_t* data, std::size_t size);

}  // namespace flisp::recording::mcap

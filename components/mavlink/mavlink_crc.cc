#include "components/mavlink/mavlink_crc.h"

namespace flisp::mavlink {

std::uint16_t crc_accumulate(std::uint8_t byte, std::uint16_t crc) {
  // MAVLink's crc_accumulate (checksum.h): the byte-wise form of the reflected 0x1021.
  std::uint8_t tmp = byte ^ static_cast<std::uint8_t>(crc & 0xFF);
  tmp = static_cast<std::uint8_t>(tmp ^ (tmp << 4));
  return static_cast<std::uint16_t>((crc >> 8) ^ (tmp << 8) ^ (tmp << 3) ^ (tmp >> 4));
}

std::uint16_t crc_accumulate(const std::uint8_t* data, std::size_t size, std::uint16_t crc) {
  for (std::size_t i = 0; i < size; ++i) crc = crc_accumulate(data[i], crc);
  return crc;
}

}  // namespace flisp::mavlink

#include "components/sim_lidar/os1_packets.h"

#include <cstring>
#include <stdexcept>
#include <string>

namespace flisp::sim {

namespace {
template <class T>
void put(uint8_t* at, T value) {  // the sensor is little-endian, as is every host we build for
  std::memcpy(at, &value, sizeof value);
}
}  // namespace

std::vector<std::vector<uint8_t>> to_legacy_packets(const Os1Scan& scan) {
  if (scan.beams != kLegacyPixelsPerColumn || scan.columns % kLegacyColumnsPerPacket != 0) {
    throw std::invalid_argument("LEGACY packets need 64 beams and columns a multiple of 16; scan has " +
                                std::to_string(scan.beams) + " x " + std::to_string(scan.columns));
  }
  const uint32_t ticks_per_column = kLegacyEncoderTicks / static_cast<uint32_t>(scan.columns);
  std::vector<std::vector<uint8_t>> packets(
      static_cast<std::size_t>(scan.columns / kLegacyColumnsPerPacket),
      std::vector<uint8_t>(kLegacyPacketBytes, 0));
  for (int m = 0; m < scan.columns; ++m) {
    uint8_t* column = packets[static_cast<std::size_t>(m / kLegacyColumnsPerPacket)].data() +
                      static_cast<std::size_t>(m % kLegacyColumnsPerPacket) * kLegacyColumnBytes;
    put(column + 0,
        static_cast<uint64_t>(scan.start_ns + scan.column_offset_ns[static_cast<std::size_t>(m)]));
    put(column + 8, static_cast<uint16_t>(m));
    put(column + 10, scan.frame_id);
    put(column + 12, static_cast<uint32_t>(m) * ticks_per_column);
    for (int b = 0; b < scan.beams; ++b) {
      const Os1Return& pixel = scan.at(b, m);
      uint8_t* at = column + 16 + static_cast<std::size_t>(b) * kLegacyPixelBytes;
      put(at + 0, pixel.range_mm & 0xFFFFFu);
      put(at + 4, pixel.reflectivity);
      put(at + 6, pixel.signal);
      put(at + 8, pixel.near_ir);
    }
    put(column + kLegacyColumnBytes - 4, kLegacyStatusValid);
  }
  return packets;
}

}  // namespace flisp::sim

#include "components/ouster_os1/legacy_packet.h"

#include <cstring>

namespace flisp::ouster {

namespace {
template <class T>
T get(const uint8_t* at) {  // the sensor is little-endian, as is every host we build for
  T value;
  std::memcpy(&value, at, sizeof value);
  return value;
}
}  // namespace

LidarColumn decode_column(const uint8_t* packet, int index) {
  const uint8_t* at = packet + static_cast<std::size_t>(index) * kColumnBytes;
  LidarColumn column;
  column.timestamp_ns = get<uint64_t>(at + 0);
  column.measurement_id = get<uint16_t>(at + 8);
  column.frame_id = get<uint16_t>(at + 10);
  column.encoder_count = get<uint32_t>(at + 12);
  for (int b = 0; b < kPixelsPerColumn; ++b) {
    const uint8_t* pixel = at + kColumnHeaderBytes + static_cast<std::size_t>(b) * kPixelBytes;
    column.pixels[b].range_mm = get<uint32_t>(pixel + 0) & kRangeMask;
    column.pixels[b].reflectivity = get<uint16_t>(pixel + 4);
    column.pixels[b].signal = get<uint16_t>(pixel + 6);
    column.pixels[b].near_ir = get<uint16_t>(pixel + 8);
  }
  column.status = get<uint32_t>(at + kColumnBytes - 4);
  return column;
}

}  // namespace flisp::ouster

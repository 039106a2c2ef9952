// Reading the simulated OS1's clouds and packets in tests: fields by name
// (never fixed offsets) and a LEGACY packet decoder written from the packet
// description, independent of the encoder.
#pragma once

#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "flisp/msg/point_cloud.h"

namespace flisp::sim::test {

template <class T>
T field_at(const msg::PointCloud& cloud, uint32_t row, uint32_t col, const std::string& name) {
  for (const auto& field : cloud.fields()) {
    if (field.name() != name) continue;
    T value;
    std::memcpy(&value,
                cloud.data().data() + row * cloud.row_step() + col * cloud.point_step() +
                    field.offset(),
                sizeof value);
    return value;
  }
  throw std::invalid_argument("cloud has no field " + name);
}

template <class T>
T read_le(const uint8_t* at) {
  T value;
  std::memcpy(&value, at, sizeof value);
  return value;
}

struct DecodedColumn {
  uint64_t timestamp_ns;
  uint16_t measurement_id;
  uint16_t frame_id;
  uint32_t encoder;
  uint32_t status;
  uint32_t range_mm[64];
  uint16_t reflectivity[64];
  uint16_t signal[64];
  uint16_t near_ir[64];
  uint16_t unused[64];
};

inline std::vector<DecodedColumn> decode_legacy_packet(const uint8_t* packet, std::size_t size) {
  if (size != 12608) throw std::invalid_argument("LEGACY packet of " + std::to_string(size) + " bytes");
  std::vector<DecodedColumn> columns(16);
  for (int i = 0; i < 16; ++i) {
    const uint8_t* c = packet + i * 788;
    DecodedColumn& out = columns[static_cast<std::size_t>(i)];
    out.timestamp_ns = read_le<uint64_t>(c);
    out.measurement_id = read_le<uint16_t>(c + 8);
    out.frame_id = read_le<uint16_t>(c + 10);
    out.encoder = read_le<uint32_t>(c + 12);
    for (int p = 0; p < 64; ++p) {
      const uint8_t* px = c + 16 + 12 * p;
      out.range_mm[p] = read_le<uint32_t>(px) & 0xFFFFFu;
      out.reflectivity[p] = read_le<uint16_t>(px + 4);
      out.signal[p] = read_le<uint16_t>(px + 6);
      out.near_ir[p] = read_le<uint16_t>(px + 8);
      out.unused[p] = read_le<uint16_t>(px + 10);
    }
    out.status = read_le<uint32_t>(c + 784);
  }
  return columns;
}

}  // namespace flisp::sim::test

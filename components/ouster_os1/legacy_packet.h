// The LEGACY (firmware 1.x) lidar packet of an Ouster OS1-64 (formats.md
// "Ouster OS1-64"): a UDP datagram of 16 measurement columns of 788 bytes,
// 12608 bytes, no header, little-endian.
//
// Column: timestamp u64 [ns] @0, measurement_id u16 @8, frame_id u16 @10,
// encoder_count u32 @12 (90112 ticks a turn), 64 pixels of 12 bytes from @16
// (range u32 & 0xFFFFF [mm] @0, reflectivity u16 @4, signal u16 @6, near-IR
// u16 @8, 2 unused), status u32 @784: 0xFFFFFFFF on firmware 1.x, bit 0 on
// later firmware; both mean "valid" here (bit 0 set).
#pragma once

#include <cstddef>
#include <cstdint>

namespace flisp::ouster {

constexpr int kColumnsPerPacket = 16;
constexpr int kPixelsPerColumn = 64;
constexpr std::size_t kPixelBytes = 12;
constexpr std::size_t kColumnHeaderBytes = 16;
constexpr std::size_t kColumnBytes = kColumnHeaderBytes + kPixelsPerColumn * kPixelBytes + 4;
constexpr std::size_t kLidarPacketBytes = kColumnsPerPacket * kColumnBytes;  // 12608
constexpr uint32_t kEncoderTicksPerTurn = 90112;
constexpr uint32_t kRangeMask = 0xFFFFFu;
constexpr uint16_t kDefaultLidarPort = 7502;
constexpr uint16_t kDefaultImuPort = 7503;

/// One pixel as the packet carries it.
struct LidarPixel {
  uint32_t range_mm = 0;  ///< 0: no return
  uint16_t reflectivity = 0;
  uint16_t signal = 0;
  uint16_t near_ir = 0;
};

/// One measurement column of a packet, decoded.
struct LidarColumn {
  uint64_t timestamp_ns = 0;
  uint16_t measurement_id = 0;
  uint16_t frame_id = 0;
  uint32_t encoder_count = 0;
  uint32_t status = 0;
  LidarPixel pixels[kPixelsPerColumn];

  bool valid() const { return (status & 1u) != 0; }
};

/// Decodes column `index` (0..15) of a packet of kLidarPacketBytes bytes; the
/// caller has checked the size.
LidarColumn decode_column(const uint8_t* packet, int index);

}  // namespace flisp::ouster

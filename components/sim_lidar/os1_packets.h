// The LEGACY (firmware 1.x) lidar packet stream of an OS1-64, so the real
// driver can be tested against the simulator: UDP datagrams to port 7502, each
// 16 measurement columns of 788 bytes, no header (formats.md "Ouster OS1-64").
//
// Column (little-endian): timestamp u64 [ns] @0, measurement_id u16 @8,
// frame_id u16 @10, encoder_count u32 @12 (90112 a turn), 64 pixels of 12 bytes
// from @16 (range u32 & 0xFFFFF [mm] @0, reflectivity u16 @4, signal u16 @6,
// near_ir u16 @8, 2 unused), status u32 @784 (0xFFFFFFFF: valid).
#pragma once

#include <cstdint>
#include <vector>

#include "components/sim_lidar/os1_model.h"

namespace flisp::sim {

constexpr int kLegacyColumnsPerPacket = 16;
constexpr int kLegacyPixelsPerColumn = 64;
constexpr std::size_t kLegacyPixelBytes = 12;
constexpr std::size_t kLegacyColumnBytes = 16 + kLegacyPixelsPerColumn * kLegacyPixelBytes + 4;
constexpr std::size_t kLegacyPacketBytes = kLegacyColumnsPerPacket * kLegacyColumnBytes;
constexpr uint32_t kLegacyEncoderTicks = 90112;
constexpr uint32_t kLegacyStatusValid = 0xFFFFFFFFu;
constexpr uint16_t kLegacyLidarPort = 7502;

/// The scan's packets in the order the sensor sends them (measurement 0 first,
/// staggered). Timestamps are the columns' times (start_ns + offset). The scan
/// must have 64 beams and a multiple of 16 columns (std::invalid_argument).
std::vector<std::vector<uint8_t>> to_legacy_packets(const Os1Scan& scan);

}  // namespace flisp::sim

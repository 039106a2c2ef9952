// Sweeps from the LEGACY lidar packet stream, as it arrives (UDP) or was
// captured (pcap): columns are placed by measurement_id into the frame of
// their frame_id, in whatever order they come. A frame is handed on when all
// its columns have arrived, or incomplete (with its missing columns counted)
// when a packet of another frame starts the next one, or at flush().
//
// What the stream did wrong is counted, never thrown (AssemblerStats):
// datagrams of the wrong size, columns with an impossible measurement id or
// encoder count, columns the sensor marked invalid, duplicates, packets of a
// frame already handed on (late, reordered across the frame boundary), and
// packets lost (16-column slots of a handed-on frame that never arrived, and
// whole frames skipped between two frame ids).
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "components/ouster_os1/lidar_scan.h"

namespace flisp::ouster {

struct AssemblerStats {
  uint64_t packets = 0;            ///< datagrams offered
  uint64_t bad_size_packets = 0;   ///< not kLidarPacketBytes: dropped whole
  uint64_t bad_columns = 0;        ///< measurement_id >= columns or encoder_count >= 90112: dropped
  uint64_t invalid_columns = 0;    ///< status not valid: kept as columns without returns
  uint64_t duplicate_packets = 0;  ///< with a column already in the frame (the copy is dropped)
  uint64_t late_packets = 0;       ///< with a column of a frame already handed on (dropped)
  uint64_t frames = 0;             ///< handed on, complete or not
  uint64_t incomplete_frames = 0;  ///< handed on with columns missing
  uint64_t missing_columns = 0;    ///< in the incomplete frames
  uint64_t lost_packets = 0;       ///< 16-column slots with no column, and those of skipped frames
  uint64_t skipped_frames = 0;     ///< frame ids between two consecutive frames never seen
  uint64_t frame_id_jumps = 0;     ///< frame id jumped by more than kMaxFrameGap (sensor restart?)

  /// "12 packets, 0 wrong size, ..." for logs.
  std::string summary() const;
};

/// Why add_packet() refused a datagram as a whole, for logs; nullopt when taken.
using PacketRejection = std::optional<std::string>;

class FrameAssembler {
 public:
  /// Frame ids that far ahead count their frames in between as skipped; farther is a jump.
  static constexpr int kMaxFrameGap = 10;

  using FrameHandler = std::function<void(const LidarScan&)>;
  /// `columns`: 512, 1024 or 2048 (std::invalid_argument otherwise).
  FrameAssembler(int columns, FrameHandler on_frame);

  /// One datagram of the lidar port. Calls the handler for every frame it
  /// completes or closes (a column of a newer frame closes the current one).
  PacketRejection add_packet(const uint8_t* data, std::size_t size);
  /// Hands on the frame being assembled, if any (end of a capture).
  void flush();

  const AssemblerStats& stats() const { return stats_; }
  int columns() const { return columns_; }

 private:
  void close_frame();
  void start_frame(uint16_t frame_id);

  int columns_;
  FrameHandler on_frame_;
  AssemblerStats stats_;
  LidarScan scan_;
  bool open_ = false;                   // scan_ is a frame being assembled
  std::optional<uint16_t> last_frame_;  // frame id of the newest frame seen
};

}  // namespace flisp::ouster

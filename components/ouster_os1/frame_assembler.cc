#include "components/ouster_os1/frame_assembler.h"

#include <sstream>
#include <stdexcept>

namespace flisp::ouster {

namespace {

// Frame ids count up and wrap at 2^16: how far `id` is ahead of `last`.
int frames_ahead(uint16_t id, uint16_t last) { return static_cast<uint16_t>(id - last); }

// A packet of a frame at most this far behind the newest is late (reordered);
// farther behind, the sensor restarted its count: a new frame.
constexpr int kMaxLateFrames = 2;

}  // namespace

std::string AssemblerStats::summary() const {
  std::ostringstream out;
  out << packets << " packets (" << bad_size_packets << " wrong size, " << duplicate_packets
      << " duplicate, " << late_packets << " late), " << lost_packets << " lost; " << frames
      << " frames (" << incomplete_frames << " incomplete, " << missing_columns
      << " columns missing, " << skipped_frames << " skipped, " << frame_id_jumps
      << " frame id jumps); " << bad_columns << " bad columns, " << invalid_columns
      << " invalid columns";
  return out.str();
}

FrameAssembler::FrameAssembler(int columns, FrameHandler on_frame)
    : columns_(columns), on_frame_(std::move(on_frame)) {
  if (columns != 512 && columns != 1024 && columns != 2048) {
    throw std::invalid_argument("columns " + std::to_string(columns) +
                                " is not one of 512, 1024, 2048");
  }
}

void FrameAssembler::start_frame(uint16_t frame_id) {
  if (last_frame_) {
    const int ahead = frames_ahead(frame_id, *last_frame_);
    if (ahead > 1 && ahead <= kMaxFrameGap + 1) {
      stats_.skipped_frames += static_cast<uint64_t>(ahead - 1);
      stats_.lost_packets += static_cast<uint64_t>(ahead - 1) * (columns_ / kColumnsPerPacket);
    } else if (ahead > kMaxFrameGap + 1) {
      ++stats_.frame_id_jumps;
    }
  }
  scan_.reset(columns_, frame_id);
  last_frame_ = frame_id;
  open_ = true;
}

void FrameAssembler::close_frame() {
  if (!open_) return;
  open_ = false;
  ++stats_.frames;
  if (!scan_.complete()) {
    ++stats_.incomplete_frames;
    stats_.missing_columns += static_cast<uint64_t>(scan_.missing());
    for (int slot = 0; slot < columns_; slot += kColumnsPerPacket) {
      bool any = false;
      for (int m = slot; m < slot + kColumnsPerPacket; ++m) {
        any |= scan_.state[static_cast<std::size_t>(m)] != ColumnState::kMissing;
      }
      stats_.lost_packets += !any;
    }
  }
  on_frame_(scan_);
}

PacketRejection FrameAssembler::add_packet(const uint8_t* data, std::size_t size) {
  ++stats_.packets;
  if (size != kLidarPacketBytes) {
    ++stats_.bad_size_packets;
    return std::to_string(size) + "-byte datagram on the lidar port: a LEGACY lidar packet has " +
           std::to_string(kLidarPacketBytes) + " bytes (16 columns of " +
           std::to_string(kColumnBytes) + ")";
  }
  bool duplicate = false;
  bool late = false;
  for (int i = 0; i < kColumnsPerPacket; ++i) {
    const LidarColumn column = decode_column(data, i);
    if (column.measurement_id >= columns_ || column.encoder_count >= kEncoderTicksPerTurn) {
      ++stats_.bad_columns;
      continue;
    }
    if (!open_ || column.frame_id != scan_.frame_id) {
      if (last_frame_) {
        const int behind = frames_ahead(*last_frame_, column.frame_id);
        if (behind <= kMaxLateFrames && (behind > 0 || !open_)) {
          late = true;  // of a frame already handed on
          continue;
        }
      }
      close_frame();
      start_frame(column.frame_id);
    }
    const std::size_t m = column.measurement_id;
    if (scan_.state[m] != ColumnState::kMissing) {
      duplicate = true;
      continue;
    }
    scan_.state[m] = column.valid() ? ColumnState::kValid : ColumnState::kInvalid;
    scan_.timestamp_ns[m] = column.timestamp_ns;
    ++scan_.received;
    if (column.valid()) {
      std::copy(column.pixels, column.pixels + kPixelsPerColumn,
                scan_.pixels.begin() + static_cast<std::ptrdiff_t>(m * kPixelsPerColumn));
    } else {
      ++stats_.invalid_columns;
    }
    if (scan_.complete()) close_frame();
  }
  stats_.duplicate_packets += duplicate;
  stats_.late_packets += late;
  return std::nullopt;
}

void FrameAssembler::flush() { close_frame(); }

}  // namespace flisp::ouster

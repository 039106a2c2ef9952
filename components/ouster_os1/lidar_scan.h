// One sweep as assembled from LEGACY packets, still staggered: measurement m
// holds what every beam saw at encoder angle 2 pi m / columns.
#pragma once

#include <cstdint>
#include <vector>

#include "components/ouster_os1/legacy_packet.h"

namespace flisp::ouster {

enum class ColumnState : uint8_t {
  kMissing,  ///< never arrived (lost packet)
  kValid,    ///< arrived with its status valid
  kInvalid   ///< arrived with its status invalid: its pixels are no returns
};

struct LidarScan {
  int columns = 0;
  uint16_t frame_id = 0;
  std::vector<ColumnState> state;      ///< per measurement
  std::vector<uint64_t> timestamp_ns;  ///< per measurement; 0 when missing
  std::vector<LidarPixel> pixels;      ///< [measurement * 64 + beam]
  int received = 0;                    ///< columns that arrived (valid or not)

  /// An empty scan of `columns` measurements for `frame_id`.
  void reset(int columns, uint16_t frame_id);
  bool complete() const { return received == columns; }
  int missing() const { return columns - received; }
  const LidarPixel& at(int beam, int measurement) const {
    return pixels[static_cast<std::size_t>(measurement) * kPixelsPerColumn + beam];
  }
  /// Time of measurement 0 [ns]: its timestamp, or extrapolated from the
  /// columns that arrived at their mean spacing when it is missing. 0 when no
  /// column arrived.
  uint64_t start_ns() const;
  /// Per measurement, its time from start_ns() [ns]; missing columns get theirs
  /// by the same extrapolation.
  std::vector<uint32_t> column_offsets_ns() const;
};

}  // namespace flisp::ouster

#include "components/ouster_os1/lidar_scan.h"

#include <algorithm>
#include <cmath>

namespace flisp::ouster {

namespace {

// First and last measurement that arrived, and the spacing of their stamps
// [ns per column]; spacing 0 with fewer than two.
struct Spacing {
  int first = -1;
  int last = -1;
  double ns_per_column = 0.0;
};

Spacing spacing_of(const LidarScan& scan) {
  Spacing s;
  for (int m = 0; m < scan.columns; ++m) {
    if (scan.state[static_cast<std::size_t>(m)] == ColumnState::kMissing) continue;
    if (s.first < 0) s.first = m;
    s.last = m;
  }
  if (s.first >= 0 && s.last > s.first) {
    const double dt = static_cast<double>(
        static_cast<int64_t>(scan.timestamp_ns[static_cast<std::size_t>(s.last)] -
                             scan.timestamp_ns[static_cast<std::size_t>(s.first)]));
    s.ns_per_column = std::max(0.0, dt / (s.last - s.first));
  }
  return s;
}

}  // namespace

void LidarScan::reset(int columns_in, uint16_t frame_id_in) {
  columns = columns_in;
  frame_id = frame_id_in;
  state.assign(static_cast<std::size_t>(columns), ColumnState::kMissing);
  timestamp_ns.assign(static_cast<std::size_t>(columns), 0);
  pixels.assign(static_cast<std::size_t>(columns) * kPixelsPerColumn, LidarPixel{});
  received = 0;
}

// Stamps are ns since 1970 (PTP) or since power-on: near 2^61, beyond a
// double's 53 bits, so only differences go through floating point.
uint64_t LidarScan::start_ns() const {
  if (columns > 0 && state[0] != ColumnState::kMissing) return timestamp_ns[0];
  const Spacing s = spacing_of(*this);
  if (s.first < 0) return 0;
  const uint64_t first = timestamp_ns[static_cast<std::size_t>(s.first)];
  const auto back = static_cast<uint64_t>(std::llround(s.ns_per_column * s.first));
  return first > back ? first - back : 0;
}

std::vector<uint32_t> LidarScan::column_offsets_ns() const {
  const uint64_t start = start_ns();
  const Spacing s = spacing_of(*this);
  std::vector<uint32_t> offsets(static_cast<std::size_t>(columns), 0);
  for (int m = 0; m < columns; ++m) {
    const std::size_t i = static_cast<std::size_t>(m);
    int64_t offset = 0;
    if (state[i] != ColumnState::kMissing) {
      offset = static_cast<int64_t>(timestamp_ns[i] - start);
    } else if (s.first >= 0) {
      offset = static_cast<int64_t>(timestamp_ns[static_cast<std::size_t>(s.first)] - start) +
               std::llround(s.ns_per_column * (m - s.first));
    }
    // A sweep lasts at most 100 ms; clamp what corrupt stamps would make of it.
    offsets[i] = static_cast<uint32_t>(std::clamp<int64_t>(offset, 0, 4'000'000'000));
  }
  return offsets;
}

}  // namespace flisp::ouster

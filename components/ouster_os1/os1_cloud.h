// The organized cloud of a sweep: 64 rows (beam 0 the highest) x columns,
// destaggered (every column one azimuth), XYZ by Ouster's model with the
// unit's beam intrinsics (beam_intrinsics.h), in the LiDAR frame.
//
// Points in the ouster_ros layout (components/point_cloud_utils/ouster_point_layout.h),
// as the simulator's, so the planner takes either; NaN for no return (range 0,
// invalid or missing column); is_dense false when any point is NaN.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "components/ouster_os1/beam_intrinsics.h"
#include "components/ouster_os1/lidar_scan.h"
#include "flisp/msg/point_cloud.h"

namespace flisp::ouster {

/// Precomputed per-pixel geometry for one mode: for destaggered column c of
/// beam b, which measurement it is, its unit direction and the beam origin.
class CloudProjector {
 public:
  /// Throws std::invalid_argument when intrinsics.problem() is not "" or
  /// columns is not 512, 1024 or 2048.
  CloudProjector(const BeamIntrinsics& intrinsics, int columns);

  /// The sweep as an organized cloud stamped at scan.start_ns() (header.seq
  /// left to the publisher). scan.columns must equal columns().
  msg::PointCloud project(const LidarScan& scan, const std::string& frame_id) const;

  int columns() const { return columns_; }

 private:
  struct Pixel {
    int measurement;      // staggered column this destaggered pixel comes from
    double direction[3];  // unit vector of the beam
    double origin[3];     // beam origin - direction * n [m], so xyz = origin + r * direction
  };
  int columns_;
  std::vector<Pixel> pixels_;  // [beam * columns + column]
};

}  // namespace flisp::ouster

// The organized cloud the Ouster ROS driver publishes for a scan: beams x
// columns, destaggered (every column one azimuth), invalid returns NaN.
//
// Point layout (48 bytes, the ouster_ros PointOS layout; readers go by field name):
//   x, y, z     float32 @0, @4, @8   [m], LiDAR frame at the column's time
//   intensity   float32 @16          signal photons
//   t           uint32  @20          [ns] from the scan's start (header.stamp)
//   reflectivity uint16 @24          0-100
//   ring        uint16  @26          beam, 0 the highest
//   ambient     uint16  @28          near-IR photons
//   range       uint32  @32          [mm], 0: no return
#pragma once

#include <string>
#include <vector>

#include "components/sim_lidar/os1_model.h"
#include "flisp/msg/point_cloud.h"

namespace flisp::sim {

constexpr uint32_t kOs1PointStep = 48;

/// Row b, column c of the cloud is measurement (c + shifts[b]) mod columns of beam b
/// (shifts from BeamIntrinsics::destagger_shifts). header.stamp = scan.start_ns, no seq.
msg::PointCloud to_point_cloud(const Os1Scan& scan, const std::vector<int>& shifts,
                               const std::string& frame_id);

}  // namespace flisp::sim

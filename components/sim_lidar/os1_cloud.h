// The organized cloud the Ouster ROS driver publishes for a scan: beams x
// columns, destaggered (every column one azimuth), invalid returns NaN, in the
// ouster_ros point layout (components/point_cloud_utils/ouster_point_layout.h).
#pragma once

#include <string>
#include <vector>

#include "components/sim_lidar/os1_model.h"
#include "flisp/msg/point_cloud.h"

namespace flisp::sim {

/// Row b, column c of the cloud is measurement (c + shifts[b]) mod columns of beam b
/// (shifts from BeamIntrinsics::destagger_shifts). header.stamp = scan.start_ns, no seq.
msg::PointCloud to_point_cloud(const Os1Scan& scan, const std::vector<int>& shifts,
                               const std::string& frame_id);

}  // namespace flisp::sim

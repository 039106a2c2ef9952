#include "components/sim_lidar/os1_cloud.h"

#include "components/point_cloud_utils/ouster_point_layout.h"
#include "core/clock.h"
#include "flisp/msg/header.h"

namespace flisp::sim {

msg::PointCloud to_point_cloud(const Os1Scan& scan, const std::vector<int>& shifts,
                               const std::string& frame_id) {
  msg::PointCloud cloud = cloud::make_ouster_cloud(static_cast<uint32_t>(scan.beams),
                                                   static_cast<uint32_t>(scan.columns));
  cloud.header().stamp(core::to_msg_time(scan.start_ns));
  cloud.header().frame_id(frame_id);
  bool dense = true;
  for (int b = 0; b < scan.beams; ++b) {
    for (int c = 0; c < scan.columns; ++c) {
      const int m = (c + shifts[static_cast<std::size_t>(b)]) % scan.columns;
      const Os1Return& pixel = scan.at(b, m);
      dense &= pixel.valid();
      cloud::OusterPoint point;
      point.x = pixel.point.x();
      point.y = pixel.point.y();
      point.z = pixel.point.z();
      point.intensity = static_cast<float>(pixel.signal);
      point.t_ns = scan.column_offset_ns[static_cast<std::size_t>(m)];
      point.reflectivity = pixel.reflectivity;
      point.ring = static_cast<uint16_t>(b);
      point.ambient = pixel.near_ir;
      point.range_mm = pixel.range_mm;
      cloud::set_ouster_point(cloud, static_cast<std::size_t>(b) * scan.columns + c, point);
    }
  }
  cloud.is_dense(dense);
  return cloud;
}

}  // namespace flisp::sim

// The point layout of Ouster's ROS driver (ouster_ros PointOS, 48 bytes a point),
// which the simulated OS1-64 (components/sim_lidar) and the OS1 driver
// (components/ouster_os1) both publish, so a consumer takes either. Readers go by
// field name (point_cloud_fields.h), never by these offsets:
//   x, y, z      float32 @0, @4, @8  [m], LiDAR frame; NaN for no return
//   intensity    float32 @16         signal photons
//   t            uint32  @20         [ns] from header.stamp (the time of measurement 0)
//   reflectivity uint16  @24
//   ring         uint16  @26         beam, 0 the highest
//   ambient      uint16  @28         near-IR photons
//   range        uint32  @32         [mm], 0: no return
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>

#include "flisp/msg/point_cloud.h"

namespace flisp::cloud {

constexpr uint32_t kOusterPointStep = 48;

struct OusterPoint {
  float x = 0.0f, y = 0.0f, z = 0.0f;
  float intensity = 0.0f;
  uint32_t t_ns = 0;
  uint16_t reflectivity = 0;
  uint16_t ring = 0;
  uint16_t ambient = 0;
  uint32_t range_mm = 0;
};

/// An organized cloud of `beams` rows x `columns` in this layout, little-endian,
/// every point zero; the header and is_dense are the caller's.
msg::PointCloud make_ouster_cloud(uint32_t beams, uint32_t columns);

/// Writes point `index` (row-major) of a cloud made by make_ouster_cloud.
inline void set_ouster_point(msg::PointCloud& cloud, std::size_t index, const OusterPoint& p) {
  uint8_t* point = cloud.data().data() + index * kOusterPointStep;
  std::memcpy(point + 0, &p.x, 4);
  std::memcpy(point + 4, &p.y, 4);
  std::memcpy(point + 8, &p.z, 4);
  std::memcpy(point + 16, &p.intensity, 4);
  std::memcpy(point + 20, &p.t_ns, 4);
  std::memcpy(point + 24, &p.reflectivity, 2);
  std::memcpy(point + 26, &p.ring, 2);
  std::memcpy(point + 28, &p.ambient, 2);
  std::memcpy(point + 32, &p.range_mm, 4);
}

}  // namespace flisp::cloud

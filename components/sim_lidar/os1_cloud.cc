#include "components/sim_lidar/os1_cloud.h"

#include <cstring>

#include "core/clock.h"
#include "flisp/msg/header.h"

namespace flisp::sim {

namespace {

msg::PointField field(const char* name, uint32_t offset, msg::PointFieldType type) {
  msg::PointField f;
  f.name(name);
  f.offset(offset);
  f.datatype(type);
  f.count(1);
  return f;
}

template <class T>
void put(uint8_t* point, uint32_t offset, T value) {
  std::memcpy(point + offset, &value, sizeof value);
}

}  // namespace

msg::PointCloud to_point_cloud(const Os1Scan& scan, const std::vector<int>& shifts,
                               const std::string& frame_id) {
  msg::PointCloud cloud;
  cloud.header().stamp(core::to_msg_time(scan.start_ns));
  cloud.header().frame_id(frame_id);
  cloud.fields({field("x", 0, msg::POINT_FIELD_FLOAT32), field("y", 4, msg::POINT_FIELD_FLOAT32),
                field("z", 8, msg::POINT_FIELD_FLOAT32),
                field("intensity", 16, msg::POINT_FIELD_FLOAT32),
                field("t", 20, msg::POINT_FIELD_UINT32),
                field("reflectivity", 24, msg::POINT_FIELD_UINT16),
                field("ring", 26, msg::POINT_FIELD_UINT16),
                field("ambient", 28, msg::POINT_FIELD_UINT16),
                field("range", 32, msg::POINT_FIELD_UINT32)});
  cloud.height(static_cast<uint32_t>(scan.beams));
  cloud.width(static_cast<uint32_t>(scan.columns));
  cloud.is_bigendian(false);
  cloud.point_step(kOs1PointStep);
  cloud.row_step(kOs1PointStep * static_cast<uint32_t>(scan.columns));
  std::vector<uint8_t>& data = cloud.data();
  data.assign(static_cast<std::size_t>(cloud.row_step()) * cloud.height(), 0);

  bool dense = true;
  for (int b = 0; b < scan.beams; ++b) {
    for (int c = 0; c < scan.columns; ++c) {
      const int m = (c + shifts[static_cast<std::size_t>(b)]) % scan.columns;
      const Os1Return& pixel = scan.at(b, m);
      uint8_t* point = data.data() + (static_cast<std::size_t>(b) * scan.columns + c) * kOs1PointStep;
      dense &= pixel.valid();
      put(point, 0, pixel.point.x());
      put(point, 4, pixel.point.y());
      put(point, 8, pixel.point.z());
      put(point, 16, static_cast<float>(pixel.signal));
      put(point, 20, scan.column_offset_ns[static_cast<std::size_t>(m)]);
      put(point, 24, pixel.reflectivity);
      put(point, 26, static_cast<uint16_t>(b));
      put(point, 28, pixel.near_ir);
      put(point, 32, pixel.range_mm);
    }
  }
  cloud.is_dense(dense);
  return cloud;
}

}  // namespace flisp::sim

#include "components/point_cloud_utils/ouster_point_layout.h"

namespace flisp::cloud {

namespace {

msg::PointField field(const char* name, uint32_t offset, msg::PointFieldType type) {
  msg::PointField f;
  f.name(name);
  f.offset(offset);
  f.datatype(type);
  f.count(1);
  return f;
}

}  // namespace

msg::PointCloud make_ouster_cloud(uint32_t beams, uint32_t columns) {
  msg::PointCloud cloud;
  cloud.fields({field("x", 0, msg::POINT_FIELD_FLOAT32), field("y", 4, msg::POINT_FIELD_FLOAT32),
                field("z", 8, msg::POINT_FIELD_FLOAT32),
                field("intensity", 16, msg::POINT_FIELD_FLOAT32),
                field("t", 20, msg::POINT_FIELD_UINT32),
                field("reflectivity", 24, msg::POINT_FIELD_UINT16),
                field("ring", 26, msg::POINT_FIELD_UINT16),
                field("ambient", 28, msg::POINT_FIELD_UINT16),
                field("range", 32, msg::POINT_FIELD_UINT32)});
  cloud.height(beams);
  cloud.width(columns);
  cloud.is_bigendian(false);
  cloud.point_step(kOusterPointStep);
  cloud.row_step(kOusterPointStep * columns);
  cloud.data().assign(static_cast<std::size_t>(cloud.row_step()) * beams, 0);
  return cloud;
}

}  // namespace flisp::cloud

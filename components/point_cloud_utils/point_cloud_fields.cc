#include "components/point_cloud_utils/point_cloud_fields.h"

#include <cmath>
#include <cstring>
#include <stdexcept>

namespace flisp::cloud {

namespace {
const msg::PointField* find_field(const msg::PointCloud& cloud, const std::string& name) {
  for (const auto& field : cloud.fields()) {
    if (field.name() == name) return &field;
  }
  return nullptr;
}
}  // namespace

XyzLayout XyzLayout::of(const msg::PointCloud& cloud) {
  XyzLayout layout;
  layout.point_step = cloud.point_step();
  const char* names[3] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i) {
    const msg::PointField* field = find_field(cloud, names[i]);
    if (field == nullptr) {
      throw std::invalid_argument(std::string("point cloud has no '") + names[i] + "' field");
    }
    const bool is_double = field->datatype() == msg::POINT_FIELD_FLOAT64;
    if (!is_double && field->datatype() != msg::POINT_FIELD_FLOAT32) {
      throw std::invalid_argument(std::string("point cloud field '") + names[i] +
                                  "' is neither float32 nor float64");
    }
    if (i > 0 && is_double != layout.is_double) {
      throw std::invalid_argument("point cloud fields x, y, z have different types");
    }
    layout.is_double = is_double;
    const uint32_t size = is_double ? 8 : 4;
    if (field->offset() + size > cloud.point_step()) {
      throw std::invalid_argument(std::string("point cloud field '") + names[i] + "' at offset " +
                                  std::to_string(field->offset()) + " lies outside the " +
                                  std::to_string(cloud.point_step()) + "-byte point");
    }
    layout.offsets[static_cast<std::size_t>(i)] = field->offset();
  }
  return layout;
}

std::string check_geometry(const msg::PointCloud& cloud) {
  const uint64_t min_row = static_cast<uint64_t>(cloud.point_step()) * cloud.width();
  if (cloud.row_step() < min_row) {
    return "row_step " + std::to_string(cloud.row_step()) + " < point_step * width = " +
           std::to_string(min_row);
  }
  const uint64_t expected = static_cast<uint64_t>(cloud.row_step()) * cloud.height();
  if (cloud.data().size() != expected) {
    return "data has " + std::to_string(cloud.data().size()) + " bytes, row_step * height = " +
           std::to_string(expected);
  }
  return "";
}

double read_coordinate(const uint8_t* point, uint32_t offset, bool is_double) {
  if (is_double) {
    double value;
    std::memcpy(&value, point + offset, sizeof value);
    return value;
  }
  float value;
  std::memcpy(&value, point + offset, sizeof value);
  return value;
}

std::size_t count_finite_points(const msg::PointCloud& cloud) {
  std::size_t count = 0;
  for_each_xyz(cloud, [&count](double x, double y, double z) {
    if (std::isfinite(x) && std::isfinite(y) && std::isfinite(z)) ++count;
  });
  return count;
}

msg::PointCloud make_xyzi_cloud(uint32_t height, uint32_t width) {
  msg::PointCloud cloud;
  std::vector<msg::PointField> fields;
  const char* names[4] = {"x", "y", "z", "intensity"};
  for (uint32_t i = 0; i < 4; ++i) {
    msg::PointField field;
    field.name(names[i]);
    field.offset(4 * i);
    field.datatype(msg::POINT_FIELD_FLOAT32);
    field.count(1);
    fields.push_back(field);
  }
  cloud.fields(fields);
  cloud.height(height);
  cloud.width(width);
  cloud.is_bigendian(false);
  cloud.point_step(16);
  cloud.row_step(16 * width);
  cloud.data().resize(static_cast<std::size_t>(16) * width * height);
  cloud.is_dense(true);
  return cloud;
}

void set_xyzi(msg::PointCloud& cloud, uint32_t row, uint32_t col, float x, float y, float z,
              float intensity) {
  uint8_t* point = cloud.data().data() + static_cast<std::size_t>(row) * cloud.row_step() +
                   static_cast<std::size_t>(col) * 16;
  const float values[4] = {x, y, z, intensity};
  std::memcpy(point, values, sizeof values);
}

}  // namespace flisp::cloud

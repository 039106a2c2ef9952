// Reading and building flisp::msg::PointCloud by field name, whatever the
// driver's point layout (field order, padding, float32 or float64).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "flisp/msg/point_cloud.h"

namespace flisp::cloud {

/// Where x, y, z live in each point. Throws std::invalid_argument naming the
/// problem when a field is missing, not float32/float64, or outside the point.
struct XyzLayout {
  std::array<uint32_t, 3> offsets{};
  bool is_double = false;
  uint32_t point_step = 0;
  static XyzLayout of(const msg::PointCloud& cloud);
};

/// Checks the cloud's sizes: data = row_step * height, row_step >= point_step
/// * width. Returns "" when consistent, else what is wrong.
std::string check_geometry(const msg::PointCloud& cloud);

/// Number of points whose x, y and z are all finite.
std::size_t count_finite_points(const msg::PointCloud& cloud);

/// Calls f(x, y, z) for each point in row-major order (NaN points included).
template <class F>
void for_each_xyz(const msg::PointCloud& cloud, F&& f);

/// An organized or unorganized cloud of float32 x, y, z, intensity (16 bytes a point).
msg::PointCloud make_xyzi_cloud(uint32_t height, uint32_t width);
/// Sets point (row, col) of a cloud made by make_xyzi_cloud.
void set_xyzi(msg::PointCloud& cloud, uint32_t row, uint32_t col, float x, float y, float z,
              float intensity);

// --- implementation ---
double read_coordinate(const uint8_t* point, uint32_t offset, bool is_double);

template <class F>
void for_each_xyz(const msg::PointCloud& cloud, F&& f) {
  const XyzLayout layout = XyzLayout::of(cloud);
  const auto& data = cloud.data();
  for (uint32_t row = 0; row < cloud.height(); ++row) {
    const std::size_t row_start = static_cast<std::size_t>(row) * cloud.row_step();
    for (uint32_t col = 0; col < cloud.width(); ++col) {
      const std::size_t start = row_start + static_cast<std::size_t>(col) * layout.point_step;
      if (start + layout.point_step > data.size()) return;  // truncated: check_geometry says so
      const uint8_t* point = data.data() + start;
      f(read_coordinate(point, layout.offsets[0], layout.is_double),
        read_coordinate(point, layout.offsets[1], layout.is_double),
        read_coordinate(point, layout.offsets[2], layout.is_double));
    }
  }
}

}  // namespace flisp::cloud

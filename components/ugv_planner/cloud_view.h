// A read-only, non-owning view of the x, y, z coordinates of a point cloud, so
// the planner reads a driver's or a message's buffer in place.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>

#include <Eigen/Core>

namespace flisp::ugv {

/// Where a cloud's float32 x, y, z coordinates (metres) live in memory.
///
/// Point (row, col) has its x at `x + row * row_step_bytes + col * point_step_bytes`
/// (likewise y and z). Two layouts are covered:
///  - interleaved points, as in flisp::msg::PointCloud or pcl::PointXYZ: one
///    buffer, x/y/z at fixed byte offsets inside each point;
///  - planar arrays: three float arrays of rows * cols values, row-major.
///
/// `organized` means rows are LiDAR beams and columns azimuth steps, so grid
/// neighbours are spatial neighbours (an Ouster scan: 64 x 1024, NaN where there
/// is no return). An unorganized cloud has rows = 1.
///
/// The view does not own the memory, which must outlive it. Coordinates are read
/// with memcpy, so the buffer needs no particular alignment. Only float32
/// coordinates in the machine's byte order are supported; a float64 or big-endian
/// cloud must be converted first.
///
/// Example, from a flisp::msg::PointCloud (components/point_cloud_utils):
/// @code
///   const auto layout = flisp::cloud::XyzLayout::of(msg);  // throws if x/y/z are missing
///   if (layout.is_double || msg.is_bigendian()) { /* convert first */ }
///   const auto view = CloudView::interleaved(msg.data().data(), layout.point_step,
///       msg.row_step(), layout.offsets[0], layout.offsets[1], layout.offsets[2],
///       msg.height(), msg.width(), msg.height() > 1);
/// @endcode
struct CloudView {
  const std::uint8_t* x = nullptr;
  const std::uint8_t* y = nullptr;
  const std::uint8_t* z = nullptr;
  std::size_t point_step_bytes = 0;
  std::size_t row_step_bytes = 0;
  std::size_t rows = 0;
  std::size_t cols = 0;
  bool organized = false;

  /// Interleaved points: x, y, z are float32 at the given byte offsets in each point.
  static CloudView interleaved(const void* data, std::size_t point_step_bytes,
                               std::size_t row_step_bytes, std::size_t x_offset_bytes,
                               std::size_t y_offset_bytes, std::size_t z_offset_bytes,
                               std::size_t rows, std::size_t cols, bool organized);
  /// Three row-major float arrays of rows * cols values each.
  static CloudView planar(const float* x, const float* y, const float* z, std::size_t rows,
                          std::size_t cols, bool organized);

  std::size_t size() const { return rows * cols; }
  bool empty() const { return size() == 0; }
  /// True when grid neighbours can be used: organized with at least 2 rows and columns.
  bool is_grid() const { return organized && rows > 1 && cols > 1; }

  /// "" when the layout is usable, else what is wrong (null pointer, step too small).
  std::string check() const;

  /// Point (row, col); may be NaN or infinite. Precondition: row < rows, col < cols.
  Eigen::Vector3f at(std::size_t row, std::size_t col) const {
    return at_offset(row * row_step_bytes + col * point_step_bytes);
  }
  /// Point i in row-major order (i = row * cols + col).
  Eigen::Vector3f at(std::size_t i) const { return at(i / cols, i % cols); }

  /// Calls f(point, index) for every point in row-major order, index = row * cols +
  /// col; the fast way to stream a whole cloud. A point with a NaN or infinite
  /// coordinate has a NaN or infinite squaredNorm(), so one range test rejects it.
  template <class F>
  void for_each(F&& f) const {
    std::size_t index = 0;
    for (std::size_t r = 0; r < rows; ++r) {
      const std::size_t row_offset = r * row_step_bytes;
      const std::uint8_t* px = x + row_offset;
      const std::uint8_t* py = y + row_offset;
      const std::uint8_t* pz = z + row_offset;
      for (std::size_t c = 0; c < cols; ++c, ++index) {
        float v[3];
        std::memcpy(&v[0], px, sizeof(float));
        std::memcpy(&v[1], py, sizeof(float));
        std::memcpy(&v[2], pz, sizeof(float));
        px += point_step_bytes;
        py += point_step_bytes;
        pz += point_step_bytes;
        f(Eigen::Vector3f(v[0], v[1], v[2]), index);
      }
    }
  }

 private:
  Eigen::Vector3f at_offset(std::size_t offset) const {
    float v[3];
    std::memcpy(&v[0], x + offset, sizeof(float));
    std::memcpy(&v[1], y + offset, sizeof(float));
    std::memcpy(&v[2], z + offset, sizeof(float));
    return {v[0], v[1], v[2]};
  }
};

}  // namespace flisp::ugv

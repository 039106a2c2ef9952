#include "components/ugv_planner/component/cloud_adapter.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <stdexcept>

#include "components/point_cloud_utils/point_cloud_fields.h"

namespace flisp::ugv {

namespace {

template <class T>
float read_as_float(const std::uint8_t* bytes, bool swap) {
  std::uint8_t raw[sizeof(T)];
  std::memcpy(raw, bytes, sizeof(T));
  if (swap) std::reverse(raw, raw + sizeof(T));
  T value;
  std::memcpy(&value, raw, sizeof(T));
  return static_cast<float>(value);  // float64 beyond float range becomes +-inf
}

// Planar float32 copies of x, y, z (x at [0, n), y at [n, 2n), z at [2n, 3n)).
template <class T>
void convert(const msg::PointCloud& cloud, const cloud::XyzLayout& layout, bool swap,
             float* out) {
  const std::size_t n = static_cast<std::size_t>(cloud.height()) * cloud.width();
  const std::uint8_t* data = cloud.data().data();
  std::size_t i = 0;
  for (uint32_t row = 0; row < cloud.height(); ++row) {
    const std::uint8_t* point = data + static_cast<std::size_t>(row) * cloud.row_step();
    for (uint32_t col = 0; col < cloud.width(); ++col, ++i, point += cloud.point_step()) {
      out[i] = read_as_float<T>(point + layout.offsets[0], swap);
      out[n + i] = read_as_float<T>(point + layout.offsets[1], swap);
      out[2 * n + i] = read_as_float<T>(point + layout.offsets[2], swap);
    }
  }
}

}  // namespace

bool host_is_big_endian() {
  const std::uint16_t probe = 1;
  std::uint8_t first = 0;
  std::memcpy(&first, &probe, 1);
  return first == 0;
}

std::string CloudAdapter::view_of(const msg::PointCloud& cloud, CloudView& view) {
  view = CloudView{};
  const std::string geometry = cloud::check_geometry(cloud);
  if (!geometry.empty()) return geometry;
  cloud::XyzLayout layout;
  try {
    layout = cloud::XyzLayout::of(cloud);
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  const std::size_t rows = cloud.height();
  const std::size_t cols = cloud.width();
  const bool organized = cloud.height() > 1;
  const bool swap = cloud.is_bigendian() != host_is_big_endian();
  if (!layout.is_double && !swap) {
    last_converted_ = false;
    view = CloudView::interleaved(cloud.data().data(), layout.point_step, cloud.row_step(),
                                  layout.offsets[0], layout.offsets[1], layout.offsets[2], rows,
                                  cols, organized);
    return "";
  }
  last_converted_ = true;
  const std::size_t n = rows * cols;
  if (scratch_.size() < 3 * n) scratch_.resize(3 * n);  // never shrinks: no reallocation
  if (layout.is_double) {
    convert<double>(cloud, layout, swap, scratch_.data());
  } else {
    convert<float>(cloud, layout, swap, scratch_.data());
  }
  view = CloudView::planar(scratch_.data(), scratch_.data() + n, scratch_.data() + 2 * n, rows,
                           cols, organized);
  return "";
}

}  // namespace flisp::ugv

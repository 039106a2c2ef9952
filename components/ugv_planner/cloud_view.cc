#include "components/ugv_planner/cloud_view.h"

namespace flisp::ugv {

CloudView CloudView::interleaved(const void* data, std::size_t point_step_bytes,
                                 std::size_t row_step_bytes, std::size_t x_offset_bytes,
                                 std::size_t y_offset_bytes, std::size_t z_offset_bytes,
                                 std::size_t rows, std::size_t cols, bool organized) {
  const auto* base = static_cast<const std::uint8_t*>(data);
  CloudView view;
  if (base != nullptr) {
    view.x = base + x_offset_bytes;
    view.y = base + y_offset_bytes;
    view.z = base + z_offset_bytes;
  }
  view.point_step_bytes = point_step_bytes;
  view.row_step_bytes = row_step_bytes;
  view.rows = rows;
  view.cols = cols;
  view.organized = organized;
  return view;
}

CloudView CloudView::planar(const float* x, const float* y, const float* z, std::size_t rows,
                            std::size_t cols, bool organized) {
  CloudView view;
  view.x = reinterpret_cast<const std::uint8_t*>(x);
  view.y = reinterpret_cast<const std::uint8_t*>(y);
  view.z = reinterpret_cast<const std::uint8_t*>(z);
  view.point_step_bytes = sizeof(float);
  view.row_step_bytes = sizeof(float) * cols;
  view.rows = rows;
  view.cols = cols;
  view.organized = organized;
  return view;
}

std::string CloudView::check() const {
  if (empty()) return "";
  if (x == nullptr || y == nullptr || z == nullptr) {
    return "cloud view of " + std::to_string(rows) + " x " + std::to_string(cols) +
           " points has a null x, y or z pointer";
  }
  if (cols > 1 && point_step_bytes < sizeof(float)) {
    return "cloud view point_step_bytes = " + std::to_string(point_step_bytes) +
           " is smaller than one float32";
  }
  if (rows > 1 && row_step_bytes < cols * point_step_bytes) {
    return "cloud view row_step_bytes = " + std::to_string(row_step_bytes) + " < cols (" +
           std::to_string(cols) + ") * point_step_bytes (" + std::to_string(point_step_bytes) + ")";
  }
  return "";
}

}  // namespace flisp::ugv

// CloudView: one view type over interleaved and planar buffers, built from a
// flisp::msg::PointCloud without copying.
#include "components/ugv_planner/cloud_view.h"

#include <cmath>
#include <vector>

#include <catch2/catch.hpp>

#include "components/point_cloud_utils/point_cloud_fields.h"

namespace flisp::ugv {
namespace {

TEST_CASE("interleaved and planar views read the same points", "[cloud_view]") {
  const std::size_t rows = 3, cols = 4;
  std::vector<float> xs, ys, zs, interleaved;
  for (std::size_t i = 0; i < rows * cols; ++i) {
    const float v = static_cast<float>(i);
    xs.push_back(v);
    ys.push_back(10 + v);
    zs.push_back(20 + v);
    interleaved.insert(interleaved.end(), {v, 10 + v, 20 + v, -1.0f, -2.0f});  // 20-byte points
  }
  const CloudView planar = CloudView::planar(xs.data(), ys.data(), zs.data(), rows, cols, true);
  const CloudView strided =
      CloudView::interleaved(interleaved.data(), 20, 20 * cols, 0, 4, 8, rows, cols, true);
  REQUIRE(planar.check().empty());
  REQUIRE(strided.check().empty());
  CHECK(planar.size() == 12);
  CHECK(planar.is_grid());
  for (std::size_t r = 0; r < rows; ++r) {
    for (std::size_t c = 0; c < cols; ++c) {
      CHECK(planar.at(r, c) == strided.at(r, c));
      CHECK(planar.at(r, c).x() == static_cast<float>(r * cols + c));
    }
  }
  std::vector<std::size_t> order;
  strided.for_each([&](const Eigen::Vector3f& p, std::size_t index) {
    CHECK(p == planar.at(index));
    order.push_back(index);
  });
  REQUIRE(order.size() == 12);
  for (std::size_t i = 0; i < order.size(); ++i) CHECK(order[i] == i);
}

TEST_CASE("a view of a flisp::msg::PointCloud reads its buffer in place", "[cloud_view]") {
  msg::PointCloud cloud = cloud::make_xyzi_cloud(2, 3);
  for (uint32_t r = 0; r < 2; ++r) {
    for (uint32_t c = 0; c < 3; ++c) cloud::set_xyzi(cloud, r, c, 1.0f * c, 2.0f * r, 3.0f, 99.0f);
  }
  const cloud::XyzLayout layout = cloud::XyzLayout::of(cloud);
  const CloudView view = CloudView::interleaved(
      cloud.data().data(), layout.point_step, cloud.row_step(), layout.offsets[0],
      layout.offsets[1], layout.offsets[2], cloud.height(), cloud.width(), cloud.height() > 1);
  REQUIRE(view.check().empty());
  CHECK(view.x == cloud.data().data());  // no copy
  CHECK(view.at(1, 2) == Eigen::Vector3f(2.0f, 2.0f, 3.0f));
  // A change to the message shows through the view.
  cloud::set_xyzi(cloud, 1, 2, -5.0f, 0.0f, 0.0f, 0.0f);
  CHECK(view.at(1, 2).x() == -5.0f);
}

TEST_CASE("check() names a broken layout", "[cloud_view]") {
  CloudView view;
  CHECK(view.check().empty());  // empty is consistent (the planner reports it as empty)
  view.rows = 2;
  view.cols = 3;
  CHECK_THAT(view.check(), Catch::Contains("null"));
  std::vector<float> data(6 * 3);
  view = CloudView::interleaved(data.data(), 2, 12, 0, 4, 8, 2, 3, true);
  CHECK_THAT(view.check(), Catch::Contains("point_step_bytes = 2"));
  view = CloudView::interleaved(data.data(), 12, 12, 0, 4, 8, 2, 3, true);
  CHECK_THAT(view.check(), Catch::Contains("row_step_bytes = 12"));
  // One row is never a grid, whatever the flag says.
  view = CloudView::interleaved(data.data(), 12, 72, 0, 4, 8, 1, 6, true);
  CHECK_FALSE(view.is_grid());
}

}  // namespace
}  // namespace flisp::ugv

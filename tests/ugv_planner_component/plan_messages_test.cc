// The component's helpers without the framework: the cloud adapter (in place
// or converted into a reused buffer) and the path's level headings.
#include "components/ugv_planner/component/cloud_adapter.h"
#include "components/ugv_planner/component/plan_messages.h"

#include <catch2/catch.hpp>

#include <cmath>

#include "tests/ugv_planner_component/planner_harness.h"

namespace flisp::ugv::test {
namespace {

TunnelScan small_scan() {
  TunnelScanSpec spec;
  spec.rows = 8;
  spec.cols = 64;
  return make_tunnel_scan(spec);
}

void check_same_points(const CloudView& view, const TunnelScan& scan) {
  REQUIRE(view.rows == scan.rows);
  REQUIRE(view.cols == scan.cols);
  for (std::size_t i = 0; i < view.size(); ++i) {
    const Eigen::Vector3f p = view.at(i);
    for (int k = 0; k < 3; ++k) {
      const float expected = scan.xyzi[4 * i + static_cast<std::size_t>(k)];
      if (std::isnan(expected)) {
        CHECK(std::isnan(p[k]));
      } else {
        CHECK(p[k] == expected);
      }
    }
  }
}

TEST_CASE("a native float32 cloud is read in place", "[planner_component]") {
  const TunnelScan scan = small_scan();
  const msg::PointCloud cloud = to_cloud(scan, 1.0);
  CloudAdapter adapter;
  CloudView view;
  REQUIRE(adapter.view_of(cloud, view).empty());
  CHECK_FALSE(adapter.last_converted());
  CHECK(view.x == cloud.data().data());  // no copy
  CHECK(view.organized);
  CHECK(adapter.scratch_capacity() == 0);
  check_same_points(view, scan);
}

TEST_CASE("float64 and big-endian clouds are converted into one reused buffer",
          "[planner_component]") {
  const TunnelScan scan = small_scan();
  CloudAdapter adapter;
  CloudView view;
  REQUIRE(adapter.view_of(to_cloud_as(scan, 1.0, true, false), view).empty());
  CHECK(adapter.last_converted());
  const std::size_t capacity = adapter.scratch_capacity();
  const std::uint8_t* buffer = view.x;
  CHECK(capacity >= 3 * scan.rows * scan.cols);
  check_same_points(view, scan);
  for (const bool float64 : {true, false}) {
    for (const bool big_endian : {false, true}) {
      if (float64 || big_endian != host_is_big_endian()) {  // every layout not read in place
        INFO("float64 " << float64 << ", big-endian " << big_endian);
        const msg::PointCloud cloud = to_cloud_as(scan, 1.0, float64, big_endian);
        REQUIRE(adapter.view_of(cloud, view).empty());
        check_same_points(view, scan);
        CHECK(view.x == buffer);  // the same buffer, not reallocated
        CHECK(adapter.scratch_capacity() == capacity);
      }
    }
  }
}

TEST_CASE("an unorganized cloud (height 1) gives an unorganized view", "[planner_component]") {
  const TunnelScan scan = unorganized(small_scan(), 3);
  CloudAdapter adapter;
  CloudView view;
  REQUIRE(adapter.view_of(to_cloud(scan, 1.0), view).empty());
  CHECK_FALSE(view.organized);
  REQUIRE(adapter.view_of(to_cloud_as(scan, 1.0, true, true), view).empty());
  CHECK_FALSE(view.organized);
  check_same_points(view, scan);
}

TEST_CASE("clouds that cannot be read are refused with the reason", "[planner_component]") {
  const TunnelScan scan = small_scan();
  CloudAdapter adapter;
  CloudView view;
  msg::PointCloud short_data = to_cloud(scan, 1.0);
  short_data.data().resize(short_data.data().size() - 1);
  CHECK_THAT(adapter.view_of(short_data, view), Catch::Contains("row_step * height"));
  CHECK(view.empty());
  msg::PointCloud no_y = to_cloud(scan, 1.0);
  auto fields = no_y.fields();
  fields[1].datatype(msg::POINT_FIELD_UINT16);
  no_y.fields(fields);
  CHECK_THAT(adapter.view_of(no_y, view), Catch::Contains("'y' is neither float32 nor float64"));
}

double yaw_of(const Eigen::Quaterniond& q) {
  const Eigen::Vector3d x = q * Eigen::Vector3d::UnitX();
  return std::atan2(x.y(), x.x());
}

TEST_CASE("level headings point along the path, about the up axis", "[planner_component]") {
  const std::vector<Eigen::Vector3d> points{{0, 0, 0}, {1, 1, 0.5}, {1, 1, 0.5}, {1, 3, 0}};
  SECTION("up = +z: rotations about z") {
    const auto headings = level_headings(points, Eigen::Vector3d::UnitZ());
    REQUIRE(headings.size() == 4);
    CHECK(yaw_of(headings[0]) == Approx(M_PI / 4));
    CHECK(yaw_of(headings[1]) == Approx(M_PI / 4));  // coincident next point: kept
    CHECK(yaw_of(headings[2]) == Approx(M_PI / 2));
    CHECK(yaw_of(headings[3]) == Approx(M_PI / 2));  // last: from the one before
    for (const auto& q : headings) {
      CHECK((q * Eigen::Vector3d::UnitZ() - Eigen::Vector3d::UnitZ()).norm() < 1e-12);
    }
  }
  SECTION("a tilted up axis: the poses' z is up, their x level") {
    const Eigen::Vector3d up = Eigen::Vector3d(0.1, 0.0, 1.0).normalized();
    for (const auto& q : level_headings(points, up)) {
      CHECK((q * Eigen::Vector3d::UnitZ() - up).norm() < 1e-12);
      CHECK(std::abs((q * Eigen::Vector3d::UnitX()).dot(up)) < 1e-12);
    }
  }
  SECTION("one point faces +x") {
    const auto headings = level_headings({{5, 0, 0}}, Eigen::Vector3d::UnitZ());
    REQUIRE(headings.size() == 1);
    CHECK(headings[0].angularDistance(Eigen::Quaterniond::Identity()) < 1e-12);
  }
}

TEST_CASE("plan status maps onto planner state and path status", "[planner_component]") {
  CHECK(planner_state_of(PlanStatus::ok) == msg::PLANNER_OK);
  CHECK(planner_state_of(PlanStatus::degraded) == msg::PLANNER_DEGRADED);
  CHECK(planner_state_of(PlanStatus::stopped) == msg::PLANNER_STOPPED);
  CHECK(planner_state_of(PlanStatus::invalid_input) == msg::PLANNER_INVALID_INPUT);
  CHECK(path_status_of(PlanStatus::ok) == msg::PATH_VALID);
  CHECK(path_status_of(PlanStatus::degraded) == msg::PATH_VALID);
  CHECK(path_status_of(PlanStatus::stopped) == msg::PATH_BLOCKED);
  CHECK(path_status_of(PlanStatus::invalid_input) == msg::PATH_INVALID);
  CHECK(path_status_of(msg::PLANNER_STALE_INPUT) == msg::PATH_INVALID);
  CHECK(path_status_of(msg::PLANNER_FAILED) == msg::PATH_INVALID);
}

}  // namespace
}  // namespace flisp::ugv::test

// The test ray caster itself: every return lies on the surface it was cast at.
#include "tests/ugv_planner/tunnel_scan.h"

#include <cmath>
#include <cstring>

#include <catch2/catch.hpp>

namespace flisp::ugv::test {
namespace {

// Calls f(world point, lidar point) for every return.
template <class F>
void for_each_return(const TunnelScan& scan, F&& f) {
  for (std::size_t i = 0; i < scan.rows * scan.cols; ++i) {
    const float* p = &scan.xyzi[4 * i];
    if (!std::isfinite(p[0])) continue;
    const Eigen::Vector3d lidar(p[0], p[1], p[2]);
    f(scan.world_from_lidar * lidar, lidar);
  }
}

TEST_CASE("a straight scan lies on the tunnel wall, within the OS1-64's ranges", "[tunnel_scan]") {
  TunnelScanSpec spec;
  const TunnelScan scan = make_tunnel_scan(spec);
  REQUIRE(scan.rows == 64);
  REQUIRE(scan.cols == 1024);
  // Only beams within a few degrees of the axis fly past 120 m.
  CHECK(scan.returns() > 60000);
  double worst = 0.0;
  for_each_return(scan, [&](const Eigen::Vector3d& world, const Eigen::Vector3d& lidar) {
    worst = std::max(worst, std::abs(std::hypot(world.y(), world.z()) - spec.radius_m));
    CHECK(lidar.norm() >= spec.min_range_m);
    CHECK(lidar.norm() <= spec.max_range_m + 1e-3);
  });
  CHECK(worst < 1e-3);
  // The LiDAR stands sensor_height_m above the invert.
  CHECK(scan.world_from_lidar.translation().z() == Approx(-spec.radius_m + spec.sensor_height_m));
}

TEST_CASE("a curved scan lies on the bent tube", "[tunnel_scan]") {
  for (const bool left : {true, false}) {
    TunnelScanSpec spec;
    spec.curve_radius_m = 100.0;
    spec.curve_left = left;
    spec.curve_start_x_m = 10.0;
    const TunnelScan scan = make_tunnel_scan(spec);
    double worst = 0.0;
    std::size_t beyond_start = 0;
    for_each_return(scan, [&](const Eigen::Vector3d& world, const Eigen::Vector3d&) {
      worst = std::max(
          worst,
          std::abs(std::hypot(lateral_offset_from_axis_m(spec, world), world.z()) - spec.radius_m));
      if (world.x() > 30.0) ++beyond_start;
    });
    CHECK(worst < 1e-3);
    CHECK(beyond_start > 1000);
  }
  // The axis of a left curve of radius 100 m from x = 10 m: 0.5 m left at x = 20 m.
  TunnelScanSpec spec;
  spec.curve_radius_m = 100.0;
  spec.curve_start_x_m = 10.0;
  const double y_axis = 100.0 - std::sqrt(100.0 * 100.0 - 10.0 * 10.0);
  CHECK(lateral_offset_from_axis_m(spec, {20.0, y_axis, 0.0}) == Approx(0.0).margin(1e-9));
  spec.curve_left = false;
  CHECK(lateral_offset_from_axis_m(spec, {20.0, -y_axis, 0.0}) == Approx(0.0).margin(1e-9));
}

TEST_CASE("the LiDAR pose: offset, rolled, yawed; the specific force matches it", "[tunnel_scan]") {
  TunnelScanSpec spec;
  spec.lateral_offset_m = 2.0;
  spec.roll_rad = 0.3;
  spec.yaw_rad = 0.2;
  const TunnelScan scan = make_tunnel_scan(spec);
  const Eigen::Vector3d origin = scan.world_from_lidar.translation();
  CHECK(origin.y() == Approx(2.0));
  CHECK(origin.z() == Approx(floor_height_m(spec, 2.0) + spec.sensor_height_m));
  const Eigen::Vector3d f = scan.specific_force_mps2();
  CHECK(f.norm() == Approx(9.80665));
  // Gravity's reaction in a frame rolled by r (yaw does not change it).
  CHECK(f.y() == Approx(9.80665 * std::sin(0.3)));
  CHECK(f.z() == Approx(9.80665 * std::cos(0.3)));
  CHECK(f.x() == Approx(0.0).margin(1e-12));
  double worst = 0.0;
  for_each_return(scan, [&](const Eigen::Vector3d& world, const Eigen::Vector3d&) {
    worst = std::max(worst, std::abs(std::hypot(world.y(), world.z()) - spec.radius_m));
  });
  CHECK(worst < 1e-3);
}

TEST_CASE("artefacts: flat floor, floor holes, people, blind spot, noise, dropouts",
          "[tunnel_scan]") {
  SECTION("a flat floor cuts the invert") {
    TunnelScanSpec spec;
    spec.flat_floor_height_m = 1.5;
    const TunnelScan scan = make_tunnel_scan(spec);
    double lowest = 0.0;
    for_each_return(scan, [&](const Eigen::Vector3d& world, const Eigen::Vector3d&) {
      lowest = std::min(lowest, world.z());
    });
    CHECK(lowest == Approx(-spec.radius_m + 1.5).margin(1e-3));
  }
  SECTION("holes in the floor return nothing") {
    TunnelScanSpec spec;
    spec.holes.push_back({5.0, 15.0, -2.0, 2.0});
    const TunnelScan scan = make_tunnel_scan(spec);
    std::size_t in_hole = 0;
    for_each_return(scan, [&](const Eigen::Vector3d& world, const Eigen::Vector3d&) {
      if (world.x() > 5.01 && world.x() < 14.99 && std::abs(world.y()) < 1.99 && world.z() < -5.0)
        ++in_hole;
    });
    CHECK(in_hole == 0);
    CHECK(scan.returns() < make_tunnel_scan(TunnelScanSpec{}).returns());
  }
  SECTION("a person is a vertical cylinder on the floor") {
    TunnelScanSpec spec;
    spec.people.push_back({8.0, 0.5, 0.25, 1.8});
    const TunnelScan scan = make_tunnel_scan(spec);
    std::size_t on_person = 0;
    for_each_return(scan, [&](const Eigen::Vector3d& world, const Eigen::Vector3d&) {
      if (std::abs(std::hypot(world.x() - 8.0, world.y() - 0.5) - 0.25) < 1e-3) ++on_person;
    });
    CHECK(on_person > 50);
  }
  SECTION("the near-field blind spot") {
    TunnelScanSpec spec;
    spec.blind_range_m = 5.0;
    const TunnelScan scan = make_tunnel_scan(spec);
    for_each_return(scan, [&](const Eigen::Vector3d&, const Eigen::Vector3d& lidar) {
      CHECK(lidar.norm() >= 5.0);
    });
  }
  SECTION("noise and dropouts are seeded") {
    TunnelScanSpec spec;
    spec.range_noise_m = 0.02;
    spec.dropout_probability = 0.1;
    const TunnelScan a = make_tunnel_scan(spec);
    const TunnelScan b = make_tunnel_scan(spec);
    spec.seed = 2;
    const TunnelScan c = make_tunnel_scan(spec);
    // Bitwise (NaN != NaN), and without Catch printing 262 144 floats on failure.
    auto same = [](const TunnelScan& x, const TunnelScan& y) {
      return x.xyzi.size() == y.xyzi.size() &&
             std::memcmp(x.xyzi.data(), y.xyzi.data(), x.xyzi.size() * sizeof(float)) == 0;
    };
    CHECK(same(a, b));
    CHECK_FALSE(same(a, c));
    const double clean = static_cast<double>(make_tunnel_scan(TunnelScanSpec{}).returns());
    CHECK(static_cast<double>(a.returns()) == Approx(0.9 * clean).epsilon(0.02));
  }
}

TEST_CASE("unorganized() keeps the returns, shuffled, as one row", "[tunnel_scan]") {
  const TunnelScan scan = make_tunnel_scan(TunnelScanSpec{});
  const TunnelScan flat = unorganized(scan, 7);
  CHECK(flat.rows == 1);
  CHECK(flat.cols == scan.returns());
  CHECK(flat.returns() == scan.returns());
  CHECK_FALSE(flat.view().organized);
  CHECK(scan.view().organized);
}

}  // namespace
}  // namespace flisp::ugv::test

// The simple floor line that gives the path its height (until stage 6).
#include "components/ugv_planner/floor_height.h"

#include <catch2/catch.hpp>

#include "tests/ugv_planner/tunnel_scan.h"

namespace flisp::ugv {
namespace {

std::vector<Eigen::Vector2d> straight_path(double y, std::size_t n = 17) {
  std::vector<Eigen::Vector2d> path;
  for (std::size_t j = 0; j < n; ++j) path.emplace_back(1.5 + 3.0 * j, y);
  return path;
}

FloorLine floor_of(const test::TunnelScan& scan, const std::vector<Eigen::Vector2d>& path) {
  return estimate_floor_line(scan.view(), Eigen::Quaterniond::Identity(), 3.0, path, FloorParams{},
                             InputCheckParams{});
}

TEST_CASE("the floor line under a centred LiDAR: 1.2 m below it", "[floor]") {
  const FloorLine floor =
      floor_of(test::make_tunnel_scan(test::TunnelScanSpec{}), straight_path(0.0));
  REQUIRE(floor.valid);
  CHECK(floor.height_at_origin_m == Approx(-1.2).margin(0.02));
  CHECK(floor.slope == Approx(0.0).margin(0.002));
  CHECK(floor.height_m(40.0) == Approx(-1.2).margin(0.05));
  // The floor is in view from about 4 m (16.6 deg below the LiDAR); beyond ~25 m the
  // beams meet it several metres apart, so some 3 m bins hold no floor point.
  CHECK(floor.bins_used >= 8);
}

TEST_CASE("holes in the floor are bridged", "[floor]") {
  test::TunnelScanSpec spec;
  spec.holes.push_back({4.0, 30.0, -2.0, 2.0});
  const FloorLine floor = floor_of(test::make_tunnel_scan(spec), straight_path(0.0));
  REQUIRE(floor.valid);
  CHECK(floor.bins_used <= 8);
  CHECK(floor.height_m(15.0) == Approx(-1.2).margin(0.05));
}

TEST_CASE("people on the path do not lift the floor; noise barely lowers it", "[floor]") {
  test::TunnelScanSpec spec;
  spec.people.push_back({10.0, 0.0});
  spec.people.push_back({25.0, 0.2});
  spec.range_noise_m = 0.02;
  const FloorLine floor = floor_of(test::make_tunnel_scan(spec), straight_path(0.0));
  REQUIRE(floor.valid);
  CHECK(floor.height_m(10.0) == Approx(-1.2).margin(0.08));
  CHECK(floor.height_m(25.0) == Approx(-1.2).margin(0.08));
}

TEST_CASE("a floor seen only away from the path is not used", "[floor]") {
  test::TunnelScanSpec spec;
  spec.holes.push_back({-10.0, 200.0, -3.0, 3.0});
  const FloorLine floor = floor_of(test::make_tunnel_scan(spec), straight_path(0.0));
  CHECK_FALSE(floor.valid);
  CHECK(floor.reason == "no bin of the path has 3 floor returns within 0.6 m of it");
  CHECK_FALSE(estimate_floor_line(test::make_tunnel_scan(spec).view(),
                                  Eigen::Quaterniond::Identity(), 3.0, {}, FloorParams{},
                                  InputCheckParams{})
                  .valid);
}

}  // namespace
}  // namespace flisp::ugv

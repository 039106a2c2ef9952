// Stage 2: the dynamic step (eq. 3), the bins (eq. 4), their boundary points
// (eq. 5), the wall assignment and the edge-continuity stop.
#include "components/ugv_planner/dynamic_binning.h"

#include <cmath>

#include <catch2/catch.hpp>

#include "components/ugv_planner/attitude_estimation.h"
#include "tests/ugv_planner/tunnel_scan.h"

namespace flisp::ugv {
namespace {

double prototype_step_m(double yaw_rad) { return 3.0 / (1.0 + 2.0 * std::abs(yaw_rad)); }

TEST_CASE("eq. (3) agrees with the prototype's 3 / (1 + 2 |yaw|) at small yaw", "[binning]") {
  const BinningParams p;
  CHECK(dynamic_step_m(0.0, p) == Approx(3.0));
  for (double yaw = 0.0; yaw <= 0.35; yaw += 0.01) {
    INFO("yaw " << yaw);
    CHECK(dynamic_step_m(yaw, p) == Approx(prototype_step_m(yaw)).epsilon(0.05));
    CHECK(dynamic_step_m(-yaw, p) == dynamic_step_m(yaw, p));
  }
  for (double yaw = 0.35; yaw <= M_PI / 2; yaw += 0.01) {
    INFO("yaw " << yaw);
    CHECK(dynamic_step_m(yaw, p) == Approx(prototype_step_m(yaw)).epsilon(0.10));
  }
}

TEST_CASE("eq. (3): both branches, continuous at c2", "[binning]") {
  const BinningParams p;
  const double c2 = p.step_c2_rad;
  CHECK(dynamic_step_m(c2 - 1e-9, p) == Approx(dynamic_step_m(c2 + 1e-9, p)).margin(1e-6));
  CHECK(p.step_c3_m == Approx(p.step_lambda_m_per_rad3 * c2 * c2 * c2));
  // First branch by hand at 0.3 rad, second at 1.0 rad.
  CHECK(dynamic_step_m(0.3, p) == Approx(3.0 * (1.0 - 0.3 / 0.75) + 3.0 * 0.027));
  CHECK(dynamic_step_m(1.0, p) == Approx(1.265625 - 0.7 * 0.25));
  // Finer bins when the LiDAR is turned: decreasing over the range that matters.
  for (double yaw = 0.0; yaw < 0.5; yaw += 0.05)
    CHECK(dynamic_step_m(yaw + 0.05, p) < dynamic_step_m(yaw, p));
}

TEST_CASE("eq. (4)-(5) on a straight tunnel: the walls at +-R from where they are in view",
          "[binning]") {
  const test::TunnelScan scan = test::make_tunnel_scan(test::TunnelScanSpec{});
  const BinningParams params;
  // The axis is 5.3 m above a LiDAR 1.2 m over the invert of a 6.5 m tunnel.
  const BoundaryBins bins = bin_boundaries(scan.view(), Eigen::Quaterniond::Identity(), 3.0, 4.3,
                                           6.3, params, InputCheckParams{});
  REQUIRE(bins.size() == 19);  // ceil(55 / 3)
  CHECK(bins.bin_centre_x_m(0) == 1.5);
  std::size_t filled = 0;
  for (std::size_t j = 0; j < bins.size(); ++j) {
    INFO("bin " << j);
    if (j < 4) {
      // The band, at the axis height, is above the field of view this near.
      CHECK(bins.band_points[j] == 0);
      continue;
    }
    REQUIRE(bins.left[j].valid);
    REQUIRE(bins.right[j].valid);
    ++filled;
    CHECK(bins.left[j].y_m == Approx(6.5).margin(0.02));    // largest y: the left wall
    CHECK(bins.right[j].y_m == Approx(-6.5).margin(0.02));  // smallest y: the right wall
    for (const EdgePoint& e : {bins.left[j], bins.right[j]}) {
      CHECK(e.x_m >= 3.0 * static_cast<double>(j));
      CHECK(e.x_m < 3.0 * static_cast<double>(j + 1));
      CHECK(e.z_m >= 4.3);
      CHECK(e.z_m <= 6.3);
    }
  }
  CHECK(filled == 15);
}

TEST_CASE("assign_walls: anchors from the cross-section; one-wall bins keep one side",
          "[binning]") {
  BoundaryBins bins;
  bins.step_m = 3.0;
  bins.left.resize(6);
  bins.right.resize(6);
  bins.band_points.assign(6, 1);
  auto set = [&bins](std::size_t j, double left_y, double right_y) {
    bins.left[j] = {true, 3.0 * j + 1.0, left_y, 5.0};
    bins.right[j] = {true, 3.0 * j + 2.0, right_y, 5.0};
  };
  set(2, 6.4, 6.3);    // only the left wall in view
  set(3, 6.5, -6.5);   // both
  set(4, -6.4, -6.6);  // only the right wall
  set(5, 12.0, 11.0);  // one wall, far to the left
  assign_walls(bins, 0.0, 6.5);
  // Bin 0 had nothing: the walls beside the LiDAR anchor it at x = 0.
  CHECK(bins.left[0].valid);
  CHECK(bins.left[0].x_m == 0.0);
  CHECK(bins.left[0].y_m == 6.5);
  CHECK(bins.right[0].y_m == -6.5);
  CHECK_FALSE(bins.left[1].valid);
  CHECK(bins.left[2].valid);
  CHECK_FALSE(bins.right[2].valid);
  CHECK(bins.left[3].valid);
  CHECK(bins.right[3].valid);
  CHECK_FALSE(bins.left[4].valid);
  CHECK(bins.right[4].valid);
  // Bin 5's wall is 5 m from where the left wall is expected (the right wall's last
  // point plus the 13 m separation) and 18 m from the right one: the left wall.
  CHECK(bins.left[5].valid);
  CHECK_FALSE(bins.right[5].valid);
}

TEST_CASE("the edge-continuity stop", "[binning]") {
  auto edge = [](std::initializer_list<double> ys) {
    std::vector<EdgePoint> e;
    double x = 0.0;
    for (const double y : ys) {
      e.push_back({!std::isnan(y), x, std::isnan(y) ? 0.0 : y, 0.0});
      x += 3.0;
    }
    return e;
  };
  const double nan = std::nan("");
  SECTION("a continuous edge never stops") {
    auto e = edge({6.5, 6.6, 6.9, 7.5, 8.4});
    CHECK(stop_at_edge_jump(e, 1.0, 3.0) == 5);
    for (const auto& p : e) CHECK(p.valid);
  }
  SECTION("a jump of more than 1 m stops the edge there for good") {
    auto e = edge({6.5, 6.6, 6.7, -1.0, 6.8, 6.9});
    CHECK(stop_at_edge_jump(e, 1.0, 3.0) == 3);
    CHECK(e[2].valid);
    for (std::size_t j = 3; j < e.size(); ++j) CHECK_FALSE(e[j].valid);
  }
  SECTION("across empty bins the allowance grows with the gap") {
    auto e = edge({6.5, nan, nan, 8.9, 9.0});
    CHECK(stop_at_edge_jump(e, 1.0, 3.0) == 5);  // 2.4 m over 3 bins
    e = edge({6.5, nan, nan, 9.6, 9.7});
    CHECK(stop_at_edge_jump(e, 1.0, 3.0) == 3);  // 3.1 m over 3 bins
  }
  SECTION("leading empty bins") {
    auto e = edge({nan, nan, 6.5, 6.5});
    CHECK(stop_at_edge_jump(e, 1.0, 3.0) == 4);
  }
  SECTION("a wall bending away follows its trend, however steep") {
    // A bend's outer wall 30 m into a 60 m radius: 1.2-2.2 m per 3 m bin, more than
    // the prototype's 1 m from the last point, under 1 m from the trend.
    auto e = edge({-6.5, -6.2, -5.3, -3.9, -2.1, 0.1});
    CHECK(stop_at_edge_jump(e, 1.0, 3.0) == 6);
  }
  SECTION("the far wall behind a bend's inner wall is off any trend") {
    auto e = edge({6.5, 7.0, 7.9, 9.2, -4.0, -3.0});
    CHECK(stop_at_edge_jump(e, 1.0, 3.0) == 4);
  }
  SECTION("two points close in x give no trend") {
    // Extremes 4 cm apart in x and 0.1 m in y: a slope of 2.5, noise; the next
    // point is measured against the trend from a point a bin step back.
    std::vector<EdgePoint> e = {{true, 0.0, 6.5, 0.0}, {true, 2.96, 6.5, 0.0},
                                {true, 3.00, 6.6, 0.0}, {true, 6.0, 6.55, 0.0}};
    CHECK(stop_at_edge_jump(e, 1.0, 3.0) == 4);
  }
}

TEST_CASE("occlusion in a bend stops the hidden wall", "[binning]") {
  for (const bool left : {true, false}) {
    test::TunnelScanSpec spec;
    spec.curve_radius_m = 150.0;
    spec.curve_left = left;
    const test::TunnelScan scan = test::make_tunnel_scan(spec);
    const AttitudeEstimate a =
        estimate_attitude(scan.view(), scan.specific_force_mps2(), AttitudeParams{});
    REQUIRE(a.cross_section.valid);
    const BinningParams params;
    BoundaryBins bins =
        bin_boundaries(scan.view(), a.aligned_from_lidar, dynamic_step_m(a.yaw.yaw_rad, params),
                       a.cross_section.centre_z_m - 1.0, a.cross_section.centre_z_m + 1.0, params,
                       InputCheckParams{});
    assign_walls(bins, a.cross_section.centre_y_m, a.cross_section.radius_m);
    apply_edge_continuity(bins, params.edge_max_jump_m);
    // The inner wall disappears behind itself past its tangent point (about
    // sqrt(2 rho R) = 44 m ahead); its edge ends there (the bins beyond show the
    // outer wall only). The outer wall stays in view, its edge continuous to the
    // horizon (the trend rule: its slope times the step nears 1 m there).
    auto last_valid = [](const std::vector<EdgePoint>& edge) {
      std::size_t last = 0;
      for (std::size_t j = 0; j < edge.size(); ++j)
        if (edge[j].valid) last = j;
      return last;
    };
    const std::size_t inner = last_valid(left ? bins.left : bins.right);
    const std::size_t outer = last_valid(left ? bins.right : bins.left);
    INFO((left ? "left" : "right") << " bend: inner ends " << inner << ", outer ends " << outer);
    CHECK(bins.bin_centre_x_m(inner) > 30.0);
    CHECK(bins.bin_centre_x_m(inner) < 50.0);
    CHECK(outer == bins.size() - 1);
    CHECK((left ? bins.right_stop_bin : bins.left_stop_bin) == bins.size());
  }
}

}  // namespace
}  // namespace flisp::ugv

// Stage 4: the centreline as the midpoint of the boundaries (eq. 9), paired across
// the tunnel.
#include "components/ugv_planner/centreline.h"

#include <cmath>
#include <stdexcept>

#include <catch2/catch.hpp>

#include "components/ugv_planner/attitude_estimation.h"
#include "components/ugv_planner/curvature_fitting.h"
#include "components/ugv_planner/dynamic_binning.h"
#include "tests/ugv_planner/tunnel_scan.h"

namespace flisp::ugv {
namespace {

// Boundaries given point by point, every point measured (weight 1).
FittedBoundaries boundaries(const std::vector<Eigen::Vector2d>& left,
                            const std::vector<Eigen::Vector2d>& right) {
  FittedBoundaries fit;
  fit.valid = true;
  fit.left = left;
  fit.right = right;
  fit.left_measured.assign(left.size(), true);
  fit.right_measured.assign(right.size(), true);
  fit.left_weight.assign(left.size(), 1.0);
  fit.right_weight.assign(right.size(), 1.0);
  fit.path_points = left.size();
  return fit;
}

TEST_CASE("eq. (9): parallel walls along x give the midpoint of each pair", "[centreline]") {
  const FittedBoundaries fit = boundaries({{0.0, 6.5}, {3.0, 6.5}, {6.0, 6.5}},
                                          {{0.0, -5.5}, {3.0, -5.5}, {6.0, -5.5}});
  const auto path = centreline(fit, 6.5);
  REQUIRE(path.size() == 3);
  for (std::size_t i = 0; i < path.size(); ++i) {
    CHECK(path[i].x() == Approx(3.0 * static_cast<double>(i)));
    CHECK(path[i].y() == Approx(0.5));  // the midpoint, whatever the radius
  }
  FittedBoundaries unequal = fit;
  unequal.right.pop_back();
  CHECK_THROWS_AS(centreline(unequal, 6.5), std::invalid_argument);
  // Only the points within the path horizon become path points.
  FittedBoundaries shorter = fit;
  shorter.path_points = 2;
  CHECK(centreline(shorter, 6.5).size() == 2);
}

TEST_CASE("in a bend the walls are paired across the tunnel, not at equal x",
          "[centreline]") {
  // A left bend of the axis, radius 60 m, from x = 0: walls of radius 53.5 and
  // 66.5 m about (0, 60). At x = 45 m the midpoint of the walls at equal x lies
  // 0.9 m off the axis towards the inner wall; the paired centreline does not.
  const double rho = 60.0, r = 6.5;
  auto wall = [&](double radius, double x) { return rho - std::sqrt(radius * radius - x * x); };
  // The boundaries go on past the path's horizon (as fit_boundaries() gives them,
  // to the binning horizon): the outer wall's samples for the last path points lie
  // beyond them.
  std::vector<Eigen::Vector2d> left, right;
  for (double x = 0.0; x <= 54.0; x += 3.0) {
    left.emplace_back(x, wall(rho - r, x));
    right.emplace_back(x, wall(rho + r, x));
  }
  FittedBoundaries fit = boundaries(left, right);
  fit.path_points = left.size() - 2;  // to 48 m
  const auto path = centreline(fit, r);
  REQUIRE(path.size() == fit.path_points);
  double worst_paired = 0.0, worst_midpoint = 0.0;
  for (std::size_t i = 0; i < path.size(); ++i) {
    const Eigen::Vector2d axis_centre(0.0, rho);
    worst_paired = std::max(worst_paired, std::abs((path[i] - axis_centre).norm() - rho));
    const Eigen::Vector2d midpoint = 0.5 * (left[i] + right[i]);
    worst_midpoint = std::max(worst_midpoint, std::abs((midpoint - axis_centre).norm() - rho));
  }
  CHECK(worst_midpoint > 0.5);
  CHECK(worst_paired < 0.05);
  for (std::size_t i = 1; i < path.size(); ++i) CHECK(path[i].x() > path[i - 1].x());
}

TEST_CASE("an edge without weight leaves the centreline to the other", "[centreline]") {
  // The left edge inferred (weight 0) and 2 m off: the centreline is the right
  // wall moved by the radius.
  FittedBoundaries fit =
      boundaries({{0.0, 8.5}, {3.0, 8.5}, {6.0, 8.5}}, {{0.0, -6.5}, {3.0, -6.5}, {6.0, -6.5}});
  fit.left_weight.assign(3, 0.0);
  for (const auto& p : centreline(fit, 6.5)) CHECK(p.y() == Approx(0.0).margin(1e-9));
}

// Stages 1-4 on a scan.
std::vector<Eigen::Vector2d> centreline_of(const test::TunnelScan& scan) {
  const AttitudeEstimate a =
      estimate_attitude(scan.view(), scan.specific_force_mps2(), AttitudeParams{});
  REQUIRE(a.cross_section.valid);
  const BinningParams params;
  BoundaryBins bins =
      bin_boundaries(scan.view(), a.aligned_from_lidar, dynamic_step_m(a.yaw.yaw_rad, params),
                     a.cross_section.centre_z_m - 1.0, a.cross_section.centre_z_m + 1.0, params,
                     InputCheckParams{});
  assign_walls(bins, a.cross_section.centre_y_m, 0.5 * a.tunnel_diameter_m);
  apply_edge_continuity(bins, params.edge_max_jump_m);
  const FittedBoundaries fit = fit_boundaries(bins, a.tunnel_diameter_m, CurvatureFitParams{});
  REQUIRE(fit.valid);
  return centreline(fit, 0.5 * a.tunnel_diameter_m);
}

TEST_CASE("a centred LiDAR in a straight tunnel: the centre at y = 0", "[centreline]") {
  const auto path = centreline_of(test::make_tunnel_scan(test::TunnelScanSpec{}));
  REQUIRE(path.size() == 17);
  for (const auto& p : path) CHECK(p.y() == Approx(0.0).margin(0.01));
  CHECK(path.front().x() < 1.0);
  CHECK(path.back().x() == Approx(49.5).margin(1.5));
}

TEST_CASE("an offset LiDAR: the centre where the axis is", "[centreline]") {
  for (const double offset : {-2.5, 1.0, 3.0}) {
    test::TunnelScanSpec spec;
    spec.lateral_offset_m = offset;
    spec.roll_rad = std::asin(offset / spec.radius_m);
    const auto path = centreline_of(test::make_tunnel_scan(spec));
    INFO("offset " << offset);
    for (const auto& p : path) CHECK(p.y() == Approx(-offset).margin(0.05));
  }
}

}  // namespace
}  // namespace flisp::ugv

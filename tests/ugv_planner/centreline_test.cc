// Stage 4: the centreline as the midpoint of the boundaries (eq. 9).
#include "components/ugv_planner/centreline.h"

#include <stdexcept>

#include <catch2/catch.hpp>

#include "components/ugv_planner/attitude_estimation.h"
#include "components/ugv_planner/curvature_fitting.h"
#include "components/ugv_planner/dynamic_binning.h"
#include "tests/ugv_planner/tunnel_scan.h"

namespace flisp::ugv {
namespace {

TEST_CASE("eq. (9): the midpoint of each pair", "[centreline]") {
  const std::vector<Eigen::Vector2d> left{{1.0, 6.5}, {4.0, 7.0}};
  const std::vector<Eigen::Vector2d> right{{2.0, -6.5}, {4.0, -5.0}};
  const auto path = centreline(left, right);
  REQUIRE(path.size() == 2);
  CHECK(path[0].isApprox(Eigen::Vector2d(1.5, 0.0)));
  CHECK(path[1].isApprox(Eigen::Vector2d(4.0, 1.0)));
  CHECK(centreline({}, {}).empty());
  CHECK_THROWS_AS(centreline(left, {right[0]}), std::invalid_argument);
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
  return centreline(fit.left, fit.right);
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

// UgvPlannerParams::validate(): the defaults pass; a bad field is named with its
// value and what is allowed.
#include "components/ugv_planner/ugv_planner_params.h"

#include <cmath>
#include <limits>

#include <catch2/catch.hpp>

namespace flisp::ugv {
namespace {

TEST_CASE("the defaults are valid", "[params]") { CHECK(UgvPlannerParams{}.validate().empty()); }

TEST_CASE("an out-of-range field is named with its value and the allowed range", "[params]") {
  UgvPlannerParams p;
  p.binning.horizon_m = -5.0;
  CHECK(p.validate() == "binning.horizon_m = -5 is outside (0, 1000] m");

  p = {};
  p.outliers.sigma_outlier_m = 0.05;  // below sigma_normal_m
  CHECK_THAT(p.validate(),
             Catch::StartsWith("outliers.sigma_outlier_m = 0.05 is outside (0.1, 1000]"));

  p = {};
  p.attitude.wall_normals_used = 500;  // more than are sampled
  CHECK(p.validate() == "attitude.wall_normals_used = 500 is outside [1, 128]");

  p = {};
  p.fit.path_horizon_m = 60.0;
  CHECK_THAT(p.validate(), Catch::StartsWith("fit.path_horizon_m = 60 is outside (0, 55]"));

  p = {};
  p.attitude.tunnel_diameter_m = 100.0;
  CHECK_THAT(p.validate(),
             Catch::StartsWith("attitude.tunnel_diameter_m = 100 must be 0 (estimate) or within"));

  p = {};
  p.input.specific_force_max_mps2 = 5.0;
  CHECK_THAT(p.validate(), Catch::StartsWith("input.specific_force_max_mps2 = 5"));
}

TEST_CASE("NaN is never a valid value", "[params]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  UgvPlannerParams p;
  p.binning.edge_max_jump_m = nan;
  CHECK_THAT(p.validate(), Catch::StartsWith("binning.edge_max_jump_m = nan"));
  p = {};
  p.outliers.outlier_prior = nan;
  CHECK_THAT(p.validate(), Catch::StartsWith("outliers.outlier_prior = nan"));
  p = {};
  p.binning.step_c2_rad = nan;
  CHECK_THAT(p.validate(), Catch::StartsWith("binning.step_c2_rad = nan"));
}

TEST_CASE("eq. (3) must give a usable step over the whole yaw range", "[params]") {
  UgvPlannerParams p;
  p.binning.step_mu_m_per_rad = -5.0;  // the second branch dives below step_min_m
  CHECK_THAT(p.validate(), Catch::StartsWith("binning.step_*: eq. (3) gives a step of"));
  CHECK_THAT(p.validate(),
             Catch::Contains("[binning.step_min_m, binning.horizon_m] = [0.25, 55] m"));
}

TEST_CASE("fields that must agree with each other", "[params]") {
  UgvPlannerParams p;
  p.fit.curve_degree = 4;
  p.fit.min_edge_points = 4;
  CHECK(p.validate() == "fit.min_edge_points = 4 must be at least fit.curve_degree + 1 = 5");
  p = {};
  p.outliers.outlier_prior = 1.0;
  CHECK_THAT(p.validate(), Catch::StartsWith("outliers.outlier_prior = 1 leaves no normal points"));
  p = {};
  p.attitude.tunnel_diameter_min_m = 20.0;
  p.attitude.tunnel_diameter_max_m = 10.0;
  CHECK_THAT(p.validate(),
             Catch::StartsWith("attitude.tunnel_diameter_max_m = 10 is outside (20, 1000]"));
  p = {};
  p.obstacles.lateral_half_width_m = 0.4;  // the prototype's corridor
  CHECK_THAT(p.validate(),
             Catch::StartsWith("obstacles.lateral_half_width_m = 0.4 is narrower than the "
                               "clearance stage 8 keeps") &&
                 Catch::Contains("= 0.9 m"));
  p.avoidance.firefly.vehicle_width_m = 0.8;
  p.avoidance.firefly.safety_margin_m = 0.0;
  CHECK(p.validate().empty());
  p = {};
  p.avoidance.firefly.fireflies = 0;
  CHECK_THAT(p.validate(), Catch::StartsWith("avoidance.firefly.fireflies"));
}

}  // namespace
}  // namespace flisp::ugv

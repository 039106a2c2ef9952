#include "components/ugv_planner/ugv_planner_params.h"

#include <cmath>
#include <sstream>

#include "components/ugv_planner/dynamic_binning.h"
#include "components/ugv_planner/param_check.h"

namespace flisp::ugv {

std::string UgvPlannerParams::validate() const {
  constexpr ParamCheck::LowEnd open = ParamCheck::open_low;
  ParamCheck c("input");
  const InputCheckParams& in = input;
  c.count("min_valid_points", in.min_valid_points, 1, 100000000);
  c.range("min_point_range_m", in.min_point_range_m, 0.0, 10.0, "m");
  c.range("max_point_range_m", in.max_point_range_m, in.min_point_range_m, 100000.0, "m", open);
  c.range("plausible_median_range_min_m", in.plausible_median_range_min_m, 0.0, 100.0, "m", open);
  c.range("plausible_median_range_max_m", in.plausible_median_range_max_m,
          in.plausible_median_range_min_m, 100000.0, "m", open);
  c.range("specific_force_min_mps2", in.specific_force_min_mps2, 0.0, 9.8, "m/s^2", open);
  c.range("specific_force_max_mps2", in.specific_force_max_mps2, 9.9, 100.0, "m/s^2");
  c.range("max_tilt_rad", in.max_tilt_rad, 0.0, 1.5, "rad", open);

  const AttitudeParams& at = attitude;
  c.set_group("attitude");
  c.range("wall_crop_half_length_m", at.wall_crop_half_length_m, 0.0, 50.0, "m", open);
  c.range("wall_crop_min_elevation_rad", at.wall_crop_min_elevation_rad, -0.5, 1.0, "rad");
  c.count("wall_normal_samples", at.wall_normal_samples, 3, 100000);
  c.count("wall_normals_used", at.wall_normals_used, 1, at.wall_normal_samples);
  c.count("wall_min_normals", at.wall_min_normals, 1, at.wall_normal_samples);
  c.count("normal_window_radius_cells", at.normal_window_radius_cells, 1, 20);
  c.count("normal_window_step_cells", at.normal_window_step_cells, 1, 20);
  c.range("normal_max_neighbour_distance_m", at.normal_max_neighbour_distance_m, 0.0, 10.0, "m",
          open);
  c.range("normal_radius_m", at.normal_radius_m, 0.0, 10.0, "m", open);
  c.count("normal_neighbours", at.normal_neighbours, 3, 1000);
  c.range("tunnel_diameter_min_m", at.tunnel_diameter_min_m, 0.0, 1000.0, "m", open);
  c.range("tunnel_diameter_max_m", at.tunnel_diameter_max_m, at.tunnel_diameter_min_m, 1000.0, "m",
          open);
  c.require(at.tunnel_diameter_m == 0.0 || (at.tunnel_diameter_m >= at.tunnel_diameter_min_m &&
                                            at.tunnel_diameter_m <= at.tunnel_diameter_max_m),
            "attitude.tunnel_diameter_m = " + ParamCheck::number(at.tunnel_diameter_m) +
                " must be 0 (estimate) or within [attitude.tunnel_diameter_min_m, "
                "attitude.tunnel_diameter_max_m] = [" +
                ParamCheck::number(at.tunnel_diameter_min_m) + ", " +
                ParamCheck::number(at.tunnel_diameter_max_m) + "] m");
  c.range("cross_section_max_rms_m", at.cross_section_max_rms_m, 0.0, 10.0, "m", open);
  c.range("cross_section_inlier_tolerance_m", at.cross_section_inlier_tolerance_m, 0.0, 10.0, "m",
          open);
  c.range("cross_section_min_inlier_fraction", at.cross_section_min_inlier_fraction, 0.0, 1.0, "",
          open);
  c.count("cross_section_consensus_samples", at.cross_section_consensus_samples, 1, 100000);
  c.range("diameter_mismatch_fraction", at.diameter_mismatch_fraction, 0.0, 1.0, "", open);

  const BinningParams& b = binning;
  c.set_group("binning");
  c.range("horizon_m", b.horizon_m, 0.0, 1000.0, "m", open);
  c.range("step_c1_m", b.step_c1_m, 0.0, b.horizon_m, "m", open);
  c.range("step_c2_rad", b.step_c2_rad, 0.0, 3.2, "rad", open);
  c.range("step_kappa", b.step_kappa, 0.0, 20.0, "", open);
  c.range("step_lambda_m_per_rad3", b.step_lambda_m_per_rad3, 0.0, 1000.0, "m/rad^3");
  c.range("step_c3_m", b.step_c3_m, 0.0, b.horizon_m, "m", open);
  c.range("step_mu_m_per_rad", b.step_mu_m_per_rad, -1000.0, 1000.0, "m/rad");
  c.range("step_min_m", b.step_min_m, 0.0, b.horizon_m, "m", open);
  if (c.ok()) {
    // Eq. (3) over the yaw range the wall normals can produce.
    constexpr int kSamples = 200;
    for (int i = 0; i <= kSamples; ++i) {
      const double yaw = 0.5 * M_PI * i / kSamples;
      const double step = dynamic_step_m(yaw, b);
      if (!(step >= b.step_min_m && step <= b.horizon_m)) {
        c.require(false, "binning.step_*: eq. (3) gives a step of " + ParamCheck::number(step) +
                             " m at |yaw| = " + ParamCheck::number(yaw) +
                             " rad; it must stay within [binning.step_min_m, "
                             "binning.horizon_m] = [" +
                             ParamCheck::number(b.step_min_m) + ", " +
                             ParamCheck::number(b.horizon_m) + "] m for |yaw| in [0, pi/2]");
        break;
      }
    }
  }
  c.range("edge_band_half_height_m", b.edge_band_half_height_m, 0.0, 50.0, "m", open);
  c.range("edge_max_jump_m", b.edge_max_jump_m, 0.0, 100.0, "m", open);

  const CurvatureFitParams& f = fit;
  c.set_group("fit");
  c.range("slope_spacing_fraction", f.slope_spacing_fraction, 0.0, 0.5, "", open);
  c.count("min_edge_points", f.min_edge_points, 3, 10000);
  c.count("min_slopes", f.min_slopes, 1, 10000);
  c.range("curve_variance_threshold", f.curve_variance_threshold, 0.0, 100.0, "", open);
  c.range("curve_degree", f.curve_degree, 2, 4, "");
  c.require(f.min_edge_points >= static_cast<std::size_t>(f.curve_degree) + 1,
            "fit.min_edge_points = " + std::to_string(f.min_edge_points) +
                " must be at least fit.curve_degree + 1 = " + std::to_string(f.curve_degree + 1));
  c.range("path_horizon_m", f.path_horizon_m, 0.0, b.horizon_m, "m (at most binning.horizon_m)",
          open);
  c.range("extrapolation_weight_length_m", f.extrapolation_weight_length_m, 0.0, 1000.0, "m", open);
  c.range("edge_separation_tolerance_fraction", f.edge_separation_tolerance_fraction, 0.0, 1.0, "",
          open);

  const OutlierParams& o = outliers;
  c.set_group("outliers");
  c.range("outlier_prior", o.outlier_prior, 0.0, 1.0, "", open);
  c.require(o.outlier_prior < 1.0,
            "outliers.outlier_prior = 1 leaves no normal points; use [0, 1)");
  c.range("sigma_normal_m", o.sigma_normal_m, 0.0, 100.0, "m", open);
  c.range("sigma_outlier_m", o.sigma_outlier_m, o.sigma_normal_m, 1000.0,
          "m (above outliers.sigma_normal_m)", open);
  c.range("posterior_threshold", o.posterior_threshold, 0.0, 1.0, "", open);
  c.range("min_error_m", o.min_error_m, 0.0, 100.0, "m");
  c.count("min_path_points", o.min_path_points, 5, 100000);

  if (!c.ok()) return c.message();
  for (const std::string& stage : {floor_projection.validate(), obstacles.validate(),
                                   pose_correction.validate(), path_pruning.validate(),
                                   step_loss.validate()}) {
    if (!stage.empty()) return stage;
  }
  if (obstacles.lateral_half_width_m < avoidance.firefly.required_clearance_m()) {
    std::ostringstream out;
    out << "obstacles.lateral_half_width_m = " << obstacles.lateral_half_width_m
        << " is narrower than the clearance stage 8 keeps, avoidance.firefly."
           "vehicle_width_m / 2 + safety_margin_m = "
        << avoidance.firefly.required_clearance_m()
        << " m: an obstacle that close beside the path would not be detected";
    return out.str();
  }
  // Stage 8's messages name "firefly.x", "smoothing.x" or "avoidance.x"; in these
  // parameters all of them live under avoidance.
  std::string avoidance_problem = avoidance.validate();
  if (avoidance_problem.rfind("firefly.", 0) == 0 || avoidance_problem.rfind("smoothing.", 0) == 0) {
    avoidance_problem = "avoidance." + avoidance_problem;
  }
  return avoidance_problem;
}

}  // namespace flisp::ugv

#include "components/ugv_planner/ugv_planner_params.h"

#include <cmath>
#include <sstream>

#include "components/ugv_planner/dynamic_binning.h"

namespace flisp::ugv {

namespace {

// Collects the first violation; every check is written so that NaN fails it.
class Checker {
 public:
  // lo < value <= hi (open_low) or lo <= value <= hi.
  void range(const char* field, double value, double lo, double hi, const char* unit,
             bool open_low = false) {
    if (!message_.empty()) return;
    const bool ok = (open_low ? value > lo : value >= lo) && value <= hi;
    if (ok) return;
    std::ostringstream out;
    out << field << " = " << value << " is outside " << (open_low ? "(" : "[") << lo << ", " << hi
        << "]" << (unit[0] != '\0' ? " " : "") << unit;
    message_ = out.str();
  }
  void count(const char* field, std::size_t value, std::size_t lo, std::size_t hi) {
    if (!message_.empty() || (value >= lo && value <= hi)) return;
    std::ostringstream out;
    out << field << " = " << value << " is outside [" << lo << ", " << hi << "]";
    message_ = out.str();
  }
  void require(bool ok, const std::string& message) {
    if (message_.empty() && !ok) message_ = message;
  }
  const std::string& message() const { return message_; }

 private:
  std::string message_;
};

std::string number(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

}  // namespace

std::string UgvPlannerParams::validate() const {
  Checker c;
  const InputCheckParams& in = input;
  c.count("input.min_valid_points", in.min_valid_points, 1, 100000000);
  c.range("input.min_point_range_m", in.min_point_range_m, 0.0, 10.0, "m");
  c.range("input.max_point_range_m", in.max_point_range_m, in.min_point_range_m, 100000.0, "m",
          true);
  c.range("input.plausible_median_range_min_m", in.plausible_median_range_min_m, 0.0, 100.0, "m",
          true);
  c.range("input.plausible_median_range_max_m", in.plausible_median_range_max_m,
          in.plausible_median_range_min_m, 100000.0, "m", true);
  c.range("input.specific_force_min_mps2", in.specific_force_min_mps2, 0.0, 9.8, "m/s^2", true);
  c.range("input.specific_force_max_mps2", in.specific_force_max_mps2, 9.9, 100.0, "m/s^2");
  c.range("input.max_tilt_rad", in.max_tilt_rad, 0.0, 1.5, "rad", true);

  const AttitudeParams& at = attitude;
  c.range("attitude.wall_crop_half_length_m", at.wall_crop_half_length_m, 0.0, 50.0, "m", true);
  c.range("attitude.wall_crop_min_elevation_rad", at.wall_crop_min_elevation_rad, -0.5, 1.0, "rad");
  c.count("attitude.wall_normal_samples", at.wall_normal_samples, 3, 100000);
  c.count("attitude.wall_normals_used", at.wall_normals_used, 1, at.wall_normal_samples);
  c.count("attitude.wall_min_normals", at.wall_min_normals, 1, at.wall_normal_samples);
  c.count("attitude.normal_window_radius_cells", at.normal_window_radius_cells, 1, 20);
  c.count("attitude.normal_window_step_cells", at.normal_window_step_cells, 1, 20);
  c.range("attitude.normal_max_neighbour_distance_m", at.normal_max_neighbour_distance_m, 0.0, 10.0,
          "m", true);
  c.range("attitude.normal_radius_m", at.normal_radius_m, 0.0, 10.0, "m", true);
  c.count("attitude.normal_neighbours", at.normal_neighbours, 3, 1000);
  c.range("attitude.tunnel_diameter_min_m", at.tunnel_diameter_min_m, 0.0, 1000.0, "m", true);
  c.range("attitude.tunnel_diameter_max_m", at.tunnel_diameter_max_m, at.tunnel_diameter_min_m,
          1000.0, "m", true);
  c.require(at.tunnel_diameter_m == 0.0 || (at.tunnel_diameter_m >= at.tunnel_diameter_min_m &&
                                            at.tunnel_diameter_m <= at.tunnel_diameter_max_m),
            "attitude.tunnel_diameter_m = " + number(at.tunnel_diameter_m) +
                " must be 0 (estimate) or within [attitude.tunnel_diameter_min_m, "
                "attitude.tunnel_diameter_max_m] = [" +
                number(at.tunnel_diameter_min_m) + ", " + number(at.tunnel_diameter_max_m) + "] m");
  c.range("attitude.cross_section_max_rms_m", at.cross_section_max_rms_m, 0.0, 10.0, "m", true);
  c.range("attitude.diameter_mismatch_fraction", at.diameter_mismatch_fraction, 0.0, 1.0, "", true);

  const BinningParams& b = binning;
  c.range("binning.horizon_m", b.horizon_m, 0.0, 1000.0, "m", true);
  c.range("binning.step_c1_m", b.step_c1_m, 0.0, b.horizon_m, "m", true);
  c.range("binning.step_c2_rad", b.step_c2_rad, 0.0, 3.2, "rad", true);
  c.range("binning.step_kappa", b.step_kappa, 0.0, 20.0, "", true);
  c.range("binning.step_lambda_m_per_rad3", b.step_lambda_m_per_rad3, 0.0, 1000.0, "m/rad^3");
  c.range("binning.step_c3_m", b.step_c3_m, 0.0, b.horizon_m, "m", true);
  c.range("binning.step_mu_m_per_rad", b.step_mu_m_per_rad, -1000.0, 1000.0, "m/rad");
  c.range("binning.step_min_m", b.step_min_m, 0.0, b.horizon_m, "m", true);
  if (c.message().empty()) {
    // Eq. (3) over the yaw range the wall normals can produce.
    constexpr int kSamples = 200;
    for (int i = 0; i <= kSamples; ++i) {
      const double yaw = 0.5 * M_PI * i / kSamples;
      const double step = dynamic_step_m(yaw, b);
      if (!(step >= b.step_min_m && step <= b.horizon_m)) {
        c.require(false, "binning.step_*: eq. (3) gives a step of " + number(step) +
                             " m at |yaw| = " + number(yaw) +
                             " rad; it must stay within [binning.step_min_m, "
                             "binning.horizon_m] = [" +
                             number(b.step_min_m) + ", " + number(b.horizon_m) +
                             "] m for |yaw| in [0, pi/2]");
        break;
      }
    }
  }
  c.range("binning.edge_band_half_height_m", b.edge_band_half_height_m, 0.0, 50.0, "m", true);
  c.range("binning.edge_max_jump_m", b.edge_max_jump_m, 0.0, 100.0, "m", true);

  const CurvatureFitParams& f = fit;
  c.range("fit.slope_spacing_fraction", f.slope_spacing_fraction, 0.0, 0.5, "", true);
  c.count("fit.min_edge_points", f.min_edge_points, 3, 10000);
  c.count("fit.min_slopes", f.min_slopes, 1, 10000);
  c.range("fit.curve_variance_threshold", f.curve_variance_threshold, 0.0, 100.0, "", true);
  c.range("fit.curve_degree", f.curve_degree, 2, 4, "");
  c.require(f.min_edge_points >= static_cast<std::size_t>(f.curve_degree) + 1,
            "fit.min_edge_points = " + std::to_string(f.min_edge_points) +
                " must be at least fit.curve_degree + 1 = " + std::to_string(f.curve_degree + 1));
  c.range("fit.path_horizon_m", f.path_horizon_m, 0.0, b.horizon_m, "m (at most binning.horizon_m)",
          true);
  c.range("fit.edge_separation_tolerance_fraction", f.edge_separation_tolerance_fraction, 0.0, 1.0,
          "", true);

  const OutlierParams& o = outliers;
  c.range("outliers.outlier_prior", o.outlier_prior, 0.0, 1.0, "", true);
  c.require(o.outlier_prior < 1.0,
            "outliers.outlier_prior = 1 leaves no normal points; use [0, 1)");
  c.range("outliers.sigma_normal_m", o.sigma_normal_m, 0.0, 100.0, "m", true);
  c.range("outliers.sigma_outlier_m", o.sigma_outlier_m, o.sigma_normal_m, 1000.0,
          "m (above outliers.sigma_normal_m)", true);
  c.range("outliers.posterior_threshold", o.posterior_threshold, 0.0, 1.0, "", true);
  c.range("outliers.min_error_m", o.min_error_m, 0.0, 100.0, "m");
  c.count("outliers.min_path_points", o.min_path_points, 5, 100000);

  if (!c.message().empty()) return c.message();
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

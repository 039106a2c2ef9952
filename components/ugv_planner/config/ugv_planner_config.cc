#include "components/ugv_planner/config/ugv_planner_config.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/errors.h"
#include "core/parameter_tree.h"
#include "core/parameters.h"

namespace flisp::ugv {

namespace {

// Ranges are checked by UgvPlannerParams::validate() (one place for the rules,
// shared with the library's own callers); these declarations name and describe.

void declare_input(core::ParameterDeclaration& d, InputCheckParams& p) {
  d.field("input.min_valid_points", p.min_valid_points,
          "fewest points with a usable range to plan at all");
  d.field("input.min_point_range_m", p.min_point_range_m,
          "returns closer than this are ignored (housing, driver zero points) [m]");
  d.field("input.max_point_range_m", p.max_point_range_m, "returns farther are ignored [m]");
  d.field("input.plausible_median_range_min_m", p.plausible_median_range_min_m,
          "a scan's median range below this means wrong units (km) [m]");
  d.field("input.plausible_median_range_max_m", p.plausible_median_range_max_m,
          "a scan's median range above this means wrong units (mm) [m]");
  d.field("input.specific_force_min_mps2", p.specific_force_min_mps2,
          "smallest accepted accelerometer magnitude [m/s^2]");
  d.field("input.specific_force_max_mps2", p.specific_force_max_mps2,
          "largest accepted accelerometer magnitude [m/s^2]");
  d.field("input.max_tilt_rad", p.max_tilt_rad,
          "largest LiDAR tilt from level the accelerometer may imply [rad]");
}

void declare_attitude(core::ParameterDeclaration& d, AttitudeParams& p) {
  d.field("attitude.wall_crop_half_length_m", p.wall_crop_half_length_m,
          "eq. (1): wall points with |x| up to this beside the sensor [m]");
  d.field("attitude.wall_crop_min_elevation_rad", p.wall_crop_min_elevation_rad,
          "eq. (1): wall points at least this far above the horizontal [rad]");
  d.field("attitude.wall_normal_samples", p.wall_normal_samples,
          "crop points at which a normal is estimated");
  d.field("attitude.wall_normals_used", p.wall_normals_used,
          "lowest-curvature normals summed into the wall normal");
  d.field("attitude.wall_min_normals", p.wall_min_normals,
          "fewer valid normals: yaw 0 and a degraded plan");
  d.field("attitude.normal_window_radius_cells", p.normal_window_radius_cells,
          "organized scans: half-size of a normal's grid window [cells]");
  d.field("attitude.normal_window_step_cells", p.normal_window_step_cells,
          "organized scans: spacing of window samples [cells]");
  d.field("attitude.normal_max_neighbour_distance_m", p.normal_max_neighbour_distance_m,
          "organized scans: window points farther from the centre are left out [m]");
  d.field("attitude.normal_radius_m", p.normal_radius_m,
          "unorganized clouds: neighbour search radius [m]");
  d.field("attitude.normal_neighbours", p.normal_neighbours,
          "unorganized clouds: nearest neighbours per normal");
  d.field("attitude.tunnel_diameter_m", p.tunnel_diameter_m,
          "tunnel diameter; 0 estimates it from the walls [m]");
  d.field("attitude.tunnel_diameter_min_m", p.tunnel_diameter_min_m,
          "an estimated diameter below this is no tunnel [m]");
  d.field("attitude.tunnel_diameter_max_m", p.tunnel_diameter_max_m,
          "an estimated diameter above this is open space [m]");
  d.field("attitude.cross_section_max_rms_m", p.cross_section_max_rms_m,
          "largest RMS distance of wall points from the cross-section circle [m]");
  d.field("attitude.cross_section_inlier_tolerance_m", p.cross_section_inlier_tolerance_m,
          "robust cross-section fit (when the plain one fails): a wall point lies within this "
          "of the circle [m]");
  d.field("attitude.cross_section_min_inlier_fraction", p.cross_section_min_inlier_fraction,
          "robust cross-section fit: the fraction of the wall crop that must lie on the circle");
  d.field("attitude.cross_section_consensus_samples", p.cross_section_consensus_samples,
          "robust cross-section fit: three-point candidate circles tried");
  d.field("attitude.diameter_mismatch_fraction", p.diameter_mismatch_fraction,
          "a configured diameter this far (fraction) from the walls' degrades the plan");
}

void declare_binning(core::ParameterDeclaration& d, BinningParams& p) {
  d.field("binning.step_c1_m", p.step_c1_m, "eq. (3): c1, the step at zero yaw [m]");
  d.field("binning.step_c2_rad", p.step_c2_rad, "eq. (3): c2, where the two pieces meet [rad]");
  d.field("binning.step_kappa", p.step_kappa, "eq. (3): kappa");
  d.field("binning.step_lambda_m_per_rad3", p.step_lambda_m_per_rad3,
          "eq. (3): lambda [m/rad^3]");
  d.field("binning.step_c3_m", p.step_c3_m, "eq. (3): c3, the step at |yaw| = c2 [m]");
  d.field("binning.step_mu_m_per_rad", p.step_mu_m_per_rad,
          "eq. (3): mu, the slope beyond c2 [m/rad]");
  d.field("binning.step_min_m", p.step_min_m, "eq. (3) may not give a smaller step [m]");
  d.field("binning.horizon_m", p.horizon_m, "eq. (4): bins cover x in [0, horizon) [m]");
  d.field("binning.edge_band_half_height_m", p.edge_band_half_height_m,
          "eq. (5): boundary points within this of the tunnel axis height [m]");
  d.field("binning.edge_max_jump_m", p.edge_max_jump_m,
          "edge continuity: a larger jump per bin stops the edge (occlusion) [m]");
}

void declare_fit(core::ParameterDeclaration& d, CurvatureFitParams& p) {
  d.field("fit.slope_spacing_fraction", p.slope_spacing_fraction,
          "eq. (6): slopes between edge points this fraction of the edge apart");
  d.field("fit.min_edge_points", p.min_edge_points, "fewest points of an edge to fit it");
  d.field("fit.min_slopes", p.min_slopes, "fewest slopes to classify an edge");
  d.field("fit.curve_variance_threshold", p.curve_variance_threshold,
          "eq. (7): tau_curve, slope variance above which the tunnel is curved");
  d.field("fit.curve_degree", p.curve_degree, "eq. (8): polynomial degree for curves");
  d.field("fit.path_horizon_m", p.path_horizon_m, "the path reaches this far [m]");
  d.field("fit.extrapolation_weight_length_m", p.extrapolation_weight_length_m,
          "an edge point inferred d from its nearest measured one weighs exp(-(d / this)^2) in the "
          "centreline [m]");
  d.field("fit.edge_separation_tolerance_fraction", p.edge_separation_tolerance_fraction,
          "edges whose separation is this far (fraction) from the diameter degrade the plan");
}

void declare_outliers(core::ParameterDeclaration& d, OutlierParams& p) {
  d.field("outliers.outlier_prior", p.outlier_prior, "eq. (10): P(S_o)");
  d.field("outliers.sigma_normal_m", p.sigma_normal_m, "eq. (11): sigma_n [m]");
  d.field("outliers.sigma_outlier_m", p.sigma_outlier_m, "eq. (12): sigma_o [m]");
  d.field("outliers.posterior_threshold", p.posterior_threshold,
          "eq. (14): theta, posterior above which a point is an outlier");
  d.field("outliers.min_error_m", p.min_error_m, "only errors above this are corrected [m]");
  d.field("outliers.min_path_points", p.min_path_points, "shorter paths are left as they are");
}

void declare_floor_projection(core::ParameterDeclaration& d, FloorProjectionParams& p) {
  d.field("floor_projection.station_spacing_m", p.station_spacing_m,
          "distance between floor-profile stations along the path [m]");
  d.field("floor_projection.band_half_width_m", p.band_half_width_m,
          "floor returns within this of the path [m]");
  d.field("floor_projection.max_floor_height_m", p.max_floor_height_m,
          "height gate at the sensor for floor candidates [m]");
  d.field("floor_projection.max_floor_grade", p.max_floor_grade,
          "the height gate rises by this per metre ahead");
  d.field("floor_projection.low_quantile", p.low_quantile,
          "per station, the quantile of candidate heights taken as the floor's bottom");
  d.field("floor_projection.floor_layer_m", p.floor_layer_m,
          "candidates within this above that bottom form the floor layer [m]");
  d.field("floor_projection.min_points_per_station", p.min_points_per_station,
          "fewer floor-layer points: the station is unobserved");
  d.field("floor_projection.min_floor_layer_fraction", p.min_floor_layer_fraction,
          "a bucket whose floor layer holds less than this fraction of its candidates is "
          "unobserved (the bottom of something standing where the floor is hidden)");
  d.field("floor_projection.smoothing_length_m", p.smoothing_length_m,
          "wavelength at which the profile smoother halves the amplitude [m]");
  d.field("floor_projection.smoothing_length_per_range", p.smoothing_length_per_range,
          "... at least this fraction of the station's range");
  d.field("floor_projection.huber_threshold_m", p.huber_threshold_m,
          "Huber threshold of the robust weights [m]");
  d.field("floor_projection.max_residual_above_m", p.max_residual_above_m,
          "stations this far above the profile are rejected (obstacles) [m]");
  d.field("floor_projection.max_residual_below_m", p.max_residual_below_m,
          "stations this far below the profile are rejected (mirror images) [m]");
  d.field("floor_projection.max_iterations", p.max_iterations, "robust iterations per phase");
  d.field("floor_projection.convergence_m", p.convergence_m,
          "a phase stops when the profile changes less than this [m]");
  d.field("floor_projection.full_confidence_points", p.full_confidence_points,
          "floor-layer points for a station's full confidence");
  d.field("floor_projection.confidence_decay_length_m", p.confidence_decay_length_m,
          "confidence decays over this distance from observed stations [m]");
  d.field("floor_projection.min_observed_stations", p.min_observed_stations,
          "fewer observed stations: no profile");
  d.field("floor_projection.min_observed_span_m", p.min_observed_span_m,
          "observed stations spanning less: no profile [m]");
  d.field("floor_projection.max_bridge_length_m", p.max_bridge_length_m,
          "a longer bridged gap or end degrades the plan [m]");
}

void declare_obstacles(core::ParameterDeclaration& d, ObstacleDetectionParams& p) {
  d.field("obstacles.lateral_half_width_m", p.lateral_half_width_m,
          "eq. (16): r, the corridor's half-width either side of the path [m]");
  d.field("obstacles.min_height_above_path_m", p.min_height_above_path_m,
          "eq. (16): z_min above the path [m]");
  d.field("obstacles.max_height_above_path_m", p.max_height_above_path_m,
          "eq. (16): z_max above the path [m]");
  d.field("obstacles.checked_fraction", p.checked_fraction,
          "only this first fraction of the path is checked (step loss at the far end)");
  d.field("obstacles.grid_cell_length_m", p.grid_cell_length_m,
          "broad-phase cell length along the path (speed only) [m]");
  d.field("obstacles.max_grid_cells", p.max_grid_cells, "broad-phase cell limit (speed only)");
  d.field("obstacles.min_point_range_m", p.min_point_range_m,
          "returns closer than this are ignored [m]");
  d.field("obstacles.min_points_to_block", p.min_points_to_block,
          "points in a segment's box that block it");
}

void declare_avoidance(core::ParameterDeclaration& d, LateralAvoidanceParams& p) {
  FireflyParams& f = p.firefly;
  d.field("avoidance.firefly.fireflies", f.fireflies, "Alg. 2: N, fireflies");
  d.field("avoidance.firefly.iterations", f.iterations, "Alg. 2: T, iterations at most");
  d.field("avoidance.firefly.alpha0", f.alpha0, "eq. (20): alpha at the first iteration");
  d.field("avoidance.firefly.alpha_decay", f.alpha_decay, "eq. (20): rho, alpha's decay per iteration");
  d.field("avoidance.firefly.random_step_fraction", f.random_step_fraction,
          "eq. (20): random step as a fraction of (y_max - y_min) (prototype 0.2)");
  d.field("avoidance.firefly.beta0", f.beta0, "eq. (20): beta_0, attractiveness");
  d.field("avoidance.firefly.gamma_per_m2", f.gamma_per_m2, "eq. (20): gamma [1/m^2]");
  d.field("avoidance.firefly.init_jitter_fraction", f.init_jitter_fraction,
          "initial positions: even spread with this fraction of jitter");
  d.field("avoidance.firefly.vehicle_width_m", f.vehicle_width_m, "eq. (17): W_v [m]");
  d.field("avoidance.firefly.safety_margin_m", f.safety_margin_m, "eq. (17): M_s [m]");
  d.field("avoidance.firefly.max_inclination", f.max_inclination,
          "eq. (18): theta_max, largest |y| / R_pipe");
  d.field("avoidance.firefly.tilt_weight", f.tilt_weight,
          "eq. (19): w_tilt at the centre (grows towards the limit: the soft barrier)");
  d.field("avoidance.firefly.centre_weight_per_m", f.centre_weight_per_m,
          "eq. (19): w_center [1/m]");
  d.field("avoidance.firefly.negative_clearance_factor", f.negative_clearance_factor,
          "eq. (19): d_obstacle is multiplied by this when negative (prototype 5)");
  d.field("avoidance.firefly.convergence_tolerance", f.convergence_tolerance,
          "Alg. 2 stops when the best brightness is this close to eq. (19)'s maximum");
  d.field("avoidance.firefly.seed", f.seed, "random seed (the same input plans the same path)");
  AvoidanceSmoothingParams& s = p.smoothing;
  d.field("avoidance.smoothing.blend_radius_points", s.blend_radius_points,
          "neighbours blended towards an avoided stretch's offset");
  d.field("avoidance.smoothing.savitzky_golay", s.savitzky_golay,
          "apply the 5-point Savitzky-Golay kernel (-3, 12, 17, 12, -3)/35");
  d.field("avoidance.smoothing.fade_points", s.fade_points,
          "the smoothing fades out over this many points after the checked range");
  d.field("avoidance.vehicle_length_m", p.vehicle_length_m,
          "the path holds an offset this long around an obstacle (with the margin) [m]");
  d.field("avoidance.along_margin_m", p.along_margin_m, "margin along the path [m]");
  d.field("avoidance.cluster_merge_gap_m", p.cluster_merge_gap_m,
          "obstacles closer than this along the path are passed at one offset [m]");
  d.field("avoidance.max_rounds", p.max_rounds,
          "solve-smooth-check rounds before an obstacle counts as impassable");
}

void declare_pose_correction(core::ParameterDeclaration& d, PoseCorrectionParams& p) {
  d.field("pose_correction.yaw_shrink", p.yaw_shrink, "eq. (21): f_shrink for the yaw");
  d.field("pose_correction.roll_shrink", p.roll_shrink, "eq. (21): f_shrink for the roll");
  d.field("pose_correction.lateral_shrink", p.lateral_shrink,
          "fraction of the vehicle's offset from the path's start by which the start is "
          "moved onto the vehicle (0: the paper's start on the centreline)");
  d.field("pose_correction.entry_max_heading_rad", p.entry_max_heading_rad,
          "the steepest heading of that entry against the path [rad]");
}

void declare_path_pruning(core::ParameterDeclaration& d, PathPruningParams& p) {
  d.field("path_pruning.collinear_tolerance_m", p.collinear_tolerance_m,
          "points this close to the pruned path are removed [m]");
}

void declare_step_loss(core::ParameterDeclaration& d, StepLossParams& p) {
  d.field("step_loss.shrink_threshold_m", p.shrink_threshold_m,
          "a frame-over-frame change of the view's reach counts above this [m]");
  d.field("step_loss.min_shrink_frames", p.min_shrink_frames,
          "fewest shrinking frames before a collapse stops");
  d.field("step_loss.collapse_threshold_m", p.collapse_threshold_m,
          "accumulated shrink that stops (prototype: 40 + ln 10) [m]");
  d.field("step_loss.min_reach_m", p.min_reach_m, "a reach under this stops at once; 0: off [m]");
  d.field("step_loss.resume_reach_m", p.resume_reach_m, "a stop clears at this reach ... [m]");
  d.field("step_loss.resume_frames", p.resume_frames, "... held for this many frames");
}

}  // namespace

void declare_ugv_planner_params(core::ParameterDeclaration& d, UgvPlannerParams& params) {
  declare_input(d, params.input);
  declare_attitude(d, params.attitude);
  declare_binning(d, params.binning);
  declare_fit(d, params.fit);
  declare_outliers(d, params.outliers);
  declare_floor_projection(d, params.floor_projection);
  declare_obstacles(d, params.obstacles);
  declare_avoidance(d, params.avoidance);
  declare_pose_correction(d, params.pose_correction);
  declare_path_pruning(d, params.path_pruning);
  declare_step_loss(d, params.step_loss);
}

UgvPlannerParams load_ugv_planner_params(const std::string& yaml_path) {
  std::error_code error;
  if (std::filesystem::is_directory(yaml_path, error)) {
    throw core::ConfigError({yaml_path, 0, 0}, "cannot read the parameter file (it is a directory)");
  }
  std::ifstream in(yaml_path);
  if (!in) {
    throw core::ConfigError({yaml_path, 0, 0}, std::string("cannot read the parameter file (") +
                                                   std::strerror(errno) + ")");
  }
  std::ostringstream text;
  text << in.rdbuf();
  const core::ParameterTree tree = core::ParameterTree::parse(text.str(), yaml_path);
  return core::read_parameters<UgvPlannerConfig>(&tree, "UGV planner parameters").planner;
}

}  // namespace flisp::ugv

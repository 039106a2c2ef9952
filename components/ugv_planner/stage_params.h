// Parameters of stages 1-5 of the FLISP UGV planner (paper section IV-A) and of
// the input checks; the whole set is UgvPlannerParams (ugv_planner_params.h).
// Defaults are the authors' prototype values (shared/reference/flisp-parameters.md)
// except where the paper and the prototype disagree, where the paper wins; the
// field comments say which. Units are in the names (_m, _rad, _mps2).
#pragma once

#include <cstddef>
#include <string>

namespace flisp::ugv {

/// Sanity limits on the raw input (cloud and accelerometer).
struct InputCheckParams {
  /// Fewest points with a range in [min_point_range_m, max_point_range_m] to plan at all.
  std::size_t min_valid_points = 500;
  /// Returns closer than this are ignored (sensor housing, driver zero points).
  double min_point_range_m = 0.3;
  /// Returns farther than this are ignored (an OS1-64 reaches about 120 m).
  double max_point_range_m = 200.0;
  /// The median range of a tunnel scan in metres lies in this interval; outside it the
  /// cloud is most likely in other units (km: ~0.01, mm: ~10 000).
  double plausible_median_range_min_m = 0.5;
  double plausible_median_range_max_m = 500.0;
  /// Accepted magnitude of the accelerometer's specific force (0.5 g to 1.5 g).
  double specific_force_min_mps2 = 4.9;
  double specific_force_max_mps2 = 14.7;
  /// Largest tilt of the LiDAR from level implied by the specific force.
  double max_tilt_rad = 0.6;
};

/// Stage 1: roll/pitch from the accelerometer, yaw from wall normals (eq. 1-2),
/// and the tunnel cross-section (diameter) from the same wall points.
struct AttitudeParams {
  /// The wall crop is the sensor's own view of the walls beside it: points of the
  /// levelled cloud with |x| <= this and an elevation above the horizontal of at
  /// least wall_crop_min_elevation_rad; its top is wherever the vertical field of
  /// view ends (no fixed z box: the prototype's z in [2, 9] m holds no points for an
  /// OS1-64 mounted 1.2 m above the floor of a 13 m tunnel). Prototype: x in [-2, 2].
  double wall_crop_half_length_m = 2.0;
  double wall_crop_min_elevation_rad = 0.0;
  /// Crop points at which a normal is estimated (the paper's "point cloud sampling").
  std::size_t wall_normal_samples = 128;
  /// Normals summed into the wall normal: the ones with the lowest surface curvature
  /// (prototype: 30).
  std::size_t wall_normals_used = 30;
  /// Fewer valid normals than this: yaw = 0 and the plan is degraded (prototype: 30).
  std::size_t wall_min_normals = 30;
  /// Organized scans: a normal's neighbourhood is the grid window of
  /// (2 * normal_window_radius_cells + 1)^2 samples, normal_window_step_cells apart.
  std::size_t normal_window_radius_cells = 3;
  std::size_t normal_window_step_cells = 2;
  /// Organized scans: window points farther than this from the centre point are left
  /// out (depth discontinuities).
  double normal_max_neighbour_distance_m = 0.6;
  /// Unorganized clouds: the normal_neighbours nearest points within normal_radius_m
  /// (prototype: k = 15).
  double normal_radius_m = 0.4;
  std::size_t normal_neighbours = 15;
  /// Tunnel diameter; 0 means estimate it from the wall crop (circle fit).
  double tunnel_diameter_m = 0.0;
  /// An estimated diameter outside this range means "not a tunnel" (open space).
  double tunnel_diameter_min_m = 2.0;
  double tunnel_diameter_max_m = 30.0;
  /// Largest RMS distance of the crop points from the fitted cross-section circle.
  double cross_section_max_rms_m = 0.15;
  /// When the plain circle fit fails its checks, a consensus (RANSAC) fit leaves out
  /// the crop points that are not wall (gate faces, people, vehicles): a point within
  /// this of a candidate circle is on it.
  double cross_section_inlier_tolerance_m = 0.1;
  /// The consensus circle is the tunnel's only with at least this fraction of the
  /// crop on it (inside a gate's opening about a quarter of the crop is tunnel wall).
  double cross_section_min_inlier_fraction = 0.15;
  /// Three-point candidates the consensus fit tries (deterministic draws).
  std::size_t cross_section_consensus_samples = 64;
  /// With a fixed tunnel_diameter_m, an estimate differing by more than this fraction
  /// degrades the plan (wrong tunnel, wrong config or wrong units).
  double diameter_mismatch_fraction = 0.2;
};

/// Stage 2: dynamic step (eq. 3), bins (eq. 4), boundary points (eq. 5).
/// Eq. (3): ds = c1 (1 - |yaw|/c2)^kappa + lambda |yaw|^3 for |yaw| <= c2, else
/// c3 + mu (|yaw| - c2). The defaults give ds(0) = 3 m like the prototype's
/// 3 / (1 + 2 |yaw|), within 5 % of it for |yaw| <= 0.35 rad and 10 % up to pi/2,
/// continuous at c2 (c3 = lambda c2^3).
struct BinningParams {
  double step_c1_m = 3.0;
  double step_c2_rad = 0.75;
  double step_kappa = 1.0;
  double step_lambda_m_per_rad3 = 3.0;
  double step_c3_m = 1.265625;
  double step_mu_m_per_rad = -0.7;
  /// validate() requires eq. (3) to stay in [step_min_m, horizon_m] for |yaw| in
  /// [0, pi/2], the range eq. (1) can give.
  double step_min_m = 0.25;
  /// Bins cover x in [0, horizon_m) of the tunnel-aligned frame (prototype: 55 m).
  double horizon_m = 55.0;
  /// Boundary points are taken in a band of this half-height around the tunnel axis
  /// height found by stage 1 (the widest chord of the cross-section), so a bin whose
  /// widest chord is not in view (near field, below the field of view) has no boundary
  /// point and is inferred by the fit instead of narrowing the corridor.
  double edge_band_half_height_m = 1.0;
  /// Edge continuity: a boundary point more than this (times the number of bins
  /// since the previous boundary point) from the previous one in y stops that edge;
  /// the rest of it is inferred by the fit (prototype: 1.0 m).
  double edge_max_jump_m = 1.0;
};

/// Stage 3: straight/curved classification (eq. 6-7) and the multi-level fit (eq. 8).
struct CurvatureFitParams {
  /// Slopes are taken between edge points delta = max(1, round(fraction * n)) apart.
  double slope_spacing_fraction = 0.1;
  /// An edge needs at least this many points and slopes to be classified and fitted.
  std::size_t min_edge_points = 5;
  std::size_t min_slopes = 3;
  /// tau_curve: slope variance above this means curved.
  double curve_variance_threshold = 0.001;
  /// Degree d of the curved-segment polynomial (prototype: 2). Solved by QR, without
  /// the prototype's unexplained 1.2 gain on the prediction.
  int curve_degree = 2;
  /// The boundaries (and so the path) are extended at the bin step to this x
  /// (paper: 50 m planning horizon). At most BinningParams::horizon_m.
  double path_horizon_m = 50.0;
  /// An edge point inferred d metres from the edge's nearest measured point weighs
  /// exp(-(d / this)^2) in the centreline (stage 4) against the other edge: past the
  /// inner wall's tangent point in a bend the outer wall, still in view, carries it.
  double extrapolation_weight_length_m = 6.0;
  /// Fitted boundaries whose mean separation differs from the tunnel diameter by more
  /// than this fraction degrade the plan.
  double edge_separation_tolerance_fraction = 0.25;
};

/// Stage 5: Bayesian outlier detection and correction (eq. 10-14, Algorithm 1).
struct OutlierParams {
  double outlier_prior = 0.2;        ///< P(S_o)
  double sigma_normal_m = 0.1;       ///< sigma_n
  double sigma_outlier_m = 0.5;      ///< sigma_o
  double posterior_threshold = 0.3;  ///< theta: P(S_o | eps) above this is an outlier
  /// Only errors |eps| above this are corrected (prototype: 0.05 m; with the default
  /// sigmas and prior the posterior passes 0.3 only above about 0.21 m anyway). The
  /// correction moves a point by |eps|, so this also covers the prototype's "errors
  /// under 0.01 m are skipped" and "corrections under 0.03 m are dropped".
  double min_error_m = 0.05;
  /// Shorter paths are left as they are (prototype: 10 points).
  std::size_t min_path_points = 10;
};

}  // namespace flisp::ugv

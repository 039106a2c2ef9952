// Stage 6 of the FLISP UGV planner: the corrected 2D centreline projected onto the
// tunnel floor by fitting the floor's elevation profile along the whole path from the
// 3D point cloud (paper section IV-A, "Path Robustification and Refinement", the text
// after Alg. 1 that yields P_fit; Fig. 8). Replaces the prototype's single line fitted
// to the lowest z per 0.5 m bucket for x in [-5, -3] m.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "components/ugv_planner/cloud_view.h"
#include "components/ugv_planner/stage_params.h"

namespace flisp::ugv {

/// Parameters of the floor projection. Lengths in metres, along-path distance s from
/// the first path point.
struct FloorProjectionParams {
  /// Distance between profile stations along the path; each station's bucket spans
  /// +- half of it (the prototype's 0.5 m buckets).
  double station_spacing_m = 0.5;
  /// Floor returns are taken within this perpendicular distance of the path.
  double band_half_width_m = 0.6;
  /// Floor candidates lie at or below max_floor_height_m + max_floor_grade * x in the
  /// path's frame (keeps the roof and high clutter out of buckets without floor while
  /// allowing an uphill floor ahead).
  double max_floor_height_m = 0.0;
  double max_floor_grade = 0.1;
  /// Per bucket: z_low = this quantile of the candidates' z (0 = the lowest) ...
  double low_quantile = 0.05;
  /// ... and the station's floor height is the mean z of the candidates within
  /// floor_layer_m above z_low (rejects people and objects standing on the floor).
  double floor_layer_m = 0.05;
  /// A bucket with fewer points in its floor layer is unobserved (bridged).
  std::size_t min_points_per_station = 1;
  /// ... as is one whose floor layer holds less than this fraction of its candidates:
  /// the floor is a surface seen from above and fills its layer, while where the
  /// floor itself is hidden (beside the vehicle, behind a person) the lowest layer is
  /// the bottom of what stands there, a few of the points on its vertical side.
  double min_floor_layer_fraction = 0.2;
  /// Smoothing of the profile: the wavelength, in metres, at which the smoother passes
  /// half the amplitude; lambda = (smoothing_length_m / (2 pi station_spacing_m))^4.
  double smoothing_length_m = 4.0;
  /// ... at least this fraction of the station's range from the LiDAR: the floor's
  /// returns thin out with range (an OS1-64 1.2 m up sees floor rings about
  /// 0.0091 x^2 / 1.2 m apart), so far stations are smoothed over several rings.
  double smoothing_length_per_range = 0.3;
  /// Huber threshold of the IRLS weights (about three times the stations' noise).
  double huber_threshold_m = 0.03;
  /// After the Huber iterations, stations this far above / below the profile get
  /// weight 0: an obstacle standing on the floor / a mirror image in water.
  double max_residual_above_m = 0.1;
  double max_residual_below_m = 0.3;
  /// IRLS iterations per phase (Huber, then Huber with rejection), and the largest
  /// change of the profile, in metres, at which a phase stops early.
  std::size_t max_iterations = 10;
  double convergence_m = 1e-4;
  /// A station with this many floor-layer points and weight 1 has confidence 1 ...
  std::size_t full_confidence_points = 10;
  /// ... and confidence decays as exp(-d / confidence_decay_length_m) with the distance
  /// d from observed stations (bridged gaps and the ends).
  double confidence_decay_length_m = 5.0;
  /// Fewer observed (weight > 0) stations, or an observed span shorter than this:
  /// too_little_floor, no profile.
  std::size_t min_observed_stations = 4;
  double min_observed_span_m = 2.0;
  /// A bridged gap (or an extrapolated end) longer than this makes the profile sparse.
  double max_bridge_length_m = 15.0;

  /// "" when every field is in range, else e.g. "floor_projection.station_spacing_m =
  /// -1 is outside (0, 10] m". NaN never passes.
  std::string validate() const;
};

enum class FloorProjectionStatus {
  ok,                ///< a profile from enough floor returns along the path
  sparse,            ///< a profile, but a bridged gap or end exceeds max_bridge_length_m
  too_little_floor,  ///< no profile: too few stations see the floor (reason says how many)
  invalid_input      ///< no profile: bad path, cloud or parameters (reason says which)
};
const char* to_string(FloorProjectionStatus status);

/// One station of the profile, s_m along the path.
struct FloorStation {
  double s_m = 0.0;
  double x_m = 0.0;  ///< the path's point at s_m
  double y_m = 0.0;
  double z_m = 0.0;  ///< the fitted floor height (NaN without a profile)
  /// The bucket's floor-layer mean z and its mean along-path position, where the
  /// fit compares it with the profile (NaN when unobserved), and its point count.
  double measured_z_m = 0.0;
  double measured_s_m = 0.0;
  std::size_t floor_points = 0;
  bool observed = false;  ///< enough floor-layer points
  double weight = 0.0;    ///< final IRLS weight; 0 when unobserved or rejected
  double confidence = 0.0;  ///< in [0, 1], see FloorProjectionParams
};

struct FloorProfile {
  FloorProjectionStatus status = FloorProjectionStatus::invalid_input;
  std::string reason;  ///< a one-line summary for ok, else what is wrong, with values
  std::vector<FloorStation> stations;
  /// The input path on the floor: (x, y) as given, z from the profile; same frame as
  /// the path. Empty unless status is ok or sparse.
  std::vector<Eigen::Vector3d> path_m;
  std::size_t observed_stations = 0;  ///< with weight > 0
  std::size_t rejected_stations = 0;  ///< observed but weight 0 (obstacles, mirrors)
  double longest_bridge_m = 0.0;      ///< longest gap or end without observed station
  double longest_bridge_start_s_m = 0.0;

  bool has_profile() const {
    return status == FloorProjectionStatus::ok || status == FloorProjectionStatus::sparse;
  }
  /// The floor height at along-path distance s (linear between stations, the end
  /// stations' slope beyond). Precondition: has_profile().
  double height_at_s_m(double s_m) const;
};

/// Projects a 2D path onto the floor.
///
/// `path`: points (x, y) in the frame given by `frame_from_lidar` applied to the cloud
/// (the aligned frame of stages 2-5: pass the stage-1 q_d; identity for the LiDAR
/// frame), ordered away from the vehicle with strictly increasing x. `limits`: the
/// accepted point ranges (input.min_point_range_m, max_point_range_m).
///
/// Method: stations every station_spacing_m of arc length s. A cloud point counts
/// for the station whose bucket holds its projection onto the path if it lies within
/// band_half_width_m of the path, between the first and last path point in x, and
/// below the height gate. Per bucket m_i = mean z of the candidates within floor_layer_m
/// above the low_quantile of their z, at their mean along-path position s_i. The
/// profile z (linear between stations) minimises
///   sum_i w_i (z(s_i) - m_i)^2 + sum_i lambda_i (z_{i-1} - 2 z_i + z_{i+1})^2,
/// lambda_i = (L_i / (2 pi station_spacing_m))^4, L_i = max(smoothing_length_m,
/// smoothing_length_per_range * range of station i)
/// (a Whittaker smoother: a discrete smoothing spline), w_i = 0 for unobserved
/// stations, so gaps (water, blind spot, shadows behind people) are bridged by the
/// spline and the ends extrapolated linearly. The weights are IRLS Huber weights
/// min(1, huber_threshold_m / |r_i|), r_i = m_i - z(s_i), then, in a second phase,
/// 0 beyond max_residual_above_m / max_residual_below_m. Cost O(points + stations).
///
/// Never throws: bad input gives status invalid_input with the reason.
/// @see paper section IV-A, "Path Robustification and Refinement" (P_fit, Fig. 8).
FloorProfile project_path_onto_floor(const CloudView& cloud,
                                     const Eigen::Quaterniond& frame_from_lidar,
                                     const std::vector<Eigen::Vector2d>& path,
                                     const FloorProjectionParams& params,
                                     const InputCheckParams& limits);

}  // namespace flisp::ugv

// Parameters of the FLISP UAV planner (paper section IV-B), one group per stage.
// Defaults are the authors' values (shared/reference/flisp-parameters.md, "UAV
// planner") where they exist; the rest are ours, and docs/uav_planner.md says
// why. Units are in the names. In config files every group is a YAML mapping.
#pragma once

#include <cstddef>
#include <string>

namespace flisp::uav {

/// The reference paths of eq. (25): P_lowest, P_h and the communication sphere.
struct ReferenceParams {
  /// The UGV path is resampled at this spacing; one UAV waypoint per sample.
  double waypoint_spacing_m = 1.0;
  /// P_lowest: the UGV path lifted by this along the up direction (prototype 3.5 m).
  double lowest_height_m = 3.5;
  /// P_h: the desired altitude above the floor (prototype: floor + 5 m).
  double desired_height_m = 5.0;
  /// r of eq. (25): the communication sphere around each P_lowest point (prototype 2.5 m).
  double comm_radius_m = 2.5;
};

/// Obstacle clearance, eq. (28)-(30).
struct SafetyParams {
  /// r_safe of eq. (28): no UAV segment may pass closer to a cloud point (prototype 0.8 m).
  double r_safe_m = 0.8;
  /// r of eq. (30): radius of the cylindrical corridor in which J1 penalises points.
  double corridor_radius_m = 1.2;
  /// The UAV never flies lower than this above the floor (the UGV, people below).
  double min_flight_height_m = 2.5;
  /// When only the far part of the path breaks a constraint (r_safe, the sphere,
  /// the height), the path is cut before the first waypoint that does, if at
  /// least this much of it is left (our deviation, docs/uav_planner.md "Safe
  /// prefix"); a shorter safe part blocks, so that a UAV at an obstacle holds.
  double min_prefix_m = 5.0;
};

/// Dynamic-sampling optimisation, eq. (26)-(35).
struct OptimizerParams {
  double alpha = 100.0;  ///< weight of J1, safety
  double beta = 1.0;     ///< weight of J2, smoothness
  double eta = 0.5;      ///< weight of J3, progress (a reward: subtracted)
  double delta = 1.0;    ///< weight of J4, height consistency
  /// Angles theta_k = 2 pi k / polar_samples of eq. (26).
  std::size_t polar_samples = 8;
  /// r_sp of eq. (26) in the first iteration; each further iteration multiplies it
  /// by sample_radius_shrink until it falls below min_sample_radius_m.
  double initial_sample_radius_m = 1.0;
  double sample_radius_shrink = 0.5;
  double min_sample_radius_m = 0.1;
  /// Sweeps over the waypoints at most (one sweep per sample radius at least).
  std::size_t max_iterations = 8;
};

/// Sluice gates: the "dive and recovery" manoeuvre.
struct GateParams {
  /// A corridor point this high above the floor or higher, and below the desired
  /// path plus r_safe, is a lintel to pass under (lower ones are obstacles to pass
  /// beside, as people are). At least min_flight_height_m + r_safe_m + dive_margin_m,
  /// so that the UAV fits under any lintel.
  double lintel_min_height_m = 3.4;
  /// Extra clearance below the lintel on top of r_safe (range noise).
  double dive_margin_m = 0.1;
  /// The dive altitude holds this far before the first and after the last lintel
  /// point seen (the back of a gate is hidden from the LiDAR).
  double hold_m = 1.5;
  /// Largest climb or descent per metre along the path while diving and recovering.
  double max_climb_slope = 0.5;
};

struct UavPlannerParams {
  ReferenceParams reference;
  SafetyParams safety;
  OptimizerParams optimizer;
  GateParams gate;

  /// "" when every field is in range and the fields agree, else a message naming
  /// the field, its value and what is allowed, e.g.
  /// "safety.r_safe_m = -1 is outside (0, 10] m". NaN is never allowed.
  std::string validate() const;
};

}  // namespace flisp::uav

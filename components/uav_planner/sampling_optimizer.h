// Dynamic-sampling iterative path optimisation, eq. (26)-(35) (paper IV-B). For
// each waypoint, candidates on the polar ring of eq. (26) around it; the one of
// least cost J (eq. (27), cost_terms.h) replaces it (eq. (34)); the ring shrinks
// when a sweep improves nothing; the path is the sequence of the best points
// (eq. (35)). Constraints kept by every candidate: within the communication
// sphere of eq. (25) and at the waypoint's station and height (see below).
#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "components/uav_planner/reference_paths.h"
#include "components/uav_planner/segment_neighbours.h"
#include "components/uav_planner/uav_planner_params.h"

namespace flisp::uav {

struct OptimizerReport {
  std::size_t sweeps = 0;       ///< passes over the waypoints
  std::size_t moves = 0;        ///< candidates that replaced a waypoint
  /// Candidates whose cost was computed (a waypoint whose neighbourhood did not
  /// change since it was last scored at the same radius is not scored again).
  std::size_t evaluations = 0;
  /// The least distance from any segment to a corridor point after optimising
  /// (+infinity when no point is near any segment).
  double min_clearance_m = 0.0;
};

/// The candidates of eq. (26) for one waypoint: zeta_0 + r_sp (cos t_k, sin t_k, 0)
/// in the horizontal plane (tangent, lateral), t_k = 2 pi k / samples, projected
/// onto the waypoint's cross-section plane (the along-path part removed), so each
/// waypoint keeps its station. Returns the lateral offsets r_sp sin t_k.
void polar_candidate_offsets(double sample_radius_m, std::size_t samples, std::vector<double>& out);

/// Buffers optimise_path() reuses from one call to the next.
struct OptimizerWorkspace {
  std::vector<Eigen::Vector3d> initial;
  std::vector<double> offsets;
  std::vector<std::size_t> moved_at, scored_at;
  std::vector<double> scored_radius;
  /// Output: entry j is the distance from segment j of the optimised path to its
  /// nearest corridor point (eq. (29), +infinity when none is near), for the
  /// final check (path_check.h); OptimizerReport::min_clearance_m is their least.
  std::vector<double> segment_clearance_m;
};

/// Optimises `waypoints` (one per reference point; Gamma_initial after the gate
/// stage) in place. Safety (eq. (28)): a candidate whose adjacent segments pass
/// closer than r_safe to a point is taken only if it violates less than the
/// waypoint where it is; among the rest the least J wins.
OptimizerReport optimise_path(const ReferencePaths& reference, const SegmentNeighbours& neighbours,
                              const UavPlannerParams& params, std::vector<Eigen::Vector3d>& waypoints,
                              OptimizerWorkspace& workspace);
/// The same with buffers of its own.
OptimizerReport optimise_path(const ReferencePaths& reference, const SegmentNeighbours& neighbours,
                              const UavPlannerParams& params, std::vector<Eigen::Vector3d>& waypoints);

}  // namespace flisp::uav

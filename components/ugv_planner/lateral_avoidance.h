// Stage 8 of the FLISP UGV planner (paper section IV-A-3, "Dynamic Safety and Obstacle
// Avoidance", eq. 17-20, Algorithm 2): the floor path moved sideways past the obstacles
// that stage 7 found on it. Clusters of obstacles along the path each get a lateral
// position from the firefly search (firefly_avoidance.h) over every point standing on the
// floor across the drivable width (lateral_obstacles.h); the offsets are smoothed
// (avoidance_smoothing.h) and the points lifted onto the floor at their new offset.
// Collinear pruning (the rest of Alg. 2's last step) is path_pruning.h's, called after.
#pragma once

#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "components/ugv_planner/avoidance_smoothing.h"
#include "components/ugv_planner/cloud_view.h"
#include "components/ugv_planner/firefly_avoidance.h"
#include "components/ugv_planner/lateral_obstacles.h"
#include "components/ugv_planner/obstacle_detection.h"

namespace flisp::ugv {

struct LateralAvoidanceParams {
  FireflyParams firefly;               ///< eq. (17)-(20), W_v, M_s
  AvoidanceSmoothingParams smoothing;  ///< after the optimum
  LateralGatherParams gather;          ///< height band above the local floor
  /// A point is alongside the vehicle while |its arc length - the vehicle's| <=
  /// vehicle_length_m / 2 + along_margin_m (the "reach"); the path holds a cluster's
  /// offset from reach before its first obstacle point to reach after its last.
  double vehicle_length_m = 1.2;  ///< the paper's UGV: 1.2 x 0.8 x 1.0 m
  double along_margin_m = 0.3;    ///< M_s along the path
  /// Stage-7 obstacle points closer than this along the path are one cluster, passed at
  /// one offset; farther apart, each cluster gets its own and the path returns toward
  /// the centre between them.
  double cluster_merge_gap_m = 5.0;
  /// A stage-7 segment with at least this many points is blocked (keep it equal to
  /// ObstacleDetectionParams::min_points_to_block).
  std::size_t min_points_to_block = 1;
  /// Rounds of "solve, smooth, check the smoothed path against every gathered point"; a
  /// point the path's transitions pass too closely joins a cluster for the next round.
  std::size_t max_rounds = 4;

  double reach_m() const { return 0.5 * vehicle_length_m + along_margin_m; }
  /// "" or the first problem, naming the field (firefly.*, smoothing.*, avoidance.*),
  /// its value and the allowed range. NaN never passes.
  std::string validate() const;
};

enum class AvoidanceStatus {
  ok,            ///< every cluster passed with clearance >= W_v/2 + M_s; path moved
  no_obstacles,  ///< stage 7 found no blocked segment; path unchanged
  infeasible,    ///< some cluster cannot be passed: the planner must stop (no path)
  invalid_input  ///< bad path, up, cross-section or parameters (no path)
};
const char* to_string(AvoidanceStatus status);

/// One cluster of obstacles and how it is passed. Lateral positions: y from the tunnel
/// axis, offsets from the input path (+ left); arc lengths from path[0].
struct AvoidedCluster {
  double obstacle_start_m = 0.0;  ///< arc extent of its obstacle points
  double obstacle_end_m = 0.0;
  double stretch_start_m = 0.0;  ///< the path holds y_best here (obstacles -+ reach)
  double stretch_end_m = 0.0;
  std::size_t first_point = 0;  ///< path points moved by the full offset
  std::size_t last_point = 0;
  std::size_t obstacle_points = 0;  ///< gathered points the search saw
  /// The side it is passed on by preference: the vehicle's side of the cluster's
  /// mean position (+1 left, -1 right), when a clear position exists there; 0: the
  /// search chose freely (the vehicle right behind it, or its side blocked).
  int side = 0;
  double y_best_m = 0.0;            ///< Alg. 2's y_best, from the axis
  double offset_m = 0.0;            ///< y_best - FloorCrossSection::path_offset_from_axis_m
  double clearance_m = 0.0;         ///< min |y_best - y_obs| (true lateral clearance)
  double brightness = 0.0;          ///< eq. (19) at y_best
  std::size_t iterations = 0;       ///< Alg. 2 iterations run
  std::size_t moves = 0;
  FireflyStop stop = FireflyStop::no_interval;
  /// The firefly's y_best lacked W_v/2 + M_s of clearance (eq. 19 traded it for less
  /// tilt) while a clear position exists: the best clear position is used instead.
  bool exact_fallback = false;
  double widest_gap_y_m = 0.0;  ///< the position of largest clearance, and that clearance
  double widest_gap_clearance_m = 0.0;
};

struct LateralAvoidance {
  AvoidanceStatus status = AvoidanceStatus::invalid_input;
  std::string reason;
  /// The avoided path (input frame): each point moved by offsets_m[i] along
  /// PathFrame::lateral (horizontal, perpendicular to the path) and lifted by the floor's
  /// rise there. The input path for no_obstacles; empty for infeasible / invalid_input.
  std::vector<Eigen::Vector3d> path_m;
  std::vector<double> offsets_m;  ///< per point, m, + left
  std::vector<AvoidedCluster> clusters;
  std::size_t gathered_points = 0;  ///< points standing on the floor across the drivable width
  /// Smallest lateral clearance between the moved part of the path and a gathered point
  /// alongside it (+inf when none is alongside).
  double min_clearance_m = std::numeric_limits<double>::infinity();
  std::size_t rounds = 0;
};

/// Stage 8. `floor_path`: stage 6's path on the floor (LiDAR frame, order of travel, not
/// doubling back); `up`: the world's up in that frame; `detection`: stage 7 on the same
/// path; `section`: the cross-section (stage 1). Never throws.
/// @code
///   const LateralAvoidance avoided = avoid_obstacles(cloud, floor_path, up, obstacles,
///       {0.5 * plan.tunnel_diameter_m, 0.5 * plan.tunnel_diameter_m, 0.0}, params.avoidance);
///   if (avoided.status == AvoidanceStatus::infeasible) stop(avoided.reason);
/// @endcode
LateralAvoidance avoid_obstacles(const CloudView& cloud, const std::vector<Eigen::Vector3d>& floor_path,
                                 const Eigen::Vector3d& up, const ObstacleDetection& detection,
                                 const FloorCrossSection& section,
                                 const LateralAvoidanceParams& params);

}  // namespace flisp::ugv

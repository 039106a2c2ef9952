// The front end both baselines share: the checked, levelled LiDAR frame
// rasterized into the obstacle cells of the local window (stage "rasterization")
// and inflated into the C-space the search runs in (stage "inflation"), as in the
// paper's Fig. 23. The paper's baselines take this window from a SLAM map with
// ground-truth-aligned odometry; here it is built from the current frame alone,
// in the LiDAR's level frame (docs/baselines.md).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "components/baseline_planners/grid_geometry.h"
#include "components/baseline_planners/inflation.h"
#include "components/baseline_planners/local_map_params.h"
#include "components/baseline_planners/obstacle_raster.h"
#include "components/ugv_planner/cloud_view.h"
#include "components/ugv_planner/stage_timer.h"
#include "components/ugv_planner/ugv_planner.h"

namespace flisp::baseline {

struct LocalObstacleMap {
  GridGeometry grid;
  ObstacleRaster raster;
  InflatedGrid inflated;
  /// LiDAR to level frame (roll and pitch from the specific force, no yaw).
  Eigen::Quaterniond level_from_lidar = Eigen::Quaterniond::Identity();
  Cell start;  ///< the vehicle's cell: the LiDAR's origin

  /// Whether (x, y) of the level frame lies on the grid in an unblocked cell.
  bool free_at(double x_m, double y_m) const {
    const Cell cell = grid.cell_of(x_m, y_m);
    return grid.contains(cell) && inflated.blocked[grid.index(cell)] == 0;
  }
};

/// The window for a planner with `horizon_m`: window_behind_m behind the vehicle
/// to horizon_m + window_margin_ahead_m ahead, +-window_half_width_m across.
GridGeometry window_for(const LocalMapParams& params, double horizon_m);

/// Checks the input (as the FLISP planner's input checks), levels the cloud and
/// builds `map`, appending the "rasterization" and "inflation" timings. Returns ""
/// or the problem; `failure` is then invalid_input (cloud or specific force
/// unusable) or stopped (no floor seen ahead).
std::string build_local_map(const ugv::CloudView& cloud, const Eigen::Vector3d& specific_force_mps2,
                            const LocalMapParams& params, double horizon_m, LocalObstacleMap& map,
                            ugv::StageTimings& timings, ugv::PlanStatus& failure);

/// A path in the level frame's plane to the LiDAR frame, lifted onto the floor's
/// grade along it: z linear in the arc length, fitted (least squares) to the
/// vehicle's floor and the local floor under the points that have one. A 2D
/// planner's path on a 2D floor model: its turns, and so S, are the planar path's
/// (a grade only shortens the angles slightly).
std::vector<Eigen::Vector3d> to_lidar_frame_on_floor(const std::vector<Eigen::Vector2d>& level_xy,
                                                     const LocalObstacleMap& map);

}  // namespace flisp::baseline

// The path's height until stage 6 (floor projection, fitting the elevation profile)
// exists: a straight floor line under the centreline.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "components/ugv_planner/cloud_view.h"
#include "components/ugv_planner/ugv_planner_params.h"

namespace flisp::ugv {

/// z = height_at_origin_m + slope * x in the aligned frame.
struct FloorLine {
  bool valid = false;
  double height_at_origin_m = 0.0;
  double slope = 0.0;
  std::size_t bins_used = 0;
  std::string reason;  ///< why not valid

  double height_m(double x_m) const { return height_at_origin_m + slope * x_m; }
};

/// For each bin of the path (bin j spans [j step, (j+1) step), path[j] lies in it)
/// the lowest point below the LiDAR (z < 0) within strip_half_width_m of the path
/// (interpolated between path points); bins with at least min_points_per_bin such
/// points are fitted with a least-squares line, refitted once without the bins
/// farther than outlier_residual_m from it. Bins without floor returns (holes,
/// water, the blind spot) are bridged by the line. One bin gives a level line.
FloorLine estimate_floor_line(const CloudView& cloud, const Eigen::Quaterniond& aligned_from_lidar,
                              double step_m, const std::vector<Eigen::Vector2d>& path,
                              const FloorParams& params, const InputCheckParams& limits);

}  // namespace flisp::ugv

#include "components/baseline_planners/local_obstacle_map.h"

#include <cmath>

#include "components/ugv_planner/attitude_estimation.h"
#include "components/ugv_planner/input_checks.h"

namespace flisp::baseline {

GridGeometry window_for(const LocalMapParams& params, double horizon_m) {
  return GridGeometry::covering(-params.window_behind_m, horizon_m + params.window_margin_ahead_m,
                                -params.window_half_width_m, params.window_half_width_m,
                                params.resolution_m);
}

std::string build_local_map(const ugv::CloudView& cloud, const Eigen::Vector3d& specific_force_mps2,
                            const LocalMapParams& params, double horizon_m, LocalObstacleMap& map,
                            ugv::StageTimings& timings, ugv::PlanStatus& failure) {
  const ugv::InputCheckParams input;  // the FLISP planner's defaults
  {
    ugv::ScopedStageTimer timer(timings, "rasterization");
    failure = ugv::PlanStatus::invalid_input;
    const ugv::CloudSummary summary = ugv::summarize_cloud(cloud, input);
    if (std::string problem = ugv::check_cloud(cloud, summary, input); !problem.empty()) {
      return "cloud: " + problem;
    }
    if (std::string problem = ugv::check_specific_force(specific_force_mps2, input);
        !problem.empty()) {
      return "specific force: " + problem;
    }
    map.level_from_lidar =
        ugv::roll_pitch_from_specific_force(specific_force_mps2).level_from_lidar;
    map.grid = window_for(params, horizon_m);
    map.start = map.grid.cell_of(0.0, 0.0);
    failure = ugv::PlanStatus::stopped;
    if (std::string problem =
            rasterize_obstacles(cloud, map.level_from_lidar.toRotationMatrix().cast<float>(),
                                map.grid, params, input, map.raster);
        !problem.empty()) {
      return problem;
    }
  }
  {
    ugv::ScopedStageTimer timer(timings, "inflation");
    map.inflated = inflate_obstacles(map.raster.occupied, map.grid, params.inflation_radius_m);
  }
  return "";
}

std::vector<Eigen::Vector3d> to_lidar_frame_on_floor(const std::vector<Eigen::Vector2d>& level_xy,
                                                     const LocalObstacleMap& map) {
  // z = a + b s over the arc length s, least squares through the vehicle's floor at
  // s = 0 and the local floor under every path point that has one.
  std::vector<double> arc(level_xy.size(), 0.0);
  for (std::size_t i = 1; i < level_xy.size(); ++i) {
    arc[i] = arc[i - 1] + (level_xy[i] - level_xy[i - 1]).norm();
  }
  double n = 1.0, sum_s = 0.0, sum_z = map.raster.vehicle_floor_z_m, sum_ss = 0.0, sum_sz = 0.0;
  for (std::size_t i = 0; i < level_xy.size(); ++i) {
    const double z = map.raster.floor.at(level_xy[i].x(), level_xy[i].y());
    if (!std::isfinite(z)) continue;
    n += 1.0;
    sum_s += arc[i];
    sum_z += z;
    sum_ss += arc[i] * arc[i];
    sum_sz += arc[i] * z;
  }
  const double spread = n * sum_ss - sum_s * sum_s;
  const double grade = spread > 1e-9 ? (n * sum_sz - sum_s * sum_z) / spread : 0.0;
  const double at_vehicle = (sum_z - grade * sum_s) / n;

  const Eigen::Quaterniond lidar_from_level = map.level_from_lidar.inverse();
  std::vector<Eigen::Vector3d> path;
  path.reserve(level_xy.size());
  for (std::size_t i = 0; i < level_xy.size(); ++i) {
    path.push_back(lidar_from_level *
                   Eigen::Vector3d(level_xy[i].x(), level_xy[i].y(), at_vehicle + grade * arc[i]));
  }
  return path;
}

}  // namespace flisp::baseline

#include "components/baseline_planners/baseline_frame.h"

#include <string>

namespace flisp::baseline {

bool map_frame(const ugv::CloudView& cloud, const Eigen::Vector3d& specific_force_mps2,
               const LocalMapParams& params, double horizon_m, LocalObstacleMap& map,
               BaselinePlan& plan) {
  if (std::string problem = build_local_map(cloud, specific_force_mps2, params, horizon_m, map,
                                            plan.timings, plan.status);
      !problem.empty()) {
    plan.reason = problem;
    return false;
  }
  plan.obstacle_points = map.raster.obstacle_points;
  plan.obstacle_cells = map.raster.obstacle_cells;
  plan.unseen_cells = map.raster.unseen_cells;
  plan.blocked_cells = map.inflated.blocked_cells;
  return true;
}

std::optional<GoalChoice> goal_of_frame(const LocalObstacleMap& map, double horizon_m,
                                        double inflation_radius_m, BaselinePlan& plan) {
  GoalChoice goal = choose_goal(map.grid, map.inflated, map.start, horizon_m, inflation_radius_m);
  if (!goal.found) {
    plan.status = ugv::PlanStatus::stopped;
    plan.reason = goal.reason;
    return std::nullopt;
  }
  plan.goal_m =
      to_lidar_frame_on_floor({Eigen::Vector2d::Zero(), map.grid.centre(goal.goal)}, map).back();
  return goal;
}

}  // namespace flisp::baseline

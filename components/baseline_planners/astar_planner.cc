#include "components/baseline_planners/astar_planner.h"

#include <sstream>

#include "components/baseline_planners/goal_selection.h"
#include "components/baseline_planners/grid_astar.h"
#include "components/baseline_planners/local_obstacle_map.h"
#include "components/path_metrics/path_metrics.h"
#include "components/ugv_planner/param_check.h"

namespace flisp::baseline {

std::string AstarPlannerParams::validate() const {
  if (std::string problem = map.validate(); !problem.empty()) return problem;
  ugv::ParamCheck check("");
  check.range("horizon_m", horizon_m, 0.0, 500.0, "m", ugv::ParamCheck::open_low);
  if (!check.ok()) return check.message();
  const double cells = static_cast<double>(window_for(map, horizon_m).size());
  check.require(cells <= kMaxGridCells,
                "the window of horizon_m = " + ugv::ParamCheck::number(horizon_m) +
                    " m at map.resolution_m = " + ugv::ParamCheck::number(map.resolution_m) +
                    " m has " + ugv::ParamCheck::number(cells) + " cells, more than " +
                    ugv::ParamCheck::number(kMaxGridCells));
  return check.message();
}

namespace {

// The path's points in the level plane (z = 0), for S and the length.
std::vector<Eigen::Vector3d> planar(const std::vector<Eigen::Vector2d>& xy) {
  std::vector<Eigen::Vector3d> points;
  points.reserve(xy.size());
  for (const Eigen::Vector2d& p : xy) points.emplace_back(p.x(), p.y(), 0.0);
  return points;
}

void plan_on_map(const LocalObstacleMap& map, const AstarPlannerParams& params,
                 BaselinePlan& plan) {
  const GoalChoice goal = choose_goal(map.grid, map.inflated, map.start, params.horizon_m,
                                      params.map.inflation_radius_m);
  if (!goal.found) {
    plan.status = ugv::PlanStatus::stopped;
    plan.reason = goal.reason;
    return;
  }
  plan.goal_m =
      to_lidar_frame_on_floor({Eigen::Vector2d::Zero(), map.grid.centre(goal.goal)}, map).back();
  const GridPath path = astar_8_connected(map.grid, map.inflated.blocked, map.start, goal.goal);
  plan.search_effort = path.expanded;
  if (!path.found) {  // the flood fill reached the goal, so A* must: a defect
    plan.status = ugv::PlanStatus::stopped;
    plan.reason = "A* found no path to a goal the flood fill reached";
    return;
  }
  std::vector<Eigen::Vector2d> xy;
  for (const Cell& cell : turning_cells(path.cells)) xy.push_back(map.grid.centre(cell));
  const std::vector<Eigen::Vector3d> level = planar(xy);
  plan.smoothness_rad = metrics::path_smoothness(level);
  plan.length_m = metrics::path_length(level);
  plan.path_m = to_lidar_frame_on_floor(xy, map);
  plan.status = ugv::PlanStatus::ok;
  std::ostringstream reason;
  reason << "A*: " << plan.length_m << " m to the goal " << goal.goal_distance_m
         << " m away (clearance " << goal.goal_clearance_m << " m), S = " << plan.smoothness_rad
         << " rad, " << path.expanded << " cells expanded";
  plan.reason = reason.str();
}

// Every stage after the parameter check; returns with plan.status and reason set.
void plan_frame(const ugv::CloudView& cloud, const Eigen::Vector3d& specific_force_mps2,
                const AstarPlannerParams& params, BaselinePlan& plan) {
  if (std::string problem = params.validate(); !problem.empty()) {
    plan.reason = "parameters: " + problem;
    return;
  }
  LocalObstacleMap map;
  if (std::string problem = build_local_map(cloud, specific_force_mps2, params.map,
                                            params.horizon_m, map, plan.timings, plan.status);
      !problem.empty()) {
    plan.reason = problem;
    return;
  }
  plan.obstacle_points = map.raster.obstacle_points;
  plan.obstacle_cells = map.raster.obstacle_cells;
  plan.unseen_cells = map.raster.unseen_cells;
  plan.blocked_cells = map.inflated.blocked_cells;
  ugv::ScopedStageTimer search(plan.timings, "search");
  plan_on_map(map, params, plan);
}

}  // namespace

BaselinePlan plan_astar(const ugv::CloudView& cloud, const Eigen::Vector3d& specific_force_mps2,
                        const AstarPlannerParams& params) {
  BaselinePlan plan;
  {
    ugv::ScopedStageTimer total(plan.timings, "total");
    plan_frame(cloud, specific_force_mps2, params, plan);
  }
  return plan;
}

}  // namespace flisp::baseline

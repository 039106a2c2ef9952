#include "components/baseline_planners/astar_planner.h"

#include <sstream>

#include "components/baseline_planners/baseline_frame.h"
#include "components/baseline_planners/grid_astar.h"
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

void plan_on_map(const LocalObstacleMap& map, const GoalChoice& goal,
                 BaselinePlan& plan) {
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
  if (!map_frame(cloud, specific_force_mps2, params.map, params.horizon_m, map, plan)) return;
  ugv::ScopedStageTimer search(plan.timings, "search");
  const std::optional<GoalChoice> goal =
      goal_of_frame(map, params.horizon_m, params.map.inflation_radius_m, plan);
  if (goal) plan_on_map(map, *goal, plan);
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

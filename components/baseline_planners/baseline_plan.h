// What a baseline planner (Method II, Informed RRT*; Method III, grid A*; paper
// section VI) made of one LiDAR frame: the same statuses as the FLISP planner's
// UgvPlan, the path in the same frame, and the time per stage (Fig. 23).
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "components/ugv_planner/stage_timer.h"
#include "components/ugv_planner/ugv_planner.h"

namespace flisp::baseline {

struct BaselinePlan {
  /// ok: a path to the goal; degraded: a path, short of the planner's own success
  /// criterion (the reason says which); stopped: the input is sound but there is no
  /// path ("blocked: ..."); invalid_input: cloud, specific force or parameters unusable.
  ugv::PlanStatus status = ugv::PlanStatus::invalid_input;
  std::string reason;
  /// LiDAR frame (x forward, y left, z up), metres, on the local floor, from the
  /// vehicle to the goal. Empty unless ok or degraded.
  std::vector<Eigen::Vector3d> path_m;
  /// The goal (goal_selection.h), LiDAR frame, on the local floor; NaN when none.
  Eigen::Vector3d goal_m = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  /// The path's smoothness S and length (section VI-A) in the level plane.
  double smoothness_rad = 0.0;
  double length_m = 0.0;
  /// What the map held: obstacle points, their cells, the cells no beam passed
  /// over, and the cells blocked after inflation (all three inflated).
  std::size_t obstacle_points = 0;
  std::size_t obstacle_cells = 0;
  std::size_t unseen_cells = 0;
  std::size_t blocked_cells = 0;
  /// Search effort: cells expanded (A*) or iterations (Informed RRT*).
  std::size_t search_effort = 0;
  /// "rasterization" (input checks, levelling, obstacle cells), "inflation",
  /// "search" (goal choice and the search) and "total", in milliseconds.
  ugv::StageTimings timings;
};

}  // namespace flisp::baseline

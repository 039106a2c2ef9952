#include "components/baseline_planners/component/baseline_params_declaration.h"

#include "core/parameters.h"

namespace flisp::baseline {

void declare_local_map_params(core::ParameterDeclaration& d, LocalMapParams& p) {
  d.field("map.resolution_m", p.resolution_m, "occupancy grid cell size (Table III: 0.1) [m]");
  d.field("map.inflation_radius_m", p.inflation_radius_m,
          "cells this close to an obstacle cell are blocked (Table III: 0.7) [m]");
  d.field("map.window_behind_m", p.window_behind_m, "grid reach behind the vehicle [m]");
  d.field("map.window_margin_ahead_m", p.window_margin_ahead_m,
          "grid reach ahead beyond the horizon [m]");
  d.field("map.window_half_width_m", p.window_half_width_m, "grid reach to either side [m]");
  d.field("map.min_obstacle_height_m", p.min_obstacle_height_m,
          "obstacle points stand at least this high above the local floor [m]");
  d.field("map.max_obstacle_height_m", p.max_obstacle_height_m,
          "... and at most this high (vehicle height and margin) [m]");
  d.field("map.floor_window_m", p.floor_window_m,
          "the local floor is the lowest point within this horizontal distance [m]");
  d.field("map.floor_cell_m", p.floor_cell_m, "cell size of the local floor's grid [m]");
  d.field("map.max_floor_rise_m", p.max_floor_rise_m,
          "points this far (up to the vehicle's height more) above their cross-section's "
          "lowest return are on a side too steep to drive [m]");
  d.field("map.cross_section_strip_m", p.cross_section_strip_m,
          "length along x of the cross-section strips [m]");
  d.field("map.visibility_bin_rad", p.visibility_bin_rad,
          "azimuth bins of the seen-cell test, no finer than the LiDAR's columns [rad]");
  d.field("map.vehicle_floor_length_m", p.vehicle_floor_length_m,
          "the vehicle's floor is estimated from points up to this far ahead [m]");
  d.field("map.vehicle_floor_half_width_m", p.vehicle_floor_half_width_m,
          "... and this close to its heading [m]");
  d.field("map.vehicle_floor_min_points", p.vehicle_floor_min_points,
          "fewer such points: no floor ahead, the frame is not planned on");
}

void declare_astar_params(core::ParameterDeclaration& d, AstarPlannerParams& p) {
  d.field("horizon_m", p.horizon_m, "distance of the goal from the vehicle (Table III: 30) [m]");
  declare_local_map_params(d, p.map);
}

void declare_rrt_params(core::ParameterDeclaration& d, RrtPlannerParams& p) {
  d.field("horizon_m", p.horizon_m, "distance of the goal from the vehicle (Table III: 25) [m]");
  d.field("max_planning_time_s", p.max_planning_time_s,
          "search time budget per frame (Table III: 8) [s]");
  d.field("smoothness_threshold_rad", p.smoothness_threshold_rad,
          "the first solution with S below this ends the search (Table III: 10) [rad]");
  d.field("range_m", p.range_m, "RRT* steering range: longest edge per iteration [m]");
  d.field("goal_tolerance_m", p.goal_tolerance_m, "the goal is reached within this distance [m]");
  d.field("goal_bias", p.goal_bias, "fraction of samples drawn at the goal");
  d.field("seed", p.seed, "seed of the sample generator, the same every frame");
  declare_local_map_params(d, p.map);
}

}  // namespace flisp::baseline

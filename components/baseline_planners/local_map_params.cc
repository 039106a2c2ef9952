#include "components/baseline_planners/local_map_params.h"

#include "components/ugv_planner/param_check.h"

namespace flisp::baseline {

std::string LocalMapParams::validate() const {
  ugv::ParamCheck check("map");
  check.range("resolution_m", resolution_m, 0.01, 1.0, "m");
  check.range("inflation_radius_m", inflation_radius_m, 0.0, 10.0, "m");
  check.range("window_behind_m", window_behind_m, 0.0, 100.0, "m");
  check.range("window_margin_ahead_m", window_margin_ahead_m, 0.0, 100.0, "m");
  check.range("window_half_width_m", window_half_width_m, 0.0, 100.0, "m",
              ugv::ParamCheck::open_low);
  check.range("min_obstacle_height_m", min_obstacle_height_m, 0.0, 10.0, "m",
              ugv::ParamCheck::open_low);
  check.interval(
      max_obstacle_height_m > min_obstacle_height_m && max_obstacle_height_m <= 20.0,
      "max_obstacle_height_m", max_obstacle_height_m,
      "(min_obstacle_height_m = " + ugv::ParamCheck::number(min_obstacle_height_m) + ", 20]", "m");
  check.range("floor_window_m", floor_window_m, 0.0, 10.0, "m", ugv::ParamCheck::open_low);
  check.range("floor_cell_m", floor_cell_m, 0.01, 5.0, "m");
  check.range("max_floor_rise_m", max_floor_rise_m, 0.0, 10.0, "m", ugv::ParamCheck::open_low);
  check.range("cross_section_strip_m", cross_section_strip_m, 0.01, 100.0, "m");
  check.range("visibility_bin_rad", visibility_bin_rad, 0.0001, 0.5, "rad");
  check.range("vehicle_floor_length_m", vehicle_floor_length_m, 0.0, 200.0, "m",
              ugv::ParamCheck::open_low);
  check.range("vehicle_floor_half_width_m", vehicle_floor_half_width_m, 0.0, 50.0, "m",
              ugv::ParamCheck::open_low);
  check.count("vehicle_floor_min_points", vehicle_floor_min_points, 1, 1000000);
  return check.message();
}

}  // namespace flisp::baseline

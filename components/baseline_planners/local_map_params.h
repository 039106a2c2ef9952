// Parameters of the local obstacle map both baselines plan on (paper section VI,
// Table III: grid resolution 0.1 m, inflation radius 0.7 m; UGV 1.2 x 0.8 x 1.0 m).
#pragma once

#include <cstddef>
#include <string>

namespace flisp::baseline {

struct LocalMapParams {
  /// Cell size of the occupancy grid [m] (Table III, Method III: 0.1 m).
  double resolution_m = 0.1;
  /// Cells closer than this to an obstacle cell are blocked: the C-space of a
  /// vehicle treated as a disc (Table III: 0.7 m; half the 1.2 m length plus 0.1 m).
  double inflation_radius_m = 0.7;

  /// The window around the vehicle: from window_behind_m behind it to the planner's
  /// horizon plus window_margin_ahead_m ahead, window_half_width_m to either side.
  double window_behind_m = 2.0;
  double window_margin_ahead_m = 1.0;
  double window_half_width_m = 10.0;

  /// An obstacle point stands between these heights above the local floor [m]: the
  /// lowest step the UGV does not simply drive over (0.2 m, as FLISP's corridor box)
  /// up to its height (1.0 m, Table III) plus 0.2 m of margin.
  double min_obstacle_height_m = 0.2;
  double max_obstacle_height_m = 1.2;
  /// The local floor under a point is the lowest point within this horizontal
  /// distance (square window) [m]. On a floor sloping by s, points stand up to
  /// s * floor_window_m above it, so a floor steeper than
  /// min_obstacle_height_m / floor_window_m (0.33, about the 0.35 inclination limit
  /// FLISP's eq. 18 uses) becomes an obstacle: the curved invert's sides and walls.
  double floor_window_m = 0.6;
  /// Cell size of the floor grid the local floor is taken from [m].
  double floor_cell_m = 0.2;
  /// The sides of the invert where its returns are too sparse for the slope to
  /// show: a point also is an obstacle when it stands between max_floor_rise_m and
  /// max_floor_rise_m + max_obstacle_height_m above the lowest return of its
  /// cross-section strip (cross_section_strip_m along x), the tunnel's bottom
  /// there. 0.4 m is the rise of a 13 m tunnel's invert 2.25 m from its axis,
  /// where its slope reaches 0.36.
  double max_floor_rise_m = 0.4;
  double cross_section_strip_m = 2.0;
  /// Azimuth bins of the visibility test (obstacle_raster.h) [rad]; no finer than
  /// the LiDAR's column spacing (OS1-64 at 1024 columns: 0.35 deg), or bins without
  /// a return leave unseen spokes.
  double visibility_bin_rad = 0.00873;  // 0.5 deg
  /// The vehicle's floor: the 10th percentile of the heights of the points within
  /// vehicle_floor_half_width_m of its heading and vehicle_floor_length_m ahead
  /// (an OS1-64 1.2 m up first sees the floor 4 m ahead), from at least
  /// vehicle_floor_min_points points.
  double vehicle_floor_length_m = 12.0;
  double vehicle_floor_half_width_m = 1.0;
  std::size_t vehicle_floor_min_points = 20;

  /// "" or the first problem, naming the field, its value and the allowed range.
  std::string validate() const;
};

/// Largest grid a planner accepts (cells), against absurd windows and resolutions.
constexpr double kMaxGridCells = 16e6;

}  // namespace flisp::baseline

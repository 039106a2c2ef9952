// Rasterization, the first stage of both baselines (paper Fig. 23, "Grid
// Rasterization"): one LiDAR frame, levelled with the IMU's gravity, to the
// obstacle cells of the local window around the vehicle.
//
// Which points are obstacles on a curved tunnel floor: a point is one when it
// stands between min_obstacle_height_m and max_obstacle_height_m above the *local*
// floor, the lowest point within about floor_window_m of it horizontally. A person
// or a block stands on the floor beside its own lowest points; the circular invert
// rises gently at the centre (never an obstacle) and ever more steeply towards the
// walls, whose points stand above the floor points beside them once the slope
// exceeds min_obstacle_height_m / floor_window_m. Where the returns are too sparse
// for that (far ahead, a bend's inner wall seen at a grazing angle), a point also
// is one when it stands more than max_floor_rise_m (and less than that plus the
// vehicle's height) above the lowest return of its cross-section strip, the
// tunnel's bottom there. So the walls bound the corridor and the drivable part of
// the invert stays free. The roof needs no special case:
// a roof point is more than the vehicle's height above the floor below it, and
// where no floor point is near (far ahead, between the floor's rings) the roof's
// own lowest points are its local floor, so only its steep parts, above the walls,
// become obstacles.
//
// Unseen cells are occupied too (a costmap that tracks unknown space and treats it
// as lethal): a cell is seen when some return in its direction (azimuth bins of
// visibility_bin_rad) lies at least as far away horizontally, i.e. a beam passed
// over it, the 2D equivalent of ray casting every return into the grid. So the
// planners stay inside the part of the tunnel the frame shows: never beyond the
// walls, nor behind a bend's inner wall or a closed gate.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "components/baseline_planners/grid_geometry.h"
#include "components/baseline_planners/local_map_params.h"
#include "components/ugv_planner/cloud_view.h"
#include "components/ugv_planner/stage_params.h"

namespace flisp::baseline {

/// The local floor: per floor cell, the lowest point height (level frame) within
/// the floor window, +inf where no point is that close.
struct FloorGrid {
  GridGeometry geometry;
  std::vector<float> local_floor_z_m;

  /// The local floor at (x, y), +inf where unknown or outside the grid.
  float at(double x_m, double y_m) const;
};

/// What a cell of the map's grid holds; anything but free is occupied.
enum CellState : std::uint8_t { kFree = 0, kObstacle = 1, kUnseen = 2 };

struct ObstacleRaster {
  std::vector<std::uint8_t> occupied;  ///< per cell of the map's grid: a CellState
  FloorGrid floor;
  double vehicle_floor_z_m = 0.0;    ///< level frame
  std::size_t points_in_window = 0;  ///< usable points inside the window
  std::size_t obstacle_points = 0;
  std::size_t obstacle_cells = 0;
  std::size_t unseen_cells = 0;
};

/// Fills `raster` for the cells of `grid` and returns "", or returns why the frame
/// cannot be rasterized (no floor seen ahead of the vehicle). `level_from_lidar`
/// levels the points (z against gravity); points outside the range limits of
/// `input` and non-finite ones are skipped.
std::string rasterize_obstacles(const ugv::CloudView& cloud,
                                const Eigen::Matrix3f& level_from_lidar, const GridGeometry& grid,
                                const LocalMapParams& params, const ugv::InputCheckParams& input,
                                ObstacleRaster& raster);

}  // namespace flisp::baseline

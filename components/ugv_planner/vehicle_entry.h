// The path's start on the vehicle. The centreline (stage 4) starts beside the LiDAR
// on the tunnel's axis, and pose correction (eq. 21-24) turns the near path towards
// the vehicle's heading about that start; a vehicle off the axis (after passing a
// person, 1.3 m to the side) then gets a path starting beside it, which a
// non-holonomic vehicle can only reach by turning on the spot. Here the near path
// is moved sideways onto the vehicle over an entry short enough to end before the
// path's next obstacles and long enough to be driven.
#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "components/ugv_planner/lateral_obstacles.h"

namespace flisp::ugv {

/// `path`: the floor path in the aligned frame (x along the tunnel, z up), the
/// vehicle (LiDAR) at y = vehicle_y_m. With the offset o = shrink * (vehicle_y_m -
/// path[0].y) (PoseCorrectionParams::lateral_shrink, like eq. 21's f_shrink) and the
/// entry length E = 1.5 |o| / tan(max_heading_rad), the point at arc length s < E is
/// moved by o (1 - 3 t^2 + 2 t^3), t = s / E, along y (a smooth step whose steepest
/// heading against the path is max_heading_rad) and lifted onto the floor there
/// (floor.rise_from_path_m, the circular or silted floor of the cross-section);
/// the rest is unchanged; an offset under 1 cm moves nothing. `moved_points` counts
/// the points moved (a prefix).
struct VehicleEntry {
  std::vector<Eigen::Vector3d> path_m;
  std::size_t moved_points = 0;
  double offset_m = 0.0;  ///< o
};
VehicleEntry start_at_vehicle(const std::vector<Eigen::Vector3d>& path, double vehicle_y_m,
                              double shrink, double max_heading_rad,
                              const FloorCrossSection& floor);

}  // namespace flisp::ugv

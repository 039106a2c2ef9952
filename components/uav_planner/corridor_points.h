// The obstacle set E of eq. (28): the cloud points that can come near the UAV,
// gathered in one pass over the frame. A point is kept when its height along up
// lies in the band the UAV's corridor can reach and its cell of the path grid
// (path_grid.h) is within reach of the path; it keeps the segment that cell names.
// The later searches (gate, optimiser) then see hundreds of points rather than a
// whole 65k-point scan (docs/uav_planner.md, "obstacle search").
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "components/uav_planner/path_grid.h"
#include "components/ugv_planner/cloud_view.h"

namespace flisp::uav {

struct CorridorPoint {
  Eigen::Vector3f point;  ///< LiDAR frame
  std::int32_t segment;   ///< the reference segment nearest it (seen from above)
};

/// Where the UAV's segments can be: heights along up in [uav_u_min, uav_u_max]
/// (LiDAR-frame u = p.up), and up to lateral_reach_m beside the floor path.
struct CorridorReach {
  double uav_u_min = 0.0;
  double uav_u_max = 0.0;
  double lateral_reach_m = 0.0;
  double corridor_radius_m = 0.0;
};

/// Appends to `out` (cleared first) every finite point that can lie within
/// corridor_radius_m of a UAV position: its height gap dz to the UAV's height band
/// below the corridor radius, and its horizontal distance to its grid segment at
/// most lateral_reach_m + sqrt(corridor^2 - dz^2). Returns how many points had a
/// non-finite coordinate (skipped).
std::size_t gather_corridor_points(const ugv::CloudView& cloud, const PathGrid& grid,
                                   const Eigen::Vector3d& up, const CorridorReach& reach,
                                   std::vector<CorridorPoint>& out);

}  // namespace flisp::uav

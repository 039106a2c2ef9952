// The obstacle set E of eq. (28): the cloud points that can come near the UAV,
// gathered in one pass over the frame. A point is kept when its height along up
// lies in the band the UAV's corridor can reach and its cell of the path grid
// (path_grid.h) is within reach of the path; it keeps the segment that cell names.
// The later searches (gate, optimiser) then see hundreds of points rather than a
// whole 65k-point scan. The pass goes four points at a time (float_lanes.h) and
// rejects most of them by height and by the path's chord box before any grid
// lookup (docs/uav_planner.md, "obstacle search").
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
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

/// What one pass read.
struct CorridorScan {
  std::size_t non_finite = 0;    ///< points read that had a non-finite coordinate (skipped)
  std::size_t rows_skipped = 0;  ///< organized rows not read: their beam cannot reach the band
};

/// The elevation of one beam (row) of an organized scan, as sin(elevation) in the
/// LiDAR frame (z up), margins included.
struct ElevationRange {
  float sin_lo = -1.0f;
  float sin_hi = 1.0f;
};

/// Samples a few columns of `row` and returns the range of their elevations seen
/// from the LiDAR origin, widened by a margin; nullopt when fewer than two samples
/// are finite or they disagree by more than the margin (not one beam's row).
std::optional<ElevationRange> sample_row_elevation(const ugv::CloudView& cloud, std::size_t row);

/// The largest component along unit `up` of any direction whose elevation is in
/// `elevation`, over every azimuth.
double max_up_component(const ElevationRange& elevation, const Eigen::Vector3d& up);

/// Appends to `out` (cleared first) every finite point that can lie within
/// corridor_radius_m of a UAV position: its height gap dz to the UAV's height band
/// below the corridor radius, and its horizontal distance to its grid segment at
/// most lateral_reach_m + sqrt(corridor^2 - dz^2).
///
/// An organized scan (cloud.is_grid(): rows are LiDAR beams from the frame's
/// origin) whose band lies wholly above the origin is read row by row, and a row
/// is skipped when its beam, at its sampled elevation (sample_row_elevation()),
/// cannot rise to the band within the grid's horizontal reach: the beams pointing
/// down, about half of an OS1-64's. Rows with too few or disagreeing samples, and
/// unorganized clouds, are read in full. `cull_rows = false` reads every row (the
/// reference the tests compare with). Non-finite points are counted in the rows read.
/// The kept points, their order and the count are those of testing the points one
/// by one in row-major order, in the same float operations. `grid` must have been
/// built with a reach of at least lateral_reach_m + corridor_radius_m (its quarter
/// cells reject points beyond its reach); the pass evaluates the cells it looks up.
CorridorScan gather_corridor_points(const ugv::CloudView& cloud, const PathGrid& grid,
                                    const Eigen::Vector3d& up, const CorridorReach& reach,
                                    std::vector<CorridorPoint>& out, bool cull_rows = true);

}  // namespace flisp::uav

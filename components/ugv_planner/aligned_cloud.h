// The parts of a scan that stages 2-8 use, in the tunnel-aligned frame, made in
// one pass per frame: every later stage then streams contiguous floats of just
// the points it can use instead of re-reading, range-checking and rotating the
// whole interleaved scan.
//
// A 360-degree LiDAR sees as much behind the vehicle as ahead of it, and most of
// what it sees ahead is wall. The path's floor and obstacles are ahead and low
// (the `low` set); the boundary points of eq. (5) are ahead at the height of the
// tunnel axis (the `band` set). Points in neither are not needed after stage 1
// (docs/ugv_planner.md, "How it is fast").
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "components/ugv_planner/cloud_view.h"
#include "components/ugv_planner/stage_params.h"

namespace flisp::ugv {

/// Which points go where, in aligned coordinates. Only points with x >= min_x_m
/// are kept. low: z <= low_ceiling_at_origin_m + ceiling_grade * max(x, 0) (a
/// ceiling that rises ahead with the steepest floor grade the later stages accept).
/// band: z in [band_min_z_m, band_max_z_m]. A point may be in both.
struct AlignedRegion {
  float min_x_m = -2.0f;
  float low_ceiling_at_origin_m = 0.0f;
  float ceiling_grade = 0.0f;
  float band_min_z_m = 0.0f;
  float band_max_z_m = 0.0f;
};

/// Points in the aligned frame, as three planar arrays, with each point's
/// row-major index in the original scan: point i is (x[i], y[i], z[i]) for
/// i < size(). The arrays only grow (to the largest scan seen), so a planner that
/// owns one allocates only on its first frames.
struct AlignedPoints {
  std::vector<float> x;
  std::vector<float> y;
  std::vector<float> z;
  std::vector<std::uint32_t> source_index;
  std::size_t count = 0;

  std::size_t size() const { return count; }
  /// An unorganized CloudView (one row) over the arrays; valid until the next change.
  CloudView view() const;
};

struct AlignedCloud {
  AlignedPoints low;   ///< floor and obstacles (stages 6-8)
  AlignedPoints band;  ///< boundary candidates (stage 2)
  AlignedPoints near;  ///< the low points near the path (select_near_path)
};

/// Fills `out` from the points of `cloud` whose range is within
/// [limits.min_point_range_m, limits.max_point_range_m] (so no NaN or infinite
/// point), rotated by `aligned_from_lidar` (q_d of eq. 2) and sorted into
/// `region`'s sets. One pass, O(points).
void make_aligned_cloud(const CloudView& cloud, const Eigen::Quaterniond& aligned_from_lidar,
                        const AlignedRegion& region, const InputCheckParams& limits,
                        AlignedCloud& out);

/// Fills `out` with the points of `from` whose lateral distance from the 2D path
/// (aligned x, y; x strictly increasing) is at most half_width_m: the floor band of
/// stage 6 and the corridor of stage 7 are a metre or so wide, while the low points
/// span the whole floor and the lower walls. The test is conservative: a point is
/// kept when |y - y_path| <= half_width_m / cos(heading) for the path's extreme y
/// and steepest heading over the 1 m cell of x it falls in (and its neighbours), so
/// no point within half_width_m of the path, measured perpendicular to it, is lost.
/// Points beyond the path's ends are compared with its end cells. O(points).
void select_near_path(const AlignedPoints& from, const std::vector<Eigen::Vector2d>& path,
                      double half_width_m, AlignedPoints& out);

}  // namespace flisp::ugv

// Stage 8 of the FLISP UGV planner, its input (paper section IV-A-3, "Dynamic Safety and
// Obstacle Avoidance"): the floor path's own coordinates (arc length, lateral offset,
// height above the local floor) and the cloud points that stand on the floor anywhere
// across the drivable width, for the firefly search of eq. (17)-(20). Stage 7's corridor
// (obstacle_detection.h) is only +-r wide; the avoiding path must miss what stands
// beside it too.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "components/ugv_planner/cloud_view.h"
#include "components/ugv_planner/obstacle_detection.h"

namespace flisp::ugv {

/// The tunnel's cross-section as the avoidance sees it: a circle of radius R_pipe whose
/// floor may be filled flat by silt. Stage 1's circle fit gives R and the axis; the path
/// (the centreline) runs along the axis.
struct FloorCrossSection {
  double radius_m = 6.5;  ///< R_pipe
  /// d: depth of the floor below the axis under the axis. radius_m for a clean circular
  /// floor; less with a flat silt layer (the floor is then flat at depth d, and the
  /// circle where it is higher).
  double floor_depth_m = 6.5;
  /// The path's lateral position from the axis, + left (the centreline: about 0).
  double path_offset_from_axis_m = 0.0;
  /// The vehicle's (the LiDAR's) lateral position from the axis, + left: stage 8
  /// passes an obstacle on the side the vehicle is on (lateral_avoidance.h).
  double vehicle_offset_from_axis_m = 0.0;

  /// "" when usable, else e.g. "cross_section.radius_m = 0 is outside (0, 100] m".
  std::string validate() const;
  /// Height of the floor at lateral offset u from the axis above the floor under the
  /// axis: max(0, d - sqrt(R^2 - u^2)) (R - sqrt(R^2 - u^2) on a clean circular floor);
  /// d when |u| >= R.
  double floor_rise_m(double from_axis_m) const;
  /// The same relative to the floor under the path, for an offset from the path.
  double rise_from_path_m(double from_path_m) const {
    return floor_rise_m(path_offset_from_axis_m + from_path_m) -
           floor_rise_m(path_offset_from_axis_m);
  }
};

/// A floor path (stage 6: points on the floor, LiDAR frame, order of travel) with its
/// arc lengths, segment frames and per-point lateral directions.
struct PathFrame {
  std::vector<Eigen::Vector3d> points;
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();  ///< unit
  std::vector<double> arc_m;                      ///< arc length of each point from points[0]
  /// Segment i (points[i] to points[i+1]) as in eq. (15), obstacle_detection.h: columns
  /// along, lateral (+ left), box up; SegmentBox::centre is the segment's midpoint.
  std::vector<SegmentBox> segments;
  /// Per point: the horizontal unit vector perpendicular to the path's direction there
  /// (the mean of the neighbouring segments' directions), + left. The avoidance shifts
  /// points along it.
  std::vector<Eigen::Vector3d> lateral;
  /// The path's overall horizontal direction (first to last point).
  Eigen::Vector3d along = Eigen::Vector3d::UnitX();
  /// True when the points' projections on `along` strictly increase (a path that does
  /// not double back), which the gathering's 1D grid needs.
  bool monotone = false;

  double length_m() const { return arc_m.empty() ? 0.0 : arc_m.back(); }
  /// The segment holding arc length s (the first or last one beyond the ends).
  /// Precondition: at least two points.
  std::size_t segment_at(double s_m) const;
};

/// Precondition: every point finite, `up` finite and non-zero. Zero-length segments get
/// an invalid SegmentBox; a lateral direction falls back to a neighbour's.
PathFrame make_path_frame(const std::vector<Eigen::Vector3d>& path, const Eigen::Vector3d& up);

/// A cloud point standing on the floor beside or on the path.
struct LateralObstaclePoint {
  std::size_t cloud_index = 0;  ///< row-major, as ObstaclePoint::cloud_index
  double arc_length_m = 0.0;    ///< of its foot on the path, from points[0]
  double lateral_offset_m = 0.0;      ///< from the path, + left (segment frame)
  double height_above_floor_m = 0.0;  ///< above the floor at its lateral offset
};

/// Which points count.
struct LateralGatherParams {
  /// Height band above the LOCAL floor (the floor at the point's lateral offset, see
  /// FloorCrossSection): stage 7's [z_min, z_max], 0.2 and 1.5 m.
  double min_height_m = 0.2;
  double max_height_m = 1.5;
  /// Returns closer than this to the LiDAR are ignored (driver zero points, housing).
  double min_point_range_m = 0.3;

  /// "" or e.g. "avoidance.max_height_m = 0.1 is outside (min_height_m = 0.2, 100] m".
  std::string validate() const;
};

/// The points of `cloud` with a foot on the path at arc length in [arc_min_m, arc_max_m],
/// a lateral offset from the path in [lateral_min_m, lateral_max_m] and a height above
/// the local floor in [min_height_m, max_height_m], sorted by arc length (then cloud
/// index). The foot is on the segment the point projects onto, or, outside every
/// segment's slab (the outside of a bend), the one it overshoots least (by at most 1 m).
///
/// One pass over the cloud, as stage 7: a 1D grid along PathFrame::along whose cells
/// keep the bounds across and up of the boxes of their segments (x in [0, L_i] +- 1 m,
/// the lateral window, the height band raised by the floor's rise across the window);
/// height is tested first, in float; only survivors get the exact segment test, in
/// double. NaN or infinite points and returns closer than min_point_range_m are
/// skipped. Requires frame.monotone (else nothing is gathered); `exact_tests`, when
/// given, receives the number of segment tests made. Never throws.
std::vector<LateralObstaclePoint> gather_lateral_obstacles(
    const CloudView& cloud, const PathFrame& frame, const FloorCrossSection& section,
    const LateralGatherParams& params, double arc_min_m, double arc_max_m, double lateral_min_m,
    double lateral_max_m, std::size_t* exact_tests = nullptr);

}  // namespace flisp::ugv

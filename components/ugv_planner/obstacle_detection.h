// Stage 7 of the FLISP UGV planner (paper section IV-A-3, "Dynamic Safety and
// Obstacle Avoidance", eq. 15-16): path-centric obstacle detection, the cloud points
// inside a rotated box around each segment of the floor path.
#pragma once

#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "components/ugv_planner/cloud_view.h"

namespace flisp::ugv {

/// Parameters of the safety corridor (shared/reference/flisp-parameters.md, row
/// "obstacles (eq. 15-16)"). Box D_i of eq. (16) is
/// [-L_i/2, L_i/2] x [-lateral_half_width_m, lateral_half_width_m] x
/// [min_height_above_path_m, max_height_above_path_m].
struct ObstacleDetectionParams {
  /// r of eq. (16): half the corridor's width, either side of the path. The
  /// prototype's 0.4 m is half the paper's 0.8 m-wide UGV with no margin: a person
  /// 0.5 m beside the path would not be seen, yet stage 8 must keep W_v/2 + M_s =
  /// 0.9 m from every obstacle it passes. So r = W_v/2 + M_s (UgvPlannerParams::
  /// validate() requires r >= avoidance's W_v/2 + M_s).
  double lateral_half_width_m = 0.9;
  /// [z_min, z_max] of eq. (16), measured from the path (on the floor) along the box's
  /// up axis. Prototype: a 1.3 m tall box centred 0.8 m above the path point; the
  /// table's z in [0.2, 1.5] m is used (centre 0.85 m).
  double min_height_above_path_m = 0.2;
  double max_height_above_path_m = 1.5;
  /// Only the first floor(checked_fraction * n) path points, and the segments between
  /// them, are checked: the far end of the path is noisy ("step loss").
  double checked_fraction = 0.8;
  /// Cell length of the path-aligned 1D grid (broad phase). Affects speed only, never
  /// the result. When the path would need more than max_grid_cells cells, the cells
  /// are made longer to fit.
  double grid_cell_length_m = 1.0;
  std::size_t max_grid_cells = 65536;
  /// Returns closer than this to the LiDAR are ignored (driver zero points, the
  /// sensor housing), as InputCheckParams::min_point_range_m.
  double min_point_range_m = 0.3;
  /// A segment is blocked when its box holds at least this many points (1: the paper).
  std::size_t min_points_to_block = 1;

  /// "" when usable, else the first problem naming the field, its value and the
  /// allowed range, e.g. "obstacles.lateral_half_width_m = -1 is outside (0, 100] m".
  /// NaN never passes.
  std::string validate() const;
};

/// Eq. (15): the pose of box B_i for the segment from p0 to p1. Columns of rotation
/// (R_i) are the box's axes in the cloud's frame: along the segment (u, unit
/// p1 - p0), lateral (v = unit(up x u), + left of the direction of travel) and the
/// box's up (w = u x v, perpendicular to the segment, on the side of `up`). centre
/// (c_i) is the segment's midpoint, on the floor. valid is false for a degenerate
/// segment (length under 1e-9 m, or parallel to up), whose box holds nothing.
struct SegmentBox {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  double length_m = 0.0;  ///< L_i
  bool valid = false;
};
SegmentBox segment_box(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                       const Eigen::Vector3d& up);

/// Eq. (15)-(16): whether point p lies in box B_i, i.e. R_i^T (p - c_i) is in D_i
/// (boundaries included). When local is given it receives R_i^T (p - c_i): the offset
/// along the segment from its midpoint, the lateral offset and the height above the path.
bool box_contains(const SegmentBox& box, const ObstacleDetectionParams& params,
                  const Eigen::Vector3d& p, Eigen::Vector3d* local = nullptr);

/// A cloud point inside at least one box.
struct ObstaclePoint {
  std::size_t cloud_index = 0;  ///< row-major index in the cloud (row * cols + col)
  Eigen::Vector3f point = Eigen::Vector3f::Zero();  ///< as in the cloud
  std::size_t segment = 0;      ///< lowest index of a segment whose box holds it
  /// In that segment's box: the arc length along the path from path[0] of the point's
  /// projection onto the segment (m), the lateral offset (m, + left of the direction of
  /// travel) and the height above the path (m).
  double arc_length_m = 0.0;
  double lateral_offset_m = 0.0;
  double height_above_path_m = 0.0;
};

struct ObstacleDetection {
  static constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();

  /// Obstacle points, each cloud point once, in the cloud's row-major order.
  std::vector<ObstaclePoint> points;
  /// For each checked segment i (path[i] to path[i+1]), the indices into `points` of
  /// the points in its box, ascending. A point in the overlap of two boxes (at a bend)
  /// is listed in both.
  std::vector<std::vector<std::size_t>> segment_hits;
  /// Lowest segment with at least min_points_to_block points, or kNone.
  std::size_t first_blocked_segment = kNone;
  std::size_t checked_path_points = 0;  ///< floor(checked_fraction * path.size())
  std::size_t degenerate_segments = 0;  ///< checked segments without a box (see SegmentBox)
  std::size_t box_tests = 0;            ///< narrow-phase box tests made (cost diagnostics)

  bool blocked() const { return first_blocked_segment != kNone; }
  std::size_t hits(std::size_t segment) const { return segment_hits[segment].size(); }
};

/// Stage 7: the points of `cloud` inside the boxes B_i (eq. 15-16) of the checked
/// segments of `path`.
///
/// `path` is the 3D path on the floor (stage 6) in the cloud's frame (the LiDAR frame),
/// in order of travel; `up` is the world's up direction in the same frame (gravity
/// reversed; the LiDAR's +z when it stands level); it need not be unit length.
///
/// Broad phase: a 1D grid along the path's overall horizontal direction (first to last
/// checked point); each box is entered in the cells its extent along that direction
/// covers, and each cell keeps the bounds of its boxes across and up. A point is
/// projected onto that direction once (O(1) cell index), rejected by its cell's bounds,
/// and only then tested exactly (narrow phase, box_contains) against the cell's boxes.
/// The result is exactly that of testing every point against every box. The path need
/// not be monotone in any direction; a path that doubles back only puts more boxes in
/// a cell.
///
/// Points with a NaN or infinite coordinate, or closer than min_point_range_m, are
/// skipped. An empty cloud or a path of fewer than two checked points gives no hits.
/// Throws std::invalid_argument for invalid params (the validate() message), a cloud
/// whose layout fails CloudView::check(), a non-finite path point or a zero or
/// non-finite `up`.
/// @see paper section IV-A-3, "Dynamic Safety and Obstacle Avoidance"; docs/ugv_planner.md.
/// @code
///   const ObstacleDetection obstacles = detect_obstacles(cloud, floor_path, params.obstacles,
///       lidar_from_aligned * Eigen::Vector3d::UnitZ());
///   if (obstacles.blocked()) {
///     for (const ObstaclePoint& o : obstacles.points) use(o.arc_length_m, o.lateral_offset_m);
///   }
/// @endcode
ObstacleDetection detect_obstacles(const CloudView& cloud, const std::vector<Eigen::Vector3d>& path,
                                   const ObstacleDetectionParams& params,
                                   const Eigen::Vector3d& up = Eigen::Vector3d::UnitZ());

}  // namespace flisp::ugv

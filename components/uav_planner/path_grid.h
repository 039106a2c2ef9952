// The obstacle search's index: a uniform 2D grid, seen from above (level
// coordinates), over the band around the reference path. Each cell within reach
// of the path holds the path segment nearest its centre, so one lookup per cloud
// point both rejects points far from the path and tells near which segment (and
// so at which station) a kept point lies. Built by rasterising each segment's
// inflated bounding box: O(segments x cells per segment), no per-frame kd-tree.
// Its chord box (the polyline's bounding box along its chord) and four-lane
// lookups serve the corridor pass (corridor_points.cc).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "components/uav_planner/float_lanes.h"
#include "components/uav_planner/reference_paths.h"

namespace flisp::uav {

class PathGrid {
 public:
  /// Cells of `cell_m` covering every point within `reach_m` (horizontally) of the
  /// floor polyline of `reference` (a cell is kept when its centre is within
  /// reach_m plus half its diagonal of a segment).
  void build(const ReferencePaths& reference, double reach_m, double cell_m);

  /// The segment nearest the cell holding `level_ab` (level a, b coordinates), or
  /// -1 when the cell is out of reach.
  int segment_at(float a, float b) const {
    const float fx = (a - origin_a_) * inverse_cell_;
    const float fy = (b - origin_b_) * inverse_cell_;
    // Also false for NaN.
    if (!(fx >= 0.0f && fy >= 0.0f && fx < static_cast<float>(cols_) && fy < static_cast<float>(rows_))) {
      return -1;
    }
    return cells_[static_cast<std::size_t>(fy) * cols_ + static_cast<std::size_t>(fx)];
  }

  /// segment_at() of four points; -1 also in the lanes not set in `active`.
  lanes::Mask segments_at(lanes::Floats a, lanes::Floats b, lanes::Mask active) const {
    using lanes::Floats;
    using lanes::Mask;
    if (cells_.empty()) return Mask{} - 1;
    const Floats fx = (a - origin_a_) * inverse_cell_;
    const Floats fy = (b - origin_b_) * inverse_cell_;
    const Mask in = active & (fx >= 0.0f) & (fy >= 0.0f) & (fx < static_cast<float>(cols_)) &
                    (fy < static_cast<float>(rows_));
    // Truncation, as segment_at()'s casts; lanes not `in` read cell 0.
    const Mask index = __builtin_convertvector(lanes::keep(in, fy), Mask) * static_cast<std::int32_t>(cols_) +
                       __builtin_convertvector(lanes::keep(in, fx), Mask);
    const Mask segment{cells_[static_cast<std::size_t>(index[0])], cells_[static_cast<std::size_t>(index[1])],
                       cells_[static_cast<std::size_t>(index[2])], cells_[static_cast<std::size_t>(index[3])]};
    return (segment & in) | ~in;
  }

  /// Horizontal distance from (a, b) to the floor segment `segment` (level coordinates).
  float horizontal_distance(std::int32_t segment, float a, float b) const {
    const Segment2& s = segments_[static_cast<std::size_t>(segment)];
    const float pa = a - s.a0, pb = b - s.b0;
    float t = s.length_sq > 0.0f ? (pa * s.da + pb * s.db) / s.length_sq : 0.0f;
    t = t < 0.0f ? 0.0f : (t > 1.0f ? 1.0f : t);
    const float ea = pa - t * s.da, eb = pb - t * s.db;
    return std::sqrt(ea * ea + eb * eb);
  }

  /// The largest horizontal distance from the LiDAR origin (level a, b = 0, 0) to
  /// any point of the grid's box: no point farther away horizontally is in reach.
  float max_level_distance() const {
    const float cell = 1.0f / inverse_cell_;
    const float a_far = std::max(std::abs(origin_a_), std::abs(origin_a_ + cell * static_cast<float>(cols_)));
    const float b_far = std::max(std::abs(origin_b_), std::abs(origin_b_ + cell * static_cast<float>(rows_)));
    return std::sqrt(a_far * a_far + b_far * b_far);
  }

  const Eigen::Vector3d& e1() const { return e1_; }
  const Eigen::Vector3d& e2() const { return e2_; }

  /// The floor polyline's bounding box in a level frame whose first axis runs
  /// along its chord (first to last point; e1 when they coincide): on a bend or
  /// a swerve much tighter than the grid's own box, so that a point farther than
  /// some distance from every segment is rejected with four comparisons.
  struct ChordBox {
    Eigen::Vector3d along = Eigen::Vector3d::UnitX();
    Eigen::Vector3d across = Eigen::Vector3d::UnitY();
    double along_lo = 0.0, along_hi = 0.0, across_lo = 0.0, across_hi = 0.0;
  };
  const ChordBox& chord_box() const { return chord_box_; }

 private:
  void build_chord_box();

  Eigen::Vector3d e1_ = Eigen::Vector3d::UnitX();
  Eigen::Vector3d e2_ = Eigen::Vector3d::UnitY();
  float origin_a_ = 0.0f, origin_b_ = 0.0f, inverse_cell_ = 1.0f;
  std::size_t cols_ = 0, rows_ = 0;
  std::vector<std::int32_t> cells_;
  struct Segment2 {
    float a0, b0, da, db, length_sq;
  };
  std::vector<Segment2> segments_;
  ChordBox chord_box_;
  // Build only, kept so that a long-lived planner does not reallocate them.
  std::vector<float> best_;  // squared distance of each cell's segment
  std::vector<Eigen::Vector2d> floor_;
};

}  // namespace flisp::uav

// The obstacle search's index: a uniform 2D grid, seen from above (level
// coordinates), over the band around the reference path. Each cell within reach
// of the path holds the path segment nearest its centre, so one lookup per cloud
// point both rejects points far from the path and tells near which segment (and
// so at which station) a kept point lies. A cell's segment is found from the
// segments whose inflated bounding box holds it, in path order: no per-frame
// kd-tree. Cells are evaluated when first looked up (a sweep touches a fraction
// of them: none on a straight, empty tunnel), from per-tile lists of the boxes.
// Its chord box (the polyline's bounding box along its chord) and four-lane
// lookups serve the corridor pass (corridor_points.cc). Each cell also marks which
// of its 4 x 4 quarter cells can hold a point within reach of the cell's segment
// (a 1 m cell reaches up to 0.7 m past reach_m; a quarter cell 0.18 m), so that
// the pass rejects the walls just beyond the corridor with the same lookup.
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
  /// reach_m plus half its diagonal of a segment). O(segments): the cells are
  /// evaluated by the lookups, so these fill the grid (not thread-safe).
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
    return cell(static_cast<std::size_t>(fy) * cols_ + static_cast<std::size_t>(fx));
  }

  /// segment_at() of four points where their quarter cell can be within the
  /// build's reach_m of that segment; -1 elsewhere and in the lanes not set in
  /// `active`. A point farther than reach_m (plus float rounding) from the
  /// segment_at() segment may still get it; a nearer one always does.
  lanes::Mask segments_in_reach(lanes::Floats a, lanes::Floats b, lanes::Mask active) const {
    using lanes::Floats;
    using lanes::Mask;
    if (cells_.empty()) return Mask{} - 1;
    const Floats fx = (a - origin_a_) * inverse_cell_;
    const Floats fy = (b - origin_b_) * inverse_cell_;
    const Mask in = active & (fx >= 0.0f) & (fy >= 0.0f) & (fx < static_cast<float>(cols_)) &
                    (fy < static_cast<float>(rows_));
    // Truncation, as segment_at()'s casts. 4 fx is exact (a power of two), so
    // trunc(4 fx) = 4 trunc(fx) + the quarter column.
    const Mask index = __builtin_convertvector(lanes::keep(in, fy), Mask) * static_cast<std::int32_t>(cols_) +
                       __builtin_convertvector(lanes::keep(in, fx), Mask);
    const Mask quarter = (__builtin_convertvector(lanes::keep(in, fx * 4.0f), Mask) & 3) |
                         ((__builtin_convertvector(lanes::keep(in, fy * 4.0f), Mask) & 3) << 2);
    // Every lane looked up (those not `in` at cell 0), without branches on the
    // lanes (which points land within reach is hard to predict), the vectors
    // built whole (lane by lane stores would stall the vector loads after them).
    const auto c0 = static_cast<std::size_t>(index[0]), c1 = static_cast<std::size_t>(index[1]),
               c2 = static_cast<std::size_t>(index[2]), c3 = static_cast<std::size_t>(index[3]);
    const Mask segment{cell(c0), cell(c1), cell(c2), cell(c3)};
    const Mask quarters{quarters_[c0], quarters_[c1], quarters_[c2], quarters_[c3]};
    const Mask found = in & (segment >= 0) & (((quarters >> quarter) & 1) != 0);
    return (segment & found) | ~found;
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
  static constexpr std::int32_t kUnevaluated = -2;
  static constexpr std::size_t kTile = 4;  // tiles of kTile x kTile cells

  std::int32_t cell(std::size_t k) const {
    if (cells_[k] == kUnevaluated) evaluate(k);
    return cells_[k];
  }
  void evaluate(std::size_t k) const;
  void mark_quarters(std::size_t k, float best_sq) const;
  void list_tiles();
  void build_chord_box();

  Eigen::Vector3d e1_ = Eigen::Vector3d::UnitX();
  Eigen::Vector3d e2_ = Eigen::Vector3d::UnitY();
  float origin_a_ = 0.0f, origin_b_ = 0.0f, inverse_cell_ = 1.0f;
  std::size_t cols_ = 0, rows_ = 0;
  Eigen::Vector2d lo_ = Eigen::Vector2d::Zero();  // the box's corner (double)
  double cell_m_ = 1.0, reach_m_ = 0.0, keep_sq_ = 0.0;
  /// Per cell: its segment, -1 out of reach, kUnevaluated until looked up.
  mutable std::vector<std::int32_t> cells_;
  /// Per cell, bit 4 qy + qx: quarter cell (qx, qy) can be within reach of the
  /// cell's segment (mark_quarters(); 0 until evaluated and out of reach).
  mutable std::vector<std::uint16_t> quarters_;
  struct Segment2 {
    float a0, b0, da, db, length_sq;
  };
  std::vector<Segment2> segments_;
  /// Per segment: its ends (double) and the cells [c0, c1) x [r0, r1) of its box
  /// inflated by reach_m plus half a cell diagonal.
  struct SegmentBox {
    Eigen::Vector2d a, ab;
    std::size_t c0, c1, r0, r1;
  };
  std::vector<SegmentBox> boxes_;
  /// The segments whose box meets tile t, in path order:
  /// tile_segments_[tile_start_[t] .. tile_start_[t + 1]).
  std::size_t tile_cols_ = 0;
  std::vector<std::size_t> tile_start_;
  std::vector<std::int32_t> tile_segments_;
  std::vector<std::size_t> tile_fill_;  // list_tiles() only, kept so as not to reallocate
  ChordBox chord_box_;
  std::vector<Eigen::Vector2d> floor_;  // build only, kept so as not to reallocate
};

}  // namespace flisp::uav

#include "components/uav_planner/path_grid.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Geometry>

namespace flisp::uav {

void PathGrid::build(const ReferencePaths& reference, double reach_m, double cell_m) {
  const std::vector<ReferencePoint>& ref = reference.points;
  e1_ = ref.front().tangent;
  e2_ = reference.up.cross(e1_);
  std::vector<Eigen::Vector2d>& floor = floor_;
  floor.resize(ref.size());
  Eigen::Vector2d lo(INFINITY, INFINITY), hi(-INFINITY, -INFINITY);
  for (std::size_t i = 0; i < ref.size(); ++i) {
    floor[i] = Eigen::Vector2d(ref[i].floor.dot(e1_), ref[i].floor.dot(e2_));
    lo = lo.cwiseMin(floor[i]);
    hi = hi.cwiseMax(floor[i]);
  }
  build_chord_box();
  lo.array() -= reach_m + cell_m;
  hi.array() += reach_m + cell_m;
  lo_ = lo;
  cell_m_ = cell_m;
  reach_m_ = reach_m;
  origin_a_ = static_cast<float>(lo.x());
  origin_b_ = static_cast<float>(lo.y());
  inverse_cell_ = static_cast<float>(1.0 / cell_m);
  cols_ = static_cast<std::size_t>(std::ceil((hi.x() - lo.x()) / cell_m));
  rows_ = static_cast<std::size_t>(std::ceil((hi.y() - lo.y()) / cell_m));
  cells_.assign(cols_ * rows_, kUnevaluated);
  quarters_.assign(cols_ * rows_, 0);
  const double keep = reach_m + 0.5 * std::sqrt(2.0) * cell_m;
  keep_sq_ = keep * keep;
  const std::size_t segments = ref.size() > 1 ? ref.size() - 1 : 1;
  segments_.clear();
  boxes_.clear();
  for (std::size_t j = 0; j < segments; ++j) {
    const Eigen::Vector2d a = floor[j], b = floor[std::min(j + 1, ref.size() - 1)];
    const Eigen::Vector2d ab = b - a;
    segments_.push_back({static_cast<float>(a.x()), static_cast<float>(a.y()),
                         static_cast<float>(ab.x()), static_cast<float>(ab.y()),
                         static_cast<float>(ab.squaredNorm())});
    const Eigen::Vector2d box_lo = a.cwiseMin(b).array() - keep;
    const Eigen::Vector2d box_hi = a.cwiseMax(b).array() + keep;
    const auto c0 = static_cast<std::size_t>(std::max(0.0, std::floor((box_lo.x() - lo.x()) / cell_m)));
    const auto r0 = static_cast<std::size_t>(std::max(0.0, std::floor((box_lo.y() - lo.y()) / cell_m)));
    const auto c1 = std::min(cols_, static_cast<std::size_t>(std::ceil((box_hi.x() - lo.x()) / cell_m)));
    const auto r1 = std::min(rows_, static_cast<std::size_t>(std::ceil((box_hi.y() - lo.y()) / cell_m)));
    boxes_.push_back({a, ab, c0, c1, r0, r1});
  }
  list_tiles();
}

void PathGrid::list_tiles() {
  // Counting sort of (tile, segment) pairs: segments in path order per tile.
  tile_cols_ = (cols_ + kTile - 1) / kTile;
  const std::size_t tile_rows = (rows_ + kTile - 1) / kTile;
  tile_start_.assign(tile_cols_ * tile_rows + 1, 0);
  const auto for_each_tile = [&](const SegmentBox& box, auto&& f) {
    if (box.c0 >= box.c1 || box.r0 >= box.r1) return;
    for (std::size_t ty = box.r0 / kTile; ty <= (box.r1 - 1) / kTile; ++ty) {
      for (std::size_t tx = box.c0 / kTile; tx <= (box.c1 - 1) / kTile; ++tx) f(ty * tile_cols_ + tx);
    }
  };
  for (const SegmentBox& box : boxes_) for_each_tile(box, [&](std::size_t t) { ++tile_start_[t + 1]; });
  for (std::size_t t = 1; t < tile_start_.size(); ++t) tile_start_[t] += tile_start_[t - 1];
  tile_segments_.resize(tile_start_.back());
  std::vector<std::size_t>& next = tile_fill_;
  next.assign(tile_start_.begin(), tile_start_.end() - 1);
  for (std::size_t j = 0; j < boxes_.size(); ++j) {
    for_each_tile(boxes_[j], [&](std::size_t t) { tile_segments_[next[t]++] = static_cast<std::int32_t>(j); });
  }
}

void PathGrid::evaluate(std::size_t k) const {
  // The segments whose box holds the cell, in path order; the first nearest
  // centre within keep wins (the squared distance kept as a float, as the
  // comparison with each later segment has always seen it).
  const std::size_t c = k % cols_, r = k / cols_;
  const std::size_t tile = (r / kTile) * tile_cols_ + c / kTile;
  const Eigen::Vector2d centre = lo_ + cell_m_ * Eigen::Vector2d(c + 0.5, r + 0.5);
  float best = std::numeric_limits<float>::infinity();
  std::int32_t segment = -1;
  for (std::size_t i = tile_start_[tile]; i < tile_start_[tile + 1]; ++i) {
    const std::int32_t j = tile_segments_[i];
    const SegmentBox& box = boxes_[static_cast<std::size_t>(j)];
    if (c < box.c0 || c >= box.c1 || r < box.r0 || r >= box.r1) continue;
    const Eigen::Vector2d& a = box.a;
    const Eigen::Vector2d& ab = box.ab;
    const double length_sq = ab.squaredNorm();
    const double t = length_sq > 0.0 ? std::clamp((centre - a).dot(ab) / length_sq, 0.0, 1.0) : 0.0;
    const double d_sq = (a + t * ab - centre).squaredNorm();
    if (d_sq <= keep_sq_ && d_sq < best) {
      best = static_cast<float>(d_sq);
      segment = j;
    }
  }
  cells_[k] = segment;
  if (segment >= 0) mark_quarters(k, best);
}

void PathGrid::mark_quarters(std::size_t k, float best_sq) const {
  // Marking too much is always safe (the corridor pass's exact test follows). A
  // quarter cell is left unmarked only when its centre is farther from the
  // cell's segment than reach_m + its half diagonal + kMarginM: no point in it
  // can then be within reach, the float cell index, a, b and distances (here
  // and in the pass, ~1e-5 m within a few hundred metres) being far finer than
  // the margin. A cell whose centre is within reach_m less its half diagonal is
  // marked whole; the others, along the reach boundary, have their four rows of
  // four quarter centres tested four at a time.
  using lanes::Floats;
  using lanes::Mask;
  constexpr float kMarginM = 0.01f;
  constexpr int kQuarters = 4;
  const double whole = reach_m_ - 0.5 * std::sqrt(2.0) * cell_m_;
  if (whole > 0.0 && static_cast<double>(best_sq) <= whole * whole) {
    quarters_[k] = 0xffff;
    return;
  }
  const auto cell = static_cast<float>(cell_m_);
  const float quarter = cell / kQuarters;
  const float far = static_cast<float>(reach_m_) + 0.5f * std::sqrt(2.0f) * quarter + kMarginM;
  const Floats offset = (Floats{0.0f, 1.0f, 2.0f, 3.0f} + 0.5f) * quarter;
  const Segment2& s = segments_[static_cast<std::size_t>(cells_[k])];
  const float inverse_length_sq = s.length_sq > 0.0f ? 1.0f / s.length_sq : 0.0f;
  const Floats pa = origin_a_ + cell * static_cast<float>(k % cols_) + offset - s.a0;
  unsigned bits = 0;
  for (int qy = 0; qy < kQuarters; ++qy) {
    const float pb = origin_b_ + cell * static_cast<float>(k / cols_) + offset[qy] - s.b0;
    // t clamped to [0, 1], with masks (no vector ?:, which not every compiler takes).
    const Floats along = (pa * s.da + pb * s.db) * inverse_length_sq;
    const Mask beyond = along > 1.0f;
    const Floats t = lanes::keep(~beyond & (along > 0.0f), along) + lanes::keep(beyond, Floats{} + 1.0f);
    const Floats ea = pa - t * s.da, eb = pb - t * s.db;
    const Mask near = ea * ea + eb * eb <= far * far;
    for (int qx = 0; qx < kQuarters; ++qx) bits |= (near[qx] & 1u) << (kQuarters * qy + qx);
  }
  quarters_[k] = static_cast<std::uint16_t>(bits);
}

void PathGrid::build_chord_box() {
  const Eigen::Vector2d chord = floor_.back() - floor_.front();
  const Eigen::Vector2d along = chord.norm() > 1e-6 ? Eigen::Vector2d(chord.normalized()) : Eigen::Vector2d::UnitX();
  const Eigen::Vector2d across(-along.y(), along.x());
  ChordBox& box = chord_box_;
  box.along = along.x() * e1_ + along.y() * e2_;
  box.across = across.x() * e1_ + across.y() * e2_;
  box.along_lo = box.across_lo = INFINITY;
  box.along_hi = box.across_hi = -INFINITY;
  for (const Eigen::Vector2d& p : floor_) {
    box.along_lo = std::min(box.along_lo, p.dot(along));
    box.along_hi = std::max(box.along_hi, p.dot(along));
    box.across_lo = std::min(box.across_lo, p.dot(across));
    box.across_hi = std::max(box.across_hi, p.dot(across));
  }
}

}  // namespace flisp::uav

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
  origin_a_ = static_cast<float>(lo.x());
  origin_b_ = static_cast<float>(lo.y());
  inverse_cell_ = static_cast<float>(1.0 / cell_m);
  cols_ = static_cast<std::size_t>(std::ceil((hi.x() - lo.x()) / cell_m));
  rows_ = static_cast<std::size_t>(std::ceil((hi.y() - lo.y()) / cell_m));
  cells_.assign(cols_ * rows_, -1);
  best_.assign(cols_ * rows_, std::numeric_limits<float>::infinity());
  const double keep = reach_m + 0.5 * std::sqrt(2.0) * cell_m;
  const double keep_sq = keep * keep;
  const std::size_t segments = ref.size() > 1 ? ref.size() - 1 : 1;
  segments_.clear();
  for (std::size_t j = 0; j < segments; ++j) {
    const Eigen::Vector2d a = floor[j], b = floor[std::min(j + 1, ref.size() - 1)];
    const Eigen::Vector2d ab = b - a;
    segments_.push_back({static_cast<float>(a.x()), static_cast<float>(a.y()),
                         static_cast<float>(ab.x()), static_cast<float>(ab.y()),
                         static_cast<float>(ab.squaredNorm())});
    const double length_sq = ab.squaredNorm();
    const Eigen::Vector2d box_lo = a.cwiseMin(b).array() - keep;
    const Eigen::Vector2d box_hi = a.cwiseMax(b).array() + keep;
    const auto c0 = static_cast<std::size_t>(std::max(0.0, std::floor((box_lo.x() - lo.x()) / cell_m)));
    const auto r0 = static_cast<std::size_t>(std::max(0.0, std::floor((box_lo.y() - lo.y()) / cell_m)));
    const auto c1 = std::min(cols_, static_cast<std::size_t>(std::ceil((box_hi.x() - lo.x()) / cell_m)));
    const auto r1 = std::min(rows_, static_cast<std::size_t>(std::ceil((box_hi.y() - lo.y()) / cell_m)));
    for (std::size_t r = r0; r < r1; ++r) {
      for (std::size_t c = c0; c < c1; ++c) {
        const Eigen::Vector2d centre = lo + cell_m * Eigen::Vector2d(c + 0.5, r + 0.5);
        const double t = length_sq > 0.0 ? std::clamp((centre - a).dot(ab) / length_sq, 0.0, 1.0) : 0.0;
        const double d_sq = (a + t * ab - centre).squaredNorm();
        const std::size_t k = r * cols_ + c;
        if (d_sq <= keep_sq && d_sq < best_[k]) {
          best_[k] = static_cast<float>(d_sq);
          cells_[k] = static_cast<std::int32_t>(j);
        }
      }
    }
  }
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

#include "components/ugv_planner/aligned_cloud.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace flisp::ugv {

namespace {

// Written by index into arrays of the scan's size, not push_back: this pass runs
// over every point of every scan.
class Appender {
 public:
  Appender(AlignedPoints& points, std::size_t capacity) : points_(points) {
    if (points.x.size() < capacity) {
      points.x.resize(capacity);
      points.y.resize(capacity);
      points.z.resize(capacity);
      points.source_index.resize(capacity);
    }
    x_ = points.x.data();
    y_ = points.y.data();
    z_ = points.z.data();
    index_ = points.source_index.data();
  }
  ~Appender() { points_.count = count_; }
  Appender(const Appender&) = delete;
  Appender& operator=(const Appender&) = delete;

  void add(float x, float y, float z, std::size_t source) { add_if(true, x, y, z, source); }
  // Writes the point in the next slot and keeps it only when `keep` (no branch on a
  // test that is true for a random-looking half of the points). The arrays hold a
  // slot per input point, so the write never overruns.
  void add_if(bool keep, float x, float y, float z, std::size_t source) {
    x_[count_] = x;
    y_[count_] = y;
    z_[count_] = z;
    index_[count_] = static_cast<std::uint32_t>(source);
    count_ += keep ? 1 : 0;
  }

 private:
  AlignedPoints& points_;
  float* x_;
  float* y_;
  float* z_;
  std::uint32_t* index_;
  std::size_t count_ = 0;
};

}  // namespace

CloudView AlignedPoints::view() const {
  return CloudView::planar(x.data(), y.data(), z.data(), 1, count, false);
}

void make_aligned_cloud(const CloudView& cloud, const Eigen::Quaterniond& aligned_from_lidar,
                        const AlignedRegion& region, const InputCheckParams& limits,
                        AlignedCloud& out) {
  Appender low(out.low, cloud.size());
  Appender band(out.band, cloud.size());
  const Eigen::Matrix3f rotation = aligned_from_lidar.toRotationMatrix().cast<float>();
  const Eigen::RowVector3f row_x = rotation.row(0);
  const Eigen::RowVector3f row_y = rotation.row(1);
  const Eigen::RowVector3f row_z = rotation.row(2);
  const auto min_sq = static_cast<float>(limits.min_point_range_m * limits.min_point_range_m);
  const auto max_sq = static_cast<float>(limits.max_point_range_m * limits.max_point_range_m);
  cloud.for_each([&](const Eigen::Vector3f& p, std::size_t index) {
    const float range_sq = p.squaredNorm();
    if (!(range_sq >= min_sq && range_sq <= max_sq)) return;  // also NaN and infinite points
    const float x = row_x.dot(p);
    if (x < region.min_x_m) return;
    const float z = row_z.dot(p);
    const bool in_low =
        z <= region.low_ceiling_at_origin_m + region.ceiling_grade * std::max(x, 0.0f);
    const bool in_band = z >= region.band_min_z_m && z <= region.band_max_z_m;
    if (!in_low && !in_band) return;
    const float y = row_y.dot(p);
    if (in_low) low.add(x, y, z, index);
    if (in_band) band.add(x, y, z, index);
  });
}

void select_near_path(const AlignedPoints& from, const std::vector<Eigen::Vector2d>& path,
                      double half_width_m, AlignedPoints& out) {
  Appender near(out, from.size());
  if (path.size() < 2 || from.size() == 0) return;
  // Per 1 m cell of x: the band of y the path occupies over that cell and its two
  // neighbours, widened by half_width_m / cos(the steepest heading there).
  constexpr double kCell = 1.0;
  const double x0 = path.front().x();
  const auto cells = static_cast<std::size_t>(std::ceil((path.back().x() - x0) / kCell)) + 1;
  std::vector<float> lo(cells, std::numeric_limits<float>::infinity());
  std::vector<float> hi(cells, -std::numeric_limits<float>::infinity());
  std::vector<double> widening(cells, 1.0);
  const auto cell_of = [&](double x) {
    return std::min(cells - 1, static_cast<std::size_t>(std::max(0.0, (x - x0) / kCell)));
  };
  for (std::size_t k = 0; k + 1 < path.size(); ++k) {
    const Eigen::Vector2d& a = path[k];
    const Eigen::Vector2d& b = path[k + 1];
    const double secant = (b - a).norm() / std::max(b.x() - a.x(), 1e-9);  // 1 / cos(heading)
    const std::size_t first = cell_of(a.x()) == 0 ? 0 : cell_of(a.x()) - 1;
    const std::size_t last = std::min(cells - 1, cell_of(b.x()) + 1);
    for (std::size_t c = first; c <= last; ++c) {
      lo[c] = std::min(lo[c], static_cast<float>(std::min(a.y(), b.y())));
      hi[c] = std::max(hi[c], static_cast<float>(std::max(a.y(), b.y())));
      widening[c] = std::max(widening[c], secant);
    }
  }
  for (std::size_t c = 0; c < cells; ++c) {
    const auto margin = static_cast<float>(half_width_m * widening[c]);
    lo[c] -= margin;
    hi[c] += margin;
  }
  const auto inverse_cell = static_cast<float>(1.0 / kCell);
  const auto first_x = static_cast<float>(x0);
  const std::size_t last_cell = cells - 1;
  for (std::size_t i = 0; i < from.size(); ++i) {
    const float u = (from.x[i] - first_x) * inverse_cell;
    const std::size_t c = u <= 0.0f ? 0 : std::min(last_cell, static_cast<std::size_t>(u));
    const float y = from.y[i];
    near.add_if(y >= lo[c] && y <= hi[c], from.x[i], y, from.z[i], from.source_index[i]);
  }
}

}  // namespace flisp::ugv

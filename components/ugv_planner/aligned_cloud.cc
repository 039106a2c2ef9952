#include "components/ugv_planner/aligned_cloud.h"

#include <algorithm>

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

  void add(float x, float y, float z, std::size_t source) {
    x_[count_] = x;
    y_[count_] = y;
    z_[count_] = z;
    index_[count_] = static_cast<std::uint32_t>(source);
    ++count_;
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

}  // namespace flisp::ugv

#include "components/ugv_planner/floor_height.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace flisp::ugv {

namespace {

struct Sample {
  double x;
  double z;
};

// Least squares z = a + b x; a level line through the mean for a single sample.
bool fit_line(const std::vector<Sample>& samples, double* a, double* b) {
  if (samples.empty()) return false;
  const double n = static_cast<double>(samples.size());
  double sx = 0.0, sz = 0.0;
  for (const auto& s : samples) {
    sx += s.x;
    sz += s.z;
  }
  const double mx = sx / n;
  const double mz = sz / n;
  double sxx = 0.0, sxz = 0.0;
  for (const auto& s : samples) {
    sxx += (s.x - mx) * (s.x - mx);
    sxz += (s.x - mx) * (s.z - mz);
  }
  *b = sxx > 1e-9 ? sxz / sxx : 0.0;
  *a = mz - *b * mx;
  return true;
}

}  // namespace

FloorLine estimate_floor_line(const CloudView& cloud, const Eigen::Quaterniond& aligned_from_lidar,
                              double step_m, const std::vector<Eigen::Vector2d>& path,
                              const FloorParams& params, const InputCheckParams& limits) {
  FloorLine line;
  const std::size_t n = path.size();
  if (n == 0 || !(step_m > 0.0) || cloud.empty() || !cloud.check().empty()) {
    line.reason = "no path or no cloud to find the floor under";
    return line;
  }
  // The path's y as y = a + b x on each segment between path points (held level
  // past the ends), so the per-point work is a multiply-add.
  std::vector<float> segment_a(n), segment_b(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double dx = k + 1 < n ? path[k + 1].x() - path[k].x() : 0.0;
    const double b = dx > 1e-6 ? (path[k + 1].y() - path[k].y()) / dx : 0.0;
    segment_a[k] = static_cast<float>(path[k].y() - b * path[k].x());
    segment_b[k] = static_cast<float>(b);
  }
  std::vector<float> path_x(n);
  for (std::size_t k = 0; k < n; ++k) path_x[k] = static_cast<float>(path[k].x());
  std::vector<float> lowest(n, std::numeric_limits<float>::infinity());
  std::vector<std::size_t> count(n, 0);
  const Eigen::Matrix3f rotation = aligned_from_lidar.toRotationMatrix().cast<float>();
  const float min_sq = static_cast<float>(limits.min_point_range_m * limits.min_point_range_m);
  const float max_sq = static_cast<float>(limits.max_point_range_m * limits.max_point_range_m);
  const float x_end = static_cast<float>(step_m * static_cast<double>(n));
  const float inverse_step = static_cast<float>(1.0 / step_m);
  const float half_width = static_cast<float>(params.strip_half_width_m);
  const float first_x = path_x.front();
  const float last_x = path_x.back();
  cloud.for_each([&](const Eigen::Vector3f& p, std::size_t) {
    const float range_sq = p.squaredNorm();
    if (!(range_sq >= min_sq && range_sq <= max_sq)) return;  // also NaN and infinite points
    const float z = rotation.row(2).dot(p);  // height first: rejects half the points
    if (z >= 0.0f) return;
    const float x = rotation.row(0).dot(p);
    if (x < 0.0f || x >= x_end) return;
    const Eigen::Vector3f a(x, rotation.row(1).dot(p), z);
    const std::size_t j = std::min(n - 1, static_cast<std::size_t>(a.x() * inverse_step));
    const std::size_t k = (a.x() >= path_x[j] || j == 0) ? j : j - 1;
    const float x_on_path = std::clamp(x, first_x, last_x);
    if (std::abs(a.y() - (segment_a[k] + segment_b[k] * x_on_path)) > half_width) return;
    ++count[j];
    lowest[j] = std::min(lowest[j], a.z());
  });
  std::vector<Sample> samples;
  for (std::size_t j = 0; j < n; ++j) {
    if (count[j] >= params.min_points_per_bin) samples.push_back({path[j].x(), lowest[j]});
  }
  double a = 0.0, b = 0.0;
  if (!fit_line(samples, &a, &b)) {
    std::ostringstream out;
    out << "no bin of the path has " << params.min_points_per_bin << " floor returns within "
        << params.strip_half_width_m << " m of it";
    line.reason = out.str();
    return line;
  }
  std::vector<Sample> inliers;
  for (const auto& s : samples) {
    if (std::abs(s.z - (a + b * s.x)) <= params.outlier_residual_m) inliers.push_back(s);
  }
  if (!inliers.empty() && inliers.size() < samples.size()) {
    fit_line(inliers, &a, &b);
    samples.swap(inliers);
  }
  line.valid = true;
  line.height_at_origin_m = a;
  line.slope = b;
  line.bins_used = samples.size();
  return line;
}

}  // namespace flisp::ugv

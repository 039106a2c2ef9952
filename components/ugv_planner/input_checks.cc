#include "components/ugv_planner/input_checks.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

namespace flisp::ugv {

namespace {
constexpr double kStandardGravityMps2 = 9.80665;
}  // namespace

CloudSummary summarize_cloud(const CloudView& cloud, const InputCheckParams& params) {
  CloudSummary summary;
  summary.points = cloud.size();
  if (cloud.empty() || !cloud.check().empty()) return summary;
  const float min_sq = static_cast<float>(params.min_point_range_m * params.min_point_range_m);
  const float max_sq = static_cast<float>(params.max_point_range_m * params.max_point_range_m);
  std::vector<float> ranges_sq;
  auto count = [&](const Eigen::Vector3f& p, CloudSummary& into, bool keep_range) {
    const float range_sq = p.squaredNorm();  // NaN or infinite when a coordinate is
    if (std::isnan(range_sq)) {
      ++into.nan_points;
    } else if (std::isinf(range_sq)) {
      ++into.inf_points;
    } else {
      if (range_sq >= min_sq && range_sq <= max_sq) ++into.in_range;
      if (keep_range) ranges_sq.push_back(range_sq);
    }
  };

  // The sample: every kSummaryStride-th column, staggered from row to row.
  CloudSummary sampled;
  std::size_t sampled_points = 0;
  ranges_sq.reserve(summary.points / kSummaryStride + cloud.rows + 1);
  for (std::size_t r = 0; r < cloud.rows; ++r) {
    for (std::size_t c = (3 * r) % kSummaryStride % std::max<std::size_t>(1, cloud.cols);
         c < cloud.cols; c += kSummaryStride) {
      count(cloud.at(r, c), sampled, true);
      ++sampled_points;
    }
  }
  if (!ranges_sq.empty()) {
    auto middle = ranges_sq.begin() + static_cast<std::ptrdiff_t>(ranges_sq.size() / 2);
    std::nth_element(ranges_sq.begin(), middle, ranges_sq.end());
    summary.median_range_m = std::sqrt(static_cast<double>(*middle));
  }
  const double scale = static_cast<double>(summary.points) /
                       static_cast<double>(std::max<std::size_t>(1, sampled_points));
  const bool conclusive =
      sampled.inf_points == 0 && static_cast<double>(sampled.in_range) * scale >=
                                     4.0 * static_cast<double>(params.min_valid_points);
  if (conclusive) {
    summary.nan_points =
        static_cast<std::size_t>(std::lround(static_cast<double>(sampled.nan_points) * scale));
    summary.in_range =
        static_cast<std::size_t>(std::lround(static_cast<double>(sampled.in_range) * scale));
    return summary;
  }
  cloud.for_each([&](const Eigen::Vector3f& p, std::size_t) { count(p, summary, false); });
  summary.exact = true;
  return summary;
}

std::string check_cloud(const CloudView& cloud, const CloudSummary& summary,
                        const InputCheckParams& params) {
  std::ostringstream out;
  if (cloud.empty()) {
    out << "the cloud is empty (" << cloud.rows << " x " << cloud.cols << " points)";
    return out.str();
  }
  const std::string layout = cloud.check();
  if (!layout.empty()) return layout;
  const std::size_t finite = summary.points - summary.nan_points - summary.inf_points;
  if (finite == 0) {
    out << "no point of the " << summary.points << " has finite coordinates (" << summary.nan_points
        << " NaN, " << summary.inf_points << " infinite)";
    return out.str();
  }
  if (summary.median_range_m < params.plausible_median_range_min_m) {
    out << "the median range of the points is " << summary.median_range_m
        << " m, below the plausible minimum of " << params.plausible_median_range_min_m
        << " m for a tunnel scan: is the cloud in kilometres? The planner needs metres";
    return out.str();
  }
  if (summary.median_range_m > params.plausible_median_range_max_m) {
    out << "the median range of the points is " << summary.median_range_m
        << " m, above the plausible maximum of " << params.plausible_median_range_max_m
        << " m for a tunnel scan: is the cloud in millimetres or centimetres? The planner "
           "needs metres";
    return out.str();
  }
  if (summary.in_range < params.min_valid_points) {
    out << "only " << summary.in_range << " of " << summary.points << " points have a range in ["
        << params.min_point_range_m << ", " << params.max_point_range_m
        << "] m; the planner needs at least " << params.min_valid_points;
    return out.str();
  }
  return "";
}

std::string check_specific_force(const Eigen::Vector3d& f, const InputCheckParams& params) {
  std::ostringstream out;
  if (!f.allFinite()) {
    out << "the specific force (" << f.x() << ", " << f.y() << ", " << f.z()
        << ") m/s^2 is not finite";
    return out.str();
  }
  const double magnitude = f.norm();
  if (magnitude < params.specific_force_min_mps2 || magnitude > params.specific_force_max_mps2) {
    out << "the specific force (" << f.x() << ", " << f.y() << ", " << f.z() << ") m/s^2 has "
        << "magnitude " << magnitude << " m/s^2, outside [" << params.specific_force_min_mps2
        << ", " << params.specific_force_max_mps2 << "]";
    if (magnitude == 0.0) {
      out << ": a zero vector (no IMU data?)";
    } else if (std::abs(magnitude - 1.0) < 0.3) {
      out << ": is it in g? The planner needs m/s^2 (1 g = " << kStandardGravityMps2 << ")";
    }
    return out.str();
  }
  const double tilt = std::acos(std::clamp(f.z() / magnitude, -1.0, 1.0));
  if (tilt > params.max_tilt_rad) {
    out << "the specific force (" << f.x() << ", " << f.y() << ", " << f.z()
        << ") m/s^2 puts the LiDAR " << tilt << " rad from level (limit " << params.max_tilt_rad
        << " rad); the planner expects z up, about +9.81 m/s^2 on z when level";
    return out.str();
  }
  return "";
}

}  // namespace flisp::ugv

#include "components/ugv_planner/input_checks.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

namespace flisp::ugv {

namespace {
constexpr std::size_t kMedianSamples = 4096;
constexpr double kStandardGravityMps2 = 9.80665;
}  // namespace

CloudSummary summarize_cloud(const CloudView& cloud, const InputCheckParams& params) {
  CloudSummary summary;
  summary.points = cloud.size();
  if (cloud.empty() || !cloud.check().empty()) return summary;
  const std::size_t stride = std::max<std::size_t>(1, summary.points / kMedianSamples);
  std::vector<float> sample;
  sample.reserve(kMedianSamples + 1);
  const double min_sq = params.min_point_range_m * params.min_point_range_m;
  const double max_sq = params.max_point_range_m * params.max_point_range_m;
  std::size_t until_sample = 0;
  for (std::size_t r = 0; r < cloud.rows; ++r) {
    for (std::size_t c = 0; c < cloud.cols; ++c) {
      const Eigen::Vector3f p = cloud.at(r, c);
      if (std::isnan(p.x()) || std::isnan(p.y()) || std::isnan(p.z())) {
        ++summary.nan_points;
        continue;
      }
      if (!p.allFinite()) {
        ++summary.inf_points;
        continue;
      }
      const double range_sq = p.cast<double>().squaredNorm();
      if (range_sq >= min_sq && range_sq <= max_sq) ++summary.in_range;
      if (until_sample == 0) {
        sample.push_back(static_cast<float>(range_sq));
        until_sample = stride;
      }
      --until_sample;
    }
  }
  if (!sample.empty()) {
    auto middle = sample.begin() + static_cast<std::ptrdiff_t>(sample.size() / 2);
    std::nth_element(sample.begin(), middle, sample.end());
    summary.median_range_m = std::sqrt(static_cast<double>(*middle));
  }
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
    out << "no point of the " << summary.points << " has finite coordinates ("
        << summary.nan_points << " NaN, " << summary.inf_points << " infinite)";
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

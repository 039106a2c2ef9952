// Checks on the raw input before any stage runs: is this a LiDAR scan in metres,
// and is the accelerometer vector a plausible specific force?
#pragma once

#include <cstddef>
#include <string>

#include <Eigen/Core>

#include "components/ugv_planner/cloud_view.h"
#include "components/ugv_planner/stage_params.h"

namespace flisp::ugv {

/// What the cloud holds. Counted on a sample of one point in kSummaryStride (scaled
/// up, exact = false) when that sample is conclusive: plenty of points in range,
/// none infinite. Otherwise, as for any suspicious cloud, on every point (exact).
struct CloudSummary {
  std::size_t points = 0;       ///< rows * cols
  std::size_t nan_points = 0;   ///< a coordinate NaN (no return)
  std::size_t inf_points = 0;   ///< a coordinate infinite, none NaN
  std::size_t in_range = 0;     ///< finite, range in [min_point_range_m, max_point_range_m]
  double median_range_m = 0.0;  ///< of the finite points of the sample
  bool exact = false;           ///< counted on every point
};
constexpr std::size_t kSummaryStride = 8;

/// Never throws; an empty or malformed view gives zeros.
CloudSummary summarize_cloud(const CloudView& cloud, const InputCheckParams& params);

/// "" when the cloud can be planned on, else why not: empty, malformed layout, no
/// finite point, a median range that suggests other units (km, mm), or too few
/// points within the range limits.
std::string check_cloud(const CloudView& cloud, const CloudSummary& summary,
                        const InputCheckParams& params);

/// "" when `specific_force_mps2` (accelerometer, LiDAR frame, m/s^2; about +9.81 on
/// z when level) is finite, of plausible magnitude and tilt, else why not (a zero
/// vector, g instead of m/s^2, the sensor on its side).
std::string check_specific_force(const Eigen::Vector3d& specific_force_mps2,
                                 const InputCheckParams& params);

}  // namespace flisp::ugv

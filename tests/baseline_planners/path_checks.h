// Geometry the baseline planners' tests check paths with: distances in the
// horizontal plane and the tunnel's truth from the ray caster
// (tests/ugv_planner/tunnel_scan.h).
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "tests/ugv_planner/tunnel_scan.h"

namespace flisp::baseline::test {

/// Smallest horizontal distance from the polyline `path` (x, y used) to `point`.
inline double min_distance_xy(const std::vector<Eigen::Vector3d>& path,
                              const Eigen::Vector2d& point) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const Eigen::Vector2d a = path[i].head<2>();
    const Eigen::Vector2d b = path[i + 1].head<2>();
    const Eigen::Vector2d ab = b - a;
    const double t =
        ab.squaredNorm() > 0.0 ? std::clamp((point - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
    best = std::min(best, (a + t * ab - point).norm());
  }
  return best;
}

/// Largest distance from the tunnel axis of points sampled every 0.05 m along the
/// path (LiDAR frame, converted to the world with the scan's pose).
inline double max_offset_from_axis_m(const std::vector<Eigen::Vector3d>& path,
                                     const ugv::test::TunnelScanSpec& spec,
                                     const ugv::test::TunnelScan& scan) {
  double worst = 0.0;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const double length = (path[i + 1] - path[i]).norm();
    const int steps = std::max(1, static_cast<int>(std::ceil(length / 0.05)));
    for (int s = 0; s <= steps; ++s) {
      const Eigen::Vector3d lidar = path[i] + (path[i + 1] - path[i]) * (double(s) / steps);
      const Eigen::Vector3d world = scan.world_from_lidar * lidar;
      worst = std::max(worst, std::abs(ugv::test::lateral_offset_from_axis_m(spec, world)));
    }
  }
  return worst;
}

/// The stage names of `timings`, in order.
template <class Timings>
std::vector<std::string> stage_names(const Timings& timings) {
  std::vector<std::string> names;
  for (const auto& timing : timings) names.push_back(timing.stage);
  return names;
}

}  // namespace flisp::baseline::test

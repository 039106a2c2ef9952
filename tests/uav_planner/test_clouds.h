// Synthetic inputs for the UAV planner's tests: a straight UGV path on the floor
// and unorganized clouds of hand-placed points, as planar arrays.
#pragma once

#include <cmath>
#include <vector>

#include <Eigen/Core>

#include "components/ugv_planner/cloud_view.h"

namespace flisp::uav::test {

/// The floor 1.2 m below the LiDAR (a UGV's mounting height).
constexpr double kFloorZ = -1.2;

/// A straight UGV path along +x on the floor from x = 0 to `length_m`, one point a metre.
inline std::vector<Eigen::Vector3d> straight_ugv_path(double length_m = 30.0) {
  std::vector<Eigen::Vector3d> path;
  for (double x = 0.0; x <= length_m + 1e-9; x += 1.0) path.emplace_back(x, 0.0, kFloorZ);
  return path;
}

/// Points kept as three planar arrays, viewable as an unorganized cloud.
struct PointSet {
  std::vector<float> x, y, z;
  void add(double px, double py, double pz) {
    x.push_back(static_cast<float>(px));
    y.push_back(static_cast<float>(py));
    z.push_back(static_cast<float>(pz));
  }
  void add(const Eigen::Vector3d& p) { add(p.x(), p.y(), p.z()); }
  /// A vertical pillar of radius `r_m` at (px, py) from the floor up to `top_z`.
  void add_pillar(double px, double py, double r_m, double top_z) {
    for (double pz = kFloorZ; pz <= top_z + 1e-9; pz += 0.1) {
      for (int k = 0; k < 16; ++k) {
        const double a = 2.0 * M_PI * k / 16.0;
        add(px + r_m * std::cos(a), py + r_m * std::sin(a), pz);
      }
    }
  }
  /// A gate: a wall across the tunnel (|y| <= 6) at x = face_x, thickness_m deep,
  /// with an opening |y| <= half_width_m up to `opening_top_z`; points every 0.1 m on
  /// its upstream face and on the underside of its lintel.
  void add_gate(double face_x, double thickness_m, double half_width_m, double opening_top_z,
                double top_z) {
    for (double py = -6.0; py <= 6.0 + 1e-9; py += 0.1) {
      for (double pz = kFloorZ; pz <= top_z + 1e-9; pz += 0.1) {
        if (std::abs(py) <= half_width_m && pz < opening_top_z) continue;
        add(face_x, py, pz);
      }
      if (std::abs(py) > half_width_m) continue;
      for (double px = face_x; px <= face_x + thickness_m + 1e-9; px += 0.1) add(px, py, opening_top_z);
    }
  }
  ugv::CloudView view() const {
    return ugv::CloudView::planar(x.data(), y.data(), z.data(), 1, x.size(), false);
  }
};

/// The least distance from any point of `points` to the polyline `path`.
inline double min_distance_to_polyline(const PointSet& points, const std::vector<Eigen::Vector3d>& path) {
  double best = INFINITY;
  for (std::size_t k = 0; k < points.x.size(); ++k) {
    const Eigen::Vector3d e(points.x[k], points.y[k], points.z[k]);
    if (!e.allFinite()) continue;
    for (std::size_t j = 0; j + 1 < path.size(); ++j) {
      const Eigen::Vector3d ab = path[j + 1] - path[j];
      const double t = std::clamp((e - path[j]).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
      best = std::min(best, (path[j] + t * ab - e).norm());
    }
  }
  return best;
}

}  // namespace flisp::uav::test

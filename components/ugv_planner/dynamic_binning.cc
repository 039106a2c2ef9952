#include "components/ugv_planner/dynamic_binning.h"

#include <algorithm>
#include <cmath>

namespace flisp::ugv {

double dynamic_step_m(double yaw_rad, const BinningParams& p) {
  const double yaw = std::abs(yaw_rad);
  double step;
  if (yaw <= p.step_c2_rad) {
    step = p.step_c1_m * std::pow(1.0 - yaw / p.step_c2_rad, p.step_kappa) +
           p.step_lambda_m_per_rad3 * yaw * yaw * yaw;  // Eq. (3), first case
  } else {
    step = p.step_c3_m + p.step_mu_m_per_rad * (yaw - p.step_c2_rad);  // Eq. (3), second case
  }
  return step;
}

BoundaryBins bin_boundaries(const CloudView& cloud, const Eigen::Quaterniond& aligned_from_lidar,
                            double step_m, double band_min_z_m, double band_max_z_m,
                            const BinningParams& params, const InputCheckParams& limits) {
  BoundaryBins bins;
  bins.step_m = step_m;
  bins.band_min_z_m = band_min_z_m;
  bins.band_max_z_m = band_max_z_m;
  const std::size_t count =
      step_m > 0.0 ? static_cast<std::size_t>(std::ceil(params.horizon_m / step_m)) : 0;
  bins.left.resize(count);
  bins.right.resize(count);
  bins.band_points.assign(count, 0);
  bins.left_stop_bin = bins.right_stop_bin = count;
  if (count == 0 || cloud.empty() || !cloud.check().empty()) return bins;

  const Eigen::Matrix3f rotation = aligned_from_lidar.toRotationMatrix().cast<float>();
  const float min_sq = static_cast<float>(limits.min_point_range_m * limits.min_point_range_m);
  const float max_sq = static_cast<float>(limits.max_point_range_m * limits.max_point_range_m);
  const float horizon = static_cast<float>(params.horizon_m);
  const float inverse_step = static_cast<float>(1.0 / step_m);
  const float z_lo = static_cast<float>(band_min_z_m);
  const float z_hi = static_cast<float>(band_max_z_m);
  cloud.for_each([&](const Eigen::Vector3f& p, std::size_t) {
    const float range_sq = p.squaredNorm();
    if (!(range_sq >= min_sq && range_sq <= max_sq)) return;  // also NaN and infinite points
    // Height first: the band rejects most points before x and y are computed.
    const float z = rotation.row(2).dot(p);
    if (z < z_lo || z > z_hi) return;
    const float x = rotation.row(0).dot(p);
    if (x < 0.0f || x >= horizon) return;
    const Eigen::Vector3f a(x, rotation.row(1).dot(p), z);
    const std::size_t j =
        std::min(count - 1, static_cast<std::size_t>(a.x() * inverse_step));  // Eq. (4)
    ++bins.band_points[j];
    EdgePoint& left = bins.left[j];    // Eq. (5): largest y
    EdgePoint& right = bins.right[j];  // Eq. (5): smallest y
    if (!left.valid || a.y() > left.y_m) left = {true, a.x(), a.y(), a.z()};
    if (!right.valid || a.y() < right.y_m) right = {true, a.x(), a.y(), a.z()};
  });
  return bins;
}

void assign_walls(BoundaryBins& bins, double axis_y_m, double radius_m) {
  if (bins.size() == 0) return;
  // Out to the widest chord: a wall point dz above or below the axis lies
  // R - sqrt(R^2 - dz^2) inside it on a circular section.
  const double axis_z = 0.5 * (bins.band_min_z_m + bins.band_max_z_m);
  const auto widen = [&](EdgePoint& p, double side) {
    if (!p.valid) return;
    const double dz = std::min(std::abs(p.z_m - axis_z), radius_m);
    p.y_m += side * (radius_m - std::sqrt(radius_m * radius_m - dz * dz));
  };
  for (std::size_t j = 0; j < bins.size(); ++j) {
    widen(bins.left[j], +1.0);
    widen(bins.right[j], -1.0);
  }
  if (!bins.left[0].valid && !bins.right[0].valid) {
    bins.left[0] = {true, 0.0, axis_y_m + radius_m, 0.0};
    bins.right[0] = {true, 0.0, axis_y_m - radius_m, 0.0};
  }
  // Where each wall is expected next: its last point, or, while only the other wall
  // is in view, that wall's last point shifted by the last separation seen.
  double expected_left = axis_y_m + radius_m;
  double expected_right = axis_y_m - radius_m;
  double separation = 2.0 * radius_m;
  for (std::size_t j = 0; j < bins.size(); ++j) {
    EdgePoint& left = bins.left[j];
    EdgePoint& right = bins.right[j];
    if (!left.valid || !right.valid) continue;
    if (left.y_m - right.y_m >= radius_m) {  // both walls in view
      expected_left = left.y_m;
      expected_right = right.y_m;
      separation = left.y_m - right.y_m;
      continue;
    }
    const double middle = 0.5 * (left.y_m + right.y_m);  // one wall in view: which?
    if (std::abs(middle - expected_left) < std::abs(middle - expected_right)) {
      right.valid = false;
      expected_left = left.y_m;
      expected_right = left.y_m - separation;
    } else {
      left.valid = false;
      expected_right = right.y_m;
      expected_left = right.y_m + separation;
    }
  }
}

std::size_t stop_at_edge_jump(std::vector<EdgePoint>& edge, double max_jump_m,
                              double min_trend_baseline_m) {
  std::vector<std::size_t> kept;  // valid bins so far
  for (std::size_t j = 0; j < edge.size(); ++j) {
    if (!edge[j].valid) continue;
    if (!kept.empty()) {
      const EdgePoint& p = edge[kept.back()];
      // The edge's trend: the slope from the latest earlier point at least the
      // baseline before the previous one (two extremes of neighbouring bins can lie
      // centimetres apart in x, and their slope is noise); level without one.
      double slope = 0.0;
      for (std::size_t k = kept.size() - 1; k-- > 0;) {
        const EdgePoint& a = edge[kept[k]];
        if (p.x_m - a.x_m >= min_trend_baseline_m) {
          slope = (p.y_m - a.y_m) / (p.x_m - a.x_m);
          break;
        }
      }
      const double expected = p.y_m + slope * (edge[j].x_m - p.x_m);
      const double allowed = max_jump_m * static_cast<double>(j - kept.back());
      if (std::abs(edge[j].y_m - expected) > allowed) {
        for (std::size_t k = j; k < edge.size(); ++k) edge[k].valid = false;
        return j;
      }
    }
    kept.push_back(j);
  }
  return edge.size();
}

void apply_edge_continuity(BoundaryBins& bins, double max_jump_m) {
  bins.left_stop_bin = stop_at_edge_jump(bins.left, max_jump_m, bins.step_m);
  bins.right_stop_bin = stop_at_edge_jump(bins.right, max_jump_m, bins.step_m);
}

}  // namespace flisp::ugv

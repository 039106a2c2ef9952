#include "components/ugv_planner/pose_correction.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "components/ugv_planner/param_check.h"

namespace flisp::ugv {

namespace {

// q_d must be a unit quaternion, and q_z(-yaw) q_d q_x(-roll) a pure turn about y
// (the pitch), to this precision.
constexpr double kQuaternionTolerance = 1e-6;

Eigen::Quaterniond about_z(double angle_rad) {
  return Eigen::Quaterniond(std::cos(0.5 * angle_rad), 0.0, 0.0, std::sin(0.5 * angle_rad));
}

Eigen::Quaterniond about_x(double angle_rad) {
  return Eigen::Quaterniond(std::cos(0.5 * angle_rad), std::sin(0.5 * angle_rad), 0.0, 0.0);
}

// "" when the inputs are usable, else why not.
std::string check_inputs(const std::vector<Eigen::Vector3d>& path, double roll_rad, double yaw_rad,
                         const Eigen::Quaterniond& q_d, const PoseCorrectionParams& params) {
  if (std::string bad = params.validate(); !bad.empty()) return "parameters: " + bad;
  std::ostringstream out;
  if (!std::isfinite(roll_rad) || !std::isfinite(yaw_rad)) {
    out << "roll_rad = " << roll_rad << ", yaw_rad = " << yaw_rad << ": both must be finite";
    return out.str();
  }
  if (!q_d.coeffs().allFinite() || std::abs(q_d.norm() - 1.0) > kQuaternionTolerance) {
    out << "aligned_from_lidar (w, x, y, z) = (" << q_d.w() << ", " << q_d.x() << ", " << q_d.y()
        << ", " << q_d.z() << ") is not a unit quaternion";
    return out.str();
  }
  const Eigen::Quaterniond pitch = about_z(-yaw_rad) * q_d * about_x(-roll_rad);
  if (std::abs(pitch.x()) > kQuaternionTolerance || std::abs(pitch.z()) > kQuaternionTolerance) {
    out << "aligned_from_lidar is not q_z(yaw) q_y(pitch) q_x(roll) for roll_rad = " << roll_rad
        << " and yaw_rad = " << yaw_rad << " (eq. 2): pass the angles it was built from";
    return out.str();
  }
  for (std::size_t i = 0; i < path.size(); ++i) {
    if (!path[i].allFinite()) {
      out << "path point " << i << " = (" << path[i].transpose() << ") is not finite";
      return out.str();
    }
  }
  return "";
}

}  // namespace

std::string PoseCorrectionParams::validate() const {
  ParamCheck check("pose_correction");
  check.range("yaw_shrink", yaw_shrink, 0.0, 1.0);
  check.range("roll_shrink", roll_shrink, 0.0, 1.0);
  check.range("lateral_shrink", lateral_shrink, 0.0, 1.0);
  check.range("entry_max_heading_rad", entry_max_heading_rad, 0.0, 1.5, "rad",
              ParamCheck::open_low);
  return check.message();
}

std::size_t transition_point_count(std::size_t n_total, double adjusted_yaw_rad) {
  if (n_total == 0) return 0;
  const double n = static_cast<double>(n_total);
  // Eq. (22); the min never binds (the logistic factor is below 1) but is the paper's.
  const double n_transition = std::min(n, n / (1.0 + std::exp(-std::abs(adjusted_yaw_rad))));
  const auto whole = static_cast<std::size_t>(std::floor(n_transition));
  return std::max<std::size_t>(1, std::min(whole, n_total));
}

double transition_angle_rad(double adjusted_rad, std::size_t i, std::size_t n_transition) {
  if (i >= n_transition) return 0.0;
  return adjusted_rad *
         (1.0 - static_cast<double>(i) / static_cast<double>(n_transition));  // Eq. (23)
}

Eigen::Quaterniond corrected_lidar_from_aligned(const Eigen::Quaterniond& aligned_from_lidar,
                                                double yaw_residual_rad, double roll_residual_rad) {
  // [q_z(yaw - psi) q_y(pitch) q_x(roll - phi)]^-1 = q_x(phi) q_d^-1 q_z(psi): the roll
  // residual acts in the LiDAR frame, the yaw residual about the aligned (gravity) z.
  return about_x(roll_residual_rad) * aligned_from_lidar.conjugate() * about_z(yaw_residual_rad);
}

PoseCorrection correct_pose(const std::vector<Eigen::Vector3d>& path_aligned_m, double roll_rad,
                            double yaw_rad, const Eigen::Quaterniond& aligned_from_lidar,
                            const PoseCorrectionParams& params) {
  PoseCorrection result;
  result.reason = check_inputs(path_aligned_m, roll_rad, yaw_rad, aligned_from_lidar, params);
  if (!result.reason.empty()) return result;
  result.valid = true;
  result.yaw_adjusted_rad = params.yaw_shrink * yaw_rad;     // Eq. (21)
  result.roll_adjusted_rad = params.roll_shrink * roll_rad;  // Eq. (21)
  const std::size_t n = path_aligned_m.size();
  result.transition_points = transition_point_count(n, result.yaw_adjusted_rad);
  if (n == 0) return result;

  const Eigen::Quaterniond q_0 = aligned_from_lidar.conjugate();
  const Eigen::Vector3d& centre = path_aligned_m.front();
  const Eigen::Vector3d centre_lidar = q_0 * centre;
  result.path_m.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d& p = path_aligned_m[i];
    if (i >= result.transition_points) {
      result.path_m.push_back(q_0 * p);  // Eq. (24), second branch: exactly stage 1's map
      continue;
    }
    const double psi = transition_angle_rad(result.yaw_adjusted_rad, i, result.transition_points);
    const double phi = transition_angle_rad(result.roll_adjusted_rad, i, result.transition_points);
    const Eigen::Quaterniond q_theta = corrected_lidar_from_aligned(aligned_from_lidar, psi, phi);
    result.path_m.push_back(centre_lidar + q_theta * (p - centre));  // Eq. (24), about p_0
  }
  return result;
}

}  // namespace flisp::ugv

#include "components/ugv_planner/gravity_filter.h"

#include <cmath>
#include <sstream>

#include <Eigen/Geometry>

namespace flisp::ugv {

std::string GravityFilterParams::validate() const {
  std::ostringstream out;
  if (!(time_constant_s >= 0.0 && time_constant_s <= 1000.0)) {
    out << "imu_filter.time_constant_s = " << time_constant_s << " is outside [0, 1000] s";
  } else if (!(bias_time_constant_s > 0.0 && bias_time_constant_s <= 1e6)) {
    out << "imu_filter.bias_time_constant_s = " << bias_time_constant_s
        << " is outside (0, 1e6] s";
  } else if (!(max_gap_s > 0.0 && max_gap_s <= 60.0)) {
    out << "imu_filter.max_gap_s = " << max_gap_s << " is outside (0, 60] s";
  }
  return out.str();
}

GravityFilter::GravityFilter(const GravityFilterParams& params) : params_(params) {}

void GravityFilter::reset() {
  last_t_s_.reset();
  up_ = Eigen::Vector3d::UnitZ();
  bias_ = Eigen::Vector3d::Zero();
  magnitude_ = 0.0;
}

void GravityFilter::update(double t_s, const Eigen::Vector3d& specific_force,
                           const Eigen::Vector3d& angular_rate) {
  const double magnitude = specific_force.norm();
  if (!(magnitude > 0.0) || !specific_force.allFinite() || !angular_rate.allFinite() ||
      !std::isfinite(t_s)) {
    return;
  }
  const Eigen::Vector3d measured = specific_force / magnitude;
  magnitude_ = magnitude;
  const double dt = last_t_s_ ? t_s - *last_t_s_ : 0.0;
  if (params_.time_constant_s <= 0.0 || !last_t_s_ || !(dt > 0.0) || dt > params_.max_gap_s) {
    up_ = measured;
    if (!last_t_s_ || !(dt > 0.0) || dt > params_.max_gap_s) bias_.setZero();
    last_t_s_ = t_s;
    return;
  }
  last_t_s_ = t_s;
  // Mahony's error: the rotation that turns the estimate towards the measurement.
  const Eigen::Vector3d error = measured.cross(up_);
  const double k_p = 1.0 / params_.time_constant_s;
  const double k_i = k_p / params_.bias_time_constant_s;
  bias_ -= k_i * error * dt;
  const Eigen::Vector3d omega = angular_rate - bias_ + k_p * error;
  // A vector fixed in the world turns by -omega dt in a frame turning by omega.
  const double angle = omega.norm() * dt;
  if (angle > 0.0) up_ = Eigen::AngleAxisd(-angle, omega.normalized()) * up_;
  up_.normalize();
}

Eigen::Vector3d GravityFilter::specific_force() const { return magnitude_ * up_; }

}  // namespace flisp::ugv

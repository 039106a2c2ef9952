#include "components/sim_ugv/wheel_odometry.h"

#include <cmath>

namespace flisp::sim {
namespace {
// Variance of the components a planar odometry does not estimate.
constexpr double kUnknownVariance = 1e6;
}  // namespace

void WheelOdometry::update(double wheel_speed_mps, double measured_yaw_rate_rps, double dt_s) {
  speed_ = (1.0 + errors_.encoder_scale_error) * wheel_speed_mps;
  yaw_rate_ = measured_yaw_rate_rps;
  const double mid_yaw = yaw_ + 0.5 * yaw_rate_ * dt_s;
  x_ += speed_ * std::cos(mid_yaw) * dt_s;
  y_ += speed_ * std::sin(mid_yaw) * dt_s;
  yaw_ = std::remainder(yaw_ + yaw_rate_ * dt_s, 2.0 * M_PI);
  distance_ += std::abs(speed_) * dt_s;
}

std::array<double, 36> WheelOdometry::pose_covariance() const {
  std::array<double, 36> c{};
  const double xy = errors_.xy_sigma_per_sqrt_m * errors_.xy_sigma_per_sqrt_m * distance_;
  c[0] = xy;
  c[7] = xy;
  c[14] = kUnknownVariance;
  c[21] = kUnknownVariance;
  c[28] = kUnknownVariance;
  c[35] = errors_.yaw_sigma_per_sqrt_m * errors_.yaw_sigma_per_sqrt_m * distance_;
  return c;
}

std::array<double, 36> WheelOdometry::twist_covariance() const {
  std::array<double, 36> c{};
  const double speed_sigma = errors_.encoder_scale_error * speed_;
  c[0] = speed_sigma * speed_sigma;
  c[7] = 1e-4;  // no sideways motion is assumed; slip breaks that
  c[14] = 1e-4;
  c[21] = kUnknownVariance;
  c[28] = kUnknownVariance;
  c[35] = 1e-4;
  return c;
}

}  // namespace flisp::sim

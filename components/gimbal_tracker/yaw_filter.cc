#include "components/gimbal_tracker/yaw_filter.h"

#include <algorithm>

#include "components/gimbal_tracker/rig_calibration.h"

namespace flisp::tracker {

void YawFilter::predict(double dt_s, double yaw_rate) {
  if (dt_s <= 0.0) return;
  yaw_ = wrap_angle(yaw_ + yaw_rate * dt_s);
  // Unknown stays unknown: the variance of a uniform angle caps it.
  variance_ = std::min(variance_ + params_.yaw_rate_noise * dt_s, M_PI * M_PI);
}

bool YawFilter::update(double yaw_rad, double sigma_rad) {
  const double r2 = sigma_rad * sigma_rad;
  if (!known_) {
    yaw_ = wrap_angle(yaw_rad);
    variance_ = r2;
    known_ = true;
    return true;
  }
  const double residual = wrap_angle(yaw_rad - yaw_);
  const double s = variance_ + r2;
  if (residual * residual > params_.gate_sigmas * params_.gate_sigmas * s) return false;
  const double k = variance_ / s;
  yaw_ = wrap_angle(yaw_ + k * residual);
  variance_ = (1.0 - k) * variance_;
  return true;
}

}  // namespace flisp::tracker

#include "components/gimbal_tracker/gimbal_pid.h"

#include <algorithm>
#include <cmath>

namespace flisp::tracker {

double AxisPid::command(double error, double feed_forward, double dt_s) {
  const double e = std::abs(error) <= params_.deadband
                       ? 0.0
                       : error - std::copysign(params_.deadband, error);
  const double derivative = has_last_ && dt_s > 0.0 ? (e - last_error_) / dt_s : 0.0;
  last_error_ = e;
  has_last_ = true;
  const double unsaturated =
      feed_forward + params_.kp * e + params_.ki * integral_ + params_.kd * derivative;
  const double output = std::clamp(unsaturated, -params_.max_rate, params_.max_rate);
  // Integrate only when that does not push further into saturation.
  const bool saturated_same_way =
      (unsaturated > params_.max_rate && e > 0.0) || (unsaturated < -params_.max_rate && e < 0.0);
  if (!saturated_same_way && dt_s > 0.0) {
    integral_ = std::clamp(integral_ + e * dt_s, -params_.max_integral, params_.max_integral);
  }
  return output;
}

void AxisPid::reset() {
  integral_ = 0.0;
  last_error_ = 0.0;
  has_last_ = false;
}

GimbalRates GimbalPid::command(double pan_error, double tilt_error, double pan_feed_forward,
                               double tilt_feed_forward, double dt_s) {
  return {pan_.command(pan_error, pan_feed_forward, dt_s),
          tilt_.command(tilt_error, tilt_feed_forward, dt_s)};
}

void GimbalPid::reset() {
  pan_.reset();
  tilt_.reset();
}

}  // namespace flisp::tracker

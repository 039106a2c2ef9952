#include "components/sim_gimbal/gimbal_model.h"

#include <algorithm>
#include <cmath>

namespace flisp::sim {

GimbalModel::GimbalModel(const GimbalParams& params)
    : params_(params),
      pan_(std::remainder(params.initial_pan_rad, 2.0 * M_PI)),
      tilt_(std::clamp(params.initial_tilt_rad, params.tilt_min_rad, params.tilt_max_rad)) {}

void GimbalModel::command(double pan_rate_radps, double tilt_rate_radps, double t_s) {
  commanded_pan_rate_ = std::clamp(pan_rate_radps, -params_.max_rate_radps, params_.max_rate_radps);
  commanded_tilt_rate_ =
      std::clamp(tilt_rate_radps, -params_.max_rate_radps, params_.max_rate_radps);
  command_time_s_ = t_s;
  commanded_ = true;
}

double GimbalModel::toward(double rate, double target, double dt_s) const {
  const double change = params_.max_accel_radps2 * dt_s;
  return rate + std::clamp(target - rate, -change, change);
}

void GimbalModel::step(double dt_s, double t_s) {
  if (dt_s <= 0.0) return;
  const bool fresh = commanded_ && t_s - command_time_s_ <= params_.command_timeout_s;
  const double pan_target = fresh ? commanded_pan_rate_ : 0.0;
  const double tilt_target = fresh ? commanded_tilt_rate_ : 0.0;

  const double pan_rate = toward(pan_rate_, pan_target, dt_s);
  pan_ = std::remainder(pan_ + 0.5 * (pan_rate_ + pan_rate) * dt_s, 2.0 * M_PI);
  pan_rate_ = pan_rate;

  const double tilt_rate = toward(tilt_rate_, tilt_target, dt_s);
  tilt_ += 0.5 * (tilt_rate_ + tilt_rate) * dt_s;
  tilt_rate_ = tilt_rate;
  // The end stops: the axis stops there, and a command into the stop does nothing.
  if (tilt_ >= params_.tilt_max_rad) {
    tilt_ = params_.tilt_max_rad;
    tilt_rate_ = std::min(tilt_rate_, 0.0);
  } else if (tilt_ <= params_.tilt_min_rad) {
    tilt_ = params_.tilt_min_rad;
    tilt_rate_ = std::max(tilt_rate_, 0.0);
  }
}

}  // namespace flisp::sim

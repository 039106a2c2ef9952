#include "components/mavlink_bridge/setpoint_limiter.h"

#include <algorithm>
#include <cmath>

namespace flisp::mavlink_bridge {

namespace {
// A setpoint already saturated by the follower (in another frame) may exceed
// a limit by rounding: that is not a cut worth counting or logging.
constexpr double kTolerance = 1e-6;

// Scales the horizontal part of `v` down to `limit`; true if it was over.
bool clamp_horizontal(Eigen::Vector3d& v, double limit) {
  const double norm = std::hypot(v.x(), v.y());
  if (norm <= limit + kTolerance) return false;
  v.x() *= limit / norm;
  v.y() *= limit / norm;
  return true;
}
}  // namespace

LimitedSetpoint SetpointLimiter::limit(const Eigen::Vector3d& velocity, double yaw_rate, double now_s) {
  LimitedSetpoint out;
  Eigen::Vector3d v = velocity;
  out.speed_limited = clamp_horizontal(v, params_.max_horizontal_speed_mps);
  const double vz = std::clamp(v.z(), -params_.max_down_speed_mps, params_.max_up_speed_mps);
  out.speed_limited |= std::abs(vz - v.z()) > kTolerance;
  v.z() = vz;
  out.yaw_rate = std::clamp(yaw_rate, -params_.max_yaw_rate_rps, params_.max_yaw_rate_rps);
  out.speed_limited |= std::abs(out.yaw_rate - yaw_rate) > kTolerance;

  // The first command after start or a hold ramps from zero over the time since
  // then, at most 0.1 s (a stream of at least 10 Hz).
  const double dt = previous_s_ ? std::clamp(now_s - *previous_s_, 0.0, 0.1) : 0.05;
  Eigen::Vector3d change = v - previous_;
  const double vertical = std::clamp(change.z(), -params_.max_vertical_accel_mps2 * dt, params_.max_vertical_accel_mps2 * dt);
  out.accel_limited = clamp_horizontal(change, params_.max_horizontal_accel_mps2 * dt) ||
                      std::abs(vertical - change.z()) > kTolerance;
  change.z() = vertical;
  out.velocity = previous_ + change;
  previous_ = out.velocity;
  previous_s_ = now_s;
  return out;
}

void SetpointLimiter::hold(double now_s) {
  previous_.setZero();
  previous_s_ = now_s;
}

}  // namespace flisp::mavlink_bridge

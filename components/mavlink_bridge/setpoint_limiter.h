// Speed and acceleration limits on the velocity setpoints the bridge sends
// (from config): the horizontal norm, the climb and descent rates and the yaw
// rate are clamped, then the change from the previous command is bounded by
// the accelerations × the time since it. A hold is not limited: it is zero
// at once (PX4 brakes with its own limits) and the next command ramps up from zero.
#pragma once

#include <Eigen/Core>
#include <optional>

namespace flisp::mavlink_bridge {

struct LimitParams {
  double max_horizontal_speed_mps = 2.0;
  double max_up_speed_mps = 1.0;
  double max_down_speed_mps = 1.0;
  double max_yaw_rate_rps = 0.8;
  double max_horizontal_accel_mps2 = 1.5;
  double max_vertical_accel_mps2 = 1.0;
};

struct LimitedSetpoint {
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  ///< FLU (level body) [m/s]
  double yaw_rate = 0;                                 ///< [rad/s]
  bool speed_limited = false;
  bool accel_limited = false;
};

class SetpointLimiter {
 public:
  explicit SetpointLimiter(const LimitParams& params) : params_(params) {}

  /// The setpoint within the limits, `now_s` the time it is sent.
  LimitedSetpoint limit(const Eigen::Vector3d& velocity, double yaw_rate, double now_s);
  /// A hold was sent at `now_s`: the next command starts from zero.
  void hold(double now_s);

 private:
  LimitParams params_;
  Eigen::Vector3d previous_ = Eigen::Vector3d::Zero();
  std::optional<double> previous_s_;
};

}  // namespace flisp::mavlink_bridge

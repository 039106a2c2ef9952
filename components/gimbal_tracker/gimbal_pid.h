// Pan/tilt rate commands that keep the head on the UAV: per axis, a PID on
// the pointing error plus the feed-forward of the rate at which the target's
// direction turns. For pan that rate is the target's bearing rate relative to
// the UGV minus the UGV's own yaw rate (the head sits on the turning
// vehicle). The output saturates at the head's rate limit; the integral only
// grows while the output is not saturated in its direction (anti-windup by
// conditional integration) and within its own bound; errors inside the
// deadband command no correction, so the head does not hunt around a still
// target on sensor noise.
#pragma once

namespace flisp::tracker {

struct AxisPidParams {
  double kp = 4.0;            ///< [1/s]
  double ki = 0.5;            ///< [1/s^2]
  double kd = 0.0;            ///< [-]
  double max_rate = 1.5;      ///< saturation [rad/s]
  double max_integral = 0.2;  ///< bound of the integral [rad*s]
  double deadband = 0.002;    ///< [rad]
};

class AxisPid {
 public:
  explicit AxisPid(const AxisPidParams& params) : params_(params) {}

  /// Rate command for pointing error `error` [rad] (target minus current),
  /// feed-forward `feed_forward` [rad/s], after dt_s since the last call.
  double command(double error, double feed_forward, double dt_s);
  void reset();
  double integral() const { return integral_; }

 private:
  AxisPidParams params_;
  double integral_ = 0.0;
  double last_error_ = 0.0;
  bool has_last_ = false;
};

/// Pan feed-forward: the target's bearing rate (from its velocity relative to
/// the UGV, in a frame that does not turn with it) minus the UGV's yaw rate.
inline double pan_feed_forward(double target_bearing_rate, double ugv_yaw_rate) {
  return target_bearing_rate - ugv_yaw_rate;
}

struct GimbalRates {
  double pan_rate = 0.0;
  double tilt_rate = 0.0;
};

class GimbalPid {
 public:
  GimbalPid(const AxisPidParams& pan, const AxisPidParams& tilt) : pan_(pan), tilt_(tilt) {}

  /// Errors of pan (wrapped) and tilt [rad] and each axis's feed-forward [rad/s].
  GimbalRates command(double pan_error, double tilt_error, double pan_feed_forward,
                      double tilt_feed_forward, double dt_s);
  void reset();

 private:
  AxisPid pan_;
  AxisPid tilt_;
};

}  // namespace flisp::tracker

// A two-axis pan/tilt head driven by rate commands: each axis reaches the
// commanded rate within an acceleration limit; tilt stops at its end stops;
// pan turns without limit (slip ring). Commands older than a timeout count as
// zero rate, so a silent tracker leaves the head still rather than spinning.
#pragma once

namespace flisp::sim {

struct GimbalParams {
  double max_rate_radps = 1.5;     ///< each axis
  double max_accel_radps2 = 6.0;   ///< each axis
  double tilt_min_rad = -0.35;     ///< end stops; 0 = horizontal, positive up
  double tilt_max_rad = 1.40;
  double command_timeout_s = 0.5;  ///< no command for this long: commanded rates are zero
  double initial_pan_rad = 0.0;
  double initial_tilt_rad = 0.0;
};

class GimbalModel {
 public:
  explicit GimbalModel(const GimbalParams& params);

  /// Rate command received at time t_s (positive pan: counter-clockwise from above; tilt: up).
  void command(double pan_rate_radps, double tilt_rate_radps, double t_s);
  /// Advances by dt_s, ending at time t_s.
  void step(double dt_s, double t_s);

  double pan() const { return pan_; }            ///< (-pi, pi], 0 = forward
  double tilt() const { return tilt_; }
  double pan_rate() const { return pan_rate_; }  ///< achieved rates
  double tilt_rate() const { return tilt_rate_; }

 private:
  double toward(double rate, double target, double dt_s) const;

  GimbalParams params_;
  double pan_ = 0.0;
  double tilt_ = 0.0;
  double pan_rate_ = 0.0;
  double tilt_rate_ = 0.0;
  double commanded_pan_rate_ = 0.0;
  double commanded_tilt_rate_ = 0.0;
  double command_time_s_ = 0.0;
  bool commanded_ = false;
};

}  // namespace flisp::sim

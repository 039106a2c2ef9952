// The vehicle's local odometry: planar dead reckoning from the wheel encoders
// (with a scale error; wheel slip is not seen) and the IMU's yaw rate (with its
// bias and noise), in an "odom" frame that is the vehicle's start pose. The
// pose drifts without bound; its covariance grows with the distance driven.
//
//   yaw += w_z dt      s = (1 + e) v_wheel dt
//   x += s cos(yaw_mid)   y += s sin(yaw_mid)
#pragma once

#include <array>

namespace flisp::sim {

struct WheelOdometryErrors {
  double encoder_scale_error = 0.01;   ///< measured / true wheel speed - 1
  double xy_sigma_per_sqrt_m = 0.05;   ///< reported sigma of x and y after 1 m [m]
  double yaw_sigma_per_sqrt_m = 0.01;  ///< reported sigma of yaw after 1 m [rad]
};

class WheelOdometry {
 public:
  explicit WheelOdometry(const WheelOdometryErrors& errors) : errors_(errors) {}

  /// One step: the wheels' true speed (the encoders scale it) and the measured
  /// yaw rate about base_link z.
  void update(double wheel_speed_mps, double measured_yaw_rate_rps, double dt_s);

  double x_m() const { return x_; }
  double y_m() const { return y_; }
  double yaw_rad() const { return yaw_; }
  double speed_mps() const { return speed_; }        ///< as the encoders measure it
  double yaw_rate_rps() const { return yaw_rate_; }  ///< as the IMU measures it
  double distance_m() const { return distance_; }
  /// Row-major 6x6 of (x, y, z, roll, pitch, yaw); z, roll and pitch are not
  /// estimated and carry a large variance.
  std::array<double, 36> pose_covariance() const;
  /// Row-major 6x6 of (vx, vy, vz, wx, wy, wz) in base_link.
  std::array<double, 36> twist_covariance() const;

 private:
  WheelOdometryErrors errors_;
  double x_ = 0.0;
  double y_ = 0.0;
  double yaw_ = 0.0;
  double speed_ = 0.0;
  double yaw_rate_ = 0.0;
  double distance_ = 0.0;
};

}  // namespace flisp::sim

// The LiDAR's IMU on the simulated vehicle: specific force and angular rate in
// the IMU frame, from the exact motion of its mounting point.
//
//   f = R_imu^T (a_imu - g) + b_a + n_a + v_a      g = (0, 0, -9.81) world
//   w = w_imu             + b_g + n_g + v_g
//
// a_imu and w_imu are centred finite differences of the IMU frame's poses at
// the physics step (frame_differentiator.h), so lever-arm and centripetal
// terms come out on their own; being centred, each reading describes the
// step before the latest pose, and is stamped so. b: turn-on bias plus a
// random walk; n: white noise (sigma per sample); v: vibration, a sinusoid
// whose amplitude grows linearly with the wheel speed.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <random>

#include "components/sim_ugv/frame_differentiator.h"

namespace flisp::sim {

struct ImuMount {
  Eigen::Vector3d position_m{0.3, 0.0, 1.1};               ///< IMU origin in base_link
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  ///< IMU frame -> base_link
};

struct ImuErrors {
  double accel_noise_mps2 = 0.02;  ///< white noise, sigma per sample and axis
  double gyro_noise_rps = 0.002;
  double accel_bias_mps2 = 0.05;  ///< turn-on bias, sigma per axis
  double gyro_bias_rps = 0.002;
  double accel_bias_walk_mps2_per_sqrt_s = 0.001;  ///< bias random walk
  double gyro_bias_walk_rps_per_sqrt_s = 0.0001;
  double vibration_accel_mps2_per_mps = 0.3;  ///< amplitude per m/s of wheel speed
  double vibration_gyro_rps_per_mps = 0.01;
  double vibration_frequency_hz = 12.0;  ///< below half the sample rate
};

struct ImuSample {
  double t_s = 0.0;
  Eigen::Vector3d specific_force = Eigen::Vector3d::Zero();  ///< [m/s^2], IMU frame
  Eigen::Vector3d angular_rate = Eigen::Vector3d::Zero();    ///< [rad/s], IMU frame
};

class ImuModel {
 public:
  static constexpr double kGravity = 9.81;

  ImuModel(const ImuMount& mount, const ImuErrors& errors, uint64_t seed);

  /// The vehicle at rest at this base_link pose at time t.
  void reset(double t_s, const Eigen::Vector3d& base_position,
             const Eigen::Matrix3d& base_rotation);
  /// Takes the base_link pose at time t, one physics step of dt after the
  /// previous one, and returns the reading at the previous pose (time t - dt),
  /// the wheels then turning at `wheel_speed_mps`.
  ImuSample measure(double t_s, double dt_s, const Eigen::Vector3d& base_position,
                    const Eigen::Matrix3d& base_rotation, double wheel_speed_mps);

  /// The last reading without any error (for tests and the docs' equations).
  const ImuSample& truth() const { return truth_; }
  const Eigen::Vector3d& accel_bias() const { return accel_bias_; }
  const Eigen::Vector3d& gyro_bias() const { return gyro_bias_; }

 private:
  Eigen::Vector3d gaussian(double sigma);

  ImuMount mount_;
  ImuErrors errors_;
  std::mt19937_64 rng_;
  FrameDifferentiator motion_;
  Eigen::Vector3d accel_bias_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d gyro_bias_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d vibration_phase_ = Eigen::Vector3d::Zero();  ///< per axis, so axes differ
  ImuSample truth_;
};

}  // namespace flisp::sim

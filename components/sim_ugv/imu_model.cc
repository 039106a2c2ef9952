#include "components/sim_ugv/imu_model.h"

#include <cmath>

namespace flisp::sim {

ImuModel::ImuModel(const ImuMount& mount, const ImuErrors& errors, uint64_t seed)
    : mount_(mount), errors_(errors), rng_(seed) {
  accel_bias_ = gaussian(errors_.accel_bias_mps2);
  gyro_bias_ = gaussian(errors_.gyro_bias_rps);
  std::uniform_real_distribution<double> phase(0.0, 2.0 * M_PI);
  for (int axis = 0; axis < 3; ++axis) vibration_phase_(axis) = phase(rng_);
}

Eigen::Vector3d ImuModel::gaussian(double sigma) {
  if (sigma <= 0.0) return Eigen::Vector3d::Zero();
  std::normal_distribution<double> normal(0.0, sigma);
  const double x = normal(rng_);
  const double y = normal(rng_);
  const double z = normal(rng_);
  return {x, y, z};
}

void ImuModel::reset(double t_s, const Eigen::Vector3d& base_position,
                     const Eigen::Matrix3d& base_rotation) {
  const Eigen::Matrix3d rotation = base_rotation * mount_.rotation;
  motion_.reset(base_position + base_rotation * mount_.position_m, rotation);
  truth_.t_s = t_s;
  truth_.specific_force = rotation.transpose() * Eigen::Vector3d(0.0, 0.0, kGravity);
  truth_.angular_rate.setZero();
}

ImuSample ImuModel::measure(double t_s, double dt_s, const Eigen::Vector3d& base_position,
                            const Eigen::Matrix3d& base_rotation, double wheel_speed_mps) {
  motion_.push(base_position + base_rotation * mount_.position_m, base_rotation * mount_.rotation,
               dt_s);
  const Eigen::Vector3d gravity(0.0, 0.0, -kGravity);
  truth_.t_s = t_s - dt_s;
  truth_.specific_force =
      motion_.previous_rotation().transpose() * (motion_.previous_acceleration() - gravity);
  truth_.angular_rate = motion_.previous_angular_velocity();

  accel_bias_ += gaussian(errors_.accel_bias_walk_mps2_per_sqrt_s * std::sqrt(dt_s));
  gyro_bias_ += gaussian(errors_.gyro_bias_walk_rps_per_sqrt_s * std::sqrt(dt_s));
  const double speed = std::abs(wheel_speed_mps);
  const double angle = 2.0 * M_PI * errors_.vibration_frequency_hz * truth_.t_s;
  const Eigen::Vector3d wave((vibration_phase_.array() + angle).sin());

  ImuSample sample;
  sample.t_s = truth_.t_s;
  sample.specific_force = truth_.specific_force + accel_bias_ + gaussian(errors_.accel_noise_mps2) +
                          errors_.vibration_accel_mps2_per_mps * speed * wave;
  sample.angular_rate = truth_.angular_rate + gyro_bias_ + gaussian(errors_.gyro_noise_rps) +
                        errors_.vibration_gyro_rps_per_mps * speed * wave;
  return sample;
}

}  // namespace flisp::sim

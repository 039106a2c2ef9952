// Velocity, acceleration and angular velocity of a moving frame from its poses
// at consecutive physics steps. The vehicle's twist and the IMU's readings
// both come from here, so they agree with the published poses step by step.
//
// Velocity and angular velocity are the means over the last step (backward
// differences, what the twist of a pose reports). The IMU's acceleration and
// angular rate are centred differences at the previous pose, exact to second
// order (a steady turn gives exactly v w sideways, nothing forwards), at the
// price of describing the previous step rather than the latest.
#pragma once

#include <Eigen/Core>

namespace flisp::sim {

class FrameDifferentiator {
 public:
  /// Starts at rest at this pose.
  void reset(const Eigen::Vector3d& position, const Eigen::Matrix3d& rotation);
  /// The pose one step of `dt_s` (> 0) after the previous one.
  void push(const Eigen::Vector3d& position, const Eigen::Matrix3d& rotation, double dt_s);

  /// World frame [m/s], mean over the last step.
  const Eigen::Vector3d& velocity() const { return velocity_; }
  /// In the moving frame itself [rad/s], mean over the last step.
  const Eigen::Vector3d& angular_velocity() const { return angular_velocity_; }

  /// At the previous pose: world-frame acceleration [m/s^2], angular velocity
  /// in the frame [rad/s], and that pose's rotation (frame -> world).
  const Eigen::Vector3d& previous_acceleration() const { return previous_acceleration_; }
  const Eigen::Vector3d& previous_angular_velocity() const { return previous_angular_velocity_; }
  const Eigen::Matrix3d& previous_rotation() const { return previous_rotation_; }

 private:
  Eigen::Vector3d position_ = Eigen::Vector3d::Zero();
  Eigen::Matrix3d rotation_ = Eigen::Matrix3d::Identity();
  Eigen::Matrix3d previous_rotation_ = Eigen::Matrix3d::Identity();
  double dt_s_ = 0.0;  ///< of the last step; 0 before the first
  Eigen::Vector3d velocity_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d angular_velocity_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d previous_acceleration_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d previous_angular_velocity_ = Eigen::Vector3d::Zero();
};

}  // namespace flisp::sim

#include "components/sim_ugv/frame_differentiator.h"

#include <Eigen/Geometry>

namespace flisp::sim {

void FrameDifferentiator::reset(const Eigen::Vector3d& position, const Eigen::Matrix3d& rotation) {
  position_ = position;
  rotation_ = rotation;
  previous_rotation_ = rotation;
  dt_s_ = 0.0;
  velocity_.setZero();
  angular_velocity_.setZero();
  previous_acceleration_.setZero();
  previous_angular_velocity_.setZero();
}

void FrameDifferentiator::push(const Eigen::Vector3d& position, const Eigen::Matrix3d& rotation,
                               double dt_s) {
  const Eigen::Vector3d velocity = (position - position_) / dt_s;
  // The rotation of the step seen in the frame itself, as a rotation vector.
  const Eigen::AngleAxisd turn(rotation_.transpose() * rotation);
  const Eigen::Vector3d angular_velocity = turn.axis() * (turn.angle() / dt_s);
  // Before the first step the frame was at rest for as long as this step.
  const double previous_dt = dt_s_ > 0.0 ? dt_s_ : dt_s;
  previous_acceleration_ = 2.0 * (velocity - velocity_) / (dt_s + previous_dt);
  previous_angular_velocity_ =
      (angular_velocity * dt_s + angular_velocity_ * previous_dt) / (dt_s + previous_dt);
  previous_rotation_ = rotation_;
  velocity_ = velocity;
  angular_velocity_ = angular_velocity;
  position_ = position;
  rotation_ = rotation;
  dt_s_ = dt_s;
}

}  // namespace flisp::sim

#include "components/controllers/uav_state_in_odom.h"

#include <cmath>

namespace flisp::control {

UavState uav_state_in_odom(const Eigen::Isometry3d& odom_from_reference,
                           const Eigen::Isometry3d& reference_from_uav,
                           const Eigen::Vector3d& body_velocity) {
  const Eigen::Isometry3d odom_from_uav = odom_from_reference * reference_from_uav;
  const Eigen::Matrix3d& r = odom_from_uav.linear();
  return {odom_from_uav.translation(), r * body_velocity, std::atan2(r(1, 0), r(0, 0))};
}

Eigen::Vector3d odom_to_body_velocity(const Eigen::Vector3d& odom_velocity, double yaw_rad) {
  return Eigen::AngleAxisd(-yaw_rad, Eigen::Vector3d::UnitZ()) * odom_velocity;
}

}  // namespace flisp::control

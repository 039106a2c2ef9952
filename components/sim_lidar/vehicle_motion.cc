#include "components/sim_lidar/vehicle_motion.h"

namespace flisp::sim {

namespace {
Eigen::Matrix3d exp_so3(const Eigen::Vector3d& rotation_vector) {
  const double angle = rotation_vector.norm();
  if (angle < 1e-12) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(angle, rotation_vector / angle).toRotationMatrix();
}
}  // namespace

Eigen::Isometry3d VehicleMotion::at(int64_t t_ns) const {
  const double dt = static_cast<double>(t_ns - stamp_ns) * 1e-9;
  Eigen::Isometry3d moved = pose;
  moved.linear() = pose.linear() * exp_so3(angular_rps * dt);
  moved.translation() = pose.translation() + pose.linear() * exp_so3(angular_rps * (dt / 2)) *
                                                 linear_mps * dt;
  return moved;
}

}  // namespace flisp::sim

#include "components/gimbal_tracker/rig_calibration.h"

#include <cmath>

namespace flisp::tracker {

Eigen::Isometry3d RigCalibration::base_from_gimbal_base() const {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translate(mount_position);
  t.rotate(Eigen::AngleAxisd(mount_yaw_rad, Eigen::Vector3d::UnitZ()));
  return t;
}

Eigen::Isometry3d RigCalibration::base_from_head(double pan_rad, double tilt_rad) const {
  Eigen::Isometry3d t = base_from_gimbal_base();
  // Tilting up turns x towards z: a negative rotation about the (left) y axis.
  t.rotate(Eigen::AngleAxisd(pan_rad, Eigen::Vector3d::UnitZ()) *
           Eigen::AngleAxisd(-tilt_rad, Eigen::Vector3d::UnitY()));
  return t;
}

Eigen::Isometry3d RigCalibration::base_from_camera(double pan_rad, double tilt_rad) const {
  Eigen::Matrix3d r;
  r.col(0) = -Eigen::Vector3d::UnitY();  // optical x: right
  r.col(1) = -Eigen::Vector3d::UnitZ();  // optical y: down
  r.col(2) = Eigen::Vector3d::UnitX();   // optical z: forward
  Eigen::Isometry3d head_from_camera = Eigen::Isometry3d::Identity();
  head_from_camera.translate(camera_position);
  head_from_camera.rotate(r);
  return base_from_head(pan_rad, tilt_rad) * head_from_camera;
}

Eigen::Isometry3d RigCalibration::base_from_livox(double pan_rad, double tilt_rad) const {
  Eigen::Isometry3d head_from_livox = Eigen::Isometry3d::Identity();
  head_from_livox.translate(livox_position);
  return base_from_head(pan_rad, tilt_rad) * head_from_livox;
}

PointingAngles pointing_at(const RigCalibration& rig, const Eigen::Vector3d& target) {
  const Eigen::Vector3d d = rig.base_from_gimbal_base().inverse() * target;
  return {std::atan2(d.y(), d.x()), std::atan2(d.z(), std::hypot(d.x(), d.y()))};
}

double wrap_angle(double a) {
  a = std::remainder(a, 2.0 * M_PI);  // [-pi, pi]
  return a <= -M_PI ? a + 2.0 * M_PI : a;
}

}  // namespace flisp::tracker

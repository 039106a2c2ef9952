#include "components/sim_gimbal/rig_geometry.h"

namespace flisp::sim {

Eigen::Isometry3d RigGeometry::base_link_from_gimbal_base() const {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translate(mount_position);
  t.rotate(Eigen::AngleAxisd(mount_yaw_rad, Eigen::Vector3d::UnitZ()));
  return t;
}

Eigen::Isometry3d RigGeometry::gimbal_base_from_head(double pan_rad, double tilt_rad) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  // Tilting up turns x towards z: a negative rotation about the (left) y axis.
  t.rotate(Eigen::AngleAxisd(pan_rad, Eigen::Vector3d::UnitZ()) *
           Eigen::AngleAxisd(-tilt_rad, Eigen::Vector3d::UnitY()));
  return t;
}

Eigen::Isometry3d RigGeometry::head_from_camera_optical() const {
  Eigen::Matrix3d r;
  r.col(0) = -Eigen::Vector3d::UnitY();  // optical x: right
  r.col(1) = -Eigen::Vector3d::UnitZ();  // optical y: down
  r.col(2) = Eigen::Vector3d::UnitX();   // optical z: forward
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translate(camera_position);
  t.rotate(r);
  return t;
}

Eigen::Isometry3d RigGeometry::head_from_livox() const {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translate(livox_position);
  return t;
}

RigPoses rig_poses(const RigGeometry& rig, const Eigen::Isometry3d& world_from_base_link,
                   double pan_rad, double tilt_rad) {
  RigPoses poses;
  poses.world_from_head = world_from_base_link * rig.base_link_from_gimbal_base() *
                          RigGeometry::gimbal_base_from_head(pan_rad, tilt_rad);
  poses.world_from_camera_optical = poses.world_from_head * rig.head_from_camera_optical();
  poses.world_from_livox = poses.world_from_head * rig.head_from_livox();
  return poses;
}

}  // namespace flisp::sim

// Frames of the gimbal rig on the UGV:
//
//   world ─(UGV ground truth)─ base_link ─(mount)─ gimbal_base ─(pan, tilt)─ gimbal_head
//   gimbal_head ─(offset)─ camera_optical   (z along the head's x, x right, y down)
//   gimbal_head ─(offset)─ livox            (Mid-70 frame: x along the head's x, FLU)
//
// gimbal_base is FLU, turned by mount yaw on the vehicle; pan turns about its
// z axis (counter-clockwise from above), tilt about the panned y axis (up
// positive), both axes through its origin. At pan = tilt = 0 the head looks
// along the base's x.
#pragma once

#include <Eigen/Geometry>

namespace flisp::sim {

struct RigGeometry {
  Eigen::Vector3d mount_position{0.0, 0.0, 1.15};  ///< gimbal_base in base_link [m]
  double mount_yaw_rad = 0.0;
  Eigen::Vector3d camera_position{0.06, 0.0, 0.04};  ///< camera centre in gimbal_head [m]
  Eigen::Vector3d livox_position{0.06, 0.0, -0.05};  ///< Mid-70 origin in gimbal_head [m]

  Eigen::Isometry3d base_link_from_gimbal_base() const;
  static Eigen::Isometry3d gimbal_base_from_head(double pan_rad, double tilt_rad);
  Eigen::Isometry3d head_from_camera_optical() const;
  Eigen::Isometry3d head_from_livox() const;
};

/// The world poses of the rig's sensors for a UGV pose and gimbal angles.
struct RigPoses {
  Eigen::Isometry3d world_from_head;
  Eigen::Isometry3d world_from_camera_optical;
  Eigen::Isometry3d world_from_livox;
};
RigPoses rig_poses(const RigGeometry& rig, const Eigen::Isometry3d& world_from_base_link,
                   double pan_rad, double tilt_rad);

}  // namespace flisp::sim

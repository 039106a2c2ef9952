// The tracker's own calibration of the gimbal rig on the UGV: where the
// gimbal sits on the vehicle and where the camera and the short-range LiDAR
// sit on its head. On the real rig these come from calibration; the defaults
// are the simulator's rig (docs/components/sim_gimbal.md, "Frames"):
//
//   base_link ─(mount)─ gimbal_base ─(pan, tilt)─ gimbal_head
//   gimbal_head ─(offset)─ camera_optical   z along the head's x, x right, y down
//   gimbal_head ─(offset)─ livox            x along the head's x, FLU
//
// Pan turns about gimbal_base's z (counter-clockwise from above, 0 forward),
// tilt about the panned y axis (positive up), both axes through its origin.
#pragma once

#include <Eigen/Geometry>

namespace flisp::tracker {

struct RigCalibration {
  Eigen::Vector3d mount_position{0.0, 0.0, 1.15};  ///< gimbal_base in base_link [m]
  double mount_yaw_rad = 0.0;
  Eigen::Vector3d camera_position{0.06, 0.0, 0.04};  ///< camera centre in gimbal_head [m]
  Eigen::Vector3d livox_position{0.06, 0.0, -0.05};  ///< LiDAR origin in gimbal_head [m]

  Eigen::Isometry3d base_from_gimbal_base() const;
  Eigen::Isometry3d base_from_head(double pan_rad, double tilt_rad) const;
  Eigen::Isometry3d base_from_camera(double pan_rad, double tilt_rad) const;
  Eigen::Isometry3d base_from_livox(double pan_rad, double tilt_rad) const;
};

/// Pan and tilt that point the head's x axis at `target` (in base_link).
struct PointingAngles {
  double pan_rad = 0.0;
  double tilt_rad = 0.0;
};
PointingAngles pointing_at(const RigCalibration& rig, const Eigen::Vector3d& target);

/// Angle wrapped to (-pi, pi].
double wrap_angle(double a);

}  // namespace flisp::tracker

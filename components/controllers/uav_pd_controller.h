// The UAV's outer loop (paper section IV-C): a feed-forward PD controller on
// the trajectory in world ENU,
//
//   v_cmd = v_ref(t) + Kp (p_ref(t) - p) + Kd (v_ref(t) - v)
//   yaw_rate = yaw_rate_ref + Kp_yaw wrap(yaw_ref - yaw)
//
// saturated to the limits: the horizontal norm (keeping the direction), climb
// and descent separately, and the yaw rate.
#pragma once

#include <Eigen/Core>

#include "components/trajectory/trajectory.h"

namespace flisp::control {

struct UavControllerParams {
  double kp = 1.0;      ///< [1/s] position error -> velocity
  double kd = 0.3;      ///< velocity error -> velocity
  double kp_yaw = 1.0;  ///< [1/s]
  bool track_yaw = true;  ///< false: yaw rate 0 (keep the heading)
  double max_horizontal_speed_mps = 2.0;
  double max_up_speed_mps = 1.0;
  double max_down_speed_mps = 1.0;
  double max_yaw_rate_rps = 0.8;
};

struct UavState {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< world
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  ///< world
  double yaw_rad = 0.0;
};

struct UavCommand {
  Eigen::Vector3d linear = Eigen::Vector3d::Zero();  ///< world ENU [m/s]
  double yaw_rate_rps = 0.0;
  bool saturated = false;
  double position_error_m = 0.0;  ///< |p_ref - p|
};

UavCommand uav_command(const trajectory::TrajectoryState& reference, const UavState& state,
                       const UavControllerParams& params);

}  // namespace flisp::control

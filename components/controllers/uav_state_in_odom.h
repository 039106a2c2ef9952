// The UAV's state in the UGV's odometry frame, where its trajectories are,
// from a pose measured in some reference frame (odom itself, or the UGV's
// base_link for the gimbal tracker's UAV-relative-to-UGV estimate, whose pose
// in odom is the UGV odometry at the measurement's stamp); and the velocity
// command turned back into the UAV's body.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "components/controllers/uav_pd_controller.h"

namespace flisp::control {

/// `reference_from_uav`: the UAV's pose in the reference frame;
/// `body_velocity`: its velocity in its own body frame.
UavState uav_state_in_odom(const Eigen::Isometry3d& odom_from_reference,
                           const Eigen::Isometry3d& reference_from_uav,
                           const Eigen::Vector3d& body_velocity);

/// An odom-frame velocity as a body (FLU) velocity setpoint of a UAV at
/// `yaw_rad` in odom: turned by -yaw about z, so the vertical stays vertical
/// (the UAV turns a body setpoint by its own yaw, PX4's body-frame offboard
/// velocity and sim/uav alike).
Eigen::Vector3d odom_to_body_velocity(const Eigen::Vector3d& odom_velocity, double yaw_rad);

}  // namespace flisp::control

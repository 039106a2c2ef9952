// The UGV's outer loop (paper section IV-C): a feed-forward PD controller on
// the trajectory, for a non-holonomic vehicle in its base frame. The reference
// (position, velocity, acceleration, yaw) is compared with the odometry pose
// in base_link; the commands are forward speed and yaw rate (base_link FLU):
//
//   e = R(psi)^T (p_ref - p) = (e_along, e_cross),   e_psi = wrap(psi_ref - psi)
//   v     = v_ff cos(e_psi) + Kp_along e_along + Kd (v_ff - v)
//   omega = omega_ff + Kp_cross v_ff e_cross + Kp_heading sin(e_psi) + Kd_yaw (omega_ff - omega)
//
// v_ff = |v_ref| in the plane and omega_ff = the reference yaw rate (speed
// times curvature) are the feed-forward terms; the cross-track term is
// scaled by the speed (Kanayama's form), so a vehicle at rest does not spin
// for a lateral offset. Both outputs saturate to the vehicle's limits.
#pragma once

#include "components/controllers/angles.h"
#include "components/trajectory/trajectory.h"

namespace flisp::control {

struct UgvControllerParams {
  double kp_along = 0.8;    ///< [1/s] along-track position error -> speed
  double kp_cross = 0.6;    ///< [1/m^2] cross-track error times speed -> yaw rate
  double kp_heading = 1.2;  ///< [1/s] heading error -> yaw rate
  double kd_speed = 0.2;    ///< speed error -> speed
  double kd_yaw_rate = 0.0; ///< yaw-rate error -> yaw rate
  double max_speed_mps = 1.0;
  double max_reverse_speed_mps = 0.0;  ///< 0: never reverse
  double max_yaw_rate_rps = 0.5;
};

/// The vehicle as the odometry gives it, planar.
struct UgvState {
  double x_m = 0.0;
  double y_m = 0.0;
  double yaw_rad = 0.0;
  double forward_mps = 0.0;  ///< base_link x speed
  double yaw_rate_rps = 0.0;
};

struct UgvCommand {
  double forward_mps = 0.0;
  double yaw_rate_rps = 0.0;
  bool saturated = false;  ///< a limit cut either output
  double along_error_m = 0.0;
  double cross_error_m = 0.0;  ///< left of the vehicle +
  double heading_error_rad = 0.0;
};

UgvCommand ugv_command(const trajectory::TrajectoryState& reference, const UgvState& state,
                       const UgvControllerParams& params);

}  // namespace flisp::control

#include "components/controllers/ugv_pd_controller.h"

#include <algorithm>
#include <cmath>

namespace flisp::control {

UgvCommand ugv_command(const trajectory::TrajectoryState& reference, const UgvState& state,
                       const UgvControllerParams& params) {
  UgvCommand command;
  const double c = std::cos(state.yaw_rad), s = std::sin(state.yaw_rad);
  const double dx = reference.position.x() - state.x_m;
  const double dy = reference.position.y() - state.y_m;
  command.along_error_m = c * dx + s * dy;
  command.cross_error_m = -s * dx + c * dy;
  command.heading_error_rad = wrap_angle(reference.yaw_rad - state.yaw_rad);

  const double v_ff = reference.velocity.head<2>().norm();
  const double omega_ff = reference.yaw_rate_rps;
  const double v = v_ff * std::cos(command.heading_error_rad) +
                   params.kp_along * command.along_error_m +
                   params.kd_speed * (v_ff - state.forward_mps);
  const double omega = omega_ff + params.kp_cross * v_ff * command.cross_error_m +
                       params.kp_heading * std::sin(command.heading_error_rad) +
                       params.kd_yaw_rate * (omega_ff - state.yaw_rate_rps);
  command.forward_mps = std::clamp(v, -params.max_reverse_speed_mps, params.max_speed_mps);
  command.yaw_rate_rps = std::clamp(omega, -params.max_yaw_rate_rps, params.max_yaw_rate_rps);
  command.saturated = command.forward_mps != v || command.yaw_rate_rps != omega;
  return command;
}

}  // namespace flisp::control

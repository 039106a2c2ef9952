#include "components/controllers/uav_pd_controller.h"

#include <algorithm>
#include <cmath>

#include "components/controllers/angles.h"

namespace flisp::control {

UavCommand uav_command(const trajectory::TrajectoryState& reference, const UavState& state,
                       const UavControllerParams& params) {
  UavCommand command;
  const Eigen::Vector3d error = reference.position - state.position;
  command.position_error_m = error.norm();
  const Eigen::Vector3d v = reference.velocity + params.kp * error +
                            params.kd * (reference.velocity - state.velocity);
  command.linear = v;
  const double horizontal = v.head<2>().norm();
  if (horizontal > params.max_horizontal_speed_mps) {
    command.linear.head<2>() *= params.max_horizontal_speed_mps / horizontal;
  }
  command.linear.z() = std::clamp(v.z(), -params.max_down_speed_mps, params.max_up_speed_mps);
  double yaw_rate = 0.0;
  if (params.track_yaw) {
    yaw_rate = reference.yaw_rate_rps + params.kp_yaw * wrap_angle(reference.yaw_rad - state.yaw_rad);
  }
  command.yaw_rate_rps = std::clamp(yaw_rate, -params.max_yaw_rate_rps, params.max_yaw_rate_rps);
  command.saturated = (command.linear - v).norm() > 0.0 || command.yaw_rate_rps != yaw_rate;
  return command;
}

}  // namespace flisp::control

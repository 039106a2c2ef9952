#include "components/controllers/ugv_stop_ramp.h"

#include <cmath>

namespace flisp::control {

void UgvStopRamp::track(const UgvCommand& command, double t_s) {
  from_ = command;
  from_t_s_ = t_s;
  moving_ = command.forward_mps != 0.0 || command.yaw_rate_rps != 0.0;
}

std::optional<UgvCommand> UgvStopRamp::brake(double t_s) {
  if (!moving_) return std::nullopt;
  const double v0 = std::abs(from_.forward_mps);
  const double v = v0 - max_brake_mps2_ * std::max(0.0, t_s - from_t_s_);
  if (v <= 0.0) {
    moving_ = false;
    return std::nullopt;
  }
  UgvCommand command;
  command.forward_mps = std::copysign(v, from_.forward_mps);
  command.yaw_rate_rps = from_.yaw_rate_rps * v / v0;
  return command;
}

}  // namespace flisp::control

#include "components/controllers/progress_sync.h"

#include <algorithm>
#include <cmath>

namespace flisp::control {
namespace {

double smoothstep(double u) {
  u = std::clamp(u, 0.0, 1.0);
  return u * u * (3.0 - 2.0 * u);
}

}  // namespace

double progress_rate(double lead_m, const ProgressSyncParams& params) {
  const double x = (lead_m - params.target_lead_m) / params.lead_window_m;
  if (x >= 0.0) return 1.0 - smoothstep(x);
  return 1.0 + (params.catch_up_rate - 1.0) * smoothstep(-x);
}

double rate_within_limits(double rate, const trajectory::TrajectoryState& state,
                          const trajectory::Limits& limits) {
  const double speed = state.velocity.norm();
  const double accel = state.acceleration.norm();
  if (speed > 0.0) rate = std::min(rate, limits.max_speed_mps / speed);
  if (accel > 0.0) rate = std::min(rate, std::sqrt(limits.max_accel_mps2 / accel));
  return std::max(rate, 0.0);
}

trajectory::TrajectoryState at_rate(const trajectory::TrajectoryState& state, double rate) {
  trajectory::TrajectoryState scaled = state;
  scaled.velocity *= rate;
  scaled.acceleration *= rate * rate;
  scaled.yaw_rate_rps *= rate;
  return scaled;
}

}  // namespace flisp::control

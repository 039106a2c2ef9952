#include "components/trajectory/trajectory.h"

#include <algorithm>
#include <cmath>

namespace flisp::trajectory {

void set_heading(TrajectoryState& state, double fallback_yaw_rad) {
  const double vx = state.velocity.x();
  const double vy = state.velocity.y();
  const double speed2 = vx * vx + vy * vy;
  if (speed2 < 1e-8) {
    // At rest the acceleration gives the direction the vehicle sets off in.
    const double ax = state.acceleration.x();
    const double ay = state.acceleration.y();
    state.yaw_rad = ax * ax + ay * ay > 1e-8 ? std::atan2(ay, ax) : fallback_yaw_rad;
    state.yaw_rate_rps = 0.0;
    return;
  }
  state.yaw_rad = std::atan2(vy, vx);
  // d/dt atan2(vy, vx) = (vx ay - vy ax) / |v|^2.
  state.yaw_rate_rps = (vx * state.acceleration.y() - vy * state.acceleration.x()) / speed2;
}

SampledPeaks sampled_peaks(const Trajectory& trajectory, double step_s) {
  SampledPeaks peaks;
  const double duration = trajectory.duration_s();
  const int steps = std::max(1, static_cast<int>(std::ceil(duration / step_s)));
  for (int i = 0; i <= steps; ++i) {
    const TrajectoryState s = trajectory.sample(duration * i / steps);
    peaks.speed_mps = std::max(peaks.speed_mps, s.velocity.norm());
    peaks.accel_mps2 = std::max(peaks.accel_mps2, s.acceleration.norm());
  }
  return peaks;
}

}  // namespace flisp::trajectory

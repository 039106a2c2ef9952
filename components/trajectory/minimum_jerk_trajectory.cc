#include "components/trajectory/minimum_jerk_trajectory.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace flisp::trajectory {
namespace {

// First durations: the times at which a trapezoidal speed profile along the
// polyline (from the start speed, at most v_max, accelerating and braking at
// a_max, to rest at the end) passes each waypoint. Reallocation then
// stretches what the quintics still push over a limit.
std::vector<double> initial_durations(const std::vector<Eigen::Vector3d>& points, double v0,
                                      const Limits& limits) {
  const double a = limits.max_accel_mps2;
  std::vector<double> arc{0.0};
  for (std::size_t i = 1; i < points.size(); ++i) arc.push_back(arc.back() + (points[i] - points[i - 1]).norm());
  const double length = arc.back();
  if (length < 1e-9) return std::vector<double>(arc.size() - 1, 0.05);
  v0 = std::min(v0, limits.max_speed_mps);
  double v_peak = limits.max_speed_mps;
  double s_up = (v_peak * v_peak - v0 * v0) / (2.0 * a);
  const double s_down = v_peak * v_peak / (2.0 * a);
  if (s_up + s_down > length) {
    v_peak = std::sqrt(std::max(v0 * v0, (2.0 * a * length + v0 * v0) / 2.0));
    s_up = (v_peak * v_peak - v0 * v0) / (2.0 * a);
  }
  const double t_up = (v_peak - v0) / a;
  const double s_brake = length - v_peak * v_peak / (2.0 * a);
  const double t_brake = t_up + std::max(0.0, s_brake - s_up) / v_peak;
  auto time_at = [&](double s) {
    if (s <= s_up) return (-v0 + std::sqrt(v0 * v0 + 2.0 * a * s)) / a;
    if (s <= s_brake) return t_up + (s - s_up) / v_peak;
    return t_brake + (v_peak - std::sqrt(std::max(0.0, v_peak * v_peak - 2.0 * a * (s - s_brake)))) / a;
  };
  std::vector<double> durations;
  for (std::size_t i = 1; i < arc.size(); ++i) {
    durations.push_back(std::max(time_at(arc[i]) - time_at(arc[i - 1]), 0.05));
  }
  return durations;
}

}  // namespace

MinimumJerkTrajectory::MinimumJerkTrajectory(const TrajectoryState& start,
                                             const std::vector<Eigen::Vector3d>& waypoints,
                                             const MinimumJerkOptions& options)
    : start_(start) {
  if (waypoints.empty()) throw std::invalid_argument("MinimumJerkTrajectory: no waypoints");
  points_.push_back(start.position);
  points_.insert(points_.end(), waypoints.begin(), waypoints.end());
  const std::size_t n = points_.size() - 1;
  std::vector<double> durations = initial_durations(points_, start.velocity.norm(), options.limits);
  // Dynamic time reallocation: stretch each segment over a limit by its excess
  // (speed scales with 1/T, acceleration with 1/T^2).
  const double v_max = options.limits.max_speed_mps;
  const double a_max = options.limits.max_accel_mps2;
  for (reallocations_ = 0;; ++reallocations_) {
    build(durations);
    bool changed = false;
    for (std::size_t i = 0; i < n; ++i) {
      const QuinticSegment& seg = segments_[i];
      const int steps = std::max(4, static_cast<int>(std::ceil(seg.duration_s() / options.sample_step_s)));
      double v_peak = 0.0, a_peak = 0.0;
      for (int k = 0; k <= steps; ++k) {
        const double t = seg.duration_s() * k / steps;
        v_peak = std::max(v_peak, seg.velocity(t).norm());
        a_peak = std::max(a_peak, seg.acceleration(t).norm());
      }
      const double ratio = std::max(v_peak / v_max, std::sqrt(a_peak / a_max));
      if (ratio > 1.0) {
        durations[i] *= std::min(ratio, 1.5) * 1.02;  // bounded steps, a margin to converge
        changed = true;
      }
    }
    if (!changed) {
      within_limits_ = true;
      return;
    }
    if (reallocations_ >= options.max_reallocations) return;
  }
}

void MinimumJerkTrajectory::build(const std::vector<double>& durations) {
  const std::size_t n = durations.size();
  // Boundary states at the waypoints: the start is the commanded state, the end
  // at rest; interior velocities and accelerations are the finite differences
  // of the waypoints over the allocated durations (a C2 spline through them).
  std::vector<BoundaryState> states(n + 1);
  for (std::size_t i = 0; i <= n; ++i) states[i].position = points_[i];
  states[0].velocity = start_.velocity;
  states[0].acceleration = start_.acceleration;
  for (std::size_t i = 1; i < n; ++i) {
    const Eigen::Vector3d before = (points_[i] - points_[i - 1]) / durations[i - 1];
    const Eigen::Vector3d after = (points_[i + 1] - points_[i]) / durations[i];
    const double span = durations[i - 1] + durations[i];
    states[i].velocity = (durations[i] * before + durations[i - 1] * after) / span;
    states[i].acceleration = 2.0 * (after - before) / span;
  }
  segments_.clear();
  begin_s_.clear();
  total_s_ = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    segments_.emplace_back(states[i], states[i + 1], durations[i]);
    begin_s_.push_back(total_s_);
    total_s_ += durations[i];
  }
}

TrajectoryState MinimumJerkTrajectory::sample(double t_s) const {
  const double t = std::clamp(t_s, 0.0, total_s_);
  const auto next = std::upper_bound(begin_s_.begin(), begin_s_.end(), t);
  const std::size_t i = static_cast<std::size_t>(std::max<std::ptrdiff_t>(0, next - begin_s_.begin() - 1));
  const QuinticSegment& seg = segments_[i];
  const double local = std::min(t - begin_s_[i], seg.duration_s());
  TrajectoryState state;
  state.position = seg.position(local);
  state.velocity = seg.velocity(local);
  state.acceleration = seg.acceleration(local);
  const Eigen::Vector3d chord = points_[i + 1] - points_[i];
  set_heading(state, std::atan2(chord.y(), chord.x()));
  return state;
}

}  // namespace flisp::trajectory

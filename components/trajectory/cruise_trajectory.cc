#include "components/trajectory/cruise_trajectory.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace flisp::trajectory {
namespace {

// Clamped cubic with the waypoints as control points, knot spans in
// proportion to the control polygon's legs (chord-length parametrisation).
CubicBSpline smoothed_path(const TrajectoryState& start, const std::vector<Eigen::Vector3d>& waypoints) {
  std::vector<Eigen::Vector3d> control{start.position};
  // A second control point along the commanded velocity keeps the heading
  // continuous across a replan.
  const double speed = start.velocity.norm();
  if (speed > 1e-3) {
    const double lead = std::min(0.5, 0.3 * (waypoints.front() - start.position).norm());
    control.push_back(start.position + start.velocity / speed * lead);
  }
  control.insert(control.end(), waypoints.begin(), waypoints.end());
  while (control.size() < 4) control.push_back(waypoints.back());
  std::vector<double> knots(4, 0.0);
  double t = 0.0;
  const std::size_t n_spans = control.size() - 3;
  for (std::size_t j = 0; j < n_spans; ++j) {
    t += std::max((control[j + 2] - control[j + 1]).norm(), 1e-3);
    if (j + 1 < n_spans) knots.push_back(t);
  }
  knots.insert(knots.end(), 4, t);
  return CubicBSpline(NonUniformBSpline(std::move(control), std::move(knots), 3));
}

}  // namespace

CruiseTrajectory::CruiseTrajectory(const TrajectoryState& start,
                                   const std::vector<Eigen::Vector3d>& waypoints,
                                   const CruiseOptions& options)
    : curve_(waypoints.empty() ? throw std::invalid_argument("CruiseTrajectory: no waypoints")
                               : smoothed_path(start, waypoints)) {
  // Arc-length table by dense chords, and the largest curvature on the way.
  const NonUniformBSpline& spline = curve_.spline();
  const double u_end = spline.end_s();
  const int n = std::max(16, static_cast<int>(std::ceil(u_end / options.table_step_m)));
  double kappa_max = 0.0;
  Eigen::Vector3d previous = curve_.position(0.0);
  arc_.push_back(0.0);
  param_.push_back(0.0);
  for (int i = 1; i <= n; ++i) {
    const double u = u_end * i / n;
    const Eigen::Vector3d p = curve_.position(u);
    arc_.push_back(arc_.back() + (p - previous).norm());
    param_.push_back(u);
    kappa_max = std::max(kappa_max, curve_.curvature(u));
    previous = p;
  }
  // The constant speed: requested, capped by the limits and by the curvature.
  const double a = options.limits.max_accel_mps2;
  v_c_ = std::min(options.speed_mps, options.limits.max_speed_mps);
  if (options.speed_mps > options.limits.max_speed_mps) limited_by_ = "max_speed_mps";
  if (kappa_max > 1e-9) {
    const double v_lateral = std::sqrt(a / kappa_max);
    const double v_yaw = options.max_yaw_rate_rps / kappa_max;
    if (v_lateral < v_c_) {
      v_c_ = v_lateral;
      limited_by_ = "lateral acceleration v^2 kappa on the curve";
    }
    if (v_yaw < v_c_) {
      v_c_ = v_yaw;
      limited_by_ = "yaw rate v kappa on the curve";
    }
  }
  // Speed profile along s: ramp v0 -> v_c, constant, stop at the end, all at a;
  // a path too short for all three gets a lower peak.
  accel_ = a;
  v0_ = std::min(start.velocity.norm(), v_c_);  // along the tangent, which is the velocity's
  const double length = arc_.back();
  double ramp_up = (v_c_ * v_c_ - v0_ * v0_) / (2.0 * a);
  double ramp_down = v_c_ * v_c_ / (2.0 * a);
  if (ramp_up + ramp_down > length) {
    v_c_ = std::sqrt(std::max(v0_ * v0_, (2.0 * a * length + v0_ * v0_) / 2.0));
    ramp_up = std::max(0.0, (v_c_ * v_c_ - v0_ * v0_) / (2.0 * a));
    ramp_down = std::max(0.0, length - ramp_up);
    limited_by_ = "path too short to reach the cruise speed";
  }
  s_cruise_begin_ = ramp_up;
  s_cruise_end_ = length - ramp_down;
  t_cruise_begin_ = (v_c_ - v0_) / a;
  t_cruise_end_ = t_cruise_begin_ + (v_c_ > 0.0 ? (s_cruise_end_ - s_cruise_begin_) / v_c_ : 0.0);
  t_end_ = t_cruise_end_ + v_c_ / a;
}

double CruiseTrajectory::speed_at(double t) const {
  if (t < t_cruise_begin_) return v0_ + accel_ * t;
  if (t < t_cruise_end_) return v_c_;
  return std::max(0.0, v_c_ - accel_ * (t - t_cruise_end_));
}

double CruiseTrajectory::arc_length_at(double t) const {
  if (t < t_cruise_begin_) return v0_ * t + 0.5 * accel_ * t * t;
  if (t < t_cruise_end_) return s_cruise_begin_ + v_c_ * (t - t_cruise_begin_);
  const double dt = std::min(t - t_cruise_end_, v_c_ / accel_);
  return std::min(arc_.back(), s_cruise_end_ + v_c_ * dt - 0.5 * accel_ * dt * dt);
}

double CruiseTrajectory::parameter_at_arc(double s) const {
  const auto it = std::lower_bound(arc_.begin(), arc_.end(), s);
  if (it == arc_.begin()) return param_.front();
  if (it == arc_.end()) return param_.back();
  const std::size_t i = static_cast<std::size_t>(it - arc_.begin());
  const double span = arc_[i] - arc_[i - 1];
  const double w = span > 0.0 ? (s - arc_[i - 1]) / span : 0.0;
  return param_[i - 1] + w * (param_[i] - param_[i - 1]);
}

TrajectoryState CruiseTrajectory::sample(double t_s) const {
  const double t = std::clamp(t_s, 0.0, t_end_);
  const double u = parameter_at_arc(arc_length_at(t));
  const Eigen::Vector3d d1 = curve_.velocity(u);
  const Eigen::Vector3d d2 = curve_.acceleration(u);
  const double norm = std::max(d1.norm(), 1e-9);
  const Eigen::Vector3d tangent = d1 / norm;
  // dT/ds = (C'' - (C''.T) T) / |C'|^2: the curvature vector.
  const Eigen::Vector3d curvature = (d2 - d2.dot(tangent) * tangent) / (norm * norm);
  const double v = speed_at(t);
  const double dv = t < t_cruise_begin_ ? accel_ : (t < t_cruise_end_ ? 0.0 : -accel_);
  TrajectoryState state;
  state.position = curve_.position(u);
  state.velocity = v * tangent;
  state.acceleration = dv * tangent + v * v * curvature;
  set_heading(state, std::atan2(tangent.y(), tangent.x()));
  return state;
}

double CruiseTrajectory::speed_variation(double step_s) const {
  if (t_cruise_end_ - t_cruise_begin_ < 2.0 * step_s) return 0.0;
  double lo = 1e300, hi = 0.0, sum = 0.0;
  int count = 0;
  for (double t = t_cruise_begin_; t + step_s <= t_cruise_end_; t += step_s) {
    const double speed = (sample(t + step_s).position - sample(t).position).norm() / step_s;
    lo = std::min(lo, speed);
    hi = std::max(hi, speed);
    sum += speed;
    ++count;
  }
  return (hi - lo) / (sum / count);
}

}  // namespace flisp::trajectory

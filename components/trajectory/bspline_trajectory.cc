#include "components/trajectory/bspline_trajectory.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace flisp::trajectory {
namespace {

// Heading change [rad] between legs a and b; 0 when either is degenerate.
double turn_angle(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const double na = a.norm(), nb = b.norm();
  if (na < 1e-9 || nb < 1e-9) return 0.0;
  return std::acos(std::clamp(a.dot(b) / (na * nb), -1.0, 1.0));
}

// Control polygon: the start, two points that set the start velocity and
// acceleration, the waypoints, and the last one tripled (rest at the end).
std::vector<Eigen::Vector3d> control_polygon(const TrajectoryState& start,
                                             const std::vector<Eigen::Vector3d>& waypoints) {
  std::vector<Eigen::Vector3d> control{start.position, start.position, start.position};
  control.insert(control.end(), waypoints.begin(), waypoints.end());
  control.push_back(waypoints.back());
  control.push_back(waypoints.back());
  return control;
}

std::vector<double> clamped_knots(const std::vector<double>& spans) {
  std::vector<double> knots(4, 0.0);
  double t = 0.0;
  for (std::size_t j = 0; j + 1 < spans.size(); ++j) knots.push_back(t += spans[j]);
  t += spans.back();
  knots.insert(knots.end(), 4, t);
  return knots;
}

}  // namespace

double curvature_time_factor(double theta_rad, double k_curv, double p_curv) {
  return 1.0 + k_curv * std::pow(1.0 - std::cos(theta_rad), p_curv);  // eq. 40
}

CubicBSpline BSplineTrajectory::make_spline(const TrajectoryState& start,
                                            std::vector<Eigen::Vector3d> control,
                                            const std::vector<double>& spans) {
  // Clamped cubic: C'(0) = P0 = 3 (Q1 - Q0) / d0 and C''(0) = 2 (P1 - P0) / d0
  // with P1 = 3 (Q2 - Q1) / (d0 + d1) (the derivative spline's control points):
  // solved for Q1, Q2 so that the spline starts exactly in the commanded state.
  const double d0 = spans[0];
  const double d01 = spans[0] + spans[1];
  control[1] = control[0] + start.velocity * d0 / 3.0;
  const Eigen::Vector3d p1 = start.velocity + start.acceleration * d0 / 2.0;
  control[2] = control[1] + p1 * d01 / 3.0;
  return CubicBSpline(NonUniformBSpline(std::move(control), clamped_knots(spans), 3));
}

BSplineTrajectory::BSplineTrajectory(const TrajectoryState& start,
                                     const std::vector<Eigen::Vector3d>& waypoints,
                                     const BSplineOptions& options)
    : spline_(NonUniformBSpline({start.position}, {0.0, 0.0}, 0)) {
  if (waypoints.empty()) throw std::invalid_argument("BSplineTrajectory: no waypoints");
  const Eigen::Vector3d first_leg = waypoints.front() - start.position;
  first_yaw_rad_ = std::atan2(first_leg.y(), first_leg.x());
  const Eigen::Vector3d last_leg =
      waypoints.back() - (waypoints.size() > 1 ? waypoints[waypoints.size() - 2] : start.position);
  last_yaw_rad_ = std::atan2(last_leg.y(), last_leg.x());
  const std::vector<Eigen::Vector3d> control = control_polygon(start, waypoints);
  // Span j of a clamped cubic is shaped by control points j..j+3; its base
  // duration covers the leg Q(j+1) -> Q(j+2) at the speed limit (with the
  // acceleration bound as a floor), stretched by eq. 40 with the larger heading
  // change at either end of that leg. Spans 0 and 1 (whose Q1, Q2 carry the
  // start state) share the way from the start to the first waypoint.
  const std::size_t n_spans = control.size() - 3;
  const double v_max = options.limits.max_speed_mps;
  const double a_max = options.limits.max_accel_mps2;
  for (std::size_t j = 0; j < n_spans; ++j) {
    const Eigen::Vector3d leg = control[j + 2] - control[j + 1];
    const double d = j < 2 ? 0.5 * first_leg.norm() : leg.norm();
    double base = std::max({d / v_max, std::sqrt(d / a_max), 0.1});
    double theta = 0.0;
    if (j >= 1) theta = std::max(theta, turn_angle(control[j + 1] - control[j], leg));
    if (j + 3 < control.size()) theta = std::max(theta, turn_angle(leg, control[j + 3] - control[j + 2]));
    const double factor =
        options.curvature_aware ? curvature_time_factor(theta, options.k_curv, options.p_curv) : 1.0;
    factors_.push_back(factor);
    spans_.push_back(base * factor);
  }
  // Final time-scaling pass: every span over a limit is stretched by its excess.
  for (int round = 0;; ++round) {
    spline_ = make_spline(start, control, spans_);
    const std::vector<double>& knots = spline_.spline().knots();
    bool changed = false;
    for (std::size_t j = 0; j < n_spans; ++j) {
      const double t0 = knots[j + 3], t1 = knots[j + 4];
      const int steps = std::max(4, static_cast<int>(std::ceil((t1 - t0) / options.sample_step_s)));
      double v_peak = 0.0, a_peak = 0.0;
      for (int k = 0; k <= steps; ++k) {
        const double t = t0 + (t1 - t0) * k / steps;
        v_peak = std::max(v_peak, spline_.velocity(t).norm());
        a_peak = std::max(a_peak, spline_.acceleration(t).norm());
      }
      const double ratio = std::max(v_peak / v_max, std::sqrt(a_peak / a_max));
      if (ratio > 1.0) {
        spans_[j] *= std::min(ratio, 1.5) * 1.02;  // bounded steps, a margin to converge
        changed = true;
      }
    }
    if (!changed) {
      within_limits_ = true;
      return;
    }
    if (round >= options.max_scaling_rounds) return;
  }
}

TrajectoryState BSplineTrajectory::sample(double t_s) const {
  const double t = std::clamp(t_s, 0.0, duration_s());
  TrajectoryState state;
  state.position = spline_.position(t);
  state.velocity = spline_.velocity(t);
  state.acceleration = spline_.acceleration(t);
  set_heading(state, t < 0.5 * duration_s() ? first_yaw_rad_ : last_yaw_rad_);
  return state;
}

}  // namespace flisp::trajectory

#include "components/trajectory/quintic_segment.h"

namespace flisp::trajectory {

double quintic_basis_h1(double s) { return s * s * s * (10.0 + s * (-15.0 + 6.0 * s)); }

QuinticSegment::QuinticSegment(const BoundaryState& start, const BoundaryState& end,
                               double duration_s)
    : duration_s_(duration_s) {
  // Standard solution of the six boundary conditions (p, v, a at 0 and T).
  const double T = duration_s;
  const double T2 = T * T, T3 = T2 * T, T4 = T3 * T, T5 = T4 * T;
  const Eigen::Vector3d& p0 = start.position;
  const Eigen::Vector3d& v0 = start.velocity;
  const Eigen::Vector3d& a0 = start.acceleration;
  const Eigen::Vector3d& p1 = end.position;
  const Eigen::Vector3d& v1 = end.velocity;
  const Eigen::Vector3d& a1 = end.acceleration;
  c_[0] = p0;
  c_[1] = v0;
  c_[2] = 0.5 * a0;
  c_[3] = (20.0 * (p1 - p0) - (8.0 * v1 + 12.0 * v0) * T - (3.0 * a0 - a1) * T2) / (2.0 * T3);
  c_[4] = (30.0 * (p0 - p1) + (14.0 * v1 + 16.0 * v0) * T + (3.0 * a0 - 2.0 * a1) * T2) /
          (2.0 * T4);
  c_[5] = (12.0 * (p1 - p0) - 6.0 * (v1 + v0) * T - (a0 - a1) * T2) / (2.0 * T5);
}

Eigen::Vector3d QuinticSegment::position(double t) const {
  return c_[0] + t * (c_[1] + t * (c_[2] + t * (c_[3] + t * (c_[4] + t * c_[5]))));
}

Eigen::Vector3d QuinticSegment::velocity(double t) const {
  return c_[1] + t * (2.0 * c_[2] + t * (3.0 * c_[3] + t * (4.0 * c_[4] + t * 5.0 * c_[5])));
}

Eigen::Vector3d QuinticSegment::acceleration(double t) const {
  return 2.0 * c_[2] + t * (6.0 * c_[3] + t * (12.0 * c_[4] + t * 20.0 * c_[5]));
}

Eigen::Vector3d QuinticSegment::jerk(double t) const {
  return 6.0 * c_[3] + t * (24.0 * c_[4] + t * 60.0 * c_[5]);
}

double QuinticSegment::jerk_cost() const {
  // The jerk is quadratic in t, its square quartic: 3-point Gauss-Legendre
  // quadrature (exact to degree 5) integrates it exactly.
  const double h = 0.5 * duration_s_;
  const double x = 0.7745966692414834;
  const double w[3] = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};
  const double t[3] = {h * (1.0 - x), h, h * (1.0 + x)};
  double sum = 0.0;
  for (int i = 0; i < 3; ++i) sum += w[i] * jerk(t[i]).squaredNorm();
  return sum * h;
}

}  // namespace flisp::trajectory

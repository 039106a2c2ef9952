// One quintic polynomial segment between two waypoints (paper eq. 36).
//
// With the boundary velocity and acceleration zero, p(t) = (1 - h1(s)) p0 +
// h1(s) p1 with s = t / T and h1(s) = 10 s^3 - 15 s^4 + 6 s^5: eq. 36 exactly.
// With boundary velocities and accelerations the same quintic gets the Hermite
// terms that match them: the unique quintic through six boundary conditions,
// which is the minimum-jerk curve between them (its Euler-Lagrange equation is
// p^(6) = 0).
#pragma once

#include <array>

#include <Eigen/Core>

namespace flisp::trajectory {

/// Position, velocity and acceleration at a segment's end.
struct BoundaryState {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();
};

/// The quintic basis h1 of eq. 36 at s in [0, 1].
double quintic_basis_h1(double s);

class QuinticSegment {
 public:
  /// The quintic from `start` at t = 0 to `end` at t = duration_s (> 0).
  QuinticSegment(const BoundaryState& start, const BoundaryState& end, double duration_s);

  double duration_s() const { return duration_s_; }
  /// Derivatives at t in [0, duration_s] (not clamped).
  Eigen::Vector3d position(double t_s) const;
  Eigen::Vector3d velocity(double t_s) const;
  Eigen::Vector3d acceleration(double t_s) const;
  Eigen::Vector3d jerk(double t_s) const;
  /// Integral of |jerk|^2 over the segment (the cost minimum-jerk minimises).
  double jerk_cost() const;

 private:
  double duration_s_;
  std::array<Eigen::Vector3d, 6> c_;  ///< p(t) = sum c_k t^k
};

}  // namespace flisp::trajectory

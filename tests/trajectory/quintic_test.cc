// QuinticSegment: eq. 36's basis, boundary conditions, minimum jerk.
#include <catch2/catch.hpp>

#include "components/trajectory/quintic_segment.h"

namespace flisp::trajectory {
namespace {

BoundaryState state(Eigen::Vector3d p, Eigen::Vector3d v, Eigen::Vector3d a) {
  BoundaryState s;
  s.position = p;
  s.velocity = v;
  s.acceleration = a;
  return s;
}

void check_near(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double tol) {
  INFO("got " << a.transpose() << ", want " << b.transpose());
  CHECK((a - b).norm() < tol);
}

TEST_CASE("a rest-to-rest quintic is eq. 36: (1 - h1) p0 + h1 p1", "[quintic]") {
  const Eigen::Vector3d p0(1, 2, 3), p1(4, -2, 3.5);
  const QuinticSegment seg(state(p0, {0, 0, 0}, {0, 0, 0}), state(p1, {0, 0, 0}, {0, 0, 0}), 2.5);
  for (double s = 0.0; s <= 1.0; s += 0.05) {
    const double h1 = quintic_basis_h1(s);
    check_near(seg.position(s * 2.5), (1.0 - h1) * p0 + h1 * p1, 1e-12);
  }
  CHECK(quintic_basis_h1(0.0) == 0.0);
  CHECK(quintic_basis_h1(1.0) == Approx(1.0));
  // Peak speed of the rest-to-rest quintic: 1.875 d / T at the middle.
  CHECK(seg.velocity(1.25).norm() == Approx(1.875 * (p1 - p0).norm() / 2.5));
}

TEST_CASE("a quintic meets its six boundary conditions", "[quintic]") {
  const BoundaryState a = state({0, 0, 0}, {1, 0.5, 0}, {0.2, -0.1, 0.05});
  const BoundaryState b = state({5, 2, 1}, {0.3, 1, 0}, {-0.4, 0, 0.1});
  const QuinticSegment seg(a, b, 3.0);
  check_near(seg.position(0.0), a.position, 1e-12);
  check_near(seg.velocity(0.0), a.velocity, 1e-12);
  check_near(seg.acceleration(0.0), a.acceleration, 1e-12);
  check_near(seg.position(3.0), b.position, 1e-9);
  check_near(seg.velocity(3.0), b.velocity, 1e-9);
  check_near(seg.acceleration(3.0), b.acceleration, 1e-9);
  // Derivatives agree with finite differences.
  const double h = 1e-5;
  for (double t : {0.4, 1.7, 2.6}) {
    check_near(seg.velocity(t), (seg.position(t + h) - seg.position(t - h)) / (2 * h), 1e-6);
    check_near(seg.acceleration(t), (seg.velocity(t + h) - seg.velocity(t - h)) / (2 * h), 1e-6);
    check_near(seg.jerk(t), (seg.acceleration(t + h) - seg.acceleration(t - h)) / (2 * h), 1e-5);
  }
}

TEST_CASE("the quintic has less jerk than any other curve with the same boundary states",
          "[quintic]") {
  const BoundaryState a = state({0, 0, 0}, {1, 0, 0}, {0, 0, 0});
  const BoundaryState b = state({4, 3, 0}, {0, 1, 0}, {0, 0, 0});
  const double T = 4.0;
  const QuinticSegment seg(a, b, T);
  // Add e * s^3 (1 - s)^3: zero position, velocity and acceleration at both ends.
  for (double e : {-0.5, -0.05, 0.05, 0.5}) {
    const Eigen::Vector3d dir(0.3, -1.0, 0.2);
    auto jerk = [&](double t) {
      const double s = t / T;
      // d^3/dt^3 of s^3 (1-s)^3 = (6 - 72 s + 180 s^2 - 120 s^3) / T^3.
      return Eigen::Vector3d(seg.jerk(t) + e * dir * (6 - 72 * s + 180 * s * s - 120 * s * s * s) / (T * T * T));
    };
    double cost = 0.0;
    const int n = 4000;
    for (int i = 0; i < n; ++i) cost += jerk((i + 0.5) * T / n).squaredNorm() * T / n;
    INFO("e = " << e);
    CHECK(cost > seg.jerk_cost());
  }
  // And the analytic cost matches a Riemann sum of the quintic alone.
  double cost = 0.0;
  for (int i = 0; i < 4000; ++i) cost += seg.jerk((i + 0.5) * T / 4000).squaredNorm() * T / 4000;
  CHECK(seg.jerk_cost() == Approx(cost).epsilon(1e-5));
}

}  // namespace
}  // namespace flisp::trajectory

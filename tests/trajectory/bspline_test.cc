// NonUniformBSpline and BSplineTrajectory: evaluation, derivatives, eq. 40,
// the final time-scaling pass.
#include <catch2/catch.hpp>

#include <cmath>

#include <Eigen/Geometry>

#include "components/trajectory/bspline_trajectory.h"
#include "components/trajectory/non_uniform_bspline.h"

namespace flisp::trajectory {
namespace {

NonUniformBSpline example_spline() {
  return NonUniformBSpline({{0, 0, 0}, {1, 2, 0}, {3, 3, 1}, {4, 1, 1}, {6, 0, 2}, {7, 2, 2}},
                           {0, 0, 0, 0, 0.7, 2.0, 3.1, 3.1, 3.1, 3.1}, 3);
}

TEST_CASE("a clamped cubic B-spline starts and ends at its end control points", "[bspline]") {
  const NonUniformBSpline s = example_spline();
  CHECK((s.position(0.0) - Eigen::Vector3d(0, 0, 0)).norm() < 1e-12);
  CHECK((s.position(3.1) - Eigen::Vector3d(7, 2, 2)).norm() < 1e-12);
  // Partition of unity: a constant control polygon gives a constant curve.
  const NonUniformBSpline flat(std::vector<Eigen::Vector3d>(6, Eigen::Vector3d(1, 2, 3)),
                               s.knots(), 3);
  for (double t = 0.0; t <= 3.1; t += 0.13) CHECK((flat.position(t) - Eigen::Vector3d(1, 2, 3)).norm() < 1e-12);
}

TEST_CASE("B-spline velocity, acceleration and curvature agree with finite differences",
          "[bspline]") {
  const CubicBSpline s(example_spline());
  const double h = 1e-5;
  for (double t : {0.1, 0.69, 0.71, 1.5, 2.5, 3.0}) {
    INFO("t = " << t);
    const Eigen::Vector3d v_fd = (s.position(t + h) - s.position(t - h)) / (2 * h);
    const Eigen::Vector3d a_fd = (s.velocity(t + h) - s.velocity(t - h)) / (2 * h);
    CHECK((s.velocity(t) - v_fd).norm() < 1e-6);
    CHECK((s.acceleration(t) - a_fd).norm() < 1e-5);
    const double kappa = v_fd.cross(a_fd).norm() / std::pow(v_fd.norm(), 3);
    CHECK(s.curvature(t) == Approx(kappa).epsilon(1e-4));
  }
  // A cubic is C2 at the knots: no jump in acceleration across t = 0.7.
  CHECK((s.acceleration(0.7 - 1e-9) - s.acceleration(0.7 + 1e-9)).norm() < 1e-6);
}

TEST_CASE("eq. 40: lambda = 1 + 8 (1 - cos theta)^1.5", "[bspline]") {
  CHECK(curvature_time_factor(0.0, 8.0, 1.5) == 1.0);
  CHECK(curvature_time_factor(M_PI / 2, 8.0, 1.5) == Approx(9.0));
  CHECK(curvature_time_factor(M_PI / 3, 8.0, 1.5) == Approx(1.0 + 8.0 * std::pow(0.5, 1.5)));
}

// A straight run, a right-angle corner, a straight run.
std::vector<Eigen::Vector3d> corner_path() {
  std::vector<Eigen::Vector3d> path;
  for (int i = 1; i <= 6; ++i) path.emplace_back(2.0 * i, 0, 2);
  for (int i = 1; i <= 6; ++i) path.emplace_back(12, 2.0 * i, 2);
  return path;
}

TEST_CASE("curvature-aware scaling stretches the corner spans by eq. 40 and slows the UAV there",
          "[bspline]") {
  BSplineOptions options;
  options.limits = {2.0, 1.5};
  const BSplineTrajectory aware(TrajectoryState{}, corner_path(), options);
  options.curvature_aware = false;
  const BSplineTrajectory plain(TrajectoryState{}, corner_path(), options);
  REQUIRE(aware.within_limits());
  REQUIRE(plain.within_limits());

  // The spans touching the corner (control point (12, 0, 2)) get lambda = 9,
  // straight spans 1.
  const std::vector<double>& factors = aware.curvature_factors();
  double largest = 0.0;
  int straight = 0;
  for (double f : factors) {
    largest = std::max(largest, f);
    if (f == 1.0) ++straight;
  }
  CHECK(largest == Approx(9.0));
  CHECK(straight >= 6);
  for (double f : plain.curvature_factors()) CHECK(f == 1.0);

  // Speed where the curve passes closest to the corner: lower with eq. 40.
  auto speed_at_corner = [](const BSplineTrajectory& traj) {
    double best = 1e9, speed = 0.0;
    for (double t = 0.0; t <= traj.duration_s(); t += 0.01) {
      const TrajectoryState s = traj.sample(t);
      const double d = (s.position - Eigen::Vector3d(12, 0, 2)).norm();
      if (d < best) {
        best = d;
        speed = s.velocity.norm();
      }
    }
    return speed;
  };
  INFO("corner speed: aware " << speed_at_corner(aware) << ", plain " << speed_at_corner(plain));
  CHECK(speed_at_corner(aware) < 0.6 * speed_at_corner(plain));
  // On the straight both fly at the limit's order.
  CHECK(aware.sample(aware.duration_s() * 0.15).velocity.norm() > 1.0);
}

TEST_CASE("the final time-scaling pass guarantees the limits by dense sampling", "[bspline]") {
  for (const Limits limits : {Limits{2.0, 1.5}, Limits{0.5, 0.3}, Limits{5.0, 3.0}}) {
    for (bool curvature_aware : {true, false}) {
      BSplineOptions options;
      options.limits = limits;
      options.curvature_aware = curvature_aware;
      const BSplineTrajectory traj(TrajectoryState{}, corner_path(), options);
      INFO("v " << limits.max_speed_mps << " a " << limits.max_accel_mps2 << " aware " << curvature_aware);
      CHECK(traj.within_limits());
      const SampledPeaks peaks = sampled_peaks(traj, 0.002);
      CHECK(peaks.speed_mps <= limits.max_speed_mps * 1.01);
      CHECK(peaks.accel_mps2 <= limits.max_accel_mps2 * 1.01);
    }
  }
  // Without the pass (no rounds) the distance-based allocation alone does not hold them.
  BSplineOptions options;
  options.limits = {5.0, 3.0};
  options.curvature_aware = false;
  options.max_scaling_rounds = 0;
  const BSplineTrajectory raw(TrajectoryState{}, {{1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 2, 0}}, options);
  CHECK_FALSE(raw.within_limits());
}

}  // namespace
}  // namespace flisp::trajectory

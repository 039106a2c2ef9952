// CruiseTrajectory: constant speed on a curved path, within the limits.
#include <catch2/catch.hpp>

#include <cmath>

#include "components/trajectory/cruise_trajectory.h"

namespace flisp::trajectory {
namespace {

// A straight 10 m, then a 30 m arc of radius 40 m to the left, as a planner
// gives it: waypoints every ~2 m with 2 cm of lateral noise.
std::vector<Eigen::Vector3d> curved_path() {
  std::vector<Eigen::Vector3d> path;
  int i = 0;
  for (double s = 2.0; s <= 40.0; s += 2.0, ++i) {
    const double noise = 0.02 * ((i % 3) - 1);
    if (s <= 10.0) {
      path.emplace_back(s, noise, 0);
    } else {
      const double a = (s - 10.0) / 40.0;
      path.emplace_back(10.0 + (40.0 + noise) * std::sin(a), 40.0 - (40.0 + noise) * std::cos(a), 0);
    }
  }
  return path;
}

TEST_CASE("cruise: constant speed along a curved path, speed variation reported", "[cruise]") {
  CruiseOptions options;
  options.speed_mps = 0.8;
  options.limits = {1.0, 0.4};
  const CruiseTrajectory traj(TrajectoryState{}, curved_path(), options);
  CHECK(traj.cruise_speed_mps() == Approx(0.8));
  CHECK(traj.speed_limited_by().empty());
  CHECK(traj.length_m() == Approx(40.0).margin(1.0));
  CHECK(traj.cruise_begin_s() == Approx(2.0));  // 0.8 m/s at 0.4 m/s^2
  const double variation = traj.speed_variation(0.05);
  WARN("cruise speed variation (max - min) / mean over 0.05 s steps: " << variation);
  CHECK(variation < 0.005);
  for (double t = traj.cruise_begin_s(); t < traj.cruise_end_s(); t += 0.1) {
    CHECK(traj.sample(t).velocity.norm() == Approx(0.8).epsilon(1e-9));
    CHECK(traj.sample(t).acceleration.norm() <= options.limits.max_accel_mps2);
  }
  const TrajectoryState end = traj.sample(traj.duration_s());
  CHECK((end.position - curved_path().back()).norm() < 1e-6);
  CHECK(end.velocity.norm() < 1e-9);
}

TEST_CASE("cruise speed is lowered so that v^2 kappa and v kappa stay within the limits",
          "[cruise]") {
  CruiseOptions options;
  options.speed_mps = 1.5;
  options.limits = {1.5, 0.2};
  options.max_yaw_rate_rps = 0.5;
  // A tight arc: radius ~3 m.
  std::vector<Eigen::Vector3d> path;
  for (int i = 1; i <= 20; ++i) {
    const double a = 0.15 * i;
    path.emplace_back(3.0 * std::sin(a), 3.0 - 3.0 * std::cos(a), 0);
  }
  const CruiseTrajectory traj(TrajectoryState{}, path, options);
  CHECK(traj.cruise_speed_mps() < 0.8);
  CHECK_FALSE(traj.speed_limited_by().empty());
  for (double t = 0.0; t < traj.duration_s(); t += 0.05) {
    const TrajectoryState s = traj.sample(t);
    CHECK(s.acceleration.norm() <= 0.2 * 1.02 + 0.2);  // lateral plus the ramp, each within a
    CHECK(std::abs(s.yaw_rate_rps) <= 0.5 * 1.01);
  }
}

}  // namespace
}  // namespace flisp::trajectory

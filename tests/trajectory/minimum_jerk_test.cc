// MinimumJerkTrajectory: time allocation and reallocation within the limits.
#include <catch2/catch.hpp>

#include <cmath>

#include "components/trajectory/minimum_jerk_trajectory.h"

namespace flisp::trajectory {
namespace {

std::vector<Eigen::Vector3d> zigzag() {
  return {{2, 0, 0}, {4, 1.5, 0}, {5, 4, 0}, {5.2, 4.2, 0}, {9, 4, 0}, {12, 0, 0}};
}

TEST_CASE("minimum-jerk trajectory passes the waypoints and ends at rest", "[minimum_jerk]") {
  MinimumJerkOptions options;
  options.limits = {1.0, 0.5};
  const MinimumJerkTrajectory traj(TrajectoryState{}, zigzag(), options);
  REQUIRE(traj.segments().size() == 6);
  double t = 0.0;
  for (std::size_t i = 0; i < traj.segments().size(); ++i) {
    t += traj.segments()[i].duration_s();
    CHECK((traj.sample(t).position - zigzag()[i]).norm() < 1e-9);
  }
  CHECK(traj.duration_s() == Approx(t));
  const TrajectoryState end = traj.sample(traj.duration_s() + 5.0);
  CHECK(end.velocity.norm() < 1e-9);
  CHECK(end.acceleration.norm() < 1e-9);
  CHECK((end.position - zigzag().back()).norm() < 1e-9);
}

TEST_CASE("reallocation brings every segment within v_max and a_max", "[minimum_jerk]") {
  for (const Limits limits : {Limits{1.0, 0.5}, Limits{0.4, 0.2}, Limits{2.0, 2.0}}) {
    MinimumJerkOptions options;
    options.limits = limits;
    const MinimumJerkTrajectory traj(TrajectoryState{}, zigzag(), options);
    INFO("v_max " << limits.max_speed_mps << ", a_max " << limits.max_accel_mps2);
    CHECK(traj.within_limits());
    const SampledPeaks peaks = sampled_peaks(traj, 0.005);
    CHECK(peaks.speed_mps <= limits.max_speed_mps * 1.001);
    CHECK(peaks.accel_mps2 <= limits.max_accel_mps2 * 1.001);
    // Not needlessly slow: the limits are approached somewhere.
    CHECK(std::max(peaks.speed_mps / limits.max_speed_mps,
                   peaks.accel_mps2 / limits.max_accel_mps2) > 0.7);
  }
}

TEST_CASE("the initial allocation alone would exceed the limits on a sharp zigzag", "[minimum_jerk]") {
  MinimumJerkOptions options;
  options.limits = {1.0, 0.5};
  options.max_reallocations = 0;
  const MinimumJerkTrajectory unrealloc(TrajectoryState{}, zigzag(), options);
  CHECK_FALSE(unrealloc.within_limits());
  options.max_reallocations = 60;
  const MinimumJerkTrajectory realloc(TrajectoryState{}, zigzag(), options);
  CHECK(realloc.within_limits());
  CHECK(realloc.reallocations() > 0);
  CHECK(realloc.duration_s() > unrealloc.duration_s());
}

TEST_CASE("yaw follows the direction of motion", "[minimum_jerk]") {
  MinimumJerkOptions options;
  const MinimumJerkTrajectory traj(TrajectoryState{}, {{0, 5, 0}, {0, 10, 0}}, options);
  CHECK(traj.sample(0.0).yaw_rad == Approx(M_PI / 2));  // at rest: towards the first waypoint
  CHECK(traj.sample(traj.duration_s() / 2).yaw_rad == Approx(M_PI / 2));
  CHECK(traj.sample(traj.duration_s() / 2).yaw_rate_rps == Approx(0.0).margin(1e-9));
}

}  // namespace
}  // namespace flisp::trajectory

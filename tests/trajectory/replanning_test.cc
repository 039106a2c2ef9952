// Replanning from the commanded state: a new trajectory starts exactly where
// the old one is now (position, velocity, acceleration).
#include <catch2/catch.hpp>

#include <cmath>
#include <memory>

#include "components/trajectory/bspline_trajectory.h"
#include "components/trajectory/cruise_trajectory.h"
#include "components/trajectory/minimum_jerk_trajectory.h"
#include "components/trajectory/path_ahead.h"

namespace flisp::trajectory {
namespace {

std::vector<Eigen::Vector3d> gentle_curve(double y_offset) {
  std::vector<Eigen::Vector3d> path;
  for (int i = 0; i <= 20; ++i) {
    const double x = 2.0 * i;
    path.emplace_back(x, y_offset + 0.002 * x * x, 0.0);
  }
  return path;
}

void check_continuous(const TrajectoryState& old_state, const Trajectory& next) {
  const TrajectoryState s = next.sample(0.0);
  CHECK((s.position - old_state.position).norm() < 1e-9);
  CHECK((s.velocity - old_state.velocity).norm() < 1e-9);
  CHECK((s.acceleration - old_state.acceleration).norm() < 1e-9);
}

TEST_CASE("path_ahead drops what lies behind the commanded position", "[replan]") {
  const std::vector<Eigen::Vector3d> path = gentle_curve(0.0);
  const std::vector<Eigen::Vector3d> ahead = path_ahead(path, {5.1, 0.1, 0.0}, 0.5);
  REQUIRE_FALSE(ahead.empty());
  CHECK(ahead.front().x() == Approx(6.0));
  CHECK(path_ahead(path, {5.9, 0.0, 0.0}, 0.5).front().x() == Approx(8.0));  // 6 is too close
  CHECK(path_ahead(path, {45.0, 0.0, 0.0}, 0.5).empty());
  // The end is kept, however close, until reached.
  REQUIRE(path_ahead(path, path.back() - Eigen::Vector3d(0.2, 0, 0), 0.5).size() == 1);
  CHECK(path_ahead(path, path.back() - Eigen::Vector3d(0.005, 0, 0), 0.5).empty());
}

TEST_CASE("replanning every frame keeps the minimum-jerk reference continuous", "[replan]") {
  MinimumJerkOptions options;
  options.limits = {1.0, 0.5};
  std::unique_ptr<Trajectory> current =
      std::make_unique<MinimumJerkTrajectory>(TrajectoryState{}, path_ahead(gentle_curve(0.0), {}, 0.5), options);
  for (int frame = 1; frame <= 30; ++frame) {
    // 10 Hz frames; each new path is offset a little (noise, a moving frame).
    const TrajectoryState now = current->sample(0.1);
    const std::vector<Eigen::Vector3d> path = gentle_curve(0.05 * std::sin(frame));
    auto next = std::make_unique<MinimumJerkTrajectory>(now, path_ahead(path, now.position, 0.5), options);
    INFO("frame " << frame);
    check_continuous(now, *next);
    CHECK(next->within_limits());
    current = std::move(next);
  }
  CHECK(current->sample(0.0).position.x() > 0.5);  // it moved on
}

TEST_CASE("replanning every frame keeps the B-spline reference continuous", "[replan]") {
  BSplineOptions options;
  options.limits = {2.0, 1.5};
  std::unique_ptr<Trajectory> current =
      std::make_unique<BSplineTrajectory>(TrajectoryState{}, path_ahead(gentle_curve(0.0), {}, 0.5), options);
  for (int frame = 1; frame <= 30; ++frame) {
    const TrajectoryState now = current->sample(0.1);
    const std::vector<Eigen::Vector3d> path = gentle_curve(0.05 * std::sin(frame));
    auto next = std::make_unique<BSplineTrajectory>(now, path_ahead(path, now.position, 0.5), options);
    INFO("frame " << frame);
    check_continuous(now, *next);
    CHECK(next->within_limits());
    current = std::move(next);
  }
  CHECK(current->sample(0.0).position.x() > 1.0);
}

TEST_CASE("replanning the cruise keeps position, speed and heading", "[replan]") {
  CruiseOptions options;
  options.speed_mps = 0.8;
  options.limits = {1.0, 0.4};
  std::unique_ptr<Trajectory> current =
      std::make_unique<CruiseTrajectory>(TrajectoryState{}, gentle_curve(0.0), options);
  for (int frame = 1; frame <= 60; ++frame) {
    const TrajectoryState now = current->sample(0.1);
    auto next = std::make_unique<CruiseTrajectory>(
        now, path_ahead(gentle_curve(0.02 * std::sin(frame)), now.position, 1.0), options);
    const TrajectoryState s = next->sample(0.0);
    INFO("frame " << frame);
    CHECK((s.position - now.position).norm() < 1e-9);
    CHECK(s.velocity.norm() == Approx(now.velocity.norm()).margin(1e-6));
    CHECK(std::abs(s.yaw_rad - now.yaw_rad) < 0.02);
    current = std::move(next);
  }
  CHECK(current->sample(0.0).velocity.norm() == Approx(0.8));
}

}  // namespace
}  // namespace flisp::trajectory

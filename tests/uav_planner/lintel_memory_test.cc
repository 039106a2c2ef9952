// The lintel memory (lintel_memory.h) on hand-placed points: remember in one
// LiDAR frame, recall in another; voxel thinning keeps the lowest point; points
// behind the LiDAR and old points are forgotten; the bound holds, and a 1.2 km
// run under a continuous low ceiling does not make the memory grow.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <vector>

#include <Eigen/Geometry>

#include "components/uav_planner/lintel_memory.h"

namespace flisp::uav::test {
namespace {

// The LiDAR at (x, y, 1.1) in odom, yawed by `yaw_rad`.
Eigen::Isometry3d lidar_at(double x, double y, double yaw_rad = 0.0) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Eigen::Vector3d(x, y, 1.1);
  pose.linear() = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return pose;
}

// A lintel's underside 2.4 m above the LiDAR, `ahead_m` in front of it, 2 m wide,
// points every `step_m`.
std::vector<Eigen::Vector3f> lintel_ahead(double ahead_m, double step_m = 0.05) {
  std::vector<Eigen::Vector3f> points;
  for (double x = ahead_m; x <= ahead_m + 1.0 + 1e-9; x += step_m) {
    for (double y = -1.0; y <= 1.0 + 1e-9; y += step_m) {
      points.emplace_back(static_cast<float>(x), static_cast<float>(y), 2.4f);
    }
  }
  return points;
}

TEST_CASE("remembered points come back in the later LiDAR frame", "[uav_planner][lintel_memory]") {
  LintelMemory memory(LintelMemoryParams{});
  const Eigen::Isometry3d first = lidar_at(100.0, -20.0, 0.4);
  const Eigen::Vector3f seen(8.05f, 0.13f, 2.41f);
  memory.remember({seen}, first, 10.0);
  REQUIRE(memory.size() == 1);
  // Three metres on along the first frame's heading, turned a little more.
  const Eigen::Isometry3d later = first * lidar_at(3.0, 0.0, 0.1) * Eigen::Translation3d(0, 0, -1.1);
  const std::vector<Eigen::Vector3f>& recalled = memory.recall(later, 11.0);
  REQUIRE(recalled.size() == 1);
  const Eigen::Vector3d expected = later.inverse() * first * seen.cast<double>();
  CHECK((recalled[0].cast<double>() - expected).norm() < 1e-5);
}

TEST_CASE("voxel thinning keeps one point a voxel, the lowest", "[uav_planner][lintel_memory]") {
  LintelMemoryParams params;
  params.voxel_m = 0.2;
  LintelMemory memory(params);
  const Eigen::Isometry3d pose = lidar_at(0.0, 0.0);
  // Four points in the voxel [0.2, 0.4) x [0.2, 0.4) x [3.4, 3.6) of odom.
  memory.remember({{0.25f, 0.25f, 2.45f}, {0.35f, 0.3f, 2.35f}, {0.3f, 0.39f, 2.4f}}, pose, 1.0);
  memory.remember({{0.21f, 0.21f, 2.49f}}, pose, 2.0);
  REQUIRE(memory.size() == 1);
  const std::vector<Eigen::Vector3f>& recalled = memory.recall(pose, 2.0);
  REQUIRE(recalled.size() == 1);
  CHECK(recalled[0].z() == Approx(2.35f));
  // A dense lintel (0.05 m) thins to its 0.2 m voxels: 1 m x 2 m of underside.
  LintelMemory dense(params);
  dense.remember(lintel_ahead(8.0), pose, 1.0);
  CHECK(dense.size() <= 6 * 11);
  CHECK(dense.size() >= 5 * 10);
  // Non-finite points are not kept.
  LintelMemory none(params);
  none.remember({{std::numeric_limits<float>::quiet_NaN(), 0.0f, 2.4f}}, pose, 1.0);
  CHECK(none.size() == 0);
}

TEST_CASE("points behind the LiDAR and old points are forgotten", "[uav_planner][lintel_memory]") {
  LintelMemoryParams params;
  params.forget_behind_m = 5.0;
  params.max_age_s = 60.0;
  LintelMemory memory(params);
  // Seen 8-9 m ahead heading along +y in odom: odom y in [8, 9].
  const double heading = M_PI / 2;
  memory.remember(lintel_ahead(8.0), lidar_at(10.0, 0.0, heading), 0.0);
  const std::size_t seen = memory.size();
  REQUIRE(seen > 0);
  // The LiDAR at y = 12.9: its near edge 4.9 m behind, all kept.
  CHECK(memory.recall(lidar_at(10.0, 12.9, heading), 13.0).size() == seen);
  // At 13.5 the part more than 5 m behind is gone; past 14 all of it.
  const std::size_t half = memory.recall(lidar_at(10.0, 13.5, heading), 13.5).size();
  CHECK(half > 0);
  CHECK(half < seen);
  CHECK(memory.recall(lidar_at(10.0, 14.1, heading), 14.0).empty());
  CHECK(memory.size() == 0);

  // Beside the LiDAR, or ahead, they stay; they go when too old.
  memory.remember(lintel_ahead(8.0), lidar_at(0.0, 0.0), 0.0);
  const std::size_t ahead = memory.size();
  CHECK(memory.recall(lidar_at(0.0, -30.0), 59.0).size() == ahead);  // 30 m aside
  CHECK(memory.recall(lidar_at(0.0, 0.0), 60.5).empty());
  // The clock going back (a replay started over) forgets as well.
  memory.remember(lintel_ahead(8.0), lidar_at(0.0, 0.0), 100.0);
  CHECK(memory.recall(lidar_at(0.0, 0.0), 100.0 - 61.0).empty());
  // Seen again, a point's time is refreshed.
  memory.remember(lintel_ahead(8.0), lidar_at(0.0, 0.0), 0.0);
  memory.remember(lintel_ahead(8.0), lidar_at(0.0, 0.0), 50.0);
  CHECK(memory.recall(lidar_at(0.0, 0.0), 100.0).size() == ahead);

  // Behind is level: the LiDAR pitched 30 deg nose down on a ramp reaches as far
  // back (along its own axis the point would be 5.4 m behind).
  LintelMemory ramp(params);
  ramp.remember({{0.0f, 0.0f, 2.4f}}, lidar_at(0.0, 0.0), 0.0);
  const Eigen::Isometry3d pitched =
      lidar_at(4.9, 0.0) * Eigen::AngleAxisd(M_PI / 6, Eigen::Vector3d::UnitY());
  CHECK(ramp.recall(pitched, 1.0).size() == 1);
  CHECK(ramp.recall(lidar_at(5.1, 0.0), 1.0).empty());
}

TEST_CASE("the memory holds at most max_points, the oldest go", "[uav_planner][lintel_memory]") {
  LintelMemoryParams params;
  params.max_points = 20;
  LintelMemory memory(params);
  const Eigen::Isometry3d pose = lidar_at(0.0, 0.0);
  for (int k = 0; k < 30; ++k) {
    const float x = 10.0f + 0.5f * static_cast<float>(k);
    memory.remember({{x, 0.0f, 2.4f}}, pose, static_cast<double>(k));
    CHECK(memory.size() == static_cast<std::size_t>(std::min(k + 1, 20)));
  }
  // The ten oldest (x = 10 .. 14.5) are gone.
  for (const Eigen::Vector3f& p : memory.recall(pose, 30.0)) CHECK(p.x() >= 15.0f - 1e-4f);
}

TEST_CASE("a 1.2 km run under a low ceiling: the memory does not grow",
          "[uav_planner][lintel_memory]") {
  // The worst case: lintel points in every frame, 8-9 m ahead (where the OS1-64
  // still sees a 3.5 m lintel), 10 frames a second at 1 m/s.
  const LintelMemoryParams params;
  LintelMemory memory(params);
  std::size_t largest = 0, at_half = 0;
  for (int frame = 0; frame <= 12000; ++frame) {
    const double x = 0.1 * frame;
    const Eigen::Isometry3d pose = lidar_at(x, 0.0);
    const double time_s = 0.1 * frame;
    memory.recall(pose, time_s);
    memory.remember(lintel_ahead(8.0, 0.1), pose, time_s);
    largest = std::max(largest, memory.size());
    if (frame == 6000) at_half = memory.size();
  }
  // Steady state: 1 m deep lintel + 8 m ahead + 5 m behind, 0.2 m voxels, 2 m wide.
  CHECK(largest <= params.max_points);
  CHECK(largest <= (9 + 5 + 1) * 5 * 11);
  // Between two frames the window may take one column of voxels more or less.
  CHECK(memory.size() <= at_half + 11);
  CHECK(memory.size() + 11 >= at_half);
}

TEST_CASE("bad memory parameters are refused, naming the field", "[uav_planner][lintel_memory]") {
  CHECK(LintelMemoryParams{}.validate().empty());
  LintelMemoryParams p;
  p.voxel_m = 0.0;
  CHECK(p.validate() == "lintel_memory.voxel_m = 0 is outside [0.01, 1] m");
  p = LintelMemoryParams{};
  p.max_age_s = std::numeric_limits<double>::quiet_NaN();
  CHECK(p.validate().rfind("lintel_memory.max_age_s = nan", 0) == 0);
  p = LintelMemoryParams{};
  p.max_points = 0;
  CHECK(p.validate().rfind("lintel_memory.max_points = 0", 0) == 0);
  CHECK_THROWS_AS(LintelMemory(p), std::invalid_argument);
}

}  // namespace
}  // namespace flisp::uav::test

// The LiDAR fix: Euclidean clusters near the prediction or along a bearing,
// UAV-sized ones only, and the body's centre behind the visible points.
#include <catch2/catch.hpp>

#include <random>

#include "components/gimbal_tracker/lidar_range.h"

namespace flisp::tracker {
namespace {

// Points on the rear face (x = centre - 0.25) of a UAV box, and a wall plane
// at y = `wall_y`, seen from the origin.
LidarScan scene(const Eigen::Vector3d& uav, double wall_y) {
  LidarScan s;
  s.origin = Eigen::Vector3d::Zero();
  std::mt19937 rng(1);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  for (int i = 0; i < 40; ++i) {
    s.points.emplace_back(uav.x() - 0.25f, uav.y() + 0.25f * u(rng), uav.z() + 0.08f * u(rng));
  }
  for (int i = 0; i < 4000; ++i) {
    s.points.emplace_back(uav.x() + 6.0f * u(rng), wall_y, uav.z() + 3.0f * u(rng));
  }
  return s;
}

TEST_CASE("the UAV's cluster near the prediction, its centre behind its face", "[gimbal_tracker]") {
  const Eigen::Vector3d uav(10.0, 0.0, 0.0);  // straight ahead: the depth is along x
  const LidarScan s = scene(uav, 1.5);
  LidarRangeParams p;
  p.centre_depth_m = 0.25;
  const auto fix = find_uav_near(s, p, uav + Eigen::Vector3d(0.3, -0.2, 0.1), 1.5);
  REQUIRE(fix);
  CHECK(fix->points == 40);
  CHECK((fix->position - uav).norm() < 0.03);
  CHECK(fix->extent_m < 0.35);
}

TEST_CASE("a wall inside the window is too large to be the UAV", "[gimbal_tracker]") {
  const Eigen::Vector3d uav(10.0, 0.0, 2.5);
  LidarScan s = scene(uav, 1.0);
  s.points.resize(0);
  const LidarScan wall_only = [&] {
    LidarScan w = scene(uav, 1.0);
    w.points.erase(w.points.begin(), w.points.begin() + 40);
    return w;
  }();
  CHECK_FALSE(find_uav_near(wall_only, LidarRangeParams{}, uav, 2.0));
  CHECK_FALSE(find_uav_near(s, LidarRangeParams{}, uav, 2.0));  // no points at all
}

TEST_CASE("sparse pieces of a wall are not isolated: not the UAV", "[gimbal_tracker]") {
  // Wall returns in small groups 0.3 m apart (a sparse scan at range): each
  // group is a small cluster, but with neighbours all round.
  LidarScan s;
  s.origin = Eigen::Vector3d::Zero();
  for (int i = -5; i <= 5; ++i) {
    for (int j = -5; j <= 5; ++j) {
      for (int k = 0; k < 4; ++k) s.points.emplace_back(10.0f, 0.3f * i + 0.02f * k, 2.0f + 0.3f * j);
    }
  }
  CHECK_FALSE(find_uav_near(s, LidarRangeParams{}, Eigen::Vector3d(10.0, 0.0, 2.0), 1.0));
  LidarRangeParams lenient;
  lenient.isolation_m = 0.1;
  CHECK(find_uav_near(s, lenient, Eigen::Vector3d(10.0, 0.0, 2.0), 1.0));
}

TEST_CASE("along a bearing the nearest UAV-sized cluster is taken", "[gimbal_tracker]") {
  const Eigen::Vector3d uav(8.0, 0.5, 2.0);
  LidarScan s = scene(uav, 3.0);
  // A second small object further along the same ray.
  for (int i = 0; i < 20; ++i) s.points.emplace_back(16.0f, 1.0f + 0.01f * i, 4.0f);
  const Eigen::Vector3d direction = (uav - Eigen::Vector3d(0.25, 0, 0)).normalized();
  const auto fix = find_uav_along(s, LidarRangeParams{}, s.origin, direction, 0.5, 1.0, 40.0);
  REQUIRE(fix);
  CHECK((fix->centroid - Eigen::Vector3d(7.75, 0.5, 2.0)).norm() < 0.1);
  CHECK_FALSE(find_uav_along(s, LidarRangeParams{}, s.origin, direction, 0.5, 9.0, 12.0));
}

}  // namespace
}  // namespace flisp::tracker

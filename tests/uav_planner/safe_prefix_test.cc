// The safe prefix (path_check.h, docs/uav_planner.md "Safe prefix"): a path whose
// far part cannot keep r_safe is cut before the first waypoint that does not,
// when at least safety.min_prefix_m is left; an obstacle nearer than that blocks.
#include <catch2/catch.hpp>

#include "components/uav_planner/uav_planner.h"
#include "tests/uav_planner/test_clouds.h"

namespace flisp::uav::test {
namespace {

const Eigen::Vector3d kUp = Eigen::Vector3d::UnitZ();

// Pillars every 0.4 m across the tunnel at x = `at_x`: no gap the sphere reaches.
PointSet wall_at(double at_x) {
  PointSet cloud;
  for (double y = -4.0; y <= 4.0; y += 0.4) cloud.add_pillar(at_x, y, 0.1, kFloorZ + 7.0);
  return cloud;
}

TEST_CASE("an obstacle 30 m ahead: the path is the safe prefix before it", "[uav_planner]") {
  const PointSet cloud = wall_at(30.0);
  const UavPlannerParams params;
  const UavPlan plan = uav::plan(straight_ugv_path(50.0), cloud.view(), kUp, params);
  REQUIRE(plan.status == UavPlanStatus::shortened);
  // The wall's points at x >= 29.9: segment 28-29 passes 0.9 m from them, 29-30
  // through them, so waypoints 0-28 remain.
  REQUIRE(plan.path_m.size() == 29);
  CHECK(plan.path_m.back().x() == Approx(28.0));
  CHECK(plan.truncated_at_m == Approx(28.0));
  CHECK(min_distance_to_polyline(cloud, plan.path_m) >= params.safety.r_safe_m);
  double nearest_to_a_waypoint = INFINITY;
  for (std::size_t k = 0; k < cloud.x.size(); ++k) {
    const Eigen::Vector3d e(cloud.x[k], cloud.y[k], cloud.z[k]);
    for (const Eigen::Vector3d& p : plan.path_m) {
      nearest_to_a_waypoint = std::min(nearest_to_a_waypoint, (p - e).norm());
    }
  }
  CHECK(nearest_to_a_waypoint >= params.safety.r_safe_m);
  CHECK(plan.reason.rfind("path ends 28 m ahead: waypoint 29 passes ", 0) == 0);
  CHECK(plan.reason.find(" m from a point (r_safe 0.8 m); 29 waypoints, ") != std::string::npos);
}

TEST_CASE("an obstacle 2 m ahead blocks, as does a prefix below safety.min_prefix_m",
          "[uav_planner]") {
  UavPlannerParams params;
  const PointSet near = wall_at(2.0);
  const UavPlan blocked = uav::plan(straight_ugv_path(50.0), near.view(), kUp, params);
  CHECK(blocked.status == UavPlanStatus::blocked);
  CHECK(blocked.path_m.empty());
  CHECK(blocked.truncated_at_m == 0.0);
  CHECK(blocked.reason.rfind("no path keeps r_safe = 0.8 m from the obstacles: waypoint 1 passes ", 0) == 0);
  CHECK(blocked.reason.find("the safe part (0 m) is shorter than safety.min_prefix_m = 5 m") !=
        std::string::npos);

  // 28 m left before the wall at 30 m: blocked with a longer minimum, cut with 28 m.
  const PointSet far = wall_at(30.0);
  params.safety.min_prefix_m = 28.5;
  CHECK(uav::plan(straight_ugv_path(50.0), far.view(), kUp, params).status == UavPlanStatus::blocked);
  params.safety.min_prefix_m = 28.0;
  CHECK(uav::plan(straight_ugv_path(50.0), far.view(), kUp, params).status == UavPlanStatus::shortened);
}

TEST_CASE("safety.min_prefix_m is checked", "[uav_planner]") {
  UavPlannerParams params;
  params.safety.min_prefix_m = -1.0;
  CHECK(params.validate().rfind("safety.min_prefix_m = -1 is outside [0, 1000] m", 0) == 0);
}

}  // namespace
}  // namespace flisp::uav::test

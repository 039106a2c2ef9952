// The sluice-gate "dive and recovery" (gate_dive.h), on a hand-built gate in
// both directions.
#include <catch2/catch.hpp>

#include "components/uav_planner/uav_planner.h"
#include "tests/uav_planner/test_clouds.h"

namespace flisp::uav::test {
namespace {

const Eigen::Vector3d kUp = Eigen::Vector3d::UnitZ();

// A 1 m thick gate at x = 15 with a 4 m wide opening 3.5 m high.
PointSet gate_cloud() {
  PointSet cloud;
  cloud.add_gate(15.0, 1.0, 2.0, kFloorZ + 3.5, kFloorZ + 9.0);
  return cloud;
}

double height_at(const std::vector<Eigen::Vector3d>& path, double x) {
  double best = INFINITY, height = NAN;
  for (const Eigen::Vector3d& p : path) {
    if (std::abs(p.x() - x) < best) {
      best = std::abs(p.x() - x);
      height = p.z() - kFloorZ;
    }
  }
  return height;
}

void check_dive_and_recovery(const UavPlan& plan, const PointSet& cloud, double first_x, double last_x) {
  const UavPlannerParams params;
  REQUIRE(plan.status == UavPlanStatus::ok);
  CHECK(plan.gate.lintel_points > 0);
  CHECK(plan.gate.lowest_lintel_height_m == Approx(3.5).margin(0.01));
  // Under the gate's whole thickness: at most the lintel less r_safe (and the margin).
  for (double x = 15.0; x <= 16.0; x += 0.5) {
    CHECK(height_at(plan.path_m, x) <= 3.5 - params.safety.r_safe_m + 1e-6);
    CHECK(height_at(plan.path_m, x) >= params.safety.min_flight_height_m);
  }
  // Desired altitude at both ends: the descent before, the recovery after.
  CHECK(height_at(plan.path_m, first_x) == Approx(5.0));
  CHECK(height_at(plan.path_m, last_x) == Approx(5.0));
  // Descent and climb no steeper than the slope.
  for (std::size_t i = 1; i < plan.path_m.size(); ++i) {
    const Eigen::Vector3d step = plan.path_m[i] - plan.path_m[i - 1];
    CHECK(std::abs(step.z()) <= params.gate.max_climb_slope * std::abs(step.x()) + 1e-9);
  }
  CHECK(min_distance_to_polyline(cloud, plan.path_m) >= params.safety.r_safe_m);
}

TEST_CASE("gate forwards: the UAV dives under the lintel by r_safe and climbs back", "[uav_planner]") {
  const PointSet cloud = gate_cloud();
  const UavPlan plan = uav::plan(straight_ugv_path(), cloud.view(), kUp, UavPlannerParams{});
  check_dive_and_recovery(plan, cloud, 0.0, 30.0);
  CHECK(plan.gate.first_station_m < 15.0);
  CHECK(plan.gate.last_station_m > 16.0);
  CHECK(plan.reason.find("gate dive") != std::string::npos);
}

TEST_CASE("gate backwards: the same manoeuvre driving towards -x", "[uav_planner]") {
  // The vehicle beyond the gate facing back: the path runs from x = 30 to x = 0.
  std::vector<Eigen::Vector3d> ugv = straight_ugv_path();
  std::reverse(ugv.begin(), ugv.end());
  PointSet cloud;
  // Seen from the far side, the face is at x = 16 and the lintel's underside
  // runs back to 15.
  cloud.add_gate(15.0, 1.0, 2.0, kFloorZ + 3.5, kFloorZ + 9.0);
  const UavPlan plan = uav::plan(ugv, cloud.view(), kUp, UavPlannerParams{});
  check_dive_and_recovery(plan, cloud, 30.0, 0.0);
}

TEST_CASE("an opening too low for the UAV: the path ends before the gate", "[uav_planner]") {
  PointSet cloud;
  cloud.add_gate(15.0, 1.0, 2.0, kFloorZ + 3.0, kFloorZ + 9.0);  // 3.0 - 0.9 < 2.5
  const UavPlannerParams params;
  const UavPlan plan = uav::plan(straight_ugv_path(), cloud.view(), kUp, params);
  REQUIRE(plan.status == UavPlanStatus::shortened);
  REQUIRE(plan.path_m.size() >= 6);
  CHECK(plan.path_m.back().x() < 15.0 - params.safety.r_safe_m);
  CHECK(plan.truncated_at_m == Approx(plan.path_m.back().x()));
  CHECK(min_distance_to_polyline(cloud, plan.path_m) >= params.safety.r_safe_m);
  CHECK(plan.reason.rfind("path ends ", 0) == 0);
  CHECK(plan.reason.find("(r_safe 0.8 m)") != std::string::npos);
}

TEST_CASE("an opening too low for the UAV 2 m ahead blocks it", "[uav_planner]") {
  PointSet cloud;
  cloud.add_gate(2.0, 1.0, 2.0, kFloorZ + 3.0, kFloorZ + 9.0);
  const UavPlan plan = uav::plan(straight_ugv_path(), cloud.view(), kUp, UavPlannerParams{});
  CHECK(plan.status == UavPlanStatus::blocked);
  CHECK(plan.path_m.empty());
  CHECK(plan.reason.find("no path keeps r_safe = 0.8 m") != std::string::npos);
}

TEST_CASE("a lintel high above the UAV is not dived under", "[uav_planner]") {
  PointSet cloud;
  cloud.add_gate(15.0, 1.0, 2.0, kFloorZ + 7.0, kFloorZ + 9.0);  // 2 m above the path
  const UavPlan plan = uav::plan(straight_ugv_path(), cloud.view(), kUp, UavPlannerParams{});
  REQUIRE(plan.status == UavPlanStatus::ok);
  CHECK(plan.gate.dived_waypoints == 0);
  for (const Eigen::Vector3d& p : plan.path_m) CHECK(p.z() == Approx(kFloorZ + 5.0));
}

}  // namespace
}  // namespace flisp::uav::test

// The UAV planner on simulated OS1-64 sweeps of the world files, over the UGV
// planner's own path: a straight tunnel, people, a curve and the sluice gate in
// both directions (Table I scenarios 1, 4, 8 and 9).
#include <catch2/catch.hpp>

#include "components/point_cloud_utils/point_cloud_fields.h"
#include "components/uav_planner/uav_planner.h"
#include "tests/uav_planner/sim_frames.h"

namespace flisp::uav::test {
namespace {

const Eigen::Vector3d kUp = Eigen::Vector3d::UnitZ();

// Least distance from any finite point of the frame to the path's segments.
double min_cloud_distance(const SimWorld::Frame& frame, const std::vector<Eigen::Vector3d>& path) {
  const ugv::CloudView view = frame.view();
  double best = INFINITY;
  view.for_each([&](const Eigen::Vector3f& pf, std::size_t) {
    if (!pf.allFinite()) return;
    const Eigen::Vector3d e = pf.cast<double>();
    for (std::size_t j = 0; j + 1 < path.size(); ++j) {
      const Eigen::Vector3d ab = path[j + 1] - path[j];
      const double t = std::clamp((e - path[j]).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
      best = std::min(best, (path[j] + t * ab - e).norm());
    }
  });
  return best;
}

UavPlan plan_on(const SimWorld::Frame& frame) {
  REQUIRE((frame.ugv.status == ugv::PlanStatus::ok || frame.ugv.status == ugv::PlanStatus::degraded));
  return uav::plan(frame.ugv.path_m, frame.view(), kUp, UavPlannerParams{});
}

TEST_CASE("straight tunnel: 5 m above the UGV path, nothing in the corridor", "[uav_planner]") {
  const SimWorld world("config/worlds/straight.yaml");
  const SimWorld::Frame frame = world.scan(world.start_station_m(), world.start_heading_rad());
  const UavPlan plan = plan_on(frame);
  REQUIRE(plan.status == UavPlanStatus::ok);
  CHECK(plan.gate.dived_waypoints == 0);
  for (std::size_t i = 0; i < plan.path_m.size(); ++i) {
    CHECK(plan.path_m[i].z() - frame.floor_z_in_lidar_m == Approx(5.0).margin(0.3));
  }
  CHECK(min_cloud_distance(frame, plan.path_m) >= 0.8);
}

TEST_CASE("people on the path: the UAV passes over them", "[uav_planner]") {
  const SimWorld world("config/worlds/straight_several_people.yaml");
  const SimWorld::Frame frame = world.scan(world.start_station_m(), world.start_heading_rad());
  const UavPlan plan = plan_on(frame);
  REQUIRE(plan.status == UavPlanStatus::ok);
  CHECK(min_cloud_distance(frame, plan.path_m) >= 0.8);
}

TEST_CASE("curve: the path keeps r_safe and the sphere", "[uav_planner]") {
  const SimWorld world("config/worlds/left_turn.yaml");
  const SimWorld::Frame frame = world.scan(world.start_station_m() + 10.0, world.start_heading_rad());
  const UavPlan plan = plan_on(frame);
  REQUIRE(plan.status == UavPlanStatus::ok);
  CHECK(min_cloud_distance(frame, plan.path_m) >= 0.8);
}

// The gate (upstream face at station 60, 1 m thick, opening 3.5 m high) seen from
// `station_m` with the vehicle facing `heading` (0: towards growing stations).
void check_gate_dive(const SimWorld& world, double station_m, double heading) {
  const SimWorld::Frame frame = world.scan(station_m, heading);
  const UavPlan plan = plan_on(frame);
  INFO(plan.reason);
  REQUIRE(plan.status == UavPlanStatus::ok);
  CHECK(plan.gate.dived_waypoints > 0);
  CHECK(plan.gate.lowest_lintel_height_m == Approx(3.5).margin(0.1));
  CHECK(min_cloud_distance(frame, plan.path_m) >= 0.8);
  // Heights above the floor: the desired altitude first, under the lintel less
  // r_safe in the gate, and back at the desired altitude once past it.
  const Eigen::Isometry3d& to_world = frame.world_from_lidar;
  double lowest_in_gate = INFINITY, last_height = NAN;
  for (const Eigen::Vector3d& p : plan.path_m) {
    const Eigen::Vector3d w = to_world * p;
    if (w.x() >= 59.9 && w.x() <= 61.1) lowest_in_gate = std::min(lowest_in_gate, w.z());
    last_height = w.z();
  }
  CHECK(lowest_in_gate <= 3.5 - 0.8);
  CHECK((to_world * plan.path_m.front()).z() == Approx(5.0).margin(0.3));
  CHECK(last_height == Approx(5.0).margin(0.3));
}

TEST_CASE("sluice gate forwards: dive under the lintel and recovery", "[uav_planner]") {
  const SimWorld world("config/worlds/sluice_gate.yaml");
  check_gate_dive(world, 45.0, world.start_heading_rad());
}

TEST_CASE("sluice gate reverse: dive under the lintel and recovery", "[uav_planner]") {
  const SimWorld world("config/worlds/sluice_gate_reverse.yaml");
  check_gate_dive(world, 76.0, world.start_heading_rad());
}

}  // namespace
}  // namespace flisp::uav::test

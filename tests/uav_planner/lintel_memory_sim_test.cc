// The lintel memory with the planner on simulated OS1-64 sweeps approaching the
// sluice gate (config/worlds/sluice_gate.yaml, a 1 m gate at station 60 with a
// 3.5 m high opening) and through it, both ways. The LiDAR, 1.1 m up with a
// +-16.6 deg field of view, loses the lintel within 8 m of the gate: per scan,
// the near frames' UAV paths climb back into it; with the memory every path
// stays r_safe below it.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "components/uav_planner/lintel_memory.h"
#include "components/uav_planner/uav_planner.h"
#include "tests/uav_planner/sim_frames.h"
#include "tests/uav_planner/sluice_gate_lintel.h"

namespace flisp::uav::test {
namespace {

const Eigen::Vector3d kUp = Eigen::Vector3d::UnitZ();

struct Pass {
  std::vector<double> clearance;  ///< per station, from the lintel (infinity: the path misses it)
  std::vector<std::size_t> remembered;  ///< remembered lintel points the gate stage used
  std::vector<std::string> reasons;
};

// The planner over the sweeps from `stations` (heading: 0 forwards, pi back), with
// or without the memory. The odometry frame is the world moved and turned, so
// that the memory's frame is not the world's; the odometry is exact.
Pass drive(const SimWorld& world, const std::vector<double>& stations, double heading,
           bool memory_on) {
  Eigen::Isometry3d odom_from_world = Eigen::Isometry3d::Identity();
  odom_from_world.translation() = Eigen::Vector3d(-250.0, 40.0, 3.0);
  odom_from_world.linear() = Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  UavPlanner planner{UavPlannerParams{}};
  LintelMemory memory{LintelMemoryParams{}};
  const std::vector<Eigen::Vector3f> none;
  Pass pass;
  for (const double station : stations) {
    const SimWorld::Frame frame = world.scan(station, heading);
    REQUIRE(frame.ugv.path_m.size() >= 2);
    const Eigen::Isometry3d odom_from_lidar = odom_from_world * frame.world_from_lidar;
    const double time_s = std::abs(station - stations.front());  // 1 m/s
    const UavPlan plan = planner.plan(frame.ugv.path_m, frame.ugv.centreline_m, frame.view(), kUp,
                                      memory_on ? memory.recall(odom_from_lidar, time_s) : none);
    INFO("station " << station << ": " << plan.reason);
    REQUIRE(plan.status == UavPlanStatus::ok);
    if (memory_on) memory.remember(plan.lintel_points_m, odom_from_lidar, time_s);
    std::vector<Eigen::Vector3d> world_path;
    for (const Eigen::Vector3d& p : plan.path_m) world_path.push_back(frame.world_from_lidar * p);
    pass.clearance.push_back(lintel_clearance(world_path));
    pass.remembered.push_back(plan.gate.remembered_lintel_points);
    pass.reasons.push_back(plan.reason);
  }
  return pass;
}

void check_memory_keeps_r_safe(const SimWorld& world, const std::vector<double>& stations,
                               double heading, std::size_t first_unseen) {
  const double r_safe = UavPlannerParams{}.safety.r_safe_m;
  const Pass per_scan = drive(world, stations, heading, false);
  const Pass remembered = drive(world, stations, heading, true);
  for (std::size_t i = 0; i < stations.size(); ++i) {
    INFO("station " << stations[i] << "\n  per scan: " << per_scan.reasons[i]
                    << " (clearance " << per_scan.clearance[i] << ")\n  with memory: "
                    << remembered.reasons[i] << " (clearance " << remembered.clearance[i] << ")");
    // The lintel's lowest points are 3.5 m, measured with range noise: a few cm.
    CHECK(remembered.clearance[i] >= r_safe - 0.03);
    if (i < first_unseen) {
      // The lintel in view: the same dive either way.
      CHECK(per_scan.clearance[i] >= r_safe - 0.03);
    } else {
      // Out of the LiDAR's view: per scan the path climbs into the lintel.
      CHECK(per_scan.clearance[i] < r_safe - 0.3);
      CHECK(remembered.remembered[i] > 0);
    }
  }
}

TEST_CASE("sluice gate forwards: with the lintel memory every path stays r_safe below the "
          "lintel, per scan the near ones do not",
          "[uav_planner][lintel_memory]") {
  const SimWorld world("config/worlds/sluice_gate.yaml");
  // The LiDAR 0.3 m ahead of the station: (3.5 - 1.1) / tan(16.6 deg) = 8 m
  // before the face it loses the lintel; at 52 (7.7 m) its top beams still
  // graze the lintel's edge, from 56 on they see none; at 61 the LiDAR is 0.3 m
  // past the gate's back.
  check_memory_keeps_r_safe(world, {30.0, 40.0, 48.0, 52.0, 56.0, 59.0, 61.0}, 0.0, 4);
}

TEST_CASE("sluice gate reverse: the same through the gate's other face",
          "[uav_planner][lintel_memory]") {
  const SimWorld world("config/worlds/sluice_gate_reverse.yaml");
  // Facing back: the LiDAR 0.3 m behind the station, the gate's face at 61.
  check_memory_keeps_r_safe(world, {91.0, 81.0, 73.0, 69.0, 65.0, 62.0, 60.0}, M_PI, 4);
}

}  // namespace
}  // namespace flisp::uav::test

// uav/flisp_planner hosted by the framework in one process: a feeder publishes a
// simulated sluice-gate cloud, a UGV path and a centreline stamped like it, a sink
// keeps the UAV paths and statuses. DDS domains 110-114.
#include <catch2/catch.hpp>

#include <chrono>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "core/clock.h"
#include "core/component.h"
#include "core/component_registry.h"
#include "core/deployment.h"
#include "core/runtime/process.h"
#include "flisp/msg/path.h"
#include "flisp/msg/planner_status.h"
#include "flisp/msg/point_cloud.h"
#include "tests/support/child_process.h"
#include "tests/uav_planner/component/planner_io.h"
#include "tests/uav_planner/sim_frames.h"

namespace flisp::uav::test {
namespace {

std::string deployment_yaml(int domain_id) {
  return "name: uav_planner_test\n"
         "domain_id: " + std::to_string(domain_id) + "\n"
         "transport: {interfaces: [127.0.0.1]}\n"
         "processes:\n"
         "  - name: only\n"
         "    components:\n"
         "      - {name: feeder, type: test/uav_feeder,\n"
         "         remap: {cloud: lidar/points, ugv_path: ugv/path, centreline: ugv/centreline}}\n"
         "      - name: planner\n"
         "        type: uav/flisp_planner\n"
         "        params: {safety: {r_safe_m: 0.8}}\n"
         "        remap: {cloud: lidar/points, ugv_path: ugv/path, centreline: ugv/centreline,\n"
         "                path: uav/path, status: uav/status}\n"
         "      - {name: sink, type: test/uav_sink, remap: {path: uav/path, status: uav/status}}\n";
}

msg::Path ugv_path_message(const std::vector<Eigen::Vector3d>& points, const msg::Header& header,
                           msg::PathStatus status, const std::string& reason) {
  msg::Path path;
  path.header(header);
  path.status(status);
  path.reason(reason);
  for (const Eigen::Vector3d& p : points) {
    msg::PoseStamped pose;
    pose.header(header);
    pose.pose().position().x(p.x());
    pose.pose().position().y(p.y());
    pose.pose().position().z(p.z());
    pose.pose().orientation().w(1.0);
    path.poses().push_back(pose);
  }
  return path;
}

TEST_CASE("uav/flisp_planner: a UGV path, its cloud and centreline give a UAV path under the "
          "gate; a blocked UGV path makes the UAV hold; a lost centreline, P_h from the UGV path",
          "[uav_planner][component]") {
  const SimWorld world("config/worlds/sluice_gate.yaml");
  SimWorld::Frame frame = world.scan(45.0, 0.0);
  REQUIRE(frame.ugv.path_m.size() >= 2);

  const core::Deployment deployment = core::parse_deployment(deployment_yaml(110), "uav.yaml");
  core::runtime::Process process(deployment, "only");
  process.start();

  // Four frames 0.1 s apart: planned with its centreline; blocked; its centreline
  // lost; planned with its centreline. The clear tunnel's UGV path runs along the
  // centreline, so it serves as the centreline here.
  std::vector<core::TimeNs> stamps;
  for (int k = 0; k < 4; ++k) stamps.push_back(core::seconds_to_ns(100.0 + 0.1 * k));
  msg::Header header;
  header.frame_id(frame.cloud.header().frame_id());
  msg::PointCloud cloud = frame.cloud;
  for (int k = 0; k < 4; ++k) {
    header.stamp(core::to_msg_time(stamps[k]));
    cloud.header(header);
    exchange().send(cloud);
    const bool blocked = k == 1;
    const std::vector<Eigen::Vector3d> points = blocked ? std::vector<Eigen::Vector3d>{} : frame.ugv.path_m;
    const Centreline centreline{
        ugv_path_message(points, header, blocked ? msg::PATH_BLOCKED : msg::PATH_VALID, "")};
    // The first centreline before its path (as between processes), the others after.
    if (k == 0) exchange().send(centreline);
    exchange().send(ugv_path_message(points, header, blocked ? msg::PATH_BLOCKED : msg::PATH_VALID,
                                     blocked ? "blocked: a person" : ""));
    if (k != 0 && k != 2) exchange().send(centreline);
  }

  const bool arrived = flisp::test::wait_until(
      [&] {
        for (const core::TimeNs stamp : stamps) {
          if (!exchange().result(stamp)) return false;
        }
        return true;
      },
      std::chrono::seconds(20));
  process.stop();
  REQUIRE(arrived);

  const auto [path, status] = *exchange().result(stamps[0]);
  INFO(status.reason());
  CHECK(status.planner() == "flisp_uav");
  CHECK(status.state() == msg::PLANNER_OK);
  CHECK(path.status() == msg::PATH_VALID);
  CHECK(path.header().frame_id() == "os_lidar");
  REQUIRE(path.poses().size() > 10);
  CHECK(status.stages().size() >= 6);
  CHECK(status.reason().find("P_h from the centreline") != std::string::npos);
  CHECK(status.reason().find("non-finite points skipped") != std::string::npos);  // no returns
  // 5 m above the floor at the start, lower under the gate (station 60, 15 m ahead).
  const double floor_z = frame.floor_z_in_lidar_m;
  CHECK(path.poses().front().pose().position().z() - floor_z == Approx(5.0).margin(0.3));
  double lowest = INFINITY;
  for (const msg::PoseStamped& pose : path.poses()) {
    lowest = std::min(lowest, pose.pose().position().z() - floor_z);
  }
  CHECK(lowest <= 3.5 - 0.8 + 0.05);

  const auto [held, held_status] = *exchange().result(stamps[1]);
  CHECK(held.status() == msg::PATH_BLOCKED);
  CHECK(held.poses().empty());
  CHECK(held.reason() == "UAV holds: the UGV path is blocked: blocked: a person");
  CHECK(held_status.state() == msg::PLANNER_STOPPED);

  const auto [fallback, fallback_status] = *exchange().result(stamps[2]);
  INFO(fallback_status.reason());
  CHECK(fallback.status() == msg::PATH_VALID);
  CHECK(fallback_status.reason().find("P_h from the UGV path: the centreline of this UGV path did not come") !=
        std::string::npos);

  const auto [again, again_status] = *exchange().result(stamps[3]);
  CHECK(again.status() == msg::PATH_VALID);
  CHECK(again_status.reason().find("P_h from the centreline") != std::string::npos);
  CHECK(again_status.reason().find("P_h from the UGV path") == std::string::npos);
}

}  // namespace
}  // namespace flisp::uav::test

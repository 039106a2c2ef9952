// uav/flisp_planner's lintel memory hosted by the framework in one process: a
// feeder publishes the UGV odometry, simulated sluice-gate clouds and their UGV
// paths as the UGV approaches the gate; a sink keeps the UAV paths and statuses.
// With the odometry the frames that no longer see the lintel still dive under
// it; without odometry, or with none near the cloud's stamp, each cloud is
// planned on alone and the status says why. DDS domains 187 and 188.
#include <catch2/catch.hpp>

#include <chrono>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "core/clock.h"
#include "core/component.h"
#include "core/component_registry.h"
#include "core/deployment.h"
#include "core/runtime/process.h"
#include "flisp/msg/geometry.h"
#include "flisp/msg/path.h"
#include "flisp/msg/planner_status.h"
#include "flisp/msg/point_cloud.h"
#include "tests/support/child_process.h"
#include "tests/uav_planner/component/planner_io.h"
#include "tests/uav_planner/sim_frames.h"
#include "tests/uav_planner/sluice_gate_lintel.h"

namespace flisp::uav::test {
namespace {

constexpr double kRSafe = 0.8;  // the planner's default r_safe

std::string deployment_yaml(int domain_id) {
  return "name: lintel_memory_test\n"
         "domain_id: " + std::to_string(domain_id) + "\n"
         "transport: {interfaces: [127.0.0.1]}\n"
         "processes:\n"
         "  - name: only\n"
         "    components:\n"
         "      - {name: feeder, type: test/uav_feeder,\n"
         "         remap: {odometry: ugv/odometry, cloud: lidar/points, ugv_path: ugv/path}}\n"
         "      - name: planner\n"
         "        type: uav/flisp_planner\n"
         "        params: {use_centreline: false, mount: {x_m: 0.3, z_m: 1.1}}\n"
         "        remap: {odometry: ugv/odometry, cloud: lidar/points, ugv_path: ugv/path,\n"
         "                path: uav/path, status: uav/status}\n"
         "      - {name: sink, type: test/uav_sink, remap: {path: uav/path, status: uav/status}}\n";
}

msg::Header header_at(core::TimeNs stamp, const std::string& frame) {
  msg::Header header;
  header.stamp(core::to_msg_time(stamp));
  header.frame_id(frame);
  return header;
}

// The UGV's base_link in odom (here the world) when the LiDAR, mounted 0.3 m
// ahead and 1.1 m up (sim_frames.h), is at `world_from_lidar`.
msg::Odometry odometry_message(const Eigen::Isometry3d& world_from_lidar, core::TimeNs stamp) {
  const Eigen::Isometry3d base = world_from_lidar * Eigen::Translation3d(-0.3, 0.0, -1.1);
  const Eigen::Quaterniond q(base.linear());
  msg::Odometry odometry;
  odometry.header(header_at(stamp, "odom"));
  odometry.child_frame_id("base_link");
  odometry.pose().position().x(base.translation().x());
  odometry.pose().position().y(base.translation().y());
  odometry.pose().position().z(base.translation().z());
  odometry.pose().orientation().x(q.x());
  odometry.pose().orientation().y(q.y());
  odometry.pose().orientation().z(q.z());
  odometry.pose().orientation().w(q.w());
  return odometry;
}

msg::Path ugv_path_message(const std::vector<Eigen::Vector3d>& points, const msg::Header& header) {
  msg::Path path;
  path.header(header);
  path.status(msg::PATH_VALID);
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

// Queues one frame: the odometry (stamped `odometry_stamp`, none when nullopt),
// the cloud and its UGV path, both stamped `stamp`.
void send_frame(const SimWorld::Frame& frame, core::TimeNs stamp,
                std::optional<core::TimeNs> odometry_stamp) {
  if (odometry_stamp) exchange().send(odometry_message(frame.world_from_lidar, *odometry_stamp));
  const msg::Header header = header_at(stamp, frame.cloud.header().frame_id().to_string());
  msg::PointCloud cloud = frame.cloud;
  cloud.header(header);
  exchange().send(std::move(cloud));
  exchange().send(ugv_path_message(frame.ugv.path_m, header));
}

// Runs the deployment on `domain_id` until every stamp has its UAV path and status.
bool run_until_answered(int domain_id, const std::vector<core::TimeNs>& stamps) {
  const core::Deployment deployment = core::parse_deployment(deployment_yaml(domain_id), "uav.yaml");
  core::runtime::Process process(deployment, "only");
  process.start();
  const bool answered = flisp::test::wait_until(
      [&] {
        for (const core::TimeNs stamp : stamps) {
          if (!exchange().result(stamp)) return false;
        }
        return true;
      },
      std::chrono::seconds(30));
  process.stop();
  return answered;
}

double clearance_of(const msg::Path& path, const SimWorld::Frame& frame) {
  std::vector<Eigen::Vector3d> world;
  for (const msg::PoseStamped& pose : path.poses()) {
    const auto& p = pose.pose().position();
    world.push_back(frame.world_from_lidar * Eigen::Vector3d(p.x(), p.y(), p.z()));
  }
  return lintel_clearance(world);
}

TEST_CASE("uav/flisp_planner with the UGV odometry: frames that no longer see the lintel "
          "still dive under it",
          "[uav_planner][component][lintel_memory]") {
  const SimWorld world("config/worlds/sluice_gate.yaml");
  // 48: the lintel in view; 56 and 59: out of the OS1-64's view.
  const std::vector<double> stations{48.0, 56.0, 59.0};
  std::vector<SimWorld::Frame> frames;
  std::vector<core::TimeNs> stamps;
  for (std::size_t k = 0; k < stations.size(); ++k) {
    frames.push_back(world.scan(stations[k], 0.0));
    stamps.push_back(core::seconds_to_ns(100.0 + 0.1 * static_cast<double>(k)));
    // The odometry 10 ms from the cloud's stamp, as sim/ugv's 50 Hz gives it.
    send_frame(frames.back(), stamps.back(), stamps.back() - core::seconds_to_ns(0.01));
    exchange().send(AwaitAnswer{stamps.back()});
  }
  REQUIRE(run_until_answered(187, stamps));

  for (std::size_t k = 0; k < stations.size(); ++k) {
    const auto [path, status] = *exchange().result(stamps[k]);
    INFO("station " << stations[k] << ": " << status.reason());
    REQUIRE(path.status() == msg::PATH_VALID);
    CHECK(status.state() == msg::PLANNER_OK);
    CHECK(status.reason().find("lintel memory unused") == std::string::npos);
    CHECK(clearance_of(path, frames[k]) >= kRSafe - 0.03);
    if (k > 0) CHECK(status.reason().find("lintel points remembered") != std::string::npos);
  }
}

TEST_CASE("uav/flisp_planner without odometry, or with none near the cloud's stamp: each cloud "
          "planned on alone, and the status says why",
          "[uav_planner][component][lintel_memory]") {
  const SimWorld world("config/worlds/sluice_gate.yaml");
  const SimWorld::Frame near = world.scan(56.0, 0.0);
  const std::vector<core::TimeNs> stamps{core::seconds_to_ns(200.0), core::seconds_to_ns(200.1)};
  send_frame(near, stamps[0], std::nullopt);
  exchange().send(AwaitAnswer{stamps[0]});
  send_frame(near, stamps[1], stamps[1] - core::seconds_to_ns(1.0));  // 1 s old
  REQUIRE(run_until_answered(188, stamps));

  const auto [alone, alone_status] = *exchange().result(stamps[0]);
  INFO(alone_status.reason());
  CHECK(alone.status() == msg::PATH_VALID);
  REQUIRE(alone.poses().size() > 10);
  CHECK(alone_status.reason().find("lintel memory unused: no UGV odometry has come on input "
                                   "'odometry'") != std::string::npos);
  // Per scan, 4 m before the face: no lintel seen, no dive (the flaw the memory mends).
  CHECK(alone_status.reason().find("gate dive") == std::string::npos);
  CHECK(clearance_of(alone, near) < kRSafe);

  const auto [stale, stale_status] = *exchange().result(stamps[1]);
  INFO(stale_status.reason());
  CHECK(stale.status() == msg::PATH_VALID);
  CHECK(stale_status.reason().find("lintel memory unused: the UGV odometry nearest the cloud's "
                                   "stamp is 1 s from it (odometry_tolerance_s 0.05)") !=
        std::string::npos);
}

}  // namespace
}  // namespace flisp::uav::test

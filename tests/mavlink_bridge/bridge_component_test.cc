// sim/uav + sim/px4 + uav/mavlink_bridge hosted by the framework in one
// process (real time, DDS domains 231-232), talking MAVLink over UDP on
// 127.0.0.1: a test component plays the follower (body setpoints), the UAV
// planner (paths), the tracker (the UAV's ground truth relative to a UGV
// standing 3.5 m below its start, and the track) and the operator (ARM). The
// setpoints move the simulated UAV through the real protocol; a LOST or stale
// track stops it, with the reason in the bridge's status.
#include <catch2/catch.hpp>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <fstream>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "core/component.h"
#include "core/component_registry.h"
#include "core/deployment.h"
#include "core/deployment_check.h"
#include "core/runtime/process.h"
#include "flisp/msg/geometry.h"
#include "flisp/msg/operator.h"
#include "flisp/msg/path.h"
#include "flisp/msg/uav_bridge.h"
#include "flisp/msg/uav_track.h"
#include "flisp/msg/velocity.h"
#include "tests/support/child_process.h"

namespace flisp::mavlink_bridge::test {
namespace {

using namespace std::chrono_literals;

struct Harness {
  std::mutex mutex;
  double forward_mps = 0.0;
  bool arm = false;
  bool track_lost = false;
  bool track_silent = false;
  std::optional<msg::Odometry> truth;
  std::optional<msg::Odometry> start;
  std::optional<msg::BridgeStatus> status;
  std::optional<msg::VehicleState> vehicle;

  void reset() {
    std::lock_guard<std::mutex> lock(mutex);
    forward_mps = 0.0;
    arm = track_lost = track_silent = false;
    truth.reset();
    start.reset();
    status.reset();
    vehicle.reset();
  }
};

Harness& harness() {
  static Harness h;
  return h;
}

// The follower, planner, tracker and operator at once, on a 20 Hz timer.
class Team : public core::Component {
 public:
  explicit Team(core::ComponentContext& context) : Component(context) {
    setpoint_out_ = declare_output<msg::VelocitySetpoint>("setpoint");
    path_out_ = declare_output<msg::Path>("path");
    track_out_ = declare_output<msg::UavTrack>("track");
    pose_out_ = declare_output<msg::Odometry>("uav_pose");
    ugv_out_ = declare_output<msg::Odometry>("ugv_odometry");
    operator_out_ = declare_output<msg::OperatorCommand>("operator");
    const core::QoS latest{core::Reliability::kReliable, core::Durability::kVolatile, 1, core::WhenBusy::kKeepLatest};
    declare_input<msg::Odometry>("ground_truth", [](const core::MessagePtr<msg::Odometry>& m) {
      std::lock_guard<std::mutex> lock(harness().mutex);
      if (!harness().start) harness().start = *m;
      harness().truth = *m;
    }, latest);
    declare_input<msg::BridgeStatus>("status", [](const core::MessagePtr<msg::BridgeStatus>& m) {
      std::lock_guard<std::mutex> lock(harness().mutex);
      harness().status = *m;
    }, latest);
    declare_input<msg::VehicleState>("vehicle_state", [](const core::MessagePtr<msg::VehicleState>& m) {
      std::lock_guard<std::mutex> lock(harness().mutex);
      harness().vehicle = *m;
    }, latest);
    declare_timer("team", 0.05, [this] { tick(); });
  }

 private:
  void tick() {
    const auto now = core::to_msg_time(clock().now());
    std::lock_guard<std::mutex> lock(harness().mutex);
    Harness& h = harness();
    if (h.arm) {
      msg::OperatorCommand c;
      c.header().stamp(now);
      c.target("uav");
      c.action(msg::OPERATOR_ARM);
      c.source("bridge_component_test");
      operator_out_.publish(std::move(c));
      h.arm = false;
    }
    msg::VelocitySetpoint s;
    s.header().stamp(now);
    s.header().frame_id("base_link");
    s.linear().x(h.forward_mps);
    setpoint_out_.publish(std::move(s));
    msg::Path path;
    path.header().stamp(now);
    path.status(msg::PATH_VALID);
    path_out_.publish(std::move(path));
    msg::Odometry ugv;
    ugv.header().stamp(now);
    ugv.pose().orientation().w(1.0);
    ugv_out_.publish(std::move(ugv));
    if (!h.truth || !h.start) return;
    // The UGV stands 3.5 m below the UAV's start, level, facing +x of the world.
    msg::Odometry pose = *h.truth;
    pose.header().stamp(now);
    pose.header().frame_id("base_link");
    pose.pose().position().x(h.truth->pose().position().x() - h.start->pose().position().x());
    pose.pose().position().y(h.truth->pose().position().y() - h.start->pose().position().y());
    pose.pose().position().z(h.truth->pose().position().z() - h.start->pose().position().z() + 3.5);
    if (h.track_silent) return;
    msg::UavTrack track;
    track.header().stamp(now);
    track.position(pose.pose().position());
    track.state(h.track_lost ? msg::TRACK_LOST : msg::TRACK_TRACKING);
    track.time_since_measurement(h.track_lost ? 2.0 : 0.0);
    track_out_.publish(std::move(track));
    pose_out_.publish(std::move(pose));
  }

  core::Output<msg::VelocitySetpoint> setpoint_out_;
  core::Output<msg::Path> path_out_;
  core::Output<msg::UavTrack> track_out_;
  core::Output<msg::Odometry> pose_out_;
  core::Output<msg::Odometry> ugv_out_;
  core::Output<msg::OperatorCommand> operator_out_;
};

}  // namespace
}  // namespace flisp::mavlink_bridge::test

FLISP_REGISTER_COMPONENT("test/bridge_team", flisp::mavlink_bridge::test::Team,
                         "follower, planner, tracker and operator for the bridge's component test")

namespace flisp::mavlink_bridge::test {
namespace {

// A free UDP port on 127.0.0.1: bound to port 0, read back, released.
uint16_t free_udp_port() {
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ::bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr);
  socklen_t size = sizeof addr;
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &size);
  ::close(fd);
  return ntohs(addr.sin_port);
}

std::string world_file() {
  static const std::string path = [] {
    const std::string p = flisp::test::make_temp_dir("mavlink_bridge") + "/straight.yaml";
    std::ofstream(p) << "name: straight\n"
                        "section: {shape: circular, diameter_m: 8}\n"
                        "segments:\n"
                        "  - {type: straight, length_m: 100}\n";
    return p;
  }();
  return path;
}

std::string deployment_yaml(int domain_id) {
  const std::string px4_port = std::to_string(free_udp_port());
  const std::string bridge_port = std::to_string(free_udp_port());
  return "name: mavlink_bridge_test\n"
         "domain_id: " + std::to_string(domain_id) + "\n"
         "transport: {interfaces: [127.0.0.1]}\n"
         "processes:\n"
         "  - name: only\n"
         "    components:\n"
         "      - name: uav\n"
         "        type: sim/uav\n"
         "        params: {world: " + world_file() + ", start: {override: true, station_m: 10, height_m: 3}}\n"
         "        remap: {setpoint: sim/px4/setpoint, ground_truth: sim/uav/ground_truth, collision: sim/collisions}\n"
         "      - name: px4\n"
         "        type: sim/px4\n"
         "        params: {port: " + px4_port + ", companion_port: " + bridge_port + "}\n"
         "        remap: {setpoint: sim/px4/setpoint, ground_truth: sim/uav/ground_truth}\n"
         "      - name: bridge\n"
         "        type: uav/mavlink_bridge\n"
         "        params: {link: {bind_port: " + bridge_port + ", vehicle_port: " + px4_port + "},\n"
         "                 safety: {use_cloud: false}}\n"
         "        remap: {setpoint: uav/setpoint, path: uav/path, track: uav/track, uav_pose: uav/pose,\n"
         "                ugv_odometry: ugv/odometry, operator: uav/operator, vehicle_state: uav/vehicle_state,\n"
         "                status: uav/bridge_status}\n"
         "      - name: team\n"
         "        type: test/bridge_team\n"
         "        remap: {setpoint: uav/setpoint, path: uav/path, track: uav/track, uav_pose: uav/pose,\n"
         "                ugv_odometry: ugv/odometry, operator: uav/operator, vehicle_state: uav/vehicle_state,\n"
         "                status: uav/bridge_status, ground_truth: sim/uav/ground_truth}\n";
}

class Running {
 public:
  explicit Running(int domain_id)
      : deployment_(core::parse_deployment(deployment_yaml(domain_id), "bridge.yaml")), process_(deployment_, "only") {
    process_.start();
  }
  ~Running() { process_.stop(); }

 private:
  core::Deployment deployment_;
  core::runtime::Process process_;
};

template <class F>
auto locked(F&& f) {
  std::lock_guard<std::mutex> lock(harness().mutex);
  return f(harness());
}

double x_of_truth() {
  return locked([](Harness& h) -> double { return h.truth ? h.truth->pose().position().x() : NAN; });
}
double speed_of_truth() {
  return locked([](Harness& h) -> double {
    if (!h.truth) return NAN;
    const auto& v = h.truth->twist().linear();
    return std::sqrt(v.x() * v.x() + v.y() * v.y() + v.z() * v.z());
  });
}

// Up to OFFBOARD and armed by the operator, then flying forward.
void fly_forward() {
  REQUIRE(flisp::test::wait_until([] {
    return locked([](Harness& h) { return h.status && h.status->phase() == msg::OFFBOARD_ACTIVE; });
  }, 10s));
  CHECK_FALSE(locked([](Harness& h) { return h.vehicle->armed(); }));  // nobody asked yet
  locked([](Harness& h) { h.arm = true; return 0; });
  REQUIRE(flisp::test::wait_until([] { return locked([](Harness& h) { return h.vehicle && h.vehicle->armed(); }); }, 5s));
  locked([](Harness& h) { h.forward_mps = 0.5; return 0; });
  const double x0 = x_of_truth();
  std::this_thread::sleep_for(3s);
  CHECK(x_of_truth() - x0 > 1.0);  // 0.5 m/s for 3 s, minus the ramp and the model's lag
  CHECK(speed_of_truth() == Approx(0.5).margin(0.05));
  const auto vehicle = locked([](Harness& h) { return *h.vehicle; });
  CHECK(vehicle.link_alive());
  CHECK(vehicle.offboard());
  CHECK(vehicle.custom_mode() == 0x60000u);
  CHECK(vehicle.position_valid());
  CHECK(vehicle.velocity().x() == Approx(0.5).margin(0.05));  // ENU, from LOCAL_POSITION_NED
  CHECK(vehicle.last_ack_command() == 400u);
  CHECK(vehicle.last_ack_result_name() == "ACCEPTED");
  CHECK_FALSE(locked([](Harness& h) { return h.status->hold(); }));
}

void expect_stop(const std::string& reason) {
  REQUIRE(flisp::test::wait_until([] { return locked([](Harness& h) { return h.status->hold(); }); }, 3s));
  CHECK_THAT(locked([](Harness& h) { return h.status->reason(); }), Catch::Contains(reason));
  CHECK(locked([](Harness& h) { return h.status->hold_cause(); }) == "TRACK");
  std::this_thread::sleep_for(1500ms);  // braking at the model's limits
  CHECK(speed_of_truth() < 0.02);
  const double x = x_of_truth();
  std::this_thread::sleep_for(1s);
  CHECK(std::abs(x_of_truth() - x) < 0.02);
  CHECK(locked([](Harness& h) { return h.vehicle->offboard(); }));  // holds are streamed: still OFFBOARD
}

TEST_CASE("bridge component: setpoints fly sim/uav through sim/px4; a LOST track stops it", "[mavlink_bridge_component]") {
  harness().reset();
  Running running(231);
  fly_forward();
  locked([](Harness& h) { h.track_lost = true; return 0; });
  expect_stop("track LOST");
}

TEST_CASE("bridge component: a track that goes silent stops the UAV", "[mavlink_bridge_component]") {
  harness().reset();
  Running running(232);
  fly_forward();
  locked([](Harness& h) { h.track_silent = true; return 0; });
  expect_stop("track stale");
}

TEST_CASE("bridge component: bad parameters are named", "[mavlink_bridge_component]") {
  const std::string yaml =
      "name: t\ndomain_id: 231\nprocesses:\n  - name: only\n    components:\n"
      "      - {name: b, type: uav/mavlink_bridge, params: {rate_hz: 5, safety: {sphere_centre_m: [0, 0]},\n"
      "         link: {bind_port: 70000}}}\n"
      "      - {name: p, type: sim/px4, params: {telemetry_rate_hz: 0}}\n";
  const core::DeploymentCheckReport report = core::check_deployment(core::parse_deployment(yaml, "bridge.yaml"));
  REQUIRE_FALSE(report.ok());
  const std::string text = report.brief_report();
  CHECK_THAT(text, Catch::Contains("rate_hz"));
  CHECK_THAT(text, Catch::Contains("safety.sphere_centre_m"));
  CHECK_THAT(text, Catch::Contains("link.bind_port"));
  CHECK_THAT(text, Catch::Contains("telemetry_rate_hz"));
}

}  // namespace
}  // namespace flisp::mavlink_bridge::test

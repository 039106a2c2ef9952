// The monitor's page in headless Chromium (tests/monitor_web/check_page.mjs)
// against monitor/web in its own process (monitor_web_gcs_process) fed over
// DDS (domain 208) by a small simulated vehicle running here: poses, paths,
// planner status, gimbal, track, UAV setpoint, progress and a cloud at 10 Hz.
// The script checks three pages stay live, the screenshot's pixels, the
// planner alarm on an injected fault and the login; this test checks the
// commands arrive as OperatorCommand over DDS, then kills the monitor
// (SIGKILL) and checks the vehicle's own consumer still gets every path.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>
#include <vector>

#include "components/monitor_web/password_hash.h"
#include "components/point_cloud_utils/point_cloud_fields.h"
#include "core/component.h"
#include "core/component_registry.h"
#include "core/deployment.h"
#include "core/json_reader.h"
#include "core/runtime/process.h"
#include "flisp/msg/geometry.h"
#include "flisp/msg/gimbal.h"
#include "flisp/msg/operator.h"
#include "flisp/msg/path.h"
#include "flisp/msg/planner_status.h"
#include "flisp/msg/point_cloud.h"
#include "flisp/msg/sim.h"
#include "flisp/msg/uav_track.h"
#include "flisp/msg/velocity.h"
#include "tests/support/child_process.h"

using namespace flisp;
using namespace std::chrono_literals;

namespace {

std::string g_fault_file;  // set before the vehicle starts
std::atomic<uint64_t> g_paths_published{0};
std::atomic<uint64_t> g_paths_received{0};
std::mutex g_commands_mutex;
std::vector<msg::OperatorCommand> g_commands;

msg::Path straight_path(double x0, double length, double y, double z) {
  msg::Path path;
  path.header().frame_id("world");
  for (double s = 0; s <= length; s += 0.5) {
    msg::PoseStamped p;
    p.pose().position().x(x0 + s);
    p.pose().position().y(y);
    p.pose().position().z(z);
    p.pose().orientation().w(1.0);
    path.poses().push_back(p);
  }
  return path;
}

msg::Odometry pose(double x, double y, double z) {
  msg::Odometry o;
  o.header().frame_id("world");
  o.child_frame_id("base_link");
  o.pose().position().x(x);
  o.pose().position().y(y);
  o.pose().position().z(z);
  o.pose().orientation().w(1.0);
  return o;
}

// A UGV driving slowly along +x in a 6 m wide tunnel, the UAV 4 m behind and
// 1.5 m to the left; the planner is STOPPED while the fault file exists.
class PageFeeder : public core::Component {
 public:
  explicit PageFeeder(core::ComponentContext& context) : Component(context) {
    ugv_odom_ = declare_output<msg::Odometry>("ugv_odom");
    uav_odom_ = declare_output<msg::Odometry>("uav_odom");
    ugv_path_ = declare_output<msg::Path>("ugv_path", core::QoS{core::Reliability::kReliable,
                                                                core::Durability::kVolatile, 10});
    uav_path_ = declare_output<msg::Path>("uav_path");
    status_ = declare_output<msg::PlannerStatus>("status");
    gimbal_ = declare_output<msg::GimbalState>("gimbal");
    track_ = declare_output<msg::UavTrack>("track");
    setpoint_ = declare_output<msg::VelocitySetpoint>("setpoint");
    progress_ = declare_output<msg::TunnelProgress>("progress");
    cloud_ = declare_output<msg::PointCloud>("cloud");
    declare_timer("feed", 0.1, [this] { feed(); });
  }

 private:
  void feed() {
    const double x = 2.0 + 0.05 * static_cast<double>(count_++);
    ugv_odom_.publish(pose(x, 0, 0));
    uav_odom_.publish(pose(x - 4, 1.5, 1.5));
    ugv_path_.publish(straight_path(x, 20, 0, 0));
    ++g_paths_published;
    uav_path_.publish(straight_path(x - 4, 15, 1.5, 1.5));
    msg::PlannerStatus status;
    status.planner("flisp");
    status.total_duration(0.004 + 0.001 * static_cast<double>(count_ % 5));
    if (std::filesystem::exists(g_fault_file)) {
      status.state(msg::PLANNER_STOPPED);
      status.reason("tunnel blocked (test fault)");
    }
    status_.publish(status);
    msg::GimbalState gimbal;
    gimbal.pan(0.3);
    gimbal_.publish(gimbal);
    msg::UavTrack track;
    track.position().x(-4);
    track.position().y(1.5);
    track.position().z(1.5);
    track.state(msg::TRACK_TRACKING);
    track_.publish(track);
    setpoint_.publish(msg::VelocitySetpoint{});
    msg::TunnelProgress progress;
    progress.station(x);
    progress.length(100);
    progress_.publish(progress);
    // The tunnel's walls at y = -3 and +3 m, in the lidar's (the UGV's) frame.
    msg::PointCloud cloud = cloud::make_xyzi_cloud(2, 140);
    for (uint32_t c = 0; c < 140; ++c) {
      cloud::set_xyzi(cloud, 0, c, -10.0f + 0.25f * c, -3.0f, 0.5f, 1.0f);
      cloud::set_xyzi(cloud, 1, c, -10.0f + 0.25f * c, 3.0f, 0.5f, 1.0f);
    }
    cloud.header().frame_id("os_lidar");
    cloud_.publish(cloud);
  }
  core::Output<msg::Odometry> ugv_odom_, uav_odom_;
  core::Output<msg::Path> ugv_path_, uav_path_;
  core::Output<msg::PlannerStatus> status_;
  core::Output<msg::GimbalState> gimbal_;
  core::Output<msg::UavTrack> track_;
  core::Output<msg::VelocitySetpoint> setpoint_;
  core::Output<msg::TunnelProgress> progress_;
  core::Output<msg::PointCloud> cloud_;
  uint64_t count_ = 0;
};

// The vehicle's receiver of operator commands (as the UAV bridge is), and its
// own consumer of the UGV path (as the follower is).
class VehicleSide : public core::Component {
 public:
  explicit VehicleSide(core::ComponentContext& context) : Component(context) {
    const core::QoS reliable{core::Reliability::kReliable, core::Durability::kVolatile, 10, core::WhenBusy::kQueue};
    declare_input<msg::OperatorCommand>("operator_command", [](const core::MessagePtr<msg::OperatorCommand>& m) {
      std::lock_guard<std::mutex> lock(g_commands_mutex);
      g_commands.push_back(*m);
    }, reliable);
    declare_input<msg::Path>("ugv_path", [](const core::MessagePtr<msg::Path>&) { ++g_paths_received; }, reliable);
  }
};

FLISP_REGISTER_COMPONENT("test/monitor_page_feeder", PageFeeder, "a small simulated UGV and UAV for the page test")
FLISP_REGISTER_COMPONENT("test/monitor_page_vehicle_side", VehicleSide, "receives operator commands and paths")

std::string deployment(const std::string& port_file, const std::string& password_hash) {
  return "name: monitor_web_page_test\ndomain_id: 208\ntransport: {interfaces: [127.0.0.1]}\n"
         "hosts:\n  - {name: ugv, address: 127.0.0.1}\n  - {name: gcs, address: 127.0.0.1}\n"
         "processes:\n"
         "  - name: vehicle\n    host: ugv\n    components:\n"
         "      - name: feeder\n        type: test/monitor_page_feeder\n"
         "        remap: {ugv_odom: ugv/odom, uav_odom: uav/odom, ugv_path: ugv/path, uav_path: uav/path,\n"
         "                status: ugv/planner_status, gimbal: ugv/gimbal, track: ugv/uav_track,\n"
         "                setpoint: uav/setpoint, progress: sim/ugv/progress, cloud: ugv/points}\n"
         "      - {name: side, type: test/monitor_page_vehicle_side, remap: {ugv_path: ugv/path}}\n"
         "  - name: gcs\n    host: gcs\n    components:\n"
         "      - name: monitor\n        type: monitor/web\n"
         "        params:\n"
         "          http: {port: 0, bind: 127.0.0.1, port_file: '" + port_file + "'}\n"
         "          topics: ['path:ugv/path', 'odometry:ugv/odom']\n"
         "          page: {cloud: ugv/points, ugv_pose: ugv/odom, uav_pose: uav/odom, ugv_path: ugv/path,\n"
         "                 uav_path: uav/path, planner_status: ugv/planner_status, gimbal: ugv/gimbal,\n"
         "                 uav_track: ugv/uav_track, uav_setpoint: uav/setpoint, progress: sim/ugv/progress,\n"
         "                 link_hosts: [ugv]}\n"
         "          auth: {password_hash: '" + password_hash + "', session_s: 600}\n";
}

std::string node_dir() {
  const std::string dir = flisp::test::source_path("tests/node");
  for (const char* package : {"playwright-core", "pngjs"}) {
    if (!std::filesystem::is_directory(dir + "/node_modules/" + package)) {
      FAIL("the browser test's packages are not installed (" << package
                                                               << "): run `npm ci --prefix tests/node` in the source tree");
    }
  }
  if (!std::filesystem::exists("/usr/bin/chromium")) FAIL("Debian's chromium is not installed (/usr/bin/chromium)");
  return dir;
}

}  // namespace

TEST_CASE("the page in headless Chromium: live data drawn, alarms, login, commands over DDS; the vehicle outlives the monitor") {
  const std::string node = node_dir();
  const std::string dir = flisp::test::make_temp_dir("monitor-web-page");
  const std::string file = dir + "/page.yaml";
  const std::string port_file = dir + "/port";
  g_fault_file = dir + "/fault";
  const std::string password = "page test password";
  flisp::test::write_file(file, deployment(port_file, monitor_web::make_password_hash(password, 1000)));
  const core::Deployment d = core::load_deployment(file);
  core::runtime::Process vehicle(d, "vehicle");
  vehicle.start();
  flisp::test::ChildProcess monitor({MONITOR_WEB_GCS_PROCESS, file, "gcs"});
  uint16_t port = 0;
  flisp::test::wait_until([&] {
    std::ifstream in(port_file);
    return static_cast<bool>(in >> port) && port != 0;
  }, 30s);
  INFO(monitor.output());
  REQUIRE(port != 0);

  const std::string screenshot = dir + "/page.png";
  flisp::test::ChildProcess browser(
      {"/usr/bin/node", flisp::test::source_path("tests/monitor_web/check_page.mjs"),
       "http://127.0.0.1:" + std::to_string(port) + "/", node, g_fault_file, screenshot},
      {"MONITOR_PASSWORD=" + password});
  const int status = browser.wait_exit(90s);
  std::printf("check_page.mjs printed:\n%s", browser.output().c_str());  // its figures, in ctest -V
  INFO("check_page.mjs printed:\n" << browser.output());
  REQUIRE(status == 0);
  CHECK_THAT(browser.output(), Catch::Contains("{\"ok\":true}"));
  CHECK(std::filesystem::file_size(screenshot) > 10000);

  // The two accepted commands, and only they, reached the vehicle.
  REQUIRE(flisp::test::wait_until([] {
    std::lock_guard<std::mutex> lock(g_commands_mutex);
    return g_commands.size() >= 2;
  }, 5s));
  {
    std::lock_guard<std::mutex> lock(g_commands_mutex);
    REQUIRE(g_commands.size() == 2);
    CHECK(g_commands[0].action() == msg::OPERATOR_HOLD);
    CHECK(g_commands[0].target() == "uav");
    CHECK(g_commands[0].source() == "monitor:alice");
    CHECK(g_commands[0].reason() == "operator hold from the page");
    CHECK(g_commands[1].action() == msg::OPERATOR_HOLD);
    CHECK(g_commands[1].target() == "");  // the mission's pause: every receiver
  }

  // The monitor dies; the vehicle's own consumer keeps getting every path.
  monitor.send_signal(SIGKILL);
  CHECK(monitor.wait_exit(10s) == 128 + SIGKILL);
  const uint64_t published_at_kill = g_paths_published;
  const uint64_t received_at_kill = g_paths_received;
  REQUIRE(flisp::test::wait_until([&] { return g_paths_published >= published_at_kill + 20; }, 10s));
  const uint64_t published = g_paths_published;
  REQUIRE(flisp::test::wait_until(
      [&] { return g_paths_received >= received_at_kill + (published - published_at_kill); }, 5s));
  vehicle.stop();
}

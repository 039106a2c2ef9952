// sim/ugv hosted by the framework in one process, with a commander that sends
// velocity setpoints and a recorder of every output. DDS domains 45-49.
#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <mutex>
#include <sstream>
#include <string>
#include <vector>

#include "core/component.h"
#include "core/component_registry.h"
#include "core/deployment.h"
#include "core/errors.h"
#include "core/runtime/process.h"
#include "flisp/msg/geometry.h"
#include "flisp/msg/imu.h"
#include "flisp/msg/path.h"
#include "flisp/msg/sim.h"
#include "flisp/msg/velocity.h"
#include "tests/support/child_process.h"

namespace flisp::sim::test {
namespace {

using namespace std::chrono_literals;

// What the recorder received, shared with the test thread.
struct Recorded {
  std::mutex mutex;
  std::vector<msg::Odometry> ground_truth;
  std::vector<msg::Odometry> odometry;
  std::vector<msg::Imu> imu;
  std::vector<msg::TunnelProgress> progress;
  std::vector<msg::Path> centreline;
  std::vector<msg::Collision> collisions;
  void clear() {
    std::lock_guard<std::mutex> lock(mutex);
    ground_truth.clear();
    odometry.clear();
    imu.clear();
    progress.clear();
    centreline.clear();
    collisions.clear();
  }
  std::size_t imu_count() {
    std::lock_guard<std::mutex> lock(mutex);
    return imu.size();
  }
};

Recorded& recorded() {
  static Recorded instance;
  return instance;
}

constexpr core::QoS kKeepAll{core::Reliability::kReliable, core::Durability::kVolatile, 5000,
                             core::WhenBusy::kQueue};

class Recorder : public core::Component {
 public:
  explicit Recorder(core::ComponentContext& context) : Component(context) {
    keep<msg::Odometry>("ground_truth", &Recorded::ground_truth);
    keep<msg::Odometry>("odometry", &Recorded::odometry);
    keep<msg::Imu>("imu", &Recorded::imu);
    keep<msg::TunnelProgress>("progress", &Recorded::progress);
    keep<msg::Path>("centreline", &Recorded::centreline);
    keep<msg::Collision>("collision", &Recorded::collisions);
  }

 private:
  template <class T>
  void keep(const std::string& port, std::vector<T> Recorded::*list) {
    declare_input<T>(
        port,
        [list](const core::MessagePtr<T>& m) {
          std::lock_guard<std::mutex> lock(recorded().mutex);
          (recorded().*list).push_back(*m);
        },
        kKeepAll);
  }
};

// Drives forward at `speed_mps` (stamped with its clock) every 50 ms.
struct CommanderParams {
  double speed_mps = 1.0;
  void declare(core::ParameterDeclaration& d) { d.field("speed_mps", speed_mps, "forward [m/s]"); }
};

class Commander : public core::Component {
 public:
  explicit Commander(core::ComponentContext& context)
      : Component(context), params_(declare_parameters<CommanderParams>()) {
    out_ = declare_output<msg::VelocitySetpoint>("cmd_vel");
    declare_timer("send", 0.05, [this] {
      msg::VelocitySetpoint setpoint;
      setpoint.header().stamp(core::to_msg_time(clock().now()));
      setpoint.header().frame_id("base_link");
      setpoint.linear().x(params_.speed_mps);
      out_.publish(setpoint);
    });
  }

 private:
  CommanderParams params_;
  core::Output<msg::VelocitySetpoint> out_;
};

// A straight 200 m circular tunnel with a closed gate at station 8.
std::string world_file() {
  static const std::string path = [] {
    const std::string p = flisp::test::make_temp_dir("flisp-sim-ugv") + "/world.yaml";
    std::ofstream(p) << "name: ugv_test\n"
                        "section: {shape: circular, diameter_m: 13}\n"
                        "segments:\n"
                        "  - {type: straight, length_m: 200}\n"
                        "gates:\n"
                        "  - {name: g1, station_m: 8, opening_width_m: 0}\n";
    return p;
  }();
  return path;
}

// One process: the lock-step clock (when `clock` has its params), the
// commander, sim/ugv with `ugv_params` added to its world, and the recorder.
std::string deployment_yaml(int domain_id, const std::string& clock, const std::string& ugv_params,
                            double speed_mps = 1.0) {
  std::ostringstream yaml;
  yaml << "name: sim_ugv_test\n"
       << "domain_id: " << domain_id << "\n"
       << "transport: {interfaces: [127.0.0.1]}\n";
  if (!clock.empty()) yaml << "clock: {mode: lockstep}\n";
  yaml << "processes:\n"
       << "  - name: only\n"
       << "    components:\n";
  if (!clock.empty()) {
    yaml << "      - name: clock\n"
         << "        type: core/sim_clock\n"
         << "        params: " << clock << "\n"
         << "        remap: {clock: flisp/clock, clock_ack: flisp/clock_ack}\n";
  }
  yaml << "      - name: commander\n"
       << "        type: test/ugv_commander\n"
       << "        params: {speed_mps: " << speed_mps << "}\n"
       << "        remap: {cmd_vel: ugv/cmd_vel}\n"
       << "      - name: ugv\n"
       << "        type: sim/ugv\n"
       << "        params: {world: " << world_file() << (ugv_params.empty() ? "" : ", ")
       << ugv_params << "}\n"
       << "        remap: {cmd_vel: ugv/cmd_vel}\n"
       << "      - {name: recorder, type: test/ugv_recorder}\n";
  return yaml.str();
}

// Runs the deployment until `done` (or the timeout), then stops it.
void run(const std::string& yaml, const std::function<bool()>& done,
         std::chrono::milliseconds timeout = 30s) {
  recorded().clear();
  const core::Deployment deployment = core::parse_deployment(yaml, "sim_ugv.yaml");
  core::runtime::Process process(deployment, "only");
  process.start();
  flisp::test::wait_until(done, timeout);
  process.stop();
}

const char* kLockstepClock =
    "{step_s: 0.01, real_time_factor: 0, duration_s: 3.0, lockstep_processes: [only]}";

}  // namespace

FLISP_REGISTER_COMPONENT("test/ugv_recorder", flisp::sim::test::Recorder, "keeps sim/ugv's outputs")
FLISP_REGISTER_COMPONENT("test/ugv_commander", flisp::sim::test::Commander,
                         "sends forward velocity setpoints")

namespace {

TEST_CASE("in real time: setpoints move the ground truth, the IMU runs at 100 Hz", "[sim_ugv]") {
  const auto started = std::chrono::steady_clock::now();
  run(deployment_yaml(45, "", ""), [] { return recorded().imu_count() >= 250; });
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  std::lock_guard<std::mutex> lock(recorded().mutex);
  const Recorded& r = recorded();
  REQUIRE(r.imu.size() >= 250);
  CHECK(wall_s > 2.0);  // 250 samples at 100 Hz take 2.5 s, not less

  // IMU: 10 ms apart on the stamps, in os_imu, gravity up (the tunnel is level).
  for (std::size_t i = 1; i < r.imu.size(); ++i) {
    CHECK(core::from_msg_time(r.imu[i].header().stamp()) -
              core::from_msg_time(r.imu[i - 1].header().stamp()) ==
          10000000);
  }
  CHECK(r.imu.back().header().frame_id() == "os_imu");
  CHECK(r.imu.back().linear_acceleration().z() == Approx(9.81).margin(0.5));
  CHECK(r.imu.back().orientation_covariance()[0] == -1.0);

  // Ground truth: in the world frame, twist in base_link, moving forward along x.
  REQUIRE(r.ground_truth.size() >= 200);
  const msg::Odometry& first = r.ground_truth.front();
  const msg::Odometry& last = r.ground_truth.back();
  CHECK(last.header().frame_id() == "world");
  CHECK(last.child_frame_id() == "base_link");
  CHECK(last.pose().position().x() > first.pose().position().x() + 0.5);
  CHECK(last.twist().linear().x() > 0.5);
  CHECK(std::abs(last.pose().position().y()) < 1e-6);
  // The twist agrees with the motion between consecutive poses.
  const msg::Odometry& before = r.ground_truth[r.ground_truth.size() - 2];
  const double dt = core::ns_to_seconds(core::from_msg_time(last.header().stamp()) -
                                        core::from_msg_time(before.header().stamp()));
  CHECK((last.pose().position().x() - before.pose().position().x()) / dt ==
        Approx(last.twist().linear().x()).epsilon(1e-6));

  // Odometry at 50 Hz in odom, from zero.
  REQUIRE(r.odometry.size() >= 100);
  CHECK(r.odometry.front().header().frame_id() == "odom");
  CHECK(r.odometry.front().pose().position().x() == 0.0);
  CHECK(r.odometry.back().pose().position().x() > 0.5);

  // Progress and the centreline ahead.
  REQUIRE(r.progress.size() >= 20);
  CHECK(r.progress.back().station() > r.progress.front().station());
  CHECK(r.progress.back().length() == Approx(200.0));
  REQUIRE(r.centreline.size() >= 4);
  const msg::Path& centreline = r.centreline.back();
  CHECK(centreline.header().frame_id() == "world");
  CHECK(centreline.status() == msg::PATH_VALID);
  CHECK(centreline.poses().size() == 61);  // 60 m every metre, both ends
  CHECK(centreline.poses().back().pose().position().x() -
            centreline.poses().front().pose().position().x() ==
        Approx(60.0).margin(1e-6));
  CHECK(r.collisions.empty());
}

std::vector<msg::Imu> lockstep_imu(int domain_id, const std::string& ugv_params) {
  run(deployment_yaml(domain_id, kLockstepClock, ugv_params),
      [] { return recorded().imu_count() >= 290; });
  std::lock_guard<std::mutex> lock(recorded().mutex);
  return recorded().imu;
}

TEST_CASE("in lock-step: the same seed repeats the run sample for sample", "[sim_ugv]") {
  const auto a = lockstep_imu(46, "seed: 3");
  const auto b = lockstep_imu(46, "seed: 3");
  const auto c = lockstep_imu(46, "seed: 4");
  REQUIRE(a.size() >= 290);
  REQUIRE(b.size() >= 290);
  REQUIRE(c.size() >= 290);
  const std::size_t n = 290;
  bool differs = false;
  for (std::size_t i = 0; i < n; ++i) {
    INFO("sample " << i);
    CHECK(core::from_msg_time(a[i].header().stamp()) == core::from_msg_time(b[i].header().stamp()));
    CHECK(a[i].linear_acceleration().x() == b[i].linear_acceleration().x());
    CHECK(a[i].linear_acceleration().z() == b[i].linear_acceleration().z());
    CHECK(a[i].angular_velocity().z() == b[i].angular_velocity().z());
    differs = differs || a[i].linear_acceleration().z() != c[i].linear_acceleration().z();
  }
  CHECK(differs);
  // On the simulated grid: 10 ms steps.
  CHECK(core::from_msg_time(a[100].header().stamp()) -
            core::from_msg_time(a[99].header().stamp()) ==
        10000000);
}

TEST_CASE("in lock-step: the vehicle stops at a closed gate with one collision", "[sim_ugv]") {
  run(
      deployment_yaml(47,
                      "{step_s: 0.01, real_time_factor: 0, duration_s: 12.0, "
                      "lockstep_processes: [only]}",
                      "limits: {max_accel_mps2: 1.0}", 1.5),
      [] { return recorded().imu_count() >= 1190; }, 60s);
  std::lock_guard<std::mutex> lock(recorded().mutex);
  const Recorded& r = recorded();
  REQUIRE(r.collisions.size() == 1);
  CHECK(r.collisions[0].body() == "ugv");
  CHECK(r.collisions[0].obstacle() == "gate g1");
  CHECK(r.collisions[0].header().frame_id() == "world");
  REQUIRE_FALSE(r.ground_truth.empty());
  // The body's front (0.6 m ahead of base_link) is at the gate's face, not through it.
  const double front = r.ground_truth.back().pose().position().x() + 0.6;
  CHECK(front <= 8.0 + 1e-6);
  CHECK(front > 7.9);
}

std::string load_error(const std::string& ugv_params) {
  try {
    const core::Deployment deployment =
        core::parse_deployment(deployment_yaml(48, "", ugv_params), "sim_ugv.yaml");
    core::runtime::Process process(deployment, "only");
  } catch (const core::ConfigError& error) {
    return error.what();
  }
  return "";
}

TEST_CASE("bad parameters fail at load, naming the parameter", "[sim_ugv]") {
  CHECK_THAT(load_error("imu: {rate_hz: 50}"), Catch::Contains("imu.rate_hz"));
  CHECK_THAT(load_error("imu: {vibration: {frequency_hz: 60}}"),
             Catch::Contains("imu.vibration.frequency_hz"));
  CHECK_THAT(load_error("body: {ground_clearance_m: 1.5}"),
             Catch::Contains("body.ground_clearance_m"));
  CHECK_THAT(load_error("start: {override: true, station_m: 500}"),
             Catch::Contains("start.station_m"));
  CHECK_THAT(load_error("steering: {time_constnat_s: 1}"), Catch::Contains("time_constnat_s"));
  CHECK(load_error("imu: {rate_hz: 400, mount: {x_m: 0.2, z_m: 1.2}}").empty());
  CHECK(
      load_error("start: {override: true, station_m: 20, heading_rad: 3.141592653589793}").empty());
  // The world file must exist.
  try {
    const core::Deployment deployment = core::parse_deployment(
        "name: t\ndomain_id: 48\ntransport: {interfaces: [127.0.0.1]}\nprocesses:\n"
        "  - name: only\n    components:\n"
        "      - {name: ugv, type: sim/ugv, params: {world: /nonexistent/w.yaml}}\n",
        "sim_ugv.yaml");
    core::runtime::Process process(deployment, "only");
    FAIL("no error");
  } catch (const core::ConfigError& error) {
    CHECK_THAT(error.what(), Catch::Contains("world") && Catch::Contains("/nonexistent/w.yaml"));
  }
}

}  // namespace
}  // namespace flisp::sim::test

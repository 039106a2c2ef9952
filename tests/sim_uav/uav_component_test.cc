// sim/uav hosted by the framework in one process: a pilot component sends
// setpoints, a watcher keeps the ground truth and collisions. Real time; DDS
// domains 50-51. Parameter problems through `flisp check`'s path (no DDS).
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "core/component.h"
#include "core/component_registry.h"
#include "core/deployment.h"
#include "core/deployment_check.h"
#include "core/runtime/process.h"
#include "flisp/msg/geometry.h"
#include "flisp/msg/sim.h"
#include "flisp/msg/velocity.h"
#include "tests/support/child_process.h"

namespace flisp::sim::test {
namespace {

using namespace std::chrono_literals;

struct Harness {
  std::mutex mutex;
  // What the pilot sends at time t since its first tick (nothing: silence).
  std::function<std::optional<msg::VelocitySetpoint>(double)> plan;
  std::vector<msg::Odometry> truth;
  std::vector<double> truth_wall_s;  // steady-clock seconds of each arrival
  std::vector<msg::Collision> collisions;

  void reset(std::function<std::optional<msg::VelocitySetpoint>(double)> p) {
    std::lock_guard<std::mutex> lock(mutex);
    plan = std::move(p);
    truth.clear();
    truth_wall_s.clear();
    collisions.clear();
  }
  std::optional<msg::Odometry> last_truth() {
    std::lock_guard<std::mutex> lock(mutex);
    if (truth.empty()) return std::nullopt;
    return truth.back();
  }
};

Harness& harness() {
  static Harness h;
  return h;
}

double wall_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

class Pilot : public core::Component {
 public:
  explicit Pilot(core::ComponentContext& context) : Component(context) {
    out_ = declare_output<msg::VelocitySetpoint>("setpoint");
    declare_timer("send", 0.02, [this] {
      const double now = clock().now_seconds();
      if (!start_) start_ = now;
      std::optional<msg::VelocitySetpoint> s;
      {
        std::lock_guard<std::mutex> lock(harness().mutex);
        if (harness().plan) s = harness().plan(now - *start_);
      }
      if (!s) return;
      s->header().stamp(core::to_msg_time(clock().now()));  // the hover timeout runs from it
      out_.publish(std::move(*s));
    });
  }

 private:
  core::Output<msg::VelocitySetpoint> out_;
  std::optional<double> start_;
};

class Watcher : public core::Component {
 public:
  explicit Watcher(core::ComponentContext& context) : Component(context) {
    const core::QoS queue{core::Reliability::kReliable, core::Durability::kVolatile, 1000,
                          core::WhenBusy::kQueue};
    declare_input<msg::Odometry>(
        "ground_truth",
        [](const core::MessagePtr<msg::Odometry>& m) {
          std::lock_guard<std::mutex> lock(harness().mutex);
          harness().truth.push_back(*m);
          harness().truth_wall_s.push_back(wall_seconds());
        },
        queue);
    declare_input<msg::Collision>(
        "collision",
        [](const core::MessagePtr<msg::Collision>& m) {
          std::lock_guard<std::mutex> lock(harness().mutex);
          harness().collisions.push_back(*m);
        },
        core::QoS{core::Reliability::kReliable, core::Durability::kTransientLocal, 20,
                  core::WhenBusy::kQueue});
  }
};

// An 8 m circular tunnel, 100 m long.
std::string world_file() {
  static const std::string path = [] {
    const std::string p = flisp::test::make_temp_dir("sim_uav") + "/straight.yaml";
    std::ofstream(p) << "name: straight\n"
                        "section: {shape: circular, diameter_m: 8}\n"
                        "segments:\n"
                        "  - {type: straight, length_m: 100}\n";
    return p;
  }();
  return path;
}

std::string deployment_yaml(int domain_id, const std::string& uav_params) {
  return "name: sim_uav_test\n"
         "domain_id: " + std::to_string(domain_id) + "\n"
         "transport: {interfaces: [127.0.0.1]}\n"
         "processes:\n"
         "  - name: only\n"
         "    components:\n"
         "      - {name: pilot, type: test/uav_pilot, remap: {setpoint: uav/setpoint}}\n"
         "      - name: uav\n"
         "        type: sim/uav\n"
         "        params: {world: " + world_file() + ", " + uav_params + "}\n"
         "        remap: {setpoint: uav/setpoint, ground_truth: sim/uav/ground_truth,\n"
         "                collision: sim/collisions}\n"
         "      - {name: watcher, type: test/uav_watcher,\n"
         "         remap: {ground_truth: sim/uav/ground_truth, collision: sim/collisions}}\n";
}

class Running {
 public:
  Running(int domain_id, const std::string& uav_params)
      : deployment_(core::parse_deployment(deployment_yaml(domain_id, uav_params), "uav.yaml")),
        process_(deployment_, "only") {
    process_.start();
  }
  ~Running() { process_.stop(); }

 private:
  core::Deployment deployment_;
  core::runtime::Process process_;
};

msg::VelocitySetpoint setpoint(const std::string& frame, double vx, double vy, double vz) {
  msg::VelocitySetpoint s;
  s.header().frame_id(frame);
  s.linear().x(vx);
  s.linear().y(vy);
  s.linear().z(vz);
  return s;
}

double yaw_of(const msg::Quaternion& q) {
  return std::atan2(2.0 * (q.w() * q.z() + q.x() * q.y()),
                    1.0 - 2.0 * (q.y() * q.y() + q.z() * q.z()));
}

const char* kStart =
    "start: {override: true, station_m: 10, lateral_m: 0, heading_rad: 0.5, height_m: 3}";

TEST_CASE("sim/uav flies world and body setpoints, publishes truth at rate, hovers when silent",
          "[sim_uav_component]") {
  // 0-1.5 s: world +x at 1 m/s; 1.5-3 s: body forward at 1 m/s (yaw 0.5); then silence.
  harness().reset([](double t) -> std::optional<msg::VelocitySetpoint> {
    if (t < 1.5) return setpoint("world", 1.0, 0.0, 0.0);
    if (t < 3.0) return setpoint("base_link", 1.0, 0.0, 0.0);
    return std::nullopt;
  });
  Running running(50, kStart);
  REQUIRE(flisp::test::wait_until([] { return harness().last_truth().has_value(); }, 5s));
  const double begin = wall_seconds();
  std::this_thread::sleep_for(1400ms);
  const msg::Odometry world_phase = *harness().last_truth();
  std::this_thread::sleep_for(1500ms);
  const msg::Odometry body_phase = *harness().last_truth();
  std::this_thread::sleep_for(3000ms);
  const msg::Odometry hover = *harness().last_truth();
  std::this_thread::sleep_for(500ms);
  const msg::Odometry hover_later = *harness().last_truth();

  CHECK(world_phase.header().frame_id() == "world");
  CHECK(world_phase.child_frame_id() == "base_link");
  CHECK(yaw_of(world_phase.pose().orientation()) == Approx(0.5).margin(1e-3));
  // The twist is in the body frame: world +x at 1 m/s seen from a body yawed by 0.5.
  CHECK(world_phase.twist().linear().x() == Approx(std::cos(0.5)).margin(0.05));
  CHECK(world_phase.twist().linear().y() == Approx(-std::sin(0.5)).margin(0.05));
  // Body forward: the body twist is along x only.
  CHECK(body_phase.twist().linear().x() == Approx(1.0).margin(0.05));
  CHECK(body_phase.twist().linear().y() == Approx(0.0).margin(0.05));
  CHECK(body_phase.pose().position().y() > 0.3);  // turned to +y by the yaw
  CHECK(body_phase.pose().position().z() == Approx(3.0).margin(0.01));
  // Silent for > 1 s: stopped and holding.
  CHECK(std::abs(hover.twist().linear().x()) < 0.01);
  CHECK(hover_later.pose().position().x() == Approx(hover.pose().position().x()).margin(0.005));
  CHECK(hover.pose().position().x() > 12.0);

  std::lock_guard<std::mutex> lock(harness().mutex);
  std::size_t in_window = 0;
  for (double s : harness().truth_wall_s) in_window += (s >= begin && s < begin + 6.0);
  CHECK(in_window >= 50 * 6);  // >= 50 Hz
  CHECK(harness().collisions.empty());
  for (std::size_t i = 1; i < harness().truth.size(); ++i) {
    CHECK(harness().truth[i].header().seq() == harness().truth[i - 1].header().seq() + 1);
  }
}

TEST_CASE("sim/uav reports one collision with the lining and stays there; bad frames are ignored",
          "[sim_uav_component]") {
  harness().reset([](double t) -> std::optional<msg::VelocitySetpoint> {
    if (t < 0.5) return setpoint("odom", 0.0, 0.0, 5.0);  // not a frame of the UAV: ignored
    return setpoint("world", 0.0, 3.0, 0.0);
  });
  Running running(51, kStart);
  REQUIRE(flisp::test::wait_until(
      [] {
        std::lock_guard<std::mutex> lock(harness().mutex);
        return !harness().collisions.empty();
      },
      10s));
  std::this_thread::sleep_for(500ms);
  const msg::Odometry a = *harness().last_truth();
  std::this_thread::sleep_for(300ms);
  const msg::Odometry b = *harness().last_truth();
  std::lock_guard<std::mutex> lock(harness().mutex);
  REQUIRE(harness().collisions.size() == 1);
  const msg::Collision& c = harness().collisions.front();
  CHECK(c.body() == "uav");
  CHECK(c.obstacle() == "wall");
  CHECK(c.header().frame_id() == "world");
  CHECK(c.point().y() == Approx(std::sqrt(15.0)).margin(0.1));
  CHECK(a.pose().position().z() == Approx(3.0).margin(0.01));  // the climb was ignored
  CHECK(a.pose().position().y() == Approx(b.pose().position().y()));
  CHECK(b.twist().linear().y() == 0.0);
}

TEST_CASE("sim/uav rejects bad parameters naming them", "[sim_uav_component]") {
  const core::DeploymentCheckReport report = core::check_deployment(core::parse_deployment(
      deployment_yaml(50, "tau_s: -1, limits: {up_speed_mps: 99}, frames: {body: world}"),
      "uav.yaml"));
  REQUIRE_FALSE(report.ok());
  const std::string text = report.brief_report();
  CHECK_THAT(text, Catch::Contains("tau_s"));
  CHECK_THAT(text, Catch::Contains("limits.up_speed_mps"));
  CHECK_THAT(text, Catch::Contains("frames.body"));
}

TEST_CASE("sim/uav names a missing world file", "[sim_uav_component]") {
  const std::string yaml = "name: t\ndomain_id: 50\nprocesses:\n  - name: only\n    components:\n"
                           "      - {name: uav, type: sim/uav, params: {world: /nonexistent.yaml}}\n";
  const core::DeploymentCheckReport report =
      core::check_deployment(core::parse_deployment(yaml, "uav.yaml"));
  REQUIRE_FALSE(report.ok());
  CHECK_THAT(report.brief_report(), Catch::Contains("/nonexistent.yaml"));
}

}  // namespace
}  // namespace flisp::sim::test

FLISP_REGISTER_COMPONENT("test/uav_pilot", flisp::sim::test::Pilot,
                         "publishes the setpoints a sim/uav test plans")
FLISP_REGISTER_COMPONENT("test/uav_watcher", flisp::sim::test::Watcher,
                         "keeps sim/uav's ground truth and collisions")

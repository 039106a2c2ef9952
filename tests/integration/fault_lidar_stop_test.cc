// The LiDAR stops mid-run: the simulated UGV drives the straight tunnel on
// the FLISP planner's paths (sim/ugv, sim/os1_lidar, ugv/flisp_planner,
// ugv/trajectory_follower in one lock-step process), and a gate between the
// LiDAR and the planner drops every cloud from 8 s to 14 s of simulated time.
// The planner reports stale input (status and reason), the follower brakes
// within its braking limit (commanded speed ramps, no step to zero) and the
// vehicle comes to rest; when the clouds come back, planning and driving
// resume. Prints the time to a safe stop (last cloud -> speed < 0.05 m/s) and
// the peak deceleration commanded and driven. DDS domain 220.
#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "core/component.h"
#include "core/component_registry.h"
#include "core/deployment.h"
#include "core/runtime/process.h"
#include "flisp/msg/geometry.h"
#include "flisp/msg/planner_status.h"
#include "flisp/msg/point_cloud.h"
#include "flisp/msg/velocity.h"
#include "tests/support/child_process.h"

namespace flisp::test {
namespace {

using namespace std::chrono_literals;

constexpr double kCutAtS = 8.0;
constexpr double kResumeAtS = 14.0;
constexpr double kEndS = 20.0;
constexpr double kMaxBrakeMps2 = 1.0;  // the follower's limits.max_brake_mps2 below

double seconds_of(const msg::Header& h) { return core::ns_to_seconds(core::from_msg_time(h.stamp())); }

struct Recorded {
  std::mutex mutex;
  std::vector<double> forwarded;  // stamps of the clouds the gate let through [s]
  std::vector<msg::VelocitySetpoint> cmd_vel;
  std::vector<msg::Odometry> truth;
  std::vector<msg::PlannerStatus> status;
};
Recorded& recorded() {
  static Recorded r;
  return r;
}

// The LiDAR's cable: clouds pass except from cut_at_s to resume_at_s of the clock.
struct GateParams {
  double cut_at_s = kCutAtS;
  double resume_at_s = kResumeAtS;
  void declare(core::ParameterDeclaration& d) {
    d.field("cut_at_s", cut_at_s, "drop clouds from this clock time [s]").range(0.0, 1e6);
    d.field("resume_at_s", resume_at_s, "pass them again from this clock time [s]").range(0.0, 1e6);
  }
  std::string validate() const { return ""; }
};

class CloudGate : public core::Component {
 public:
  explicit CloudGate(core::ComponentContext& context)
      : Component(context), params_(declare_parameters<GateParams>()) {
    out_ = declare_output<msg::PointCloud>("out");
    declare_input<msg::PointCloud>("in", [this](const core::MessagePtr<msg::PointCloud>& m) {
      const double t = clock().now_seconds();
      if (t >= params_.cut_at_s && t < params_.resume_at_s) return;
      {
        std::lock_guard<std::mutex> lock(recorded().mutex);
        recorded().forwarded.push_back(seconds_of(m->header()));
      }
      out_.publish(msg::PointCloud(*m));
    });
  }

 private:
  GateParams params_;
  core::Output<msg::PointCloud> out_;
};

class Probe : public core::Component {
 public:
  explicit Probe(core::ComponentContext& context) : Component(context) {
    keep<msg::VelocitySetpoint>("cmd_vel", &Recorded::cmd_vel);
    keep<msg::Odometry>("truth", &Recorded::truth);
    keep<msg::PlannerStatus>("status", &Recorded::status);
  }

 private:
  template <class T>
  void keep(const std::string& port, std::vector<T> Recorded::*member) {
    declare_input<T>(
        port,
        [member](const core::MessagePtr<T>& m) {
          std::lock_guard<std::mutex> lock(recorded().mutex);
          (recorded().*member).push_back(*m);
        },
        core::QoS{core::Reliability::kReliable, core::Durability::kVolatile, 1000,
                  core::WhenBusy::kQueue});
  }
};

std::string deployment() {
  const std::string world = source_path("config/worlds/straight.yaml");
  std::ostringstream y;
  y << "name: fault_lidar_stop\ndomain_id: 220\n"
    << "transport: {interfaces: [127.0.0.1]}\nclock: {mode: lockstep}\n"
    << "processes:\n  - name: only\n    components:\n"
    << "      - name: clock\n        type: core/sim_clock\n"
    << "        params: {step_s: 0.01, real_time_factor: 0, duration_s: " << kEndS + 0.5
    << ", lockstep_processes: [only]}\n"
    << "        remap: {clock: flisp/clock, clock_ack: flisp/clock_ack}\n"
    << "      - name: ugv\n        type: sim/ugv\n        params: {world: " << world << "}\n"
    << "        remap: {cmd_vel: ugv/cmd_vel, odometry: ugv/odometry, imu: os/imu,\n"
    << "                ground_truth: sim/ugv/ground_truth}\n"
    << "      - name: lidar\n        type: sim/os1_lidar\n"
    << "        params: {world: " << world << ", columns: 512, rate_hz: 10, threads: 2}\n"
    << "        remap: {pose: sim/ugv/ground_truth, cloud: os/points}\n"
    << "      - {name: gate, type: test/cloud_gate, remap: {in: os/points, out: gated/points}}\n"
    << "      - name: planner\n        type: ugv/flisp_planner\n"
    << "        remap: {cloud: gated/points, imu: os/imu, path: ugv/path, centreline: ugv/centreline,\n"
    << "                status: ugv/status}\n"
    << "      - name: follower\n        type: ugv/trajectory_follower\n"
    << "        params: {limits: {max_speed_mps: 1.0, max_brake_mps2: " << kMaxBrakeMps2
    << "}, cruise: {enabled: true, speed_mps: 1.0}}\n"
    << "        remap: {path: ugv/path, odometry: ugv/odometry, cmd_vel: ugv/cmd_vel,\n"
    << "                trajectory: ugv/trajectory}\n"
    << "      - name: probe\n        type: test/fault_probe\n"
    << "        remap: {cmd_vel: ugv/cmd_vel, truth: sim/ugv/ground_truth, status: ugv/status}\n";
  return y.str();
}

double speed_of(const msg::Odometry& o) { return std::abs(o.twist().linear().x()); }

TEST_CASE("the LiDAR stops: stale input reported, the UGV brakes within its limit, resumes after",
          "[fault]") {
  const core::Deployment d = core::parse_deployment(deployment(), "fault_lidar_stop.yaml");
  {
    core::runtime::Process process(d, "only");
    process.start();
    const bool ran = wait_until(
        [] {
          std::lock_guard<std::mutex> lock(recorded().mutex);
          return !recorded().truth.empty() && seconds_of(recorded().truth.back().header()) >= kEndS;
        },
        600s);
    process.stop();
    REQUIRE(ran);
  }
  std::lock_guard<std::mutex> lock(recorded().mutex);
  const Recorded& r = recorded();

  // Driving before the cut.
  const auto at = [&r](double t) {
    return *std::find_if(r.truth.begin(), r.truth.end(),
                         [t](const msg::Odometry& o) { return seconds_of(o.header()) >= t; });
  };
  REQUIRE(speed_of(at(kCutAtS)) > 0.9);
  const auto last_cloud = std::find_if(r.forwarded.rbegin(), r.forwarded.rend(),
                                       [](double s) { return s < kCutAtS; });
  REQUIRE(last_cloud != r.forwarded.rend());
  const double last_cloud_s = *last_cloud;

  // The planner says stale input, and why.
  const auto stale = std::find_if(r.status.begin(), r.status.end(), [&](const msg::PlannerStatus& s) {
    return seconds_of(s.header()) > last_cloud_s && s.state() == msg::PLANNER_STALE_INPUT;
  });
  REQUIRE(stale != r.status.end());
  INFO("stale reason: " << stale->reason());
  CHECK_THAT(stale->reason(), Catch::Contains("no cloud paired with an IMU sample") &&
                                  Catch::Contains("no clouds arrived"));
  const double stale_after_s = seconds_of(stale->header()) - last_cloud_s;
  // stale_input_timeout_s + the check period + a sweep (a cloud is stamped at
  // its start and planned at its end) + the IMU sample it waits for.
  CHECK(stale_after_s <= 0.5 + 0.1 + 0.1 + 0.05);

  // The follower brakes: speed commands ramp down (braking, not held yet),
  // never faster than the limit, then it holds.
  double peak_commanded_decel = 0.0;
  std::optional<double> first_hold_s;
  std::size_t braking_commands = 0;
  for (std::size_t i = 1; i < r.cmd_vel.size(); ++i) {
    const double t = seconds_of(r.cmd_vel[i].header());
    if (t <= last_cloud_s || t >= kResumeAtS) continue;
    const double dv = r.cmd_vel[i - 1].linear().x() - r.cmd_vel[i].linear().x();
    const double dt = t - seconds_of(r.cmd_vel[i - 1].header());
    if (dt > 0) peak_commanded_decel = std::max(peak_commanded_decel, dv / dt);
    if (r.cmd_vel[i].reason().find("braking: ") == 0) ++braking_commands;
    if (r.cmd_vel[i].hold() && !first_hold_s) first_hold_s = t;
  }
  CHECK(braking_commands >= 10);  // about 1 s of ramp from 1 m/s at 20 Hz
  REQUIRE(first_hold_s);
  CHECK(peak_commanded_decel <= kMaxBrakeMps2 + 1e-6);

  // The vehicle comes to rest, no harder than the limit (over 0.1 s windows).
  double peak_decel = 0.0;
  std::optional<double> rest_s;
  for (std::size_t i = 10; i < r.truth.size(); ++i) {
    const double t = seconds_of(r.truth[i].header());
    if (t <= last_cloud_s || t >= kResumeAtS) continue;
    const double dt = t - seconds_of(r.truth[i - 10].header());
    peak_decel = std::max(peak_decel, (speed_of(r.truth[i - 10]) - speed_of(r.truth[i])) / dt);
    if (!rest_s && speed_of(r.truth[i]) < 0.05) rest_s = t;
  }
  REQUIRE(rest_s);
  CHECK(peak_decel <= kMaxBrakeMps2 + 0.05);
  CHECK(speed_of(at(kResumeAtS - 0.1)) < 0.01);  // stayed at rest
  const double time_to_stop_s = *rest_s - last_cloud_s;
  std::printf("LiDAR stop: stale input reported %.2f s after the last cloud; time to safe stop "
              "%.2f s (last cloud at %.2f s -> speed < 0.05 m/s); peak deceleration commanded "
              "%.2f m/s^2, driven %.2f m/s^2 (limit %.2f)\n",
              stale_after_s, time_to_stop_s, last_cloud_s, peak_commanded_decel, peak_decel,
              kMaxBrakeMps2);
  CHECK(time_to_stop_s < 0.75 + 1.0 / kMaxBrakeMps2 + 0.3);

  // Clouds again: planning resumes and the vehicle drives on.
  const auto planned_again =
      std::find_if(r.status.begin(), r.status.end(), [](const msg::PlannerStatus& s) {
        return seconds_of(s.header()) >= kResumeAtS &&
               (s.state() == msg::PLANNER_OK || s.state() == msg::PLANNER_DEGRADED);
      });
  REQUIRE(planned_again != r.status.end());
  CHECK(seconds_of(planned_again->header()) < kResumeAtS + 0.5);
  CHECK(speed_of(r.truth.back()) > 0.5);
}

}  // namespace
}  // namespace flisp::test

FLISP_REGISTER_COMPONENT("test/cloud_gate", flisp::test::CloudGate,
                         "test only: passes clouds except between cut_at_s and resume_at_s")
FLISP_REGISTER_COMPONENT("test/fault_probe", flisp::test::Probe,
                         "test only: keeps cmd_vel, ground truth and planner status")

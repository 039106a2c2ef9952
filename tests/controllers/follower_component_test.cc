// ugv/ and uav/trajectory_follower in a framework process, closing the loop
// around sim/ugv and sim/uav on the straight world under the lock-step clock.
// A feeder plays the planner: every 0.1 s it sends a fixed odom-frame path,
// expressed in the LiDAR frame at the latest odometry's stamp. DDS domains 65-69.
#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <mutex>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "components/controllers/component/follower_messages.h"
#include "core/component.h"
#include "core/component_registry.h"
#include "core/deployment.h"
#include "core/runtime/process.h"
#include "flisp/msg/geometry.h"
#include "flisp/msg/path.h"
#include "flisp/msg/velocity.h"
#include "tests/support/child_process.h"

namespace flisp::control::test {
namespace {

using namespace std::chrono_literals;

struct Recorded {
  std::mutex mutex;
  std::vector<msg::Odometry> ugv_truth;
  std::vector<msg::Odometry> uav_truth;
  std::vector<msg::VelocitySetpoint> cmd_vel;
  std::vector<msg::VelocitySetpoint> uav_setpoints;
  std::vector<msg::Path> trajectories;
  void clear() {
    std::lock_guard<std::mutex> lock(mutex);
    ugv_truth.clear();
    uav_truth.clear();
    cmd_vel.clear();
    uav_setpoints.clear();
    trajectories.clear();
  }
};
Recorded& recorded() {
  static Recorded r;
  return r;
}

struct FeederParams {
  std::string kind = "ugv";  // ugv: along x on the floor; uav: along x at `height_m`
  double length_m = 14.0;
  double height_m = 3.0;
  double blocked_after_s = 1e9;  // from then on the path is BLOCKED
  double shift_m = 0.0;          // a lane change to the left between x = 4 and 10 m
  void declare(core::ParameterDeclaration& d) {
    d.field("shift_m", shift_m, "lateral shift of the path's second half [m]").range(-3.0, 3.0);
    d.field("kind", kind, "ugv or uav").one_of({"ugv", "uav"});
    d.field("length_m", length_m, "path length [m]").range(1.0, 100.0);
    d.field("height_m", height_m, "uav path height above odom [m]").range(0.0, 10.0);
    d.field("blocked_after_s", blocked_after_s, "send BLOCKED paths after this [s]").range(0.0, 1e9);
  }
  std::string validate() const { return ""; }
};

// The feeder's path: y as a function of x in odom.
double lane_y(double x, double shift_m) {
  const double u = std::clamp((x - 4.0) / 6.0, 0.0, 1.0);
  return shift_m * 0.5 * (1.0 - std::cos(M_PI * u));
}

class Feeder : public core::Component {
 public:
  explicit Feeder(core::ComponentContext& context)
      : Component(context), params_(declare_parameters<FeederParams>()) {
    path_out_ = declare_output<msg::Path>("path");
    declare_input<msg::Odometry>("odometry",
                                 [this](const core::MessagePtr<msg::Odometry>& m) { latest_ = m; });
    declare_timer("plan", 0.1, [this] { plan(); });
  }

 private:
  void plan() {
    if (!latest_) return;
    if (!first_) first_ = clock().now();
    const Eigen::Isometry3d lidar_from_odom =
        (isometry_of(latest_->pose()) * Mount{0.3, 0.0, 1.1, 0.0, 0.0, 0.0}.transform()).inverse();
    msg::Path path;
    path.header().stamp(latest_->header().stamp());
    path.header().frame_id("os_lidar");
    const bool blocked = core::ns_to_seconds(clock().now() - *first_) > params_.blocked_after_s;
    path.status(blocked ? msg::PATH_BLOCKED : msg::PATH_VALID);
    if (blocked) path.reason("person ahead");
    const double z = params_.kind == "uav" ? params_.height_m : 0.0;
    for (double x = 1.0; x <= params_.length_m + 1e-9; x += 1.0) {
      const Eigen::Vector3d p = lidar_from_odom * Eigen::Vector3d(x, lane_y(x, params_.shift_m), z);
      msg::PoseStamped pose;
      pose.header() = path.header();
      pose.pose().position().x(p.x());
      pose.pose().position().y(p.y());
      pose.pose().position().z(p.z());
      pose.pose().orientation().w(1.0);
      path.poses().push_back(pose);
    }
    path_out_.publish(std::move(path));
  }

  FeederParams params_;
  core::Output<msg::Path> path_out_;
  core::MessagePtr<msg::Odometry> latest_;
  std::optional<core::TimeNs> first_;
};

class Recorder : public core::Component {
 public:
  explicit Recorder(core::ComponentContext& context) : Component(context) {
    keep<msg::Odometry>("ugv_truth", &Recorded::ugv_truth);
    keep<msg::Odometry>("uav_truth", &Recorded::uav_truth);
    keep<msg::VelocitySetpoint>("cmd_vel", &Recorded::cmd_vel);
    keep<msg::VelocitySetpoint>("uav_setpoint", &Recorded::uav_setpoints);
    keep<msg::Path>("trajectory", &Recorded::trajectories);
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
        core::QoS{core::Reliability::kReliable, core::Durability::kVolatile, 1000, core::WhenBusy::kQueue});
  }
};

constexpr const char* kNoDrift =
    "odometry: {encoder_scale_error: 0}, imu: {gyro_noise_rps: 0, gyro_bias_rps: 0, "
    "gyro_bias_walk_rps_per_sqrt_s: 0, vibration: {gyro_rps_per_mps: 0}}";

std::string deployment(int domain, double duration_s, const std::string& ugv_follower,
                       const std::string& feeder, bool uav) {
  const std::string world = flisp::test::source_path("config/worlds/straight.yaml");
  std::ostringstream y;
  y << "name: follower_test\ndomain_id: " << domain << "\n"
    << "transport: {interfaces: [127.0.0.1]}\nclock: {mode: lockstep}\n"
    << "processes:\n  - name: only\n    components:\n"
    << "      - name: clock\n        type: core/sim_clock\n"
    << "        params: {step_s: 0.01, real_time_factor: 0, duration_s: " << duration_s
    << ", lockstep_processes: [only]}\n"
    << "        remap: {clock: flisp/clock, clock_ack: flisp/clock_ack}\n"
    << "      - name: ugv\n        type: sim/ugv\n"
    << "        params: {world: " << world << ", " << kNoDrift << "}\n"
    << "        remap: {cmd_vel: ugv/cmd_vel, odometry: ugv/odom, ground_truth: sim/ugv/ground_truth}\n"
    << "      - name: feeder\n        type: test/follower_path_feeder\n        params: " << feeder << "\n"
    << "        remap: {odometry: ugv/odom, path: " << (uav ? "uav/path" : "ugv/path") << "}\n";
  if (uav) {
    y << "      - name: uav\n        type: sim/uav\n        params: {world: " << world << "}\n"
      << "        remap: {setpoint: uav/setpoint, ground_truth: sim/uav/ground_truth}\n"
      << "      - name: uav_follower\n        type: uav/trajectory_follower\n"
      << "        params: {odom_from_pose: {x_m: -10}}\n"  // the UGV starts at station 10
      << "        remap: {path: uav/path, ugv_odometry: ugv/odom, uav_pose: sim/uav/ground_truth,\n"
      << "                setpoint: uav/setpoint, trajectory: uav/trajectory}\n";
  } else {
    y << "      - name: follower\n        type: ugv/trajectory_follower\n        params: " << ugv_follower
      << "\n        remap: {path: ugv/path, odometry: ugv/odom, cmd_vel: ugv/cmd_vel, trajectory: ugv/trajectory}\n";
  }
  y << "      - name: recorder\n        type: test/follower_recorder\n"
    << "        remap: {ugv_truth: sim/ugv/ground_truth, uav_truth: sim/uav/ground_truth,\n"
    << "                cmd_vel: ugv/cmd_vel, uav_setpoint: uav/setpoint, trajectory: "
    << (uav ? "uav/trajectory" : "ugv/trajectory") << "}\n";
  return y.str();
}

double seconds_of(const msg::Header& h) { return core::ns_to_seconds(core::from_msg_time(h.stamp())); }

// Runs until the recorded ground truth spans `duration_s` of simulated time.
void run(const std::string& yaml, double duration_s) {
  recorded().clear();
  const core::Deployment d = core::parse_deployment(yaml, "follower.yaml");
  core::runtime::Process process(d, "only");
  process.start();
  flisp::test::wait_until(
      [&] {
        std::lock_guard<std::mutex> lock(recorded().mutex);
        const auto& truth = recorded().ugv_truth;
        return truth.size() > 2 &&
               seconds_of(truth.back().header()) - seconds_of(truth.front().header()) > duration_s - 0.2;
      },
      180s);
  process.stop();
}

TEST_CASE("ugv/trajectory_follower drives sim/ugv along a path given in the LiDAR frame",
          "[follower_component]") {
  // A 1 m lane change to the left in the middle of a 14 m path.
  run(deployment(65, 30.0, "{}", "{kind: ugv, length_m: 14, shift_m: 1.0}", false), 30.0);
  std::lock_guard<std::mutex> lock(recorded().mutex);
  const auto& truth = recorded().ugv_truth;
  REQUIRE(truth.size() > 100);
  const double x0 = truth.front().pose().position().x();
  const double y0 = truth.front().pose().position().y();
  double lateral = 0.0;  // from the path, which is a function of x (the UGV starts heading +x)
  for (const auto& o : truth) {
    const double x = o.pose().position().x() - x0;
    lateral = std::max(lateral, std::abs(o.pose().position().y() - y0 - lane_y(x, 1.0)));
  }
  const double travelled = truth.back().pose().position().x() - x0;
  INFO("travelled " << travelled << " m, max lateral error " << lateral << " m");
  CHECK(travelled == Approx(14.0).margin(0.1));
  CHECK(truth.back().pose().position().y() - y0 == Approx(1.0).margin(0.05));
  CHECK(lateral < 0.15);
  CHECK(std::abs(truth.back().twist().linear().x()) < 0.05);  // stopped at the end
  // cmd_vel at 20 Hz in base_link, tracking (no hold) while the path is fresh.
  const auto& cmd = recorded().cmd_vel;
  const double span = seconds_of(cmd.back().header()) - seconds_of(cmd.front().header());
  CHECK(cmd.size() / span > 19.5);
  std::size_t holds = 0;
  for (std::size_t i = 0; i < cmd.size(); ++i) {
    CHECK(cmd[i].header().frame_id() == "base_link");
    if (i > 10 && i < cmd.size() / 2 && cmd[i].hold()) ++holds;
  }
  CHECK(holds == 0);  // tracking once the first path is in, until the end is reached
  REQUIRE_FALSE(recorded().trajectories.empty());
  CHECK(recorded().trajectories.back().header().frame_id() == "odom");
}

TEST_CASE("ugv/trajectory_follower cruise: constant speed, variation reported", "[follower_component]") {
  run(deployment(66, 30.0, "{cruise: {enabled: true, speed_mps: 0.8}}", "{kind: ugv, length_m: 20}", false),
      30.0);
  std::lock_guard<std::mutex> lock(recorded().mutex);
  const auto& truth = recorded().ugv_truth;
  REQUIRE(truth.size() > 100);
  // The speed over the cruise phase (after the 0.8 / 0.4 = 2 s ramp and the
  // vehicle's own lag; before the stop), from ground-truth positions 0.5 s apart.
  const double t0 = seconds_of(truth.front().header());
  std::vector<double> speeds;
  for (std::size_t i = 50; i < truth.size(); ++i) {
    const double t = seconds_of(truth[i].header()) - t0;
    if (t < 5.0 || t > 18.0) continue;
    const auto& a = truth[i - 50].pose().position();
    const auto& b = truth[i].pose().position();
    speeds.push_back(std::hypot(b.x() - a.x(), b.y() - a.y()) /
                     (seconds_of(truth[i].header()) - seconds_of(truth[i - 50].header())));
  }
  REQUIRE(speeds.size() > 100);
  double mean = 0.0;
  for (double s : speeds) mean += s / speeds.size();
  const auto [lo, hi] = std::minmax_element(speeds.begin(), speeds.end());
  WARN("closed-loop cruise speed " << mean << " m/s, (max - min) / mean " << (*hi - *lo) / mean);
  CHECK(mean == Approx(0.8).margin(0.02));
  CHECK((*hi - *lo) / mean < 0.03);
}

TEST_CASE("ugv/trajectory_follower holds with the reason when the path is BLOCKED",
          "[follower_component]") {
  run(deployment(67, 8.0, "{}", "{kind: ugv, length_m: 14, blocked_after_s: 3}", false), 8.0);
  std::lock_guard<std::mutex> lock(recorded().mutex);
  const auto& cmd = recorded().cmd_vel;
  REQUIRE(cmd.size() > 100);
  CHECK_FALSE(cmd[cmd.size() / 4].hold());
  CHECK(cmd.back().hold());
  CHECK(cmd.back().reason() == "path: BLOCKED: person ahead");
  CHECK(cmd.back().linear().x() == 0.0);
  const auto& truth = recorded().ugv_truth;
  CHECK(std::abs(truth.back().twist().linear().x()) < 0.05);  // braked to a stop
}

TEST_CASE("uav/trajectory_follower flies sim/uav along a path placed with the UGV's odometry",
          "[follower_component]") {
  run(deployment(68, 20.0, "", "{kind: uav, length_m: 12, height_m: 3}", true), 20.0);
  std::lock_guard<std::mutex> lock(recorded().mutex);
  const auto& truth = recorded().uav_truth;
  REQUIRE(truth.size() > 100);
  double lateral = 0.0;
  for (const auto& o : truth) {
    lateral = std::max({lateral, std::abs(o.pose().position().y()), std::abs(o.pose().position().z() - 3.0)});
  }
  const auto& end = truth.back().pose().position();
  INFO("end " << end.x() << " " << end.y() << " " << end.z() << ", max deviation " << lateral);
  CHECK(end.x() == Approx(22.0).margin(0.2));  // odom x 12 = world x 22
  CHECK(lateral < 0.2);
  const auto& sp = recorded().uav_setpoints;
  REQUIRE(sp.size() > 10);
  const double span = seconds_of(sp.back().header()) - seconds_of(sp.front().header());
  CHECK(sp.size() / span > 19.5);
  CHECK(sp.back().header().frame_id() == "world");
}

}  // namespace
}  // namespace flisp::control::test

FLISP_REGISTER_COMPONENT("test/follower_path_feeder", flisp::control::test::Feeder,
                         "a fixed path in the LiDAR frame at the odometry's stamp")
FLISP_REGISTER_COMPONENT("test/follower_recorder", flisp::control::test::Recorder,
                         "keeps the followers' and vehicles' outputs")

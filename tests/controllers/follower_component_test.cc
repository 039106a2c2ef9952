// ugv/ and uav/trajectory_follower in a framework process, closing the loop
// around sim/ugv and sim/uav on the straight world under the lock-step clock.
// A feeder plays the planner: every 0.1 s it sends a fixed path, expressed in
// the LiDAR frame at the latest pose's stamp: the odometry's for the UGV (the
// path is fixed in odom), the ground truth's for the UAV (fixed in the world,
// as a planner seeing the tunnel makes it). The UAV follower gets the UAV
// relative to the UGV from sim/uav_tracker; flying a path alone (sync off) or
// kept level with the UGV driving underneath (sync on). DDS domains 65-68 and
// 174-178.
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
  std::vector<msg::Odometry> ugv_odometry;
  std::vector<msg::Odometry> uav_truth;
  std::vector<msg::VelocitySetpoint> cmd_vel;
  std::vector<msg::VelocitySetpoint> uav_setpoints;
  std::vector<msg::Path> trajectories;
  void clear() {
    std::lock_guard<std::mutex> lock(mutex);
    ugv_truth.clear();
    ugv_odometry.clear();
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
  double x0_m = 0.0;             // where x = 0 of the path is along x
  void declare(core::ParameterDeclaration& d) {
    d.field("x0_m", x0_m, "path origin along x of the frame its poses come in [m]").range(-100.0, 100.0);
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
    // The UGV's odometry or ground truth: the path is fixed in that one's frame.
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
      const Eigen::Vector3d p =
          lidar_from_odom * Eigen::Vector3d(params_.x0_m + x, lane_y(x, params_.shift_m), z);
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

struct DriveParams {
  double speed_mps = 0.5;
  void declare(core::ParameterDeclaration& d) {
    d.field("speed_mps", speed_mps, "forward speed commanded [m/s]").range(0.0, 1.5);
  }
  std::string validate() const { return ""; }
};

// Drives the UGV straight ahead at a constant speed.
class Drive : public core::Component {
 public:
  explicit Drive(core::ComponentContext& context)
      : Component(context), params_(declare_parameters<DriveParams>()) {
    cmd_vel_out_ = declare_output<msg::VelocitySetpoint>("cmd_vel");
    declare_timer("drive", 0.05, [this] {
      msg::VelocitySetpoint cmd;
      cmd.header().stamp(core::to_msg_time(clock().now()));
      cmd.header().frame_id("base_link");
      cmd.linear().x(params_.speed_mps);
      cmd_vel_out_.publish(std::move(cmd));
    });
  }

 private:
  DriveParams params_;
  core::Output<msg::VelocitySetpoint> cmd_vel_out_;
};

class Recorder : public core::Component {
 public:
  explicit Recorder(core::ComponentContext& context) : Component(context) {
    keep<msg::Odometry>("ugv_truth", &Recorded::ugv_truth);
    keep<msg::Odometry>("ugv_odometry", &Recorded::ugv_odometry);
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

std::string deployment_head(int domain, double duration_s, const std::string& ugv_params) {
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
    << "        params: {world: " << world << ", " << ugv_params << "}\n"
    << "        remap: {cmd_vel: ugv/cmd_vel, odometry: ugv/odom, ground_truth: sim/ugv/ground_truth}\n";
  return y.str();
}

std::string recorder(const std::string& trajectory_topic) {
  return "      - name: recorder\n        type: test/follower_recorder\n"
         "        remap: {ugv_truth: sim/ugv/ground_truth, ugv_odometry: ugv/odom,\n"
         "                uav_truth: sim/uav/ground_truth, cmd_vel: ugv/cmd_vel,\n"
         "                uav_setpoint: uav/setpoint, trajectory: " + trajectory_topic + "}\n";
}

// The UGV follower drives sim/ugv along the feeder's path (fixed in odom).
std::string deployment(int domain, double duration_s, const std::string& ugv_follower,
                       const std::string& feeder) {
  std::ostringstream y;
  y << deployment_head(domain, duration_s, kNoDrift)
    << "      - name: feeder\n        type: test/follower_path_feeder\n        params: " << feeder << "\n"
    << "        remap: {odometry: ugv/odom, path: ugv/path}\n"
    << "      - name: follower\n        type: ugv/trajectory_follower\n        params: " << ugv_follower
    << "\n        remap: {path: ugv/path, odometry: ugv/odom, cmd_vel: ugv/cmd_vel, trajectory: ugv/trajectory}\n"
    << recorder("ugv/trajectory");
  return y.str();
}

// The UAV follower (parameters `uav_follower` besides uav_pose_reference)
// flies sim/uav along a `length_m` path at 3 m, fixed in the world from
// station 10 (where both vehicles start), given relative to the UGV by
// sim/uav_tracker; the UGV's odometry (`ugv_params`) places both; a
// `drive_mps` > 0 drives the UGV along underneath.
std::string uav_deployment(int domain, double duration_s, const std::string& ugv_params, double drive_mps,
                           const std::string& uav_follower, double length_m = 12.0) {
  std::ostringstream y;
  y << deployment_head(domain, duration_s, ugv_params);
  if (drive_mps > 0.0) {
    y << "      - {name: drive, type: test/constant_drive, params: {speed_mps: " << drive_mps
      << "}, remap: {cmd_vel: ugv/cmd_vel}}\n";
  }
  y << "      - name: feeder\n        type: test/follower_path_feeder\n"
    << "        params: {kind: uav, length_m: " << length_m << ", height_m: 3, x0_m: 10}\n"
    << "        remap: {odometry: sim/ugv/ground_truth, path: uav/path}\n"
    << "      - name: uav\n        type: sim/uav\n"
    << "        params: {world: " << flisp::test::source_path("config/worlds/straight.yaml") << "}\n"
    << "        remap: {setpoint: uav/setpoint, ground_truth: sim/uav/ground_truth}\n"
    << "      - name: tracker\n        type: sim/uav_tracker\n"
    << "        remap: {ugv_pose: sim/ugv/ground_truth, uav_pose: sim/uav/ground_truth,\n"
    << "                relative_pose: uav/relative_pose}\n"
    << "      - name: uav_follower\n        type: uav/trajectory_follower\n"
    << "        params: {uav_pose_reference: ugv_base, " << uav_follower << "}\n"
    << "        remap: {path: uav/path, ugv_odometry: ugv/odom, uav_pose: uav/relative_pose,\n"
    << "                setpoint: uav/setpoint, trajectory: uav/trajectory}\n"
    << recorder("uav/trajectory");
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
  run(deployment(65, 30.0, "{}", "{kind: ugv, length_m: 14, shift_m: 1.0}"), 30.0);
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
  run(deployment(66, 30.0, "{cruise: {enabled: true, speed_mps: 0.8}}", "{kind: ugv, length_m: 20}"), 30.0);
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
  run(deployment(67, 8.0, "{}", "{kind: ugv, length_m: 14, blocked_after_s: 3}"), 8.0);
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

// The UAV flies its path on the spline's own timing, whatever the UGV does.
constexpr const char* kFlyAlone = "sync: {enabled: false}";

// The UAV flew the world-fixed path: along world x at y 0, z 3 m, to x 22 m;
// body-frame setpoints at 20 Hz.
void check_uav_flew_the_path() {
  const auto& truth = recorded().uav_truth;
  REQUIRE(truth.size() > 100);
  double deviation = 0.0;
  for (const auto& o : truth) {
    deviation = std::max({deviation, std::abs(o.pose().position().y()), std::abs(o.pose().position().z() - 3.0)});
  }
  const auto& end = truth.back().pose().position();
  INFO("end " << end.x() << " " << end.y() << " " << end.z() << ", max deviation " << deviation);
  CHECK(end.x() == Approx(22.0).margin(0.2));
  CHECK(deviation < 0.2);
  const auto& sp = recorded().uav_setpoints;
  REQUIRE(sp.size() > 10);
  const double span = seconds_of(sp.back().header()) - seconds_of(sp.front().header());
  CHECK(sp.size() / span > 19.5);
  CHECK(sp.back().header().frame_id() == "base_link");
}

TEST_CASE("uav/trajectory_follower flies sim/uav along a path, the UAV given relative to the UGV",
          "[follower_component]") {
  run(uav_deployment(68, 20.0, kNoDrift, 0.0, kFlyAlone), 20.0);
  std::lock_guard<std::mutex> lock(recorded().mutex);
  check_uav_flew_the_path();
}

TEST_CASE("uav/trajectory_follower flies the path however far the UGV's odometry drifts",
          "[follower_component]") {
  // Wheel speeds read 10 % high and a gyro bias, while the UGV drives 0.5 m/s
  // underneath: its odometry is soon off by a metre. Paths and the UAV are
  // both placed with it, so the error cancels.
  run(uav_deployment(174, 20.0, "seed: 3, odometry: {encoder_scale_error: 0.1}, imu: {gyro_bias_rps: 0.02}",
                     0.5, kFlyAlone),
      20.0);
  std::lock_guard<std::mutex> lock(recorded().mutex);
  const auto& odometry = recorded().ugv_odometry;
  const auto& ugv_truth = recorded().ugv_truth;
  REQUIRE(odometry.size() > 100);
  REQUIRE(ugv_truth.size() > 100);
  // odom is the UGV's start pose: at station 10 of the straight world, facing +x.
  const msg::Odometry& last = odometry.back();
  const auto truth = std::find_if(ugv_truth.begin(), ugv_truth.end(), [&](const msg::Odometry& o) {
    return core::stamp_of(o) == core::stamp_of(last);
  });
  REQUIRE(truth != ugv_truth.end());
  const auto& t = truth->pose().position();
  const auto& o = last.pose().position();
  const double drift = std::hypot(o.x() - (t.x() - 10.0), o.y() - t.y());
  INFO("UGV travelled " << t.x() - 10.0 << " m, odometry off by " << drift << " m");
  CHECK(drift > 0.5);
  check_uav_flew_the_path();
}

// How far the UAV was ahead of the UGV along the path (world x, the straight
// world's axis), least and most, from `settle_s` on.
struct AlongTrack {
  double min_m = 1e9, max_m = -1e9;
};
AlongTrack uav_ahead_of_ugv(double settle_s) {
  const auto& ugv = recorded().ugv_truth;
  const auto& uav = recorded().uav_truth;
  AlongTrack along;
  std::size_t j = 0;
  for (const auto& a : uav) {
    while (j < ugv.size() && core::stamp_of(ugv[j]) < core::stamp_of(a)) ++j;
    if (j == ugv.size()) break;
    if (core::stamp_of(ugv[j]) != core::stamp_of(a) ||
        seconds_of(a.header()) - seconds_of(uav.front().header()) < settle_s) {
      continue;
    }
    const double ahead = a.pose().position().x() - ugv[j].pose().position().x();
    along.min_m = std::min(along.min_m, ahead);
    along.max_m = std::max(along.max_m, ahead);
  }
  return along;
}

// The UAV's lead over the UGV driving `drive_mps` underneath along a 30 m
// path, from 3 s on; the UAV must stay on the path (y 0, z 3 m) either way.
AlongTrack fly_over_driving_ugv(int domain, double drive_mps, const std::string& uav_follower) {
  run(uav_deployment(domain, 20.0, kNoDrift, drive_mps, uav_follower, 30.0), 20.0);
  std::lock_guard<std::mutex> lock(recorded().mutex);
  const auto& ugv = recorded().ugv_truth;
  REQUIRE(ugv.size() > 100);
  const double travelled = ugv.back().pose().position().x() - ugv.front().pose().position().x();
  CHECK(travelled > 0.75 * drive_mps * 20.0);
  double deviation = 0.0;
  for (const auto& o : recorded().uav_truth) {
    deviation = std::max({deviation, std::abs(o.pose().position().y()), std::abs(o.pose().position().z() - 3.0)});
  }
  CHECK(deviation < 0.2);
  const AlongTrack along = uav_ahead_of_ugv(3.0);
  WARN(uav_follower << ", UGV at " << drive_mps << " m/s for " << travelled << " m: the UAV ahead of it by "
                    << along.min_m << " .. " << along.max_m << " m after 3 s");
  return along;
}

TEST_CASE("uav/trajectory_follower keeps the UAV level with the UGV driving 1 m/s underneath",
          "[follower_component]") {
  const AlongTrack along = fly_over_driving_ugv(175, 1.0, "sync: {enabled: true}");
  CHECK(along.min_m > -1.0);
  CHECK(along.max_m < 1.0);
}

TEST_CASE("uav/trajectory_follower without sync falls behind the UGV driving 1 m/s",
          "[follower_component]") {
  // Replanned every 0.1 s from the commanded state, the spline's own timing
  // stays under about 1 m/s on the 1 m legs.
  CHECK(fly_over_driving_ugv(176, 1.0, kFlyAlone).min_m < -2.0);
}

TEST_CASE("uav/trajectory_follower keeps the UAV level with the UGV driving 0.5 m/s underneath",
          "[follower_component]") {
  const AlongTrack along = fly_over_driving_ugv(177, 0.5, "sync: {enabled: true}");
  CHECK(along.min_m > -1.0);
  CHECK(along.max_m < 1.0);
}

TEST_CASE("uav/trajectory_follower without sync runs ahead of the UGV driving 0.5 m/s",
          "[follower_component]") {
  CHECK(fly_over_driving_ugv(178, 0.5, kFlyAlone).max_m > 2.0);
}

}  // namespace
}  // namespace flisp::control::test

FLISP_REGISTER_COMPONENT("test/follower_path_feeder", flisp::control::test::Feeder,
                         "a fixed path in the LiDAR frame at the odometry's stamp")
FLISP_REGISTER_COMPONENT("test/constant_drive", flisp::control::test::Drive,
                         "drives the UGV straight ahead at a constant speed")
FLISP_REGISTER_COMPONENT("test/follower_recorder", flisp::control::test::Recorder,
                         "keeps the followers' and vehicles' outputs")

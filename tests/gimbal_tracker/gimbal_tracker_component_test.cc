// tracker/gimbal with sim/gimbal_rig in one framework process over DDS
// (domains 200 and 230): a feeder publishes the UGV's and the UAV's ground
// truth, the UAV weaving sideways 8 m ahead; the tracker's gimbal commands
// turn the simulated head. Checks the track, the relative pose against truth
// and that the head keeps the UAV in view. Real time. Parameter problems
// through `flisp check`'s path (no DDS).
#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cmath>
#include <fstream>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <Eigen/Geometry>

#include "core/component.h"
#include "core/component_registry.h"
#include "core/deployment.h"
#include "core/deployment_check.h"
#include "core/runtime/process.h"
#include "flisp/msg/geometry.h"
#include "flisp/msg/gimbal.h"
#include "flisp/msg/uav_track.h"
#include "tests/support/child_process.h"

namespace flisp::tracker::test {
namespace {

using namespace std::chrono_literals;

constexpr double kAhead = 8.0;
constexpr double kHeight = 2.6;
constexpr double kWeave = 1.0;  // [m] either side, at 0.4 rad/s

Eigen::Vector3d uav_at(double t) { return {5.0 + kAhead, kWeave * std::sin(0.4 * t), kHeight}; }

struct Harness {
  std::mutex mutex;
  struct Sample {
    double t;
    Eigen::Vector3d truth;  // UAV in the UGV's base_link
    std::optional<Eigen::Vector3d> estimate;
    msg::TrackState state = msg::TrackState::TRACK_SEARCHING;
    double off_axis = 1e9;  // head axis vs direction to the UAV [rad]
  };
  std::vector<Sample> samples;
  std::optional<msg::GimbalState> head;
  std::optional<msg::Odometry> pose;
  std::optional<msg::UavTrack> track;
};

Harness& harness() {
  static Harness h;
  return h;
}

msg::Odometry odometry(const Eigen::Vector3d& p, const std::string& child) {
  msg::Odometry o;
  o.header().frame_id("world");
  o.child_frame_id(child);
  o.pose().position().x(p.x());
  o.pose().position().y(p.y());
  o.pose().position().z(p.z());
  o.pose().orientation().w(1.0);
  return o;
}

class Feeder : public core::Component {
 public:
  explicit Feeder(core::ComponentContext& context) : Component(context) {
    ugv_ = declare_output<msg::Odometry>("ugv_pose");
    uav_ = declare_output<msg::Odometry>("uav_pose");
    declare_timer("feed", 0.01, [this] {
      const core::TimeNs now = clock().now();
      if (!start_) start_ = now;
      const double t = core::ns_to_seconds(now - *start_);
      msg::Odometry ugv = odometry({5.0, 0.0, 0.0}, "base_link");
      ugv.header().stamp(core::to_msg_time(now));
      ugv_.publish(std::move(ugv));
      msg::Odometry uav = odometry(uav_at(t), "uav/base_link");
      uav.header().stamp(core::to_msg_time(now));
      uav_.publish(std::move(uav));
      sample(t);
    });
  }

 private:
  void sample(double t) {
    std::lock_guard<std::mutex> lock(harness().mutex);
    Harness& h = harness();
    Harness::Sample s;
    s.t = t;
    s.truth = uav_at(t) - Eigen::Vector3d(5.0, 0.0, 0.0);
    if (h.pose) {
      const auto& p = h.pose->pose().position();
      s.estimate = Eigen::Vector3d(p.x(), p.y(), p.z());
    }
    if (h.track) s.state = h.track->state();
    if (h.head) {
      // The head's axis (pan, tilt) against the direction from gimbal_base (1.15 m up).
      const Eigen::Vector3d axis(std::cos(h.head->tilt()) * std::cos(h.head->pan()),
                                 std::cos(h.head->tilt()) * std::sin(h.head->pan()),
                                 std::sin(h.head->tilt()));
      const Eigen::Vector3d to_uav = (s.truth - Eigen::Vector3d(0.0, 0.0, 1.15)).normalized();
      s.off_axis = std::acos(std::clamp(axis.dot(to_uav), -1.0, 1.0));
    }
    h.samples.push_back(s);
  }

  core::Output<msg::Odometry> ugv_;
  core::Output<msg::Odometry> uav_;
  std::optional<core::TimeNs> start_;
};

class Sink : public core::Component {
 public:
  explicit Sink(core::ComponentContext& context) : Component(context) {
    declare_input<msg::GimbalState>("state", [](const core::MessagePtr<msg::GimbalState>& m) {
      std::lock_guard<std::mutex> lock(harness().mutex);
      harness().head = *m;
    });
    declare_input<msg::Odometry>("relative_pose", [](const core::MessagePtr<msg::Odometry>& m) {
      std::lock_guard<std::mutex> lock(harness().mutex);
      harness().pose = *m;
    });
    declare_input<msg::UavTrack>("track", [](const core::MessagePtr<msg::UavTrack>& m) {
      std::lock_guard<std::mutex> lock(harness().mutex);
      harness().track = *m;
    });
  }
};

std::string world_file() {
  static const std::string path = [] {
    const std::string p = flisp::test::make_temp_dir("gimbal_tracker") + "/straight.yaml";
    std::ofstream(p) << "name: straight\n"
                        "section: {shape: circular, diameter_m: 8}\n"
                        "segments:\n"
                        "  - {type: straight, length_m: 100}\n";
    return p;
  }();
  return path;
}

std::string deployment_yaml(int domain_id, const std::string& tracker_params) {
  return "name: gimbal_tracker_test\n"
         "domain_id: " + std::to_string(domain_id) + "\n"
         "transport: {interfaces: [127.0.0.1]}\n"
         "processes:\n"
         "  - name: only\n"
         "    components:\n"
         "      - {name: feeder, type: test/tracker_feeder,\n"
         "         remap: {ugv_pose: sim/ugv/ground_truth, uav_pose: sim/uav/ground_truth}}\n"
         "      - name: rig\n"
         "        type: sim/gimbal_rig\n"
         "        params: {world: " + world_file() + "}\n"
         "        remap: {ugv_pose: sim/ugv/ground_truth, uav_pose: sim/uav/ground_truth,\n"
         "                command: gimbal/command, state: gimbal/state, image: camera/image,\n"
         "                cloud: livox/points}\n"
         "      - name: tracker\n"
         "        type: tracker/gimbal\n"
         "        params: {" + tracker_params + "}\n"
         "        remap: {image: camera/image, cloud: livox/points, gimbal_state: gimbal/state,\n"
         "                ugv_odometry: sim/ugv/ground_truth, gimbal_command: gimbal/command,\n"
         "                relative_pose: tracker/relative_pose, track: tracker/track}\n"
         "      - {name: sink, type: test/tracker_sink,\n"
         "         remap: {state: gimbal/state, relative_pose: tracker/relative_pose,\n"
         "                 track: tracker/track}}\n";
}

TEST_CASE("tracker/gimbal tracks the weaving UAV and keeps it in the head's view",
          "[gimbal_tracker_component]") {
  const core::Deployment deployment =
      core::parse_deployment(deployment_yaml(200, "rate_hz: 50"), "tracker.yaml");
  core::runtime::Process process(deployment, "only");
  process.start();
  std::this_thread::sleep_for(12s);  // a weave either side (period 15.7 s) after acquisition
  process.stop();

  std::lock_guard<std::mutex> lock(harness().mutex);
  const auto& samples = harness().samples;
  REQUIRE(samples.size() > 500);
  const auto tracking = std::find_if(samples.begin(), samples.end(), [](const Harness::Sample& s) {
    return s.state == msg::TrackState::TRACK_TRACKING;
  });
  REQUIRE(tracking != samples.end());
  const double acquired = tracking->t;
  std::vector<double> errors;
  double worst_off_axis = 0.0, lateral_travel_min = 1e9, lateral_travel_max = -1e9;
  int not_tracking = 0;
  for (const Harness::Sample& s : samples) {
    if (s.t < acquired + 2.0) continue;
    not_tracking += s.state != msg::TrackState::TRACK_TRACKING;
    worst_off_axis = std::max(worst_off_axis, s.off_axis);
    lateral_travel_min = std::min(lateral_travel_min, s.truth.y());
    lateral_travel_max = std::max(lateral_travel_max, s.truth.y());
    // The estimate may be up to one tracker period behind the feeder's truth.
    if (s.estimate) errors.push_back((*s.estimate - s.truth).norm());
  }
  std::sort(errors.begin(), errors.end());
  REQUIRE(errors.size() > 200);
  const double median = errors[errors.size() / 2];
  const double p95 = errors[errors.size() * 95 / 100];
  std::printf("over DDS: acquired after %.2f s; UAV swept %.2f m sideways; error median %.3f m, "
              "p95 %.3f m; head off the UAV by at most %.3f rad; %d samples not tracking\n",
              acquired, lateral_travel_max - lateral_travel_min, median, p95, worst_off_axis,
              not_tracking);
  CHECK(acquired < 3.0);
  CHECK(lateral_travel_max - lateral_travel_min > 1.5);
  CHECK(median < 0.2);
  CHECK(p95 < 0.3);
  CHECK(worst_off_axis < 0.15);  // the camera's half field is 0.62 rad across
  CHECK(not_tracking == 0);
  REQUIRE(harness().pose);
  const msg::Odometry& pose = *harness().pose;
  CHECK(pose.header().frame_id() == "base_link");
  CHECK(pose.child_frame_id() == "uav/base_link");
  CHECK(pose.pose_covariance()[0] > 0.0);
  CHECK(pose.pose_covariance()[0] < 0.05);
  CHECK(pose.pose_covariance()[35] > 0.0);
}

TEST_CASE("tracker/gimbal rejects bad parameters naming them", "[gimbal_tracker_component]") {
  const core::DeploymentCheckReport report = core::check_deployment(core::parse_deployment(
      deployment_yaml(230, "camera: {fx: -3}, track: {coast_after_s: 4, max_coast_s: 3}, "
                           "marker: {dictionary: DICT_9X9_1}"),
      "tracker.yaml"));
  REQUIRE_FALSE(report.ok());
  const std::string text = report.brief_report();
  INFO(text);
  CHECK_THAT(text, Catch::Contains("camera.fx"));
  CHECK_THAT(text, Catch::Contains("marker.dictionary"));

  const core::DeploymentCheckReport second = core::check_deployment(core::parse_deployment(
      deployment_yaml(230, "marker: {id: 60}"), "tracker.yaml"));
  REQUIRE_FALSE(second.ok());
  CHECK_THAT(second.brief_report(), Catch::Contains("marker.id 60 is outside DICT_4X4_50"));

  const core::DeploymentCheckReport third = core::check_deployment(core::parse_deployment(
      deployment_yaml(230, "track: {coast_after_s: 4, max_coast_s: 3}"), "tracker.yaml"));
  REQUIRE_FALSE(third.ok());
  CHECK_THAT(third.brief_report(), Catch::Contains("track.coast_after_s must be below track.max_coast_s"));
}

}  // namespace
}  // namespace flisp::tracker::test

FLISP_REGISTER_COMPONENT("test/tracker_feeder", flisp::tracker::test::Feeder,
                         "publishes UGV and UAV ground truth for the gimbal tracker test")
FLISP_REGISTER_COMPONENT("test/tracker_sink", flisp::tracker::test::Sink,
                         "keeps the head's state and the tracker's outputs")

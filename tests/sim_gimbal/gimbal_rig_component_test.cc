// sim/gimbal_rig hosted by the framework in one process: a feeder publishes
// the UGV's and the UAV's ground truth and gimbal commands, a sink keeps the
// head's state, the images and the clouds. Real time; DDS domains 52-53.
// Parameter problems through `flisp check`'s path (no DDS).
#include <catch2/catch.hpp>

#include <opencv2/aruco.hpp>
#include <opencv2/core.hpp>

#include <cmath>
#include <fstream>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "components/point_cloud_utils/point_cloud_fields.h"
#include "core/component.h"
#include "core/component_registry.h"
#include "core/deployment.h"
#include "core/deployment_check.h"
#include "core/runtime/process.h"
#include "flisp/msg/geometry.h"
#include "flisp/msg/gimbal.h"
#include "flisp/msg/image.h"
#include "flisp/msg/point_cloud.h"
#include "tests/support/child_process.h"

namespace flisp::sim::test {
namespace {

using namespace std::chrono_literals;

double wall_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

struct Harness {
  std::mutex mutex;
  Eigen::Vector3d ugv{5.0, 0.0, 0.0};
  Eigen::Vector3d uav{10.0, 0.0, 2.6};
  std::optional<std::pair<double, double>> command;  // pan, tilt rate; none: silent
  std::vector<std::pair<double, msg::GimbalState>> states;  // with arrival wall time
  std::vector<double> image_times;
  std::vector<double> image_means;   // grey level of each image, as image_times
  std::vector<double> image_stamps;  // header stamp of each image [s]
  std::vector<double> cloud_times;
  std::optional<msg::Image> image;
  std::optional<msg::PointCloud> cloud;

  void reset() {
    std::lock_guard<std::mutex> lock(mutex);
    command.reset();
    states.clear();
    image_times.clear();
    image_means.clear();
    image_stamps.clear();
    cloud_times.clear();
    image.reset();
    cloud.reset();
  }
  std::optional<msg::GimbalState> last_state() {
    std::lock_guard<std::mutex> lock(mutex);
    if (states.empty()) return std::nullopt;
    return states.back().second;
  }
};

Harness& harness() {
  static Harness h;
  return h;
}

msg::Odometry odometry(const Eigen::Vector3d& p) {
  msg::Odometry o;
  o.header().frame_id("world");
  o.child_frame_id("base_link");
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
    command_ = declare_output<msg::GimbalCommand>("command");
    declare_timer("feed", 0.02, [this] {
      std::lock_guard<std::mutex> lock(harness().mutex);
      const msg::Time now = core::to_msg_time(clock().now());
      msg::Odometry ugv = odometry(harness().ugv);
      ugv.header().stamp(now);
      ugv_.publish(std::move(ugv));
      msg::Odometry uav = odometry(harness().uav);
      uav.header().stamp(now);
      uav_.publish(std::move(uav));
      if (harness().command) {
        msg::GimbalCommand c;
        c.header().stamp(now);  // the command timeout runs from it
        c.pan_rate(harness().command->first);
        c.tilt_rate(harness().command->second);
        command_.publish(c);
      }
    });
  }

 private:
  core::Output<msg::Odometry> ugv_;
  core::Output<msg::Odometry> uav_;
  core::Output<msg::GimbalCommand> command_;
};

class Sink : public core::Component {
 public:
  explicit Sink(core::ComponentContext& context) : Component(context) {
    const core::QoS queue{core::Reliability::kReliable, core::Durability::kVolatile, 1000,
                          core::WhenBusy::kQueue};
    declare_input<msg::GimbalState>(
        "state",
        [](const core::MessagePtr<msg::GimbalState>& m) {
          std::lock_guard<std::mutex> lock(harness().mutex);
          harness().states.emplace_back(wall_seconds(), *m);
        },
        queue);
    declare_input<msg::Image>("image", [](const core::MessagePtr<msg::Image>& m) {
      std::lock_guard<std::mutex> lock(harness().mutex);
      harness().image_times.push_back(wall_seconds());
      double sum = 0.0;
      for (uint8_t level : m->data()) sum += level;
      harness().image_means.push_back(m->data().empty() ? 0.0 : sum / static_cast<double>(m->data().size()));
      harness().image_stamps.push_back(core::ns_to_seconds(core::from_msg_time(m->header().stamp())));
      harness().image = *m;
    });
    declare_input<msg::PointCloud>("cloud", [](const core::MessagePtr<msg::PointCloud>& m) {
      std::lock_guard<std::mutex> lock(harness().mutex);
      harness().cloud_times.push_back(wall_seconds());
      harness().cloud = *m;
    });
  }
};

std::string world_file() {
  static const std::string path = [] {
    const std::string p = flisp::test::make_temp_dir("sim_gimbal") + "/straight.yaml";
    std::ofstream(p) << "name: straight\n"
                        "section: {shape: circular, diameter_m: 8}\n"
                        "segments:\n"
                        "  - {type: straight, length_m: 100}\n";
    return p;
  }();
  return path;
}

std::string deployment_yaml(int domain_id, const std::string& rig_params) {
  return "name: sim_gimbal_test\n"
         "domain_id: " + std::to_string(domain_id) + "\n"
         "transport: {interfaces: [127.0.0.1]}\n"
         "processes:\n"
         "  - name: only\n"
         "    components:\n"
         "      - {name: feeder, type: test/rig_feeder,\n"
         "         remap: {ugv_pose: sim/ugv/ground_truth, uav_pose: sim/uav/ground_truth,\n"
         "                 command: gimbal/command}}\n"
         "      - name: rig\n"
         "        type: sim/gimbal_rig\n"
         "        params: {world: " + world_file() + ", " + rig_params + "}\n"
         "        remap: {ugv_pose: sim/ugv/ground_truth, uav_pose: sim/uav/ground_truth,\n"
         "                command: gimbal/command, state: gimbal/state, image: camera/image,\n"
         "                cloud: livox/points}\n"
         "      - {name: sink, type: test/rig_sink,\n"
         "         remap: {state: gimbal/state, image: camera/image, cloud: livox/points}}\n";
}

class Running {
 public:
  Running(int domain_id, const std::string& params)
      : deployment_(core::parse_deployment(deployment_yaml(domain_id, params), "rig.yaml")),
        process_(deployment_, "only") {
    process_.start();
  }
  ~Running() { process_.stop(); }

 private:
  core::Deployment deployment_;
  core::runtime::Process process_;
};

std::size_t count_in(const std::vector<double>& times, double from, double to) {
  std::size_t n = 0;
  for (double t : times) n += t >= from && t < to;
  return n;
}

TEST_CASE("sim/gimbal_rig images the UAV's marker and scans its body at the configured rates",
          "[sim_gimbal_component]") {
  harness().reset();
  // Head turned up at the UAV 5 m ahead and 1.45 m above the gimbal base.
  const double tilt = std::atan2(2.6 - 1.15, 5.0);
  Running running(52, "gimbal: {initial_tilt_rad: " + std::to_string(tilt) + "}");
  REQUIRE(flisp::test::wait_until(
      [] {
        std::lock_guard<std::mutex> lock(harness().mutex);
        return harness().image && harness().cloud;
      },
      10s));
  const double begin = wall_seconds();
  std::this_thread::sleep_for(2000ms);
  std::lock_guard<std::mutex> lock(harness().mutex);
  std::vector<double> state_times;
  for (const auto& s : harness().states) state_times.push_back(s.first);
  CHECK(count_in(state_times, begin, begin + 2.0) >= 100);  // >= 50 Hz
  CHECK(count_in(harness().image_times, begin, begin + 2.0) >= 50);  // ~30 Hz
  const std::size_t clouds = count_in(harness().cloud_times, begin, begin + 2.0);
  CHECK(clouds >= 16);
  CHECK(clouds <= 22);

  const msg::GimbalState state = harness().states.back().second;
  CHECK(state.header().frame_id() == "gimbal_base");
  CHECK(state.tilt() == Approx(tilt).margin(1e-6));
  CHECK(state.pan_rate() == 0.0);

  const msg::Image& image = *harness().image;
  CHECK(image.encoding() == "mono8");
  CHECK(image.header().frame_id() == "camera_optical");
  REQUIRE(image.width() == 720);
  REQUIRE(image.height() == 540);
  REQUIRE(image.step() == 720);
  REQUIRE(image.data().size() == 720u * 540u);
  cv::Mat mat(540, 720, CV_8U, const_cast<uint8_t*>(image.data().data()));
  CHECK(cv::mean(mat)[0] < 12.0);
  std::vector<std::vector<cv::Point2f>> corners;
  std::vector<int> ids;
  cv::aruco::detectMarkers(mat, cv::aruco::getPredefinedDictionary(cv::aruco::DICT_4X4_50),
                           corners, ids);
  REQUIRE(ids.size() == 1);
  CHECK(ids[0] == 7);

  const msg::PointCloud& cloud = *harness().cloud;
  CHECK(cloud.header().frame_id() == "livox");
  CHECK(cloud.height() == 1);
  CHECK(cloud.width() > 5000);
  // The UAV's rear face, ~4.7 m along the Mid-70's axis (which points at the UAV).
  int on_uav = 0;
  cloud::for_each_xyz(cloud, [&on_uav](double x, double y, double z) {
    on_uav += x > 4.5 && x < 4.9 && std::hypot(y, z) < 0.3;
  });
  CHECK(on_uav > 5);
}

TEST_CASE("sim/gimbal_rig pans on command and stops when commands stop",
          "[sim_gimbal_component]") {
  harness().reset();
  Running running(53, "gimbal: {max_accel_radps2: 100, command_timeout_s: 0.3}");
  REQUIRE(flisp::test::wait_until([] { return harness().last_state().has_value(); }, 10s));
  {
    std::lock_guard<std::mutex> lock(harness().mutex);
    harness().command = std::make_pair(0.5, -0.2);
  }
  std::this_thread::sleep_for(1000ms);
  const msg::GimbalState moving = *harness().last_state();
  {
    std::lock_guard<std::mutex> lock(harness().mutex);
    harness().command.reset();
  }
  std::this_thread::sleep_for(800ms);
  const msg::GimbalState stopped = *harness().last_state();
  std::this_thread::sleep_for(300ms);
  const msg::GimbalState later = *harness().last_state();
  CHECK(moving.pan_rate() == Approx(0.5));
  CHECK(moving.tilt_rate() == Approx(-0.2));
  CHECK(moving.pan() == Approx(0.5).margin(0.1));
  CHECK(stopped.pan_rate() == 0.0);
  CHECK(stopped.pan() == later.pan());
  CHECK(stopped.tilt() == Approx(-0.2 * 1.3).margin(0.1));
}

TEST_CASE("sim/gimbal_rig blinds its camera for the configured window", "[sim_gimbal_component]") {
  harness().reset();
  Running running(52, "faults: {camera_blind_after_s: 0.5, camera_blind_duration_s: 1.0}");
  REQUIRE(flisp::test::wait_until([] { return !harness().image_times.empty(); }, 10s));
  std::this_thread::sleep_for(2500ms);
  std::lock_guard<std::mutex> lock(harness().mutex);
  // By stamp: the window runs from the first image's stamp (arrival times would
  // blur its edges on a loaded machine); 0.1 s either side of each edge is left
  // out in case the sink missed the first images.
  const double first = harness().image_stamps.front();
  // Per window: images seen, and those as expected (dark before and after, saturated during).
  std::size_t before = 0, dark_before = 0, during = 0, saturated = 0, after = 0, dark_after = 0;
  for (std::size_t i = 0; i < harness().image_stamps.size(); ++i) {
    const double t = harness().image_stamps[i] - first;
    const double mean = harness().image_means[i];
    if (t < 0.4) {
      ++before;
      dark_before += mean < 12.0;
    } else if (t > 0.6 && t < 1.4) {
      ++during;
      saturated += mean == 255.0;
    } else if (t > 1.6) {
      ++after;
      dark_after += mean < 12.0;
    }
  }
  CHECK(before >= 3);
  CHECK(dark_before == before);
  CHECK(during >= 5);
  CHECK(saturated == during);
  CHECK(after >= 5);
  CHECK(dark_after == after);
}

TEST_CASE("sim/gimbal_rig rejects bad parameters naming them", "[sim_gimbal_component]") {
  const core::DeploymentCheckReport report = core::check_deployment(core::parse_deployment(
      deployment_yaml(52, "marker: {id: 60}, gimbal: {tilt_min_rad: 1.0, tilt_max_rad: 0.5}, "
                          "camera: {fx: -3}, uav: {half_extents_m: [0.2, 0.2]}"),
      "rig.yaml"));
  REQUIRE_FALSE(report.ok());
  const std::string text = report.brief_report();
  INFO(text);
  CHECK_THAT(text, Catch::Contains("camera.fx"));
  CHECK_THAT(text, Catch::Contains("uav.half_extents_m"));

  const core::DeploymentCheckReport second = core::check_deployment(core::parse_deployment(
      deployment_yaml(52, "marker: {id: 60, dictionary: DICT_4X4_50}"), "rig.yaml"));
  REQUIRE_FALSE(second.ok());
  CHECK_THAT(second.brief_report(), Catch::Contains("marker.id 60 is outside DICT_4X4_50"));

  const core::DeploymentCheckReport third = core::check_deployment(core::parse_deployment(
      deployment_yaml(52, "marker: {dictionary: DICT_9X9_1}"), "rig.yaml"));
  REQUIRE_FALSE(third.ok());
  CHECK_THAT(third.brief_report(), Catch::Contains("marker.dictionary"));
}

}  // namespace
}  // namespace flisp::sim::test

FLISP_REGISTER_COMPONENT("test/rig_feeder", flisp::sim::test::Feeder,
                         "publishes the poses and commands a sim/gimbal_rig test sets")
FLISP_REGISTER_COMPONENT("test/rig_sink", flisp::sim::test::Sink,
                         "keeps sim/gimbal_rig's states, images and clouds")

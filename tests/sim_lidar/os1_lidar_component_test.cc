// sim/os1_lidar hosted by the framework in one process: a feeder publishes the
// vehicle's ground truth, a sink keeps the clouds. Also the LEGACY packet
// stream received on a loopback UDP port. DDS domains 40-43.
#include <catch2/catch.hpp>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <condition_variable>
#include <fstream>
#include <map>
#include <mutex>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "core/component.h"
#include "core/component_registry.h"
#include "core/deployment.h"
#include "core/errors.h"
#include "core/runtime/process.h"
#include "flisp/msg/geometry.h"
#include "flisp/msg/point_cloud.h"
#include "tests/sim_lidar/cloud_reading.h"

namespace flisp::sim::test {
namespace {

using namespace std::chrono_literals;

// What the sink received, for the test thread.
struct Received {
  std::mutex mutex;
  std::condition_variable changed;
  std::vector<core::MessagePtr<msg::PointCloud>> clouds;
};
Received& received() {
  static Received r;
  return r;
}

// The vehicle on the floor centreline at station 50, driving on at 1 m/s.
class PoseFeeder : public core::Component {
 public:
  explicit PoseFeeder(core::ComponentContext& context) : Component(context) {
    pose_ = declare_output<msg::Odometry>("pose");
    uav_ = declare_output<msg::Odometry>("uav");
    declare_timer("tick", 0.02, [this] {
      msg::Odometry uav;  // hovering 5.7 m ahead of the LiDAR, at its height
      uav.header().stamp(core::to_msg_time(clock().now()));
      uav.pose().position().x(56.0);
      uav.pose().position().z(1.1);
      uav.pose().orientation().w(1.0);
      uav_.publish(uav);
      msg::Odometry odometry;
      odometry.header().stamp(core::to_msg_time(clock().now()));
      odometry.header().frame_id("world");
      odometry.child_frame_id("base_link");
      odometry.pose().position().x(50.0);
      odometry.pose().orientation().w(1.0);
      odometry.twist().linear().x(1.0);
      pose_.publish(odometry);
    });
  }

 private:
  core::Output<msg::Odometry> pose_;
  core::Output<msg::Odometry> uav_;
};

class CloudSink : public core::Component {
 public:
  explicit CloudSink(core::ComponentContext& context) : Component(context) {
    declare_input<msg::PointCloud>(
        "cloud",
        [](const core::MessagePtr<msg::PointCloud>& cloud) {
          std::lock_guard<std::mutex> lock(received().mutex);
          received().clouds.push_back(cloud);
          received().changed.notify_all();
        },
        core::QoS{core::Reliability::kReliable, core::Durability::kVolatile, 8,
                  core::WhenBusy::kQueue});
  }
};

std::string world_file() {
  static const std::string path = [] {
    const std::string file = "/tmp/flisp_sim_lidar_test_world_" + std::to_string(::getpid()) + ".yaml";
    std::ofstream out(file);
    out << "name: lidar_test\n"
           "section: {shape: circular, diameter_m: 13}\n"
           "segments:\n"
           "  - {type: straight, length_m: 300}\n";
    return file;
  }();
  return path;
}

std::string deployment_yaml(int domain_id, const std::string& lidar_params,
                            const std::string& world = world_file(), bool with_uav = false) {
  return "name: os1_lidar_test\n"
         "domain_id: " + std::to_string(domain_id) + "\n"
         "transport: {interfaces: [127.0.0.1]}\n"
         "processes:\n"
         "  - name: only\n"
         "    components:\n"
         "      - {name: feeder, type: test/os1_pose_feeder, remap: {pose: ugv/ground_truth, uav: " +
         (with_uav ? "uav/ground_truth" : "unused/uav") + "}}\n"
         "      - name: lidar\n"
         "        type: sim/os1_lidar\n"
         "        params: {world: " + world + (lidar_params.empty() ? "" : ", ") +
         lidar_params + "}\n"
         "        remap: {pose: ugv/ground_truth, uav_pose: uav/ground_truth, cloud: lidar/points}\n"
         "      - {name: sink, type: test/os1_cloud_sink, remap: {cloud: lidar/points}}\n";
}

class Running {
 public:
  Running(int domain_id, const std::string& lidar_params, bool with_uav = false)
      : deployment_(core::parse_deployment(
            deployment_yaml(domain_id, lidar_params, world_file(), with_uav), "lidar.yaml")),
        process_(deployment_, "only") {
    std::lock_guard<std::mutex> lock(received().mutex);
    received().clouds.clear();
    process_.start();
  }
  ~Running() { process_.stop(); }

 private:
  core::Deployment deployment_;
  core::runtime::Process process_;
};

std::vector<core::MessagePtr<msg::PointCloud>> wait_for_clouds(std::size_t n, std::chrono::seconds timeout) {
  std::unique_lock<std::mutex> lock(received().mutex);
  received().changed.wait_for(lock, timeout, [n] { return received().clouds.size() >= n; });
  return received().clouds;
}

// Returns of a cloud where the UAV of the feeder would be seen: 5-5.8 m straight ahead.
int uav_returns(const msg::PointCloud& cloud) {
  int n = 0;
  for (uint32_t row = 0; row < cloud.height(); ++row) {
    for (uint32_t col = 0; col < cloud.width(); ++col) {
      const float x = field_at<float>(cloud, row, col, "x");
      n += x > 5.0f && x < 5.8f && std::abs(field_at<float>(cloud, row, col, "y")) < 0.35f &&
           std::abs(field_at<float>(cloud, row, col, "z")) < 0.2f;
    }
  }
  return n;
}

TEST_CASE("sim/os1_lidar publishes organized OS1-64 clouds at its rate", "[sim_lidar_component]") {
  Running running(40, "rate_hz: 20, dropout: {probability: 0.0}");
  const auto clouds = wait_for_clouds(12, 10s);
  REQUIRE(clouds.size() >= 12);
  // Stamps on the 20 Hz sweep grid whatever the timer's jitter; a loaded machine
  // may skip a sweep (a multiple of 0.05 s), but not every one.
  int one_sweep_apart = 0;
  for (std::size_t i = 1; i < clouds.size(); ++i) {
    const core::TimeNs dt_ns = core::from_msg_time(clouds[i]->header().stamp()) -
                               core::from_msg_time(clouds[i - 1]->header().stamp());
    CHECK(dt_ns > 0);
    CHECK(dt_ns % 50'000'000 == 0);
    one_sweep_apart += dt_ns == 50'000'000;
    CHECK(clouds[i]->header().seq() == clouds[i - 1]->header().seq() + 1);
  }
  CHECK(one_sweep_apart > 0);
  const msg::PointCloud& cloud = *clouds.back();
  CHECK(cloud.header().frame_id() == "os_lidar");
  CHECK(cloud.height() == 64);
  CHECK(cloud.width() == 1024);
  CHECK(cloud.point_step() == 48);
  CHECK(cloud.data().size() == 48u * 64 * 1024);
  std::vector<std::string> names;
  for (const auto& f : cloud.fields()) names.push_back(f.name().to_string());
  CHECK(names == std::vector<std::string>{"x", "y", "z", "intensity", "t", "reflectivity", "ring",
                                          "ambient", "range"});
  // Inside a 13 m tunnel from 1.1 m above the floor: ranges between the floor and the far wall.
  int valid = 0;
  for (uint32_t row = 0; row < 64; ++row) {
    for (uint32_t col = 0; col < 1024; ++col) {
      const uint32_t range = field_at<uint32_t>(cloud, row, col, "range");
      if (range == 0) continue;
      ++valid;
      REQUIRE(range >= 800);
      REQUIRE(range <= 120000);
      REQUIRE(field_at<uint32_t>(cloud, row, col, "t") < 50'000'000u);
    }
  }
  CHECK(valid > 50000);
  CHECK(uav_returns(cloud) == 0);  // no uav_pose connected
}

TEST_CASE("sim/os1_lidar sees the UAV of uav_pose as a box", "[sim_lidar_component]") {
  Running running(43, "", true);
  const auto clouds = wait_for_clouds(3, 10s);
  REQUIRE(clouds.size() >= 3);
  CHECK(uav_returns(*clouds.back()) > 20);
}

TEST_CASE("sim/os1_lidar refuses modes the OS1 does not have, naming the parameter",
          "[sim_lidar_component]") {
  auto config_error = [](int domain, const std::string& params,
                         const std::string& world = world_file()) {
    try {
      const core::Deployment deployment =
          core::parse_deployment(deployment_yaml(domain, params, world), "l.yaml");
      core::runtime::Process process(deployment, "only");
    } catch (const core::ConfigError& error) {
      return std::string(error.what());
    }
    return std::string("no error");
  };
  CHECK_THAT(config_error(41, "columns: 2048, rate_hz: 20"),
             Catch::Contains("columns 2048 at rate_hz 20 is no OS1 mode"));
  CHECK_THAT(config_error(41, "columns: 1000"), Catch::Contains("columns 1000 is not one of 512, 1024, 2048"));
  CHECK_THAT(config_error(41, "rate_hz: 15"), Catch::Contains("rate_hz must be 10 or 20"));
  CHECK_THAT(config_error(41, "blind_spot: {half_extents_m: [0.6, 0.4]}"),
             Catch::Contains("blind_spot.half_extents_m"));
  CHECK_THAT(config_error(41, "mount: {z_m: 0.5}"), Catch::Contains("inside the vehicle's body box"));
  const std::string missing = config_error(41, "", "/nonexistent/world.yaml");
  CHECK_THAT(missing, Catch::Contains("parameter 'world'"));
}

// A UDP socket on a free loopback port with room for a few sweeps.
class UdpReceiver {
 public:
  UdpReceiver() {
    socket_ = ::socket(AF_INET, SOCK_DGRAM, 0);
    REQUIRE(socket_ >= 0);
    int buffer = 4 << 20;
    ::setsockopt(socket_, SOL_SOCKET, SO_RCVBUF, &buffer, sizeof buffer);
    timeval timeout{0, 200000};
    ::setsockopt(socket_, SOL_SOCKET, SO_RCVTIMEO, &timeout, sizeof timeout);
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    REQUIRE(::bind(socket_, reinterpret_cast<sockaddr*>(&address), sizeof address) == 0);
    socklen_t size = sizeof address;
    ::getsockname(socket_, reinterpret_cast<sockaddr*>(&address), &size);
    port_ = ntohs(address.sin_port);
  }
  ~UdpReceiver() { ::close(socket_); }
  uint16_t port() const { return port_; }
  /// One datagram, or empty after the timeout.
  std::vector<uint8_t> receive() {
    std::vector<uint8_t> buffer(65536);
    const ssize_t n = ::recv(socket_, buffer.data(), buffer.size(), 0);
    buffer.resize(n > 0 ? static_cast<std::size_t>(n) : 0);
    return buffer;
  }

 private:
  int socket_ = -1;
  uint16_t port_ = 0;
};

TEST_CASE("sim/os1_lidar sends the LEGACY packet stream to its UDP port", "[sim_lidar_component]") {
  UdpReceiver receiver;
  Running running(42, "udp: {enabled: true, lidar_port: " + std::to_string(receiver.port()) + "}");
  // frame id -> measurement ids seen, and the valid pixels.
  std::map<uint16_t, std::set<uint16_t>> frames;
  std::map<uint16_t, int> valid_pixels;
  std::size_t datagrams = 0;
  const auto deadline = std::chrono::steady_clock::now() + 10s;
  while (std::chrono::steady_clock::now() < deadline && frames.size() < 4) {
    const std::vector<uint8_t> packet = receiver.receive();
    if (packet.empty()) continue;
    ++datagrams;
    REQUIRE(packet.size() == 12608u);
    for (const DecodedColumn& column : decode_legacy_packet(packet.data(), packet.size())) {
      CHECK(column.status == 0xFFFFFFFFu);
      CHECK(column.encoder == column.measurement_id * 88u);
      frames[column.frame_id].insert(column.measurement_id);
      for (int b = 0; b < 64; ++b) {
        if (column.range_mm[b] == 0) continue;
        ++valid_pixels[column.frame_id];
        CHECK(column.range_mm[b] >= 800);
        CHECK(column.range_mm[b] <= 120000);
      }
    }
  }
  REQUIRE(frames.size() >= 3);
  // Every frame but the last (still arriving) complete: 1024 measurements, paced over the sweep.
  auto it = frames.begin();
  for (std::size_t i = 0; i + 1 < frames.size(); ++i, ++it) {
    INFO("frame " << it->first);
    CHECK(it->second.size() == 1024);
    CHECK(valid_pixels[it->first] > 50000);
  }
  CHECK(datagrams >= 128);
}

}  // namespace
}  // namespace flisp::sim::test

FLISP_REGISTER_COMPONENT("test/os1_pose_feeder", flisp::sim::test::PoseFeeder,
                         "publishes a vehicle's ground truth driving along the tunnel")
FLISP_REGISTER_COMPONENT("test/os1_cloud_sink", flisp::sim::test::CloudSink,
                         "keeps the clouds it receives")

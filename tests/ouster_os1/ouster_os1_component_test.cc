// ouster/os1 hosted by the framework, end to end: sim/os1_lidar sends its
// LEGACY packets over loopback UDP to the driver in the same deployment; the
// driver's clouds must equal the simulator's own clouds of the same sweeps.
// Also a capture replayed by the component, and its configuration errors.
// DDS domains 223-226.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "core/component.h"
#include "core/component_registry.h"
#include "core/deployment.h"
#include "core/errors.h"
#include "core/runtime/process.h"
#include "flisp/msg/geometry.h"
#include "flisp/msg/imu.h"
#include "flisp/msg/point_cloud.h"
#include "tests/ouster_os1/cloud_match.h"
#include "tests/ouster_os1/sim_scans.h"

namespace flisp::ouster::test {
namespace {

using namespace std::chrono_literals;

struct Received {
  std::mutex mutex;
  std::condition_variable changed;
  std::map<std::string, std::vector<core::MessagePtr<msg::PointCloud>>> clouds;  // by sink name
  std::vector<core::MessagePtr<msg::Imu>> imus;
};
Received& received() {
  static Received r;
  return r;
}

class PoseFeeder : public core::Component {
 public:
  explicit PoseFeeder(core::ComponentContext& context) : Component(context) {
    pose_ = declare_output<msg::Odometry>("pose");
    declare_timer("tick", 0.02, [this] {
      msg::Odometry odometry;
      odometry.header().stamp(core::to_msg_time(clock().now()));
      odometry.pose().position().x(50.0);
      odometry.pose().orientation().w(1.0);
      pose_.publish(odometry);
    });
  }

 private:
  core::Output<msg::Odometry> pose_;
};

class CloudSink : public core::Component {
 public:
  explicit CloudSink(core::ComponentContext& context) : Component(context) {
    declare_input<msg::PointCloud>(
        "cloud",
        [this](const core::MessagePtr<msg::PointCloud>& cloud) {
          std::lock_guard<std::mutex> lock(received().mutex);
          received().clouds[name()].push_back(cloud);
          received().changed.notify_all();
        },
        core::QoS{core::Reliability::kReliable, core::Durability::kVolatile, 16,
                  core::WhenBusy::kQueue});
  }
};

class ImuSink : public core::Component {
 public:
  explicit ImuSink(core::ComponentContext& context) : Component(context) {
    declare_input<msg::Imu>(
        "imu",
        [](const core::MessagePtr<msg::Imu>& imu) {
          std::lock_guard<std::mutex> lock(received().mutex);
          received().imus.push_back(imu);
          received().changed.notify_all();
        },
        core::QoS{core::Reliability::kReliable, core::Durability::kVolatile, 16,
                  core::WhenBusy::kQueue});
  }
};

std::string world_file() {
  static const std::string path = [] {
    const std::string file = "/tmp/flisp_ouster_test_world_" + std::to_string(::getpid()) + ".yaml";
    std::ofstream(file) << "name: ouster_test\n"
                           "section: {shape: circular, diameter_m: 13}\n"
                           "segments:\n"
                           "  - {type: straight, length_m: 300}\n";
    return file;
  }();
  return path;
}

core::Deployment deployment(int domain, const std::string& body) {
  return core::parse_deployment(
      "name: ouster_test\n"
      "domain_id: " +
          std::to_string(domain) +
          "\n"
          "transport: {interfaces: [127.0.0.1]}\n"
          "processes:\n"
          "  - name: only\n"
          "    components:\n" +
          body,
      "ouster_test.yaml");
}

core::TimeNs system_now() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

std::size_t count(const std::string& sink) { return received().clouds[sink].size(); }

TEST_CASE("ouster/os1 turns the simulator's UDP stream into the simulator's clouds",
          "[ouster_os1_component]") {
  const int port = 47602;
  const core::Deployment d = deployment(
      223,
      "      - {name: feeder, type: test/ouster_pose_feeder, remap: {pose: ugv/ground_truth}}\n"
      "      - name: lidar\n"
      "        type: sim/os1_lidar\n"
      "        params: {world: " +
          world_file() +
          ", columns: 1024, udp: {enabled: true, lidar_port: " + std::to_string(port) +
          "}}\n"
          "        remap: {pose: ugv/ground_truth, uav_pose: unused/uav, cloud: sim/points}\n"
          "      - name: driver\n"
          "        type: ouster/os1\n"
          "        params: {udp: {bind_address: 127.0.0.1, lidar_port: " +
          std::to_string(port) +
          ", imu_port: 0}}\n"
          "        remap: {cloud: os/points, imu: os/imu}\n"
          "      - {name: sim_sink, type: test/ouster_cloud_sink, remap: {cloud: sim/points}}\n"
          "      - {name: driver_sink, type: test/ouster_cloud_sink, remap: {cloud: os/points}}\n");
  {
    std::lock_guard<std::mutex> lock(received().mutex);
    received().clouds.clear();
  }
  core::runtime::Process process(d, "only");
  process.start();
  {
    std::unique_lock<std::mutex> lock(received().mutex);
    received().changed.wait_for(lock, 20s, [] { return count("driver_sink") >= 5; });
  }
  process.stop();
  std::lock_guard<std::mutex> lock(received().mutex);
  const auto& sim_clouds = received().clouds["sim_sink"];
  const auto& driver_clouds = received().clouds["driver_sink"];
  REQUIRE(driver_clouds.size() >= 5);
  std::map<int64_t, core::MessagePtr<msg::PointCloud>> sim_by_stamp;
  for (const auto& c : sim_clouds) sim_by_stamp[core::from_msg_time(c->header().stamp())] = c;
  int matched = 0, complete = 0;
  for (const auto& cloud : driver_clouds) {
    const auto found = sim_by_stamp.find(core::from_msg_time(cloud->header().stamp()));
    REQUIRE(found != sim_by_stamp.end());
    CHECK(cloud->header().frame_id() == "os_lidar");
    // Loopback may drop a packet under load: the frame is then published with
    // those columns empty; all the others must be the simulator's cloud.
    const std::string difference = cloud_difference(*cloud, *found->second, 1e-4f);
    if (difference.empty()) ++complete;
    if (!difference.empty()) WARN("cloud " << cloud->header().seq() << ": " << difference);
    ++matched;
  }
  CHECK(matched == static_cast<int>(driver_clouds.size()));
  CHECK(complete >= static_cast<int>(driver_clouds.size()) - 1);
  for (std::size_t i = 1; i < driver_clouds.size(); ++i) {
    CHECK(driver_clouds[i]->header().seq() == driver_clouds[i - 1]->header().seq() + 1);
  }
}

// A capture of (port, payload) datagrams written by the independent writer
// (write_pcap.py, as in pcap_test.cc); returns its path without ".pcap".
std::string write_capture(const std::vector<std::pair<uint16_t, std::vector<uint8_t>>>& datagrams) {
  const std::string input = "/tmp/flisp_ouster_component_" + std::to_string(::getpid());
  {
    std::ofstream out(input + ".in", std::ios::binary);
    for (const auto& [port, packet] : datagrams) {
      const uint32_t length = static_cast<uint32_t>(packet.size());
      out.write(reinterpret_cast<const char*>(&port), 2);
      out.write(reinterpret_cast<const char*>(&length), 4);
      out.write(reinterpret_cast<const char*>(packet.data()), length);
    }
  }
  const char* source = std::getenv("FLISP_SOURCE_DIR");
  const std::string command = std::string("/usr/bin/python3 ") + (source ? source : ".") +
                              "/tests/ouster_os1/write_pcap.py " + input + ".in " + input +
                              ".pcap le us ethernet 1500";
  REQUIRE(std::system(command.c_str()) == 0);
  std::remove((input + ".in").c_str());
  return input;
}

TEST_CASE("ouster/os1 replays a capture and ends its process at the end",
          "[ouster_os1_component]") {
  std::vector<std::pair<uint16_t, std::vector<uint8_t>>> datagrams;
  for (uint64_t frame = 0; frame < 2; ++frame) {
    for (auto& packet :
         sim_packets(sim_scan(512, frame + 1, 1'000'000'000 + frame * 100'000'000))) {
      datagrams.emplace_back(7502, std::move(packet));
    }
  }
  const std::string input = write_capture(datagrams);
  const core::Deployment d = deployment(
      224,
      // Sinks first: components start in order, and the replay begins at once.
      "      - {name: driver_sink, type: test/ouster_cloud_sink, remap: {cloud: os/points}}\n"
      "      - name: driver\n"
      "        type: ouster/os1\n"
      "        params: {columns: 512, pcap: {file: " +
          input +
          ".pcap, rate: 0, shutdown_at_end: true}}\n"
          "        remap: {cloud: os/points, imu: os/imu}\n");
  {
    std::lock_guard<std::mutex> lock(received().mutex);
    received().clouds.clear();
  }
  core::runtime::Process process(d, "only");
  process.start();
  {
    std::unique_lock<std::mutex> lock(received().mutex);
    received().changed.wait_for(lock, 10s, [] { return count("driver_sink") >= 2; });
  }
  process.stop();
  std::lock_guard<std::mutex> lock(received().mutex);
  const auto& clouds = received().clouds["driver_sink"];
  REQUIRE(clouds.size() == 2);
  CHECK(core::from_msg_time(clouds[0]->header().stamp()) == 1'000'000'000);
  CHECK(core::from_msg_time(clouds[1]->header().stamp()) == 1'100'000'000);
  CHECK(clouds[0]->width() == 512);
  CHECK(valid_points(*clouds[1]) > 512 * 64 / 2);
  std::remove((input + ".pcap").c_str());
}

TEST_CASE("ouster/os1 publishes IMU samples in SI units and host stamps on request",
          "[ouster_os1_component]") {
  std::vector<std::pair<uint16_t, std::vector<uint8_t>>> datagrams;
  auto packets = sim_packets(sim_scan(512, 1, 5'000'000'000));
  packets.erase(packets.begin() + 3);  // one lost packet
  for (auto& packet : packets) datagrams.emplace_back(7502, std::move(packet));
  datagrams.emplace(datagrams.begin() + 5, 7502, std::vector<uint8_t>(100, 0));  // a bad one
  std::vector<uint8_t> imu(48, 0);
  const uint64_t stamps[3] = {5'000'000'000, 5'000'000'100, 5'000'000'200};
  const float values[6] = {0.0f, 0.0f, 1.0f, 0.0f, 0.0f, 90.0f};
  std::memcpy(imu.data(), stamps, sizeof stamps);
  std::memcpy(imu.data() + 24, values, sizeof values);
  datagrams.emplace(datagrams.begin() + 2, 7503, imu);
  datagrams.emplace(datagrams.begin() + 3, 7503,
                    std::vector<uint8_t>(47, 0));  // too short: refused
  const std::string input = write_capture(datagrams);
  const core::Deployment d = deployment(
      226,
      "      - {name: driver_sink, type: test/ouster_cloud_sink, remap: {cloud: os/points}}\n"
      "      - {name: imu_sink, type: test/ouster_imu_sink, remap: {imu: os/imu}}\n"
      "      - name: driver\n"
      "        type: ouster/os1\n"
      "        params: {columns: 512, stamp: host, imu_frame_id: os_imu, pcap: {file: " +
          input +
          ".pcap, rate: 0}}\n"
          "        remap: {cloud: os/points, imu: os/imu}\n");
  {
    std::lock_guard<std::mutex> lock(received().mutex);
    received().clouds.clear();
    received().imus.clear();
  }
  const core::TimeNs before = system_now();
  core::runtime::Process process(d, "only");
  process.start();
  {
    std::unique_lock<std::mutex> lock(received().mutex);
    received().changed.wait_for(
        lock, 10s, [] { return count("driver_sink") >= 1 && !received().imus.empty(); });
  }
  process.stop();
  std::lock_guard<std::mutex> lock(received().mutex);
  REQUIRE(received().imus.size() == 1);
  const msg::Imu& sample = *received().imus[0];
  CHECK(sample.header().frame_id() == "os_imu");
  CHECK(sample.linear_acceleration().z() == Approx(9.80665));
  CHECK(sample.angular_velocity().z() == Approx(M_PI / 2));
  CHECK(sample.orientation_covariance()[0] == -1.0);
  const auto& clouds = received().clouds["driver_sink"];
  REQUIRE(clouds.size() == 1);
  // Host stamps: the receive time, not the capture's 5 s after boot.
  const core::TimeNs stamp = core::from_msg_time(clouds[0]->header().stamp());
  CHECK(stamp > before - 1'000'000'000);
  CHECK(stamp < system_now());
  CHECK(core::from_msg_time(sample.header().stamp()) > before - 1'000'000'000);
  CHECK(valid_points(*clouds[0]) < 512 * 64 - 16 * 64);  // the lost packet's columns are NaN
  std::remove((input + ".pcap").c_str());
}

TEST_CASE("ouster/os1 refuses what it cannot open, naming the parameter",
          "[ouster_os1_component]") {
  auto config_error = [](const std::string& params) {
    try {
      const core::Deployment d =
          deployment(225, "      - {name: driver, type: ouster/os1, params: {" + params + "}}\n");
      core::runtime::Process process(d, "only");
    } catch (const core::ConfigError& error) {
      return std::string(error.what());
    }
    return std::string("no error");
  };
  CHECK_THAT(config_error("pcap: {file: /nonexistent.pcap}"),
             Catch::Contains("pcap.file: /nonexistent.pcap: byte 0: cannot open the capture file"));
  CHECK_THAT(config_error("udp: {bind_address: not-an-address}"),
             Catch::Contains("bind address 'not-an-address' is not an IPv4 address"));
  CHECK_THAT(config_error("columns: 1000"),
             Catch::Contains("columns 1000 is not one of 512, 1024, 2048"));
  CHECK_THAT(config_error("udp: {imu_port: 7502}"),
             Catch::Contains("udp.imu_port equals udp.lidar_port"));
  CHECK_THAT(config_error("stamp: gps"), Catch::Contains("stamp"));
}

}  // namespace
}  // namespace flisp::ouster::test

FLISP_REGISTER_COMPONENT("test/ouster_pose_feeder", flisp::ouster::test::PoseFeeder,
                         "publishes a vehicle's ground truth standing in the tunnel")
FLISP_REGISTER_COMPONENT("test/ouster_imu_sink", flisp::ouster::test::ImuSink,
                         "keeps the IMU samples it receives")
FLISP_REGISTER_COMPONENT("test/ouster_cloud_sink", flisp::ouster::test::CloudSink,
                         "keeps the clouds it receives, by sink name")

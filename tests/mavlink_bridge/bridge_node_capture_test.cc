// What uav/mavlink_bridge's library puts on the wire, read by an independent
// implementation: the bridge sends to a plain UDP socket on 127.0.0.1 (its
// datagrams captured as they arrive), the capture goes to a file, and the npm
// package node-mavlink (tests/node/check_mavlink.mjs decode) decodes it; every
// field of every frame must equal our parser's reading, and the setpoints,
// DO_SET_MODE, ARM and the HEARTBEAT must say what PX4 expects. Fails, not
// skips, when tests/node/node_modules/node-mavlink is missing.
#include <catch2/catch.hpp>

#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "components/mavlink/mavlink_parser.h"
#include "components/mavlink/mavlink_px4.h"
#include "components/mavlink_bridge/mavlink_bridge.h"
#include "components/mavlink_bridge/mavlink_mode_flags.h"
#include "components/mavlink_bridge/mavlink_udp_link.h"
#include "tests/mavlink/mavlink_fields.h"
#include "tests/support/child_process.h"

namespace flisp::mavlink_bridge::test {
namespace {

using namespace std::chrono_literals;
using flisp::mavlink::test::Fields;

// A UDP socket on 127.0.0.1 that keeps every datagram's bytes.
class Capture {
 public:
  Capture() {
    fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK, 0);
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    REQUIRE(::bind(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) == 0);
    socklen_t size = sizeof addr;
    ::getsockname(fd_, reinterpret_cast<sockaddr*>(&addr), &size);
    port_ = ntohs(addr.sin_port);
  }
  ~Capture() { ::close(fd_); }
  void drain() {
    std::uint8_t buffer[65536];
    for (ssize_t n; (n = ::recv(fd_, buffer, sizeof buffer, 0)) > 0;) {
      bytes.insert(bytes.end(), buffer, buffer + n);
      ++datagrams;
    }
  }
  std::uint16_t port() const { return port_; }
  std::vector<std::uint8_t> bytes;
  std::size_t datagrams = 0;

 private:
  int fd_ = -1;
  std::uint16_t port_ = 0;
};

std::vector<std::string> node_decode(const std::string& file) {
  const std::string node_dir = flisp::test::source_path("tests/node");
  if (!std::filesystem::is_directory(node_dir + "/node_modules/node-mavlink")) {
    FAIL("the independent MAVLink implementation is not installed: run `npm ci --prefix tests/node` in the source tree");
  }
  flisp::test::ChildProcess node({"/usr/bin/node", node_dir + "/check_mavlink.mjs", "decode", file});
  const int status = node.wait_exit(60s);
  INFO("node check_mavlink.mjs decode printed:\n" << node.output());
  REQUIRE(status == 0);
  std::vector<std::string> lines;
  std::istringstream in(node.output());
  for (std::string line; std::getline(in, line);) {
    if (!line.empty()) lines.push_back(line);
  }
  return lines;
}

std::string float_bits(float v) {
  std::uint32_t bits;
  std::memcpy(&bits, &v, sizeof bits);
  char text[16];
  std::snprintf(text, sizeof text, "0x%08x", bits);
  return text;
}

TEST_CASE("node-mavlink decodes the bridge's frames captured from a real socket", "[mavlink_bridge]") {
  Capture capture;
  BridgeParams params;
  params.safety.use_cloud = false;
  double t = 50.0;
  MavlinkBridge bridge(params, t);
  mavlink::UdpLink link("127.0.0.1", 0, mavlink::UdpPeer{"127.0.0.1", capture.port()}, [](const mavlink::Frame&) {});
  // The vehicle, heard without a socket: its HEARTBEAT goes straight to the bridge.
  mavlink::Sender vehicle{1, 1, 0};
  mavlink::Heartbeat hb;
  hb.type = mavlink::kMavTypeQuadrotor;
  hb.autopilot = mavlink::kMavAutopilotPx4;
  hb.base_mode = mavlink::kModeFlagCustomModeEnabled;
  hb.custom_mode = 0x3040000;
  mavlink::Parser to_bridge([&](const mavlink::Frame& f) { bridge.handle(f, t); });
  to_bridge.feed(mavlink::encode_message(vehicle, hb));
  mavlink::Sender other_vehicle{2, 1, 0};  // not ours: counted, not used
  to_bridge.feed(mavlink::encode_message(other_vehicle, hb));
  // Inputs that pass the gate: 0.4 m/s forward, 0.2 m/s left, 0.1 m/s up, yaw rate 0.3 rad/s left.
  SafetyInputs& in = bridge.inputs();
  link.send(bridge.heartbeat());
  for (int i = 0; i < 30; ++i, t += 0.05) {  // 1.5 s at 20 Hz: the DO_SET_MODE comes after 1 s
    in.setpoint = SetpointInput{t, {0.4, 0.2, 0.1}, 0.3, false, ""};
    in.track = TrackInput{t, TrackState::kTracking, 0.0};
    PoseInput pose;
    pose.stamp_s = t;
    pose.position = {0.0, 0.0, 3.5};
    in.uav_pose = pose;
    in.ugv = UgvMotionInput{t, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
    in.path = PathInput{t, PathState::kValid, ""};
    if (i == 25) bridge.operator_order(OperatorOrder::kArm, "test");
    for (const auto& datagram : bridge.stream(t)) link.send(datagram);
    capture.drain();
  }
  capture.drain();
  REQUIRE(capture.datagrams == 1 + 30 + 2);  // HEARTBEAT, 30 setpoints, DO_SET_MODE, ARM
  CHECK(link.stats().datagrams_sent == capture.datagrams);
  CHECK(link.stats().send_errors == 0);
  CHECK(link.peer()->port == capture.port());
  CHECK(bridge.counters().frames_received == 1);  // the vehicle's HEARTBEAT
  CHECK(bridge.counters().frames_ignored == 1);

  const std::string dir = flisp::test::make_temp_dir("mavlink_bridge_capture");
  const std::string file = dir + "/bridge.bin";
  std::ofstream(file, std::ios::binary)
      .write(reinterpret_cast<const char*>(capture.bytes.data()), static_cast<std::streamsize>(capture.bytes.size()));
  std::vector<Fields> ours;
  mavlink::Parser parser([&](const mavlink::Frame& f) { ours.push_back(flisp::mavlink::test::frame_fields(f)); });
  parser.feed(capture.bytes);
  parser.finish();
  const std::vector<std::string> lines = node_decode(file);
  REQUIRE(lines.size() == ours.size());  // no CRC_ERROR, no UNKNOWN
  std::size_t setpoints = 0, heartbeats = 0, commands = 0;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    INFO("frame " << i << ": " << lines[i]);
    const Fields theirs = flisp::mavlink::test::parse_fields_line(lines[i]);
    for (const auto& [field, value] : theirs) {
      INFO("field " << field);
      REQUIRE(ours[i].count(field) == 1);
      CHECK(ours[i].at(field) == value);
    }
    CHECK(theirs.at("sysid") == "1");
    CHECK(theirs.at("compid") == "191");
    CHECK(theirs.at("seq") == std::to_string(i));
    const std::string& name = theirs.at("name");
    if (name == "HEARTBEAT") {
      ++heartbeats;
      CHECK(theirs.at("type") == "18");
      CHECK(theirs.at("autopilot") == "8");
    } else if (name == "SET_POSITION_TARGET_LOCAL_NED") {
      ++setpoints;
      CHECK(theirs.at("coordinate_frame") == "8");  // MAV_FRAME_BODY_NED
      CHECK(theirs.at("type_mask") == "1479");
      CHECK(theirs.at("target_system") == "1");
      CHECK(theirs.at("target_component") == "1");
      if (setpoints == 30) {  // ramped up by then: FLU (0.4, 0.2, 0.1, 0.3) as FRD
        CHECK(theirs.at("vx") == float_bits(0.4f));
        CHECK(theirs.at("vy") == float_bits(-0.2f));
        CHECK(theirs.at("vz") == float_bits(-0.1f));
        CHECK(theirs.at("yaw_rate") == float_bits(-0.3f));
      }
    } else if (name == "COMMAND_LONG") {
      ++commands;
      CHECK(theirs.at("command") == (commands == 1 ? "176" : "400"));
      CHECK(theirs.at("param1") == float_bits(1.0f));
      if (commands == 1) CHECK(theirs.at("param2") == float_bits(6.0f));
    }
  }
  CHECK(heartbeats == 1);
  CHECK(setpoints == 30);
  CHECK(commands == 2);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace flisp::mavlink_bridge::test

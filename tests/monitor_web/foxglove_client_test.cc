// The Foxglove endpoint against Foxglove's own client: three instances of
// tests/monitor_web/check_foxglove.mjs (@foxglove/ws-protocol, protobufjs,
// ws; pinned in tests/node) at once connect to the real server, subscribe to
// PointCloud, PosesInFrame, FrameTransform, SceneUpdate and Log channels, and decode the
// messages from the advertised descriptors; every decoded field must be what
// we sent. Fails, not skips, when tests/node/node_modules is missing.
#include <catch2/catch.hpp>

#include <atomic>
#include <filesystem>
#include <memory>
#include <thread>

#include "components/monitor_web/base64.h"
#include "components/monitor_web/foxglove_convert.h"
#include "components/monitor_web/foxglove_server.h"
#include "components/monitor_web/web_server.h"
#include "components/point_cloud_utils/point_cloud_fields.h"
#include "core/json_reader.h"
#include "tests/support/child_process.h"

using namespace flisp;
using namespace flisp::monitor_web;
using namespace std::chrono_literals;

namespace {

std::string node_dir() {
  const std::string dir = flisp::test::source_path("tests/node");
  for (const char* package : {"@foxglove/ws-protocol", "protobufjs", "ws"}) {
    if (!std::filesystem::is_directory(dir + "/node_modules/" + package)) {
      FAIL("the independent Foxglove client is not installed (" << package
                                                                << "): run `npm ci --prefix tests/node` in the source tree");
    }
  }
  return dir;
}

msg::PointCloud sample_cloud() {
  msg::PointCloud cloud = cloud::make_xyzi_cloud(2, 3);
  for (uint32_t r = 0; r < 2; ++r) {
    for (uint32_t c = 0; c < 3; ++c) cloud::set_xyzi(cloud, r, c, 1.0f + c, 2.0f * r, 0.5f, 100.0f + r * 3 + c);
  }
  cloud.header().frame_id("os_lidar");
  cloud.header().stamp().sec(1700000000);
  cloud.header().stamp().nanosec(5);
  return cloud;
}

msg::Path sample_path() {
  msg::Path path;
  path.header().frame_id("odom");
  path.header().stamp().sec(41);
  for (int i = 0; i < 4; ++i) {
    msg::PoseStamped p;
    p.pose().position().x(0.5 * i);
    p.pose().position().y(-1.25);
    p.pose().orientation().w(1.0);
    path.poses().push_back(p);
  }
  return path;
}

msg::Odometry sample_odometry() {
  msg::Odometry odometry;
  odometry.header().frame_id("odom");
  odometry.child_frame_id("ugv/base_link");
  odometry.pose().position().x(3.5);
  odometry.pose().position().z(0.75);
  odometry.pose().orientation().z(0.6);
  odometry.pose().orientation().w(0.8);
  return odometry;
}

msg::UavTrack sample_track() {
  msg::UavTrack track;
  track.header().frame_id("ugv/base_link");
  track.position().x(6.0);
  track.position().z(3.0);
  track.velocity().y(1.0);
  track.state(msg::TRACK_TRACKING);
  return track;
}

msg::LogRecord sample_log() {
  msg::LogRecord record;
  record.level(msg::LOG_WARN);
  record.host("gcs");
  record.process("monitor");
  record.text("UAV link: 3 heartbeats missed");
  return record;
}

void check_decoded(const core::JsonNode& line) {
  const std::string topic = line.at("topic").text;
  const core::JsonNode& m = line.at("message");
  INFO("topic " << topic);
  if (topic == "ugv/points") {
    CHECK(line.at("schemaName").text == "foxglove.PointCloud");
    CHECK(m.at("frame_id").text == "os_lidar");
    CHECK(m.at("timestamp.seconds").text == "1700000000");
    CHECK(m.at("timestamp.nanos").number == 5);
    CHECK(m.at("point_stride").number == 16);
    REQUIRE(m.at("fields").elements.size() == 4);
    CHECK(m.at("fields").elements[3].at("name").text == "intensity");
    CHECK(m.at("fields").elements[3].at("offset").number == 12);
    CHECK(m.at("fields").elements[3].at("type").text == "FLOAT32");
    const msg::PointCloud cloud = sample_cloud();
    CHECK(m.at("data").text ==
          base64_encode(std::string(reinterpret_cast<const char*>(cloud.data().data()), cloud.data().size())));
  } else if (topic == "ugv/path") {
    CHECK(line.at("schemaName").text == "foxglove.PosesInFrame");
    CHECK(m.at("frame_id").text == "odom");
    CHECK(m.at("timestamp.seconds").text == "41");
    REQUIRE(m.at("poses").elements.size() == 4);
    CHECK(m.at("poses").elements[3].at("position.x").number == 1.5);
    CHECK(m.at("poses").elements[3].at("position.y").number == -1.25);
    CHECK(m.at("poses").elements[3].at("orientation.w").number == 1.0);
  } else if (topic == "ugv/odom") {
    CHECK(line.at("schemaName").text == "foxglove.FrameTransform");
    CHECK(m.at("parent_frame_id").text == "odom");
    CHECK(m.at("child_frame_id").text == "ugv/base_link");
    CHECK(m.at("translation.x").number == 3.5);
    CHECK(m.at("translation.z").number == 0.75);
    CHECK(m.at("rotation.z").number == 0.6);
    CHECK(m.at("rotation.w").number == 0.8);
  } else if (topic == "uav/track") {
    CHECK(line.at("schemaName").text == "foxglove.SceneUpdate");
    REQUIRE(m.at("entities").elements.size() == 1);
    const core::JsonNode& e = m.at("entities").elements[0];
    CHECK(e.at("id").text == "uav_track");
    CHECK(e.at("frame_id").text == "ugv/base_link");
    CHECK(e.at("metadata").elements[0].at("value").text == "tracking");
    REQUIRE(e.at("cubes").elements.size() == 1);
    CHECK(e.at("cubes").elements[0].at("pose.position.x").number == 6.0);
    CHECK(e.at("cubes").elements[0].at("size.x").number == kMinTrackBoxM);
    CHECK(e.at("cubes").elements[0].at("color.g").number == 0.8);
    REQUIRE(e.at("lines").elements.size() == 1);
    CHECK(e.at("lines").elements[0].at("type").text == "LINE_STRIP");
    CHECK(e.at("lines").elements[0].at("points").elements[1].at("y").number == 1.0);
  } else if (topic == "flisp/log") {
    CHECK(line.at("schemaName").text == "foxglove.Log");
    CHECK(m.at("level").text == "WARNING");
    CHECK(m.at("message").text == "UAV link: 3 heartbeats missed");
    CHECK(m.at("name").text == "gcs/monitor");
  } else {
    FAIL("unexpected topic");
  }
}

}  // namespace

TEST_CASE("three @foxglove/ws-protocol clients at once decode every channel's protobuf") {
  const std::string node = node_dir();
  WebServerOptions options;
  options.subprotocols = {foxglove::kSubprotocol};
  WebServer server(options);
  foxglove::FoxgloveServer fox(server, "FLISP monitor");
  const std::string schema = base64_encode(foxglove_descriptor_set_bytes());
  const uint32_t points = fox.add_channel({0, "ugv/points", "protobuf", "foxglove.PointCloud", schema, "protobuf"});
  const uint32_t path = fox.add_channel({0, "ugv/path", "protobuf", "foxglove.PosesInFrame", schema, "protobuf"});
  const uint32_t odom = fox.add_channel({0, "ugv/odom", "protobuf", "foxglove.FrameTransform", schema, "protobuf"});
  const uint32_t track = fox.add_channel({0, "uav/track", "protobuf", "foxglove.SceneUpdate", schema, "protobuf"});
  const uint32_t log = fox.add_channel({0, "flisp/log", "protobuf", "foxglove.Log", schema, "protobuf"});
  server.start();

  const std::string cloud = to_foxglove_point_cloud(sample_cloud(), 1000);
  const std::string poses = to_foxglove_poses_in_frame(sample_path());
  const std::string transform = to_foxglove_frame_transform(sample_odometry());
  const std::string record = to_foxglove_log(sample_log());
  const std::string scene = to_foxglove_uav_track(sample_track());
  std::atomic<bool> publishing{true};
  std::thread publisher([&] {
    for (uint64_t t = 1; publishing; ++t) {
      fox.publish(points, t, cloud);
      fox.publish(path, t, poses);
      fox.publish(odom, t, transform);
      fox.publish(log, t, record);
      fox.publish(track, t, scene);
      std::this_thread::sleep_for(20ms);
    }
  });

  const std::string url = "ws://127.0.0.1:" + std::to_string(server.port()) + "/";
  const std::string script = flisp::test::source_path("tests/monitor_web/check_foxglove.mjs");
  std::vector<std::unique_ptr<flisp::test::ChildProcess>> clients;
  for (int i = 0; i < 3; ++i) {
    clients.push_back(std::make_unique<flisp::test::ChildProcess>(
        std::vector<std::string>{"/usr/bin/node", script, url, node, "5", "5"}));
  }
  for (auto& client : clients) {
    const int status = client->wait_exit(60s);
    INFO("check_foxglove.mjs printed:\n" << client->output());
    CHECK(status == 0);
    std::istringstream lines(client->output());
    std::size_t decoded = 0;
    bool greeted = false;
    for (std::string text; std::getline(lines, text);) {
      if (text.empty() || text[0] != '{') continue;
      const core::JsonNode line = core::parse_json(text);
      if (line.members.count("serverInfo")) {
        greeted = true;
        CHECK(line.at("serverInfo.name").text == "FLISP monitor");
        CHECK(line.at("protocol").text == "foxglove.websocket.v1");
      } else if (line.members.count("topic")) {
        check_decoded(line);
        CHECK(std::stoull(line.at("timestamp").text) >= 1);
        ++decoded;
      } else {
        FAIL("unexpected line: " << text);
      }
    }
    CHECK(greeted);
    CHECK(decoded == 5 * 5);
  }
  publishing = false;
  publisher.join();
  CHECK(server.stats().slow_clients_dropped == 0);
}

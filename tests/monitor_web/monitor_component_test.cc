// monitor/web in its own process (monitor_web_gcs_process, as `flisp run
// --process gcs`), subscribed over
// DDS (domain 204) to a vehicle process running here: Path, Odometry and
// PointCloud published on the vehicle reach a WebSocket client as Foxglove
// protobuf; /api/topics and /api/health tell what is offered and its rates.
// A client that never reads stays connected meanwhile, and killing the
// monitor (SIGKILL) leaves the vehicle's own consumer receiving every path.
// Domain 205: a port already taken fails the process with the address named.
#include <catch2/catch.hpp>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <csignal>
#include <fstream>

#include "core/component.h"
#include "core/component_registry.h"
#include "core/deployment.h"
#include "core/json_reader.h"
#include "core/runtime/process.h"
#include "flisp/msg/geometry.h"
#include "flisp/msg/path.h"
#include "flisp/msg/point_cloud.h"
#include "components/monitor_web/component/monitor_web_params.h"
#include "components/point_cloud_utils/point_cloud_fields.h"
#include "foxglove/FrameTransform.pb.h"
#include "foxglove/PointCloud.pb.h"
#include "foxglove/PosesInFrame.pb.h"
#include "tests/monitor_web/test_client.h"
#include "tests/support/child_process.h"

using namespace flisp;
using namespace std::chrono_literals;
using flisp::monitor_web::WsMessage;
using flisp::monitor_web::WsOpcode;
using flisp::monitor_web::test::TestClient;

namespace {

std::atomic<uint64_t> g_published{0};
std::atomic<uint64_t> g_vehicle_received{0};

// The vehicle's side: a path, the odometry and a 2 x 50 cloud every 50 ms;
// path i has 3 poses at x = i, i + 1, i + 2.
class Feeder : public core::Component {
 public:
  explicit Feeder(core::ComponentContext& context) : Component(context) {
    path_ = declare_output<msg::Path>("path");
    odometry_ = declare_output<msg::Odometry>("odometry");
    cloud_ = declare_output<msg::PointCloud>("cloud");
    declare_timer("feed", 0.05, [this] { feed(); });
  }

 private:
  void feed() {
    const double i = static_cast<double>(count_++);
    msg::Path path;
    path.header().frame_id("odom");
    for (int k = 0; k < 3; ++k) {
      msg::PoseStamped p;
      p.pose().position().x(i + k);
      p.pose().orientation().w(1.0);
      path.poses().push_back(p);
    }
    path_.publish(path);
    msg::Odometry odometry;
    odometry.header().frame_id("odom");
    odometry.child_frame_id("ugv/base_link");
    odometry.pose().position().x(i);
    odometry.pose().position().y(-2.0);
    odometry.pose().orientation().w(1.0);
    odometry_.publish(odometry);
    msg::PointCloud cloud = cloud::make_xyzi_cloud(2, 50);
    for (uint32_t c = 0; c < 50; ++c) {
      cloud::set_xyzi(cloud, 0, c, float(c), 0.0f, 0.0f, 1.0f);
      cloud::set_xyzi(cloud, 1, c, std::nanf(""), 0.0f, 0.0f, 1.0f);  // invalid returns
    }
    cloud.header().frame_id("os_lidar");
    cloud_.publish(cloud);
    ++g_published;
  }
  core::Output<msg::Path> path_;
  core::Output<msg::Odometry> odometry_;
  core::Output<msg::PointCloud> cloud_;
  uint64_t count_ = 0;
};

// The vehicle's own consumer of the path (as the trajectory follower is).
class VehicleSink : public core::Component {
 public:
  explicit VehicleSink(core::ComponentContext& context) : Component(context) {
    declare_input<msg::Path>("path", [](const core::MessagePtr<msg::Path>&) { ++g_vehicle_received; },
                             core::QoS{core::Reliability::kReliable, core::Durability::kVolatile, 10,
                                       core::WhenBusy::kQueue});
  }
};

FLISP_REGISTER_COMPONENT("test/monitor_web_feeder", Feeder, "publishes a path, odometry and a cloud every 50 ms")
FLISP_REGISTER_COMPONENT("test/monitor_web_vehicle_sink", VehicleSink, "counts the paths it receives")

std::string deployment(int domain, const std::string& port_file, uint32_t port) {
  return "name: monitor_web_test\ndomain_id: " + std::to_string(domain) +
         "\ntransport: {interfaces: [127.0.0.1]}\nprocesses:\n"
         "  - name: vehicle\n    components:\n"
         "      - {name: feeder, type: test/monitor_web_feeder, remap: {path: ugv/path, odometry: ugv/odom, cloud: ugv/points}}\n"
         "      - {name: sink, type: test/monitor_web_vehicle_sink, remap: {path: ugv/path}}\n"
         "  - name: gcs\n    components:\n"
         "      - name: monitor\n        type: monitor/web\n"
         "        params:\n"
         "          http: {port: " + std::to_string(port) + ", bind: 127.0.0.1, port_file: '" + port_file + "'}\n"
         "          topics: ['path:ugv/path', 'odometry:ugv/odom', 'point_cloud:ugv/points']\n"
         "          point_budget: 20\n";
}

uint16_t read_port(const std::string& file, flisp::test::ChildProcess& monitor) {
  uint16_t port = 0;
  flisp::test::wait_until([&] {
    std::ifstream in(file);
    return static_cast<bool>(in >> port) && port != 0;
  }, 30s);
  INFO(monitor.output());
  REQUIRE(port != 0);
  return port;
}

uint32_t le32(const std::string& s, std::size_t at) {
  uint32_t v = 0;
  for (int i = 3; i >= 0; --i) v = v << 8 | static_cast<uint8_t>(s[at + i]);
  return v;
}

}  // namespace

TEST_CASE("vehicle topics over DDS reach a Foxglove WebSocket client; killing the monitor leaves the vehicle alone") {
  const std::string dir = flisp::test::make_temp_dir("monitor-web-dds");
  const std::string file = dir + "/monitor.yaml";
  const std::string port_file = dir + "/port";
  flisp::test::write_file(file, deployment(204, port_file, 0));
  const core::Deployment d = core::load_deployment(file);
  core::runtime::Process vehicle(d, "vehicle");
  vehicle.start();
  flisp::test::ChildProcess monitor({MONITOR_WEB_GCS_PROCESS, file, "gcs"});
  const uint16_t port = read_port(port_file, monitor);
  CHECK(monitor.wait_for_output("serving http://127.0.0.1:" + std::to_string(port), 10s));

  TestClient http(port);
  const auto topics = core::parse_json(http.get("/api/topics").body);
  REQUIRE(topics.at("topics").elements.size() == 3);
  CHECK(topics.at("topics").elements[0].at("topic").text == "ugv/path");
  CHECK(topics.at("topics").elements[0].at("kind").text == "path");
  CHECK(topics.at("topics").elements[2].at("schema_name").text == "foxglove.PointCloud");

  TestClient never_reads(port, 4096);
  never_reads.upgrade("foxglove.websocket.v1");
  TestClient client(port);
  client.upgrade("foxglove.websocket.v1");
  CHECK_THAT(client.read_text(), Catch::Contains("serverInfo"));
  const auto advertised = core::parse_json(client.read_text());
  REQUIRE(advertised.at("channels").elements.size() == 3);
  std::string subscribe = R"({"op":"subscribe","subscriptions":[)";
  std::map<uint32_t, std::string> subscription_topic;
  for (const auto& channel : advertised.at("channels").elements) {
    const uint32_t id = static_cast<uint32_t>(channel.at("id").number);
    subscription_topic[100 + id] = channel.at("topic").text;
    subscribe += (id == 1 ? "" : ",") + std::string("{\"id\":") + std::to_string(100 + id) +
                 ",\"channelId\":" + std::to_string(id) + "}";
  }
  client.send_frame(WsOpcode::kText, subscribe + "]}");
  never_reads.send_frame(WsOpcode::kText, subscribe + "]}");

  std::map<std::string, int> decoded;
  const auto deadline = std::chrono::steady_clock::now() + 30s;
  while ((decoded["ugv/path"] < 5 || decoded["ugv/odom"] < 5 || decoded["ugv/points"] < 5) &&
         std::chrono::steady_clock::now() < deadline) {
    const WsMessage m = client.read_message(10s);
    if (m.opcode != WsOpcode::kBinary) continue;
    REQUIRE(m.payload.size() >= 13);
    REQUIRE(m.payload[0] == 0x01);
    const std::string topic = subscription_topic.at(le32(m.payload, 1));
    const std::string body = m.payload.substr(13);
    INFO(topic);
    if (topic == "ugv/path") {
      ::foxglove::PosesInFrame poses;
      REQUIRE(poses.ParseFromString(body));
      CHECK(poses.frame_id() == "odom");
      REQUIRE(poses.poses_size() == 3);
      CHECK(poses.poses(2).position().x() == poses.poses(0).position().x() + 2.0);
    } else if (topic == "ugv/odom") {
      ::foxglove::FrameTransform transform;
      REQUIRE(transform.ParseFromString(body));
      CHECK(transform.parent_frame_id() == "odom");
      CHECK(transform.child_frame_id() == "ugv/base_link");
      CHECK(transform.translation().y() == -2.0);
    } else {
      ::foxglove::PointCloud cloud;
      REQUIRE(cloud.ParseFromString(body));
      CHECK(cloud.frame_id() == "os_lidar");
      CHECK(cloud.point_stride() == 16);
      CHECK(cloud.data().size() == 17 * 16);  // 50 finite points, every 3rd: budget 20
    }
    ++decoded[topic];
  }
  CHECK(decoded["ugv/path"] >= 5);
  CHECK(decoded["ugv/odom"] >= 5);
  CHECK(decoded["ugv/points"] >= 5);

  const auto health = core::parse_json(http.get("/api/health").body);
  CHECK(health.at("clients").number == 2);
  CHECK(health.at("subscriptions").number == 6);
  REQUIRE(health.at("topics").elements.size() == 3);
  for (const auto& t : health.at("topics").elements) {
    INFO(t.at("topic").text);
    CHECK(t.at("messages").number > 0);
    CHECK(t.at("rate_hz").number > 5.0);  // 20 Hz published; a loose bound, not a speed figure
    CHECK(t.at("conversion_errors").number == 0);
  }

  // The monitor dies; the vehicle's own consumer keeps getting every path.
  monitor.send_signal(SIGKILL);
  CHECK(monitor.wait_exit(10s) == 128 + SIGKILL);
  const uint64_t published_at_kill = g_published;
  const uint64_t received_at_kill = g_vehicle_received;
  REQUIRE(flisp::test::wait_until([&] { return g_published >= published_at_kill + 20; }, 10s));
  const uint64_t published = g_published;
  REQUIRE(flisp::test::wait_until([&] { return g_vehicle_received >= received_at_kill + (published - published_at_kill); }, 5s));
  vehicle.stop();
}

TEST_CASE("a port in use fails the monitor's process, naming the address") {
  const int holder = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  REQUIRE(bind(holder, reinterpret_cast<sockaddr*>(&address), sizeof address) == 0);
  REQUIRE(listen(holder, 1) == 0);
  socklen_t length = sizeof address;
  getsockname(holder, reinterpret_cast<sockaddr*>(&address), &length);
  const uint16_t taken = ntohs(address.sin_port);

  const std::string dir = flisp::test::make_temp_dir("monitor-web-port");
  const std::string file = dir + "/monitor.yaml";
  flisp::test::write_file(file, deployment(205, dir + "/port", taken));
  flisp::test::ChildProcess monitor({MONITOR_WEB_GCS_PROCESS, file, "gcs"});
  const int status = monitor.wait_exit(30s);
  INFO(monitor.output());
  CHECK(status != 0);
  CHECK_THAT(monitor.output(), Catch::Contains("cannot listen on 127.0.0.1:" + std::to_string(taken)));
  ::close(holder);
}

TEST_CASE("topics parameters name the entry that is wrong") {
  monitor_web::MonitorWebParams params;
  params.topics = {"path:ugv/path", "uav_track:uav/track", "log:flisp/log"};
  CHECK(params.validate().empty());
  const auto specs = params.topic_specs();
  REQUIRE(specs.size() == 3);
  CHECK(specs[1].kind == monitor_web::TopicKind::kUavTrack);
  CHECK(specs[1].topic == "uav/track");
  params.topics = {"lidar:ugv/points"};
  CHECK_THAT(params.validate(), Catch::Contains("'lidar:ugv/points' is not \"kind:topic\""));
  params.topics = {"path:/ugv/path"};
  CHECK_THAT(params.validate(), Catch::Contains("'/ugv/path' is not a valid topic name"));
  params.topics = {"path:ugv/path", "odometry:ugv/path"};
  CHECK_THAT(params.validate(), Catch::Contains("listed twice"));
}

TEST_CASE("page and auth parameters name what is wrong") {
  monitor_web::MonitorWebParams params;
  params.topics = {"path:ugv/path", "odometry:ugv/odom"};
  params.page.ugv_pose = "ugv/odom";  // shared with the Foxglove channel: same kind
  params.page.ugv_path = "ugv/path";
  params.page.planner_status = "ugv/planner_status";
  CHECK(params.validate().empty());
  CHECK(params.page_topics().size() == 4);  // with the default health topic
  params.page.uav_pose = "ugv/path";
  CHECK_THAT(params.validate(), Catch::Contains("page.uav_pose: topic 'ugv/path' is path elsewhere in the parameters, not odometry"));
  params.page.uav_pose = "";
  params.page.gimbal = "ugv/planner_status";
  CHECK_THAT(params.validate(), Catch::Contains("page.gimbal: topic 'ugv/planner_status' is PlannerStatus"));
  params.page.gimbal = "/gimbal";
  CHECK_THAT(params.validate(), Catch::Contains("page.gimbal: '/gimbal' is not a valid topic name"));
  params.page.gimbal = "";
  params.password_hash = "pbkdf2-sha256$1000$MDEy$x8w0shvvzn4hEb4ZodocDmq5thyUay2IYLdJ7jc30sY=";
  CHECK_THAT(params.validate(), Catch::Contains("auth.password_hash: password hash: the salt is shorter than 8 bytes"));
}

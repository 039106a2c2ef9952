// The page's state (MonitorState): what /api/state says for given inputs,
// each alarm raised by its cause and only then, rates from health reports,
// the planner's latency median and p99, the cloud placed in the world frame.
#include <catch2/catch.hpp>

#include <cmath>

#include "components/monitor_web/monitor_state.h"
#include "components/point_cloud_utils/point_cloud_fields.h"
#include "core/json_reader.h"

using namespace flisp;
using flisp::monitor_web::AlarmLimits;
using flisp::monitor_web::MonitorState;
using flisp::monitor_web::Vehicle;

namespace {

core::JsonNode state_of(const MonitorState& s, double clock_s, double steady_s) {
  return core::parse_json(s.state_json(clock_s, steady_s));
}

std::vector<std::string> alarm_kinds(const MonitorState& s, double steady_s) {
  std::vector<std::string> kinds;
  for (const auto& a : s.alarms(steady_s)) kinds.push_back(a.kind);
  return kinds;
}

msg::ComponentHealth health(const std::string& host, double stamp_s, uint64_t messages) {
  msg::ComponentHealth h;
  h.host(host);
  h.process(host + "_main");
  h.component_name("planner");
  h.component_type("planner/flisp");
  h.state(msg::COMPONENT_RUNNING);
  h.cpu_fraction(0.25);
  h.header().stamp().sec(static_cast<int32_t>(stamp_s));
  h.header().stamp().nanosec(static_cast<uint32_t>(std::lround((stamp_s - std::floor(stamp_s)) * 1e9)));
  msg::PortHealth port;
  port.port("cloud");
  port.topic("ugv/points");
  port.direction(msg::PORT_INPUT);
  port.messages(messages);
  h.ports().push_back(port);
  return h;
}

}  // namespace

TEST_CASE("state: poses, paths, trajectory, progress, planner latency") {
  MonitorState s(AlarmLimits{});
  CHECK(state_of(s, 0, 0).at("ugv.pose").kind == core::JsonNode::Kind::kNull);
  msg::Odometry odom;
  odom.header().frame_id("world");
  odom.pose().orientation().z(std::sin(0.25));  // yaw 0.5 rad
  odom.pose().orientation().w(std::cos(0.25));
  for (int i = 0; i <= 20; ++i) {  // steps of 20 cm: each a trajectory point
    odom.pose().position().x(i * 0.2);
    odom.pose().position().y(1.0);
    s.set_pose(Vehicle::kUgv, odom);
  }
  odom.pose().position().x(4.05);  // moved less than 10 cm: no new trajectory point
  s.set_pose(Vehicle::kUgv, odom);
  msg::Path path;
  for (int i = 0; i < 1200; ++i) {
    msg::PoseStamped p;
    p.pose().position().x(i * 0.1);
    path.poses().push_back(p);
  }
  s.set_path(Vehicle::kUav, path);
  msg::TunnelProgress progress;
  progress.station(25);
  progress.length(100);
  s.set_progress(progress);
  for (int i = 1; i <= 100; ++i) {
    msg::PlannerStatus st;
    st.planner("flisp");
    st.total_duration(i * 1e-3);  // 1..100 ms
    s.set_planner_status(st);
  }
  const core::JsonNode j = state_of(s, 5, 5);
  CHECK(j.at("ugv.pose.x").number == Approx(4.05));
  CHECK(j.at("ugv.pose.yaw").number == Approx(0.5).margin(1e-3));
  CHECK(j.at("ugv.trajectory").elements.size() == 21);
  CHECK(j.at("uav.path").elements.size() == 400);  // 1200 poses, every 3rd: at most 500
  CHECK(j.at("uav.pose").kind == core::JsonNode::Kind::kNull);
  CHECK(j.at("progress.fraction").number == Approx(0.25));
  CHECK(j.at("planner.state").text == "OK");
  CHECK(j.at("planner.latency_ms.median").number == Approx(50.0));
  CHECK(j.at("planner.latency_ms.p99").number == Approx(99.0));
  CHECK(j.at("planner.history_ms").elements.size() == 100);
  CHECK(j.at("alarms").elements.empty());
}

TEST_CASE("alarms: planner stopped, tracking lost, UAV hold, link lost, clock skew, each by its cause") {
  AlarmLimits limits;
  limits.hosts = {"ugv", "uav"};
  limits.link_timeout_s = 3.0;
  limits.clock_skew_s = 0.5;
  MonitorState s(limits);
  // Never heard from: both links lost.
  CHECK(alarm_kinds(s, 100) == std::vector<std::string>{"link_lost", "link_lost"});
  s.set_health(health("ugv", 50.0, 0), 50.1, 100.0);
  s.set_health(health("uav", 50.0, 0), 50.2, 100.0);
  CHECK(alarm_kinds(s, 101).empty());
  s.set_health(health("ugv", 51.0, 20), 51.1, 101.0);  // 20 messages in 1 s
  const core::JsonNode j = state_of(s, 51.1, 102.0);
  REQUIRE(j.at("components").elements.size() == 2);
  const core::JsonNode& ugv = j.at("components").elements[1];  // sorted by host/process/component
  CHECK(ugv.at("name").text == "ugv/ugv_main/planner");
  CHECK(ugv.at("rates").members.at("in:ugv/points").number == Approx(20.0));
  CHECK(ugv.at("cpu").number == Approx(0.25));
  CHECK(ugv.at("alive").boolean);
  CHECK(j.at("links").elements[0].at("up").boolean);
  // The UAV's health stops: its link is lost 3 s after its last report, and
  // its component is silent.
  CHECK(alarm_kinds(s, 103.0).empty());
  const auto lost = s.alarms(103.5);
  REQUIRE(lost.size() == 2);
  CHECK(lost[0].kind == "link_lost");
  CHECK_THAT(lost[0].text, Catch::Contains("link to uav lost"));
  CHECK(lost[1].kind == "component_silent");
  CHECK_THAT(lost[1].text, Catch::Contains("uav/") && Catch::Contains("silent: no health for 3.500 s"));
  CHECK_FALSE(state_of(s, 51.1, 103.5).at("links").elements[1].at("up").boolean);
  s.set_health(health("uav", 53.0, 0), 53.0, 103.6);

  msg::PlannerStatus st;
  st.planner("flisp");
  st.state(msg::PLANNER_DEGRADED);
  s.set_planner_status(st);
  CHECK(alarm_kinds(s, 104).empty());  // degraded is no alarm
  for (const auto state : {msg::PLANNER_STOPPED, msg::PLANNER_FAILED, msg::PLANNER_STALE_INPUT}) {
    st.state(state);
    st.reason("no tunnel ahead");
    s.set_planner_status(st);
    const auto a = s.alarms(104);
    REQUIRE(a.size() == 1);
    CHECK(a[0].kind == "planner");
    CHECK_THAT(a[0].text, Catch::Contains("no tunnel ahead"));
  }
  st.state(msg::PLANNER_OK);
  s.set_planner_status(st);

  msg::UavTrack track;
  track.state(msg::TRACK_COASTING);
  s.set_track(track);
  CHECK(alarm_kinds(s, 104).empty());
  track.state(msg::TRACK_LOST);
  s.set_track(track);
  CHECK(alarm_kinds(s, 104) == std::vector<std::string>{"track_lost"});
  track.state(msg::TRACK_TRACKING);
  s.set_track(track);

  msg::VelocitySetpoint sp;
  sp.hold(true);
  sp.reason("operator hold");
  s.set_uav_setpoint(sp);
  const auto hold = s.alarms(104);
  REQUIRE(hold.size() == 1);
  CHECK(hold[0].text == "UAV hold: operator hold");
  sp.hold(false);
  s.set_uav_setpoint(sp);

  s.set_health(health("ugv", 54.0, 40), 54.9, 104.0);  // stamped 0.9 s before it arrived
  const auto skew = s.alarms(104);
  REQUIRE(skew.size() == 1);
  CHECK(skew[0].kind == "clock_skew");
  CHECK_THAT(skew[0].text, Catch::Contains("ugv/ugv_main/planner"));
}

TEST_CASE("paths and detections in the LiDAR frame are placed with the UGV's pose") {
  MonitorState s(AlarmLimits{});
  msg::Odometry odom;
  odom.header().frame_id("world");
  odom.pose().position().x(10.0);
  odom.pose().position().y(5.0);
  odom.pose().orientation().z(std::sin(M_PI / 4));  // yaw 90 degrees: the LiDAR's x is the world's y
  odom.pose().orientation().w(std::cos(M_PI / 4));
  s.set_pose(Vehicle::kUgv, odom);
  msg::Path path;
  path.header().frame_id("os_lidar");
  msg::PoseStamped p;
  p.pose().position().x(1.0);
  path.poses().push_back(p);
  s.set_path(Vehicle::kUgv, path);
  msg::Detections detections;
  detections.header().frame_id("os_lidar");
  msg::Detection d;
  d.kind(msg::DETECTION_GATE);
  d.label("gate lintel");
  d.pose().position().x(2.0);
  d.pose().position().z(4.0);
  d.pose().orientation().w(1.0);
  d.size().x(0.5);
  d.size().y(6.0);
  d.size().z(0.4);
  d.confidence(1.0);
  detections.detections().push_back(d);
  s.set_detections(Vehicle::kUav, detections);
  d.kind(msg::DETECTION_OBSTACLE);
  msg::Detections in_world;  // already in the world frame: kept as it is
  in_world.header().frame_id("world");
  in_world.detections().push_back(d);
  s.set_detections(Vehicle::kUgv, in_world);
  const core::JsonNode j = state_of(s, 0, 0);
  REQUIRE(j.at("ugv.path").elements.size() == 1);
  CHECK(j.at("ugv.path").elements[0].elements[0].number == Approx(10.0).margin(1e-3));
  CHECK(j.at("ugv.path").elements[0].elements[1].number == Approx(6.0).margin(1e-3));
  const auto& shown = j.at("detections").elements;
  REQUIRE(shown.size() == 2);
  CHECK(shown[0].at("source").text == "ugv");
  CHECK(shown[0].at("kind").text == "obstacle");
  CHECK(shown[0].at("x").number == Approx(2.0));
  CHECK(shown[1].at("source").text == "uav");
  CHECK(shown[1].at("kind").text == "gate");
  CHECK(shown[1].at("label").text == "gate lintel");
  CHECK(shown[1].at("x").number == Approx(10.0).margin(1e-3));
  CHECK(shown[1].at("y").number == Approx(7.0).margin(1e-3));
  CHECK(shown[1].at("z").number == Approx(4.0).margin(1e-3));
  CHECK(shown[1].at("yaw").number == Approx(M_PI / 2).margin(1e-3));
  CHECK(shown[1].at("width").number == Approx(6.0));
  // A newer message of a planner replaces its detections.
  s.set_detections(Vehicle::kUav, msg::Detections{});
  CHECK(state_of(s, 0, 0).at("detections").elements.size() == 1);
}

TEST_CASE("the cloud is downsampled and placed with the UGV's pose when in its own frame") {
  MonitorState s(AlarmLimits{});
  msg::PointCloud cloud = cloud::make_xyzi_cloud(1, 10);
  for (uint32_t c = 0; c < 10; ++c) cloud::set_xyzi(cloud, 0, c, 1.0f, 0.0f, 0.5f, 1.0f);
  cloud::set_xyzi(cloud, 0, 9, std::nanf(""), 0.0f, 0.0f, 1.0f);
  cloud.header().frame_id("os_lidar");
  s.set_cloud(cloud, 0);
  core::JsonNode j = core::parse_json(s.cloud_json());
  CHECK(j.at("frame").text == "os_lidar");  // no UGV pose yet: as it came
  CHECK(j.at("points").elements.size() == 27);
  msg::Odometry odom;
  odom.header().frame_id("world");
  odom.pose().position().x(10);
  odom.pose().position().y(5);
  odom.pose().orientation().z(std::sqrt(0.5));  // yaw 90 degrees
  odom.pose().orientation().w(std::sqrt(0.5));
  s.set_pose(Vehicle::kUgv, odom);
  s.set_cloud(cloud, 3);
  j = core::parse_json(s.cloud_json());
  CHECK(j.at("frame").text == "world");
  REQUIRE(j.at("points").elements.size() == 9);
  CHECK(j.at("points").elements[0].number == Approx(10.0));
  CHECK(j.at("points").elements[1].number == Approx(6.0));  // 1 m ahead, heading +y
  CHECK(j.at("points").elements[2].number == Approx(0.5));
  cloud.row_step(3);
  CHECK_THROWS_AS(s.set_cloud(cloud, 0), std::invalid_argument);
}

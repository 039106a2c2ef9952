// Our IDL types as Foxglove protobuf (components/monitor_web/foxglove_convert.h),
// decoded back with the generated classes; the downsampling of clouds; and
// the embedded FileDescriptorSet.
#include <catch2/catch.hpp>

#include <cmath>
#include <array>
#include <cstring>
#include <set>

#include <google/protobuf/descriptor.pb.h>

#include "components/monitor_web/foxglove_convert.h"
#include "components/monitor_web/point_cloud_downsample.h"
#include "components/point_cloud_utils/point_cloud_fields.h"
#include "foxglove/FrameTransform.pb.h"
#include "foxglove/Log.pb.h"
#include "foxglove/PointCloud.pb.h"
#include "foxglove/PosesInFrame.pb.h"
#include "foxglove/SceneUpdate.pb.h"

using namespace flisp;
using namespace flisp::monitor_web;

namespace {

msg::Time stamp(int32_t sec, uint32_t nanosec) {
  msg::Time t;
  t.sec(sec);
  t.nanosec(nanosec);
  return t;
}

// 4 x 5 organized cloud; point (r, c) at (c, r, r + c), intensity r * 10 + c,
// NaN where (r + c) % 3 == 0.
msg::PointCloud organized_cloud() {
  msg::PointCloud cloud = cloud::make_xyzi_cloud(4, 5);
  for (uint32_t r = 0; r < 4; ++r) {
    for (uint32_t c = 0; c < 5; ++c) {
      const float nan = std::nanf("");
      const bool invalid = (r + c) % 3 == 0;
      cloud::set_xyzi(cloud, r, c, invalid ? nan : float(c), invalid ? nan : float(r), float(r + c), float(r * 10 + c));
    }
  }
  cloud.header().stamp(stamp(12, 345));
  cloud.header().frame_id("os_lidar");
  return cloud;
}

float float_at(const std::string& data, std::size_t offset) {
  float v;
  std::memcpy(&v, data.data() + offset, 4);
  return v;
}

}  // namespace

TEST_CASE("a cloud becomes foxglove.PointCloud with its finite points and every field") {
  const msg::PointCloud cloud = organized_cloud();
  ::foxglove::PointCloud out;
  REQUIRE(out.ParseFromString(to_foxglove_point_cloud(cloud, 0)));
  CHECK(out.timestamp().seconds() == 12);
  CHECK(out.timestamp().nanos() == 345);
  CHECK(out.frame_id() == "os_lidar");
  CHECK(out.pose().orientation().w() == 1.0);
  CHECK(out.point_stride() == 16);
  REQUIRE(out.fields_size() == 4);
  CHECK(out.fields(0).name() == "x");
  CHECK(out.fields(0).offset() == 0);
  CHECK(out.fields(0).type() == ::foxglove::PackedElementField::FLOAT32);
  CHECK(out.fields(3).name() == "intensity");
  CHECK(out.fields(3).offset() == 12);
  // 20 points, 7 with (r + c) % 3 == 0.
  REQUIRE(out.data().size() == 13 * 16);
  std::size_t i = 0;
  for (uint32_t r = 0; r < 4; ++r) {
    for (uint32_t c = 0; c < 5; ++c) {
      if ((r + c) % 3 == 0) continue;
      INFO("point " << r << ", " << c);
      CHECK(float_at(out.data(), i * 16) == float(c));
      CHECK(float_at(out.data(), i * 16 + 4) == float(r));
      CHECK(float_at(out.data(), i * 16 + 12) == float(r * 10 + c));
      ++i;
    }
  }
}

TEST_CASE("the point budget keeps evenly spaced finite points") {
  msg::PointCloud cloud = cloud::make_xyzi_cloud(1, 1000);
  for (uint32_t c = 0; c < 1000; ++c) cloud::set_xyzi(cloud, 0, c, float(c), 0, 0, 0);
  const std::vector<std::size_t> kept = select_points(cloud, 300);
  REQUIRE(kept.size() == 250);  // every 4th: ceil(1000 / 300)
  CHECK(kept[1] == 4 * 16);
  ::foxglove::PointCloud out;
  REQUIRE(out.ParseFromString(to_foxglove_point_cloud(cloud, 300)));
  REQUIRE(out.data().size() == 250 * 16);
  CHECK(float_at(out.data(), 249 * 16) == 996.0f);
  CHECK(select_points(cloud, 1000).size() == 1000);
}

TEST_CASE("any point layout: float64 coordinates, padding, multi-element fields") {
  msg::PointCloud cloud;
  cloud.height(1);
  cloud.width(3);
  cloud.point_step(40);
  cloud.row_step(120);
  auto field = [](const char* name, uint32_t offset, msg::PointFieldType type, uint32_t count) {
    msg::PointField f;
    f.name(name);
    f.offset(offset);
    f.datatype(type);
    f.count(count);
    return f;
  };
  cloud.fields({field("z", 16, msg::POINT_FIELD_FLOAT64, 1), field("x", 0, msg::POINT_FIELD_FLOAT64, 1),
                field("y", 8, msg::POINT_FIELD_FLOAT64, 1), field("ring", 24, msg::POINT_FIELD_UINT16, 1),
                field("rgb", 28, msg::POINT_FIELD_UINT8, 3)});
  std::vector<uint8_t> data(120, 0);
  for (int p = 0; p < 3; ++p) {
    const double xyz[3] = {1.0 + p, 2.0, 3.0};
    std::memcpy(data.data() + p * 40, xyz, 24);
    const uint16_t ring = static_cast<uint16_t>(7 + p);
    std::memcpy(data.data() + p * 40 + 24, &ring, 2);
  }
  cloud.data(data);
  ::foxglove::PointCloud out;
  REQUIRE(out.ParseFromString(to_foxglove_point_cloud(cloud, 2)));
  CHECK(out.point_stride() == 40);
  std::set<std::string> names;
  for (const auto& f : out.fields()) names.insert(f.name());
  CHECK(names == std::set<std::string>{"x", "y", "z", "ring", "rgb[0]", "rgb[1]", "rgb[2]"});
  CHECK(out.fields(0).type() == ::foxglove::PackedElementField::FLOAT64);
  CHECK(out.fields(6).offset() == 30);
  REQUIRE(out.data().size() == 80);  // points 0 and 2 of 3, budget 2
  double x;
  std::memcpy(&x, out.data().data() + 40, 8);
  CHECK(x == 3.0);
  uint16_t ring;
  std::memcpy(&ring, out.data().data() + 40 + 24, 2);
  CHECK(ring == 9);
}

TEST_CASE("clouds Foxglove cannot read are refused with the reason") {
  msg::PointCloud cloud = organized_cloud();
  cloud.is_bigendian(true);
  CHECK_THROWS_WITH(to_foxglove_point_cloud(cloud, 0), Catch::Contains("big-endian"));
  cloud = organized_cloud();
  std::vector<uint8_t> data = cloud.data();
  data.resize(data.size() - 1);
  cloud.data(data);
  CHECK_THROWS_AS(to_foxglove_point_cloud(cloud, 0), std::invalid_argument);
  cloud = organized_cloud();
  auto fields = cloud.fields();
  fields.erase(fields.begin());  // no "x"
  cloud.fields(fields);
  CHECK_THROWS_AS(to_foxglove_point_cloud(cloud, 0), std::invalid_argument);
}

TEST_CASE("a path becomes foxglove.PosesInFrame") {
  msg::Path path;
  path.header().stamp(stamp(5, 6));
  path.header().frame_id("odom");
  for (int i = 0; i < 3; ++i) {
    msg::PoseStamped p;
    p.pose().position().x(i);
    p.pose().position().y(2.0 * i);
    p.pose().position().z(-1.0);
    p.pose().orientation().z(std::sin(0.1 * i));
    p.pose().orientation().w(std::cos(0.1 * i));
    path.poses().push_back(p);
  }
  ::foxglove::PosesInFrame out;
  REQUIRE(out.ParseFromString(to_foxglove_poses_in_frame(path)));
  CHECK(out.timestamp().seconds() == 5);
  CHECK(out.timestamp().nanos() == 6);
  CHECK(out.frame_id() == "odom");
  REQUIRE(out.poses_size() == 3);
  CHECK(out.poses(2).position().x() == 2.0);
  CHECK(out.poses(2).position().y() == 4.0);
  CHECK(out.poses(2).position().z() == -1.0);
  CHECK(out.poses(2).orientation().z() == std::sin(0.2));
  CHECK(out.poses(2).orientation().w() == std::cos(0.2));
}

TEST_CASE("odometry becomes foxglove.FrameTransform from its frame to the body") {
  msg::Odometry odometry;
  odometry.header().stamp(stamp(-1, 999999999));
  odometry.header().frame_id("odom");
  odometry.child_frame_id("base_link");
  odometry.pose().position().x(1.5);
  odometry.pose().position().y(-2.5);
  odometry.pose().position().z(0.25);
  odometry.pose().orientation().x(0.5);
  odometry.pose().orientation().y(0.5);
  odometry.pose().orientation().z(0.5);
  odometry.pose().orientation().w(0.5);
  ::foxglove::FrameTransform out;
  REQUIRE(out.ParseFromString(to_foxglove_frame_transform(odometry)));
  CHECK(out.timestamp().seconds() == -1);
  CHECK(out.timestamp().nanos() == 999999999);
  CHECK(out.parent_frame_id() == "odom");
  CHECK(out.child_frame_id() == "base_link");
  CHECK(out.translation().x() == 1.5);
  CHECK(out.translation().y() == -2.5);
  CHECK(out.translation().z() == 0.25);
  CHECK(out.rotation().x() == 0.5);
  CHECK(out.rotation().w() == 0.5);
}

TEST_CASE("a UAV track becomes a foxglove.SceneUpdate: a box of its uncertainty, coloured by state, and its velocity") {
  msg::UavTrack track;
  track.header().stamp(stamp(9, 10));
  track.header().frame_id("ugv/base_link");
  track.position().x(4.0);
  track.position().y(-1.0);
  track.position().z(2.5);
  track.velocity().x(0.5);
  track.velocity().z(-0.25);
  std::array<double, 9> covariance{};
  covariance[0] = 0.25;    // sigma x 0.5 m
  covariance[4] = 0.0001;  // sigma y 0.01 m: the box's minimum side
  covariance[8] = 1.0;
  track.position_covariance(covariance);
  track.state(msg::TRACK_COASTING);
  track.time_since_measurement(0.75);
  ::foxglove::SceneUpdate out;
  REQUIRE(out.ParseFromString(to_foxglove_uav_track(track)));
  CHECK(out.deletions_size() == 0);
  REQUIRE(out.entities_size() == 1);
  const ::foxglove::SceneEntity& e = out.entities(0);
  CHECK(e.id() == "uav_track");
  CHECK(e.frame_id() == "ugv/base_link");
  CHECK(e.timestamp().seconds() == 9);
  REQUIRE(e.metadata_size() == 2);
  CHECK(e.metadata(0).key() == "state");
  CHECK(e.metadata(0).value() == "coasting");
  CHECK(e.metadata(1).value() == "0.750000");
  REQUIRE(e.cubes_size() == 1);
  CHECK(e.cubes(0).pose().position().x() == 4.0);
  CHECK(e.cubes(0).pose().position().z() == 2.5);
  CHECK(e.cubes(0).size().x() == Approx(1.0));
  CHECK(e.cubes(0).size().y() == kMinTrackBoxM);
  CHECK(e.cubes(0).size().z() == Approx(2.0));
  CHECK(e.cubes(0).color().r() == 1.0);
  CHECK(e.cubes(0).color().g() == 0.7);
  REQUIRE(e.lines_size() == 1);
  REQUIRE(e.lines(0).points_size() == 2);
  CHECK(e.lines(0).points(1).x() == 4.5);
  CHECK(e.lines(0).points(1).z() == 2.25);
  track.state(msg::TRACK_LOST);
  REQUIRE(out.ParseFromString(to_foxglove_uav_track(track)));
  CHECK(out.entities(0).metadata(0).value() == "lost");
  CHECK(out.entities(0).cubes(0).color().r() == 0.9);
}

TEST_CASE("detections become a foxglove.SceneUpdate replacing the scene: a box and a label each") {
  msg::Detections in;
  in.header().frame_id("os_lidar");
  in.header().stamp().sec(12);
  in.header().stamp().nanosec(500);
  in.source("ugv/flisp_planner");
  for (const msg::DetectionKind kind : {msg::DETECTION_OBSTACLE, msg::DETECTION_GATE}) {
    msg::Detection d;
    d.kind(kind);
    d.label(kind == msg::DETECTION_GATE ? "gate lintel" : "obstacle, 40 points");
    d.pose().position().x(8.0);
    d.pose().position().y(-0.5);
    d.pose().position().z(0.85);
    d.pose().orientation().z(std::sin(0.1));
    d.pose().orientation().w(std::cos(0.1));
    d.size().x(0.6);
    d.size().y(1.8);
    d.size().z(1.3);
    d.confidence(1.0);
    d.points(40);
    in.detections().push_back(d);
  }
  ::foxglove::SceneUpdate out;
  REQUIRE(out.ParseFromString(to_foxglove_detections(in)));
  REQUIRE(out.deletions_size() == 1);
  CHECK(out.deletions(0).type() == ::foxglove::SceneEntityDeletion::ALL);
  CHECK(out.deletions(0).timestamp().seconds() == 12);
  REQUIRE(out.entities_size() == 2);
  const ::foxglove::SceneEntity& e = out.entities(0);
  CHECK(e.id() == "ugv/flisp_planner/0");
  CHECK(out.entities(1).id() == "ugv/flisp_planner/1");
  CHECK(e.frame_id() == "os_lidar");
  CHECK(e.timestamp().nanos() == 500);
  REQUIRE(e.cubes_size() == 1);
  CHECK(e.cubes(0).pose().position().x() == 8.0);
  CHECK(e.cubes(0).pose().orientation().z() == Approx(std::sin(0.1)));
  CHECK(e.cubes(0).size().y() == 1.8);
  CHECK(e.cubes(0).color().r() == Approx(1.0));   // obstacle: orange
  CHECK(out.entities(1).cubes(0).color().b() == Approx(1.0));  // gate: violet
  REQUIRE(e.texts_size() == 1);
  CHECK(e.texts(0).text() == "obstacle 1.00: obstacle, 40 points");
  CHECK(e.texts(0).pose().position().z() == Approx(0.85 + 0.65 + 0.3));
  CHECK(e.texts(0).billboard());
  CHECK(out.entities(1).texts(0).text() == "gate 1.00: gate lintel");
  REQUIRE(e.metadata_size() == 3);
  CHECK(e.metadata(0).key() == "kind");
  CHECK(e.metadata(0).value() == "obstacle");
  CHECK(e.metadata(2).value() == "40");
  // Nothing detected: only the deletion, which clears the previous scene.
  in.detections().clear();
  REQUIRE(out.ParseFromString(to_foxglove_detections(in)));
  CHECK(out.deletions_size() == 1);
  CHECK(out.entities_size() == 0);
}

TEST_CASE("log records become foxglove.Log with levels mapped") {
  msg::LogRecord record;
  record.header().stamp(stamp(100, 7));
  record.host("ugv");
  record.process("planner");
  record.component_name("ugv_planner");
  record.text("stage 4: no tunnel axis");
  const std::pair<msg::LogLevel, ::foxglove::Log::Level> levels[] = {
      {msg::LOG_DEBUG, ::foxglove::Log::DEBUG}, {msg::LOG_INFO, ::foxglove::Log::INFO},
      {msg::LOG_WARN, ::foxglove::Log::WARNING}, {msg::LOG_ERROR, ::foxglove::Log::ERROR},
      {msg::LOG_FATAL, ::foxglove::Log::FATAL}};
  for (const auto& [ours, theirs] : levels) {
    record.level(ours);
    ::foxglove::Log out;
    REQUIRE(out.ParseFromString(to_foxglove_log(record)));
    CHECK(out.level() == theirs);
    CHECK(out.timestamp().seconds() == 100);
    CHECK(out.message() == "stage 4: no tunnel axis");
    CHECK(out.name() == "ugv/planner/ugv_planner");
  }
  record.component_name("");
  ::foxglove::Log out;
  REQUIRE(out.ParseFromString(to_foxglove_log(record)));
  CHECK(out.name() == "ugv/planner");
}

TEST_CASE("the embedded FileDescriptorSet holds every schema and its imports") {
  google::protobuf::FileDescriptorSet set;
  REQUIRE(set.ParseFromString(foxglove_descriptor_set_bytes()));
  std::set<std::string> messages;
  std::set<std::string> files;
  for (const auto& file : set.file()) {
    files.insert(file.name());
    for (const auto& m : file.message_type()) messages.insert(file.package() + "." + m.name());
  }
  CHECK(files.count("google/protobuf/timestamp.proto") == 1);
  CHECK(files.count("google/protobuf/duration.proto") == 1);
  for (const char* name : {"foxglove.PointCloud", "foxglove.PackedElementField", "foxglove.Pose", "foxglove.Vector3",
                           "foxglove.Quaternion", "foxglove.PosesInFrame", "foxglove.FrameTransform", "foxglove.Log",
                           "foxglove.SceneUpdate", "foxglove.SceneEntity", "foxglove.CubePrimitive",
                           "foxglove.LinePrimitive", "foxglove.SceneEntityDeletion", "foxglove.TextPrimitive"}) {
    INFO(name);
    CHECK(messages.count(name) == 1);
  }
}

#include "components/monitor_web/foxglove_convert.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <stdexcept>

#include "components/monitor_web/point_cloud_downsample.h"
#include "foxglove/FrameTransform.pb.h"
#include "foxglove/Log.pb.h"
#include "foxglove/PointCloud.pb.h"
#include "foxglove/PosesInFrame.pb.h"
#include "foxglove/SceneUpdate.pb.h"

namespace flisp::monitor_web {
namespace {

void set_time(google::protobuf::Timestamp* out, const msg::Time& t) {
  out->set_seconds(t.sec());
  out->set_nanos(static_cast<int32_t>(t.nanosec()));
}

void set_pose(::foxglove::Pose* out, const msg::Pose& pose) {
  out->mutable_position()->set_x(pose.position().x());
  out->mutable_position()->set_y(pose.position().y());
  out->mutable_position()->set_z(pose.position().z());
  out->mutable_orientation()->set_x(pose.orientation().x());
  out->mutable_orientation()->set_y(pose.orientation().y());
  out->mutable_orientation()->set_z(pose.orientation().z());
  out->mutable_orientation()->set_w(pose.orientation().w());
}

struct NumericType {
  ::foxglove::PackedElementField::NumericType type;
  uint32_t size;
};

NumericType numeric_type(msg::PointFieldType type) {
  using F = ::foxglove::PackedElementField;
  switch (type) {
    case msg::POINT_FIELD_INT8: return {F::INT8, 1};
    case msg::POINT_FIELD_UINT8: return {F::UINT8, 1};
    case msg::POINT_FIELD_INT16: return {F::INT16, 2};
    case msg::POINT_FIELD_UINT16: return {F::UINT16, 2};
    case msg::POINT_FIELD_INT32: return {F::INT32, 4};
    case msg::POINT_FIELD_UINT32: return {F::UINT32, 4};
    case msg::POINT_FIELD_FLOAT32: return {F::FLOAT32, 4};
    case msg::POINT_FIELD_FLOAT64: return {F::FLOAT64, 8};
  }
  throw std::invalid_argument("unknown point field type " + std::to_string(static_cast<int>(type)));
}

}  // namespace

std::string to_foxglove_point_cloud(const msg::PointCloud& cloud, std::size_t point_budget) {
  if (cloud.is_bigendian()) {
    throw std::invalid_argument("big-endian point data is not supported (Foxglove reads little-endian)");
  }
  const std::vector<std::size_t> points = select_points(cloud, point_budget);
  ::foxglove::PointCloud out;
  set_time(out.mutable_timestamp(), cloud.header().stamp());
  out.set_frame_id(cloud.header().frame_id().to_string());
  out.mutable_pose()->mutable_orientation()->set_w(1.0);
  out.set_point_stride(cloud.point_step());
  for (const msg::PointField& field : cloud.fields()) {
    const NumericType type = numeric_type(field.datatype());
    const std::string name = field.name().to_string();
    for (uint32_t i = 0; i < field.count(); ++i) {
      ::foxglove::PackedElementField* f = out.add_fields();
      f->set_name(field.count() == 1 ? name : name + "[" + std::to_string(i) + "]");
      f->set_offset(field.offset() + i * type.size);
      f->set_type(type.type);
    }
  }
  std::string* data = out.mutable_data();
  data->resize(points.size() * cloud.point_step());
  char* to = data->data();
  for (const std::size_t start : points) {
    std::copy_n(reinterpret_cast<const char*>(cloud.data().data()) + start, cloud.point_step(), to);
    to += cloud.point_step();
  }
  return out.SerializeAsString();
}

std::string to_foxglove_poses_in_frame(const msg::Path& path) {
  ::foxglove::PosesInFrame out;
  set_time(out.mutable_timestamp(), path.header().stamp());
  out.set_frame_id(path.header().frame_id());
  for (const msg::PoseStamped& pose : path.poses()) set_pose(out.add_poses(), pose.pose());
  return out.SerializeAsString();
}

std::string to_foxglove_frame_transform(const msg::Odometry& odometry) {
  ::foxglove::FrameTransform out;
  set_time(out.mutable_timestamp(), odometry.header().stamp());
  out.set_parent_frame_id(odometry.header().frame_id());
  out.set_child_frame_id(odometry.child_frame_id());
  ::foxglove::Pose pose;
  set_pose(&pose, odometry.pose());
  *out.mutable_translation() = pose.position();
  *out.mutable_rotation() = pose.orientation();
  return out.SerializeAsString();
}

std::string to_foxglove_uav_track(const msg::UavTrack& track) {
  struct Look {
    const char* state;
    double r, g, b;
  };
  Look look{"searching", 0.6, 0.6, 0.6};
  switch (track.state()) {
    case msg::TRACK_SEARCHING: break;
    case msg::TRACK_TRACKING: look = {"tracking", 0.1, 0.8, 0.2}; break;
    case msg::TRACK_COASTING: look = {"coasting", 1.0, 0.7, 0.0}; break;
    case msg::TRACK_LOST: look = {"lost", 0.9, 0.1, 0.1}; break;
  }
  ::foxglove::SceneUpdate update;
  ::foxglove::SceneEntity* entity = update.add_entities();
  set_time(entity->mutable_timestamp(), track.header().stamp());
  entity->set_frame_id(track.header().frame_id().to_string());
  entity->set_id("uav_track");
  const auto add_metadata = [entity](const std::string& key, const std::string& value) {
    ::foxglove::KeyValuePair* kv = entity->add_metadata();
    kv->set_key(key);
    kv->set_value(value);
  };
  add_metadata("state", look.state);
  add_metadata("time_since_measurement_s", std::to_string(track.time_since_measurement()));
  const auto set_color = [&look](::foxglove::Color* color) {
    color->set_r(look.r);
    color->set_g(look.g);
    color->set_b(look.b);
    color->set_a(0.8);
  };
  const msg::Vector3& p = track.position();
  ::foxglove::CubePrimitive* cube = entity->add_cubes();
  cube->mutable_pose()->mutable_position()->set_x(p.x());
  cube->mutable_pose()->mutable_position()->set_y(p.y());
  cube->mutable_pose()->mutable_position()->set_z(p.z());
  cube->mutable_pose()->mutable_orientation()->set_w(1.0);
  // ±1 sigma along each axis: twice the standard deviation, the diagonal of the covariance.
  const auto side = [&track](int axis) {
    const double variance = track.position_covariance()[static_cast<std::size_t>(axis * 4)];
    return std::max(kMinTrackBoxM, std::isfinite(variance) && variance > 0 ? 2.0 * std::sqrt(variance) : 0.0);
  };
  cube->mutable_size()->set_x(side(0));
  cube->mutable_size()->set_y(side(1));
  cube->mutable_size()->set_z(side(2));
  set_color(cube->mutable_color());
  ::foxglove::LinePrimitive* line = entity->add_lines();
  line->set_type(::foxglove::LinePrimitive::LINE_STRIP);
  line->mutable_pose()->mutable_orientation()->set_w(1.0);
  line->set_thickness(0.05);
  const msg::Vector3& v = track.velocity();
  for (const double t : {0.0, 1.0}) {
    ::foxglove::Point3* point = line->add_points();
    point->set_x(p.x() + t * v.x());
    point->set_y(p.y() + t * v.y());
    point->set_z(p.z() + t * v.z());
  }
  set_color(line->mutable_color());
  return update.SerializeAsString();
}

const char* detection_kind_name(msg::DetectionKind kind) {
  switch (kind) {
    case msg::DETECTION_OBSTACLE: return "obstacle";
    case msg::DETECTION_PERSON: return "person";
    case msg::DETECTION_GATE: return "gate";
  }
  return "obstacle";
}

std::string to_foxglove_detections(const msg::Detections& detections) {
  ::foxglove::SceneUpdate update;
  ::foxglove::SceneEntityDeletion* deletion = update.add_deletions();
  set_time(deletion->mutable_timestamp(), detections.header().stamp());
  deletion->set_type(::foxglove::SceneEntityDeletion::ALL);
  const std::string source = detections.source();
  std::size_t index = 0;
  for (const msg::Detection& d : detections.detections()) {
    ::foxglove::SceneEntity* entity = update.add_entities();
    set_time(entity->mutable_timestamp(), detections.header().stamp());
    entity->set_frame_id(detections.header().frame_id().to_string());
    entity->set_id(source + "/" + std::to_string(index++));
    const auto add_metadata = [entity](const std::string& key, const std::string& value) {
      ::foxglove::KeyValuePair* kv = entity->add_metadata();
      kv->set_key(key);
      kv->set_value(value);
    };
    const char* kind = detection_kind_name(d.kind());
    add_metadata("kind", kind);
    add_metadata("confidence", std::to_string(d.confidence()));
    add_metadata("points", std::to_string(d.points()));
    const double r = d.kind() == msg::DETECTION_PERSON ? 0.9 : d.kind() == msg::DETECTION_GATE ? 0.6 : 1.0;
    const double g = d.kind() == msg::DETECTION_PERSON ? 0.1 : d.kind() == msg::DETECTION_GATE ? 0.3 : 0.55;
    const double b = d.kind() == msg::DETECTION_PERSON ? 0.1 : d.kind() == msg::DETECTION_GATE ? 1.0 : 0.0;
    const auto set_pose = [](::foxglove::Pose* out, const msg::Vector3& p, const msg::Quaternion& q) {
      out->mutable_position()->set_x(p.x());
      out->mutable_position()->set_y(p.y());
      out->mutable_position()->set_z(p.z());
      out->mutable_orientation()->set_x(q.x());
      out->mutable_orientation()->set_y(q.y());
      out->mutable_orientation()->set_z(q.z());
      out->mutable_orientation()->set_w(q.w());
    };
    ::foxglove::CubePrimitive* cube = entity->add_cubes();
    set_pose(cube->mutable_pose(), d.pose().position(), d.pose().orientation());
    cube->mutable_size()->set_x(d.size().x());
    cube->mutable_size()->set_y(d.size().y());
    cube->mutable_size()->set_z(d.size().z());
    cube->mutable_color()->set_r(r);
    cube->mutable_color()->set_g(g);
    cube->mutable_color()->set_b(b);
    cube->mutable_color()->set_a(0.5);
    ::foxglove::TextPrimitive* text = entity->add_texts();
    msg::Vector3 above = d.pose().position();
    above.z(above.z() + 0.5 * d.size().z() + 0.3);
    msg::Quaternion identity;
    identity.w(1.0);
    set_pose(text->mutable_pose(), above, identity);
    text->set_billboard(true);
    text->set_font_size(14);
    text->set_scale_invariant(true);
    text->mutable_color()->set_r(1.0);
    text->mutable_color()->set_g(1.0);
    text->mutable_color()->set_b(1.0);
    text->mutable_color()->set_a(1.0);
    char confidence[16];
    std::snprintf(confidence, sizeof confidence, "%.2f", d.confidence());
    text->set_text(std::string(kind) + " " + confidence + ": " + d.label());
  }
  return update.SerializeAsString();
}

std::string to_foxglove_log(const msg::LogRecord& record) {
  using L = ::foxglove::Log;
  ::foxglove::Log out;
  set_time(out.mutable_timestamp(), record.header().stamp());
  switch (record.level()) {
    case msg::LOG_DEBUG: out.set_level(L::DEBUG); break;
    case msg::LOG_INFO: out.set_level(L::INFO); break;
    case msg::LOG_WARN: out.set_level(L::WARNING); break;
    case msg::LOG_ERROR: out.set_level(L::ERROR); break;
    case msg::LOG_FATAL: out.set_level(L::FATAL); break;
  }
  std::string name;
  for (const std::string* part : {&record.host(), &record.process(), &record.component_name()}) {
    if (!part->empty()) name += (name.empty() ? "" : "/") + *part;
  }
  out.set_name(name);
  out.set_message(record.text());
  return out.SerializeAsString();
}

}  // namespace flisp::monitor_web

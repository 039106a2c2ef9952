// open_bag_source on bags python3-rosbag wrote (none, bz2, lz4; an Ouster-like
// organized cloud with padding, a plain unorganized one, Imu): every message
// compared field by field with what python wrote, the CDR compared with what
// the generated type support (our DDS writers) puts on the wire.
#include <catch2/catch.hpp>

#include <fastdds/rtps/common/SerializedPayload.h>

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "components/point_cloud_utils/point_cloud_fields.h"
#include "components/rosbag/bag_error.h"
#include "components/rosbag/bag_source.h"
#include "core/introspection/cdr_decoder.h"
#include "core/introspection/idl_parser.h"
#include "core/type_info.h"
#include "flisp/msg/imuPubSubTypes.h"
#include "flisp/msg/point_cloudPubSubTypes.h"
#include "tests/rosbag/bag_test_files.h"

namespace flisp::rosbag {
namespace {

using Catch::Contains;
using core::JsonNode;

/// `bytes` through the generated type support, as a DDS reader would take them.
template <class PubSubType, class Msg>
Msg from_wire(const std::vector<uint8_t>& bytes) {
  PubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<uint32_t>(bytes.size()));
  std::memcpy(payload.data, bytes.data(), bytes.size());
  payload.length = static_cast<uint32_t>(bytes.size());
  Msg message;
  REQUIRE(type.deserialize(&payload, &message));
  return message;
}

/// What our DDS writers put on the wire for `message`.
template <class PubSubType, class Msg>
std::vector<uint8_t> to_wire(Msg& message) {
  PubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&message)());
  REQUIRE(type.serialize(&message, &payload));
  return std::vector<uint8_t>(payload.data, payload.data + payload.length);
}

void check_header(const msg::Header& header, const JsonNode& want) {
  CHECK(header.seq() == want.at("seq").number);
  CHECK(header.stamp().sec() == want.at("stamp_sec").number);
  CHECK(header.stamp().nanosec() == want.at("stamp_nsec").number);
  CHECK(header.frame_id().to_string() == want.at("frame_id").text);
}

void check_numbers(const double* got, const JsonNode& want, const std::string& name) {
  const auto& elements = want.at(name).elements;
  for (std::size_t i = 0; i < elements.size(); ++i) {
    INFO(name << "[" << i << "]");
    CHECK(got[i] == elements[i].number);  // exact: JSON keeps python's repr
  }
}

void check_cloud(const recording::RecordedMessage& message, const JsonNode& want) {
  msg::PointCloud cloud = from_wire<msg::PointCloudPubSubType, msg::PointCloud>(message.data);
  check_header(cloud.header(), want);
  CHECK(cloud.height() == want.at("height").number);
  CHECK(cloud.width() == want.at("width").number);
  CHECK(cloud.is_bigendian() == want.at("is_bigendian").boolean);
  CHECK(cloud.point_step() == want.at("point_step").number);
  CHECK(cloud.row_step() == want.at("row_step").number);
  CHECK(cloud.is_dense() == want.at("is_dense").boolean);
  CHECK(cloud.data().size() == want.at("data_size").number);
  CHECK(test::fnv1a64(cloud.data().data(), cloud.data().size()) == want.at("data_fnv1a64").text);
  const auto& fields = want.at("fields").elements;
  REQUIRE(cloud.fields().size() == fields.size());
  for (std::size_t i = 0; i < fields.size(); ++i) {
    const msg::PointField& field = cloud.fields()[i];
    CHECK(field.name().to_string() == fields[i].at("name").text);
    CHECK(field.offset() == fields[i].at("offset").number);
    CHECK(static_cast<int>(field.datatype()) + 1 == fields[i].at("datatype").number);  // ROS counts from 1
    CHECK(field.count() == fields[i].at("count").number);
  }
  // The layout is usable as copied: the first point's x, y, z by field name.
  std::vector<double> xyz;
  cloud::for_each_xyz(cloud, [&](double x, double y, double z) {
    if (xyz.empty()) xyz = {x, y, z};
  });
  check_numbers(xyz.data(), want, "first_xyz");
  CHECK(message.data == to_wire<msg::PointCloudPubSubType>(cloud));
}

void check_imu(const recording::RecordedMessage& message, const JsonNode& want) {
  msg::Imu imu = from_wire<msg::ImuPubSubType, msg::Imu>(message.data);
  check_header(imu.header(), want);
  const double orientation[] = {imu.orientation().x(), imu.orientation().y(), imu.orientation().z(),
                                imu.orientation().w()};
  check_numbers(orientation, want, "orientation");
  const double angular[] = {imu.angular_velocity().x(), imu.angular_velocity().y(), imu.angular_velocity().z()};
  check_numbers(angular, want, "angular_velocity");
  const double linear[] = {imu.linear_acceleration().x(), imu.linear_acceleration().y(),
                           imu.linear_acceleration().z()};
  check_numbers(linear, want, "linear_acceleration");
  check_numbers(imu.orientation_covariance().data(), want, "orientation_covariance");
  check_numbers(imu.angular_velocity_covariance().data(), want, "angular_velocity_covariance");
  check_numbers(imu.linear_acceleration_covariance().data(), want, "linear_acceleration_covariance");
  CHECK(message.data == to_wire<msg::ImuPubSubType>(imu));
}

TEST_CASE("every message of python3-rosbag's bags, field by field", "[rosbag][source]") {
  for (const std::string& name : test::bag_names()) {
    INFO(name);
    const JsonNode want = test::expected(name);
    const auto source = open_bag_source(test::bag_path(name), {});
    // Every PointCloud2 and Imu topic in connection order, minus the '/'; not /notes.
    const auto& topics = source->topics();
    REQUIRE(topics.size() == 3);
    CHECK(topics[0].topic == "os1_cloud_node/points");
    CHECK(topics[1].topic == "plain/points");
    CHECK(topics[2].topic == "os1_cloud_node/imu");
    for (const auto& topic : topics) {
      const core::TypeInfo& info =
          core::type_info_by_name(topic.topic == "os1_cloud_node/imu" ? "flisp::msg::Imu" : "flisp::msg::PointCloud");
      CHECK(topic.dds_type_name == info.dds_type_name);
      CHECK(topic.idl_text == info.idl_text);
    }
    recording::RecordedMessage message;
    std::size_t compared = 0;
    for (const JsonNode& entry : want.at("messages").elements) {
      const std::string& bag_topic = entry.at("topic").text;
      if (bag_topic == "/notes") continue;
      INFO("message " << compared << " on " << bag_topic);
      REQUIRE(source->next(message));
      REQUIRE(message.topic_index < topics.size());
      CHECK("/" + topics[message.topic_index].topic == bag_topic);
      CHECK(message.log_time_ns == test::json_time_ns(entry, "time"));
      CHECK(message.publish_time_ns == test::json_time_ns(entry, "stamp"));
      if (bag_topic == "/os1_cloud_node/imu") {
        check_imu(message, entry);
      } else {
        check_cloud(message, entry);
      }
      ++compared;
    }
    CHECK(compared == 30);
    CHECK_FALSE(source->next(message));
  }
}

TEST_CASE("the topics' IDL text decodes the messages (what a generic tool sees)", "[rosbag][source]") {
  const auto source = open_bag_source(test::bag_path("ouster_lz4"), {});
  recording::RecordedMessage message;
  REQUIRE(source->next(message));
  const recording::RecordedTopic& topic = source->topics()[message.topic_index];
  const std::string idl_name = core::split_dds_type_name(topic.dds_type_name).idl_name;
  const introspection::TypeTable types = introspection::parse_idl(topic.idl_text, idl_name);
  const introspection::Value value = introspection::decode_cdr(types, idl_name, message.data.data(), message.data.size());
  CHECK(value.find("height")->as_uint() == 16);
  CHECK(value.find("point_step")->as_uint() == 48);
  CHECK(value.find("fields[6].name")->as_string() == "ring");
  CHECK(value.find("fields[6].datatype")->enum_name() == "POINT_FIELD_UINT16");
  CHECK(value.find("header.frame_id")->as_string() == "os1_lidar");
}

TEST_CASE("a selection renames topics and leaves the others out", "[rosbag][source]") {
  BagTopicSelection selection;
  selection.topics = {parse_bag_topic_mapping("/os1_cloud_node/imu=ugv/imu"),
                      parse_bag_topic_mapping("/os1_cloud_node/points=ugv/lidar/points")};
  const auto source = open_bag_source(test::bag_path("ouster_bz2"), selection);
  REQUIRE(source->topics().size() == 2);
  CHECK(source->topics()[0].topic == "ugv/imu");
  CHECK(source->topics()[1].topic == "ugv/lidar/points");
  std::vector<std::size_t> counts(2, 0);
  recording::RecordedMessage message;
  int64_t last = 0;
  while (source->next(message)) {
    ++counts.at(message.topic_index);
    CHECK(message.log_time_ns >= last);  // the bag's record times are out of order; ours are sorted
    last = message.log_time_ns;
  }
  CHECK(counts == std::vector<std::size_t>{20, 5});
}

TEST_CASE("seek restarts at the first message at or after a time", "[rosbag][source]") {
  const auto source = open_bag_source(test::bag_path("ouster_none"), {});
  std::vector<int64_t> times;
  recording::RecordedMessage message;
  while (source->next(message)) times.push_back(message.log_time_ns);
  REQUIRE(times.size() == 30);
  CHECK(source->start_time_ns() == times.front());
  CHECK(source->end_time_ns() == times.back());
  source->seek(times[17]);
  REQUIRE(source->next(message));
  CHECK(message.log_time_ns == times[17]);
  source->seek(times[17] - 1);
  REQUIRE(source->next(message));
  CHECK(message.log_time_ns == times[17]);
  source->seek(times.back() + 1);
  CHECK_FALSE(source->next(message));
  source->seek(0);
  REQUIRE(source->next(message));
  CHECK(message.log_time_ns == times.front());
}

TEST_CASE("selections the bag cannot satisfy are refused with the reason", "[rosbag][source]") {
  const std::string path = test::bag_path("ouster_lz4");
  auto refusal = [&](const std::vector<std::string>& mappings) {
    BagTopicSelection selection;
    for (const std::string& text : mappings) selection.topics.push_back(parse_bag_topic_mapping(text));
    try {
      open_bag_source(path, selection);
    } catch (const std::invalid_argument& error) {
      return std::string(error.what());
    }
    return std::string("(accepted)");
  };
  CHECK_THAT(refusal({"/notes=notes"}),
             Contains("topic /notes: type std_msgs/String is not imported (only sensor_msgs/PointCloud2, sensor_msgs/Imu)"));
  CHECK_THAT(refusal({"/missing"}), Contains("no topic /missing in the bag; it has /notes (std_msgs/String), "
                                             "/os1_cloud_node/imu (sensor_msgs/Imu)"));
  CHECK_THAT(refusal({"/plain/points=a", "/os1_cloud_node/points=a"}), Contains("two bag topics map to a"));
  CHECK_THAT(refusal({"/plain/points=a", "/plain/points=b"}), Contains("bag topic /plain/points is selected twice"));
}

TEST_CASE("ill-formed messages are errors naming the record, the byte and the field", "[rosbag][source]") {
  const std::string path = test::bags_dir() + "/bad_messages.bag";
  auto error_of = [&](const std::string& topic) {
    BagTopicSelection selection;
    selection.topics.push_back(parse_bag_topic_mapping(topic));
    try {
      const auto source = open_bag_source(path, selection);
      recording::RecordedMessage message;
      while (source->next(message)) {
      }
    } catch (const std::exception& error) {
      return std::string(error.what());
    }
    return std::string("(read)");
  };
  const std::string record = path + ": byte ";
  CHECK_THAT(error_of("/bad/row_step"), Contains(record) && Contains("of the chunk at byte 4117: message data record: "
                                                                     "sensor_msgs/PointCloud2 on /bad/row_step: byte ") &&
                                            Contains("data has 48 bytes, row_step * height = 60"));
  CHECK_THAT(error_of("/bad/datatype"), Contains("byte 66 of the message: field 'z' has datatype 9"));
  CHECK_THAT(error_of("/bad/offset"), Contains("field 'z' ends at byte 14 of a 12-byte point"));
  CHECK_THAT(error_of("/bad/truncated_imu"),
             Contains("byte 304 of the message: linear_acceleration_covariance: needs 8 bytes, the message has 0 left"));
  CHECK_THAT(error_of("/bad/long_imu"), Contains("byte 312 of the message: 1 bytes left over after the last field"));
  CHECK_THAT(error_of("/bad/md5"), Contains("type sensor_msgs/Imu has md5sum 00000000000000000000000000000000, not "
                                            "6a62c6daae103f4ff57a132d6f95cec2"));
}

}  // namespace
}  // namespace flisp::rosbag

// decode_cdr against real Fast DDS 2.9 / Fast CDR output of our generated types,
// hand-made big-endian buffers, and malformed input.
#include <catch2/catch.hpp>

#include <fastcdr/Cdr.h>
#include <fastcdr/FastBuffer.h>
#include <fastdds/rtps/common/SerializedPayload.h>
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "core/introspection/cdr_decoder.h"
#include "core/introspection/idl_parser.h"
#include "core/introspection/value_render.h"
#include "core/type_info.h"
#include "flisp/msg/geometryPubSubTypes.h"
#include "flisp/msg/healthPubSubTypes.h"
#include "flisp/msg/imagePubSubTypes.h"
#include "flisp/msg/imuPubSubTypes.h"
#include "flisp/msg/pathPubSubTypes.h"
#include "flisp/msg/point_cloudPubSubTypes.h"

namespace fi = flisp::introspection;
namespace msg = flisp::msg;
using Bytes = std::vector<std::uint8_t>;

namespace {

/// The payload Fast DDS would send for `message` (encapsulation header included).
template <class PubSubType, class Msg>
Bytes serialize(Msg& message) {
  PubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&message)());
  REQUIRE(type.serialize(&message, &payload));
  return Bytes(payload.data, payload.data + payload.length);
}

/// As serialize(), but big endian, with Fast CDR driven directly.
template <class Msg>
Bytes serialize_big_endian(const Msg& message) {
  std::vector<char> buffer(Msg::getCdrSerializedSize(message) + 4);
  eprosima::fastcdr::FastBuffer fast_buffer(buffer.data(), buffer.size());
  eprosima::fastcdr::Cdr cdr(fast_buffer, eprosima::fastcdr::Cdr::BIG_ENDIANNESS,
                             eprosima::fastcdr::Cdr::DDS_CDR);
  cdr.serialize_encapsulation();
  message.serialize(cdr);
  return Bytes(buffer.begin(), buffer.begin() + static_cast<std::ptrdiff_t>(cdr.getSerializedDataLength()));
}

/// Decodes with the type's self-contained IDL from the type registry.
template <class Msg>
fi::Value decode(const Bytes& bytes) {
  const flisp::core::TypeInfo& info = flisp::core::type_info<Msg>();
  const fi::TypeTable types = fi::parse_idl(info.idl_text, info.idl_name);
  return fi::decode_cdr(types, info.idl_name, bytes.data(), bytes.size());
}

const fi::Value& at(const fi::Value& value, const std::string& path) {
  const fi::Value* found = value.find(path);
  if (found == nullptr) FAIL("no value at " << path);
  return *found;
}

template <class Msg>
std::string decode_error(const Bytes& bytes) {
  try {
    decode<Msg>(bytes);
  } catch (const fi::DecodeError& error) {
    return error.what();
  }
  return "(no error)";
}

/// Offset of the first occurrence of `text` (with its NUL) in `bytes`.
std::size_t find_string(const Bytes& bytes, const std::string& text) {
  const auto it = std::search(bytes.begin(), bytes.end(), text.c_str(), text.c_str() + text.size() + 1);
  REQUIRE(it != bytes.end());
  return static_cast<std::size_t>(it - bytes.begin());
}

void put_u32_le(Bytes& bytes, std::size_t offset, std::uint32_t value) {
  for (int i = 0; i < 4; ++i) bytes[offset + i] = static_cast<std::uint8_t>(value >> (8 * i));
}

void fill_header(msg::Header& header, std::int32_t sec, const std::string& frame_id, std::uint32_t seq) {
  header.stamp().sec(sec);
  header.stamp().nanosec(999999999);
  header.frame_id(frame_id);
  header.seq(seq);
}

void check_header(const fi::Value& header, std::int32_t sec, const std::string& frame_id, std::uint32_t seq) {
  CHECK(at(header, "stamp.sec").as_int() == sec);
  CHECK(at(header, "stamp.nanosec").as_uint() == 999999999u);
  CHECK(at(header, "frame_id").as_string() == frame_id);
  CHECK(at(header, "seq").as_uint() == seq);
}

msg::PointCloud make_cloud() {
  msg::PointCloud cloud;
  fill_header(cloud.header(), -5, "os_lidar", 7);
  cloud.height(2);
  cloud.width(3);
  const char* names[] = {"x", "y", "intensity"};
  for (std::uint32_t i = 0; i < 3; ++i) {
    msg::PointField field;
    field.name(names[i]);
    field.offset(4 * i);
    field.datatype(i == 2 ? msg::POINT_FIELD_UINT16 : msg::POINT_FIELD_FLOAT32);
    field.count(1);
    cloud.fields().push_back(field);
  }
  cloud.is_bigendian(false);
  cloud.point_step(12);
  cloud.row_step(36);
  for (int i = 0; i < 72; ++i) cloud.data().push_back(static_cast<std::uint8_t>(i * 7));
  cloud.is_dense(true);
  return cloud;
}

msg::ComponentHealth make_health() {
  msg::ComponentHealth health;
  fill_header(health.header(), 1700000000, "", 0);
  health.host("ugv-1");
  health.process("perception");
  health.pid(4242);
  health.component_name("planner");
  health.component_type("flisp::FlispPlanner");
  health.state(msg::COMPONENT_FAILED);
  health.message("stale input: no cloud for 0.5 s");
  health.handler_calls(0xfffffffffffffff0ull);
  health.handler_time_p50(0.001);
  health.handler_time_p99(0.25);
  health.cpu_fraction(1.5);
  for (int i = 0; i < 2; ++i) {
    msg::PortHealth port;
    port.port(i == 0 ? "cloud" : "path");
    port.topic(i == 0 ? "/ugv/cloud" : "/ugv/path");
    port.type_name("flisp::msg::PointCloud#0123456789abcdef");
    port.direction(i == 0 ? msg::PORT_INPUT : msg::PORT_OUTPUT);
    port.messages(1000 + i);
    port.dropped(i);
    port.local_peers(1);
    port.remote_peers(2);
    port.route("shm");
    health.ports().push_back(port);
  }
  return health;
}

msg::PoseWithCovarianceStamped make_pose() {
  msg::PoseWithCovarianceStamped pose;
  fill_header(pose.header(), 3, "map", 11);
  pose.pose().position().x(1.5);
  pose.pose().position().y(-2.25);
  pose.pose().position().z(1e-300);
  pose.pose().orientation().x(0.0);
  pose.pose().orientation().y(0.0);
  pose.pose().orientation().z(0.7071067811865476);
  pose.pose().orientation().w(0.7071067811865476);
  for (std::size_t i = 0; i < 36; ++i) pose.covariance()[i] = static_cast<double>(i) * 0.5 - 3.0;
  return pose;
}

}  // namespace

TEST_CASE("PointCloud decodes field by field", "[introspection][cdr]") {
  msg::PointCloud cloud = make_cloud();
  const fi::Value value = decode<msg::PointCloud>(serialize<msg::PointCloudPubSubType>(cloud));
  check_header(at(value, "header"), -5, "os_lidar", 7);
  CHECK(at(value, "height").as_uint() == 2);
  CHECK(at(value, "width").as_uint() == 3);
  REQUIRE(at(value, "fields").elements().size() == 3);
  for (std::size_t i = 0; i < 3; ++i) {
    const fi::Value& field = at(value, "fields[" + std::to_string(i) + "]");
    CHECK(at(field, "name").as_string() == cloud.fields()[i].name().to_string());
    CHECK(at(field, "offset").as_uint() == 4 * i);
    CHECK(at(field, "datatype").enum_name() == (i == 2 ? "POINT_FIELD_UINT16" : "POINT_FIELD_FLOAT32"));
    CHECK(at(field, "datatype").enum_number() == (i == 2 ? 3u : 6u));
    CHECK(at(field, "count").as_uint() == 1);
  }
  CHECK(at(value, "is_bigendian").as_bool() == false);
  CHECK(at(value, "point_step").as_uint() == 12);
  CHECK(at(value, "row_step").as_uint() == 36);
  CHECK(at(value, "data").as_bytes() == cloud.data());
  CHECK(at(value, "is_dense").as_bool() == true);
  // Field order is declaration order.
  std::vector<std::string> names;
  for (const fi::Field& field : value.fields()) names.push_back(field.name);
  CHECK(names == std::vector<std::string>{"header", "height", "width", "fields", "is_bigendian", "point_step",
                                          "row_step", "data", "is_dense"});
}

TEST_CASE("Imu decodes quaternion, vectors and covariance arrays", "[introspection][cdr]") {
  msg::Imu imu;
  fill_header(imu.header(), 100, "imu_link", 5);
  imu.orientation().x(0.1);
  imu.orientation().y(0.2);
  imu.orientation().z(0.3);
  imu.orientation().w(0.9);
  imu.angular_velocity().z(-0.5);
  imu.linear_acceleration().z(9.81);
  for (std::size_t i = 0; i < 9; ++i) {
    imu.orientation_covariance()[i] = -1.0 + static_cast<double>(i);
    imu.angular_velocity_covariance()[i] = 1e-3 * static_cast<double>(i);
    imu.linear_acceleration_covariance()[i] = 1e6 * static_cast<double>(i);
  }
  const fi::Value value = decode<msg::Imu>(serialize<msg::ImuPubSubType>(imu));
  check_header(at(value, "header"), 100, "imu_link", 5);
  CHECK(at(value, "orientation.x").as_double() == 0.1);
  CHECK(at(value, "orientation.y").as_double() == 0.2);
  CHECK(at(value, "orientation.z").as_double() == 0.3);
  CHECK(at(value, "orientation.w").as_double() == 0.9);
  CHECK(at(value, "angular_velocity.x").as_double() == 0.0);
  CHECK(at(value, "angular_velocity.z").as_double() == -0.5);
  CHECK(at(value, "linear_acceleration.z").as_double() == 9.81);
  for (std::size_t i = 0; i < 9; ++i) {
    const std::string index = "[" + std::to_string(i) + "]";
    CHECK(at(value, "orientation_covariance" + index).as_double() == imu.orientation_covariance()[i]);
    CHECK(at(value, "angular_velocity_covariance" + index).as_double() ==
          imu.angular_velocity_covariance()[i]);
    CHECK(at(value, "linear_acceleration_covariance" + index).as_double() ==
          imu.linear_acceleration_covariance()[i]);
  }
  CHECK(at(value, "orientation_covariance").elements().size() == 9);
}

TEST_CASE("Path decodes a sequence of nested structs", "[introspection][cdr]") {
  msg::Path path;
  fill_header(path.header(), 42, "odom", 9);
  for (int i = 0; i < 5; ++i) {
    msg::PoseStamped pose;
    fill_header(pose.header(), i, "frame" + std::to_string(i), static_cast<std::uint32_t>(100 + i));
    pose.pose().position().x(i * 1.25);
    pose.pose().position().y(-i * 0.5);
    pose.pose().orientation().w(1.0);
    path.poses().push_back(pose);
  }
  path.status(msg::PATH_PARTIAL);
  path.reason("horizon not reached");
  const fi::Value value = decode<msg::Path>(serialize<msg::PathPubSubType>(path));
  check_header(at(value, "header"), 42, "odom", 9);
  REQUIRE(at(value, "poses").elements().size() == 5);
  for (int i = 0; i < 5; ++i) {
    const std::string pose = "poses[" + std::to_string(i) + "]";
    check_header(at(value, pose + ".header"), i, "frame" + std::to_string(i),
                 static_cast<std::uint32_t>(100 + i));
    CHECK(at(value, pose + ".pose.position.x").as_double() == i * 1.25);
    CHECK(at(value, pose + ".pose.position.y").as_double() == -i * 0.5);
    CHECK(at(value, pose + ".pose.position.z").as_double() == 0.0);
    CHECK(at(value, pose + ".pose.orientation.w").as_double() == 1.0);
  }
  CHECK(at(value, "status").enum_name() == "PATH_PARTIAL");
  CHECK(at(value, "status").as_double() == 1.0);
  CHECK(at(value, "reason").as_string() == "horizon not reached");
}

TEST_CASE("ComponentHealth decodes enums, strings and 64-bit counters", "[introspection][cdr]") {
  msg::ComponentHealth health = make_health();
  const fi::Value value = decode<msg::ComponentHealth>(serialize<msg::ComponentHealthPubSubType>(health));
  check_header(at(value, "header"), 1700000000, "", 0);
  CHECK(at(value, "host").as_string() == "ugv-1");
  CHECK(at(value, "process").as_string() == "perception");
  CHECK(at(value, "pid").as_uint() == 4242);
  CHECK(at(value, "component_name").as_string() == "planner");
  CHECK(at(value, "component_type").as_string() == "flisp::FlispPlanner");
  CHECK(at(value, "state").enum_name() == "COMPONENT_FAILED");
  CHECK(at(value, "state").enum_number() == 4);
  CHECK(at(value, "message").as_string() == "stale input: no cloud for 0.5 s");
  CHECK(at(value, "handler_calls").as_uint() == 0xfffffffffffffff0ull);
  CHECK(at(value, "handler_time_p50").as_double() == 0.001);
  CHECK(at(value, "handler_time_p99").as_double() == 0.25);
  CHECK(at(value, "cpu_fraction").as_double() == 1.5);
  REQUIRE(at(value, "ports").elements().size() == 2);
  for (std::size_t i = 0; i < 2; ++i) {
    const fi::Value& port = at(value, "ports[" + std::to_string(i) + "]");
    CHECK(at(port, "port").as_string() == health.ports()[i].port());
    CHECK(at(port, "topic").as_string() == health.ports()[i].topic());
    CHECK(at(port, "type_name").as_string() == "flisp::msg::PointCloud#0123456789abcdef");
    CHECK(at(port, "direction").enum_name() == (i == 0 ? "PORT_INPUT" : "PORT_OUTPUT"));
    CHECK(at(port, "messages").as_uint() == 1000 + i);
    CHECK(at(port, "dropped").as_uint() == i);
    CHECK(at(port, "local_peers").as_uint() == 1);
    CHECK(at(port, "remote_peers").as_uint() == 2);
    CHECK(at(port, "route").as_string() == "shm");
  }
}

TEST_CASE("PoseWithCovarianceStamped decodes its 36-element array", "[introspection][cdr]") {
  msg::PoseWithCovarianceStamped pose = make_pose();
  const fi::Value value =
      decode<msg::PoseWithCovarianceStamped>(serialize<msg::PoseWithCovarianceStampedPubSubType>(pose));
  check_header(at(value, "header"), 3, "map", 11);
  CHECK(at(value, "pose.position.x").as_double() == 1.5);
  CHECK(at(value, "pose.position.y").as_double() == -2.25);
  CHECK(at(value, "pose.position.z").as_double() == 1e-300);
  CHECK(at(value, "pose.orientation.z").as_double() == 0.7071067811865476);
  CHECK(at(value, "pose.orientation.w").as_double() == 0.7071067811865476);
  REQUIRE(at(value, "covariance").elements().size() == 36);
  for (std::size_t i = 0; i < 36; ++i) {
    CHECK(at(value, "covariance[" + std::to_string(i) + "]").as_double() == pose.covariance()[i]);
  }
}

TEST_CASE("a 1 MB image decodes to one byte buffer", "[introspection][cdr]") {
  msg::Image image;
  fill_header(image.header(), 1, "camera", 2);
  image.height(512);
  image.width(512);
  image.encoding("rgba8");
  image.step(2048);
  image.data().resize(1 << 20);
  for (std::size_t i = 0; i < image.data().size(); ++i) image.data()[i] = static_cast<std::uint8_t>(i * 31);
  const fi::Value value = decode<msg::Image>(serialize<msg::ImagePubSubType>(image));
  CHECK(at(value, "data").as_bytes() == image.data());
  CHECK(at(value, "encoding").as_string() == "rgba8");
  CHECK_THAT(fi::to_yaml(value), Catch::Contains("data: <1048576 bytes>"));
}

TEST_CASE("a default message of every registered type decodes", "[introspection][cdr]") {
  for (const flisp::core::TypeInfo& info : flisp::core::registered_types()) {
    INFO(info.idl_name);
    std::unique_ptr<eprosima::fastdds::dds::TopicDataType> type(info.make_type_support());
    void* data = info.create_data();
    eprosima::fastrtps::rtps::SerializedPayload_t payload(type->getSerializedSizeProvider(data)());
    REQUIRE(type->serialize(data, &payload));
    info.delete_data(data);
    const fi::TypeTable types = fi::parse_idl(info.idl_text, info.idl_name);
    const fi::Value value = fi::decode_cdr(types, info.idl_name, payload.data, payload.length);
    CHECK(value.fields().size() == types.get_struct(info.idl_name).members.size());
  }
}

TEST_CASE("big-endian Fast CDR output decodes to the same values", "[introspection][cdr]") {
  msg::ComponentHealth health = make_health();
  const Bytes little = serialize<msg::ComponentHealthPubSubType>(health);
  const Bytes big = serialize_big_endian(health);
  REQUIRE(big[1] == 0x00);
  REQUIRE(little[1] == 0x01);
  const fi::RenderOptions all{0, false};
  CHECK(fi::to_json(decode<msg::ComponentHealth>(big), all) ==
        fi::to_json(decode<msg::ComponentHealth>(little), all));

  msg::PoseWithCovarianceStamped pose = make_pose();
  CHECK(fi::to_json(decode<msg::PoseWithCovarianceStamped>(serialize_big_endian(pose)), all) ==
        fi::to_json(
            decode<msg::PoseWithCovarianceStamped>(serialize<msg::PoseWithCovarianceStampedPubSubType>(pose)),
            all));
}

TEST_CASE("a hand-made big-endian buffer decodes with CDR alignment", "[introspection][cdr]") {
  const fi::TypeTable types = fi::parse_idl(R"(
    module t {
      enum Mode { OFF, ON };
      struct S { octet a; uint32 b; int64 c; string s; int16 d; double e; Mode m; float f; boolean g; char h; };
    };
  )");
  const Bytes bytes = {
      0x00, 0x00, 0x00, 0x00,                          // CDR_BE, options
      0xab, 0x00, 0x00, 0x00,                          // a, pad to 4
      0x01, 0x02, 0x03, 0x04,                          // b
      0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xfe,  // c = -2 (offset 8: already aligned)
      0x00, 0x00, 0x00, 0x03, 'h',  'i',  0x00,        // s = "hi"
      0x00,                                            // pad to 2
      0x80, 0x00,                                      // d = -32768
      0x00, 0x00, 0x00, 0x00, 0x00, 0x00,              // pad to 8 (offset 32)
      0x40, 0x09, 0x21, 0xfb, 0x54, 0x44, 0x2d, 0x18,  // e = pi
      0x00, 0x00, 0x00, 0x01,                          // m = ON
      0x3f, 0xc0, 0x00, 0x00,                          // f = 1.5f
      0x01, 'Z',                                       // g, h
  };
  const fi::Value value = fi::decode_cdr(types, "t::S", bytes.data(), bytes.size());
  CHECK(at(value, "a").as_uint() == 0xab);
  CHECK(at(value, "b").as_uint() == 0x01020304);
  CHECK(at(value, "c").as_int() == -2);
  CHECK(at(value, "s").as_string() == "hi");
  CHECK(at(value, "d").as_int() == -32768);
  CHECK(at(value, "e").as_double() == 3.141592653589793);
  CHECK(at(value, "m").enum_name() == "ON");
  CHECK(at(value, "f").as_double() == 1.5);
  CHECK(at(value, "f").is_single_precision());
  CHECK(at(value, "g").as_bool());
  CHECK(at(value, "h").as_string() == "Z");
}

TEST_CASE("typedefs, arrays of arrays, bounded types, inheritance and wide text", "[introspection][cdr]") {
  const fi::TypeTable types = fi::parse_idl(R"(
    typedef short Pair[2];
    struct Base { octet id; };
    struct S : Base { Pair grid[2]; sequence<sequence<octet>, 2> blobs; wstring wide; wchar w; string<4> name; };
  )");
  const Bytes bytes = {
      0x00, 0x01, 0x00, 0x00,                          // CDR_LE
      0x07, 0x00,                                      // id, pad to 2
      0x01, 0x00, 0x02, 0x00, 0x03, 0x00, 0x04, 0x00,  // grid
      0x00, 0x00,                                      // pad to 4
      0x02, 0x00, 0x00, 0x00,                          // blobs: 2
      0x01, 0x00, 0x00, 0x00, 0xaa,                    // [0] = {0xaa}
      0x00, 0x00, 0x00,                                // pad
      0x00, 0x00, 0x00, 0x00,                          // [1] = {}
      0x02, 0x00, 0x00, 0x00,                          // wide: 2 characters
      0xe9, 0x00, 0x00, 0x00, 0x00, 0xf6, 0x01, 0x00,  // U+00E9, U+1F600
      0x41, 0x00, 0x00, 0x00,                          // w = 'A'
      0x05, 0x00, 0x00, 0x00, 'a',  'b',  'c',  'd',  0x00,
  };
  const fi::Value value = fi::decode_cdr(types, "S", bytes.data(), bytes.size());
  CHECK(at(value, "id").as_uint() == 7);
  CHECK(at(value, "grid[0][0]").as_int() == 1);
  CHECK(at(value, "grid[1][1]").as_int() == 4);
  CHECK(at(value, "blobs[0]").as_bytes() == Bytes{0xaa});
  CHECK(at(value, "blobs[1]").as_bytes().empty());
  CHECK(at(value, "wide").as_string() == "\xc3\xa9\xf0\x9f\x98\x80");
  CHECK(at(value, "w").as_string() == "A");
  CHECK(at(value, "name").as_string() == "abcd");
  CHECK(value.fields().front().name == "id");  // base members first
}

TEST_CASE("recursive types decode up to the depth limit", "[introspection][cdr]") {
  const fi::TypeTable types =
      fi::parse_idl("struct Node; struct Node { octet tag; sequence<Node> children; };");
  // A chain of `levels` nodes, each with one child except the last.
  const auto chain = [](int levels) {
    Bytes bytes = {0x00, 0x01, 0x00, 0x00};
    for (int i = 0; i < levels; ++i) {
      bytes.push_back(static_cast<std::uint8_t>(i));
      bytes.insert(bytes.end(), {0x00, 0x00, 0x00});
      bytes.insert(bytes.end(), {static_cast<std::uint8_t>(i + 1 < levels ? 1 : 0), 0x00, 0x00, 0x00});
    }
    return bytes;
  };
  const Bytes shallow = chain(4);
  const fi::Value value = fi::decode_cdr(types, "Node", shallow.data(), shallow.size());
  CHECK(at(value, "children[0].children[0].children[0].tag").as_uint() == 3);
  // Each level is a struct and a sequence.
  const Bytes deep = chain(40);
  CHECK_THROWS_WITH(
      fi::decode_cdr(types, "Node", deep.data(), deep.size(), fi::DecodeOptions{20}),
      Catch::StartsWith("Node.children[0].children[0]") && Catch::Contains("nesting deeper than 20 levels"));
  CHECK_NOTHROW(fi::decode_cdr(types, "Node", deep.data(), deep.size(), fi::DecodeOptions{100}));
}

TEST_CASE("malformed buffers fail with field path and offset", "[introspection][cdr]") {
  msg::PointCloud cloud = make_cloud();
  const Bytes good = serialize<msg::PointCloudPubSubType>(cloud);

  SECTION("header") {
    CHECK(decode_error<msg::PointCloud>(Bytes{0x00, 0x01}) ==
          "PointCloud: buffer of 2 bytes is shorter than the 4-byte encapsulation header at offset 0");
    Bytes pl_cdr = good;
    pl_cdr[1] = 0x03;
    CHECK(decode_error<msg::PointCloud>(pl_cdr) ==
          "PointCloud: encapsulation 0x0003 (PL_CDR_LE) is not supported; only CDR_BE (0x0000) and CDR_LE "
          "(0x0001) are at offset 0");
    Bytes xcdr2 = good;
    xcdr2[1] = 0x07;
    CHECK_THAT(decode_error<msg::PointCloud>(xcdr2), Catch::Contains("0x0007 (CDR2_LE) is not supported"));
  }
  SECTION("string length beyond the buffer") {
    Bytes bad = good;
    const std::size_t name = find_string(bad, "intensity");
    put_u32_le(bad, name - 4, 0xffffffff);
    CHECK(decode_error<msg::PointCloud>(bad) ==
          "PointCloud.fields[2].name: string length 4294967295 exceeds remaining " +
              std::to_string(bad.size() - name) + " bytes at offset " + std::to_string(name - 4));
  }
  SECTION("sequence count beyond the buffer") {
    Bytes bad = good;
    const std::size_t count = find_string(bad, "x") - 8;  // fields count, then the first name's length
    put_u32_le(bad, count, 31);  // within the bound of 32, beyond the bytes left
    CHECK(decode_error<msg::PointCloud>(bad) ==
          "PointCloud.fields: sequence count 31 x 16 bytes minimum exceeds remaining " +
              std::to_string(bad.size() - count - 4) + " bytes at offset " + std::to_string(count));
  }
  SECTION("sequence count beyond the IDL bound") {
    Bytes bad = good;
    const std::size_t count = find_string(bad, "x") - 8;
    put_u32_le(bad, count, 100000000);
    CHECK(decode_error<msg::PointCloud>(bad) ==
          "PointCloud.fields: sequence count 100000000 exceeds its bound 32 at offset " +
              std::to_string(count));
  }
  SECTION("enum value out of range") {
    Bytes bad = good;
    const std::size_t datatype = find_string(bad, "x") + 8;  // "x\0", pad to 4, offset
    put_u32_le(bad, datatype, 8);
    CHECK(decode_error<msg::PointCloud>(bad) ==
          "PointCloud.fields[0].datatype: value 8 is not an enumerator of flisp::msg::PointFieldType at "
          "offset " +
              std::to_string(datatype));
  }
  SECTION("boolean neither 0 nor 1") {
    Bytes bad = good;
    bad.back() = 2;
    CHECK(decode_error<msg::PointCloud>(bad) ==
          "PointCloud.is_dense: boolean byte 2 is neither 0 nor 1 at offset " +
              std::to_string(bad.size() - 1));
  }
  SECTION("every truncation fails") {
    for (std::size_t size = 0; size < good.size(); ++size) {
      const Bytes truncated(good.begin(), good.begin() + static_cast<std::ptrdiff_t>(size));
      CHECK_THROWS_AS(decode<msg::PointCloud>(truncated), fi::DecodeError);
    }
    CHECK(decode_error<msg::PointCloud>(Bytes(good.begin(), good.end() - 1)) ==
          "PointCloud.is_dense: boolean needs 1 bytes, 0 remain at offset " +
              std::to_string(good.size() - 1));
  }
  SECTION("trailing bytes are ignored") {
    Bytes padded = good;
    padded.insert(padded.end(), {0, 0, 0});
    CHECK(fi::to_json(decode<msg::PointCloud>(padded)) == fi::to_json(decode<msg::PointCloud>(good)));
  }
}

TEST_CASE("bounds, mutable structs and unknown types are rejected", "[introspection][cdr]") {
  const fi::TypeTable types = fi::parse_idl(R"(
    struct Bounded { string<3> name; sequence<octet, 2> data; };
    @mutable struct Mutable { long x; };
  )");
  const Bytes long_name = {0x00, 0x01, 0x00, 0x00, 0x05, 0x00, 0x00, 0x00, 'a', 'b', 'c', 'd', 0x00};
  CHECK_THROWS_WITH(fi::decode_cdr(types, "Bounded", long_name.data(), long_name.size()),
                    "Bounded.name: string of 4 characters exceeds its bound 3 at offset 4");
  const Bytes long_data = {0x00, 0x01, 0x00, 0x00, 0x01, 0x00, 0x00, 0x00, 0x00, 0x00,
                           0x00, 0x00, 0x03, 0x00, 0x00, 0x00, 0x01, 0x02, 0x03};
  CHECK_THROWS_WITH(fi::decode_cdr(types, "Bounded", long_data.data(), long_data.size()),
                    "Bounded.data: sequence count 3 exceeds its bound 2 at offset 12");
  const Bytes x = {0x00, 0x01, 0x00, 0x00, 0x01, 0x00, 0x00, 0x00};
  CHECK_THROWS_WITH(
      fi::decode_cdr(types, "Mutable", x.data(), x.size()),
      "Mutable: struct Mutable is @mutable; its parameter-list encoding is not supported at offset 4");
  CHECK_THROWS_AS(fi::decode_cdr(types, "Missing", x.data(), x.size()), std::invalid_argument);
}

#include "components/rosbag/ros_sensor_msgs.h"

#include <cstdint>
#include <string>

#include "components/point_cloud_utils/point_cloud_fields.h"

namespace flisp::rosbag {

namespace {

// Bounds of flisp::msg types (idl/header.idl, idl/point_cloud.idl).
constexpr std::size_t kMaxFrameId = 255;
constexpr std::size_t kMaxFieldName = 63;
constexpr uint32_t kMaxFields = 32;
constexpr uint32_t kMaxCloudBytes = 16777216;

// std_msgs/Header: seq, stamp (u32 sec, u32 nsec), frame_id.
void read_header(RosMessageCursor& in, msg::Header& header) {
  header.seq(in.u32("header.seq"));
  const uint32_t sec = in.u32("header.stamp.sec");
  const uint32_t nsec = in.u32("header.stamp.nsec");
  if (sec > INT32_MAX) in.fail("header.stamp.sec " + std::to_string(sec) + " does not fit flisp's int32 seconds");
  if (nsec >= 1'000'000'000) in.fail("header.stamp.nsec " + std::to_string(nsec) + " is not below 1e9");
  header.stamp().sec(static_cast<int32_t>(sec));
  header.stamp().nanosec(nsec);
  header.frame_id(in.string("header.frame_id", kMaxFrameId));
}

// ROS PointField datatypes INT8 1 ... FLOAT64 8 are flisp's enum 0 ... 7 in the same order.
uint32_t datatype_bytes(msg::PointFieldType type) {
  static const uint32_t kBytes[] = {1, 1, 2, 2, 4, 4, 4, 8};
  return kBytes[static_cast<int>(type)];
}

void read_vector3(RosMessageCursor& in, msg::Vector3& v, const char* field) {
  v.x(in.f64(field));
  v.y(in.f64(field));
  v.z(in.f64(field));
}

void read_covariance(RosMessageCursor& in, std::array<double, 9>& covariance, const char* field) {
  for (double& value : covariance) value = in.f64(field);
}

}  // namespace

msg::PointCloud point_cloud_from_ros(const uint8_t* data, std::size_t size) {
  RosMessageCursor in(data, size);
  msg::PointCloud cloud;
  read_header(in, cloud.header());
  cloud.height(in.u32("height"));
  cloud.width(in.u32("width"));
  const uint32_t field_count = in.u32("fields");
  if (field_count > kMaxFields) {
    in.fail(std::to_string(field_count) + " fields, flisp::msg::PointCloud holds at most " + std::to_string(kMaxFields));
  }
  cloud.fields().resize(field_count);
  for (msg::PointField& field : cloud.fields()) {
    field.name(in.string("fields.name", kMaxFieldName));
    field.offset(in.u32("fields.offset"));
    const uint8_t datatype = in.u8("fields.datatype");
    if (datatype < 1 || datatype > 8) {
      in.fail("field '" + field.name().to_string() + "' has datatype " + std::to_string(datatype) + " (known: 1 INT8 ... 8 FLOAT64)");
    }
    field.datatype(static_cast<msg::PointFieldType>(datatype - 1));
    field.count(in.u32("fields.count"));
  }
  cloud.is_bigendian(in.u8("is_bigendian") != 0);
  cloud.point_step(in.u32("point_step"));
  cloud.row_step(in.u32("row_step"));
  const uint32_t data_size = in.u32("data");
  if (data_size > kMaxCloudBytes) {
    in.fail("data of " + std::to_string(data_size) + " bytes, flisp::msg::PointCloud holds at most " +
            std::to_string(kMaxCloudBytes));
  }
  const uint8_t* points = in.bytes(data_size, "data");
  cloud.data().assign(points, points + data_size);
  cloud.is_dense(in.u8("is_dense") != 0);
  in.expect_end();
  for (const msg::PointField& field : cloud.fields()) {
    const uint64_t end = uint64_t{field.offset()} + uint64_t{datatype_bytes(field.datatype())} * field.count();
    if (end > cloud.point_step()) {
      in.fail("field '" + field.name().to_string() + "' ends at byte " + std::to_string(end) + " of a " +
              std::to_string(cloud.point_step()) + "-byte point");
    }
  }
  const std::string geometry = cloud::check_geometry(cloud);
  if (!geometry.empty()) in.fail("inconsistent sizes (height " + std::to_string(cloud.height()) + ", width " +
                                 std::to_string(cloud.width()) + ", point_step " + std::to_string(cloud.point_step()) +
                                 "): " + geometry);
  return cloud;
}

msg::Imu imu_from_ros(const uint8_t* data, std::size_t size) {
  RosMessageCursor in(data, size);
  msg::Imu imu;
  read_header(in, imu.header());
  imu.orientation().x(in.f64("orientation"));
  imu.orientation().y(in.f64("orientation"));
  imu.orientation().z(in.f64("orientation"));
  imu.orientation().w(in.f64("orientation"));
  read_covariance(in, imu.orientation_covariance(), "orientation_covariance");
  read_vector3(in, imu.angular_velocity(), "angular_velocity");
  read_covariance(in, imu.angular_velocity_covariance(), "angular_velocity_covariance");
  read_vector3(in, imu.linear_acceleration(), "linear_acceleration");
  read_covariance(in, imu.linear_acceleration_covariance(), "linear_acceleration_covariance");
  in.expect_end();
  return imu;
}

}  // namespace flisp::rosbag

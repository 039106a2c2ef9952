// sensor_msgs/PointCloud2 and sensor_msgs/Imu (ROS 1 serialization, formats.md)
// into flisp::msg::PointCloud and flisp::msg::Imu, field by field
// (docs/rosbag.md, "Mapping"). Any point layout is kept as it is: fields,
// offsets, datatypes, point_step, row_step and the data bytes are copied, and
// checked to agree. Throws RosDecodeError with the byte and the field.
#pragma once

#include <cstddef>
#include <cstdint>

#include "components/rosbag/ros_message_cursor.h"
#include "flisp/msg/imu.h"
#include "flisp/msg/point_cloud.h"

namespace flisp::rosbag {

msg::PointCloud point_cloud_from_ros(const uint8_t* data, std::size_t size);
msg::Imu imu_from_ros(const uint8_t* data, std::size_t size);

}  // namespace flisp::rosbag

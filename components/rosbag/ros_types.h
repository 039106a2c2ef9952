// The ROS 1 message types this project imports from bags, and the flisp type
// each becomes (docs/rosbag.md, "Mapping"). A connection is importable when its
// type name and md5sum are exactly those of the definition the mapping reads.
#pragma once

#include <string>

#include "components/rosbag/bag_reader.h"

namespace flisp::rosbag {

enum class ImportedKind { point_cloud, imu };

struct ImportableType {
  ImportedKind kind;
  const char* ros_type;    ///< e.g. "sensor_msgs/PointCloud2"
  const char* md5sum;      ///< of the ROS definition the mapping reads
  const char* flisp_type;  ///< IDL name, e.g. "flisp::msg::PointCloud"
};

/// The entry for a connection's type name (md5sum not checked), or nullptr.
const ImportableType* find_importable_type(const std::string& ros_type);

/// "" when the connection can be imported, else why not, e.g.
/// "type std_msgs/String is not imported (only sensor_msgs/PointCloud2, sensor_msgs/Imu)".
std::string import_refusal(const BagConnection& connection);

}  // namespace flisp::rosbag

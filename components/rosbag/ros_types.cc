#include "components/rosbag/ros_types.h"

namespace flisp::rosbag {

namespace {
// md5sums from formats.md (and sensor_msgs' generated classes).
const ImportableType kTypes[] = {
    {ImportedKind::point_cloud, "sensor_msgs/PointCloud2", "1158d486dd51d683ce2f1be655c3c181",
     "flisp::msg::PointCloud"},
    {ImportedKind::imu, "sensor_msgs/Imu", "6a62c6daae103f4ff57a132d6f95cec2", "flisp::msg::Imu"},
};
}  // namespace

const ImportableType* find_importable_type(const std::string& ros_type) {
  for (const ImportableType& type : kTypes) {
    if (ros_type == type.ros_type) return &type;
  }
  return nullptr;
}

std::string import_refusal(const BagConnection& connection) {
  const ImportableType* type = find_importable_type(connection.type);
  if (type == nullptr) {
    std::string names;
    for (const ImportableType& known : kTypes) names += std::string(names.empty() ? "" : ", ") + known.ros_type;
    return "type " + connection.type + " is not imported (only " + names + ")";
  }
  if (connection.md5sum != type->md5sum) {
    return "type " + connection.type + " has md5sum " + connection.md5sum + ", not " + type->md5sum +
           ": another definition than the one the import reads";
  }
  return "";
}

}  // namespace flisp::rosbag

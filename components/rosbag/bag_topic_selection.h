// Which bag topics to take and under which of our topic names:
//   --topic /os1_cloud_node/points=ugv/lidar/points --topic /os1_cloud_node/imu=ugv/imu
// "BAG_TOPIC=OUR_TOPIC", or "BAG_TOPIC" alone for its default name (the bag
// topic without its leading '/'). No mapping at all takes every importable
// topic (sensor_msgs/PointCloud2, sensor_msgs/Imu) under its default name.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "components/rosbag/bag_reader.h"
#include "components/rosbag/ros_types.h"

namespace flisp::rosbag {

struct BagTopicMapping {
  std::string bag_topic;  ///< as in the bag, e.g. "/os1_cloud_node/points"
  std::string topic;      ///< ours, e.g. "ugv/lidar/points"
};

struct BagTopicSelection {
  std::vector<BagTopicMapping> topics;  ///< empty: every importable topic, default names
};

/// Parses "BAG_TOPIC[=OUR_TOPIC]"; throws std::invalid_argument naming the problem.
BagTopicMapping parse_bag_topic_mapping(const std::string& text);

/// The bag topic without its leading '/'s: "/os1_cloud_node/imu" -> "os1_cloud_node/imu".
std::string default_topic_name(const std::string& bag_topic);

/// One of our topics and the bag connections it is read from.
struct SelectedTopic {
  std::string topic;
  std::string bag_topic;
  const ImportableType* type = nullptr;
  std::vector<uint32_t> connections;  ///< indices into BagReader::connections()
};

/// Resolves a selection against a bag's connections. Throws std::invalid_argument
/// when a named topic is not in the bag (listing those that are) or not
/// importable (saying why), when two bag topics map to one of ours, or when the
/// selection is empty and the bag has no importable topic.
std::vector<SelectedTopic> select_topics(const BagReader& bag, const BagTopicSelection& selection);

}  // namespace flisp::rosbag

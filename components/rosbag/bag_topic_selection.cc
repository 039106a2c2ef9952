#include "components/rosbag/bag_topic_selection.h"

#include <algorithm>
#include <set>
#include <stdexcept>

namespace flisp::rosbag {

namespace {

bool has_space(const std::string& text) {
  return std::any_of(text.begin(), text.end(), [](char c) { return c == ' ' || c == '\t' || c == '\n'; });
}

std::string bag_topics(const BagReader& bag) {
  std::set<std::string> topics;
  for (const BagConnection& connection : bag.connections()) {
    topics.insert(connection.topic + " (" + connection.type + ")");
  }
  std::string text;
  for (const std::string& topic : topics) text += (text.empty() ? "" : ", ") + topic;
  return text.empty() ? "none" : text;
}

// Adds every connection of `bag_topic` to a new SelectedTopic, or says why not.
SelectedTopic select(const BagReader& bag, const std::string& bag_topic, const std::string& topic) {
  SelectedTopic selected{topic, bag_topic, nullptr, {}};
  for (uint32_t i = 0; i < bag.connections().size(); ++i) {
    const BagConnection& connection = bag.connections()[i];
    if (connection.topic != bag_topic) continue;
    const std::string refusal = import_refusal(connection);
    if (!refusal.empty()) {
      throw std::invalid_argument(bag.file() + ": topic " + bag_topic + ": " + refusal);
    }
    selected.type = find_importable_type(connection.type);
    selected.connections.push_back(i);
  }
  if (selected.connections.empty()) {
    throw std::invalid_argument(bag.file() + ": no topic " + bag_topic + " in the bag; it has " + bag_topics(bag));
  }
  for (uint32_t i : selected.connections) {
    if (find_importable_type(bag.connections()[i].type) != selected.type) {
      throw std::invalid_argument(bag.file() + ": topic " + bag_topic + " has connections of different types");
    }
  }
  return selected;
}

}  // namespace

BagTopicMapping parse_bag_topic_mapping(const std::string& text) {
  const auto equals = text.find('=');
  BagTopicMapping mapping;
  mapping.bag_topic = text.substr(0, equals);
  mapping.topic = equals == std::string::npos ? default_topic_name(mapping.bag_topic) : text.substr(equals + 1);
  if (mapping.bag_topic.empty() || mapping.topic.empty() || has_space(text) ||
      mapping.topic.find('=') != std::string::npos) {
    throw std::invalid_argument("bad topic mapping '" + text + "': expected BAG_TOPIC or BAG_TOPIC=OUR_TOPIC, "
                                "e.g. /os1_cloud_node/points=ugv/lidar/points");
  }
  return mapping;
}

std::string default_topic_name(const std::string& bag_topic) {
  const auto start = bag_topic.find_first_not_of('/');
  return start == std::string::npos ? "" : bag_topic.substr(start);
}

std::vector<SelectedTopic> select_topics(const BagReader& bag, const BagTopicSelection& selection) {
  std::vector<SelectedTopic> selected;
  if (selection.topics.empty()) {
    std::set<std::string> seen;
    for (const BagConnection& connection : bag.connections()) {
      if (!import_refusal(connection).empty() || !seen.insert(connection.topic).second) continue;
      const std::string topic = default_topic_name(connection.topic);
      if (topic.empty()) continue;
      selected.push_back(select(bag, connection.topic, topic));
    }
    if (selected.empty()) {
      throw std::invalid_argument(bag.file() + ": no importable topic (sensor_msgs/PointCloud2 or "
                                  "sensor_msgs/Imu) in the bag; it has " + bag_topics(bag));
    }
  } else {
    for (const BagTopicMapping& mapping : selection.topics) selected.push_back(select(bag, mapping.bag_topic, mapping.topic));
  }
  std::set<std::string> ours;
  std::set<std::string> theirs;
  for (const SelectedTopic& topic : selected) {
    if (!theirs.insert(topic.bag_topic).second) {
      throw std::invalid_argument("bag topic " + topic.bag_topic + " is selected twice");
    }
    if (!ours.insert(topic.topic).second) {
      throw std::invalid_argument("two bag topics map to " + topic.topic);
    }
  }
  return selected;
}

}  // namespace flisp::rosbag

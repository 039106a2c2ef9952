// What a bag holds, for `flisp bag info` and `flisp info`: topics with their
// ROS types, message counts, rates and whether they import, the time span,
// the chunks and their compression. Read from the index alone (no chunk is
// decompressed) unless the bag has none.
#pragma once

#include <cstdint>
#include <map>
#include <ostream>
#include <string>
#include <vector>

namespace flisp::rosbag {

struct BagTopicSummary {
  std::string topic;           ///< bag topic, e.g. "/os1_cloud_node/points"
  std::string ros_type;        ///< e.g. "sensor_msgs/PointCloud2"
  std::string md5sum;
  std::size_t connections = 0; ///< publishers recorded on the topic
  uint64_t messages = 0;
  int64_t first_ns = 0;        ///< record time of the first and last message
  int64_t last_ns = 0;
  double rate_hz = 0.0;        ///< (messages - 1) / (last - first); 0 below 2 messages
  std::string imports_as;      ///< flisp IDL type, or "" when not importable
  std::string refusal;         ///< why not importable ("" when it is)
};

struct BagCompressionSummary {
  uint64_t chunks = 0;
  uint64_t compressed_bytes = 0;
  uint64_t uncompressed_bytes = 0;
};

struct BagSummary {
  std::string file;
  uint64_t file_bytes = 0;
  bool indexed = false;
  uint64_t messages = 0;
  int64_t start_ns = 0;  ///< first and last record time; 0 when empty
  int64_t end_ns = 0;
  std::size_t chunks = 0;
  std::map<std::string, BagCompressionSummary> compression;  ///< by compression name
  std::vector<BagTopicSummary> topics;                       ///< sorted by topic
};

/// Whether the file starts like a ROS bag ("#ROSBAG V"); false when unreadable.
bool is_ros_bag(const std::string& path);

/// Summarizes a bag; throws BagError.
BagSummary summarize_bag(const std::string& path);

/// The summary as text, like `rosbag info`: path, duration, start/end, size,
/// messages, chunks and compression, then one line per topic.
void print_bag_summary(std::ostream& out, const BagSummary& summary);

}  // namespace flisp::rosbag
